//! US FRA track classes 1-6, vertical profile (Hamid and Yang's fit of FRA measurements).
//!
//! `S1(Omega) = k A Oc^2 / (Omega^2 (Omega^2 + Oc^2))` in cm^2/(rad/m), one-sided per rad/m,
//! k = 0.25, Oc = 0.8245 rad/m, A in cm^2 rad/m per class, valid over wavelengths
//! 1.524-304.8 m (5-1000 ft). Constants as collected in docs/model.md section 6 (TTB-2D and a
//! second open implementation). railvib's `S` is `pi * 1e-4 * S1` (m^2), zero outside the band.

use super::{from_one_sided_per_rad, TrackSpectrum};

/// A (cm^2 rad/m) of classes 1 to 6.
const A_CM2: [f64; 6] = [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339];
const K: f64 = 0.25;
/// Oc (rad/m).
const OMEGA_C: f64 = 0.8245;
/// Wavelength band (m).
const LAMBDA_MIN: f64 = 1.524;
const LAMBDA_MAX: f64 = 304.8;

/// Preset names, class 1 first.
pub(super) const NAMES: [&str; 6] = ["fra-1", "fra-2", "fra-3", "fra-4", "fra-5", "fra-6"];

/// A US FRA track class (1 worst, 6 best), vertical profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FraClass(u8);

impl FraClass {
    /// Class 1 to 6, `None` otherwise.
    pub fn new(class: u8) -> Option<Self> {
        (1..=6).contains(&class).then_some(FraClass(class))
    }

    /// `fra-1` .. `fra-6`.
    pub fn preset(name: &str) -> Option<Self> {
        let i = NAMES.iter().position(|n| *n == name)?;
        Some(FraClass(i as u8 + 1))
    }

    /// The class number.
    pub fn class(self) -> u8 {
        self.0
    }

    /// The published one-sided density `S1` in cm^2/(rad/m) at `omega` (rad/m), unbounded.
    pub fn published_psd(self, omega: f64) -> f64 {
        let a = A_CM2[usize::from(self.0 - 1)];
        let o2 = omega * omega;
        K * a * OMEGA_C * OMEGA_C / (o2 * (o2 + OMEGA_C * OMEGA_C))
    }
}

impl TrackSpectrum for FraClass {
    fn wavenumber_psd(&self, omega: f64) -> f64 {
        let (lo, hi) = self.band().unwrap_or((0.0, f64::INFINITY));
        if omega < lo || omega > hi {
            return 0.0;
        }
        from_one_sided_per_rad(1e-4 * self.published_psd(omega))
    }

    fn band(&self) -> Option<(f64, f64)> {
        let tau = 2.0 * std::f64::consts::PI;
        Some((tau / LAMBDA_MAX, tau / LAMBDA_MIN))
    }

    fn describe(&self) -> String {
        format!(
            "US FRA class {} vertical profile, A = {} cm^2 rad/m, k = {K}, Oc = {OMEGA_C} rad/m, \
             wavelengths {LAMBDA_MIN}-{LAMBDA_MAX} m",
            self.0,
            A_CM2[usize::from(self.0 - 1)]
        )
    }
}
