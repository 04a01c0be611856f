//! Ride comfort of the carbody: frequency-weighted RMS, the EN 12299 comfort index N_MV,z and
//! Sperling's Wz at the outputs, and their profile along a body with its worst point.
//!
//! The weighted acceleration `aw` has the one-sided PSD `Gw(f) = |W(f)|^2 Ga(f)`. EN 12299
//! defines `N_MV,z = 6 a_zP95,Wb`, the 95th percentile of 5-second RMS values of `aw` in a
//! 5-minute zone. For a stationary Gaussian `aw` the 5-s mean square is, to a good
//! approximation, `sigma_w^2 chi^2_nu / nu` with `nu = 2 Be T` degrees of freedom, T = 5 s and
//! the statistical bandwidth `Be = (int Gw df)^2 / int Gw^2 df` (Bendat and Piersol); so
//! `a_P95 = sigma_w sqrt(q95(nu) / nu)` with the Wilson-Hilferty quantile of chi^2. As T Be
//! grows, `a_P95 -> sigma_w` and `N_MV,z -> 6 sigma_w`.
//!
//! Sperling: `Wz = (2e4 int_{0.5}^{30} B(f)^2 Ga(f) df)^(1/6.67)`, Ga one-sided in
//! (m/s^2)^2/Hz. The 1e4 turns m^2 into cm^2; the factor 2 turns the variance into the
//! squared amplitude of Sperling's classic single-tone formula `Wz = 0.896 (b^3 F(f) / f)^0.1`
//! (b the amplitude in cm/s^2, `b^2 = 2 sigma^2`), which `B(f)` fits: a tone gets the same Wz
//! from both (tests/comfort.rs, within 2 %).

use crate::frequency::peaks::{breakpoints, delay_span, peaks};
use crate::frequency::response::{delays, Quantity, Response};
use crate::frequency::rms::{RmsMethod, RmsOptions};
use crate::ground::error::AnalysisError;
use crate::ground::quadrature::integrate;
use crate::spectra::track::Track;
use crate::spectra::weighting::Weighting;
use crate::studies::analysis::Prepared;
use crate::studies::percentile::window_percentiles;

pub use crate::spectra::weighting::N_MV_AVERAGING_S;
/// How the percentiles of 5-s RMS values are obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Percentile {
    /// From the law of the window's mean square ([`crate::percentile`]), to 1e-6.
    Exact,
    /// The fast mode: `sigma_w^2 chi^2_nu / nu` with the statistical bandwidth's `nu`.
    Bandwidth,
}

impl Percentile {
    /// Its name in outputs.
    pub fn name(self) -> &'static str {
        match self {
            Percentile::Exact => "exact",
            Percentile::Bandwidth => "bandwidth",
        }
    }
}

/// The standard normal 95th percentile.
const Z95: f64 = 1.644_853_626_951_472_2;
const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// Comfort indices of one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComfortIndices {
    /// RMS vertical acceleration (m/s^2).
    pub rms: f64,
    /// Frequency-weighted RMS (m/s^2).
    pub weighted_rms: f64,
    /// The estimated absolute error of the weighted RMS (m/s^2).
    pub weighted_error: f64,
    /// Whether every integral behind the indices met its tolerance (a result that did not is
    /// [`AnalysisError::NotConverged`] instead, so a returned one always has).
    pub converged: bool,
    /// Statistical bandwidth of the weighted acceleration (Hz).
    pub bandwidth_hz: f64,
    /// 95th percentile of the 5-s RMS of the weighted acceleration (m/s^2).
    pub a_p95: f64,
    /// Their median (m/s^2), with the exact percentiles only.
    pub a_p50: Option<f64>,
    /// How the percentiles were obtained.
    pub percentile: Percentile,
    /// Comfort index `6 a_P95` (EN 12299 N_MV,z when the weighting is Wb).
    pub n_mv: f64,
    /// Sperling's ride index Wz (vertical).
    pub wz: f64,
    /// How the weighted RMS was obtained (exact, or the quadrature where the pole-residue
    /// form cannot be trusted); Sperling's Wz is always a quadrature over its band.
    pub method: RmsMethod,
}

/// The 95th percentile of `sqrt(chi^2_nu / nu)`: the ratio `a_P95 / sigma` of an RMS taken over
/// `nu / 2` bandwidth-seconds (Wilson-Hilferty's approximation of the chi-square quantile).
pub fn p95_ratio(nu: f64) -> f64 {
    quantile_ratio(nu, Z95)
}

