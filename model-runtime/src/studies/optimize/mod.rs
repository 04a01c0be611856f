//! Optimisation. One parameter ([`minimise`]): the value in a range minimising one output's
//! RMS, bracketed on a grid (so a false local minimum of a coarse start is avoided) then
//! refined by golden section search. Several ([`design`]): exact gradients and a projected
//! quasi-Newton method ([`projected`]) from the best points of a coarse grid.

pub mod comfort_target;
pub mod design;
pub mod margin;
pub mod projected;

use rayon::prelude::*;

use crate::frequency::rms::RmsOptions;
use crate::ground::error::{check_speed, AnalysisError};
use crate::spectra::track::Track;
use crate::studies::analysis::Prepared;
use crate::system::model::Model;

/// The minimiser found.
#[derive(Debug, Clone, PartialEq)]
pub struct Optimum {
    /// Value of the parameter.
    pub value: f64,
    /// RMS of the output there.
    pub rms: f64,
    /// True when the minimum is at an end of the range (the true optimum may lie beyond).
    pub at_bound: bool,
    /// RMS evaluations used.
    pub evaluations: usize,
}

/// Minimises the RMS of `output` over `param` in `[lo, hi]` at speed `v` (m/s), to a
/// parameter tolerance of `1e-6 (hi - lo)`.
#[allow(clippy::too_many_arguments)]
pub fn minimise(
    model: &dyn Model,
    base: &[(&str, f64)],
    param: &str,
    (lo, hi): (f64, f64),
    output: &str,
    v: f64,
    track: &dyn Track,
    opts: &RmsOptions,
) -> Result<Optimum, AnalysisError> {
    check_speed(v)?;
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(AnalysisError::out_of_range(
            "range",
            format!("{lo}:{hi}"),
            "finite low < high",
        ));
    }
    let out = model.info().output_index(output)?;
    let eval = |x: f64| -> Result<f64, AnalysisError> {
        let mut set = base.to_vec();
        set.push((param, x));
        let p = Prepared::at_speed(model, &set, v)?;
        Ok(p.rms(track, v, opts)?.rms[out])
    };
    let n = 24;
    let grid: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    let values: Vec<f64> = grid
        .par_iter()
        .map(|&x| eval(x))
        .collect::<Result<_, _>>()?;
    let best = (0..=n)
        .min_by(|&a, &b| values[a].total_cmp(&values[b]))
        .unwrap_or(0);
    let (mut a, mut b) = (grid[best.saturating_sub(1)], grid[(best + 1).min(n)]);
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - phi * (b - a);
    let mut d = a + phi * (b - a);
    let (mut fc, mut fd) = (eval(c)?, eval(d)?);
    let mut evaluations = n + 3;
    while (b - a) > 1e-6 * (hi - lo) {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - phi * (b - a);
            fc = eval(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + phi * (b - a);
            fd = eval(d)?;
        }
        evaluations += 1;
    }
    let (mut value, mut rms) = if fc < fd { (c, fc) } else { (d, fd) };
    if values[best] < rms {
        value = grid[best];
        rms = values[best];
    }
    let at_bound = (value - lo).abs() <= 1e-6 * (hi - lo) || (hi - value).abs() <= 1e-6 * (hi - lo);
    Ok(Optimum {
        value,
        rms,
        at_bound,
        evaluations,
    })
}
