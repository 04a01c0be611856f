//! The law of the mean square of a stationary Gaussian process over a finite window, and its
//! percentiles: EN 12299 takes the 95th (and 50th) percentile of 5-s RMS values.
//!
//! Over a window of length `T` the mean square `Q = (1/T) int_0^T a(t)^2 dt` of a zero-mean
//! Gaussian `a` with autocovariance `R` is the quadratic form `Q = sum_k l_k Z_k^2`, `Z_k`
//! independent standard normals and `l_k` the eigenvalues of the operator
//! `(K x)(t) = (1/T) int_0^T R(t - s) x(s) ds` (Karhunen-Loeve). The operator is discretised
//! by Nystrom's method on `N` equally spaced nodes with fourth-order end-corrected trapezoid
//! weights `w` (3/8, 7/6, 23/24, 1, .., 1, 23/24, 7/6, 3/8 times the step): the symmetric
//! matrix `A_ij = sqrt(w_i w_j) R(t_i - t_j) / T`, whose trace is `R(0)` exactly, so the mean
//! of `Q` is kept. `A` is centrosymmetric: its eigenvalues are those of two half-size
//! symmetric blocks.
//!
//! The distribution of `sum_k l_k Z_k^2` comes from Imhof's (1961) inversion of its
//! characteristic function, `P(Q > x) = 1/2 + (1/pi) int_0^inf sin(theta(u)) / (u rho(u)) du`
//! with `theta(u) = (1/2) sum_k atan(l_k u) - x u / 2` and
//! `rho(u) = prod_k (1 + l_k^2 u^2)^(1/4)`, integrated by adaptive Gauss-Kronrod up to a
//! bound past which the tail is below the tolerance (`rho` grows at least as
//! `prod (l_k u)^(1/2)` over the weights with `l_k u >= 1`).

use nalgebra::DMatrix;

use crate::ground::quadrature::integrate;

/// The law of a weighted sum of independent chi-square variables of one degree of freedom,
/// `Q = sum_k l_k Z_k^2` with every `l_k >= 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct ChiSquareMix {
    /// The weights, largest first; zeros dropped.
    weights: Vec<f64>,
}

/// Absolute accuracy of the distribution function.
const CDF_TOLERANCE: f64 = 1e-11;
/// `l U` below which a weight is summed by its series.
const SMALL: f64 = 0.01;

impl ChiSquareMix {
    /// The law of `sum l_k Z_k^2`; negative weights of rounding size are dropped, `None` if a
    /// weight is not finite or one is negative beyond rounding, or none is positive.
    pub fn new(weights: &[f64]) -> Option<ChiSquareMix> {
        let top = weights.iter().fold(0.0f64, |m, &l| m.max(l));
        if !weights.iter().all(|l| l.is_finite()) || top <= 0.0 {
            return None;
        }
        if weights.iter().any(|&l| l < -1e-9 * top) {
            return None;
        }
        let mut w: Vec<f64> = weights.iter().copied().filter(|&l| l > 0.0).collect();
        w.sort_by(|a, b| b.total_cmp(a));
        Some(ChiSquareMix { weights: w })
    }

    /// The weights, largest first.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// `E Q = sum l_k`.
    pub fn mean(&self) -> f64 {
        self.weights.iter().sum()
    }

    /// `Var Q = 2 sum l_k^2`.
    pub fn variance(&self) -> f64 {
        2.0 * self.weights.iter().map(|l| l * l).sum::<f64>()
    }

    /// `P(Q <= x)`, to about 1e-11 absolute.
    pub fn cdf(&self, x: f64) -> f64 {
        self.distribution(x).0
    }

    /// `(P(Q <= x), the density at x)`: the density is
    /// `(1/2pi) int_0^inf cos(theta(u)) / rho(u) du`, the derivative of Imhof's integral.
    pub fn distribution(&self, x: f64) -> (f64, f64) {
        if x <= 0.0 {
            return (0.0, 0.0);
        }
        let upper = self.upper_limit(x, 0.1 * CDF_TOLERANCE);
        let phase = Phase::new(&self.weights, upper);
        let integrand = |u: f64, out: &mut [f64]| {
            if u == 0.0 {
                out[0] = 0.5 * (self.mean() - x);
                out[1] = 1.0;
                return;
            }
            let (theta, log_rho) = phase.at(u, x);
            let inv_rho = (-log_rho).exp();
            out[0] = theta.sin() * inv_rho / u;
            out[1] = theta.cos() * inv_rho;
        };
        let mut f = |u: f64, out: &mut [f64]| integrand(u, out);
        // The integral is of order one: its error is held to CDF_TOLERANCE absolute.
        let q = integrate(&mut f, &pieces(upper, x), 2, CDF_TOLERANCE, 1.0, 20_000_000);
        let exceed = 0.5 + q.values[0] / std::f64::consts::PI;
        let density = q.values[1] / (2.0 * std::f64::consts::PI);
        ((1.0 - exceed).clamp(0.0, 1.0), density.max(0.0))
    }

