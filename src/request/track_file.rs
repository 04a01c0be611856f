//! Tabulated track spectra, one file per channel (`--track-file [CHANNEL=]FILE` on the
//! command line, `track_file=` in Python): each file read and parsed as a
//! [`TableSpectrum`], checked against its channel (an angle's PSD for the cross-level, a
//! length's for the others), each channel given once and the vertical level's required.
//! The callers' syntaxes (`CHANNEL=FILE`, a dict) are theirs; the problems are said in
//! [`TrackFileError`], which each caller words with its own argument's name.

use std::fmt;
use std::path::Path;

use model_runtime::track::TableSpectrum;
use model_runtime::{Channel, TrackChannels, TrackSpectrum};

use super::Error;

/// The largest track file read (bytes): far more than a table of
/// [`model_runtime::track::MAX_ROWS`] rows needs.
pub const MAX_TRACK_FILE_BYTES: usize = 16 << 20;

/// A table given for a channel: the channel, the file, and the argument as its caller wrote
/// it (for messages).
#[derive(Debug, Clone, Copy)]
pub struct TrackFile<'a> {
    /// The channel the table is for.
    pub channel: Channel,
    /// The table's file.
    pub path: &'a Path,
    /// The argument as given (`alignment=b.csv` on the command line).
    pub given: &'a str,
}

/// Tables that do not make a track.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TrackFileError {
    /// A table for `channel` whose PSD is an angle's where a length's is needed, or the
    /// reverse (`angle`: the table's is an angle's).
    Mismatch {
        /// The argument as given.
        given: String,
        /// The channel it was given for.
        channel: Channel,
        /// Whether the table's PSD is an angle's.
        angle: bool,
    },
    /// Two tables for one channel.
    Twice(Channel),
    /// No table for the vertical level.
    NoVertical,
}

impl TrackFileError {
    /// The message, naming the argument `arg` (`--track-file`, `track_file`) and saying how
    /// a table is given for the vertical level in the caller's syntax (`vertical`).
    pub fn message(&self, arg: &str, vertical: &str) -> String {
        match self {
            TrackFileError::Mismatch {
                given,
                channel,
                angle,
            } => {
                let (has, needs) = match angle {
                    true => ("an angle's (rad^2)", "a length's (m^2, cm^2 or mm^2)"),
                    false => ("a length's", "an angle's (rad^2 or mrad^2)"),
                };
                format!("{arg} `{given}`: the table's PSD is {has}, the {channel} needs {needs}")
            }
            TrackFileError::Twice(channel) => {
                format!("{arg}: the {channel} channel is given twice")
            }
            TrackFileError::NoVertical => format!(
                "{arg}: no table for the vertical level ({vertical}); the other channels \
                 come beside it"
            ),
        }
    }
}

impl fmt::Display for TrackFileError {
    /// Worded for the library's (and Python's) argument `track_file`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(
            "track_file",
            "`track_file=FILE` or `track_file={\"vertical\": FILE}`",
        ))
    }
}

/// The track of `files`: a table per channel, the vertical level's required (the other
/// channels' spectra are absent unless given). With each table, the note on its clipping
/// ([`clipping_note`]) when it reaches beyond the band tables may cover.
pub fn track_files(files: &[TrackFile]) -> Result<(TrackChannels, Vec<String>), Error> {
    let mut tables: [Option<Box<dyn TrackSpectrum>>; 3] = [None, None, None];
    let mut notes = Vec::new();
    for file in files {
        let slot = &mut tables[file.channel.index()];
        if slot.is_some() {
            return Err(Error::TrackFile(TrackFileError::Twice(file.channel)));
        }
        let table = track_file(file.path)?;
        if table.is_angle() != (file.channel == Channel::CrossLevel) {
            return Err(Error::TrackFile(TrackFileError::Mismatch {
                given: file.given.to_string(),
                channel: file.channel,
                angle: table.is_angle(),
            }));
        }
        notes.extend(clipping_note(&file.path.display().to_string(), &table));
        *slot = Some(Box::new(table));
    }
    let [vertical, cross_level, alignment] = tables;
    let vertical = vertical.ok_or(Error::TrackFile(TrackFileError::NoVertical))?;
    Ok((TrackChannels::new(vertical, cross_level, alignment), notes))
}

/// A tabulated spectrum (see [`TableSpectrum`]) read from `path`: a file that cannot be read
/// or is no table is a usage error naming it.
pub fn track_file(path: &Path) -> Result<TableSpectrum, Error> {
    let shown = path.display().to_string();
    let text = model_frontend::read_text_at_most(path, MAX_TRACK_FILE_BYTES)
        .map_err(|e| Error::usage(format!("cannot read track file `{shown}`: {e}")))?;
    TableSpectrum::parse(&shown, &text)
        .map_err(|e| Error::usage(format!("track file `{shown}`: {e}")))
}

/// What is said of a table reaching beyond the band of wavelengths tables may cover: it is
/// clipped to it.
pub fn clipping_note(shown: &str, table: &TableSpectrum) -> Option<String> {
    let (short, long) = table.clipped_from()?;
    Some(format!(
        "track file `{shown}` covers wavelengths {short:.4e}-{long:.4e} m; only {}-{} m are used",
        model_runtime::track::MIN_WAVELENGTH,
        model_runtime::track::MAX_WAVELENGTH
    ))
}