/// The quantile of `sqrt(chi^2_nu / nu)` at the standard normal quantile `z` (Wilson-Hilferty).
pub fn quantile_ratio(nu: f64, z: f64) -> f64 {
    let c = 2.0 / (9.0 * nu);
    let q = (1.0 - c + z * c.sqrt()).powi(3);
    q.max(0.0).sqrt()
}

/// `N_MV`-style index from a weighted RMS `sigma_w` (m/s^2) of statistical bandwidth `be` (Hz):
/// `(a_P95, 6 a_P95)`.
pub fn comfort_index(sigma_w: f64, be: f64) -> (f64, f64) {
    let a = if be.is_finite() && be > 0.0 {
        sigma_w * p95_ratio(2.0 * be * N_MV_AVERAGING_S)
    } else {
        sigma_w
    };
    (a, 6.0 * a)
}

/// Sperling's Wz from `int B^2 Ga df` (m^2/s^4).
pub fn sperling_wz(b_weighted_variance: f64) -> f64 {
    (2e4 * b_weighted_variance).powf(1.0 / 6.67)
}

/// Comfort indices of every output of `p` at speed `v` (m/s) on `track`, with `weighting`.
pub fn comfort(
    p: &Prepared,
    track: &dyn Track,
    v: f64,
    weighting: Weighting,
) -> Result<Vec<ComfortIndices>, AnalysisError> {
    if weighting.sections().is_none() {
        return Err(AnalysisError::NeedsFilterWeighting(weighting.to_string()));
    }
    let plain = p.rms(track, v, &RmsOptions::default())?;
    // Exact (residues over the vehicle's and the filter's poles) on rational tracks.
    let weighted_opts = RmsOptions {
        weighting: Some(weighting),
        ..Default::default()
    };
    let weighted = p.rms(track, v, &weighted_opts)?;
    let sperling = p.rms(
        track,
        v,
        &RmsOptions {
            method: RmsMethod::Quadrature,
            weighting: Some(Weighting::Sperling),
            ..Default::default()
        },
    )?;
    // The band of the quadrature, or for an exact result past every mode and the filters'
    // 100 Hz band limit (Gw^2 falls faster than Gw: beyond it the bandwidth does not move).
    let upper = if weighted.upper_hz.is_finite() {
        weighted.upper_hz
    } else {
        band_top(p)
    };
    let squared = weighted_psd_squared(p, track, v, weighting, upper)?;
    Ok((0..plain.rms.len())
        .map(|o| {
            let sigma = weighted.rms[o];
            let be = sigma.powi(4) / squared[o];
            let (a_p95, n_mv) = comfort_index(sigma, be);
            ComfortIndices {
                rms: plain.rms[o],
                weighted_rms: sigma,
                weighted_error: weighted.error[o],
                converged: plain.output_converged[o]
                    && weighted.output_converged[o]
                    && sperling.output_converged[o],
                bandwidth_hz: be,
                a_p95,
                a_p50: None,
                percentile: Percentile::Bandwidth,
                n_mv,
                wz: sperling_wz(sperling.rms[o].powi(2)),
                method: weighted.method,
            }
        })
        .collect())
}

/// [`comfort`] with the exact percentiles of 5-s RMS values ([`window_percentiles`]) in place
/// of the bandwidth approximation: `a_p95`, `a_p50` and `n_mv = 6 a_p95`, on rational track
/// spectra; on band-limited ones the approximation stays (`percentile` says which).
pub fn comfort_exact(
    p: &Prepared,
    track: &dyn Track,
    v: f64,
    weighting: Weighting,
) -> Result<Vec<ComfortIndices>, AnalysisError> {
    let mut indices = comfort(p, track, v, weighting)?;
    // The covariance by Poisson's summation needs a smooth PSD: a band-limited spectrum's
    // edges are jumps, so such tracks keep the approximation (and say so).
    if !p.parts(track)?.iter().all(|(_, s)| s.rational(v).is_some()) {
        return Ok(indices);
    }
    let variance: Vec<(f64, f64)> = indices
        .iter()
        .map(|c| {
            (
                c.weighted_rms.powi(2),
                2.0 * c.weighted_rms * c.weighted_error,
            )
        })
        .collect();
    let exact = window_percentiles(p, track, v, weighting, &variance, band_top(p))?;
    for (c, e) in indices.iter_mut().zip(exact) {
        c.a_p95 = e.p95;
        c.a_p50 = Some(e.p50);
        c.n_mv = 6.0 * e.p95;
        c.percentile = Percentile::Exact;
    }
    Ok(indices)
}

