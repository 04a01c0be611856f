//! Frequency weightings of ride comfort: EN 12299 / ISO 2631 / ISO 8041 filters and Sperling's.
//!
//! The filters are `H(s) = Hh Hl Ht Hs` (ISO 2631-1 Annex A, EN 12299 Annex A, ISO 8041):
//! `Hh = s^2 / (s^2 + w1 s / Q1 + w1^2)` (high pass, f1 = 0.4 Hz),
//! `Hl = w2^2 / (s^2 + w2 s / Q2 + w2^2)` (low pass, f2 = 100 Hz), Q1 = Q2 = 1/sqrt(2),
//! `Ht = (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2)` (acceleration-velocity transition),
//! `Hs = K (1 + s/(Q5 w5) + s^2/w5^2) / (1 + s/(Q6 w6) + s^2/w6^2)` (upward step).
//! Constants as collected in docs/model.md section 8 (ISO 8041 Table 3; Wf with its own band
//! limits and no transition numerator). Sperling's vertical weighting is
//! `B(f) = 0.588 sqrt((1.911 f^2 + (0.25 f^2)^2) / ((1 - 0.277 f^2)^2 + (1.563 f - 0.0368 f^3)^2))`
//! with f in Hz; it is a magnitude only.

use num_complex::Complex64;

/// Averaging time of one RMS value of EN 12299's N_MV (s).
pub const N_MV_AVERAGING_S: f64 = 5.0;

/// A frequency weighting of vertical acceleration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// Wb as in EN 12299 (Q4 = 0.63, Q5 = Q6 = 0.8): the railway comfort standard.
    WbEn12299,
    /// Wb as in ISO 2631-4 / ISO 8041 (Q4 = 0.55, Q5 = 0.9, Q6 = 0.95); about 10 % below
    /// the EN 12299 curve near 10-16 Hz.
    WbIso8041,
    /// Wk of ISO 2631-1 (vertical, seated).
    Wk,
    /// Wd of ISO 2631-1 / EN 12299 (horizontal, x and y on the floor).
    Wd,
    /// Wc of ISO 2631-1 / EN 12299 (seat back, x).
    Wc,
    /// Wf of ISO 2631-1 (motion sickness, vertical, 0.1-0.5 Hz).
    Wf,
    /// Sperling's vertical weighting B(f) (for the ride index Wz).
    Sperling,
}

/// Filter constants: the band limits (f1, f2), the transition (f3, None for infinity; f4, Q4)
/// and the step (f5, Q5, f6, Q6, K).
struct Filter {
    band: (f64, f64),
    f3: Option<f64>,
    f4: f64,
    q4: f64,
    step: Option<(f64, f64, f64, f64, f64)>,
}

/// Band limits of the whole-body filters (Hz) and the band limits' Q.
const BAND: (f64, f64) = (0.4, 100.0);
const Q12: f64 = std::f64::consts::FRAC_1_SQRT_2;
const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

