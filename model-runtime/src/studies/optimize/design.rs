//! Multi-parameter design optimisation: the parameters in a box that minimise an RMS (plain
//! or weighted) at one output or the largest over the outputs, or EN 12299's N_MV at a floor
//! point or the worst of them ([`super::comfort_target`]), at one speed or aggregated
//! over several (the largest or the mean). Exact gradients ([`Prepared::rms_gradient`]) drive
//! a projected quasi-Newton method ([`super::projected`]) from the best points of a coarse
//! grid, so that a local minimum of the start does not end the search.
//!
//! A largest value is not smooth where two terms tie, which is where minimax optima lie. It is
//! replaced by the smooth maximum `t ln sum_i exp(f_i / t)` (above the largest by at most
//! `t ln n`), minimised for a decreasing temperature `t = tau F0` (`tau` = 1e-2 .. 1e-6 of the
//! start's objective `F0`), each stage from the last; the objective reported is the true
//! largest at the point reached.

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use super::comfort_target::ComfortTarget;
use super::margin::{infeasible, CriticalSearch, Lagrangian, StabilityMargin, MET, OUTER};
use super::projected::{self, Tolerances};
use crate::frequency::rms::{RmsMethod, RmsOptions};
use crate::ground::error::{check_speed, AnalysisError};
use crate::spectra::track::Track;
use crate::studies::analysis::Prepared;
use crate::studies::comfort::Percentile;
use crate::system::model::Model;

/// What is minimised at each speed, or maximised once.
#[derive(Debug, Clone, PartialEq)]
pub enum Target {
    /// The RMS of this output.
    Output(String),
    /// The largest RMS over the outputs.
    Max,
    /// The critical speed, maximised (the design's speeds are not used).
    CriticalSpeed(CriticalSearch),
    /// EN 12299's N_MV at a floor point or the worst of them, by the exact percentiles.
    MeanComfort(ComfortTarget),
}

/// How the speeds' values combine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Aggregate {
    /// The largest (a design for the worst speed).
    Max,
    /// The mean (a design for the range on average).
    Mean,
}

/// A design problem.
pub struct Design<'a> {
    /// The model.
    pub model: &'a dyn Model,
    /// Parameters set and held (NAME, value).
    pub base: Vec<(String, f64)>,
    /// The design parameters (NAME, low, high), primary ones.
    pub params: Vec<(String, f64, f64)>,
    /// What is minimised at each speed.
    pub target: Target,
    /// Speeds (m/s).
    pub speeds: Vec<f64>,
    /// How the speeds combine.
    pub aggregate: Aggregate,
    /// The track.
    pub track: &'a dyn Track,
    /// RMS options (method, weighting, band).
    pub opts: RmsOptions,
    /// A stability margin the optimum must meet.
    pub margin: Option<StabilityMargin>,
}

/// The optimum found.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignOptimum {
    /// Each design parameter's value (in the order given).
    pub optimum: Vec<(String, f64)>,
    /// The objective there (the true largest or mean, not smoothed).
    pub objective: f64,
    /// Objective evaluations (each over every speed): the grid's and the local searches'.
    pub evaluations: usize,
    /// Whether the last local search met its first-order tolerance.
    pub converged: bool,
    /// For each parameter, whether it ended at a bound.
    pub at_bound: Vec<bool>,
    /// How the gradients were obtained.
    pub gradient_method: RmsMethod,
    /// The critical speed at the optimum (m/s), with a margin or as the objective: `None`
    /// when stable over the whole search.
    pub critical_speed: Option<f64>,
    /// With a margin: whether the optimum meets it (to 1e-9 relative).
    pub margin_met: Option<bool>,
}

/// Points of the coarse grid at most (a full grid, or a Halton sample above this).
const GRID_POINTS: usize = 256;

/// Points per axis of a full grid at most (a single parameter's).
const GRID_PER_AXIS: usize = 25;

/// Local searches, from the best distinct grid points.
const STARTS: usize = 3;

/// The smoothing stages of a largest value (temperature relative to the start's objective).
const TEMPERATURES: [f64; 5] = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6];

