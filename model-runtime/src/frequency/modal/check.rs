//! The self-check of a pole-residue form: its receptances against the direct solve at every
//! resonance and between consecutive ones.
//!
//! Where the two differ by more than [`ModalCheck::TOLERANCE`], the difference may be the
//! problem's own ill-conditioning (parameters orders of magnitude apart, a very lightly damped
//! mode), which both solutions share; there the form is still trusted if it solves the
//! equations it stands for to rounding: its normwise backward error with respect to the
//! coefficient matrices (Tisseur's, for a matrix polynomial)
//! `||P(iw) Y + F|| / ((||K|| + w^2 ||M|| + w ||C||) ||Y|| + ||Ku|| + w ||Cu||)`, with
//! `P = K - w^2 M + iw C`, `F = Ku + iw Cu` and `Y` its coordinate receptances, is within
//! [`ModalCheck::BACKWARD_TOLERANCE`]. Near a lightly damped resonance `K - w^2 M` cancels, so
//! the norm of `P` itself would make rounding look like an error of order one; the
//! coefficients' norms do not. A wrong form (a vector found twice, residues that cancel) has a
//! backward error of order one.

use num_complex::Complex64;

use super::{ModalForm, ZERO};
use crate::system::LinearSystem;

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// At most this many frequencies are checked (evenly chosen among the resonances beyond).
const MAX_POINTS: usize = 64;

/// How well a pole-residue form reproduces the direct solve.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalCheck {
    /// The largest relative difference of an output's receptances (the norm of its row over
    /// the inputs, against the direct row's norm).
    pub max_error: f64,
    /// Where it occurred (Hz).
    pub at_hz: f64,
    /// Frequencies compared.
    pub points: usize,
    /// False when a cluster could not be resolved into a block, or an inerter with a track end
    /// gives the receptances a direct term: the form is incomplete.
    pub complete: bool,
    /// The largest backward error where the difference exceeded the tolerance (0 if nowhere).
    pub backward_error: f64,
    /// True when every difference beyond the tolerance is explained by ill-conditioning (a
    /// backward error within [`ModalCheck::BACKWARD_TOLERANCE`]).
    pub explained: bool,
}

impl ModalCheck {
    /// The largest relative difference at which the form is trusted.
    pub const TOLERANCE: f64 = 1e-8;

    /// The backward error within which a difference is the problem's conditioning.
    pub const BACKWARD_TOLERANCE: f64 = 1e-12;

    /// True when the form is complete and within [`ModalCheck::TOLERANCE`] of the direct
    /// solve wherever its backward error does not explain the difference.
    pub fn passed(&self) -> bool {
        self.complete && (self.max_error <= Self::TOLERANCE || self.explained)
    }
}

impl ModalForm {
    /// Compares the form with `direct` (the same system's matrices solved directly) at every
    /// damped natural frequency (for a real pole, its magnitude; resonances within 1 % count
    /// once) and at the geometric mean of consecutive ones.
    pub fn check(&self, direct: &dyn LinearSystem) -> ModalCheck {
        let mut peaks: Vec<f64> = self
            .poles
            .iter()
            .filter(|s| s.im >= 0.0)
            .map(|s| {
                if s.im > 1e-9 * s.norm() {
                    s.im
                } else {
                    s.norm()
                }
            })
            .filter(|w| *w > 0.0 && w.is_finite())
            .collect();
        peaks.sort_by(f64::total_cmp);
        // Resonances within 1 % of each other are one point (the receptances barely differ).
        peaks.dedup_by(|a, b| (*a - *b).abs() <= 1e-2 * *b);
        if peaks.len() > MAX_POINTS / 2 {
            let step = peaks.len() as f64 / (MAX_POINTS / 2) as f64;
            peaks = (0..MAX_POINTS / 2)
                .map(|k| peaks[(k as f64 * step) as usize])
                .collect();
        }
        let mut points = Vec::with_capacity(2 * peaks.len());
        for (k, &w) in peaks.iter().enumerate() {
            points.push(w);
            if let Some(&next) = peaks.get(k + 1) {
                points.push((w * next).sqrt());
            }
        }
        let block = self.no * self.ni;
        let (mut modal, mut exact) = (vec![ZERO; block], vec![ZERO; block]);
        let mut result = ModalCheck {
            max_error: 0.0,
            at_hz: 0.0,
            points: 0,
            complete: self.unresolved.is_empty() && !self.direct_term(),
            backward_error: 0.0,
            explained: true,
        };
        for &w in &points {
            if !direct.output_receptance(w, &mut exact) {
                continue;
            }
            self.output_receptance(w, &mut modal);
            result.points += 1;
            let row = |y: &[Complex64], o: usize| -> f64 {
                y[o * self.ni..(o + 1) * self.ni]
                    .iter()
                    .map(|z| z.norm_sqr())
                    .sum::<f64>()
                    .sqrt()
            };
            let largest = (0..self.no).map(|o| row(&exact, o)).fold(0.0, f64::max);
            let mut worst_here: f64 = 0.0;
            for o in 0..self.no {
                let diff: f64 = (0..self.ni)
                    .map(|j| (modal[o * self.ni + j] - exact[o * self.ni + j]).norm_sqr())
                    .sum::<f64>()
                    .sqrt();
                let scale = row(&exact, o).max(1e-10 * largest).max(f64::MIN_POSITIVE);
                let error = diff / scale;
                // A NaN difference is a failure too.
                let error = if error.is_nan() { f64::INFINITY } else { error };
                worst_here = worst_here.max(error);
                if error > result.max_error {
                    result.max_error = error;
                    result.at_hz = w / TWO_PI;
                }
            }
            if worst_here > ModalCheck::TOLERANCE {
                let eta = self.backward_error(w);
                result.backward_error = result.backward_error.max(eta);
                result.explained &= eta <= ModalCheck::BACKWARD_TOLERANCE;
            }
        }
        result
    }

    /// `||P(iw) Y + F||_F / ((||K|| + w^2 ||M|| + w ||C||) ||Y||_F + ||Ku|| + w ||Cu||)` (Frobenius
    /// norms) for the form's coordinate receptances.
    fn backward_error(&self, w: f64) -> f64 {
        let (n, ni) = (self.n, self.ni);
        let sys = &self.full;
        let mut y = vec![ZERO; n * ni];
        self.dof_receptance(w, &mut y);
        let iw = Complex64::new(0.0, w);
        let p = |i: usize, k: usize| sys.k[(i, k)] - w * w * sys.m[(i, k)] + iw * sys.c[(i, k)];
        let mut residual = 0.0;
        let p_norm = sys.k.norm() + w * w * sys.m.norm() + w * sys.c.norm();
        for i in 0..n {
            for j in 0..ni {
                let f = sys.ku[(i, j)] + iw * sys.cu[(i, j)];
                let py: Complex64 = (0..n).map(|k| p(i, k) * y[k * ni + j]).sum();
                residual += (py + f).norm_sqr();
            }
        }
        let y_norm: f64 = y.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        let f_norm = sys.ku.norm() + w * sys.cu.norm();
        let eta = residual.sqrt() / (p_norm * y_norm + f_norm);
        if eta.is_nan() {
            f64::INFINITY
        } else {
            eta
        }
    }
}
