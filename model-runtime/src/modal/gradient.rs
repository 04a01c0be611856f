//! The exact gradient of the variance by residues: the derivative of the residue sum of
//! [`super::variance`] with respect to a parameter, through the poles' and eigenvectors'
//! sensitivities (no differences).
//!
//! For a simple pole `s` with eigenvector `phi` (`P(s) phi = 0`, `P(s) = s^2 M + s C + K`,
//! `alpha = phi^T P'(s) phi`) and the derivatives `dM, dC, dK` of the matrices:
//! `ds = -phi^T dP(s) phi / alpha` with `dP(s) = s^2 dM + s dC + dK`, and `dphi` solves
//! `P(s) dphi = -(dP(s) + ds P'(s)) phi` with the eigenvector's largest component held (the
//! system with that row and column removed; the residues do not depend on the eigenvector's
//! scale, so any normalisation gives the same derivatives). The residue `R = a b^T`
//! (`a = -O phi`, `b = (phi^T Ku + s phi^T Cu) / alpha`) then has `dR = da b^T + a db^T`; the
//! receptances at a point `z` have `dY(z) = sum_q dR_q / (z - s_q) + R_q (ds_q - dz) /
//! (z - s_q)^2` (at the mirrored pole `z = -s_r`, `dz = -ds_r`); the delays
//! `tau_j = (x_lead - x_j) / V` move with the input positions. A weighting `H` (the
//! `weighted` module's form: the vehicle's residues times `H(s_r)`, the filter's poles fixed
//! with residues `c_m Y(p_m)`) is differentiated the same way, with `H'`. Only forms of
//! simple poles (no cluster, no direct term) are differentiated here.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::spectrum::Spectrum;
use super::variance::{delay_order, Chain, I};
use super::weighted::{filter_for, Filter};
use super::{ModalForm, ZERO};
use crate::system::DynSystem;
use crate::track::Rational;
use crate::weighting::Weighting;

type C = Complex64;

/// What each vehicle pole's derivatives need, computed once for every parameter.
struct Pole {
    s: C,
    phi: Vec<C>,
    alpha: C,
    /// `P'(s) phi`.
    p1_phi: Vec<C>,
    /// The held component and the LU of `P(s)` without its row and column.
    held: usize,
    lu: nalgebra::LU<C, nalgebra::Dyn, nalgebra::Dyn>,
    /// The residue's factors `a` (outputs) and `b` (inputs), the form's `out_a` and `forces`.
    a: Vec<C>,
    b: Vec<C>,
}

/// `A x` for a real matrix and a complex vector.
fn mul(a: &DMatrix<f64>, x: &[C]) -> Vec<C> {
    (0..a.nrows())
        .map(|i| (0..a.ncols()).map(|j| x[j] * a[(i, j)]).sum())
        .collect()
}

/// `x^T y`, not conjugated.
fn dot(x: &[C], y: &[C]) -> C {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}

/// `c x`, entry by entry.
fn scaled(x: &[C], c: C) -> Vec<C> {
    x.iter().map(|z| z * c).collect()
}

/// One pole of the (weighted) form in the residue sum: its rate and how it moves, its residues
/// and the receptances at its mirror, with their derivatives (`rows x inputs` each).
struct Term {
    s: C,
    ds: C,
    res: Vec<C>,
    dres: Vec<C>,
    at: Vec<C>,
    /// `None` for a vehicle pole, whose mirrored receptances' derivatives enter through
    /// [`Mirrored`] instead.
    dat: Option<Vec<C>>,
}

