//! A track whose vertical acceleration is white at every speed: `S(Omega) = A Omega^-4`, so
//! `G(w) w^4 = A V^3` is constant. Not a measured track: the excitation of the classical
//! H2 (least-variance) problems, such as Warburton's absorber under white base acceleration.

use super::{Rational, TrackSpectrum};

/// `S(Omega) = A Omega^-4` in m^2/(rad/m), `A` in rad^3/m (m^2 (rad/m)^3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WhiteAcceleration {
    /// Level A (rad^3/m): the acceleration's density `G w^4 = A V^3`.
    pub a: f64,
}

impl WhiteAcceleration {
    /// The name of this spectrum on the command line (`white-acceleration:A=..`).
    pub const NAME: &'static str = "white-acceleration";
}

impl TrackSpectrum for WhiteAcceleration {
    fn wavenumber_psd(&self, omega: f64) -> f64 {
        self.a / omega.powi(4)
    }

    fn angular_psd(&self, w: f64, v: f64) -> f64 {
        self.a * v.powi(3) / w.powi(4)
    }

    fn angular_psd_times_w_power(&self, w: f64, v: f64, power: i32) -> f64 {
        // `w^(power - 4)` without `inf * 0` at w = 0 (the displacement's density is not finite
        // there, the acceleration's is).
        self.a * v.powi(3) * w.powi(power - 4)
    }

    fn rational(&self, v: f64) -> Option<Rational> {
        Some(Rational {
            k0: self.a * v.powi(3),
            zero_order: 4,
            poles: Vec::new(),
        })
    }

    fn describe(&self) -> String {
        format!(
            "white acceleration, S = A / Omega^4 with A = {:e} rad^3/m (G w^4 = A V^3)",
            self.a
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_acceleration_density_is_flat_and_grows_as_the_cube_of_speed() {
        let t = WhiteAcceleration { a: 2e-7 };
        for (w, v) in [(0.5, 10.0), (30.0, 10.0), (300.0, 10.0)] {
            let g = t.angular_psd(w, v) * w.powi(4);
            assert!((g / (2e-7 * 1000.0) - 1.0).abs() < 1e-14);
            assert!((t.angular_psd_times_w_power(w, v, 4) / g - 1.0).abs() < 1e-14);
            assert!((t.angular_psd(w, v) / (t.wavenumber_psd(w / v) / v) - 1.0).abs() < 1e-14);
        }
        assert_eq!(t.angular_psd_times_w_power(0.0, 10.0, 4), 2e-7 * 1000.0);
        let r = t.rational(20.0).unwrap();
        assert_eq!((r.k0, r.zero_order, r.poles.len()), (2e-7 * 8000.0, 4, 0));
    }
}
