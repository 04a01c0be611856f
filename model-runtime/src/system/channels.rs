//! The input columns of one track channel: the split of a vehicle's columns by channel and
//! the system that sees one channel alone (the analyses' use: `studies/channels.rs`).

use model_frontend::{Axis, Channel, MatrixKind};

use crate::ground::error::AnalysisError;
use crate::spectra::track::{Track, TrackSpectrum};

use super::matrices::DynSystem;

/// The distinct channels of `columns` (one per input column), in [`Channel::ALL`] order;
/// `None` when they are all vertical.
pub fn split(columns: &[Channel]) -> Option<Vec<Channel>> {
    if columns.iter().all(|&c| c == Channel::Vertical) {
        return None;
    }
    Some(
        Channel::ALL
            .into_iter()
            .filter(|c| columns.contains(c))
            .collect(),
    )
}

/// Adds `part`'s series (one per output) into `total`'s, entry by entry: the channels'
/// spectra, variances' derivatives or time histories of a linear system; an empty `total`
/// (no part yet) takes `part` as it is.
pub fn add_series(total: &mut Vec<Vec<f64>>, part: Vec<Vec<f64>>) {
    if total.is_empty() {
        *total = part;
        return;
    }
    for (t, p) in total.iter_mut().zip(part) {
        t.iter_mut().zip(p).for_each(|(t, x)| *t += x);
    }
}

/// `sys` with every input column not of `channel` set to zero.
pub fn masked(sys: &DynSystem, columns: &[Channel], channel: Channel) -> DynSystem {
    let mut out = sys.clone();
    for (j, &c) in columns.iter().enumerate() {
        if c != channel {
            for kind in MatrixKind::ALL
                .into_iter()
                .filter(|k| k.axes().1 == Axis::Inputs)
            {
                out.view_mut(kind).column_mut(j).fill(0.0);
            }
        }
    }
    out
}

/// The labels of the input columns of `channel`, joined with commas.
pub fn labels_of(labels: &[String], columns: &[Channel], channel: Channel) -> String {
    labels
        .iter()
        .zip(columns)
        .filter(|(_, &c)| c == channel)
        .map(|(l, _)| l.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The spectrum of `channel` on `track`, or the error naming the columns that need it.
pub fn spectrum<'t, T: Track + ?Sized>(
    track: &'t T,
    channel: Channel,
    labels: &[String],
    columns: &[Channel],
) -> Result<&'t dyn TrackSpectrum, AnalysisError> {
    track
        .require(channel)
        .map_err(|e| AnalysisError::MissingChannel {
            channel: channel.name().to_string(),
            columns: labels_of(labels, columns, channel),
            reason: e.to_string(),
        })
}

/// `track` as a vehicle with input columns `columns` sees it: the vertical level's
/// description when they are all vertical, else each channel they carry with its spectrum.
pub fn describe<T: Track + ?Sized>(track: &T, columns: &[Channel]) -> String {
    match split(columns) {
        None => track
            .channel(Channel::Vertical)
            .map_or_else(|| track.describe_track(), |s| s.describe()),
        Some(split) => split
            .into_iter()
            .map(|c| match track.channel(c) {
                Some(s) => format!("{c}: {}", s.describe()),
                None => format!("{c}: none"),
            })
            .collect::<Vec<_>>()
            .join("; "),
    }
}
