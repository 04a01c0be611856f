//! The exact percentiles of 5-s RMS values of a weighted acceleration (EN 12299's `a_P95`,
//! `a_P50`), from the law of a window's mean square ([`crate::mean_square`]).
//!
//! The autocovariance `R(tau) = int_0^inf Gw(f) cos(2 pi f tau) df` of each output's weighted
//! acceleration comes from its one-sided PSD `Gw` on the grid `f_m = m / P`: by Poisson's
//! summation the trapezoid sum is exactly `sum_j R(tau + j P)`, so the only errors are the
//! periodic images `R(tau + j P)` (`P = q T` is taken long enough for them to have decayed,
//! and checked at `tau = P / 2`) and the truncation of the band (checked: `R(0)` against the
//! exact variance). The lags `k h`, `h = T / (N - 1)`, are one real FFT of length `q (N - 1)`.
//! The Nystrom eigenvalues on `N` nodes give the law; `N` grows by half until the 95th
//! percentile moves by less than [`PERCENTILE_TOLERANCE`].

use rayon::prelude::*;
use rustfft::num_complex::Complex64;
use rustfft::FftPlanner;

use crate::frequency::peaks::delay_span;
use crate::frequency::response::{delays, Quantity, Response};
use crate::frequency::rms::MAX_BAND_HZ;
use crate::ground::error::AnalysisError;
use crate::ground::mean_square::{window_eigenvalues, ChiSquareMix};
use crate::spectra::track::Track;
use crate::spectra::weighting::{Weighting, N_MV_AVERAGING_S};
use crate::studies::analysis::Prepared;

/// Relative accuracy the percentiles are computed to.
pub const PERCENTILE_TOLERANCE: f64 = 1e-6;
const TWO_PI: f64 = 2.0 * std::f64::consts::PI;
/// Largest number of Nystrom nodes tried.
const MAX_NODES: usize = 2048;

/// The exact 50th and 95th percentiles of the 5-s RMS of one output's weighted acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowPercentiles {
    /// Median of the 5-s RMS values (m/s^2).
    pub p50: f64,
    /// 95th percentile of the 5-s RMS values (m/s^2).
    pub p95: f64,
    /// Nystrom nodes of the converged discretisation.
    pub nodes: usize,
    /// The last change of `p95` (relative) when the nodes grew by half: the accuracy reached.
    pub change: f64,
}

/// The exact percentiles at every output of `p` at speed `v` (m/s) on `track` with
/// `weighting`, given each output's weighted variance and its absolute error `variance`
/// (m^2/s^4) and the upper end of its band `upper_hz`.
pub fn window_percentiles(
    p: &Prepared,
    track: &dyn Track,
    v: f64,
    weighting: Weighting,
    variance: &[(f64, f64)],
    upper_hz: f64,
) -> Result<Vec<WindowPercentiles>, AnalysisError> {
    let t = N_MV_AVERAGING_S;
    let q = period_multiple(p, v);
    let (_, psd) = covering_psd(p, track, v, weighting, variance, (upper_hz, q))?;
    (0..variance.len())
        .into_par_iter()
        .map(|o| {
            percentiles_from_psd(&psd[o], q, t, variance[o]).map_err(|reason| {
                AnalysisError::PercentileNotConverged {
                    output: p.info().outputs[o].clone(),
                    reason,
                }
            })
        })
        .collect()
}

/// The weighted PSD of every output on the grid of the period `q T` up to a top that covers
/// its variance: from `upper_hz`, doubled (to [`MAX_BAND_HZ`] at most) while the PSD of an
/// output falls short of its variance by more than the check of [`percentiles_from_psd`]
/// allows (a response whose acceleration falls slowly above its modes, as a body on a
/// damper straight to the track). The top reached and the PSD.
pub(crate) fn covering_psd(
    p: &Prepared,
    track: &dyn Track,
    v: f64,
    weighting: Weighting,
    variance: &[(f64, f64)],
    (upper_hz, q): (f64, usize),
) -> Result<(f64, Vec<Vec<f64>>), AnalysisError> {
    let df = 1.0 / (q as f64 * N_MV_AVERAGING_S);
    let mut upper = upper_hz;
    loop {
        let psd = weighted_psd(p, track, v, weighting, df, upper)?;
        let short = psd.iter().zip(variance).any(|(g, (var, err))| {
            let r0 = df * (0.5 * g[0] + g[1..].iter().sum::<f64>());
            (r0 - var).abs() > 1e-8 * var + 2.0 * err
        });
        if !short || 2.0 * upper > MAX_BAND_HZ {
            return Ok((upper, psd));
        }
        upper *= 2.0;
    }
}

/// The covariance's period `P = q T` in windows `T`: long enough for the slowest decay among
/// the vehicle's modes (and the inputs' delays) to reach e^(-22.5) at half the period, where
/// the images are checked.
pub(crate) fn period_multiple(p: &Prepared, v: f64) -> usize {
    let t = N_MV_AVERAGING_S;
    let slowest = p
        .modes()
        .iter()
        .map(|m| -m.eigenvalue.re)
        .filter(|&d| d > 0.0)
        .fold(f64::INFINITY, f64::min)
        .min(TWO_PI * 0.08);
    let span = delay_span(&delays(p.system().input_positions(), v));
    (((t + span + 45.0 / slowest) / t).ceil() as usize).max(4)
}

