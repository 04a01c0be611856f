//! The ride analyses of a model on a random track: RMS, PSD, speed sweeps, the frequency
//! responses and the time-domain run, each as the matching command computes it.

use model_runtime::sweep::{sweep as run_sweep, Axis};
use model_runtime::timedomain::{Simulation, SimulationOptions};
use model_runtime::transmissibility::frequency_response;
use model_runtime::{kmh, Quantity, RmsOptions};
use pyo3::prelude::*;
use railvib::request::{self, ComfortWeighting, Method};

use crate::args::{overrides, speed, NativeTrack, Set};
use crate::errors::{analysis_err, choice, py_err, usage};
use crate::model::NativeModel;

/// A time-domain run: `(time_s, [output][step] accelerations, [input][step] track values)`.
pub type History = (Vec<f64>, Vec<Vec<f64>>, Vec<Vec<f64>>);

/// A simulation's histories with their times (s, from the first recorded step).
pub fn history(sim: Simulation) -> History {
    let steps = sim.acceleration.first().map_or(0, Vec::len);
    let time = (0..steps)
        .map(|k| (k as f64 * sim.dt * 1e9).round() / 1e9)
        .collect();
    (time, sim.acceleration, sim.inputs)
}

/// The overrides `set` of a run at `speed` (km/h, checked), with the speed in m/s where the
/// model depends on it.
pub fn run_overrides<'s>(
    model: &dyn model_runtime::Model,
    set: &'s Set,
    speed: f64,
) -> PyResult<Vec<(&'s str, f64)>> {
    model
        .info()
        .with_speed(&overrides(set), kmh(speed))
        .map_err(analysis_err)
}

/// The frequency responses: `(frequency_hz, [(output, of, unit, magnitude, phase_deg)])`.
type Responses = (Vec<f64>, Vec<(String, String, String, Vec<f64>, Vec<f64>)>);

#[pymethods]
impl NativeModel {
    /// RMS (m/s^2) of every output, as `railvib rms --format json` computes it.
    #[pyo3(signature = (speed_kmh, set, track, weighting, method, allow_unconverged))]
    #[allow(clippy::too_many_arguments)]
    fn rms(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        set: Set,
        track: &NativeTrack,
        weighting: Option<&str>,
        method: &str,
        allow_unconverged: bool,
    ) -> PyResult<Vec<f64>> {
        let speed = speed(speed_kmh)?;
        let track = &track.inner;
        let method: Method = choice("method", method)?;
        let weighting = weighting
            .map(|w| choice::<ComfortWeighting>("weighting", w))
            .transpose()?;
        let p = self.prepared_at(&set, speed_kmh)?;
        let opts = RmsOptions {
            weighting: weighting.map(ComfortWeighting::weighting),
            allow_unconverged,
            ..method.options()
        };
        py.detach(|| p.rms(track, kmh(speed), &opts))
            .map(|r| r.rms)
            .map_err(analysis_err)
    }

    /// The one-sided acceleration PSD per Hz of every output on `0, df, .., fmax` Hz, as
    /// `railvib psd` computes it: `(frequencies, [output][frequency])`.
    #[pyo3(signature = (speed_kmh, fmax, df, set, track, weighting))]
    #[allow(clippy::too_many_arguments)]
    fn psd(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        fmax: f64,
        df: f64,
        set: Set,
        track: &NativeTrack,
        weighting: Option<&str>,
    ) -> PyResult<(Vec<f64>, Vec<Vec<f64>>)> {
        let weighting = weighting
            .map(|w| choice::<ComfortWeighting>("weighting", w))
            .transpose()?
            .map(ComfortWeighting::weighting);
        let speed = speed(speed_kmh)?;
        let track = &track.inner;
        let freqs = request::frequencies(fmax, df).map_err(py_err)?;
        let p = self.prepared_at(&set, speed_kmh)?;
        let mut q = py
            .detach(|| p.psd(track, kmh(speed), &freqs, Quantity::Acceleration))
            .map_err(analysis_err)?;
        if let Some(w) = weighting {
            w.weigh(&freqs, &mut q);
        }
        Ok((freqs, q))
    }