    /// The upper limit `U` of Imhof's integral at `x` past which its tail is below `tail`.
    /// Past `U` the envelope `g = 1 / (u rho(u))` falls at least as `g(U) (U/u)^(1 + m/2)`, m
    /// the weights with `l U >= 1`, so the tail is at most `2 U g(U) / m`; or, where the
    /// phase's rate `theta' = (1/2) sum l / (1 + l^2 u^2) - x/2` is below -x/4, at most
    /// `2 g(U) / (x/4)` (second mean value theorem).
    pub(crate) fn upper_limit(&self, x: f64, tail_bound: f64) -> f64 {
        let w = &self.weights;
        let envelope = |u: f64| -> f64 {
            let log_rho: f64 = w
                .iter()
                .map(|&l| 0.25 * (l * u).mul_add(l * u, 1.0).ln())
                .sum();
            1.0 / (u * log_rho.exp())
        };
        let rate = |u: f64| -> f64 { w.iter().map(|&l| 0.5 * l / (1.0 + (l * u).powi(2))).sum() };
        let tail = |u: f64| -> f64 {
            let g = envelope(u);
            let m = w.iter().filter(|&&l| l * u >= 1.0).count();
            let plain = if m > 0 {
                2.0 * u * g / m as f64
            } else {
                f64::INFINITY
            };
            let oscillating = if rate(u) <= 0.25 * x {
                8.0 * g / x
            } else {
                f64::INFINITY
            };
            plain.min(oscillating)
        };
        let mut upper = 1.0 / w[0];
        while tail(upper) > tail_bound && upper < 1e9 / w[0] {
            upper *= 1.25;
        }
        upper
    }

    /// The `p` quantile (0 < p < 1), to 1e-12 relative: Newton's method on the distribution
    /// function from the mean, its steps kept inside the bracket found so far (bisection
    /// when one would leave it).
    pub fn quantile(&self, p: f64) -> Option<f64> {
        self.quantile_from(p, self.mean())
    }

    /// [`Self::quantile`] with Newton's method started at `guess` (a previous approximation
    /// saves its steps); a guess that is not positive and finite starts from the mean.
    pub fn quantile_from(&self, p: f64, guess: f64) -> Option<f64> {
        if !(p > 0.0 && p < 1.0) {
            return None;
        }
        let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
        let mut x = if guess.is_finite() && guess > 0.0 {
            guess
        } else {
            self.mean()
        };
        for _ in 0..200 {
            let (c, d) = self.distribution(x);
            if c < p {
                lo = x;
            } else {
                hi = x;
            }
            let newton = x - (c - p) / d;
            let next = if d > 0.0 && newton > lo && newton < hi {
                newton
            } else if hi.is_finite() {
                0.5 * (lo + hi)
            } else {
                2.0 * x.max(self.mean())
            };
            if (next - x).abs() <= 1e-12 * x || (hi.is_finite() && hi - lo <= 1e-12 * hi) {
                return Some(next);
            }
            x = next;
        }
        None
    }
}

/// `theta(u) + x u / 2` and `ln rho(u)` of Imhof's integrand for weights largest first, up
/// to an upper limit: weights with `l U < 0.01` enter through power sums (`atan(z) = z -
/// z^3/3 + z^5/5` and `ln(1 + z^2) = z^2 - z^4/2 + z^6/3`, to below 1e-15 relative); the
/// large ones three at a time, since `prod (1 + i l u)` of three has an argument in
/// `[0, 3 pi / 2)`: one `atan2` (lifted past pi) and one `ln` serve three weights.
pub(crate) struct Phase<'w> {
    large: &'w [f64],
    sums: [f64; 6],
}