/// `R(k h)` for `k = 0 .. q (N - 1)`, `h = T / (N - 1)`, of the one-sided PSD samples
/// `g[m] = G(m / (q T))`: the trapezoid sum `df (g_0 / 2 + sum_m g_m cos(2 pi m k / len))`,
/// one inverse FFT with the bins folded by `m mod len`.
pub(crate) fn covariance_lags(
    planner: &mut FftPlanner<f64>,
    g: &[f64],
    q: usize,
    t: f64,
    nodes: usize,
) -> Vec<f64> {
    let df = 1.0 / (q as f64 * t);
    let len = q * (nodes - 1);
    let mut bins = vec![Complex64::new(0.0, 0.0); len];
    for (m, &x) in g.iter().enumerate() {
        let w = if m == 0 { 0.5 } else { 1.0 };
        bins[m % len].re += w * x * df;
    }
    planner.plan_fft_inverse(len).process(&mut bins);
    bins.iter().map(|c| c.re).collect()
}

/// The percentiles over a window of `t` s of a process with the one-sided PSD samples
/// `g[m] = G(m / (q t))` (per Hz) and `(variance, its absolute error)`, or what did not
/// converge.
pub fn percentiles_from_psd(
    g: &[f64],
    q: usize,
    t: f64,
    (variance, variance_error): (f64, f64),
) -> Result<WindowPercentiles, &'static str> {
    if variance.is_nan() || variance <= 0.0 || variance.is_infinite() {
        return Err("the weighted variance is not positive");
    }
    let mut planner = FftPlanner::<f64>::new();
    let mut nodes = 256usize;
    let mut last: Option<(f64, f64)> = None;
    while nodes <= MAX_NODES {
        let len = q * (nodes - 1);
        let r = covariance_lags(&mut planner, g, q, t, nodes);
        let covariance = |k: usize| r[k];
        let lags: Vec<f64> = (0..nodes).map(covariance).collect();
        if (lags[0] - variance).abs() > 1e-8 * variance + 2.0 * variance_error {
            return Err("the band's PSD does not add up to the variance (to 1e-8 or its error)");
        }
        let middle = (len / 2).saturating_sub(nodes / 2)..(len / 2 + nodes / 2).min(len);
        if middle.map(covariance).any(|x| x.abs() > 1e-8 * variance) {
            return Err(
                "the covariance has not decayed within its period (a mode too lightly damped)",
            );
        }
        let h = t / (nodes - 1) as f64;
        let invalid = "the discretised covariance is not positive semi-definite";
        let values = window_eigenvalues(&lags, h).ok_or(invalid)?;
        let law = ChiSquareMix::new(&values).ok_or(invalid)?;
        // The mean square's quantiles, each Newton search from the last level's value; the
        // median once the 95th percentile has settled.
        let quantile = |p: f64, guess: f64| {
            law.quantile_from(p, guess)
                .ok_or("a quantile did not converge")
        };
        let q95 = quantile(0.95, last.map_or(f64::NAN, |(q, _)| q))?;
        let p95 = q95.sqrt();
        if let Some((_, last95)) = last {
            let change = (p95 - last95).abs() / p95;
            if change <= PERCENTILE_TOLERANCE {
                let p50 = quantile(0.5, f64::NAN)?.sqrt();
                return Ok(WindowPercentiles {
                    p50,
                    p95,
                    nodes,
                    change,
                });
            }
        }
        last = Some((q95, p95));
        nodes = (nodes * 3 / 2) & !1;
    }
    Err("the Nystrom nodes did not converge (2048)")
}

/// `Gw(f_m)` per output at `f_m = m df` up to `upper_hz`: the one-sided weighted acceleration
/// PSD per Hz, every channel's part added.
fn weighted_psd(
    p: &Prepared,
    track: &dyn Track,
    v: f64,
    weighting: Weighting,
    df: f64,
    upper_hz: f64,
) -> Result<Vec<Vec<f64>>, AnalysisError> {
    let (_, _, no) = p.system().dims();
    let parts = p.parts(track)?;
    let mut responses = parts
        .iter()
        .map(|(q, spectrum)| Ok((Response::new(q.system(), v)?, *spectrum)))
        .collect::<Result<Vec<_>, AnalysisError>>()?;
    let power = Quantity::Acceleration.w_power();
    let count = (upper_hz / df).ceil() as usize + 1;
    let mut out = vec![vec![0.0; count]; no];
    let mut part = vec![0.0; no];
    for m in 1..count {
        let w = TWO_PI * m as f64 * df;
        for (response, spectrum) in responses.iter_mut() {
            if !response.transfer_squared(w, &mut part) {
                return Err(AnalysisError::SingularAt {
                    hz: Some(m as f64 * df),
                });
            }
            // One-sided per Hz (the variance is (1/pi) int_0^inf S dw = int_0^inf 2 S df).
            let g = 2.0 * spectrum.angular_psd_times_w_power(w, v, power) * weighting.power(w);
            for (row, t) in out.iter_mut().zip(&part) {
                row[m] += g * t;
            }
        }
    }
    Ok(out)
}
