//! Frequency weightings as digital filters: each second-order section of
//! [`Weighting::sections`] by the bilinear transform `s = (2/dt) (1 - z^-1) / (1 + z^-1)`.
//! Without prewarping the frequency axis is compressed by `(pi f dt)^2 / 3`: 0.08 % at 16 Hz
//! for dt = 1 ms, 3 % at the 100 Hz band limit.

use crate::spectra::weighting::Weighting;

/// A cascade of digital biquads `[b0, b1, b2, a1, a2]` (a0 = 1).
#[derive(Debug, Clone, PartialEq)]
pub struct DigitalWeighting {
    sections: Vec<[f64; 5]>,
}

impl DigitalWeighting {
    /// `weighting` at time step `dt` (s); `None` for Sperling's (no filter form).
    pub fn new(weighting: Weighting, dt: f64) -> Option<Self> {
        let c = 2.0 / dt;
        let sections = weighting
            .sections()?
            .into_iter()
            .map(|[b2, b1, b0, a2, a1, a0]| {
                let c2 = c * c;
                let n = [
                    b2 * c2 + b1 * c + b0,
                    2.0 * (b0 - b2 * c2),
                    b2 * c2 - b1 * c + b0,
                ];
                let d = [
                    a2 * c2 + a1 * c + a0,
                    2.0 * (a0 - a2 * c2),
                    a2 * c2 - a1 * c + a0,
                ];
                [
                    n[0] / d[0],
                    n[1] / d[0],
                    n[2] / d[0],
                    d[1] / d[0],
                    d[2] / d[0],
                ]
            })
            .collect();
        Some(DigitalWeighting { sections })
    }

    /// The weighted signal (direct form II transposed, zero initial state).
    pub fn apply(&self, x: &[f64]) -> Vec<f64> {
        let mut y = x.to_vec();
        for [b0, b1, b2, a1, a2] in &self.sections {
            let (mut s1, mut s2) = (0.0, 0.0);
            for v in y.iter_mut() {
                let input = *v;
                let out = b0 * input + s1;
                s1 = b1 * input - a1 * out + s2;
                s2 = b2 * input - a2 * out;
                *v = out;
            }
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tone_is_scaled_by_the_weighting_magnitude() {
        let dt = 1e-3;
        for w in [Weighting::WbEn12299, Weighting::Wk, Weighting::Wd] {
            let filter = DigitalWeighting::new(w, dt).unwrap();
            for f in [1.0, 4.0, 10.0] {
                let x: Vec<f64> = (0..60_000)
                    .map(|i| (2.0 * std::f64::consts::PI * f * i as f64 * dt).sin())
                    .collect();
                let y = filter.apply(&x);
                // After 30 s the start-up transient has died out.
                let tail = &y[30_000..];
                let amp =
                    (2.0 * tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt();
                let expected = w.magnitude(f);
                assert!(
                    (amp / expected - 1.0).abs() < 2e-3,
                    "{w} {f} Hz: {amp} vs {expected}"
                );
            }
        }
    }
}
