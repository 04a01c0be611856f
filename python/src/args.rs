//! The arguments every analysis shares, checked by the library's requests
//! (`railvib::request`, as the command line's): the parameter overrides, the speeds, and the
//! track, a spectrum by name or tables from files ([`NativeTrack`]).

use std::ffi::CString;
use std::path::Path;

use model_runtime::{Channel, TrackChannels};
use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use railvib::request;

use crate::errors::{py_err, usage};

/// The parameter overrides, `(name, value)` in SI, in the order given.
pub type Set = Vec<(String, f64)>;

/// `(rows, columns, values row by row)` of a matrix.
pub type Matrix = (usize, usize, Vec<f64>);

/// The overrides as the runtime takes them.
pub fn overrides(set: &Set) -> Vec<(&str, f64)> {
    set.iter().map(|(n, v)| (n.as_str(), *v)).collect()
}

/// A speed in km/h, checked (`request::speed_kmh`).
pub fn speed(kmh_value: f64) -> PyResult<f64> {
    request::speed_kmh(kmh_value).map_err(py_err)
}

/// The stability analyses take their speeds from their arguments.
pub fn no_speed_set(set: &Set) -> PyResult<()> {
    if set.iter().any(|(n, _)| n == model_runtime::SPEED) {
        return Err(usage(
            "set speed: give the speeds as the analysis's arguments",
        ));
    }
    Ok(())
}

/// A track: a spectrum by name (`track=`) or tables from files (`track_file=`), made once
/// and given to the analyses.
#[pyclass(frozen, module = "railvib._native")]
pub struct NativeTrack {
    pub inner: TrackChannels,
    /// As figures' titles name it: the spectrum's name, or the files (`CHANNEL=FILE` beside
    /// the vertical level's), as `railvib plot` names `--track` or `--track-file`.
    #[pyo3(get)]
    pub name: String,
}

/// The track named `name` (a preset, `A=VALUE`, `white-acceleration:A=VALUE`), or with
/// `files` the tables `(channel, path)` (no channel: the vertical level), read and checked as
/// `--track-file` reads them; a table clipped to the band tables may cover is said by a
/// `UserWarning`.
#[pyfunction]
#[pyo3(signature = (name, files))]
pub fn track(
    py: Python<'_>,
    name: &str,
    files: Option<Vec<(Option<String>, String)>>,
) -> PyResult<NativeTrack> {
    let Some(files) = files else {
        let inner = request::track(name).map_err(py_err)?;
        return Ok(NativeTrack {
            inner,
            name: name.to_string(),
        });
    };
    let mut tables = Vec::with_capacity(files.len());
    for (channel, path) in &files {
        let channel = match channel.as_deref() {
            None => Channel::Vertical,
            Some(c) => Channel::from_name(c).ok_or_else(|| {
                usage(format!(
                    "track_file: `{c}` is no channel (`vertical`, `cross-level` or `alignment`)"
                ))
            })?,
        };
        tables.push(request::TrackFile {
            channel,
            path: Path::new(path),
            given: path,
        });
    }
    let (inner, notes) = request::track_files(&tables).map_err(py_err)?;
    for note in notes {
        let text = CString::new(note).unwrap_or_default();
        PyErr::warn(py, &py.get_type::<PyUserWarning>(), &text, 2)?;
    }
    let shown: Vec<String> = files
        .iter()
        .map(|(c, p)| c.as_ref().map_or(p.clone(), |c| format!("{c}={p}")))
        .collect();
    Ok(NativeTrack {
        inner,
        name: shown.join(", "),
    })
}