    /// RMS of every output at each speed (km/h) on all cores, as `railvib sweep` computes it:
    /// `[output][speed]`.
    #[pyo3(signature = (speeds_kmh, set, track, method, weighting))]
    fn sweep(
        &self,
        py: Python<'_>,
        speeds_kmh: Vec<f64>,
        set: Set,
        track: &NativeTrack,
        method: &str,
        weighting: Option<&str>,
    ) -> PyResult<Vec<Vec<f64>>> {
        let weighting = weighting
            .map(|w| choice::<ComfortWeighting>("weighting", w))
            .transpose()?
            .map(ComfortWeighting::weighting);
        if speeds_kmh.is_empty() {
            return Err(usage("sweep needs at least one speed"));
        }
        for &v in &speeds_kmh {
            speed(v)?;
        }
        let track = &track.inner;
        let method: Method = choice("method", method)?;
        let model = self.model();
        let axis = Axis::Speed(speeds_kmh.iter().map(|v| kmh(*v)).collect());
        let points = py
            .detach(|| {
                run_sweep(
                    model,
                    &overrides(&set),
                    &[axis],
                    None,
                    track,
                    &RmsOptions {
                        weighting,
                        ..method.options()
                    },
                )
            })
            .map_err(analysis_err)?;
        let no = model.info().outputs.len();
        Ok((0..no)
            .map(|o| points.iter().map(|p| p.result.rms[o]).collect())
            .collect())
    }

    /// A time-domain run as `railvib simulate` makes it (dt 1 ms after a 20 s run-in):
    /// `(time_s, [output][step] accelerations, [input][step] track heights)`.
    #[pyo3(signature = (speed_kmh, length_m, seed, set, track))]
    #[allow(clippy::type_complexity)]
    fn simulate(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        length_m: f64,
        seed: u64,
        set: Set,
        track: &NativeTrack,
    ) -> PyResult<History> {
        let speed = speed(speed_kmh)?;
        request::track_length(length_m).map_err(py_err)?;
        let track = &track.inner;
        let mut opts = SimulationOptions::default();
        opts.profile.seed = seed;
        let model = self.model();
        let o = run_overrides(model, &set, speed)?;
        let sim = py
            .detach(|| model.simulate(&o, track, kmh(speed), length_m, &opts))
            .map_err(analysis_err)?;
        Ok(history(sim))
    }

    /// The frequency responses of every output on `0, df, .., fmax` Hz, as `railvib frf`
    /// computes them: per input and, at `speed_kmh`, to the whole track of each channel;
    /// `quantity` `displacement` (per unit input) or `acceleration`.
    #[pyo3(signature = (speed_kmh, fmax, df, set, quantity))]
    fn frf(
        &self,
        py: Python<'_>,
        speed_kmh: Option<f64>,
        fmax: f64,
        df: f64,
        set: Set,
        quantity: &str,
    ) -> PyResult<Responses> {
        let speed = speed_kmh.map(speed).transpose()?;
        let freqs = request::frequencies(fmax, df).map_err(py_err)?;
        let quantity = match quantity {
            "displacement" => Quantity::Displacement,
            "acceleration" => Quantity::Acceleration,
            q => {
                return Err(usage(format!(
                    "invalid value '{q}' for 'quantity': possible values: displacement, \
                     acceleration"
                )))
            }
        };
        let p = self.prepared_maybe_at(&set, speed)?;
        let r = py
            .detach(|| frequency_response(&p, &freqs, quantity, speed.map(kmh)))
            .map_err(analysis_err)?;
        let all = railvib::frf::responses(p.info(), &r)
            .into_iter()
            .map(|s| {
                let (m, ph) = (s.magnitude(), s.phase_deg());
                (s.output, s.of, s.unit, m, ph)
            })
            .collect();
        Ok((r.freqs_hz, all))
    }
}
