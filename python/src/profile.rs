//! Measured profiles: the time-domain run on one (`railvib simulate --track-profile`) and the
//! spectrum of one (`railvib psd --from-profile`).

use std::path::PathBuf;

use model_runtime::{kmh, Channel};
use pyo3::prelude::*;
use railvib::request;

use crate::args::{speed, Set};
use crate::errors::{analysis_err, py_err, usage};
use crate::model::NativeModel;
use crate::ride::{history, run_overrides, History};

#[pymethods]
impl NativeModel {
    /// A time-domain run on the measured profile in `path`, as `railvib simulate
    /// --track-profile` makes it (dt 1 ms, from a level start, every step recorded).
    #[pyo3(signature = (speed_kmh, path, length_m, set))]
    fn simulate_profile(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        path: PathBuf,
        length_m: Option<f64>,
        set: Set,
    ) -> PyResult<History> {
        let speed = speed(speed_kmh)?;
        let profile = request::measured_profile("track_profile", &path).map_err(py_err)?;
        let (a, b) = profile.extent();
        let length = length_m.unwrap_or(b - a);
        request::track_length(length).map_err(py_err)?;
        let model = self.model();
        let o = run_overrides(model, &set, speed)?;
        let sim = py
            .detach(|| model.simulate_measured(&o, &profile, kmh(speed), Some(length), 1e-3))
            .map_err(analysis_err)?;
        Ok(history(sim))
    }
}

/// Welch's estimate of one channel of the measured profile in `path`, as `railvib psd
/// --from-profile` makes it: `(wavenumber per m, one-sided PSD per cycle/m, the table)`.
#[pyfunction]
#[pyo3(signature = (path, channel, segment_m))]
pub fn profile_spectrum(
    path: PathBuf,
    channel: &str,
    segment_m: f64,
) -> PyResult<(Vec<f64>, Vec<f64>, String)> {
    let c = Channel::from_name(channel).ok_or_else(|| {
        usage(format!(
            "channel `{channel}`: one of `vertical`, `cross-level`, `alignment`"
        ))
    })?;
    let profile = request::measured_profile("path", &path).map_err(py_err)?;
    let s = profile.spectrum(c, segment_m).map_err(analysis_err)?;
    let table = s.table(&format!("`{}`", path.display()));
    Ok((s.wavenumber, s.psd, table))
}
