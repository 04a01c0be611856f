//! Unit text (inside `[..]`) to a factor to SI and a dimension: products (a space, `*` or
//! `·`), quotients (`/`, one factor or a parenthesised group after each), powers (`^2`,
//! `^-1`, `^(1/2)`, `²`, `³`), SI prefixes and the units of a vehicle model.

use super::Dim;

/// A parsed unit: a value in it times `factor` is in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    /// SI value of one of it (1000 for `kN/m`).
    pub factor: f64,
    /// Its dimension.
    pub dim: Dim,
}

/// Why a unit's text does not parse.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitError {
    /// What is wrong.
    pub message: String,
    /// The fix.
    pub help: String,
    /// The whole unit most likely meant, for "did you mean" (`N m/rad` for `Nm/rad`).
    pub suggestion: Option<String>,
    /// The symbol that is not a unit, which the suggestion replaces.
    symbol: Option<String>,
}

/// `(symbol, SI value, dimension, takes a prefix)`.
const UNITS: &[(&str, f64, Dim, bool)] = &[
    ("g", 1e-3, Dim::MASS, true),
    ("t", 1e3, Dim::MASS, false),
    ("m", 1.0, Dim::LENGTH, true),
    ("s", 1.0, Dim::TIME, true),
    ("rad", 1.0, Dim::ANGLE, true),
    ("deg", std::f64::consts::PI / 180.0, Dim::ANGLE, false),
    ("°", std::f64::consts::PI / 180.0, Dim::ANGLE, false),
    ("N", 1.0, Dim([1.0, 1.0, -2.0, 0.0]), true),
    ("Pa", 1.0, Dim([1.0, -1.0, -2.0, 0.0]), true),
    ("Hz", 1.0, Dim::FREQUENCY, true),
];

/// `(prefix, factor)`.
const PREFIXES: &[(&str, f64)] = &[
    ("G", 1e9),
    ("M", 1e6),
    ("k", 1e3),
    ("c", 1e-2),
    ("m", 1e-3),
    ("u", 1e-6),
    ("µ", 1e-6),
    ("μ", 1e-6),
    ("n", 1e-9),
];

/// The symbols offered by "did you mean".
const COMMON: &[&str] = &[
    "kg", "g", "t", "m", "mm", "cm", "km", "s", "ms", "rad", "mrad", "deg", "N", "kN", "MN", "Pa",
    "kPa", "MPa", "GPa", "Hz",
];

/// Parses a unit's text; empty, `-` and `1` are dimensionless.
pub fn parse(text: &str) -> Result<Unit, UnitError> {
    let text = text.trim();
    if matches!(text, "" | "-" | "1") {
        return Ok(Unit {
            factor: 1.0,
            dim: Dim::NONE,
        });
    }
    let mut p = Parser {
        chars: text.chars().collect(),
        pos: 0,
        depth: 0,
    };
    let unit = p.quotient().map_err(|mut e| {
        if let (Some(symbol), Some(fix)) = (&e.symbol, &e.suggestion) {
            e.suggestion = Some(text.replacen(symbol.as_str(), fix, 1));
        }
        e
    })?;
    p.skip_spaces();
    if let Some(c) = p.peek() {
        return Err(p.unexpected(c));
    }
    if !(unit.factor.is_finite() && unit.factor > 0.0 && unit.dim.is_finite()) {
        return Err(UnitError {
            message: format!("unit `{text}` is out of range"),
            help: "write the unit with small powers".into(),
            suggestion: None,
            symbol: None,
        });
    }
    Ok(unit)
}

struct Parser {
    chars: Vec<char>,
    pos: usize,
    /// Parentheses open around the position.
    depth: usize,
}

/// The deepest parentheses may nest in a unit.
const MAX_DEPTH: usize = 8;

fn times(a: Unit, b: Unit) -> Unit {
    Unit {
        factor: a.factor * b.factor,
        dim: a.dim * b.dim,
    }
}

