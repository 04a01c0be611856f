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
//!
//! A cluster of equal or nearly equal eigenvalues ([`crate::cluster`]) is kept as a block
//! `c (sI - T)^-1 b`; its residues are `c h(T) b`, the matrix function of the rest `h` of the
//! integrand, summed as a Taylor series ([`crate::jet`]) in `E = T - mu I`: exact for
//! repeated and defective eigenvalues (higher-order poles) alike.
//!
//! The form is checked against the direct solve before it is trusted ([`ModalForm::check`]).

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::modes::Eigen;
use crate::sparse;
use crate::system::{DynSystem, LinearSystem};
use crate::track::OreB176;
use crate::weighting::Weighting;

mod block;
mod check;
mod variance;
mod weighted;

pub use check::ModalCheck;

use block::BlockPart;

const ZERO: Complex64 = Complex64 { re: 0.0, im: 0.0 };

/// `sum_r R_r / (z - s_r) + sum_k c_k (z - T_k)^-1 b_k` for each of `rows` x `ni` entries at
/// the complex point `z`.
fn eval(
    poles: &[Complex64],
    residues: &[Complex64],
    blocks: &[BlockPart],
    block: usize,
    z: Complex64,
    out: &mut [Complex64],
) {
    out.fill(ZERO);
    for (r, &s) in poles.iter().enumerate() {
        let f = (z - s).inv();
        for (slot, res) in out.iter_mut().zip(&residues[r * block..(r + 1) * block]) {
            *slot += res * f;
        }
    }
    for b in blocks {
        b.add_at(z, out);
    }
}

/// True when pole `r` is the conjugate of pole `r - 1` (the order of [`Eigen::values`]).
fn conjugate_of_previous(poles: &[Complex64], r: usize) -> bool {
    r > 0 && poles[r].im != 0.0 && poles[r] == poles[r - 1].conj()
}

/// Block `r` of `v` (blocks of `block` entries) as the conjugate of block `r - 1`.
fn conjugate_previous(v: &mut [Complex64], r: usize, block: usize) {
    let (done, dst) = v.split_at_mut(r * block);
    for (x, y) in dst[..block].iter_mut().zip(&done[(r - 1) * block..]) {
        *x = y.conj();
    }
}

/// `[r][o][j]`: `Y_oj(-s_r)` at every pole `s_r` of `poles`, for the receptances
/// `Y = h(s) O (K + s C + s^2 M)^-1 (-(Ku + s Cu + s^2 Mu))` whose pole-residue form
/// `poles, residues, blocks` is: by the sparse solve of `sys` at `-s_r` (planned by `program`;
/// a point in the right half plane, away from every pole of a stable system) times `h(-s_r)`;
/// where that solve is singular, by the form's own sum (which is then infinite as well).
#[allow(clippy::too_many_arguments)]
fn at_poles(
    sys: &DynSystem,
    program: &sparse::Program,
    h: impl Fn(Complex64) -> Complex64,
    poles: &[Complex64],
    residues: &[Complex64],
    blocks: &[BlockPart],
    block: usize,
) -> Vec<Complex64> {
    let nr = poles.len();
    let mut out = vec![ZERO; nr * block];
    for r in 0..nr {
        // Y is real-rational: at the conjugate of the previous pole it is the conjugate.
        if conjugate_of_previous(poles, r) {
            conjugate_previous(&mut out, r, block);
            continue;
        }
        let z = -poles[r];
        let dst = &mut out[r * block..(r + 1) * block];
        if sparse::output_receptance_at_or_dense(program, sys, z, dst) {
            let hz = h(z);
            for y in dst.iter_mut() {
                *y *= hz;
            }
        } else {
            eval(poles, residues, blocks, block, z, dst);
        }
    }
    out
}

/// Output receptances as simple poles with residues and blocks: what the exact variance needs.
struct Residues<'a> {
    poles: &'a [Complex64],
    out: &'a [Complex64],
    at_poles: &'a [Complex64],
    blocks: &'a [BlockPart],
    /// The speed-independent series of each block, computed once on first use (`None`: a
    /// form built for one call, such as the weighted one).
    series: Option<&'a [std::sync::OnceLock<variance::BlockSeries>]>,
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
    /// Simple poles (not in a cluster).
    simple: Vec<Complex64>,
    /// Every eigenvalue.
    poles: Vec<Complex64>,
    /// `[r][o][j]`: output residues of the simple poles.
    out_residues: Vec<Complex64>,
    /// `[r][i][j]`: coordinate residues of the simple poles.
    dof_residues: Vec<Complex64>,
    /// Clusters seen at the outputs.
    out_blocks: Vec<BlockPart>,
    /// Clusters seen at the coordinates.
    dof_blocks: Vec<BlockPart>,
    /// `[r][o][j]`: `Y_oj(-s_r)`, independent of the speed.
    at_poles: Vec<Complex64>,
    positions: Vec<f64>,
    /// The speed-independent Taylor series of each output block (`variance::BlockSeries`).
    block_series: Vec<std::sync::OnceLock<variance::BlockSeries>>,
    /// Clusters without a block (indices of their eigenvalues): the form is incomplete.
    unresolved: Vec<Vec<usize>>,
    full: DynSystem,
    /// The sparse solve planned on the numeric zeros of `full`.
    program: sparse::Program,
}

