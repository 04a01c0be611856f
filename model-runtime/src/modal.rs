//! Pole-residue form of the receptances, `Y(w) = sum_r R_r / (i w - s_r)`, and the exact RMS
//! by residues: no frequency discretisation.
//!
//! For symmetric M, C, K with eigenpairs `(s_r^2 M + s_r C + K) phi_r = 0` (all 2N roots),
//! `(s^2 M + s C + K)^-1 = sum_r phi_r phi_r^T / (a_r (s - s_r))`, `a_r = phi_r^T (2 s_r M + C) phi_r`,
//! so `Y_oj = -O (..)^-1 (Ku + s Cu)` has residues
//! `R_r,oj = -(O phi_r)_o (phi_r^T Ku_j + s_r phi_r^T Cu_j) / a_r` (the direct term vanishes
//! because `sum_r phi_r phi_r^T / a_r = 0`).
//!
//! The variance `(1/pi) int_0^inf G w^p |sum_j Y_j e^{-i w tau_j}|^2 dw` is
//! `(1/2pi) sum_jk int_R F_jk(w) e^{-i w (tau_j - tau_k)} dw` with the rational
//! `F_jk = G(w) w^p Y_j(w) Y_k(-w)`. Taking the orientation with `tau_j >= tau_k` (the pair's
//! transpose is the complex conjugate) and closing the contour in the lower half plane, the
//! poles are `w = i s_r` (from `Y_k(-w)`) and `w = -i V Oc`, `-i V Or` (from the ORE B176
//! spectrum); the integral is `-2 pi i` times their residues.

use num_complex::Complex64;

use crate::modes::Eigen;
use crate::system::{DynSystem, LinearSystem};
use crate::track::OreB176;
use crate::weighting::Weighting;

const I: Complex64 = Complex64 { re: 0.0, im: 1.0 };

/// `sum_r R_r / (z - s_r)` for each of `rows` x `ni` entries at the complex point `z`.
fn eval(
    poles: &[Complex64],
    residues: &[Complex64],
    rows: usize,
    ni: usize,
    z: Complex64,
    out: &mut [Complex64],
) {
    out.fill(Complex64::new(0.0, 0.0));
    let block = rows * ni;
    for (r, &s) in poles.iter().enumerate() {
        let f = (z - s).inv();
        for (slot, res) in out.iter_mut().zip(&residues[r * block..(r + 1) * block]) {
            *slot += res * f;
        }
    }
}

/// `[r][o][j]`: `Y_oj(i s_r)` at every pole, for residues `[r][o][j]`.
fn at_poles(poles: &[Complex64], residues: &[Complex64], block: usize) -> Vec<Complex64> {
    let nr = poles.len();
    let mut out = vec![Complex64::new(0.0, 0.0); nr * block];
    for r in 0..nr {
        for q in 0..nr {
            let inv = (-poles[r] - poles[q]).inv();
            let (dst, src) = (r * block, q * block);
            for x in 0..block {
                out[dst + x] += residues[src + x] * inv;
            }
        }
    }
    out
}

/// Output receptances as poles and residues only: what the exact variance needs.
struct Residues<'a> {
    poles: &'a [Complex64],
    out: &'a [Complex64],
    at_poles: &'a [Complex64],
    positions: &'a [f64],
    ni: usize,
    no: usize,
}

/// Receptances in pole-residue form, built once per parameter set.
#[derive(Debug, Clone)]
pub struct ModalForm {
    n: usize,
    ni: usize,
    no: usize,
    poles: Vec<Complex64>,
    /// `[r][o][j]`: output residues.
    out_residues: Vec<Complex64>,
    /// `[r][i][j]`: coordinate residues.
    dof_residues: Vec<Complex64>,
    /// `[r][o][j]`: `Y_oj(i s_r)`, independent of the speed.
    at_poles: Vec<Complex64>,
    positions: Vec<f64>,
    full: DynSystem,
}