impl Parser {
    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn skip_spaces(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += 1;
        }
    }

    fn rest(&self) -> String {
        self.chars[self.pos..].iter().collect()
    }

    fn unexpected(&self, c: char) -> UnitError {
        UnitError {
            message: format!("unexpected `{c}` in a unit"),
            help: "write units as symbols with powers, products and one `/`, e.g. `N s/m`, `kg m^2`, `kN/m`".into(),
            suggestion: None,
            symbol: None,
        }
    }

    /// `product ('/' factor)*`; a product after a denominator is ambiguous.
    fn quotient(&mut self) -> Result<Unit, UnitError> {
        let mut u = self.product()?;
        loop {
            self.skip_spaces();
            if self.peek() != Some('/') {
                return Ok(u);
            }
            self.pos += 1;
            self.skip_spaces();
            let d = self.factor()?;
            u = Unit {
                factor: u.factor / d.factor,
                dim: u.dim / d.dim,
            };
            let save = self.pos;
            self.skip_spaces();
            if self.peek().is_some_and(|c| c.is_alphabetic() || c == '(') {
                let after = self.rest();
                return Err(UnitError {
                    message: format!("ambiguous unit: is `{after}` above or below the `/`?"),
                    help: "put a denominator of several factors in parentheses, `N/(m s)`, or write the numerator's factors before the `/`, `N s/m`".into(),
                    suggestion: None,
            symbol: None,
                });
            }
            self.pos = save;
        }
    }

    /// Factors separated by spaces, `*` or `·`.
    fn product(&mut self) -> Result<Unit, UnitError> {
        let mut u = self.factor()?;
        loop {
            let save = self.pos;
            self.skip_spaces();
            if matches!(self.peek(), Some('*' | '·')) {
                self.pos += 1;
                self.skip_spaces();
            } else if !self
                .peek()
                .is_some_and(|c| c.is_alphabetic() || c == '(' || c == '°')
            {
                self.pos = save;
                return Ok(u);
            }
            u = times(u, self.factor()?);
        }
    }

    /// `atom power?`.
    fn factor(&mut self) -> Result<Unit, UnitError> {
        let atom = self.atom()?;
        let power = match self.peek() {
            Some('^') => {
                self.pos += 1;
                self.exponent()?
            }
            Some('²') => {
                self.pos += 1;
                2.0
            }
            Some('³') => {
                self.pos += 1;
                3.0
            }
            _ => return Ok(atom),
        };
        Ok(Unit {
            factor: atom.factor.powf(power),
            dim: atom.dim.powf(power),
        })
    }

    /// `-?N`, `-?N.N` or `(-?N/N)`.
    fn exponent(&mut self) -> Result<f64, UnitError> {
        let bad = |p: &Parser| UnitError {
            message: format!("expected a power after `^`, found `{}`", p.rest()),
            help: "write a power as `^2`, `^-1` or `^(1/2)`".into(),
            suggestion: None,
            symbol: None,
        };
        let paren = self.peek() == Some('(');
        if paren {
            self.pos += 1;
        }
        let mut value = self.number().ok_or_else(|| bad(self))?;
        if paren {
            if self.peek() == Some('/') {
                self.pos += 1;
                let den = self.number().ok_or_else(|| bad(self))?;
                if den == 0.0 {
                    return Err(bad(self));
                }
                value /= den;
            }
            if self.peek() != Some(')') {
                return Err(bad(self));
            }
            self.pos += 1;
        }
        Ok(value)
    }

    fn number(&mut self) -> Option<f64> {
        let start = self.pos;
        if self.peek() == Some('-') {
            self.pos += 1;
        }
        while self.peek().is_some_and(|c| c.is_ascii_digit() || c == '.') {
            self.pos += 1;
        }
        let text: String = self.chars[start..self.pos].iter().collect();
        text.parse().ok().filter(|v: &f64| v.is_finite())
    }

    /// A symbol, `1` (in `1/s`) or a parenthesised quotient.
    fn atom(&mut self) -> Result<Unit, UnitError> {
        match self.peek() {
            Some('(') => {
                self.pos += 1;
                self.depth += 1;
                if self.depth > MAX_DEPTH {
                    return Err(UnitError {
                        message: format!("a unit nested deeper than {MAX_DEPTH} parentheses"),
                        help: "write the unit with fewer parentheses: `N/(m s)`".into(),
                        suggestion: None,
                        symbol: None,
                    });
                }
                self.skip_spaces();
                let u = self.quotient()?;
                self.depth -= 1;
                self.skip_spaces();
                if self.peek() != Some(')') {
                    return Err(UnitError {
                        message: "a `(` in the unit is never closed".into(),
                        help: "close it with `)`".into(),
                        suggestion: None,
                        symbol: None,
                    });
                }
                self.pos += 1;
                Ok(u)
            }
            Some('1') => {
                self.pos += 1;
                Ok(Unit {
                    factor: 1.0,
                    dim: Dim::NONE,
                })
            }
            Some(c) if c.is_alphabetic() || c == '°' => {
                let start = self.pos;
                while self.peek().is_some_and(|c| c.is_alphabetic() || c == '°') {
                    self.pos += 1;
                }
                let symbol: String = self.chars[start..self.pos].iter().collect();
                symbol_unit(&symbol)
            }
            Some(c) => Err(self.unexpected(c)),
            None => Err(UnitError {
                message: "a unit ends where a symbol should follow".into(),
                help: "write a unit after each `/`, `*` and `(`".into(),
                suggestion: None,
                symbol: None,
            }),
        }
    }
}

