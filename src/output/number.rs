//! How numbers are written: JSON has each value's shortest round-trip form (serde_json); tables
//! and CSV write a computed value with [`SIGNIFICANT`] significant digits ([`Sig`]), and the
//! values a grid or a request gave (speeds, frequencies, positions) as given.

use std::fmt;

/// Significant digits of a computed value in CSV: 10, within 5e-10 of the value.
pub const SIGNIFICANT: usize = 10;

/// A computed value as CSV writes it: `1.871037732e-4`, `0.000000000e0`, `NaN`; `None` (a
/// value that does not exist, as JSON's `null`) is empty.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sig(pub Option<f64>);

impl From<f64> for Sig {
    fn from(x: f64) -> Self {
        Sig(Some(x))
    }
}

impl fmt::Display for Sig {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            None => Ok(()),
            Some(x) if x.is_finite() => write!(f, "{x:.*e}", SIGNIFICANT - 1),
            Some(x) => write!(f, "{x}"),
        }
    }
}

/// `x` as CSV writes a computed value.
pub fn sig(x: f64) -> Sig {
    Sig(Some(x))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_significant_digits() {
        assert_eq!(sig(1.871037731897967e-4).to_string(), "1.871037732e-4");
        assert_eq!(sig(0.0).to_string(), "0.000000000e0");
        assert_eq!(sig(-2.5e10).to_string(), "-2.500000000e10");
        assert_eq!(sig(f64::NAN).to_string(), "NaN");
        assert_eq!(Sig(None).to_string(), "");
        let x = 0.1 + 0.2;
        let back: f64 = sig(x).to_string().parse().unwrap();
        assert!((back / x - 1.0).abs() <= 5e-10);
    }
}