impl ModalForm {
    /// The pole-residue form of `sys` from its eigenpairs.
    pub fn new(sys: &DynSystem, eig: &Eigen) -> Self {
        let n = sys.m.nrows();
        let ni = sys.ku.ncols();
        let no = sys.out.nrows();
        let nr = eig.values.len();
        let mut out_residues = vec![Complex64::new(0.0, 0.0); nr * no * ni];
        let mut dof_residues = vec![Complex64::new(0.0, 0.0); nr * n * ni];
        let mut force = vec![Complex64::new(0.0, 0.0); ni];
        let mut ophi = vec![Complex64::new(0.0, 0.0); no];
        // The non-zeros of 2M, C, Ku, Cu and O, gathered once: the matrices are sparse.
        let nonzero = |rows: usize,
                       cols: usize,
                       f: &dyn Fn(usize, usize) -> (f64, f64)|
         -> Vec<(usize, usize, f64, f64)> {
            (0..rows)
                .flat_map(|i| (0..cols).map(move |j| (i, j)))
                .filter_map(|(i, j)| {
                    let (a, b) = f(i, j);
                    (a != 0.0 || b != 0.0).then_some((i, j, a, b))
                })
                .collect()
        };
        let mc = nonzero(n, n, &|i, j| (2.0 * sys.m[(i, j)], sys.c[(i, j)]));
        let kc = nonzero(n, ni, &|i, j| (sys.ku[(i, j)], sys.cu[(i, j)]));
        let ob = nonzero(no, n, &|k, i| (sys.out[(k, i)], 0.0));
        for (r, (&s, phi)) in eig.values.iter().zip(&eig.vectors).enumerate() {
            // a_r = phi^T (2 s M + C) phi.
            let a: Complex64 = mc
                .iter()
                .map(|&(i, j, m2, c)| phi[i] * (s * m2 + c) * phi[j])
                .sum();
            force.fill(Complex64::new(0.0, 0.0));
            for &(i, j, k, c) in &kc {
                force[j] += phi[i] * (s * c + k);
            }
            for f in force.iter_mut() {
                *f /= a;
            }
            ophi.fill(Complex64::new(0.0, 0.0));
            for &(k, i, o, _) in &ob {
                ophi[k] += phi[i] * o;
            }
            for j in 0..ni {
                for k in 0..no {
                    out_residues[(r * no + k) * ni + j] = -ophi[k] * force[j];
                }
                for i in 0..n {
                    dof_residues[(r * n + i) * ni + j] = -phi[i] * force[j];
                }
            }
        }
        let at_poles = at_poles(&eig.values, &out_residues, no * ni);
        ModalForm {
            n,
            ni,
            no,
            poles: eig.values.clone(),
            out_residues,
            dof_residues,
            at_poles,
            positions: sys.input_positions.as_slice().to_vec(),
            full: sys.clone(),
        }
    }

    /// The poles `s_r` (rad/s), all 2N.
    pub fn poles(&self) -> &[Complex64] {
        &self.poles
    }

    /// Exact variance of every output at speed `v` (m/s) on an ORE B176 track, for the
    /// quantity whose PSD is `w^power` times the displacement PSD (`power` 0 or 4), with a
    /// bound on the rounding error of each.
    pub fn exact_variance(&self, track: &OreB176, v: f64, power: i32) -> (Vec<f64>, Vec<f64>) {
        self.residues().exact_variance(track, v, power)
    }

    /// Exact variance of the frequency-weighted acceleration `W(s) s^2 y` on an ORE B176 track:
    /// `H(s) = s^2 W(s)` is rational and strictly proper, so `H(s) R_r / (s - s_r)` splits into
    /// `H(s_r) R_r / (s - s_r)` and, at each filter pole `p_m` with residue `c_m` of H,
    /// `c_m R_r / ((p_m - s_r)(s - p_m))`: the weighted receptances in pole-residue form over
    /// the vehicle's and the filter's poles, summed by [`ModalForm::exact_variance`]'s method.
    /// `None` for a weighting without a filter form or with a repeated pole.
    pub fn exact_weighted_variance(
        &self,
        track: &OreB176,
        v: f64,
        weighting: Weighting,
    ) -> Option<(Vec<f64>, Vec<f64>)> {
        let sections = weighting.sections()?;
        let quad =
            |c: &[f64; 6], off: usize, s: Complex64| c[off] * s * s + c[off + 1] * s + c[off + 2];
        let h = |s: Complex64| {
            sections
                .iter()
                .fold(s * s, |acc, c| acc * quad(c, 0, s) / quad(c, 3, s))
        };
        let mut filter = Vec::new();
        for (k, c) in sections.iter().enumerate() {
            let (a2, a1, a0) = (c[3], c[4], c[5]);
            let disc = Complex64::new(a1 * a1 - 4.0 * a2 * a0, 0.0).sqrt();
            let roots = [(-a1 + disc) / (2.0 * a2), (-a1 - disc) / (2.0 * a2)];
            if (roots[0] - roots[1]).norm() <= 1e-9 * roots[0].norm() {
                return None;
            }
            for (p, other) in [(roots[0], roots[1]), (roots[1], roots[0])] {
                let mut residue = p * p * quad(c, 0, p) / (a2 * (p - other));
                for (i, ci) in sections.iter().enumerate() {
                    if i != k {
                        residue *= quad(ci, 0, p) / quad(ci, 3, p);
                    }
                }
                filter.push((p, residue));
            }
        }
        let block = self.no * self.ni;
        let mut poles = self.poles.clone();
        let mut residues: Vec<Complex64> = Vec::with_capacity((poles.len() + filter.len()) * block);
        for (r, &s) in self.poles.iter().enumerate() {
            let hs = h(s);
            residues.extend(
                self.out_residues[r * block..(r + 1) * block]
                    .iter()
                    .map(|x| x * hs),
            );
        }
        let mut y = vec![Complex64::new(0.0, 0.0); block];
        for &(p, c) in &filter {
            eval(&self.poles, &self.out_residues, self.no, self.ni, p, &mut y);
            residues.extend(y.iter().map(|x| x * c));
            poles.push(p);
        }
        let at = at_poles(&poles, &residues, block);
        let weighted = Residues {
            poles: &poles,
            out: &residues,
            at_poles: &at,
            positions: &self.positions,
            ni: self.ni,
            no: self.no,
        };
        Some(weighted.exact_variance(track, v, 0))
    }