impl<'a> Design<'a> {
    /// Checks the speeds, the bounds, the names and the target.
    pub fn validate(&self) -> Result<(), AnalysisError> {
        self.opts.validate()?;
        let critical = matches!(self.target, Target::CriticalSpeed(_));
        if let Some(m) = &self.margin {
            check_speed(m.min_speed)?;
        }
        if let Target::CriticalSpeed(c) = &self.target {
            check_speed(c.range.0)?;
            check_speed(c.range.1)?;
        }
        if self.speeds.is_empty() && !critical {
            return Err(AnalysisError::out_of_range(
                "speeds",
                "none",
                "at least one",
            ));
        }
        for &v in &self.speeds {
            check_speed(v)?;
        }
        if (critical || self.margin.is_some()) && self.model.info().wheelsets.is_empty() {
            return Err(AnalysisError::NoWheelsets {
                model: self.model.info().name.clone(),
            });
        }
        if self.params.is_empty() {
            return Err(AnalysisError::out_of_range(
                "design parameters",
                "none",
                "at least one",
            ));
        }
        let info = self.model.info();
        let primaries = info.primary_names();
        for (name, lo, hi) in &self.params {
            if !primaries.contains(&name.as_str()) {
                return Err(AnalysisError::Param(model_frontend::ValueError::Unknown {
                    name: name.clone(),
                    valid: primaries.iter().map(|p| p.to_string()).collect(),
                }));
            }
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(AnalysisError::out_of_range(
                    "range",
                    format!("{name}={lo}:{hi}"),
                    "finite low < high",
                ));
            }
        }
        if let Target::Output(o) = &self.target {
            info.output_index(o)?;
        }
        Ok(())
    }

    /// The parameter set at `x` (the held ones, then the design's).
    fn set<'s>(&'s self, x: &[f64]) -> Vec<(&'s str, f64)> {
        let mut set: Vec<(&str, f64)> = self.base.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        set.extend(
            self.params
                .iter()
                .zip(x)
                .map(|((n, _, _), v)| (n.as_str(), *v)),
        );
        set
    }

    /// The outputs the target reads.
    fn outputs(&self) -> Result<Vec<usize>, AnalysisError> {
        let info = self.model.info();
        Ok(match &self.target {
            Target::Output(o) => vec![info.output_index(o)?],
            Target::Max => (0..info.outputs.len()).collect(),
            Target::CriticalSpeed(_) | Target::MeanComfort(_) => Vec::new(),
        })
    }

    /// The objective at `x` (parameter values): the target at each speed, aggregated, as
    /// `Prepared::rms` gives each RMS.
    pub fn objective(&self, x: &[f64]) -> Result<f64, AnalysisError> {
        self.objective_by(x, Percentile::Exact)
    }

    /// [`Self::objective`], N_MV's percentiles by `percentile`.
    fn objective_by(&self, x: &[f64], percentile: Percentile) -> Result<f64, AnalysisError> {
        let outputs = self.outputs()?;
        let set = self.set(x);
        if let Target::CriticalSpeed(c) = &self.target {
            return Ok(c
                .at(self.model, &set, &[])?
                .map_or(f64::INFINITY, |at| -at.speed));
        }
        let shared = self.shared(&set)?;
        let per_speed = self
            .speeds
            .iter()
            .map(|&v| {
                let own;
                let p = match &shared {
                    Some(p) => p,
                    None => {
                        own = Prepared::at_speed(self.model, &set, v)?;
                        &own
                    }
                };
                if let Target::MeanComfort(c) = &self.target {
                    let values = c.values(p, self.track, v, percentile)?;
                    return Ok(values.into_iter().fold(f64::NEG_INFINITY, f64::max));
                }
                let r = p.rms(self.track, v, &self.opts)?;
                Ok(outputs
                    .iter()
                    .map(|&o| r.rms[o])
                    .fold(f64::NEG_INFINITY, f64::max))
            })
            .collect::<Result<Vec<f64>, AnalysisError>>()?;
        Ok(self.combine(&per_speed))
    }

    /// The vehicle at `set`, shared by every speed; `None` when its matrices depend on the
    /// speed (each speed builds its own).
    fn shared(&self, set: &[(&str, f64)]) -> Result<Option<Prepared<'a>>, AnalysisError> {
        if self.model.info().depends_on_speed() {
            return Ok(None);
        }
        Prepared::new(self.model, set).map(Some)
    }

    /// The speeds' values aggregated (the true largest or the mean, in speed order).
    fn combine(&self, per_speed: &[f64]) -> f64 {
        match self.aggregate {
            Aggregate::Max => per_speed.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            Aggregate::Mean => per_speed.iter().sum::<f64>() / per_speed.len() as f64,
        }
    }

    /// The smoothed objective at `x` for temperature `t` (0: exact, for a smooth target) and
    /// its gradient in the parameters, with the gradients' method.
    fn smoothed(&self, x: &[f64], t: f64) -> Result<(f64, Vec<f64>, RmsMethod), AnalysisError> {
        let outputs = self.outputs()?;
        let names: Vec<&str> = self.params.iter().map(|(n, _, _)| n.as_str()).collect();
        let set = self.set(x);
        if let Target::CriticalSpeed(c) = &self.target {
            return Ok(match c.at(self.model, &set, &names)? {
                Some(at) => (
                    -at.speed,
                    at.gradient.iter().map(|g| -g).collect(),
                    RmsMethod::Exact,
                ),
                None => (f64::INFINITY, vec![0.0; names.len()], RmsMethod::Exact),
            });
        }
        let shared = self.shared(&set)?;
        if let Target::MeanComfort(c) = &self.target {
            let per_speed = self
                .speeds
                .par_iter()
                .map(|&v| {
                    let (values, grads) = match &shared {
                        Some(p) => c.gradients(p, self.track, v, &names)?,
                        None => {
                            let p = Prepared::at_speed(self.model, &set, v)?;
                            c.gradients(&p, self.track, v, &names)?
                        }
                    };
                    Ok(smooth_max(&values, &grads, t))
                })
                .collect::<Result<Vec<_>, AnalysisError>>()?;
            let (f, g) = self.aggregate_smoothed(per_speed, t);
            return Ok((f, g, RmsMethod::Exact));
        }
        let grads = self
            .speeds
            .par_iter()
            .map(|&v| match &shared {
                Some(p) => p.rms_gradient(self.track, v, &self.opts, &names),
                None => Prepared::at_speed(self.model, &set, v)?
                    .rms_gradient(self.track, v, &self.opts, &names),
            })
            .collect::<Result<Vec<_>, AnalysisError>>()?;
        let np = names.len();
        let method = grads
            .iter()
            .map(|g| g.method)
            .find(|m| *m != RmsMethod::Exact)
            .unwrap_or(RmsMethod::Exact);
        // Each speed's target (smooth maximum over the outputs) and its gradient.
        let per_speed: Vec<(f64, Vec<f64>)> = grads
            .iter()
            .map(|g| {
                let values: Vec<f64> = outputs.iter().map(|&o| g.rms[o]).collect();
                let dvalues: Vec<Vec<f64>> = outputs
                    .iter()
                    .map(|&o| (0..np).map(|k| g.gradient[k][o]).collect())
                    .collect();
                smooth_max(&values, &dvalues, t)
            })
            .collect();
        let (f, g) = self.aggregate_smoothed(per_speed, t);
        Ok((f, g, method))
    }

    /// The speeds' (value, gradient) combined: the smooth maximum at temperature `t`, or the
    /// mean.
    fn aggregate_smoothed(&self, per_speed: Vec<(f64, Vec<f64>)>, t: f64) -> (f64, Vec<f64>) {
        let np = self.params.len();
        let (values, dvalues): (Vec<f64>, Vec<Vec<f64>>) = per_speed.into_iter().unzip();
        match self.aggregate {
            Aggregate::Max => smooth_max(&values, &dvalues, t),
            Aggregate::Mean => {
                let n = values.len() as f64;
                let f = values.iter().sum::<f64>() / n;
                let g = (0..np)
                    .map(|k| dvalues.iter().map(|d| d[k]).sum::<f64>() / n)
                    .collect();
                (f, g)
            }
        }
    }

    /// Whether a largest value over several terms is taken (and so smoothed).
    fn takes_max(&self) -> bool {
        let several_outputs = match &self.target {
            Target::Max => self.model.info().outputs.len() > 1,
            Target::MeanComfort(c) => c.point.is_none(),
            _ => false,
        };
        let several_speeds = self.aggregate == Aggregate::Max && self.speeds.len() > 1;
        several_outputs || several_speeds
    }

    /// The coarse grid in the unit box: a full grid of `per_axis^n <= GRID_POINTS` points with
    /// 3 to `GRID_PER_AXIS` per axis, else a Halton sample of `GRID_POINTS` points.
    fn grid(&self) -> Vec<Vec<f64>> {
        let n = self.params.len();
        let per_axis = (1..=GRID_PER_AXIS)
            .take_while(|k: &usize| k.checked_pow(n as u32).is_some_and(|t| t <= GRID_POINTS))
            .last()
            .unwrap_or(1);
        if per_axis >= 3 {
            let total = per_axis.pow(n as u32);
            return (0..total)
                .map(|mut i| {
                    (0..n)
                        .map(|_| {
                            let k = i % per_axis;
                            i /= per_axis;
                            k as f64 / (per_axis - 1) as f64
                        })
                        .collect()
                })
                .collect();
        }
        (1..=GRID_POINTS)
            .map(|i| {
                (0..n)
                    .map(|d| halton(i, PRIMES[d % PRIMES.len()]))
                    .collect()
            })
            .collect()
    }

    fn to_x(&self, u: &[f64]) -> Vec<f64> {
        self.params
            .iter()
            .zip(u)
            .map(|((_, lo, hi), ui)| lo + ui * (hi - lo))
            .collect()
    }

    /// Runs the search; `progress(fraction)` is called as it goes (from worker threads too).
    pub fn optimise(
        &self,
        progress: &(dyn Fn(f64) + Sync),
    ) -> Result<DesignOptimum, AnalysisError> {
        self.validate()?;
        let grid = self.grid();
        let done = AtomicUsize::new(0);
        let total_grid = grid.len();
        // Half the bar for the grid, half for the local searches. The grid only ranks the
        // starts: N_MV's percentiles there are the bandwidth's (within 2 % of the exact).
        let values = grid
            .par_iter()
            .map(|u| {
                let f = match self.objective_by(&self.to_x(u), Percentile::Bandwidth) {
                    Err(e) if infeasible(&e) => Ok(f64::INFINITY),
                    f => f,
                };
                let k = done.fetch_add(1, Ordering::Relaxed) + 1;
                progress(0.5 * k as f64 / total_grid as f64);
                f
            })
            .collect::<Result<Vec<f64>, AnalysisError>>()?;
        let mut order: Vec<usize> = (0..grid.len()).collect();
        order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
        let starts: Vec<usize> = order
            .into_iter()
            .take(STARTS)
            .filter(|&i| values[i].is_finite())
            .collect();
        if starts.is_empty() {
            return Err(AnalysisError::out_of_range(
                "design box",
                "every point of its coarse grid",
                "a box holding a stable design (at every point of the grid the vehicle is \
                 unstable or its response unbounded at the speeds)",
            ));
        }
        let mut evaluations = total_grid;
        let f0 = values[starts[0]].abs().max(f64::MIN_POSITIVE);
        let stages: &[f64] = if self.takes_max() {
            &TEMPERATURES
        } else {
            &[0.0]
        };
        // The gradients' method (exact, or by quadrature to `rel_tol`) sets how closely the
        // first-order conditions can be met.
        let (_, _, method) = self.smoothed(&self.to_x(&grid[starts[0]]), 0.0)?;
        evaluations += 1;
        // N_MV's percentiles are converged to 1e-6 (their nodes may change between points):
        // first-order conditions tighter than that are noise.
        let tol = Tolerances {
            gradient: if matches!(self.target, Target::MeanComfort(_)) {
                crate::studies::percentile::PERCENTILE_TOLERANCE
            } else if method == RmsMethod::Exact {
                1e-10
            } else {
                10.0 * self.opts.rel_tol
            },
            iterations: 200,
        };
        let names: Vec<&str> = self.params.iter().map(|(n, _, _)| n.as_str()).collect();
        // (u, objective, converged, the margin's violation)
        let mut best: Option<(Vec<f64>, f64, bool, f64)> = None;
        for (i, &start) in starts.iter().enumerate() {
            let mut u = grid[start].clone();
            let mut converged = false;
            let mut lagrangian = Lagrangian::default();
            let mut before = f64::INFINITY;
            let mut violation = 0.0;
            let outer = if self.margin.is_some() { OUTER } else { 1 };
            for round in 0..outer {
                // The smoothing stages once; the multiplier's rounds at the last temperature.
                let now = if round == 0 {
                    stages
                } else {
                    &stages[stages.len() - 1..]
                };
                for &tau in now {
                    let t = tau * f0;
                    let mut eval = |u: &[f64]| -> Result<(f64, Vec<f64>), AnalysisError> {
                        let x = self.to_x(u);
                        let unstable = Ok((f64::INFINITY, vec![0.0; u.len()]));
                        let (f, mut g) = match self.smoothed(&x, t) {
                            Ok((f, g, _)) => (f, g),
                            Err(e) if infeasible(&e) => return unstable,
                            Err(e) => return Err(e),
                        };
                        let mut f = f / f0;
                        g.iter_mut().for_each(|gk| *gk /= f0);
                        if let Some(m) = &self.margin {
                            let Some(at) = m.search.at(self.model, &self.set(&x), &names)? else {
                                return unstable;
                            };
                            let (v, dv) = m.violation(&at);
                            let (p, dp) = lagrangian.penalty(v);
                            f += p;
                            g.iter_mut().zip(&dv).for_each(|(gk, d)| *gk += dp * d);
                        }
                        let gu = g
                            .iter()
                            .zip(&self.params)
                            .map(|(gk, (_, lo, hi))| gk * (hi - lo))
                            .collect();
                        Ok((f, gu))
                    };
                    let local = projected::minimise(&mut eval, &u, tol)?;
                    evaluations += local.evaluations;
                    u = local.u;
                    converged = local.converged;
                }
                let Some(m) = &self.margin else {
                    break;
                };
                violation = match m.search.at(self.model, &self.set(&self.to_x(&u)), &[])? {
                    Some(at) => m.violation(&at).0,
                    None => f64::INFINITY,
                };
                if violation <= MET {
                    break;
                }
                lagrangian.update(violation, before);
                before = violation;
            }
            if let Some(m) = &self.margin {
                // The multiplier's rounds end just outside the margin: Newton steps on the
                // violation alone, projected into the box, restore it.
                for _ in 0..3 {
                    if violation <= 0.0 || !violation.is_finite() {
                        break;
                    }
                    let x = self.to_x(&u);
                    let Some(at) = m.search.at(self.model, &self.set(&x), &names)? else {
                        break;
                    };
                    let (v, dv) = m.violation(&at);
                    let du: Vec<f64> = dv
                        .iter()
                        .zip(&self.params)
                        .map(|(d, (_, lo, hi))| d * (hi - lo))
                        .collect();
                    let norm: f64 = du.iter().map(|d| d * d).sum();
                    if norm == 0.0 {
                        break;
                    }
                    let step = (v + 1e-10) / norm;
                    u.iter_mut()
                        .zip(&du)
                        .for_each(|(ui, d)| *ui = (*ui - step * d).clamp(0.0, 1.0));
                    evaluations += 1;
                    violation = match m.search.at(self.model, &self.set(&self.to_x(&u)), &[])? {
                        Some(at) => m.violation(&at).0,
                        None => f64::INFINITY,
                    };
                }
            }
            let f = self.objective(&self.to_x(&u))?;
            evaluations += 1;
            // A point that meets the margin beats one that does not; then the lower objective.
            let key = |f: f64, v: f64| (v > MET, if v > MET { v } else { f });
            let better = best.as_ref().map_or(true, |(_, fb, _, vb)| {
                key(f, violation).partial_cmp(&key(*fb, *vb)) == Some(std::cmp::Ordering::Less)
            });
            if better {
                best = Some((u, f, converged, violation));
            }
            progress(0.5 + 0.5 * (i + 1) as f64 / starts.len() as f64);
        }
        let (u, objective, converged, violation) = best.expect("at least one start");
        let x = self.to_x(&u);
        let critical = match (&self.target, &self.margin) {
            (Target::CriticalSpeed(c), _) => c.at(self.model, &self.set(&x), &[])?,
            (_, Some(m)) => m.search.at(self.model, &self.set(&x), &[])?,
            _ => None,
        };
        Ok(DesignOptimum {
            optimum: self
                .params
                .iter()
                .zip(&x)
                .map(|((n, _, _), v)| (n.clone(), *v))
                .collect(),
            objective,
            evaluations,
            converged,
            at_bound: u.iter().map(|&ui| ui == 0.0 || ui == 1.0).collect(),
            gradient_method: method,
            critical_speed: critical.filter(|c| c.found).map(|c| c.speed),
            margin_met: self.margin.map(|_| violation <= MET),
        })
    }
}

