//! Parsing of the CLI's value syntaxes (`NAME=VALUE`, `A:B:STEP`, `A:B`, `[CHANNEL=]FILE`);
//! `--model`, `--track`, the track tables and the numbers are the library's
//! ([`crate::request`]).

use std::path::Path;

use crate::request;
pub use crate::request::{model, number, speed_kmh, track, ModelRef};
use model_runtime::{Channel, Model, TrackChannels};

use super::error::CliError;

/// `NAME=VALUE`, the value in SI or followed by a unit (`kz=3500kN/m`, `kz=3500 [kN/m]`),
/// converted to SI; a unit whose dimension is not the parameter's (in `model`) is an error.
pub fn assignment(text: &str, model: &dyn Model) -> Result<(String, f64), CliError> {
    let Some((name, value)) = text.split_once('=') else {
        return Err(CliError::usage(format!(
            "`{text}`: expected NAME=VALUE, e.g. zeta_c=0.2"
        )));
    };
    let name = name.trim();
    if name.is_empty() {
        return Err(CliError::usage(format!(
            "`{text}`: the parameter name is empty"
        )));
    }
    let value = value.trim();
    let split = value
        .char_indices()
        .find(|&(i, c)| {
            (c.is_alphabetic() || c == '[' || c == ' ' || c == '°')
                && !(matches!(c, 'e' | 'E')
                    && value[..i].parse::<f64>().is_ok()
                    && value[i + 1..]
                        .starts_with(|d: char| d.is_ascii_digit() || d == '-' || d == '+'))
        })
        .map_or(value.len(), |(i, _)| i);
    let (number_text, unit_text) = value.split_at(split);
    let x = number(number_text, name)?;
    let unit_text = unit_text.trim();
    if unit_text.is_empty() {
        return Ok((name.to_string(), x));
    }
    let bare = unit_text
        .strip_prefix('[')
        .and_then(|u| u.strip_suffix(']'))
        .unwrap_or(unit_text);
    let unit = model_frontend::units::parse(bare)
        .map_err(|e| CliError::usage(format!("`{text}`: {}; {}", e.message, e.help)))?;
    if let Some(p) = model.info().params.iter().find(|p| p.name == name) {
        if let Ok(own) = model_frontend::units::parse(&p.unit) {
            if !own.dim.agrees(unit.dim) {
                return Err(CliError::usage(format!(
                    "`{text}`: `{name}` is in {}, not {}",
                    own.dim, unit.dim
                )));
            }
        }
    }
    Ok((name.to_string(), x * unit.factor))
}

/// `A:B`, with A < B.
pub fn range(text: &str) -> Result<(f64, f64), CliError> {
    let parts: Vec<&str> = text.split(':').collect();
    let [a, b] = parts[..] else {
        return Err(CliError::usage(format!(
            "range `{text}`: expected A:B, e.g. 0.05:0.6"
        )));
    };
    let (a, b) = (number(a, "range start")?, number(b, "range end")?);
    if a >= b {
        return Err(CliError::usage(format!(
            "range `{text}`: the start must be below the end"
        )));
    }
    Ok((a, b))
}

/// `A:B:STEP`: the values A, A+STEP, .. up to B (included within rounding), at most 100000.
pub fn steps(text: &str) -> Result<Vec<f64>, CliError> {
    let parts: Vec<&str> = text.split(':').collect();
    let [a, b, s] = parts[..] else {
        return Err(CliError::usage(format!(
            "`{text}`: expected A:B:STEP, e.g. 20:220:1"
        )));
    };
    let (a, b, s) = (number(a, "start")?, number(b, "end")?, number(s, "step")?);
    if s <= 0.0 || a > b {
        return Err(CliError::usage(format!(
            "`{text}`: need start <= end and a positive step"
        )));
    }
    let n = ((b - a) / s + 1e-9).floor() as usize + 1;
    if n > 100_000 {
        return Err(CliError::usage(format!(
            "`{text}`: {n} values; at most 100000"
        )));
    }
    let values: Vec<f64> = (0..n).map(|i| a + s * i as f64).collect();
    let last = values[n - 1];
    if b - last > 1e-9 * s {
        note(format!(
            "`{text}` ends at {}: the step {s} does not divide {b} − {a}",
            (last * 1e9).round() / 1e9
        ));
    }
    Ok(values)
}

