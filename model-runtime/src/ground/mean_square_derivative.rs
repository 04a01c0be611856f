//! Derivatives of the law of a window's mean square ([`super::mean_square`]) with respect to
//! the covariance it comes from, for exact gradients of its percentiles.
//!
//! A quantile `q` of `Q = sum_k l_k Z_k^2` moves with the weights as
//! `dq = -(sum_k dF/dl_k dl_k) / f(q)`, `F` the distribution function and `f` the density.
//! Differentiating Imhof's integral along `dl` gives
//! `dF = -(1/pi) int_0^inf [cos(theta) a(u) - sin(theta) b(u)] / rho(u) du`, with
//! `a = (1/2) sum dl_k / (1 + l_k^2 u^2)` and `b = (1/2) sum l_k dl_k u / (1 + l_k^2 u^2)`:
//! one integral per direction `dl`, not one per weight. The weights move with the covariance
//! as symmetric eigenvalues do, `dl_k = v_k^T dA v_k` for the Nystrom matrix `A`.

use super::mean_square::{half_blocks, pieces, ChiSquareMix, Phase};
use crate::ground::quadrature::integrate;

/// Absolute accuracy of a derivative of the distribution function, relative to
/// `sum |dl_k| / sum l_k` (the size of a relative change of the weights).
const DERIVATIVE_TOLERANCE: f64 = 1e-11;

/// `dF(x)/ds` for the weights `l_k + s d_k` at `s = 0`, `l = weights` (each `>= 0` up to
/// rounding, as [`ChiSquareMix::new`] takes them) and `d = directions`; `None` if the weights
/// make no law or the lengths differ.
pub fn cdf_derivative(weights: &[f64], directions: &[f64], x: f64) -> Option<f64> {
    if weights.len() != directions.len() || !directions.iter().all(|d| d.is_finite()) {
        return None;
    }
    let law = ChiSquareMix::new(weights)?;
    if x <= 0.0 {
        return Some(0.0);
    }
    // The pairs in the law's order (largest weight first); a weight of rounding size or zero
    // moves the phase only, by `(1/2) d u`.
    let mut pairs: Vec<(f64, f64)> = weights
        .iter()
        .zip(directions)
        .filter(|(l, _)| **l > 0.0)
        .map(|(l, d)| (*l, *d))
        .collect();
    pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
    let flat: f64 = weights
        .iter()
        .zip(directions)
        .filter(|(l, _)| **l <= 0.0)
        .map(|(_, d)| d)
        .sum();
    let scale = directions.iter().map(|d| d.abs()).sum::<f64>() / law.mean();
    if scale == 0.0 {
        return Some(0.0);
    }
    // `|a cos - b sin| <= (1/2) sum |d_k| z (1 + z) / (u (1 + z^2))`, `z = l_k u`, and
    // `z (1 + z) / (1 + z^2) <= (1 + sqrt 2) / 2`: the envelope's tail times
    // `H = 0.61 sum |d_k| / l_k` bounds the integral's tail.
    let h: f64 = 0.61 * pairs.iter().map(|(l, d)| d.abs() / l).sum::<f64>() + flat.abs();
    let tolerance = DERIVATIVE_TOLERANCE * scale;
    let upper = law.upper_limit(x, 0.1 * tolerance / h.max(f64::MIN_POSITIVE));
    let phase = Phase::new(law.weights(), upper);
    let mut integrand = |u: f64, out: &mut [f64]| {
        let (theta, log_rho) = phase.at(u, x);
        let (mut a, mut b) = (0.5 * flat, 0.0);
        for &(l, d) in &pairs {
            let r = 0.5 * d / (1.0 + (l * u).powi(2));
            a += r;
            b += r * l * u;
        }
        out[0] = (theta.cos() * a - theta.sin() * b) * (-log_rho).exp();
    };
    let q = integrate(
        &mut integrand,
        &pieces(upper, x),
        1,
        tolerance,
        1.0,
        20_000_000,
    );
    Some(-q.values[0] / std::f64::consts::PI)
}

/// `dq/ds` of the quantile `q` of the weights `l_k + s d_k` at `s = 0`: `-dF/f(q)`, the
/// density from the same integral along the weights themselves (scaling every weight by
/// `1 + s` scales every quantile, so `dF/ds = -q f(q)` there): `dq = q dF_d / dF_l`, both to
/// about 1e-11.
pub fn quantile_derivative(weights: &[f64], directions: &[f64], q: f64) -> Option<f64> {
    let along_weights = cdf_derivative(weights, weights, q)?;
    if along_weights >= 0.0 {
        return None;
    }
    Some(q * cdf_derivative(weights, directions, q)? / along_weights)
}

/// The eigenvalues of the window's covariance operator on `covariance.len()` nodes (as
/// [`super::mean_square::window_eigenvalues`] takes them) with, for each, the eigenvector
/// scaled by the Nystrom weights' square roots, `u_k = S v_k`: the eigenvalue's derivative
/// for a change `dR` of the covariance is then `sum_ij u_ki u_kj dR(|i - j| h)`
/// ([`eigenvalue_derivatives`]).
pub fn window_eigenpairs(covariance: &[f64], h: f64) -> Option<(Vec<f64>, Vec<Vec<f64>>)> {
    let n = covariance.len();
    let (s, blocks) = half_blocks(covariance, h)?;
    // The centrosymmetric halves: `x` of `A11 +- A12 J` is `[x; +-J x] / sqrt 2` of `A`.
    let m = n / 2;
    let mut values = Vec::with_capacity(n);
    let mut vectors = Vec::with_capacity(n);
    for (sign, block) in [1.0, -1.0].into_iter().zip(blocks) {
        let e = block.symmetric_eigen();
        for (k, &l) in e.eigenvalues.iter().enumerate() {
            let x = e.eigenvectors.column(k);
            let u: Vec<f64> = (0..n)
                .map(|i| {
                    let half = if i < m { x[i] } else { sign * x[n - 1 - i] };
                    s[i] * half * std::f64::consts::FRAC_1_SQRT_2
                })
                .collect();
            values.push(l);
            vectors.push(u);
        }
    }
    Some((values, vectors))
}

