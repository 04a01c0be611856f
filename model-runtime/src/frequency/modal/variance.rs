//! The exact variance by residues, over simple poles and cluster blocks.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::block::BlockPart;
use super::spectrum::Spectrum;
use super::{Residues, ZERO};
use crate::ground::jet::Jet;
use crate::spectra::track::Rational;

pub(super) const I: Complex64 = Complex64 { re: 0.0, im: 1.0 };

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

/// One input pair, oriented so that its delay difference is non-negative (for the blocks'
/// series).
struct Pair {
    p: usize,
    q: usize,
    weight: f64,
    delta: f64,
}

/// Every unordered pair of inputs once, oriented `tau_p >= tau_q` (the lower index first on a
/// tie), weighted 2 (1 for an input with itself).
fn pairs(tau: &[f64]) -> Vec<Pair> {
    let ni = tau.len();
    let mut pairs = Vec::with_capacity(ni * (ni + 1) / 2);
    for j in 0..ni {
        for k in j..ni {
            let (p, q) = if tau[j] >= tau[k] { (j, k) } else { (k, j) };
            pairs.push(Pair {
                p,
                q,
                weight: if j == k { 1.0 } else { 2.0 },
                delta: tau[p] - tau[q],
            });
        }
    }
    pairs
}

/// The inputs in the pairs' orientation: delays descending, the lower index first on a tie,
/// so that each input is the `p` of a pair with every input after it.
pub(super) fn delay_order(tau: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..tau.len()).collect();
    order.sort_by(|&x, &y| tau[y].total_cmp(&tau[x]).then(x.cmp(&y)));
    order
}

/// `sum_pairs weight A_p B_q exp(s (tau_p - tau_q))` for one rate `s` in O(inputs) rather than
/// O(inputs^2): along the inputs in [`delay_order`], the sum over the inputs ahead of each one
/// is carried forward by the factor `exp(s (tau_prev - tau_next))`, of modulus at most 1 for
/// `Re s <= 0` (no overflow however long the train).
pub(super) struct Chain<'a> {
    order: &'a [usize],
    /// Between consecutive inputs of `order`: the delay step (s, non-negative).
    steps: Vec<f64>,
    factors: Vec<Complex64>,
    moduli: Vec<f64>,
}

impl<'a> Chain<'a> {
    pub(super) fn new(tau: &[f64], order: &'a [usize]) -> Self {
        let steps: Vec<f64> = order.windows(2).map(|w| tau[w[0]] - tau[w[1]]).collect();
        let n = steps.len();
        Chain {
            order,
            steps,
            factors: vec![ZERO; n],
            moduli: vec![0.0; n],
        }
    }

    pub(super) fn set_rate(&mut self, s: Complex64) {
        for ((f, m), &d) in self
            .factors
            .iter_mut()
            .zip(&mut self.moduli)
            .zip(&self.steps)
        {
            *f = (s * d).exp();
            *m = (s.re * d).exp();
        }
    }

    /// The weighted pair sum of `a` (the `p` side) and `b` (the `q` side), and the sum of the
    /// moduli of its terms.
    pub(super) fn sum(&self, a: &[Complex64], b: &[Complex64]) -> (Complex64, f64) {
        let (mut ahead, mut ahead_size) = (ZERO, 0.0);
        let (mut total, mut size) = (ZERO, 0.0);
        for (m, &q) in self.order.iter().enumerate() {
            if m > 0 {
                let prev = self.order[m - 1];
                ahead = (ahead + a[prev]) * self.factors[m - 1];
                ahead_size = (ahead_size + a[prev].norm()) * self.moduli[m - 1];
            }
            total += b[q] * (a[q] + 2.0 * ahead);
            size += b[q].norm() * (a[q].norm() + 2.0 * ahead_size);
        }
        (total, size)
    }
}

impl Chain<'_> {
    /// The coefficients `w` of [`Chain::value`] in its first argument, `value(x, b) = w . x`,
    /// into `w`:
    /// `w_p = b_p + 2 sum_{q after p} b_q exp(s (tau_p - tau_q))` (a pass from the back).
    pub(super) fn coefficients(&self, b: &[Complex64], w: &mut [Complex64]) {
        let mut behind = ZERO;
        for m in (0..self.order.len()).rev() {
            if m + 1 < self.order.len() {
                behind = (behind + b[self.order[m + 1]]) * self.factors[m];
            }
            let p = self.order[m];
            w[p] = b[p] + 2.0 * behind;
        }
    }

    /// The coefficients `v` of [`Chain::value`] in its second argument, `value(a, y) = v . y`,
    /// into `v`:
    /// `v_q = a_q + 2 sum_{p before q} a_p exp(s (tau_p - tau_q))` (a pass from the front).
    pub(super) fn second_coefficients(&self, a: &[Complex64], v: &mut [Complex64]) {
        let mut ahead = ZERO;
        for (m, &q) in self.order.iter().enumerate() {
            if m > 0 {
                let prev = self.order[m - 1];
                ahead = (ahead + a[prev]) * self.factors[m - 1];
            }
            v[q] = a[q] + 2.0 * ahead;
        }
    }

    /// [`Chain::sum`]'s value alone (no moduli).
    pub(super) fn value(&self, a: &[Complex64], b: &[Complex64]) -> Complex64 {
        let mut ahead = ZERO;
        let mut total = ZERO;
        for (m, &q) in self.order.iter().enumerate() {
            if m > 0 {
                let prev = self.order[m - 1];
                ahead = (ahead + a[prev]) * self.factors[m - 1];
            }
            total += b[q] * (a[q] + 2.0 * ahead);
        }
        total
    }

    /// The derivative of [`Chain::sum`]'s value with respect to the rate `s`:
    /// `sum_pairs weight A_p B_q (tau_p - tau_q) exp(s (tau_p - tau_q))`.
    pub(super) fn sum_rate_derivative(&self, a: &[Complex64], b: &[Complex64]) -> Complex64 {
        let (mut ahead, mut ahead_ds) = (ZERO, ZERO);
        let mut total = ZERO;
        for (m, &q) in self.order.iter().enumerate() {
            if m > 0 {
                let prev = self.order[m - 1];
                let carried = (ahead + a[prev]) * self.factors[m - 1];
                ahead_ds = ahead_ds * self.factors[m - 1] + carried * self.steps[m - 1];
                ahead = carried;
            }
            total += b[q] * 2.0 * ahead_ds;
        }
        total
    }
}