impl Weighting {
    /// Every weighting with its command-line name.
    pub const ALL: [(&'static str, Weighting); 7] = [
        ("wb-en12299", Weighting::WbEn12299),
        ("wb-iso8041", Weighting::WbIso8041),
        ("wk", Weighting::Wk),
        ("wd", Weighting::Wd),
        ("wc", Weighting::Wc),
        ("wf", Weighting::Wf),
        ("sperling", Weighting::Sperling),
    ];

    /// The weighting called `name` (see [`Weighting::ALL`]).
    pub fn from_name(name: &str) -> Option<Weighting> {
        Self::ALL.iter().find(|(n, _)| *n == name).map(|(_, w)| *w)
    }

    /// Its command-line name.
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, w)| *w == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }

    fn filter(self) -> Option<Filter> {
        let f = |f3, f4, q4, step| {
            Some(Filter {
                band: BAND,
                f3: Some(f3),
                f4,
                q4,
                step,
            })
        };
        match self {
            Weighting::WbEn12299 => f(16.0, 16.0, 0.63, Some((2.5, 0.8, 4.0, 0.8, 0.4))),
            Weighting::WbIso8041 => f(16.0, 16.0, 0.55, Some((2.5, 0.9, 4.0, 0.95, 0.4))),
            // ISO 2631-1 and ISO 8041 write the step as `(s^2 + w5 s/Q5 + w5^2) /
            // (s^2 + w6 s/Q6 + w6^2)`, unity at high frequency, with a gain K on the chain:
            // the same as this form (unity at zero frequency) with K (f5/f6)^2.
            Weighting::Wk => f(
                12.5,
                12.5,
                0.63,
                Some((2.37, 0.91, 3.35, 0.91, (2.37f64 / 3.35).powi(2))),
            ),
            Weighting::Wd => f(2.0, 2.0, 0.63, None),
            Weighting::Wc => f(8.0, 8.0, 0.63, None),
            // ISO 8041 Table 3: f1 0.08, f2 0.63, f3 infinite, f4 0.25 (Q4 0.86), step 0.0625
            // (0.80) to 0.10 (0.80), K 1.
            Weighting::Wf => Some(Filter {
                band: (0.08, 0.63),
                f3: None,
                f4: 0.25,
                q4: 0.86,
                step: Some((0.0625, 0.8, 0.1, 0.8, (0.0625f64 / 0.1).powi(2))),
            }),
            Weighting::Sperling => None,
        }
    }

    /// The filter's complex response at `f` Hz; `None` for Sperling's (magnitude only).
    pub fn response(self, f: f64) -> Option<Complex64> {
        let filter = self.filter()?;
        let s = Complex64::new(0.0, TWO_PI * f);
        let (w1, w2) = (TWO_PI * filter.band.0, TWO_PI * filter.band.1);
        let hh = s * s / (s * s + s * w1 / Q12 + w1 * w1);
        let hl = w2 * w2 / (s * s + s * w2 / Q12 + w2 * w2);
        let (r3, w4) = (
            filter.f3.map_or(0.0, |f3| 1.0 / (TWO_PI * f3)),
            TWO_PI * filter.f4,
        );
        let ht = (1.0 + s * r3) / (1.0 + s / (filter.q4 * w4) + s * s / (w4 * w4));
        let hs = match filter.step {
            Some((f5, q5, f6, q6, k)) => {
                let (w5, w6) = (TWO_PI * f5, TWO_PI * f6);
                k * (1.0 + s / (q5 * w5) + s * s / (w5 * w5))
                    / (1.0 + s / (q6 * w6) + s * s / (w6 * w6))
            }
            None => Complex64::new(1.0, 0.0),
        };
        Some(hh * hl * ht * hs)
    }

    /// The filter as second-order sections in s (rad/s): `[b2, b1, b0, a2, a1, a0]` for
    /// `(b2 s^2 + b1 s + b0) / (a2 s^2 + a1 s + a0)`; `None` for Sperling's.
    pub fn sections(self) -> Option<Vec<[f64; 6]>> {
        let filter = self.filter()?;
        let (w1, w2) = (TWO_PI * filter.band.0, TWO_PI * filter.band.1);
        let (r3, w4) = (
            filter.f3.map_or(0.0, |f3| 1.0 / (TWO_PI * f3)),
            TWO_PI * filter.f4,
        );
        let mut out = vec![
            [1.0, 0.0, 0.0, 1.0, w1 / Q12, w1 * w1],
            [0.0, 0.0, w2 * w2, 1.0, w2 / Q12, w2 * w2],
            [0.0, r3, 1.0, 1.0 / (w4 * w4), 1.0 / (filter.q4 * w4), 1.0],
        ];
        if let Some((f5, q5, f6, q6, k)) = filter.step {
            let (w5, w6) = (TWO_PI * f5, TWO_PI * f6);
            out.push([
                k / (w5 * w5),
                k / (q5 * w5),
                k,
                1.0 / (w6 * w6),
                1.0 / (q6 * w6),
                1.0,
            ]);
        }
        Some(out)
    }

    /// `|W(f)|` at `f` Hz.
    pub fn magnitude(self, f: f64) -> f64 {
        match self.response(f) {
            Some(h) => h.norm(),
            None => sperling_b(f),
        }
    }

    /// `|W|^2` at angular frequency `w` (rad/s): the factor on a PSD.
    pub fn power(self, w: f64) -> f64 {
        self.magnitude(w / TWO_PI).powi(2)
    }

    /// Weighs PSDs sampled on `freqs_hz` (`psd[output][frequency]`): each value times
    /// `|W(f)|^2`, the PSD of the weighted quantity.
    pub fn weigh(self, freqs_hz: &[f64], psd: &mut [Vec<f64>]) {
        for row in psd {
            for (x, f) in row.iter_mut().zip(freqs_hz) {
                *x *= self.power(TWO_PI * f);
            }
        }
    }

    /// The band a weighted RMS is taken over by convention (Hz): the whole axis for the
    /// filters (their own band limits roll off), 0.5-30 Hz for Sperling's.
    pub fn band_hz(self) -> Option<(f64, f64)> {
        match self {
            Weighting::Sperling => Some(SPERLING_BAND_HZ),
            _ => None,
        }
    }
}

/// The band over which the Sperling index integrates (Hz), as in the cited implementations.
pub const SPERLING_BAND_HZ: (f64, f64) = (0.5, 30.0);

/// Sperling's vertical weighting `B(f)`, f in Hz.
pub fn sperling_b(f: f64) -> f64 {
    let f2 = f * f;
    let num = 1.911 * f2 + (0.25 * f2).powi(2);
    let den = (1.0 - 0.277 * f2).powi(2) + (1.563 * f - 0.0368 * f2 * f).powi(2);
    0.588 * (num / den).sqrt()
}

impl std::fmt::Display for Weighting {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