/// The vehicle poles' terms `sum_r Im(i g_r value(d[H Y](-s_r), R_r H(s_r)))` contracted once
/// with everything that does not depend on the parameter (the adjoint of the mirrored
/// receptances), so that each parameter costs `poles x outputs x inputs` rather than
/// `poles^2 x outputs x inputs`. With `w_ro` the coefficients of the pair sum in its first
/// argument, `beta_roq = b_q . w_ro`, `f_rq = 1 / (-s_r - s_q)`, `kappa_ro = i g_r H(-s_r)`:
/// `x1[o][q] = sum_r kappa f beta` (times `da_q[o]`), `x2[o][q] = a_q[o] sum_r kappa f^2 beta`
/// (times `ds_q`), `x3[o][r] = kappa sum_q f^2 a_q[o] beta - i g_r H'(-s_r) w . Y_o(-s_r)`
/// (times `ds_r`), `x4[o][q][j] = a_q[o] sum_r kappa f w_ro[j]` (times `db_q[j]`).
struct Mirrored {
    x1: Vec<C>,
    x2: Vec<C>,
    x3: Vec<C>,
    x4: Vec<C>,
}

impl Mirrored {
    fn new(
        poles: &[Pole],
        mirror: &[Vec<C>],
        h: &dyn Fn(C) -> C,
        dh: &dyn Fn(C) -> C,
        spectrum: &Spectrum,
        chain: &mut Chain,
        (no, ni): (usize, usize),
    ) -> Mirrored {
        let nr = poles.len();
        let (mut x1, mut x2) = (vec![ZERO; no * nr], vec![ZERO; no * nr]);
        let mut x3 = vec![ZERO; no * nr];
        let mut x4 = vec![ZERO; no * nr * ni];
        for (r, p) in poles.iter().enumerate() {
            chain.set_rate(p.s);
            let g = spectrum.g(p.s);
            let (hs, hm, dhm) = (h(p.s), h(-p.s), dh(-p.s));
            let kappa = I * g * hm;
            for o in 0..no {
                let res: Vec<C> = p.b.iter().map(|b| p.a[o] * b * hs).collect();
                let w = chain.coefficients(&res);
                let y = &mirror[r][o * ni..(o + 1) * ni];
                let gamma = dot(&w, y);
                let mut ds_r = -(I * g * dhm) * gamma;
                for (q, pq) in poles.iter().enumerate() {
                    let f = (-p.s - pq.s).inv();
                    let beta = dot(&pq.b, &w);
                    x1[o * nr + q] += kappa * f * beta;
                    x2[o * nr + q] += pq.a[o] * kappa * f * f * beta;
                    ds_r += kappa * f * f * pq.a[o] * beta;
                    let c = pq.a[o] * kappa * f;
                    for (x, wj) in x4[(o * nr + q) * ni..(o * nr + q + 1) * ni]
                        .iter_mut()
                        .zip(&w)
                    {
                        *x += c * wj;
                    }
                }
                x3[o * nr + r] += ds_r;
            }
        }
        Mirrored { x1, x2, x3, x4 }
    }

    /// Output `o`'s part for the pole sensitivities `sens`.
    fn contract(&self, o: usize, sens: &[PoleDerivative], poles: &[Pole], ni: usize) -> C {
        let nr = poles.len();
        let mut total = ZERO;
        for (q, d) in sens.iter().enumerate() {
            let k = o * nr + q;
            total += d.da[o] * self.x1[k] + d.ds * (self.x2[k] + self.x3[k]);
            total += dot(&d.db, &self.x4[k * ni..(k + 1) * ni]);
        }
        total
    }
}

/// The sensitivities of one vehicle pole to one parameter: `ds`, `da`, `db`.
struct PoleDerivative {
    ds: C,
    da: Vec<C>,
    db: Vec<C>,
}

