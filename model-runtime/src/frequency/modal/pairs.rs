//! The conjugate pairs of a real system's poles, which the gradients sum over once.

use num_complex::Complex64;

type C = Complex64;

/// The poles' conjugate pairs: a real system's terms for the lower pole of a pair are minus
/// the conjugates of the upper one's, so the gradient sums over the upper and the real poles
/// (the representatives), the pairs counted twice. Without exact pairs, every pole is its own
/// representative.
pub(super) struct Pairs {
    /// Whether the poles pair (then the lower ones are the conjugates of the upper ones).
    pub(super) paired: bool,
    /// Each pole's conjugate (itself for a real pole, or when not paired).
    pub(super) conj_of: Vec<usize>,
    /// The representatives, in order, and whether each pole is one.
    pub(super) reps: Vec<usize>,
    rep: Vec<bool>,
}

impl Pairs {
    pub(super) fn new(poles: &[C]) -> Pairs {
        let (paired, conj_of) = match conjugates(poles) {
            Some(c) => (true, c),
            None => (false, (0..poles.len()).collect()),
        };
        let rep: Vec<bool> = (0..poles.len())
            .map(|r| conj_of[r] == r || poles[r].im > 0.0)
            .collect();
        Pairs {
            paired,
            reps: (0..poles.len()).filter(|&r| rep[r]).collect(),
            rep,
            conj_of,
        }
    }

    pub(super) fn is_rep(&self, r: usize) -> bool {
        self.rep[r]
    }

    /// How many times a representative's terms count: 2 for a pair, 1 otherwise.
    pub(super) fn weight(&self, r: usize) -> f64 {
        if self.conj_of[r] == r {
            1.0
        } else {
            2.0
        }
    }
}

/// For each pole, the index of its conjugate (itself for a real pole), when every complex
/// pole's conjugate is in the list (to 1e-10 of its modulus); `None` otherwise.
fn conjugates(poles: &[C]) -> Option<Vec<usize>> {
    let mut out = vec![usize::MAX; poles.len()];
    for (r, &s) in poles.iter().enumerate() {
        let tol = 1e-10 * s.norm();
        if s.im.abs() <= tol {
            out[r] = r;
            continue;
        }
        if s.im < 0.0 {
            continue;
        }
        let k = (0..poles.len())
            .filter(|&k| poles[k].im < 0.0 && out[k] == usize::MAX)
            .min_by(|&x, &y| {
                (poles[x] - s.conj())
                    .norm()
                    .total_cmp(&(poles[y] - s.conj()).norm())
            })?;
        if (poles[k] - s.conj()).norm() > tol {
            return None;
        }
        out[r] = k;
        out[k] = r;
    }
    out.iter().all(|&k| k != usize::MAX).then_some(out)
}
