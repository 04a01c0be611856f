//! Chinese high-speed ballastless track, vertical profile (TB/T 3352-2014): a piecewise power
//! law `Phi(n) = A / n^k` in mm^2/(1/m), one-sided per cycle/m, n in 1/m over 0.005-0.5 1/m
//! (wavelengths 2-200 m). Constants as collected in docs/model.md section 6. railvib's `S` is
//! `1e-6 Phi(Omega / 2 pi) / 2` (m^2/(rad/m)), zero outside the band.

use super::{from_one_sided_per_cycle, TrackSpectrum};

/// The preset name.
pub(super) const NAME: &str = "china-hsr";

/// Segment upper ends (1/m), coefficients A and exponents k.
const BREAKS: [f64; 3] = [0.0187, 0.0474, 0.1533];
const A: [f64; 4] = [1.0544e-5, 3.5588e-3, 1.9784e-2, 3.9488e-4];
const K: [f64; 4] = [3.3891, 1.9271, 1.3643, 3.4516];
/// Spatial-frequency band (1/m).
const N_MIN: f64 = 0.005;
const N_MAX: f64 = 0.5;

/// The TB/T 3352-2014 vertical spectrum of ballastless high-speed track.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ChineseHsr;

impl ChineseHsr {
    /// The published density `Phi` in mm^2/(1/m) at spatial frequency `n` (1/m), unbounded.
    pub fn published_psd(self, n: f64) -> f64 {
        let seg = BREAKS.iter().take_while(|b| n > **b).count();
        A[seg] / n.powf(K[seg])
    }
}

impl TrackSpectrum for ChineseHsr {
    fn wavenumber_psd(&self, omega: f64) -> f64 {
        let n = omega / (2.0 * std::f64::consts::PI);
        if !(N_MIN..=N_MAX).contains(&n) {
            return 0.0;
        }
        from_one_sided_per_cycle(1e-6 * self.published_psd(n))
    }

    fn band(&self) -> Option<(f64, f64)> {
        let tau = 2.0 * std::f64::consts::PI;
        Some((tau * N_MIN, tau * N_MAX))
    }

    fn describe(&self) -> String {
        format!(
            "Chinese high-speed ballastless track (TB/T 3352-2014), vertical, \
             {N_MIN}-{N_MAX} 1/m"
        )
    }
}