/// Notes on a command's arguments, said once it has run (an error says enough alone).
static NOTES: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());

/// Keeps a note for [`take_notes`].
fn note(text: String) {
    if let Ok(mut notes) = NOTES.lock() {
        notes.push(text);
    }
}

/// The notes kept while the command ran.
pub fn take_notes() -> Vec<String> {
    NOTES
        .lock()
        .map(|mut n| std::mem::take(&mut *n))
        .unwrap_or_default()
}

/// `--track-file [CHANNEL=]FILE`, each given once: a table per channel, the vertical level's
/// required (the other channels' spectra are absent unless given); the tables are read and
/// checked by the library ([`crate::request::track_files`]), a table reaching beyond the band
/// of wavelengths tables may cover clipped, with a note.
pub fn track_files(args: &[String]) -> Result<TrackChannels, CliError> {
    let mut files = Vec::with_capacity(args.len());
    for arg in args {
        // A path may hold `=`: only a channel's name before it is a channel.
        let named = arg
            .split_once('=')
            .and_then(|(name, path)| Channel::from_name(name).map(|c| (c, path)));
        let (channel, path) = named.unwrap_or((Channel::Vertical, arg.as_str()));
        if let Some((name, _)) = arg.split_once('=') {
            if named.is_none() && !Path::new(arg).exists() {
                return Err(CliError::usage(format!(
                    "--track-file `{arg}`: `{name}` is no channel (`vertical`, `cross-level` \
                     or `alignment`) and no file has that name"
                )));
            }
        }
        files.push(request::TrackFile {
            channel,
            path: Path::new(path),
            given: arg,
        });
    }
    let (track, notes) = request::track_files(&files)?;
    for note in notes {
        eprintln!("note: {note}");
    }
    Ok(track)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_include_the_end() {
        assert_eq!(steps("20:220:1").unwrap().len(), 201);
        assert_eq!(steps("0.1:0.5:0.1").unwrap().len(), 5);
        assert!(steps("1:0:1").is_err());
        assert!(steps("0:1:0").is_err());
        assert!(steps("0:1").is_err());
    }

    #[test]
    fn assignments_and_ranges() {
        let rigid = crate::models::find("rigid").unwrap();
        assert_eq!(
            assignment("mc=40000", rigid).unwrap(),
            ("mc".to_string(), 40000.0)
        );
        assert_eq!(assignment("mc=abc", rigid).unwrap_err().code(), 2);
        assert_eq!(assignment("mc=4e4", rigid).unwrap().1, 4e4);
        assert_eq!(assignment("mc=40 t", rigid).unwrap().1, 4e4);
        assert_eq!(assignment("mc=40t", rigid).unwrap().1, 4e4);
        assert_eq!(assignment("mc=40 [t]", rigid).unwrap().1, 4e4);
        let kz = assignment("kzc=500kN/m", rigid).unwrap().1;
        assert!((kz - 5e5).abs() < 1e-6, "{kz}");
        let e = assignment("mc=40 kN/m", rigid).unwrap_err();
        assert!(e.to_string().contains("`mc` is in kg, not N/m"), "{e}");
        assert_eq!(assignment("mc=40 Nm", rigid).unwrap_err().code(), 2);
        assert_eq!(range("0.5:0.1").unwrap_err().code(), 2);
        assert_eq!(range("0.1:0.5").unwrap(), (0.1, 0.5));
        let e = CliError::from(track("bumpy").err().unwrap());
        assert!(e.code() == 2 && e.to_string().contains("fra-6"), "{e}");
    }
}
