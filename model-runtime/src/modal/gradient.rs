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
//! `tau_j = (x_lead - x_j) / V` move with the input positions. Only forms of simple poles
//! (no cluster, no direct term) are differentiated here.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::variance::{delay_order, Chain, I};
use super::{ModalForm, ZERO};
use crate::system::DynSystem;
use crate::track::OreB176;

/// What each pole's derivatives need, computed once for every parameter.
struct Pole {
    s: Complex64,
    phi: Vec<Complex64>,
    alpha: Complex64,
    /// `P'(s) phi`.
    p1_phi: Vec<Complex64>,
    /// The held component and the LU of `P(s)` without its row and column.
    held: usize,
    lu: nalgebra::LU<Complex64, nalgebra::Dyn, nalgebra::Dyn>,
}

/// `A x` for a real matrix and a complex vector.
fn mul(a: &DMatrix<f64>, x: &[Complex64]) -> Vec<Complex64> {
    (0..a.nrows())
        .map(|i| (0..a.ncols()).map(|j| x[j] * a[(i, j)]).sum())
        .collect()
}

fn dot(x: &[Complex64], y: &[Complex64]) -> Complex64 {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}

impl ModalForm {
    /// `d(variance)/dp` of every output (`[parameter][output]`) at speed `v` (m/s) on `track`
    /// for the quantity whose PSD is `w^power` times the displacement PSD, for each system of
    /// matrix derivatives in `derivatives` (`dM, dC, dK, dKu, dCu, dMu, dO` and the input
    /// positions' derivatives, as `Model::derivative` gives them); `None` for a form with a
    /// cluster, an unresolved one or a direct term, or when an eigenvector's reduced system is
    /// singular.
    pub fn exact_variance_gradient(
        &self,
        track: &OreB176,
        v: f64,
        power: i32,
        derivatives: &[DynSystem],
    ) -> Option<Vec<Vec<f64>>> {
        if !self.out_blocks.is_empty() || !self.unresolved.is_empty() || self.direct_term() {
            return None;
        }
        let sys = &self.full;
        let (n, ni, no) = (self.n, self.ni, self.no);
        let poles = self.poles_for_gradient()?;
        let nr = poles.len();
        // The residues' factors and the receptances at the mirrored poles and the spectrum's.
        let a: Vec<Vec<Complex64>> = poles.iter().map(|p| neg(&mul(&sys.out, &p.phi))).collect();
        let b: Vec<Vec<Complex64>> = poles
            .iter()
            .map(|p| {
                (0..ni)
                    .map(|j| {
                        (0..n)
                            .map(|i| p.phi[i] * (p.s * sys.cu[(i, j)] + sys.ku[(i, j)]))
                            .sum::<Complex64>()
                            / p.alpha
                    })
                    .collect()
            })
            .collect();
        let y_at = |z: Complex64| -> Vec<Complex64> {
            let mut y = vec![ZERO; no * ni];
            for (r, p) in poles.iter().enumerate() {
                let f = (z - p.s).inv();
                for o in 0..no {
                    let c = a[r][o] * f;
                    for j in 0..ni {
                        y[o * ni + j] += c * b[r][j];
                    }
                }
            }
            y
        };
        let (ca, cb) = (v * track.omega_c, v * track.omega_r);
        let k0 = track.a * track.omega_c.powi(2) * v.powi(3);
        let wp = |w: Complex64| {
            if power == 0 {
                Complex64::new(1.0, 0.0)
            } else {
                w.powi(power)
            }
        };
        let g = |s: Complex64| {
            let s2 = s * s;
            Complex64::new(k0, 0.0) / ((ca * ca - s2) * (cb * cb - s2)) * wp(I * s)
        };
        // dg/ds of g(s) = k0 (i s)^p / ((ca^2 - s^2)(cb^2 - s^2)).
        let dg = |s: Complex64| {
            let s2 = s * s;
            let (u, w) = (ca * ca - s2, cb * cb - s2);
            let log_derivative =
                Complex64::new(f64::from(power), 0.0) / s + 2.0 * s / u + 2.0 * s / w;
            g(s) * log_derivative
        };
        let spectral: Vec<(f64, Complex64)> = [(ca, cb), (cb, ca)]
            .into_iter()
            .map(|(c, other)| {
                let res = Complex64::new(k0, 0.0)
                    / (Complex64::new(0.0, -2.0 * c) * (other * other - c * c))
                    * wp(Complex64::new(0.0, -c));
                (c, res)
            })
            .collect();
        let positions = sys.input_positions.as_slice();
        let tau = crate::response::delays(positions, v);
        let lead = (0..ni)
            .max_by(|&x, &y| positions[x].total_cmp(&positions[y]))
            .unwrap_or(0);
        let order = delay_order(&tau);
        let mut chain = Chain::new(&tau, &order);
        let at_mirror: Vec<Vec<Complex64>> = poles.iter().map(|p| y_at(-p.s)).collect();
        let at_spectrum: Vec<[Vec<Complex64>; 2]> = spectral
            .iter()
            .map(|&(c, _)| [y_at(Complex64::new(c, 0.0)), y_at(Complex64::new(-c, 0.0))])
            .collect();
        let mut out = Vec::with_capacity(derivatives.len());
        for d in derivatives {
            // The poles' and residues' derivatives.
            let mut ds = vec![ZERO; nr];
            let mut da = vec![vec![ZERO; no]; nr];
            let mut db = vec![vec![ZERO; ni]; nr];
            for (r, p) in poles.iter().enumerate() {
                let s = p.s;
                let dp_phi: Vec<Complex64> = (0..n)
                    .map(|i| {
                        (0..n)
                            .map(|j| {
                                p.phi[j] * (s * s * d.m[(i, j)] + s * d.c[(i, j)] + d.k[(i, j)])
                            })
                            .sum()
                    })
                    .collect();
                ds[r] = -dot(&p.phi, &dp_phi) / p.alpha;
                let rhs: Vec<Complex64> =
                    (0..n).map(|i| -(dp_phi[i] + ds[r] * p.p1_phi[i])).collect();
                let reduced = nalgebra::DVector::from_iterator(
                    n - 1,
                    (0..n).filter(|&i| i != p.held).map(|i| rhs[i]),
                );
                let x = p.lu.solve(&reduced)?;
                let mut dphi = vec![ZERO; n];
                for (k, i) in (0..n).filter(|&i| i != p.held).enumerate() {
                    dphi[i] = x[k];
                }
                // d alpha = 2 dphi^T P'(s) phi + phi^T (2 ds M + 2 s dM + dC) phi.
                let inner: Vec<Complex64> = (0..n)
                    .map(|i| {
                        (0..n)
                            .map(|j| {
                                p.phi[j]
                                    * (2.0 * ds[r] * sys.m[(i, j)]
                                        + 2.0 * s * d.m[(i, j)]
                                        + d.c[(i, j)])
                            })
                            .sum()
                    })
                    .collect();
                let dalpha = 2.0 * dot(&dphi, &p.p1_phi) + dot(&p.phi, &inner);
                let o_dphi = mul(&sys.out, &dphi);
                let do_phi = mul(&d.out, &p.phi);
                for o in 0..no {
                    da[r][o] = -(o_dphi[o] + do_phi[o]);
                }
                for j in 0..ni {
                    let mut num = ZERO;
                    for i in 0..n {
                        num += dphi[i] * (s * sys.cu[(i, j)] + sys.ku[(i, j)])
                            + p.phi[i] * (d.ku[(i, j)] + ds[r] * sys.cu[(i, j)] + s * d.cu[(i, j)]);
                    }
                    db[r][j] = num / p.alpha - b[r][j] * dalpha / p.alpha;
                }
            }
            // dY at a point z moving by dz.
            let dy_at = |z: Complex64, dz: Complex64| -> Vec<Complex64> {
                let mut y = vec![ZERO; no * ni];
                for r in 0..nr {
                    let f = (z - poles[r].s).inv();
                    let f2 = f * f * (ds[r] - dz);
                    for o in 0..no {
                        for j in 0..ni {
                            let dr = da[r][o] * b[r][j] + a[r][o] * db[r][j];
                            y[o * ni + j] += dr * f + a[r][o] * b[r][j] * f2;
                        }
                    }
                }
                y
            };
            let dx_lead = d.input_positions[lead];
            let dtau: Vec<f64> = (0..ni)
                .map(|j| (dx_lead - d.input_positions[j]) / v)
                .collect();
            let scaled = |x: &[Complex64], o: usize| -> Vec<Complex64> {
                (0..ni).map(|j| x[o * ni + j] * dtau[j]).collect()
            };
            let mut grad = vec![0.0; no];
            for r in 0..nr {
                let s = poles[r].s;
                chain.set_rate(s);
                let (g_r, dg_r) = (g(s), dg(s));
                let d_at = dy_at(-s, -ds[r]);
                for o in 0..no {
                    let row = o * ni..(o + 1) * ni;
                    let at = &at_mirror[r][row.clone()];
                    let res: Vec<Complex64> = (0..ni).map(|j| a[r][o] * b[r][j]).collect();
                    let dres: Vec<Complex64> = (0..ni)
                        .map(|j| da[r][o] * b[r][j] + a[r][o] * db[r][j])
                        .collect();
                    let (sum, _) = chain.sum(at, &res);
                    let (d1, _) = chain.sum(&d_at[row.clone()], &res);
                    let (d2, _) = chain.sum(at, &dres);
                    let d_rate = chain.sum_rate_derivative(at, &res) * ds[r];
                    let res_tau: Vec<Complex64> = (0..ni).map(|j| res[j] * dtau[j]).collect();
                    let (ta, _) = chain.sum(&scaled(&at_mirror[r], o), &res);
                    let (tb, _) = chain.sum(at, &res_tau);
                    let d_sum = d1 + d2 + d_rate + s * (ta - tb);
                    grad[o] += (I * (dg_r * ds[r] * sum + g_r * d_sum)).im;
                }
            }
            for (k, &(c, res)) in spectral.iter().enumerate() {
                let rate = Complex64::new(-c, 0.0);
                chain.set_rate(rate);
                let [ym, yp] = &at_spectrum[k];
                let dym = dy_at(Complex64::new(c, 0.0), ZERO);
                let dyp = dy_at(Complex64::new(-c, 0.0), ZERO);
                for o in 0..no {
                    let row = o * ni..(o + 1) * ni;
                    let (d1, _) = chain.sum(&dym[row.clone()], &yp[row.clone()]);
                    let (d2, _) = chain.sum(&ym[row.clone()], &dyp[row.clone()]);
                    let (ta, _) = chain.sum(&scaled(ym, o), &yp[row.clone()]);
                    let (tb, _) = chain.sum(&ym[row.clone()], &scaled(yp, o));
                    grad[o] += (res * (d1 + d2 + rate * (ta - tb))).im;
                }
            }
            out.push(grad);
        }
        Some(out)
    }

    /// Every simple pole with its eigenvector (`-dof_a`), `alpha`, `P'(s) phi` and the reduced
    /// LU; `None` when a reduced system is singular.
    fn poles_for_gradient(&self) -> Option<Vec<Pole>> {
        let (n, sys) = (self.n, &self.full);
        let mut out = Vec::with_capacity(self.simple.len());
        for (r, &s) in self.simple.iter().enumerate() {
            let phi: Vec<Complex64> = self.dof_a[r * n..(r + 1) * n].iter().map(|x| -x).collect();
            let p1 = DMatrix::from_fn(n, n, |i, j| 2.0 * s * sys.m[(i, j)] + sys.c[(i, j)]);
            let p1_phi: Vec<Complex64> = (0..n)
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
            out.push(Pole {
                s,
                phi,
                alpha,
                p1_phi,
                held,
                lu,
            });
        }
        Some(out)
    }
}

fn neg(x: &[Complex64]) -> Vec<Complex64> {
    x.iter().map(|z| -z).collect()
}