/// `t ln sum exp(f_i / t)` (stably) and its gradient `sum_i w_i df_i` with the softmax
/// weights `w_i`; the plain largest (and its gradient) for `t = 0` or one term.
fn smooth_max(values: &[f64], grads: &[Vec<f64>], t: f64) -> (f64, Vec<f64>) {
    let (top, imax) =
        values.iter().enumerate().fold(
            (f64::NEG_INFINITY, 0),
            |(m, i), (j, &v)| if v > m { (v, j) } else { (m, i) },
        );
    if values.len() == 1 || t == 0.0 {
        return (top, grads[imax].clone());
    }
    let e: Vec<f64> = values.iter().map(|v| ((v - top) / t).exp()).collect();
    let sum: f64 = e.iter().sum();
    let np = grads[0].len();
    let g = (0..np)
        .map(|k| e.iter().zip(grads).map(|(w, d)| w * d[k]).sum::<f64>() / sum)
        .collect();
    (top + t * sum.ln(), g)
}

const PRIMES: [usize; 24] = [
    2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71, 73, 79, 83, 89,
];

/// The `i`-th element of the van der Corput sequence in base `b`.
fn halton(mut i: usize, b: usize) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= b as f64;
        r += f * (i % b) as f64;
        i /= b;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_smooth_maximum_bounds_the_largest_and_differentiates() {
        let values = [1.0, 1.02, 0.5];
        let grads = vec![vec![1.0, 0.0], vec![0.0, 1.0], vec![5.0, 5.0]];
        for t in [1e-2, 1e-4] {
            let (f, g) = smooth_max(&values, &grads, t);
            assert!(f >= 1.02 && f <= 1.02 + t * 3f64.ln(), "{f}");
            // Central differences along each term at h and h/2 (h = t / 100: the function
            // varies on the scale t), Richardson-extrapolated; the weights they give are the
            // softmax's, and the gradient is the terms' gradients so weighted (measured: 2e-10
            // at t = 1e-4, the rounding of f over h).
            let central = |i: usize, h: f64| {
                let (mut up, mut down) = (values, values);
                up[i] += h;
                down[i] -= h;
                (smooth_max(&up, &grads, t).0 - smooth_max(&down, &grads, t).0) / (2.0 * h)
            };
            let e: Vec<f64> = values.iter().map(|v| ((v - 1.02) / t).exp()).collect();
            let mut weighted = [0.0; 2];
            for i in 0..values.len() {
                let h = 1e-2 * t;
                let weight = (4.0 * central(i, 0.5 * h) - central(i, h)) / 3.0;
                let w_exact = e[i] / e.iter().sum::<f64>();
                assert!((weight - w_exact).abs() < 1e-9, "{weight} vs {w_exact}");
                for (k, gk) in grads[i].iter().enumerate() {
                    weighted[k] += weight * gk;
                }
            }
            for (a, b) in g.iter().zip(&weighted) {
                assert!((a - b).abs() < 1e-9, "{g:?} vs {weighted:?}");
            }
        }
        assert_eq!(smooth_max(&values, &grads, 0.0), (1.02, vec![0.0, 1.0]));
    }

    #[test]
    fn halton_points_fill_the_unit_interval() {
        let xs: Vec<f64> = (1..=7).map(|i| halton(i, 2)).collect();
        assert_eq!(xs, [0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875]);
    }
}
