//! Physical dimensions: exponents of mass, length, time and angle.

use std::fmt;

/// Exponents of kg, m, s and rad. The radian is a ratio of lengths (SI), so two dimensions
/// that differ only in angle agree ([`Dim::agrees`]: `N m` is a rotational stiffness as well
/// as `N m/rad`); the angle is kept to tell an angular frequency (`rad/s`) from a frequency
/// (`Hz`) and to print `N m/rad`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Dim(pub [f64; 4]);

/// Exponents closer than this are equal (they come from sums of small fractions).
const SAME: f64 = 1e-9;

impl Dim {
    /// Dimensionless.
    pub const NONE: Dim = Dim([0.0; 4]);
    /// kg.
    pub const MASS: Dim = Dim([1.0, 0.0, 0.0, 0.0]);
    /// m.
    pub const LENGTH: Dim = Dim([0.0, 1.0, 0.0, 0.0]);
    /// s.
    pub const TIME: Dim = Dim([0.0, 0.0, 1.0, 0.0]);
    /// rad.
    pub const ANGLE: Dim = Dim([0.0, 0.0, 0.0, 1.0]);
    /// Hz.
    pub const FREQUENCY: Dim = Dim([0.0, 0.0, -1.0, 0.0]);
    /// kg m^2.
    pub const INERTIA: Dim = Dim([1.0, 2.0, 0.0, 0.0]);
    /// N/m.
    pub const STIFFNESS: Dim = Dim([1.0, 0.0, -2.0, 0.0]);
    /// N s/m.
    pub const DAMPING: Dim = Dim([1.0, 0.0, -1.0, 0.0]);
    /// N m/rad.
    pub const ROTATIONAL_STIFFNESS: Dim = Dim([1.0, 2.0, -2.0, -1.0]);
    /// N m s/rad.
    pub const ROTATIONAL_DAMPING: Dim = Dim([1.0, 2.0, -1.0, -1.0]);
    /// N m^2.
    pub const BENDING_STIFFNESS: Dim = Dim([1.0, 3.0, -2.0, 0.0]);

    /// The dimension raised to `p`.
    pub fn powf(self, p: f64) -> Dim {
        Dim(self.0.map(|e| e * p))
    }

    /// Equal but for the angle.
    pub fn agrees(self, o: Dim) -> bool {
        (0..3).all(|i| (self.0[i] - o.0[i]).abs() < SAME)
    }

    /// Dimensionless, but perhaps for the angle.
    pub fn is_none(self) -> bool {
        self.agrees(Dim::NONE)
    }

    /// Whether it has an angle.
    pub fn has_angle(self) -> bool {
        self.0[3].abs() >= SAME
    }

    /// All exponents finite (a power of a huge number can overflow them).
    pub fn is_finite(self) -> bool {
        self.0.iter().all(|e| e.is_finite())
    }

    /// The SI unit's text: a named quantity's usual form (`N s/m`, `kg m^2`), else the base
    /// units with exponents; empty when dimensionless.
    pub fn si(self) -> String {
        NAMED
            .iter()
            .find(|(d, _)| same(*d, self))
            .map_or_else(|| self.base_units(), |(_, name)| name.to_string())
    }

    /// `kg^a m^b s^c rad^d`, zero exponents left out.
    fn base_units(self) -> String {
        let mut out = Vec::new();
        for (e, symbol) in self.0.iter().zip(["kg", "m", "s", "rad"]) {
            if e.abs() < SAME {
                continue;
            }
            if (e - 1.0).abs() < SAME {
                out.push(symbol.to_string());
            } else {
                out.push(format!("{symbol}^{}", exponent(*e)));
            }
        }
        out.join(" ")
    }
}

/// All four exponents equal.
fn same(a: Dim, b: Dim) -> bool {
    (0..4).all(|i| (a.0[i] - b.0[i]).abs() < SAME)
}

/// An exponent as an integer or a small fraction (`-2`, `1/2`), else a decimal.
fn exponent(e: f64) -> String {
    for den in 1..=12u32 {
        let num = e * f64::from(den);
        if (num - num.round()).abs() < 1e-6 && num.abs() < 1e6 {
            let num = num.round() as i64;
            return if den == 1 {
                num.to_string()
            } else {
                format!("({num}/{den})")
            };
        }
    }
    format!("{e}")
}

