//! Exact gradients of the 95th percentiles of 5-s RMS values ([`crate::percentile`]) and of
//! N_MV at floor points, with respect to primary parameters.
//!
//! The chain: each output's weighted PSD `Gw = G W |y|^2` moves by
//! `dGw = G W 2 Re(conj(y) dy)` ([`crate::sensitivity`]'s response derivative) on the same
//! frequency grid; the covariance's lags by the same FFT; the Nystrom eigenvalues by
//! `dl_k = v_k^T dA v_k`; the mean square's quantile by Imhof's integral differentiated along
//! `dl` ([`crate::mean_square_derivative`]); `a_P95 = sqrt(q95)`. N_MV's derivative follows
//! from `N_MV = 6 sqrt(sum_d a_P95,d^2)`. The derivative is that of the converged
//! discretisation (the nodes at which the percentile met its 1e-6), so it agrees with
//! differences of the percentile to about that accuracy.

use rayon::prelude::*;
use rustfft::FftPlanner;

use crate::frequency::response::{delay_derivatives, delays, Quantity};
use crate::ground::error::AnalysisError;
use crate::ground::mean_square_derivative::{
    eigenvalue_derivatives, quantile_derivative, window_eigenpairs,
};
use crate::spectra::track::Track;
use crate::spectra::weighting::{Weighting, N_MV_AVERAGING_S};
use crate::studies::analysis::Prepared;
use crate::studies::comfort::{band_top, comfort};
use crate::studies::mean_comfort::{standard_weighting, FloorPoint, DIRECTIONS};
use crate::studies::percentile::{
    covariance_lags, covering_psd, percentiles_from_psd, period_multiple, WindowPercentiles,
};
use crate::studies::sensitivity::response_and_derivatives;

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// An exact percentile with its derivatives.
#[derive(Debug, Clone, PartialEq)]
pub struct PercentileGradient {
    /// The percentiles (m/s^2) and their discretisation.
    pub percentiles: WindowPercentiles,
    /// `d a_P95 / dp` for each parameter (m/s^2 per the parameter's unit).
    pub gradient: Vec<f64>,
}

/// The exact `a_P95` of each of `outputs` (an output index of `p` with its weighting) at
/// speed `v` (m/s) on `track`, and its derivatives by `params` (primary parameters).
pub fn p95_gradient(
    p: &Prepared,
    track: &dyn Track,
    v: f64,
    outputs: &[(usize, Weighting)],
    params: &[&str],
) -> Result<Vec<PercentileGradient>, AnalysisError> {
    if params.contains(&model_frontend::ir::SPEED) {
        return Err(AnalysisError::GradientBySpeed);
    }
    if !p.parts(track)?.iter().all(|(_, s)| s.rational(v).is_some()) {
        return Err(AnalysisError::PercentileGradientNeedsRationalTrack);
    }
    // Each weighting's outputs together: the variances each percentile's check needs (the
    // quadrature of `comfort`) and the band that covers them, as the percentiles take it.
    let (t, q) = (N_MV_AVERAGING_S, period_multiple(p, v));
    let mut variance = vec![(0.0, 0.0); outputs.len()];
    let mut top = band_top(p);
    let mut weightings: Vec<Weighting> = Vec::new();
    for &(_, w) in outputs {
        if !weightings.contains(&w) {
            weightings.push(w);
        }
    }
    for weighting in weightings {
        let at: Vec<usize> = (0..outputs.len())
            .filter(|&i| outputs[i].1 == weighting)
            .collect();
        let which: Vec<usize> = at.iter().map(|&i| outputs[i].0).collect();
        let sub = p.select_outputs(&which)?;
        let indices = comfort(&sub, track, v, weighting)?;
        for (&i, c) in at.iter().zip(&indices) {
            let (rms, err) = (c.weighted_rms, c.weighted_error);
            variance[i] = (rms * rms, 2.0 * rms * err);
        }
        let of: Vec<(f64, f64)> = at.iter().map(|&i| variance[i]).collect();
        let (upper, _) = covering_psd(&sub, track, v, weighting, &of, (top, q))?;
        top = top.max(upper);
    }
    let (g, dg) = weighted_spectra(p, track, v, outputs, (1.0 / (q as f64 * t), top), params)?;
    outputs
        .par_iter()
        .enumerate()
        .map(|(i, &(o, _))| {
            let name = || p.info().outputs[o].clone();
            let percentiles = percentiles_from_psd(&g[i], q, t, variance[i]).map_err(|reason| {
                AnalysisError::PercentileNotConverged {
                    output: name(),
                    reason,
                }
            })?;
            let gradient = derivatives_at(&g[i], &dg[i], q, t, &percentiles).ok_or(
                AnalysisError::PercentileNotConverged {
                    output: name(),
                    reason: "the percentile's derivative did not converge",
                },
            )?;
            Ok(PercentileGradient {
                percentiles,
                gradient,
            })
        })
        .collect()
}

/// `d a_P95 / dp` for each parameter's PSD change `dg[k]`, at the nodes `at` converged on.
fn derivatives_at(
    g: &[f64],
    dg: &[Vec<f64>],
    q: usize,
    t: f64,
    at: &WindowPercentiles,
) -> Option<Vec<f64>> {
    let nodes = at.nodes;
    let mut planner = FftPlanner::<f64>::new();
    let lags = covariance_lags(&mut planner, g, q, t, nodes);
    let (values, vectors) = window_eigenpairs(&lags[..nodes], t / (nodes - 1) as f64)?;
    let q95 = at.p95 * at.p95;
    dg.iter()
        .map(|d| {
            let dlags = covariance_lags(&mut planner, d, q, t, nodes);
            let dl = eigenvalue_derivatives(&vectors, &dlags[..nodes]);
            let dq = quantile_derivative(&values, &dl, q95)?;
            dq.is_finite().then(|| dq / (2.0 * at.p95))
        })
        .collect()
}

