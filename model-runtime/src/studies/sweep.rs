//! Sweeps over speed and over parameters by name (grids of any dimension), on all cores,
//! and the critical point (output with the largest RMS).

use rayon::prelude::*;

use crate::frequency::rms::{RmsOptions, RmsResult};
use crate::ground::error::{check_speed, AnalysisError, SweepProblem};
use crate::spectra::track::Track;
use crate::studies::analysis::Prepared;
use crate::system::model::Model;

/// What one axis of a sweep varies.
#[derive(Debug, Clone, PartialEq)]
pub enum Axis {
    /// Speed (m/s).
    Speed(Vec<f64>),
    /// A primary parameter by name.
    Param(String, Vec<f64>),
}

impl Axis {
    fn values(&self) -> &[f64] {
        match self {
            Axis::Speed(v) | Axis::Param(_, v) => v,
        }
    }
}

/// One point of a sweep and its result.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// The value of each axis at this point.
    pub coords: Vec<f64>,
    /// Speed used (m/s).
    pub speed: f64,
    /// RMS of every output.
    pub result: RmsResult,
}

/// RMS over the cartesian product of `axes` (row-major: the last axis varies fastest).
/// `speed` is used when no axis is a speed; `base` overrides apply everywhere. Each parameter
/// set is built, checked and decomposed into modes once and shared by all its speeds (at each
/// point, for a model whose matrices depend on the speed).
pub fn sweep(
    model: &dyn Model,
    base: &[(&str, f64)],
    axes: &[Axis],
    speed: Option<f64>,
    track: &dyn Track,
    opts: &RmsOptions,
) -> Result<Vec<SweepPoint>, AnalysisError> {
    sweep_with_progress(model, base, axes, speed, track, opts, &|_| {})
}

