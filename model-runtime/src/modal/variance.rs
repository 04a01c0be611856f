//! The exact variance by residues, over simple poles and cluster blocks.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::block::BlockPart;
use super::{eval, Residues, ZERO};
use crate::jet::Jet;
use crate::track::OreB176;

const I: Complex64 = Complex64 { re: 0.0, im: 1.0 };

/// The relative size (of all the terms of an output) below which the last two terms of a
/// block's series must fall; they are added to the error bound.
const SERIES_TOL: f64 = 1e-12;

/// The largest degree of a block's series (beyond its size minus one).
const MAX_EXTRA: usize = 60;

/// What a block's series needs that does not depend on the speed: the Taylor coefficients of
/// the receptances at the mirrored point, `Y(-(mu + e))` (`[d]`, outputs x inputs), and the
/// moments `c E^d b`, to the largest degree the series may use.
#[derive(Debug, Clone)]
pub(super) struct BlockSeries {
    y: Vec<DMatrix<Complex64>>,
    moments: Vec<DMatrix<Complex64>>,
}

/// One input pair, oriented so that its delay difference is non-negative.
struct Pair {
    p: usize,
    q: usize,
    weight: f64,
    delta: f64,
    /// `i g(s_r) exp(s_r delta)` at each simple pole.
    decay: Vec<Complex64>,
    /// The spectrum's lower poles' factors with `exp(-c delta)`.
    spectrum: [Complex64; 2],
}

