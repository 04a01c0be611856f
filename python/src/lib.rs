//! `railvib._native`: the runtime's analyses for Python. Each function checks its arguments
//! with the library's requests (`railvib::request`, which the command line uses too: the same
//! messages, values named as Python's arguments), calls the same runtime functions as the
//! matching command (same results, bit for bit), releases the GIL while it computes, and
//! returns plain Python values; the `railvib` package around it turns them into numpy arrays.

use std::fmt::Display;

use model_runtime::optimize::comfort_target::ComfortTarget;
use model_runtime::optimize::design::{Aggregate, Design, Target};
use model_runtime::optimize::margin::{CriticalSearch, StabilityMargin};
use model_runtime::stability::{self, Critical};
use model_runtime::sweep::{sweep as run_sweep, Axis};
use model_runtime::timedomain::SimulationOptions;
use model_runtime::{kmh, MatrixKind, Model, Prepared, Quantity, RmsOptions, Weighting};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use railvib::request::{self, Choice, ComfortWeighting, Error, Method, ModelRef};

create_exception!(
    railvib,
    ModelError,
    PyValueError,
    "A vehicle file that does not load; the message is its rendered diagnostics, and \
     `diagnostics` the same as `railvib check --format json` gives (a list of dicts with \
     `code`, `message`, `primary`, ..)."
);
create_exception!(
    railvib,
    AnalysisError,
    PyValueError,
    "A model that cannot be analysed, or an analysis that failed (exit status 1 on the CLI)."
);

/// The library's error as the matching Python exception: a file's diagnostics or an
/// unreadable file `ModelError`, a wrong request `ValueError`, a failed analysis
/// `AnalysisError`.
fn py_err(e: Error) -> PyErr {
    match e {
        Error::Load(_) | Error::Invalid(_) => model_err(&e),
        _ if e.is_usage() => PyValueError::new_err(e.to_string()),
        _ => AnalysisError::new_err(e.to_string()),
    }
}

/// A `ModelError` whose `diagnostics` are those of `check --format json` (none for a file
/// that could not be read).
fn model_err(e: &Error) -> PyErr {
    let err = ModelError::new_err(e.to_string());
    let listed = e
        .diagnostics()
        .map_or(serde_json::json!([]), railvib::json::diagnostics);
    Python::attach(|py| {
        let diagnostics = py
            .import("json")
            .and_then(|json| json.call_method1("loads", (listed.to_string(),)));
        match diagnostics.and_then(|d| err.value(py).setattr("diagnostics", d)) {
            Ok(()) => err,
            Err(failed) => failed,
        }
    })
}

fn analysis_err(e: impl Into<Error>) -> PyErr {
    py_err(e.into())
}

/// A method or weighting by name, or a message listing the allowed ones.
fn choice<T: Choice>(what: &str, text: &str) -> PyResult<T> {
    T::from_name(text).ok_or_else(|| {
        let allowed: Vec<&str> = T::ALL.iter().map(|c| c.name()).collect();
        PyValueError::new_err(format!(
            "invalid value '{text}' for '{what}': possible values: {}",
            allowed.join(", ")
        ))
    })
}

fn usage(message: impl Display) -> PyErr {
    PyValueError::new_err(message.to_string())
}

/// A compiled model or a vehicle file loaded at run time.
#[pyclass(frozen, module = "railvib._native")]
struct NativeModel {
    inner: ModelRef,
}

type Set = Vec<(String, f64)>;

impl NativeModel {
    fn model(&self) -> &dyn Model {
        self.inner.get()
    }

    /// The model prepared at `set` (an unknown or derived name, or values that do not build,
    /// refused with the runtime's message).
    fn prepared(&self, set: &Set) -> PyResult<Prepared<'_>> {
        Prepared::new(self.model(), &overrides(set)).map_err(analysis_err)
    }

    /// The same at the running speed `speed_kmh` (a model whose matrices depend on it is
    /// built there).
    fn prepared_at(&self, set: &Set, speed_kmh: f64) -> PyResult<Prepared<'_>> {
        Prepared::at_speed(self.model(), &overrides(set), kmh(speed(speed_kmh)?))
            .map_err(analysis_err)
    }
}