    fn residues(&self) -> Residues<'_> {
        Residues {
            poles: &self.poles,
            out: &self.out_residues,
            at_poles: &self.at_poles,
            positions: &self.positions,
            ni: self.ni,
            no: self.no,
        }
    }
}

impl Residues<'_> {
    fn exact_variance(&self, track: &OreB176, v: f64, power: i32) -> (Vec<f64>, Vec<f64>) {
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
        let mut ym = vec![vec![Complex64::new(0.0, 0.0); block]; 2];
        let mut yp = vec![vec![Complex64::new(0.0, 0.0); block]; 2];
        let mut g_res = [Complex64::new(0.0, 0.0); 2];
        for (ci, (c, other)) in [(a, b), (b, a)].into_iter().enumerate() {
            // Y(w) at w = -ic is sum_r R / (i(-ic) - s) = sum_r R / (c - s).
            eval(
                self.poles,
                self.out,
                no,
                ni,
                Complex64::new(c, 0.0),
                &mut ym[ci],
            );
            // Y(w) at w = +ic: sum_r R / (-c - s), evaluated as -sum R / (c + s).
            eval(
                self.poles,
                self.out,
                no,
                ni,
                Complex64::new(-c, 0.0),
                &mut yp[ci],
            );
            g_res[ci] = Complex64::new(k0, 0.0)
                / (Complex64::new(0.0, -2.0 * c) * (other * other - c * c))
                * wp(Complex64::new(0.0, -c));
        }
        let tau = crate::response::delays(self.positions, v);
        // Each input pair, oriented so that its delay difference is non-negative, with the
        // exponentials of the poles at that difference (shared by every output).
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
                pairs.push((p, q, weight, decay, spectrum));
            }
        }
        let mut var = vec![0.0; no];
        let mut err = vec![0.0; no];
        for o in 0..no {
            let mut magnitude = 0.0;
            for (p, q, weight, decay, spectrum) in &pairs {
                let (p, q) = (*p, *q);
                let mut sum = Complex64::new(0.0, 0.0);
                let mut size = 0.0;
                for (r, d) in decay.iter().enumerate() {
                    let term = self.out[r * block + o * ni + q]
                        * self.at_poles[r * block + o * ni + p]
                        * d;
                    size += term.l1_norm();
                    sum += term;
                }
                for (ci, g) in spectrum.iter().enumerate() {
                    let term = g * ym[ci][o * ni + p] * yp[ci][o * ni + q];
                    size += term.l1_norm();
                    sum += term;
                }
                var[o] += weight * sum.im;
                magnitude += weight * size;
            }
            // Each term carries a few roundings of relative size eps.
            err[o] = 64.0 * f64::EPSILON * magnitude;
        }
        (var, err)
    }
}

impl LinearSystem for ModalForm {
    fn dims(&self) -> (usize, usize, usize) {
        (self.n, self.ni, self.no)
    }

    fn input_positions(&self) -> &[f64] {
        &self.positions
    }

    fn dof_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        eval(
            &self.poles,
            &self.dof_residues,
            self.n,
            self.ni,
            Complex64::new(0.0, w),
            out,
        );
        true
    }

    fn output_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        eval(
            &self.poles,
            &self.out_residues,
            self.no,
            self.ni,
            Complex64::new(0.0, w),
            out,
        );
        true
    }

    fn to_dyn(&self) -> DynSystem {
        self.full.clone()
    }
}
