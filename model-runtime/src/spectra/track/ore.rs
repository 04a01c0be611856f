//! ORE B176 (ERRI B176) vertical level, the paper's spectrum, with its named presets.

use super::{Rational, TrackSpectrum};

/// ORE B176 vertical level: `S(Omega) = A Oc^2 / ((Omega^2 + Or^2)(Omega^2 + Oc^2))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OreB176 {
    /// Roughness coefficient A (m rad).
    pub a: f64,
    /// Oc (rad/m).
    pub omega_c: f64,
    /// Or (rad/m).
    pub omega_r: f64,
}

/// ORE B176 "high disturbance" vertical level (the paper's value).
pub const ORE_B176_HIGH: f64 = 1.080e-6;
/// ORE B176 "low disturbance" vertical level.
pub const ORE_B176_LOW: f64 = 4.032e-7;

/// Named presets accepted by [`OreB176::preset`].
pub const PRESETS: [(&str, f64); 2] = [
    ("ore-b176-high", ORE_B176_HIGH),
    ("ore-b176-low", ORE_B176_LOW),
];

impl OreB176 {
    /// The spectrum with roughness `a` (m rad) and the standard Oc = 0.8246, Or = 0.0206 rad/m.
    pub fn new(a: f64) -> Self {
        OreB176 {
            a,
            omega_c: 0.8246,
            omega_r: 0.0206,
        }
    }

    /// A named preset (`ore-b176-high`, `ore-b176-low`).
    pub fn preset(name: &str) -> Option<Self> {
        PRESETS
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, a)| OreB176::new(*a))
    }
}

impl Default for OreB176 {
    /// The paper's spectrum: A = 1.080e-6 m rad.
    fn default() -> Self {
        OreB176::new(ORE_B176_HIGH)
    }
}

impl TrackSpectrum for OreB176 {
    fn wavenumber_psd(&self, omega: f64) -> f64 {
        let (oc2, or2, o2) = (self.omega_c.powi(2), self.omega_r.powi(2), omega * omega);
        self.a * oc2 / ((o2 + or2) * (o2 + oc2))
    }

    fn angular_psd(&self, w: f64, v: f64) -> f64 {
        // The closed form of docs/model.md section 6, same value as S(w/V)/V.
        let (w2, vc2, vr2) = (
            w * w,
            (v * self.omega_c).powi(2),
            (v * self.omega_r).powi(2),
        );
        self.a * self.omega_c.powi(2) * v.powi(3) / ((w2 + vc2) * (w2 + vr2))
    }

    fn rational(&self, v: f64) -> Option<Rational> {
        Some(Rational {
            k0: self.a * self.omega_c.powi(2) * v.powi(3),
            zero_order: 0,
            poles: vec![v * self.omega_c, v * self.omega_r],
        })
    }

    fn describe(&self) -> String {
        format!(
            "ORE B176 vertical level, A = {:e} m rad, Oc = {} rad/m, Or = {} rad/m",
            self.a, self.omega_c, self.omega_r
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angular_form_equals_wavenumber_form_over_v() {
        let s = OreB176::default();
        for (w, v) in [(0.1, 5.0), (10.0, 55.5), (300.0, 61.0)] {
            let a = s.angular_psd(w, v);
            let b = s.wavenumber_psd(w / v) / v;
            assert!((a / b - 1.0).abs() < 1e-14);
        }
    }

    #[test]
    fn variance_is_the_same_in_wavenumber_and_frequency() {
        // int_0^inf G(w) dw = int_0^inf S(Omega) dOmega for any V (substitution w = V Omega):
        // the closed form is A Oc^2 pi / (2 Or Oc (Or + Oc)).
        let s = OreB176::default();
        let exact = s.a * s.omega_c.powi(2) * std::f64::consts::PI
            / (2.0 * s.omega_r * s.omega_c * (s.omega_r + s.omega_c));
        for v in [10.0, 50.0] {
            // Trapezoid on a log grid.
            let (mut sum, mut prev_w, mut prev_g) = (0.0, 0.0, s.angular_psd(0.0, v));
            for k in 0..200_000 {
                let w = 1e-6 * v * (1.0001f64).powi(k);
                let g = s.angular_psd(w, v);
                sum += 0.5 * (g + prev_g) * (w - prev_w);
                prev_w = w;
                prev_g = g;
            }
            assert!((sum / exact - 1.0).abs() < 1e-4, "{sum} vs {exact}");
        }
    }

    #[test]
    fn presets_are_the_ore_vertical_values() {
        assert_eq!(OreB176::preset("ore-b176-high").unwrap().a, 1.080e-6);
        assert_eq!(OreB176::preset("ore-b176-low").unwrap().a, 4.032e-7);
        assert!(OreB176::preset("ore-b176-lateral").is_none());
        // docs/model.md: the paper's models default to A = 1.080e-6.
        assert_eq!(OreB176::default().a, 1.080e-6);
    }
}