/// `"exact"` or `"bandwidth"`.
fn percentile_choice(text: &str) -> PyResult<railvib::model_runtime::comfort::Percentile> {
    use railvib::model_runtime::comfort::Percentile;
    match text {
        "exact" => Ok(Percentile::Exact),
        "bandwidth" => Ok(Percentile::Bandwidth),
        other => Err(pyo3::exceptions::PyValueError::new_err(format!(
            "percentile must be \"exact\" or \"bandwidth\", not {other:?}"
        ))),
    }
}

fn overrides(set: &Set) -> Vec<(&str, f64)> {
    set.iter().map(|(n, v)| (n.as_str(), *v)).collect()
}

fn track(text: &str) -> PyResult<model_runtime::TrackChannels> {
    request::track(text).map_err(py_err)
}

fn speed(kmh_value: f64) -> PyResult<f64> {
    request::speed_kmh(kmh_value).map_err(py_err)
}

/// `(rows, columns, values row by row)` of a matrix.
type Matrix = (usize, usize, Vec<f64>);

#[pymethods]
impl NativeModel {
    #[getter]
    fn name(&self) -> String {
        self.model().info().name.clone()
    }

    #[getter]
    fn dofs(&self) -> Vec<String> {
        self.model().info().dofs.clone()
    }

    #[getter]
    fn inputs(&self) -> Vec<String> {
        self.model().info().inputs.clone()
    }

    #[getter]
    fn outputs(&self) -> Vec<String> {
        self.model().info().outputs.clone()
    }