impl Residues<'_> {
    pub(super) fn exact_variance(
        &self,
        track: &Rational,
        v: f64,
        power: i32,
    ) -> Option<(Vec<f64>, Vec<f64>)> {
        let (no, ni) = (self.no, self.ni);
        let block = no * ni;
        let spectrum = Spectrum::new(track, power)?;
        // Spectrum times w^p at the poles w = i s_r of Y(-w).
        let g_at: Vec<Complex64> = self.sum.poles.iter().map(|&s| spectrum.g(s)).collect();
        // The spectrum's lower poles w = -i c: Y(-ic) and Y(ic) with the residue of G w^p.
        let mut ym = vec![vec![ZERO; block]; spectrum.poles.len()];
        let mut yp = vec![vec![ZERO; block]; spectrum.poles.len()];
        for (ci, &(c, _)) in spectrum.poles.iter().enumerate() {
            // Y(w) at w = -ic is sum_r R / (i(-ic) - s) = sum_r R / (c - s).
            self.sum.at(Complex64::new(c, 0.0), &mut ym[ci]);
            // Y(w) at w = +ic: sum_r R / (-c - s).
            self.sum.at(Complex64::new(-c, 0.0), &mut yp[ci]);
        }
        let tau = crate::frequency::response::delays(self.positions, v);
        let order = delay_order(&tau);
        let mut var = vec![0.0; no];
        let mut magnitude = vec![0.0; no];
        // Simple poles: i g(s_r) Y_op(-i s_r) R_oq exp(s_r (tau_p - tau_q)) over the input pairs.
        let mut chain = Chain::new(&tau, &order);
        for (r, (&s, &g)) in self.sum.poles.iter().zip(&g_at).enumerate() {
            chain.set_rate(s);
            let at = &self.at_poles.values[self.at_poles.offsets[r]..];
            // The outputs the pole reaches (on the others its residues, so its terms, are 0);
            // its residue row is `c v`, and the pair sum is linear in it.
            for (k, o) in self.sum.support[r].rows(no).into_iter().enumerate() {
                let (c, c_norm, row) = self.sum.residues.row(r, o);
                let (sum, size) = chain.sum(&at[k * ni..(k + 1) * ni], row);
                var[o] += (I * g * c * sum).im;
                magnitude[o] += g.norm() * c_norm * size;
            }
        }
        // The spectrum's lower poles: Res G exp(-c (tau_p - tau_q)) Y_op(-ic) Y_oq(ic).
        for (ci, &(c, res)) in spectrum.poles.iter().enumerate() {
            chain.set_rate(Complex64::new(-c, 0.0));
            for o in 0..no {
                let row = o * ni..(o + 1) * ni;
                let (sum, size) = chain.sum(&ym[ci][row.clone()], &yp[ci][row]);
                var[o] += (res * sum).im;
                magnitude[o] += res.norm() * size;
            }
        }
        let pairs = pairs(&tau);
        let max_delta = pairs.iter().map(|p| p.delta).fold(0.0, f64::max);
        let mut tails = vec![0.0; no];
        for (index, bp) in self.sum.blocks.iter().enumerate() {
            let sums = (&mut var[..], &mut magnitude[..], &mut tails[..]);
            self.block_terms(index, bp, &pairs, &spectrum, max_delta, sums)?;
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
        spectrum: &Spectrum,
        max_delta: f64,
        (var, magnitude, tails): (&mut [f64], &mut [f64], &mut [f64]),
    ) -> Option<()> {
        let no = self.no;
        let mu = bp.centre;
        // h is analytic within the distance to the mirrored poles and the spectrum's poles.
        let mirrored = self
            .sum
            .poles
            .iter()
            .copied()
            .chain(
                self.sum
                    .blocks
                    .iter()
                    .flat_map(|b| b.values.iter().copied()),
            )
            .map(|s| (mu + s).norm());
        let radius = mirrored.fold(spectrum.distance(mu), f64::min);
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
        let g = spectrum.jet(mu, degree)?;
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
        for (r, &s) in self.sum.poles.iter().enumerate() {
            let pole = Jet::pole(-(mu + s), degree);
            for (d, c) in pole.0.iter().enumerate() {
                for x in 0..block {
                    y[d][(x / ni, x % ni)] += self.sum.residues.entry(r, x / ni, x % ni) * c;
                }
            }
        }
        for other in self.sum.blocks {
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
