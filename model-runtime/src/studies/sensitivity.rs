//! The RMS gradient by quadrature of the differentiated integrand, where the residue form does
//! not apply (a band-limited track or band, a cluster of repeated eigenvalues). With
//! `D = K - w^2 M + i w C`, `F = -(Ku + i w Cu - w^2 Mu)`, `Hq = D^-1 F`, `Y = O Hq`,
//! `y = Y e` (`e_j = exp(-i w tau_j)`):
//! `d(variance)/dp = (1/pi) int G w^p W(w) 2 Re(conj(y) dy) dw` with
//! `dy = (O D^-1 (dF - dD Hq) + dO Hq) e + Y de`, `de_j = -i w dtau_j e_j`.
//!
//! The components are integrated together, each gradient scaled by its parameter's value and
//! its output's variance (a dimensionless relative sensitivity), so that one tolerance holds
//! them all: each derivative to `rel_tol` of `RMS / |x|`.

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::eigen::modes::Mode;
use crate::frequency::peaks::{breakpoints, delay_span, peaks};
use crate::frequency::rms::RmsOptions;
use crate::ground::error::AnalysisError;
use crate::ground::quadrature::integrate;
use crate::spectra::track::TrackSpectrum;
use crate::system::DynSystem;

type C = Complex64;

/// `d(variance)/dp` of every output (`[parameter][output]`) over the band `(lo, hi)` (Hz), for
/// the variances `variance` (the same band's), the parameters' values `values` and their
/// matrix derivatives `derivatives`.
#[allow(clippy::too_many_arguments)]
pub fn variance_gradient(
    sys: &DynSystem,
    derivatives: &[DynSystem],
    values: &[f64],
    variance: &[f64],
    modes: &[Mode],
    track: &dyn TrackSpectrum,
    v: f64,
    opts: &RmsOptions,
    (lo, hi): (f64, f64),
) -> Result<Vec<Vec<f64>>, AnalysisError> {
    let no = sys.out.nrows();
    let np = derivatives.len();
    let positions = sys.input_positions.as_slice();
    let tau = crate::frequency::response::delays(positions, v);
    let dtau: Vec<Vec<f64>> = derivatives
        .iter()
        .map(|d| {
            crate::frequency::response::delay_derivatives(
                positions,
                d.input_positions.as_slice(),
                v,
            )
        })
        .collect();
    let scale: Vec<f64> = values
        .iter()
        .map(|x| if *x == 0.0 { 1.0 } else { x.abs() })
        .collect();
    let power = opts.quantity.w_power();
    let inv_pi = 1.0 / std::f64::consts::PI;
    let singular = std::cell::Cell::new(false);
    let mut integrand = |w: f64, out: &mut [f64]| {
        let Some((yo, dyo)) = response_and_derivatives(sys, derivatives, &tau, &dtau, w) else {
            singular.set(true);
            out.fill(0.0);
            return;
        };
        let g = inv_pi
            * track.angular_psd_times_w_power(w, v, power)
            * opts.weighting.map_or(1.0, |wt| wt.power(w));
        for o in 0..no {
            out[o] = g * yo[o].norm_sqr() / variance[o];
        }
        for (k, dyo) in dyo.iter().enumerate() {
            for o in 0..no {
                out[(1 + k) * no + o] =
                    g * 2.0 * (yo[o].conj() * dyo[o]).re * scale[k] / variance[o];
            }
        }
    };
    let bp = breakpoints(lo, hi, &peaks(modes, track, v), delay_span(&tau));
    let q = integrate(
        &mut integrand,
        &bp,
        no * (1 + np),
        opts.rel_tol,
        1.0,
        opts.max_evaluations,
    );
    if singular.get() {
        return Err(AnalysisError::SingularAt { hz: None });
    }
    Ok((0..np)
        .map(|k| {
            (0..no)
                .map(|o| q.values[(1 + k) * no + o] * variance[o] / scale[k])
                .collect()
        })
        .collect())
}

/// Every output's response `y` to the track's level at `w` (rad/s) with the inputs' delays
/// `tau`, and its derivative `dy` by each parameter (`[parameter][output]`) whose matrices'
/// and delays' derivatives are `derivatives` and `dtau`; `None` where the system is singular.
/// The inputs are combined first, `f = F e` (`e_j = exp(-i w tau_j)`): then `y = O D^-1 f`
/// and `dy = O D^-1 (dF e + F de - dD D^-1 f) + dO D^-1 f`, one vector solve per parameter.
#[allow(clippy::type_complexity)]
pub(crate) fn response_and_derivatives(
    sys: &DynSystem,
    derivatives: &[DynSystem],
    tau: &[f64],
    dtau: &[Vec<f64>],
    w: f64,
) -> Option<(Vec<C>, Vec<Vec<C>>)> {
    let (n, ni) = (sys.m.nrows(), sys.ku.ncols());
    let iw = C::new(0.0, w);
    let dynamic = |s: &DynSystem| {
        DMatrix::from_fn(n, n, |i, j| {
            s.k[(i, j)] - w * w * s.m[(i, j)] + iw * s.c[(i, j)]
        })
    };
    // `F x` for the input weights `x`: `-(Ku + i w Cu - w^2 Mu) x`.
    let forcing = |s: &DynSystem, x: &[C]| {
        nalgebra::DVector::from_fn(n, |i, _| {
            (0..ni)
                .map(|j| -(s.ku[(i, j)] + iw * s.cu[(i, j)] - w * w * s.mu[(i, j)]) * x[j])
                .sum::<C>()
        })
    };
    let output = |s: &DynSystem, x: &nalgebra::DVector<C>| -> Vec<C> {
        (0..s.out.nrows())
            .map(|o| (0..n).map(|i| s.out[(o, i)] * x[i]).sum())
            .collect()
    };
    let e: Vec<C> = tau.iter().map(|t| C::from_polar(1.0, -w * t)).collect();
    let lu = dynamic(sys).lu();
    let hq = lu.solve(&forcing(sys, &e))?;
    let yo = output(sys, &hq);
    let dyo = derivatives
        .iter()
        .zip(dtau)
        .map(|(dm, dtau)| {
            let de: Vec<C> = e.iter().zip(dtau).map(|(e, t)| -iw * t * e).collect();
            let rhs = forcing(dm, &e) + forcing(sys, &de) - dynamic(dm) * &hq;
            let x = lu
                .solve(&rhs)
                .unwrap_or_else(|| nalgebra::DVector::zeros(n));
            let mut dy = output(sys, &x);
            dy.iter_mut()
                .zip(output(dm, &hq))
                .for_each(|(a, b)| *a += b);
            dy
        })
        .collect();
    Some((yo, dyo))
}