    /// The direction each output observes (`vertical`, `lateral`, `longitudinal`).
    #[getter]
    fn directions(&self) -> Vec<&'static str> {
        let info = self.model().info();
        info.directions.iter().map(|d| d.keyword()).collect()
    }

    /// The track channel of each input column (`vertical`, `cross-level`, `alignment`).
    #[getter]
    fn channels(&self) -> Vec<&'static str> {
        let info = self.model().info();
        info.channels.iter().map(|c| c.name()).collect()
    }

    /// A vehicle file's warnings as the JSON list of `check --format json` (none for a
    /// compiled model: its file's were the macro's, which drops them).
    #[getter]
    fn warnings_json(&self) -> String {
        match &self.inner {
            ModelRef::Loaded(m) => railvib::json::diagnostics(&m.checked().warnings),
            ModelRef::Compiled(_) => serde_json::json!([]),
        }
        .to_string()
    }

    /// `(name, value at the defaults, unit, derived)` of every parameter.
    #[getter]
    fn params(&self) -> Vec<(String, f64, String, bool)> {
        self.model()
            .info()
            .params
            .iter()
            .map(|p| (p.name.clone(), p.default, p.unit.clone(), p.is_derived()))
            .collect()
    }

    /// The system matrices at `set` as `(name, matrix)` in the command line's order.
    fn matrices(&self, set: Set) -> PyResult<Vec<(String, Matrix)>> {
        let sys = self
            .model()
            .build(&overrides(&set))
            .map_err(analysis_err)?
            .to_dyn();
        Ok(sys
            .named()
            .into_iter()
            .map(|(kind, m): (MatrixKind, _)| {
                let values = (0..m.nrows())
                    .flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)]))
                    .collect();
                (kind.to_string(), (m.nrows(), m.ncols(), values))
            })
            .collect())
    }

    /// Every mode: `(frequency_hz, damped_hz, damping_ratio, dominant, multiplicity,
    /// defective, shape as (re, im) pairs)`.
    #[allow(clippy::type_complexity)]
    fn modes(
        &self,
        set: Set,
    ) -> PyResult<Vec<(f64, f64, f64, String, usize, bool, Vec<(f64, f64)>)>> {
        let p = self.prepared(&set)?;
        let dofs = &self.model().info().dofs;
        Ok(p.modes()
            .iter()
            .map(|m| {
                (
                    m.frequency_hz,
                    m.damped_hz,
                    m.damping_ratio,
                    dofs[m.dominant].clone(),
                    m.multiplicity,
                    m.defective,
                    m.shape.iter().map(|z| (z.re, z.im)).collect(),
                )
            })
            .collect())
    }

    /// RMS (m/s^2) of every output, as `railvib rms --format json` computes it.
    #[pyo3(signature = (speed_kmh, set, track_name, weighting, method, allow_unconverged))]
    #[allow(clippy::too_many_arguments)]
    fn rms(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        set: Set,
        track_name: &str,
        weighting: Option<&str>,
        method: &str,
        allow_unconverged: bool,
    ) -> PyResult<Vec<f64>> {
        let speed = speed(speed_kmh)?;
        let track = track(track_name)?;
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
        py.detach(|| p.rms(&track, kmh(speed), &opts))
            .map(|r| r.rms)
            .map_err(analysis_err)
    }

    /// The one-sided acceleration PSD per Hz of every output on `0, df, .., fmax` Hz, as
    /// `railvib psd` computes it: `(frequencies, [output][frequency])`.
    #[pyo3(signature = (speed_kmh, fmax, df, set, track_name, weighting))]
    #[allow(clippy::too_many_arguments)]
    fn psd(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        fmax: f64,
        df: f64,
        set: Set,
        track_name: &str,
        weighting: Option<&str>,
    ) -> PyResult<(Vec<f64>, Vec<Vec<f64>>)> {
        let weighting = weighting
            .map(|w| choice::<ComfortWeighting>("weighting", w))
            .transpose()?
            .map(ComfortWeighting::weighting);
        let speed = speed(speed_kmh)?;
        let track = track(track_name)?;
        let freqs = request::frequencies(fmax, df).map_err(py_err)?;
        let p = self.prepared_at(&set, speed_kmh)?;
        let mut q = py
            .detach(|| p.psd(&track, kmh(speed), &freqs, Quantity::Acceleration))
            .map_err(analysis_err)?;
        if let Some(w) = weighting {
            w.weigh(&freqs, &mut q);
        }
        Ok((freqs, q))
    }

    /// RMS of every output at each speed (km/h) on all cores, as `railvib sweep` computes it:
    /// `[output][speed]`.
    #[pyo3(signature = (speeds_kmh, set, track_name, method, weighting))]
    fn sweep(
        &self,
        py: Python<'_>,
        speeds_kmh: Vec<f64>,
        set: Set,
        track_name: &str,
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
        let track = track(track_name)?;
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
                    &track,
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

    /// Comfort at the outputs and along the first output's body, as the JSON text of
    /// `railvib comfort --format json`.
    /// A comfort map as `railvib comfort --speed A:B:STEP --format json` (the speeds given).
    #[pyo3(signature = (speeds_kmh, weighting, set, track_name, body, points, percentile))]
    #[allow(clippy::too_many_arguments)]
    fn comfort_map(
        &self,
        py: Python<'_>,
        speeds_kmh: Vec<f64>,
        weighting: &str,
        set: Set,
        track_name: &str,
        body: Option<String>,
        points: usize,
        percentile: &str,
    ) -> PyResult<String> {
        let percentile = percentile_choice(percentile)?;
        let weighting: ComfortWeighting = choice("weighting", weighting)?;
        let track = track(track_name)?;
        let first = *speeds_kmh.first().ok_or_else(|| {
            pyo3::exceptions::PyValueError::new_err("speeds_kmh: give at least one speed")
        })?;
        let p = self.prepared_at(&set, first)?;
        let r = railvib::comfort_map::MapRequest {
            speeds_kmh: &speeds_kmh,
            weighting: weighting.weighting(),
            body: body.as_deref(),
            points,
            percentile,
        };
        let model = self.model();
        let rows = py
            .detach(|| {
                railvib::comfort_map::comfort_map(model, &overrides(&set), &track, &r, &|_| ())
            })
            .map_err(py_err)?;
        let doc = railvib::comfort_map::map_json(p.info(), &p.describe_track(&track), &r, &rows);
        Ok(serde_json::to_string(&doc).unwrap_or_default())
    }

    /// EN 12299's complete method as `railvib comfort --method complete --format json`.
    #[pyo3(signature = (speed_kmh, weighting, set, track_name, percentile, floor, seat_pan, seat_back))]
    #[allow(clippy::too_many_arguments)]
    fn comfort_complete(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        weighting: &str,
        set: Set,
        track_name: &str,
        percentile: &str,
        floor: &str,
        seat_pan: &str,
        seat_back: &str,
    ) -> PyResult<String> {
        let percentile = percentile_choice(percentile)?;
        let weighting: ComfortWeighting = choice("weighting", weighting)?;
        let track = track(track_name)?;
        let p = self.prepared_at(&set, speed_kmh)?;
        let seat = railvib::model_runtime::complete_comfort::SeatPoints {
            floor,
            seat_pan,
            seat_back,
        };
        let w = weighting.weighting();
        let c = py
            .detach(|| {
                railvib::comfort_complete::complete(&p, speed_kmh, w, &track, percentile, seat)
            })
            .map_err(py_err)?;
        let doc = railvib::comfort_complete::complete_json(&p, speed_kmh, w, &track, seat, &c);
        Ok(serde_json::to_string(&doc).unwrap_or_default())
    }

    #[pyo3(signature = (speed_kmh, weighting, set, track_name, points, percentile))]
    #[allow(clippy::too_many_arguments)]
    fn comfort(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        weighting: &str,
        set: Set,
        track_name: &str,
        points: usize,
        percentile: &str,
    ) -> PyResult<String> {
        let percentile = percentile_choice(percentile)?;
        let weighting: ComfortWeighting = choice("weighting", weighting)?;
        let track = track(track_name)?;
        let p = self.prepared_at(&set, speed_kmh)?;
        let doc = py
            .detach(|| {
                railvib::json::comfort_document(
                    &p,
                    speed_kmh,
                    weighting.weighting(),
                    &track,
                    None,
                    points,
                    percentile,
                )
            })
            .map_err(py_err)?;
        Ok(serde_json::to_string(&doc).unwrap_or_default())
    }

    /// A time-domain run as `railvib simulate` makes it (dt 1 ms after a 20 s run-in):
    /// `(time_s, [output][step] accelerations, [input][step] track heights)`.
    #[pyo3(signature = (speed_kmh, length_m, seed, set, track_name))]
    #[allow(clippy::type_complexity)]
    fn simulate(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        length_m: f64,
        seed: u64,
        set: Set,
        track_name: &str,
    ) -> PyResult<(Vec<f64>, Vec<Vec<f64>>, Vec<Vec<f64>>)> {
        let speed = speed(speed_kmh)?;
        request::track_length(length_m).map_err(py_err)?;
        let track = track(track_name)?;
        let mut opts = SimulationOptions::default();
        opts.profile.seed = seed;
        let model = self.model();
        let o = model
            .info()
            .with_speed(&overrides(&set), kmh(speed))
            .map_err(analysis_err)?;
        let sim = py
            .detach(|| model.simulate(&o, &track, kmh(speed), length_m, &opts))
            .map_err(analysis_err)?;
        let steps = sim.acceleration.first().map_or(0, Vec::len);
        let time = (0..steps)
            .map(|k| (k as f64 * sim.dt * 1e9).round() / 1e9)
            .collect();
        Ok((time, sim.acceleration, sim.inputs))
    }

    /// The least damped root at each speed, as `railvib stability` scans them:
    /// `(min_damping_ratio, frequency_hz, dominant, eigenvalues as (re, im) in rad/s)`.
    #[pyo3(signature = (speeds_kmh, set))]
    #[allow(clippy::type_complexity)]
    fn stability(
        &self,
        py: Python<'_>,
        speeds_kmh: Vec<f64>,
        set: Set,
    ) -> PyResult<Vec<(f64, f64, String, Vec<(f64, f64)>)>> {
        no_speed_set(&set)?;
        for &v in &speeds_kmh {
            speed(v)?;
        }
        let speeds: Vec<f64> = speeds_kmh.iter().map(|v| kmh(*v)).collect();
        let model = self.model();
        let points = py
            .detach(|| stability::scan(model, &overrides(&set), &speeds))
            .map_err(analysis_err)?;
        Ok(points
            .into_iter()
            .map(|p| {
                let l = p.least;
                let eig = p.eigenvalues.iter().map(|s| (s.re, s.im)).collect();
                (l.damping_ratio, l.frequency_hz, l.dominant, eig)
            })
            .collect())
    }

    /// The critical speed over `lo..hi` km/h, as `railvib stability --critical`: `(status,
    /// critical_speed_kmh, frequency_hz, damping_ratio, dominant, gradient)` with status
    /// `crossing`, `stable` or `unstable_from` (then the speed is the range's lower end), the
    /// gradient `(param, dV_crit/dp in km/h per SI unit)` when asked.
    #[pyo3(signature = (lo_kmh, hi_kmh, threshold, set, gradient))]
    #[allow(clippy::type_complexity)]
    fn critical_speed(
        &self,
        py: Python<'_>,
        lo_kmh: f64,
        hi_kmh: f64,
        threshold: f64,
        set: Set,
        gradient: bool,
    ) -> PyResult<(&'static str, f64, f64, f64, String, Vec<(String, f64)>)> {
        no_speed_set(&set)?;
        let (lo, hi) = (speed(lo_kmh)?, speed(hi_kmh)?);
        let model = self.model();
        let o = overrides(&set);
        let params = model.info().design_names();
        py.detach(|| -> Result<_, model_runtime::AnalysisError> {
            Ok(
                match stability::critical_speed(model, &o, (kmh(lo), kmh(hi)), threshold)? {
                    Critical::Stable => (
                        "stable",
                        f64::NAN,
                        f64::NAN,
                        f64::NAN,
                        String::new(),
                        vec![],
                    ),
                    Critical::UnstableFrom(v) => (
                        "unstable_from",
                        3.6 * v,
                        f64::NAN,
                        f64::NAN,
                        String::new(),
                        vec![],
                    ),
                    Critical::Crossing(c) => {
                        let g = if gradient {
                            let g = stability::critical_gradient(model, &o, &c, &params)?;
                            params
                                .iter()
                                .map(|p| p.to_string())
                                .zip(g.into_iter().map(|x| 3.6 * x))
                                .collect()
                        } else {
                            Vec::new()
                        };
                        let r = c.root;
                        (
                            "crossing",
                            3.6 * c.speed,
                            r.frequency_hz,
                            r.damping_ratio,
                            r.dominant,
                            g,
                        )
                    }
                },
            )
        })
        .map_err(analysis_err)
    }

    /// The design optimum, as `railvib optimize --param NAME=A:B ..`: `params` `(name, low,
    /// high)`; the objective the RMS at `output` (or `max`) over `speeds_kmh` combined by
    /// `aggregate`, or with `search` `(lo, hi)` km/h the critical speed maximised; with
    /// `constraint` (`critical_speed >= KMH`) a stability margin. Returns `(optimum,
    /// objective, evaluations, converged, critical_speed_kmh, margin_met)`.
    #[pyo3(signature = (params, output, speeds_kmh, aggregate, set, track_name, weighting, constraint, threshold, search, n_mv, along))]
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn optimize(
        &self,
        py: Python<'_>,
        params: Vec<(String, f64, f64)>,
        output: Option<String>,
        speeds_kmh: Vec<f64>,
        aggregate: &str,
        set: Set,
        track_name: &str,
        weighting: Option<&str>,
        constraint: Option<&str>,
        threshold: f64,
        search: Option<(f64, f64)>,
        n_mv: bool,
        along: Option<String>,
    ) -> PyResult<(
        Vec<(String, f64)>,
        f64,
        usize,
        bool,
        Option<f64>,
        Option<bool>,
    )> {
        no_speed_set(&set)?;
        for (name, _, _) in &params {
            if set.iter().any(|(n, _)| n == name) {
                return Err(usage(format!(
                    "`{name}` is both in params and in set: it is either varied or held"
                )));
            }
        }
        let weighting = weighting
            .map(|w| choice::<ComfortWeighting>("weighting", w))
            .transpose()?;
        if along.is_some() && !(n_mv && output.as_deref() == Some("max")) {
            return Err(usage(
                "along goes with objective=\"n_mv\" and output=\"max\" (the worst of its points)",
            ));
        }
        let target = match (search, output.as_deref()) {
            (None, output) if n_mv => Target::MeanComfort(ComfortTarget {
                point: match output {
                    None => return Err(usage("output: the floor point whose N_MV is minimised, or `max`")),
                    Some("max") => None,
                    Some(o) => Some(o.to_string()),
                },
                body: along,
                vertical: match weighting {
                    None | Some(ComfortWeighting::WbEn12299) => Weighting::WbEn12299,
                    Some(ComfortWeighting::WbIso8041) => Weighting::WbIso8041,
                    Some(_) => {
                        return Err(usage(
                            "weighting: N_MV weights z by Wb (x and y by Wd): `wb-en12299` or `wb-iso8041`",
                        ))
                    }
                },
            }),
            (Some((lo, hi)), None) => Target::CriticalSpeed(CriticalSearch {
                range: (kmh(speed(lo)?), kmh(speed(hi)?)),
                threshold,
            }),
            (Some(_), Some(_)) => {
                return Err(usage(
                    "output with the critical speed as the objective: it has no output",
                ))
            }
            (None, Some("max")) => Target::Max,
            (None, Some(o)) => Target::Output(o.to_string()),
            (None, None) => return Err(usage("output names the RMS minimised (or `max`)")),
        };
        for &v in &speeds_kmh {
            speed(v)?;
        }
        let aggregate = match aggregate {
            "max" => Aggregate::Max,
            "mean" => Aggregate::Mean,
            a => return Err(usage(format!("aggregate `{a}`: `max` or `mean`"))),
        };
        let margin = constraint
            .map(|c| request::stability_margin(c).map_err(py_err))
            .transpose()?
            .map(|v| StabilityMargin::at_least(kmh(v), threshold));
        let track = track(track_name)?;
        let design = Design {
            model: self.model(),
            base: set,
            params,
            target,
            speeds: speeds_kmh.iter().map(|v| kmh(*v)).collect(),
            aggregate,
            track: &track,
            opts: RmsOptions {
                weighting: weighting.filter(|_| !n_mv).map(ComfortWeighting::weighting),
                ..RmsOptions::default()
            },
            margin,
        };
        let o = py
            .detach(|| design.optimise(&|_| {}))
            .map_err(analysis_err)?;
        Ok((
            o.optimum,
            o.objective,
            o.evaluations,
            o.converged,
            o.critical_speed.map(|v| 3.6 * v),
            o.margin_met,
        ))
    }
}

/// The stability analyses take their speeds from their arguments.
fn no_speed_set(set: &Set) -> PyResult<()> {
    if set.iter().any(|(n, _)| n == model_runtime::SPEED) {
        return Err(usage(
            "set speed: give the speeds as the analysis's arguments",
        ));
    }
    Ok(())
}

/// A compiled model by name (`rigid`, `flexible`, every registered one) or a vehicle file.
#[pyfunction]
fn load(name_or_path: &str) -> PyResult<NativeModel> {
    request::model(name_or_path)
        .map(|inner| NativeModel { inner })
        .map_err(py_err)
}

/// The package's version (the crate's, as `railvib --version` prints it).
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// The names of the compiled models.
#[pyfunction]
fn models() -> Vec<&'static str> {
    railvib::models::names()
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativeModel>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add("ModelError", m.py().get_type::<ModelError>())?;
    m.add("AnalysisError", m.py().get_type::<AnalysisError>())?;
    Ok(())
}
