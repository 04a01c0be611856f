//! The self-check of a pole-residue form: its receptances against the direct solve at every
//! resonance and between consecutive ones.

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
    /// False when a cluster could not be resolved into a block: the form is incomplete.
    pub complete: bool,
}

impl ModalCheck {
    /// The largest relative difference at which the form is trusted.
    pub const TOLERANCE: f64 = 1e-8;

    /// True when the form is complete and within [`ModalCheck::TOLERANCE`].
    pub fn passed(&self) -> bool {
        self.complete && self.max_error <= Self::TOLERANCE
    }
}

impl ModalForm {
    /// Compares the form with `direct` (the same system's matrices solved directly) at every
    /// damped natural frequency (for a real pole, its magnitude) and at the geometric mean of
    /// consecutive ones.
    pub fn check(&self, direct: &dyn LinearSystem) -> ModalCheck {
        let mut peaks: Vec<f64> = self
            .all_poles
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
        peaks.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * *b);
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
            complete: self.unresolved.is_empty(),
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
            for o in 0..self.no {
                let diff: f64 = (0..self.ni)
                    .map(|j| (modal[o * self.ni + j] - exact[o * self.ni + j]).norm_sqr())
                    .sum::<f64>()
                    .sqrt();
                let scale = row(&exact, o).max(1e-10 * largest).max(f64::MIN_POSITIVE);
                let error = diff / scale;
                // A NaN difference is a failure too.
                if !(error <= result.max_error) {
                    result.max_error = if error.is_nan() { f64::INFINITY } else { error };
                    result.at_hz = w / TWO_PI;
                }
            }
        }
        result
    }
}
