//! Running stability on the wheelsets (the least damped root over speed, the critical speed
//! and its gradient) and the design optimisation, as `railvib stability` and `railvib
//! optimize` compute them.

use model_runtime::optimize::comfort_target::ComfortTarget;
use model_runtime::optimize::design::{Aggregate, Design, Target};
use model_runtime::optimize::margin::{CriticalSearch, StabilityMargin};
use model_runtime::stability::{self, Critical};
use model_runtime::{kmh, RmsOptions, Weighting};
use pyo3::prelude::*;
use railvib::request::{self, ComfortWeighting};

use crate::args::{no_speed_set, overrides, speed, NativeTrack, Set};
use crate::errors::{analysis_err, choice, py_err, usage};
use crate::model::NativeModel;

#[pymethods]
impl NativeModel {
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
    #[pyo3(signature = (params, output, speeds_kmh, aggregate, set, track, weighting, constraint, threshold, search, n_mv, along))]
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn optimize(
        &self,
        py: Python<'_>,
        params: Vec<(String, f64, f64)>,
        output: Option<String>,
        speeds_kmh: Vec<f64>,
        aggregate: &str,
        set: Set,
        track: &NativeTrack,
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
        let track = &track.inner;
        let design = Design {
            model: self.model(),
            base: set,
            params,
            target,
            speeds: speeds_kmh.iter().map(|v| kmh(*v)).collect(),
            aggregate,
            track,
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