impl ModalForm {
    /// True when the system has an input inertance (Mu, an inerter with a track end): the
    /// receptances then have a direct term `Y(inf) != 0` that the poles do not carry.
    pub fn direct_term(&self) -> bool {
        self.full.has_track_inertance()
    }

    /// The pole-residue form of `sys` from its eigenpairs.
    pub fn new(sys: &DynSystem, eig: &Eigen) -> Self {
        let n = sys.m.nrows();
        let ni = sys.ku.ncols();
        let no = sys.out.nrows();
        let block_of = eig.block_of();
        let simple_index: Vec<usize> = (0..eig.values.len())
            .filter(|&r| block_of[r].is_none())
            .collect();
        let nr = simple_index.len();
        let mut out_residues = vec![ZERO; nr * no * ni];
        let mut dof_residues = vec![ZERO; nr * n * ni];
        let mut force = vec![ZERO; ni];
        let mut ophi = vec![ZERO; no];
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
        let simple: Vec<Complex64> = simple_index.iter().map(|&r| eig.values[r]).collect();
        for (r, &s) in simple.iter().enumerate() {
            let phi = &eig.vectors[simple_index[r]];
            // The conjugate pair of the previous pole (conjugate vector): conjugate residues.
            if conjugate_of_previous(&simple, r) {
                conjugate_previous(&mut out_residues, r, no * ni);
                conjugate_previous(&mut dof_residues, r, n * ni);
                continue;
            }
            // a_r = phi^T (2 s M + C) phi.
            let a: Complex64 = mc
                .iter()
                .map(|&(i, j, m2, c)| phi[i] * (s * m2 + c) * phi[j])
                .sum();
            force.fill(ZERO);
            for &(i, j, k, c) in &kc {
                force[j] += phi[i] * (s * c + k);
            }
            for f in force.iter_mut() {
                *f /= a;
            }
            ophi.fill(ZERO);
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
        let identity = DMatrix::<f64>::identity(n, n);
        let out_blocks: Vec<BlockPart> = eig
            .blocks
            .iter()
            .map(|b| BlockPart::new(b, &sys.out, &sys.ku, &sys.cu))
            .collect();
        let dof_blocks = eig
            .blocks
            .iter()
            .map(|b| BlockPart::new(b, &identity, &sys.ku, &sys.cu))
            .collect();
        let program = sparse::numeric_program(sys);
        let at_poles = at_poles(
            sys,
            &program,
            |_| Complex64::new(1.0, 0.0),
            &simple,
            &out_residues,
            &out_blocks,
            no * ni,
        );
        let block_series = out_blocks
            .iter()
            .map(|_| std::sync::OnceLock::new())
            .collect();
        ModalForm {
            n,
            ni,
            no,
            simple,
            poles: eig.values.clone(),
            out_residues,
            dof_residues,
            out_blocks,
            dof_blocks,
            at_poles,
            block_series,
            positions: sys.input_positions.as_slice().to_vec(),
            unresolved: eig.unresolved.clone(),
            full: sys.clone(),
            program,
        }
    }

    /// The poles `s_r` (rad/s), all 2N.
    pub fn poles(&self) -> &[Complex64] {
        &self.poles
    }

    /// The number of clusters kept as blocks (each side of the real axis counted).
    pub fn clusters(&self) -> usize {
        self.out_blocks.len()
    }

    /// Exact variance of every output at speed `v` (m/s) on an ORE B176 track, for the
    /// quantity whose PSD is `w^power` times the displacement PSD (`power` 0 or 4), with a
    /// bound on the rounding error of each; `None` when a cluster's series does not converge.
    pub fn exact_variance(
        &self,
        track: &OreB176,
        v: f64,
        power: i32,
    ) -> Option<(Vec<f64>, Vec<f64>)> {
        self.residues().exact_variance(track, v, power)
    }

    /// Exact variance of the frequency-weighted acceleration (the `weighted` module); `None` for a
    /// weighting without a filter form or with a repeated pole, or a series that does not
    /// converge.
    pub fn exact_weighted_variance(
        &self,
        track: &OreB176,
        v: f64,
        weighting: Weighting,
    ) -> Option<(Vec<f64>, Vec<f64>)> {
        weighted::exact_weighted_variance(self, track, v, weighting)
    }

    fn residues(&self) -> Residues<'_> {
        Residues {
            poles: &self.simple,
            out: &self.out_residues,
            at_poles: &self.at_poles,
            blocks: &self.out_blocks,
            series: Some(&self.block_series),
            positions: &self.positions,
            ni: self.ni,
            no: self.no,
        }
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
            &self.simple,
            &self.dof_residues,
            &self.dof_blocks,
            self.n * self.ni,
            Complex64::new(0.0, w),
            out,
        );
        true
    }

    fn output_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        eval(
            &self.simple,
            &self.out_residues,
            &self.out_blocks,
            self.no * self.ni,
            Complex64::new(0.0, w),
            out,
        );
        true
    }

    fn to_dyn(&self) -> DynSystem {
        self.full.clone()
    }
}