impl ModalForm {
    /// `d(variance)/dp` of every output (`[parameter][output]`) at speed `v` (m/s) on `track`,
    /// of the quantity whose PSD is `w^power` times the displacement PSD or, with a
    /// `weighting`, of the weighted acceleration; for each system of matrix derivatives in
    /// `derivatives` (as `Model::derivative` gives them: `dM, dC, dK, dKu, dCu, dMu, dO` and
    /// the input positions'). `None` for a form with a cluster, an unresolved one or a direct
    /// term, a weighting without a filter form, or a singular reduced system.
    pub fn exact_variance_gradient(
        &self,
        track: &Rational,
        v: f64,
        power: i32,
        weighting: Option<Weighting>,
        derivatives: &[DynSystem],
    ) -> Option<Vec<Vec<f64>>> {
        if !self.out_blocks.is_empty() || !self.unresolved.is_empty() || self.direct_term() {
            return None;
        }
        let (filter, spectrum, power): (Option<Filter>, Rational, i32) = match weighting {
            Some(w) => {
                let (f, rest) = filter_for(w, track)?;
                (Some(f), rest, 0)
            }
            None => (None, track.clone(), power),
        };
        let h = |s: C| filter.as_ref().map_or(C::new(1.0, 0.0), |f| f.h(s));
        let dh = |s: C| filter.as_ref().map_or(ZERO, |f| f.dh(s));
        let poles = self.poles_for_gradient()?;
        let (ni, no) = (self.ni, self.no);
        let y_at = |z: C| {
            let mut y = vec![ZERO; no * ni];
            self.out_sum().at(z, &mut y);
            y
        };
        let filter_poles: &[(C, C)] = filter.as_ref().map_or(&[], |f| &f.poles);
        let spectrum = Spectrum::new(&spectrum, power)?;
        let positions = self.full.input_positions.as_slice();
        let tau = crate::response::delays(positions, v);
        let order = delay_order(&tau);
        let mut chain = Chain::new(&tau, &order);
        // The parts that do not depend on the parameter.
        let mirror: Vec<Vec<C>> = poles.iter().map(|p| y_at(-p.s)).collect();
        let at_filter: Vec<(Vec<C>, Vec<C>)> = filter_poles
            .iter()
            .map(|&(p, _)| (y_at(p), y_at(-p)))
            .collect();
        let at_spectrum: Vec<[Vec<C>; 2]> = spectrum
            .poles
            .iter()
            .map(|&(c, _)| [y_at(C::new(c, 0.0)), y_at(C::new(-c, 0.0))])
            .collect();
        let mirrored = Mirrored::new(&poles, &mirror, &h, &dh, &spectrum, &mut chain, (no, ni));
        let mut out = Vec::with_capacity(derivatives.len());
        for d in derivatives {
            let sens: Vec<PoleDerivative> = poles
                .iter()
                .map(|p| self.pole_derivative(p, d))
                .collect::<Option<_>>()?;
            // dY(z) = sum_q (f da_q + f^2 (ds_q - dz) a_q) b_q^T + f a_q db_q^T, f = 1/(z - s_q).
            let dy_at = |z: C, dz: C| -> Vec<C> {
                let mut y = vec![ZERO; no * ni];
                for (p, q) in poles.iter().zip(&sens) {
                    let f = (z - p.s).inv();
                    let f2 = f * f * (q.ds - dz);
                    for o in 0..no {
                        let (u, w) = (f * q.da[o] + f2 * p.a[o], f * p.a[o]);
                        for (slot, (b, db)) in y[o * ni..(o + 1) * ni]
                            .iter_mut()
                            .zip(p.b.iter().zip(&q.db))
                        {
                            *slot += u * b + w * db;
                        }
                    }
                }
                y
            };
            let mut terms = Vec::with_capacity(poles.len() + filter_poles.len());
            for ((p, q), at) in poles.iter().zip(&sens).zip(&mirror) {
                let (hs, dhs) = (h(p.s), dh(p.s));
                let hm = h(-p.s);
                let mut res = vec![ZERO; no * ni];
                let mut dres = vec![ZERO; no * ni];
                for o in 0..no {
                    for j in 0..ni {
                        let r = p.a[o] * p.b[j];
                        res[o * ni + j] = r * hs;
                        dres[o * ni + j] =
                            (q.da[o] * p.b[j] + p.a[o] * q.db[j]) * hs + r * dhs * q.ds;
                    }
                }
                terms.push(Term {
                    s: p.s,
                    ds: q.ds,
                    res,
                    dres,
                    at: scaled(at, hm),
                    dat: None,
                });
            }
            for (&(p, c), (y_p, y_m)) in filter_poles.iter().zip(&at_filter) {
                let hm = h(-p);
                terms.push(Term {
                    s: p,
                    ds: ZERO,
                    res: scaled(y_p, c),
                    dres: scaled(&dy_at(p, ZERO), c),
                    at: scaled(y_m, hm),
                    dat: Some(scaled(&dy_at(-p, ZERO), hm)),
                });
            }
            let dtau =
                crate::response::delay_derivatives(positions, d.input_positions.as_slice(), v);
            // `x` (rows of `ni`) with each input's entry times its delay's derivative.
            let moved = |x: &[C]| -> Vec<C> {
                x.iter()
                    .enumerate()
                    .map(|(e, z)| z * dtau[e % ni])
                    .collect()
            };
            let mut grad = vec![0.0; no];
            for t in &terms {
                chain.set_rate(t.s);
                let (g, dg) = (spectrum.g(t.s), spectrum.dg(t.s));
                let (at_moved, res_moved) = (moved(&t.at), moved(&t.res));
                for (o, slot) in grad.iter_mut().enumerate() {
                    let row = o * ni..(o + 1) * ni;
                    let (at, res) = (&t.at[row.clone()], &t.res[row.clone()]);
                    let sum = chain.value(at, res);
                    let d_at = t
                        .dat
                        .as_ref()
                        .map_or(ZERO, |dat| chain.value(&dat[row.clone()], res));
                    let d_res = chain.value(at, &t.dres[row.clone()]);
                    let d_rate = chain.sum_rate_derivative(at, res) * t.ds;
                    let ta = chain.value(&at_moved[row.clone()], res);
                    let tb = chain.value(at, &res_moved[row]);
                    let d_sum = d_at + d_res + d_rate + t.s * (ta - tb);
                    *slot += (I * (dg * t.ds * sum + g * d_sum)).im;
                }
            }
            for (o, slot) in grad.iter_mut().enumerate() {
                *slot += mirrored.contract(o, &sens, &poles, ni).im;
            }
            for (&(c, res), [ym, yp]) in spectrum.poles.iter().zip(&at_spectrum) {
                let rate = C::new(-c, 0.0);
                chain.set_rate(rate);
                let (hp, hn) = (h(C::new(c, 0.0)), h(C::new(-c, 0.0)));
                let (ym, yp) = (scaled(ym, hp), scaled(yp, hn));
                let dym = scaled(&dy_at(C::new(c, 0.0), ZERO), hp);
                let dyp = scaled(&dy_at(C::new(-c, 0.0), ZERO), hn);
                let (ym_moved, yp_moved) = (moved(&ym), moved(&yp));
                for (o, slot) in grad.iter_mut().enumerate() {
                    let row = o * ni..(o + 1) * ni;
                    let (m, p) = (&ym[row.clone()], &yp[row.clone()]);
                    let d1 = chain.value(&dym[row.clone()], p);
                    let d2 = chain.value(m, &dyp[row.clone()]);
                    let ta = chain.value(&ym_moved[row.clone()], p);
                    let tb = chain.value(m, &yp_moved[row]);
                    *slot += (res * (d1 + d2 + rate * (ta - tb))).im;
                }
            }
            out.push(grad);
        }
        Some(out)
    }