/// The top of the band for an exact result: past every mode and the filters' 100 Hz limit.
pub(crate) fn band_top(p: &Prepared) -> f64 {
    let top_mode = p.modes().iter().map(|m| m.damped_hz).fold(0.0, f64::max);
    200f64.max(3.0 * top_mode)
}

/// `int_0^upper Gw(f)^2 df` per output ((m/s^2)^4/Hz), Gw the one-sided weighted PSD per Hz.
fn weighted_psd_squared(
    p: &Prepared,
    track: &dyn Track,
    v: f64,
    weighting: Weighting,
    upper_hz: f64,
) -> Result<Vec<f64>, AnalysisError> {
    let (_, _, no) = p.system().dims();
    // Each channel's own transfer and spectrum: their weighted PSDs add before squaring.
    let parts = p.parts(track)?;
    let mut responses = parts
        .iter()
        .map(|(q, spectrum)| Ok((Response::new(q.system(), v)?, *spectrum)))
        .collect::<Result<Vec<_>, AnalysisError>>()?;
    let power = Quantity::Acceleration.w_power();
    let mut singular = false;
    let mut part = vec![0.0; no];
    let mut f = |w: f64, out: &mut [f64]| {
        out.fill(0.0);
        for (response, spectrum) in responses.iter_mut() {
            if !response.transfer_squared(w, &mut part) {
                singular = true;
                out.fill(0.0);
                return;
            }
            let g = 2.0 * spectrum.angular_psd_times_w_power(w, v, power) * weighting.power(w);
            out.iter_mut().zip(&part).for_each(|(o, t)| *o += g * t);
        }
        for slot in out.iter_mut() {
            // Gw^2 df = Gw^2 dw / (2 pi).
            *slot = slot.powi(2) / TWO_PI;
        }
    };
    let vertical = parts[0].1;
    // The square of a PSD whose cross terms oscillate with the delays' span: twice as fast.
    let span = delay_span(&delays(p.system().input_positions(), v));
    let q = integrate(
        &mut f,
        &breakpoints(0.0, upper_hz, &peaks(p.modes(), vertical, v), 2.0 * span),
        no,
        1e-6,
        0.0,
        1_000_000,
    );
    if singular {
        return Err(AnalysisError::SingularAt { hz: None });
    }
    if let Some(o) = (0..no).find(|&o| q.errors[o] > 1e-6 * q.values[o].abs()) {
        return Err(AnalysisError::NotConverged {
            output: p.info().outputs[o].clone(),
            rms: q.values[o],
            error: q.errors[o],
            method: RmsMethod::Quadrature,
            tolerance: 1e-6,
        });
    }
    Ok(q.values)
}

/// Comfort along a body: the indices at each position and the worst point.
#[derive(Debug, Clone, PartialEq)]
pub struct ComfortProfile {
    /// The body.
    pub body: String,
    /// Positions from the body's centre, positive to the front (m).
    pub positions_m: Vec<f64>,
    /// Indices at each position.
    pub indices: Vec<ComfortIndices>,
    /// The position of the largest weighted RMS (m from the centre), refined between grid
    /// points, and its indices.
    pub worst: (f64, ComfortIndices),
}

/// Comfort along `body` (the body of the first output when `None`) at `points` evenly spaced
/// positions over its extent (a beam's length; a rigid body's outputs' span), with the worst
/// point located to 1e-4 of the extent.
pub fn profile(
    p: &Prepared,
    body: Option<&str>,
    points: usize,
    track: &dyn Track,
    v: f64,
    weighting: Weighting,
) -> Result<ComfortProfile, AnalysisError> {
    if points < 3 {
        return Err(AnalysisError::out_of_range(
            "points along the body",
            points,
            "at least 3",
        ));
    }
    let geometry = BodyPoints::new(p, body)?;
    let (rear, front) = (geometry.extent.rear, geometry.extent.front);
    let step = (front - rear) / (points - 1) as f64;
    let xs: Vec<f64> = (0..points).map(|i| rear + step * i as f64).collect();
    let indices = geometry.indices(p, &xs, track, v, weighting)?;
    let worst = refine_worst(
        &xs,
        &indices,
        (rear, front),
        |c| c.weighted_rms,
        |fine| geometry.indices(p, fine, track, v, weighting),
    )?;
    let centre = geometry.extent.centre;
    Ok(ComfortProfile {
        body: geometry.name,
        positions_m: xs.iter().map(|x| x - centre).collect(),
        indices,
        worst: (worst.0 - centre, worst.1),
    })
}