/// The usual SI forms of the quantities a vehicle model has.
const NAMED: &[(Dim, &str)] = &[
    (Dim([1.0, 0.0, 0.0, 0.0]), "kg"),
    (Dim([0.0, 1.0, 0.0, 0.0]), "m"),
    (Dim([0.0, 0.0, 1.0, 0.0]), "s"),
    (Dim([0.0, 0.0, 0.0, 1.0]), "rad"),
    (Dim([0.0, 0.0, -1.0, 0.0]), "Hz"),
    (Dim([0.0, 0.0, -1.0, 1.0]), "rad/s"),
    (Dim([1.0, 2.0, 0.0, 0.0]), "kg m^2"),
    (Dim([1.0, 1.0, -2.0, 0.0]), "N"),
    (Dim([1.0, 0.0, -2.0, 0.0]), "N/m"),
    (Dim([1.0, 0.0, -1.0, 0.0]), "N s/m"),
    (Dim([1.0, 2.0, -2.0, 0.0]), "N m"),
    (Dim([1.0, 2.0, -2.0, -1.0]), "N m/rad"),
    (Dim([1.0, 2.0, -1.0, 0.0]), "N m s"),
    (Dim([1.0, 2.0, -1.0, -1.0]), "N m s/rad"),
    (Dim([1.0, 3.0, -2.0, 0.0]), "N m^2"),
    (Dim([1.0, -1.0, -2.0, 0.0]), "Pa"),
    (Dim([1.0, -1.0, 0.0, 0.0]), "kg/m"),
    (Dim([0.0, 2.0, 0.0, 0.0]), "m^2"),
    (Dim([0.0, 3.0, 0.0, 0.0]), "m^3"),
    (Dim([0.0, 4.0, 0.0, 0.0]), "m^4"),
    (Dim([0.0, 1.0, -1.0, 0.0]), "m/s"),
    (Dim([0.0, 1.0, -2.0, 0.0]), "m/s^2"),
    (Dim([0.0, -1.0, 0.0, 0.0]), "1/m"),
    (Dim([0.0, 0.0, -2.0, 0.0]), "1/s^2"),
];

impl std::ops::Mul for Dim {
    type Output = Dim;

    /// The product's dimension.
    fn mul(self, o: Dim) -> Dim {
        Dim(std::array::from_fn(|i| self.0[i] + o.0[i]))
    }
}

impl std::ops::Div for Dim {
    type Output = Dim;

    /// The quotient's dimension.
    fn div(self, o: Dim) -> Dim {
        Dim(std::array::from_fn(|i| self.0[i] - o.0[i]))
    }
}

impl fmt::Display for Dim {
    /// The SI unit, or `dimensionless`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let si = self.si();
        if si.is_empty() {
            f.write_str("dimensionless")
        } else {
            f.write_str(&si)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_powers_and_names() {
        let force = Dim::MASS * Dim::LENGTH / Dim::TIME.powf(2.0);
        assert_eq!(force.si(), "N");
        assert_eq!(force / Dim::LENGTH, Dim::STIFFNESS);
        assert_eq!((Dim::STIFFNESS * Dim::MASS).powf(0.5).si(), "N s/m");
        assert_eq!(Dim::ROTATIONAL_STIFFNESS.si(), "N m/rad");
        assert!(Dim::ROTATIONAL_STIFFNESS.agrees(force * Dim::LENGTH));
        assert!(!Dim::ROTATIONAL_STIFFNESS.agrees(Dim::STIFFNESS));
        assert_eq!(Dim::NONE.to_string(), "dimensionless");
        assert_eq!(Dim::STIFFNESS.powf(0.5).si(), "kg^(1/2) s^-1");
        assert_eq!(Dim([0.0, 7.0, 0.0, 0.0]).si(), "m^7");
        assert!(Dim::ANGLE.is_none() && Dim::ANGLE.has_angle());
    }
}