/// A unit symbol, perhaps with a prefix.
fn symbol_unit(symbol: &str) -> Result<Unit, UnitError> {
    if let Some(u) = known(symbol) {
        return Ok(u);
    }
    if let Some((a, b)) = (1..symbol.len())
        .filter(|&i| symbol.is_char_boundary(i))
        .map(|i| symbol.split_at(i))
        .find(|(a, b)| known(a).is_some() && known(b).is_some())
    {
        let fixed = format!("{a} {b}");
        return Err(UnitError {
            message: format!("unknown unit `{symbol}`"),
            help: format!("separate the units of a product by a space: `{fixed}`"),
            suggestion: Some(fixed),
            symbol: Some(symbol.to_string()),
        });
    }
    let listed =
        "known units: g (kg), t, m, s, rad, deg, N, Pa, Hz, with the prefixes G M k c m u (µ) n";
    let close = crate::suggest::closest(symbol, COMMON.iter().copied());
    Err(UnitError {
        message: format!("unknown unit `{symbol}`"),
        help: match close {
            Some(c) => format!("did you mean `{c}`? {listed}"),
            None => listed.into(),
        },
        suggestion: close.map(str::to_string),
        symbol: Some(symbol.to_string()),
    })
}

/// A symbol as a unit, or a prefix and a unit that takes one.
fn known(symbol: &str) -> Option<Unit> {
    let unit = |s: &str| UNITS.iter().find(|u| u.0 == s);
    if let Some(&(_, factor, dim, _)) = unit(symbol) {
        return Some(Unit { factor, dim });
    }
    PREFIXES.iter().find_map(|&(prefix, scale)| {
        let rest = symbol.strip_prefix(prefix)?;
        let &(_, factor, dim, prefixable) = unit(rest)?;
        prefixable.then_some(Unit {
            factor: scale * factor,
            dim,
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn si(text: &str) -> (f64, String) {
        let u = parse(text).unwrap_or_else(|e| panic!("{text}: {e:?}"));
        (u.factor, u.dim.si())
    }

    #[test]
    fn parses_the_units_of_vehicle_models() {
        assert_eq!(si("N/m"), (1.0, "N/m".into()));
        assert_eq!(si("kN/m"), (1e3, "N/m".into()));
        assert_eq!(si("N s/m"), (1.0, "N s/m".into()));
        assert_eq!(si("kN s/m"), (1e3, "N s/m".into()));
        assert_eq!(si("kg m^2"), (1.0, "kg m^2".into()));
        assert_eq!(si("kg·m²"), (1.0, "kg m^2".into()));
        assert_eq!(si("t m^2"), (1e3, "kg m^2".into()));
        assert_eq!(si("N m/rad"), (1.0, "N m/rad".into()));
        assert_eq!(si("N*m*s/rad"), (1.0, "N m s/rad".into()));
        assert_eq!(si("MPa"), (1e6, "Pa".into()));
        assert_eq!(si("m rad"), (1.0, "m rad".into()));
        assert_eq!(si("1/s"), (1.0, "Hz".into()));
        assert_eq!(si("N/(m s)"), (1.0, "kg s^-3".into()));
        assert_eq!(si("m^-1"), (1.0, "1/m".into()));
        assert_eq!(si("s^(1/2)").1, "s^(1/2)");
        assert_eq!(si("µm").0, 1e-6);
        assert_eq!(si("um").0, 1e-6);
        assert_eq!(si("mm").0, 1e-3);
        assert_eq!(si("mm^2").0, 1e-6);
        assert_eq!(si("g").0, 1e-3);
        assert_eq!(si("kg").0, 1.0);
        assert_eq!(si("ms").1, "s");
        assert_eq!(si("GN m^2"), (1e9, "N m^2".into()));
        assert_eq!(si(" kN / m "), (1e3, "N/m".into()));
        for none in ["", "-", "1"] {
            assert_eq!(si(none), (1.0, String::new()));
        }
        let deg = si("deg").0;
        assert!((deg - std::f64::consts::PI / 180.0).abs() < 1e-15);
    }

    #[test]
    fn refuses_unknown_and_ambiguous_units_with_a_fix() {
        let e = parse("Nm").unwrap_err();
        assert_eq!(e.suggestion.as_deref(), Some("N m"));
        let e = parse("Ns/m").unwrap_err();
        assert_eq!(e.suggestion.as_deref(), Some("N s/m"));
        let e = parse("KN/m").unwrap_err();
        assert_eq!(e.suggestion.as_deref(), Some("kN/m"), "{e:?}");
        let e = parse("N/m s").unwrap_err();
        assert!(e.message.contains("ambiguous"), "{e:?}");
        for bad in [
            "kt",
            "N^",
            "N^x",
            "(N",
            "N/",
            "N m)",
            "N^(1/0)",
            "km^999999",
            "Pa$",
            "kdeg",
        ] {
            assert!(parse(bad).is_err(), "{bad}");
        }
    }
}