/// Comfort indices at `positions_m` along `body` (m from its centre, positive to the front;
/// the body of the first output when `None`).
pub fn comfort_along(
    p: &Prepared,
    body: Option<&str>,
    positions_m: &[f64],
    track: &dyn Track,
    v: f64,
    weighting: Weighting,
) -> Result<Vec<ComfortIndices>, AnalysisError> {
    let geometry = BodyPoints::new(p, body)?;
    let xs: Vec<f64> = positions_m
        .iter()
        .map(|x| x + geometry.extent.centre)
        .collect();
    geometry.indices(p, &xs, track, v, weighting)
}

/// The index of the largest `score` (the last of equals).
fn argmax<T>(values: &[T], score: &impl Fn(&T) -> f64) -> usize {
    (0..values.len())
        .max_by(|&a, &b| score(&values[a]).total_cmp(&score(&values[b])))
        .unwrap_or(0)
}

/// The worst point of a profile on the grid `xs` with values `on_grid`, the largest `score`:
/// refined twice on a grid of 11 between the neighbours of the best point, kept within
/// `[rear, front]`, `at` giving the values at other positions. Returns its position and value.
pub(crate) fn refine_worst<T: Clone>(
    xs: &[f64],
    on_grid: &[T],
    (rear, front): (f64, f64),
    score: impl Fn(&T) -> f64,
    mut at: impl FnMut(&[f64]) -> Result<Vec<T>, AnalysisError>,
) -> Result<(f64, T), AnalysisError> {
    let best = argmax(on_grid, &score);
    let last = xs.len() - 1;
    let (mut lo, mut hi) = (xs[best.saturating_sub(1)], xs[(best + 1).min(last)]);
    let mut worst = (xs[best], on_grid[best].clone());
    for _ in 0..2 {
        let fine: Vec<f64> = (0..=10).map(|i| lo + (hi - lo) * i as f64 / 10.0).collect();
        let values = at(&fine)?;
        let b = argmax(&values, &score);
        if score(&values[b]) >= score(&worst.1) {
            worst = (fine[b], values[b].clone());
        }
        let d = (hi - lo) / 10.0;
        (lo, hi) = ((worst.0 - d).max(rear), (worst.0 + d).min(front));
    }
    Ok(worst)
}

/// The body called `body` (the first output's when `None`): its index, name and extent.
pub(crate) fn body_extent(
    layout: &model_frontend::Layout,
    body: Option<&str>,
) -> Result<(usize, String, model_frontend::Extent), AnalysisError> {
    let index = match body {
        Some(name) => layout
            .body_index(name)
            .ok_or_else(|| AnalysisError::UnknownBody {
                name: name.to_string(),
                valid: layout.bodies.iter().map(|b| b.name.clone()).collect(),
            })?,
        None => layout
            .outputs
            .first()
            .map(|o| o.body)
            .ok_or(AnalysisError::NoOutputs)?,
    };
    let name = layout.bodies[index].name.clone();
    let extent = layout
        .extent(index)
        .ok_or_else(|| AnalysisError::NoExtent(name.clone()))?;
    Ok((index, name, extent))
}

/// A body of a prepared vehicle, able to give output rows at any of its points.
struct BodyPoints {
    layout: model_frontend::Layout,
    body: usize,
    name: String,
    extent: model_frontend::Extent,
}

impl BodyPoints {
    fn new(p: &Prepared, body: Option<&str>) -> Result<Self, AnalysisError> {
        let layout = p.layout()?;
        let (index, name, extent) = body_extent(&layout, body)?;
        Ok(BodyPoints {
            layout,
            body: index,
            name,
            extent,
        })
    }

    fn indices(
        &self,
        p: &Prepared,
        xs: &[f64],
        track: &dyn Track,
        v: f64,
        weighting: Weighting,
    ) -> Result<Vec<ComfortIndices>, AnalysisError> {
        let mut rows = nalgebra::DMatrix::zeros(xs.len(), self.layout.dofs);
        for (i, x) in xs.iter().enumerate() {
            for (j, r) in self.layout.point_row(self.body, *x).iter().enumerate() {
                rows[(i, j)] = *r;
            }
        }
        let names = xs.iter().map(|x| format!("x={x}")).collect();
        comfort(&p.with_outputs(names, rows)?, track, v, weighting)
    }
}