    /// `ds`, `da` and `db` of pole `p` for the matrix derivatives `d`; `None` when the
    /// reduced system cannot be solved.
    fn pole_derivative(&self, p: &Pole, d: &DynSystem) -> Option<PoleDerivative> {
        let (n, ni, sys) = (self.n, self.ni, &self.full);
        let s = p.s;
        let dp_phi: Vec<C> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| p.phi[j] * (s * s * d.m[(i, j)] + s * d.c[(i, j)] + d.k[(i, j)]))
                    .sum()
            })
            .collect();
        let ds = -dot(&p.phi, &dp_phi) / p.alpha;
        let rest: Vec<usize> = (0..n).filter(|&i| i != p.held).collect();
        let rhs = nalgebra::DVector::from_iterator(
            n - 1,
            rest.iter().map(|&i| -(dp_phi[i] + ds * p.p1_phi[i])),
        );
        let x = p.lu.solve(&rhs)?;
        let mut dphi = vec![ZERO; n];
        for (k, &i) in rest.iter().enumerate() {
            dphi[i] = x[k];
        }
        // d alpha = 2 dphi^T P'(s) phi + phi^T (2 ds M + 2 s dM + dC) phi.
        let inner: Vec<C> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        p.phi[j] * (2.0 * ds * sys.m[(i, j)] + 2.0 * s * d.m[(i, j)] + d.c[(i, j)])
                    })
                    .sum()
            })
            .collect();
        let dalpha = 2.0 * dot(&dphi, &p.p1_phi) + dot(&p.phi, &inner);
        let da: Vec<C> = mul(&sys.out, &dphi)
            .iter()
            .zip(mul(&d.out, &p.phi))
            .map(|(x, y)| -(x + y))
            .collect();
        let db = (0..ni)
            .map(|j| {
                let num: C = (0..n)
                    .map(|i| {
                        dphi[i] * (s * sys.cu[(i, j)] + sys.ku[(i, j)])
                            + p.phi[i] * (d.ku[(i, j)] + ds * sys.cu[(i, j)] + s * d.cu[(i, j)])
                    })
                    .sum();
                num / p.alpha - p.b[j] * dalpha / p.alpha
            })
            .collect();
        Some(PoleDerivative { ds, da, db })
    }

    /// Every simple pole with its eigenvector (`-dof_a`), `alpha`, `P'(s) phi`, the reduced
    /// LU and the residue's factors; `None` when a reduced system is singular.
    fn poles_for_gradient(&self) -> Option<Vec<Pole>> {
        let (n, ni, sys) = (self.n, self.ni, &self.full);
        let mut out = Vec::with_capacity(self.simple.len());
        for (r, &s) in self.simple.iter().enumerate() {
            let phi: Vec<C> = self.dof_a[r * n..(r + 1) * n].iter().map(|x| -x).collect();
            let p1 = DMatrix::from_fn(n, n, |i, j| 2.0 * s * sys.m[(i, j)] + sys.c[(i, j)]);
            let p1_phi: Vec<C> = (0..n)
                .map(|i| (0..n).map(|j| p1[(i, j)] * phi[j]).sum())
                .collect();
            let alpha = dot(&phi, &p1_phi);
            let held = (0..n)
                .max_by(|&x, &y| phi[x].norm_sqr().total_cmp(&phi[y].norm_sqr()))
                .unwrap_or(0);
            let rest: Vec<usize> = (0..n).filter(|&i| i != held).collect();
            let reduced = DMatrix::from_fn(n - 1, n - 1, |i, j| {
                let (i, j) = (rest[i], rest[j]);
                s * s * sys.m[(i, j)] + s * sys.c[(i, j)] + sys.k[(i, j)]
            });
            let lu = reduced.lu();
            if !lu.is_invertible() {
                return None;
            }
            // The residue's factors as the form keeps them.
            let a = self.out_a[r * self.no..(r + 1) * self.no].to_vec();
            let b = self.forces[r * ni..(r + 1) * ni].to_vec();
            out.push(Pole {
                s,
                phi,
                alpha,
                p1_phi,
                held,
                lu,
                a,
                b,
            });
        }
        Some(out)
    }
}