/// `Gw(f_m)` of each of `outputs` at `f_m = m df` up to `top` (Hz), and `dGw/dp` for each
/// parameter: `([output][m], [output][parameter][m])`, every channel's part added.
#[allow(clippy::type_complexity)]
fn weighted_spectra(
    p: &Prepared,
    track: &dyn Track,
    v: f64,
    outputs: &[(usize, Weighting)],
    (df, top): (f64, f64),
    params: &[&str],
) -> Result<(Vec<Vec<f64>>, Vec<Vec<Vec<f64>>>), AnalysisError> {
    let rows: Vec<usize> = outputs.iter().map(|(o, _)| *o).collect();
    let derivatives = p.parameter_derivatives(params)?;
    let power = Quantity::Acceleration.w_power();
    let count = (top / df).ceil() as usize + 1;
    let (no, np) = (outputs.len(), params.len());
    let mut g = vec![vec![0.0; count]; no];
    let mut dg = vec![vec![vec![0.0; count]; np]; no];
    for (part, spectrum) in p.parts(track)? {
        let restrict = |d: &crate::system::DynSystem| {
            let mut d = part.seen(d);
            d.out = d.out.select_rows(&rows);
            d
        };
        let sys = restrict(p.dense());
        let ds: Vec<_> = derivatives.iter().map(restrict).collect();
        let positions = sys.input_positions.as_slice();
        let tau = delays(positions, v);
        let dtau: Vec<Vec<f64>> = ds
            .iter()
            .map(|d| delay_derivatives(positions, d.input_positions.as_slice(), v))
            .collect();
        let at = |m: usize| {
            let w = TWO_PI * m as f64 * df;
            let (y, dy) = response_and_derivatives(&sys, &ds, &tau, &dtau, w).ok_or(
                AnalysisError::SingularAt {
                    hz: Some(m as f64 * df),
                },
            )?;
            // One-sided per Hz (the variance is int_0^inf 2 S df).
            let level = 2.0 * spectrum.angular_psd_times_w_power(w, v, power);
            let terms: Vec<(f64, Vec<f64>)> = outputs
                .iter()
                .enumerate()
                .map(|(i, (_, weighting))| {
                    let s = level * weighting.power(w);
                    let dy = dy.iter().map(|d| s * 2.0 * (y[i].conj() * d[i]).re);
                    (s * y[i].norm_sqr(), dy.collect())
                })
                .collect();
            Ok(terms)
        };
        let values = (1..count)
            .into_par_iter()
            .map(at)
            .collect::<Result<Vec<_>, AnalysisError>>()?;
        for (m, terms) in values.into_iter().enumerate() {
            for (i, (gi, dgi)) in terms.into_iter().enumerate() {
                g[i][m + 1] += gi;
                for (k, d) in dgi.into_iter().enumerate() {
                    dg[i][k][m + 1] += d;
                }
            }
        }
    }
    Ok((g, dg))
}

/// N_MV at a floor point and its derivatives by the parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct MeanComfortGradient {
    /// The point.
    pub point: FloorPoint,
    /// `a_P95` in each of [`DIRECTIONS`] (m/s^2; zero where not observed).
    pub a_p95: [f64; 3],
    /// `N_MV`.
    pub n_mv: f64,
    /// `dN_MV/dp` for each parameter.
    pub gradient: Vec<f64>,
}

/// N_MV at each of `points` (of [`crate::mean_comfort::floor_points`]) at speed `v` (m/s) on
/// `track`, Wb of `vertical` on z, with its exact derivatives by `params`:
/// `dN_MV = 36 sum_d a_d da_d / N_MV`.
pub fn mean_comfort_gradient(
    p: &Prepared,
    points: &[FloorPoint],
    track: &dyn Track,
    v: f64,
    vertical: Weighting,
    params: &[&str],
) -> Result<Vec<MeanComfortGradient>, AnalysisError> {
    let mut outputs: Vec<(usize, Weighting)> = Vec::new();
    for point in points {
        for (k, o) in point.outputs.iter().enumerate() {
            let w = standard_weighting(DIRECTIONS[k], vertical);
            if let Some(o) = o.filter(|o| !outputs.iter().any(|(x, _)| x == o)) {
                outputs.push((o, w));
            }
        }
    }
    let each = p95_gradient(p, track, v, &outputs, params)?;
    let of = |o: usize| &each[outputs.iter().position(|(x, _)| *x == o).unwrap_or(0)];
    Ok(points
        .iter()
        .map(|point| {
            let a_p95 = point
                .outputs
                .map(|o| o.map_or(0.0, |o| of(o).percentiles.p95));
            let n_mv = 6.0 * a_p95.iter().map(|a| a * a).sum::<f64>().sqrt();
            let gradient = (0..params.len())
                .map(|k| {
                    let terms = point.outputs.iter().flatten();
                    let sum: f64 = terms
                        .map(|&o| of(o).percentiles.p95 * of(o).gradient[k])
                        .sum();
                    if n_mv > 0.0 {
                        36.0 * sum / n_mv
                    } else {
                        0.0
                    }
                })
                .collect();
            MeanComfortGradient {
                point: point.clone(),
                a_p95,
                n_mv,
                gradient,
            }
        })
        .collect())
}