impl<'w> Phase<'w> {
    pub(crate) fn new(weights: &'w [f64], upper: f64) -> Phase<'w> {
        let split = weights.partition_point(|&l| l * upper >= SMALL);
        let (large, small) = weights.split_at(split);
        let sums = std::array::from_fn(|k| small.iter().map(|l| l.powi(k as i32 + 1)).sum());
        Phase { large, sums }
    }

    /// `(theta(u), ln rho(u))` at `x`.
    pub(crate) fn at(&self, u: f64, x: f64) -> (f64, f64) {
        let sums = &self.sums;
        let (u2, u3) = (u * u, u * u * u);
        let mut theta =
            -0.5 * x * u + 0.5 * (sums[0] * u - sums[2] * u3 / 3.0 + sums[4] * u3 * u2 / 5.0);
        let mut log_rho = 0.25 * (sums[1] * u2 - sums[3] * u2 * u2 / 2.0 + sums[5] * u3 * u3 / 3.0);
        for group in self.large.chunks(3) {
            let (mut re, mut im) = (1.0f64, 0.0f64);
            for &l in group {
                let z = l * u;
                (re, im) = (re - im * z, im + re * z);
            }
            let mut arg = im.atan2(re);
            if arg < 0.0 {
                arg += 2.0 * std::f64::consts::PI;
            }
            theta += 0.5 * arg;
            log_rho += 0.25 * re.hypot(im).ln() * 2.0;
        }
        (theta, log_rho)
    }
}

/// Breakpoints of `[0, upper]` about a quarter of the phase's period `4 pi / x` apart.
pub(crate) fn pieces(upper: f64, x: f64) -> Vec<f64> {
    let pieces = ((upper * x / std::f64::consts::PI).ceil() as usize).clamp(8, 200_000);
    (0..=pieces)
        .map(|k| upper * k as f64 / pieces as f64)
        .collect()
}

/// Fourth-order end-corrected trapezoid weights of `n >= 6` nodes a step `h` apart.
fn weights(n: usize, h: f64) -> Vec<f64> {
    const ENDS: [f64; 3] = [3.0 / 8.0, 7.0 / 6.0, 23.0 / 24.0];
    let mut w = vec![h; n];
    for (k, e) in ENDS.iter().enumerate() {
        w[k] = e * h;
        w[n - 1 - k] = e * h;
    }
    w
}

/// The eigenvalues of the window's covariance operator, discretised on `covariance.len()`
/// nodes: `covariance[k] = R(k h)` for `k = 0..N` (`N` even, at least 6), spanning the
/// window `T = (N - 1) h`; `None` if `N` is odd or too small, or a value is not finite.
pub fn window_eigenvalues(covariance: &[f64], h: f64) -> Option<Vec<f64>> {
    let (_, [plus, minus]) = half_blocks(covariance, h)?;
    let (plus, minus) = (plus.symmetric_eigenvalues(), minus.symmetric_eigenvalues());
    let mut values: Vec<f64> = plus.iter().chain(minus.iter()).copied().collect();
    values.sort_by(|x, y| y.total_cmp(x));
    Some(values)
}

/// The Nystrom matrix's scaling `s_i = sqrt(w_i / T)` and its centrosymmetric halves
/// `A11 + A12 J` and `A11 - A12 J` (`A = [[A11, A12], [J A12 J, J A11 J]]`, whose eigenvalues
/// are theirs), for the lags `covariance[k] = R(k h)`; `None` as [`window_eigenvalues`] says.
pub(crate) fn half_blocks(covariance: &[f64], h: f64) -> Option<(Vec<f64>, [DMatrix<f64>; 2])> {
    let n = covariance.len();
    if n < 6 || n % 2 == 1 || !covariance.iter().all(|r| r.is_finite()) || h.is_nan() || h <= 0.0 {
        return None;
    }
    let t = (n - 1) as f64 * h;
    let s: Vec<f64> = weights(n, h).iter().map(|w| (w / t).sqrt()).collect();
    let a = |i: usize, j: usize| s[i] * s[j] * covariance[i.abs_diff(j)];
    let m = n / 2;
    let half = |sign: f64| DMatrix::from_fn(m, m, |i, j| a(i, j) + sign * a(i, n - 1 - j));
    let blocks = [half(1.0), half(-1.0)];
    Some((s, blocks))
}

#[cfg(test)]
#[path = "mean_square_tests.rs"]
mod tests;