/// [`sweep`], calling `progress` with the fraction of points done (from the threads that
/// compute them) as they finish.
pub fn sweep_with_progress(
    model: &dyn Model,
    base: &[(&str, f64)],
    axes: &[Axis],
    speed: Option<f64>,
    track: &dyn Track,
    opts: &RmsOptions,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<Vec<SweepPoint>, AnalysisError> {
    let speed_axes = axes.iter().filter(|a| matches!(a, Axis::Speed(_))).count();
    if speed_axes > 1 {
        return Err(AnalysisError::BadSweep(SweepProblem::TwoSpeedAxes));
    }
    if speed_axes == 0 && speed.is_none() {
        return Err(AnalysisError::BadSweep(SweepProblem::NoSpeed));
    }
    if let Some(v) = speed {
        check_speed(v)?;
    }
    for a in axes {
        if matches!(a, Axis::Param(n, _) if n == model_frontend::ir::SPEED) {
            return Err(AnalysisError::BadSweep(SweepProblem::SpeedAsParameter));
        }
        if a.values().is_empty() {
            return Err(AnalysisError::BadSweep(SweepProblem::EmptyAxis));
        }
        if let Axis::Speed(vs) = a {
            for v in vs {
                check_speed(*v)?;
            }
        }
    }
    // Parameter combinations (outer), speeds (inner).
    let param_axes: Vec<(usize, &str, &[f64])> = axes
        .iter()
        .enumerate()
        .filter_map(|(i, a)| match a {
            Axis::Param(n, v) => Some((i, n.as_str(), v.as_slice())),
            Axis::Speed(_) => None,
        })
        .collect();
    let combos = cartesian(
        &param_axes
            .iter()
            .map(|(_, _, v)| v.len())
            .collect::<Vec<_>>(),
    );
    let sets: Vec<Vec<(&str, f64)>> = combos
        .iter()
        .map(|idx| {
            let mut set: Vec<(&str, f64)> = base.to_vec();
            for (k, (_, name, values)) in param_axes.iter().enumerate() {
                set.push((name, values[idx[k]]));
            }
            set
        })
        .collect();
    // A model whose matrices depend on the speed is built at each point instead.
    let by_speed = model.info().depends_on_speed();
    let prepared: Vec<Prepared> = if by_speed {
        Vec::new()
    } else {
        sets.par_iter()
            .map(|set| Prepared::new(model, set))
            .collect::<Result<_, _>>()?
    };
    let all = cartesian(&axes.iter().map(|a| a.values().len()).collect::<Vec<_>>());
    let positions: Vec<usize> = param_axes.iter().map(|(i, _, _)| *i).collect();
    let stride: Vec<usize> = {
        let lens: Vec<usize> = param_axes.iter().map(|(_, _, v)| v.len()).collect();
        let mut s = vec![1; lens.len()];
        for k in (0..lens.len().saturating_sub(1)).rev() {
            s[k] = s[k + 1] * lens[k + 1];
        }
        s
    };
    let done = std::sync::atomic::AtomicUsize::new(0);
    let count = all.len() as f64;
    all.par_iter()
        .map(|idx| {
            let combo: usize = positions
                .iter()
                .zip(&stride)
                .map(|(&p, &s)| idx[p] * s)
                .sum();
            let v = axes
                .iter()
                .zip(idx)
                .find_map(|(a, &i)| match a {
                    Axis::Speed(vs) => Some(vs[i]),
                    Axis::Param(..) => None,
                })
                .or(speed)
                .unwrap_or(f64::NAN);
            let coords = axes.iter().zip(idx).map(|(a, &i)| a.values()[i]).collect();
            let result = if by_speed {
                Prepared::at_speed(model, &sets[combo], v)?.rms(track, v, opts)?
            } else {
                prepared[combo].rms(track, v, opts)?
            };
            let finished = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(finished as f64 / count);
            Ok(SweepPoint {
                coords,
                speed: v,
                result,
            })
        })
        .collect()
}

/// RMS at each speed (m/s) of one parameter set.
pub fn speed_sweep(
    model: &dyn Model,
    base: &[(&str, f64)],
    speeds: &[f64],
    track: &dyn Track,
    opts: &RmsOptions,
) -> Result<Vec<RmsResult>, AnalysisError> {
    let pts = sweep(
        model,
        base,
        &[Axis::Speed(speeds.to_vec())],
        None,
        track,
        opts,
    )?;
    Ok(pts.into_iter().map(|p| p.result).collect())
}

/// RMS at each value of parameter `name`, at speed `v` (m/s).
pub fn param_sweep(
    model: &dyn Model,
    base: &[(&str, f64)],
    name: &str,
    values: &[f64],
    v: f64,
    track: &dyn Track,
    opts: &RmsOptions,
) -> Result<Vec<RmsResult>, AnalysisError> {
    let pts = sweep(
        model,
        base,
        &[Axis::Param(name.to_string(), values.to_vec())],
        Some(v),
        track,
        opts,
    )?;
    Ok(pts.into_iter().map(|p| p.result).collect())
}

/// The critical point: index of the output with the largest RMS in `rms` (one value per
/// output, e.g. [`RmsResult::rms`]); the last of equal ones, 0 when empty.
pub fn critical_point(rms: &[f64]) -> usize {
    (0..rms.len())
        .max_by(|&a, &b| rms[a].total_cmp(&rms[b]))
        .unwrap_or(0)
}

/// All index tuples of a grid with the given lengths, last index fastest.
fn cartesian(lens: &[usize]) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    for &n in lens {
        out = out
            .into_iter()
            .flat_map(|prefix| {
                (0..n).map(move |i| {
                    let mut p = prefix.clone();
                    p.push(i);
                    p
                })
            })
            .collect();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::cartesian;

    #[test]
    fn cartesian_is_row_major() {
        assert_eq!(cartesian(&[2, 3]).len(), 6);
        assert_eq!(cartesian(&[2, 3])[4], vec![1, 1]);
        assert_eq!(cartesian(&[]), vec![Vec::<usize>::new()]);
    }
}