impl Residues<'_> {
    pub(super) fn exact_variance(
        &self,
        track: &OreB176,
        v: f64,
        power: i32,
    ) -> Option<(Vec<f64>, Vec<f64>)> {
        let (no, ni) = (self.no, self.ni);
        let block = no * ni;
        let a = v * track.omega_c;
        let b = v * track.omega_r;
        let k0 = track.a * track.omega_c.powi(2) * v.powi(3);
        let wp = |w: Complex64| {
            if power == 0 {
                Complex64::new(1.0, 0.0)
            } else {
                w.powi(power)
            }
        };
        // Spectrum times w^p at the poles w = i s_r of Y(-w).
        let g_at: Vec<Complex64> = self
            .poles
            .iter()
            .map(|&s| {
                let s2 = s * s;
                Complex64::new(k0, 0.0) / ((a * a - s2) * (b * b - s2)) * wp(I * s)
            })
            .collect();
        // The spectrum's lower poles w = -i c, c in {a, b}: residue of G, w^p, Y(-ic), Y(ic).
        let mut ym = vec![vec![ZERO; block]; 2];
        let mut yp = vec![vec![ZERO; block]; 2];
        let mut g_res = [ZERO; 2];
        for (ci, (c, other)) in [(a, b), (b, a)].into_iter().enumerate() {
            // Y(w) at w = -ic is sum_r R / (i(-ic) - s) = sum_r R / (c - s).
            let (p, o, bl) = (self.poles, self.out, self.blocks);
            eval(p, o, bl, block, Complex64::new(c, 0.0), &mut ym[ci]);
            // Y(w) at w = +ic: sum_r R / (-c - s).
            eval(p, o, bl, block, Complex64::new(-c, 0.0), &mut yp[ci]);
            g_res[ci] = Complex64::new(k0, 0.0)
                / (Complex64::new(0.0, -2.0 * c) * (other * other - c * c))
                * wp(Complex64::new(0.0, -c));
        }
        let tau = crate::response::delays(self.positions, v);
        let mut pairs = Vec::with_capacity(ni * (ni + 1) / 2);
        for j in 0..ni {
            for k in j..ni {
                let (p, q) = if tau[j] >= tau[k] { (j, k) } else { (k, j) };
                let delta = tau[p] - tau[q];
                let weight = if j == k { 1.0 } else { 2.0 };
                let decay: Vec<Complex64> = self
                    .poles
                    .iter()
                    .zip(&g_at)
                    .map(|(&s, &g)| I * g * (s * delta).exp())
                    .collect();
                let spectrum = [g_res[0] * (-a * delta).exp(), g_res[1] * (-b * delta).exp()];
                pairs.push(Pair {
                    p,
                    q,
                    weight,
                    delta,
                    decay,
                    spectrum,
                });
            }
        }
        let mut var = vec![0.0; no];
        let mut magnitude = vec![0.0; no];
        for (o, (var, magnitude)) in var.iter_mut().zip(magnitude.iter_mut()).enumerate() {
            for pair in &pairs {
                let (p, q) = (pair.p, pair.q);
                let mut sum = ZERO;
                let mut size = 0.0;
                for (r, d) in pair.decay.iter().enumerate() {
                    let term = self.out[r * block + o * ni + q]
                        * self.at_poles[r * block + o * ni + p]
                        * d;
                    size += term.l1_norm();
                    sum += term;
                }
                for (ci, g) in pair.spectrum.iter().enumerate() {
                    let term = g * ym[ci][o * ni + p] * yp[ci][o * ni + q];
                    size += term.l1_norm();
                    sum += term;
                }
                *var += pair.weight * sum.im;
                *magnitude += pair.weight * size;
            }
        }
        let max_delta = pairs.iter().map(|p| p.delta).fold(0.0, f64::max);
        let mut tails = vec![0.0; no];
        for (index, bp) in self.blocks.iter().enumerate() {
            let sums = (&mut var[..], &mut magnitude[..], &mut tails[..]);
            self.block_terms(index, bp, &pairs, (a, b, k0, power), max_delta, sums)?;
        }
        // A cluster's series must have converged; its last terms bound what it left out.
        if tails
            .iter()
            .zip(&magnitude)
            .any(|(t, m)| t.is_nan() || *t > SERIES_TOL * m)
        {
            return None;
        }
        // Each term carries a few roundings of relative size eps.
        let err = magnitude
            .iter()
            .zip(&tails)
            .map(|(m, t)| 64.0 * f64::EPSILON * m + t)
            .collect();
        Some((var, err))
    }

    /// Adds a cluster's residues `c h(T) b` to every output's variance, with
    /// `h(s) = Y_op(-s) i g(s) exp(s delta)` summed as a Taylor series in `E = T - mu I`,
    /// with the size of its last two terms in `tails`; `None` when `h` is not analytic far
    /// enough around the cluster.
    #[allow(clippy::too_many_arguments)]
    fn block_terms(
        &self,
        index: usize,
        bp: &BlockPart,
        pairs: &[Pair],
        (a, b, k0, power): (f64, f64, f64, i32),
        max_delta: f64,
        (var, magnitude, tails): (&mut [f64], &mut [f64], &mut [f64]),
    ) -> Option<()> {
        let no = self.no;
        let mu = bp.centre;
        // h is analytic within the distance to the mirrored poles and the spectrum's poles.
        let mirrored = self
            .poles
            .iter()
            .copied()
            .chain(self.blocks.iter().flat_map(|b| b.values.iter().copied()))
            .map(|s| (mu + s).norm());
        let spectral = [a, -a, b, -b].map(|c| (mu - c).norm());
        let radius = mirrored.chain(spectral).fold(f64::INFINITY, f64::min);
        let spread = bp.spread();
        let ratio = (spread / radius).max(spread * max_delta);
        if ratio.is_nan() || ratio >= 0.5 {
            return None;
        }
        let extra = if ratio > 0.0 {
            ((1e-17f64).ln() / ratio.ln()).ceil() as usize
        } else {
            0
        };
        let degree = bp.size() - 1 + extra.clamp(2, MAX_EXTRA);
        // Cached with headroom for other speeds (whose delays change the degree); a call that
        // needs more than the cache holds computes its own.
        let computed;
        let cached = self.series.map(|cache| {
            cache[index].get_or_init(|| {
                let headroom = (2 * degree + 4).min(bp.size() - 1 + MAX_EXTRA);
                self.block_series(bp, headroom)
            })
        });
        let series = match cached {
            Some(s) if s.y.len() > degree => s,
            _ => {
                computed = self.block_series(bp, degree);
                &computed
            }
        };
        let (y_series, moments) = (&series.y, &series.moments);
        // i g(s) = i k0 (i s)^p / ((a^2 - s^2)(b^2 - s^2)) at s = mu + e.
        let s = Jet::variable(mu, degree);
        let s2 = s.mul(&s);
        let minus = Complex64::new(-1.0, 0.0);
        let den = Jet::constant(Complex64::new(a * a, 0.0), degree)
            .add(&s2.scale(minus))
            .mul(&Jet::constant(Complex64::new(b * b, 0.0), degree).add(&s2.scale(minus)));
        let mut g = den.recip()?.scale(I * k0);
        if power == 4 {
            g = g.mul(&s2).mul(&s2);
        }
        for pair in pairs {
            let ge = g.mul(&Jet::exp_scaled(mu, pair.delta, degree));
            for o in 0..no {
                let y = Jet((0..=degree).map(|d| y_series[d][(o, pair.p)]).collect());
                let h = y.mul(&ge);
                let terms: Vec<Complex64> = (0..=degree)
                    .map(|d| h.0[d] * moments[d][(o, pair.q)])
                    .collect();
                let size: f64 = terms.iter().map(|t| t.l1_norm()).sum();
                let tail = terms[degree].l1_norm() + terms[degree - 1].l1_norm();
                tails[o] += pair.weight * tail;
                var[o] += pair.weight * terms.iter().sum::<Complex64>().im;
                magnitude[o] += pair.weight * size;
            }
        }
        Some(())
    }

    /// The speed-independent part of block `bp`'s series, to `degree`.
    fn block_series(&self, bp: &BlockPart, degree: usize) -> BlockSeries {
        let (no, ni) = (self.no, self.ni);
        let block = no * ni;
        let mu = bp.centre;
        // Taylor coefficients of Y_op(-(mu + e)), [d][o * ni + p].
        let mut y: Vec<DMatrix<Complex64>> = vec![DMatrix::zeros(no, ni); degree + 1];
        for (r, &s) in self.poles.iter().enumerate() {
            let pole = Jet::pole(-(mu + s), degree);
            for (d, c) in pole.0.iter().enumerate() {
                for x in 0..block {
                    y[d][(x / ni, x % ni)] += self.out[r * block + x] * c;
                }
            }
        }
        for other in self.blocks {
            for (d, m) in other.resolvent_series(-mu, degree).into_iter().enumerate() {
                y[d] += m;
            }
        }
        BlockSeries {
            y,
            moments: bp.moments(degree),
        }
    }
}