/// `dl_k = sum_ij u_ki u_kj dR(|i - j| h)` for every pair of [`window_eigenpairs`], given
/// the covariance's change at the lags, `dcovariance[d] = dR(d h)`.
pub fn eigenvalue_derivatives(vectors: &[Vec<f64>], dcovariance: &[f64]) -> Vec<f64> {
    vectors
        .iter()
        .map(|u| {
            let n = u.len();
            let mut sum = dcovariance[0] * u.iter().map(|x| x * x).sum::<f64>();
            for d in 1..n {
                let c: f64 = u[..n - d].iter().zip(&u[d..]).map(|(a, b)| a * b).sum();
                sum += 2.0 * c * dcovariance[d];
            }
            sum
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaling_every_weight_gives_the_density() {
        // Four equal weights: Q / l is chi-square of 4 degrees of freedom, density
        // y exp(-y/2) / 4; scaling every weight by 1 + s gives dF/ds = -x f(x).
        let l: f64 = 0.37;
        for x in [0.3, 1.0, 2.5, 5.0] {
            let y = x / l;
            let exact = y * (-0.5 * y).exp() / (4.0 * l);
            let d = cdf_derivative(&[l; 4], &[l; 4], x).unwrap();
            assert!(
                (d + x * exact).abs() < 1e-12,
                "x {x}: {d} vs {}",
                -x * exact
            );
        }
    }

    #[test]
    fn a_quantile_moves_with_its_weights() {
        // Scaling every weight scales the quantile; one weight's change against central
        // differences of the quantile.
        let l = [0.6, 0.45, 0.2, 0.05, 0.003, 1e-5];
        let law = ChiSquareMix::new(&l).unwrap();
        let q = law.quantile(0.95).unwrap();
        assert!((quantile_derivative(&l, &l, q).unwrap() - q).abs() < 1e-11 * q);
        for k in 0..3 {
            let mut dir = [0.0; 6];
            dir[k] = 1.0;
            let at = |s: f64| {
                let mut w = l;
                w[k] += s;
                ChiSquareMix::new(&w).unwrap().quantile(0.95).unwrap()
            };
            let h = 1e-4;
            let c = |h: f64| (at(h) - at(-h)) / (2.0 * h);
            let central = (4.0 * c(0.5 * h) - c(h)) / 3.0;
            let d = quantile_derivative(&l, &dir, q).unwrap();
            assert!(
                (d - central).abs() < 1e-6 * d.abs(),
                "k {k}: {d} vs {central}"
            );
        }
    }

    #[test]
    fn one_weight_s_derivative_agrees_with_central_differences() {
        let l = [0.6, 0.45, 0.2, 0.05, 0.003];
        for k in 0..l.len() {
            let mut dir = [0.0; 5];
            dir[k] = 1.0;
            for x in [0.5, 1.5, 3.0] {
                let h = 1e-4;
                let at = |s: f64| {
                    let mut w = l;
                    w[k] += s;
                    ChiSquareMix::new(&w).unwrap().cdf(x)
                };
                // Richardson on h and h/2: error O(h^4), rounding 1e-11 / h.
                let c = |h: f64| (at(h) - at(-h)) / (2.0 * h);
                let central = (4.0 * c(0.5 * h) - c(h)) / 3.0;
                let d = cdf_derivative(&l, &dir, x).unwrap();
                assert!((d - central).abs() < 1e-6, "k {k} x {x}: {d} vs {central}");
            }
        }
    }

    #[test]
    fn eigenpairs_give_the_eigenvalues_and_their_derivatives() {
        let n = 40;
        let h = 5.0 / (n - 1) as f64;
        let r = |s: f64, tau: f64| (-s * tau).exp() * (3.0 * tau).cos();
        let lags = |s: f64| (0..n).map(|k| r(s, k as f64 * h)).collect::<Vec<f64>>();
        let (values, vectors) = window_eigenpairs(&lags(0.7), h).unwrap();
        let mut sorted = values.clone();
        sorted.sort_by(|a, b| b.total_cmp(a));
        let plain = super::super::mean_square::window_eigenvalues(&lags(0.7), h).unwrap();
        for (a, b) in sorted.iter().zip(&plain) {
            assert!((a - b).abs() < 1e-13, "{a} vs {b}");
        }
        // dR/ds = -tau R; the sum of the derivatives is that of the trace, and the largest
        // eigenvalue's derivative matches central differences.
        let dlags: Vec<f64> = (0..n)
            .map(|k| -(k as f64 * h) * r(0.7, k as f64 * h))
            .collect();
        let d = eigenvalue_derivatives(&vectors, &dlags);
        assert!(d.iter().sum::<f64>().abs() < 1e-12, "the trace is R(0)");
        let top = (0..values.len())
            .max_by(|&a, &b| values[a].total_cmp(&values[b]))
            .unwrap();
        let e = 1e-5;
        let largest =
            |s: f64| super::super::mean_square::window_eigenvalues(&lags(s), h).unwrap()[0];
        let central = (largest(0.7 + e) - largest(0.7 - e)) / (2.0 * e);
        assert!((d[top] - central).abs() < 1e-8, "{} vs {central}", d[top]);
    }
}
