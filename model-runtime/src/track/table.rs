//! A track spectrum read from a table: wavelength or wavenumber against a one-sided PSD,
//! interpolated log-log, zero outside the table's range.
//!
//! Format: `#` starts a comment; the first other line is the header naming both columns with
//! their units in brackets; then one row per line, columns separated by commas, semicolons or
//! white space:
//!
//! ```text
//! # measured line 4, vertical level, left rail
//! wavelength [m], psd [mm^2/(1/m)]
//! 100, 120.0
//! 10, 0.85
//! ```
//!
//! Abscissa: `wavelength [m]`, `wavenumber [rad/m]` or `wavenumber [1/m]` (cycles per metre).
//! PSD: one-sided, `psd [L^2/(rad/m)]` or `psd [L^2/(1/m)]` with L one of m, cm, mm.

use super::{from_one_sided_per_cycle, from_one_sided_per_rad, TrackSpectrum};

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// A tabulated spectrum, stored as railvib's `S` against Omega (rad/m), ascending.
#[derive(Debug, Clone, PartialEq)]
pub struct TableSpectrum {
    ln_omega: Vec<f64>,
    ln_s: Vec<f64>,
    name: String,
}

/// Why a table could not be read: the line (1-based) and what is wrong with it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TableError {
    /// Line number, 1-based (0 for the file as a whole).
    pub line: usize,
    /// The offending text.
    pub text: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl std::fmt::Display for TableError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.message)
        } else {
            write!(f, "line {}: {}\n  | {}", self.line, self.message, self.text)
        }
    }
}

impl std::error::Error for TableError {}

/// How the abscissa maps to Omega (rad/m).
#[derive(Clone, Copy)]
enum Abscissa {
    Wavelength,
    RadPerMetre,
    CyclesPerMetre,
}

const ABSCISSAE: &str = "`wavelength [m]`, `wavenumber [rad/m]` or `wavenumber [1/m]`";
const ORDINATES: &str = "`psd [L^2/(rad/m)]` or `psd [L^2/(1/m)]` with L one of m, cm, mm";

fn split(line: &str) -> Vec<&str> {
    line.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|s| !s.is_empty())
        .collect()
}

fn parse_abscissa(col: &str) -> Option<Abscissa> {
    match col {
        "wavelength [m]" => Some(Abscissa::Wavelength),
        "wavenumber [rad/m]" => Some(Abscissa::RadPerMetre),
        "wavenumber [1/m]" => Some(Abscissa::CyclesPerMetre),
        _ => None,
    }
}

/// The PSD unit: (scale of L^2 to m^2, per rad/m?).
fn parse_ordinate(col: &str) -> Option<(f64, bool)> {
    let unit = col.strip_prefix("psd [")?.strip_suffix(']')?;
    let (length, per) = unit.split_once("^2/")?;
    let scale = match length {
        "m" => 1.0,
        "cm" => 1e-4,
        "mm" => 1e-6,
        _ => return None,
    };
    match per {
        "(rad/m)" => Some((scale, true)),
        "(1/m)" => Some((scale, false)),
        _ => None,
    }
}

impl TableSpectrum {
    /// Reads a table from `text`; `name` describes it in reports.
    pub fn parse(name: &str, text: &str) -> Result<Self, TableError> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l, l.split('#').next().unwrap_or("").trim()))
            .filter(|(_, _, content)| !content.is_empty());
        let err = |line: usize, text: &str, message: String| TableError {
            line,
            text: text.to_string(),
            message,
        };
        let Some((hline, htext, header)) = lines.next() else {
            return Err(err(
                0,
                "",
                "the table is empty: it needs a header and two rows".into(),
            ));
        };
        let cols: Vec<&str> = header
            .split([',', ';', '\t'])
            .map(str::trim)
            .filter(|c| !c.is_empty())
            .collect();
        let [x_col, y_col] = cols[..] else {
            return Err(err(
                hline,
                htext,
                format!("the header names two columns with units: {ABSCISSAE}, then {ORDINATES}"),
            ));
        };
        let abscissa = parse_abscissa(x_col).ok_or_else(|| {
            err(
                hline,
                htext,
                format!("first column `{x_col}`: expected {ABSCISSAE}"),
            )
        })?;
        let (scale, per_rad) = parse_ordinate(y_col).ok_or_else(|| {
            err(
                hline,
                htext,
                format!("second column `{y_col}`: expected {ORDINATES}"),
            )
        })?;

        let mut rows: Vec<(f64, f64)> = Vec::new();
        for (line, text, content) in lines {
            let cells = split(content);
            let numbers: Vec<f64> = cells.iter().filter_map(|c| c.parse().ok()).collect();
            if cells.len() != 2 || numbers.len() != 2 {
                return Err(err(line, text, "a row is two numbers".into()));
            }
            let (x, y) = (numbers[0], numbers[1]);
            if !(x.is_finite() && x > 0.0 && y.is_finite() && y > 0.0) {
                return Err(err(
                    line,
                    text,
                    "both values must be finite and positive (log-log interpolation)".into(),
                ));
            }
            let omega = match abscissa {
                Abscissa::Wavelength => TWO_PI / x,
                Abscissa::RadPerMetre => x,
                Abscissa::CyclesPerMetre => TWO_PI * x,
            };
            let s = if per_rad {
                from_one_sided_per_rad(scale * y)
            } else {
                from_one_sided_per_cycle(scale * y)
            };
            rows.push((omega, s));
        }
        if rows.len() < 2 {
            return Err(err(0, "", "the table needs at least two rows".into()));
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        if rows.windows(2).any(|w| w[0].0 == w[1].0) {
            return Err(err(0, "", "two rows have the same wavenumber".into()));
        }
        Ok(TableSpectrum {
            ln_omega: rows.iter().map(|r| r.0.ln()).collect(),
            ln_s: rows.iter().map(|r| r.1.ln()).collect(),
            name: name.to_string(),
        })
    }
}

impl TrackSpectrum for TableSpectrum {
    fn wavenumber_psd(&self, omega: f64) -> f64 {
        let x = omega.ln();
        let (first, last) = (self.ln_omega[0], self.ln_omega[self.ln_omega.len() - 1]);
        if !(x >= first && x <= last) {
            return 0.0;
        }
        let i = self
            .ln_omega
            .partition_point(|v| *v <= x)
            .clamp(1, self.ln_omega.len() - 1);
        let (x0, x1) = (self.ln_omega[i - 1], self.ln_omega[i]);
        let t = (x - x0) / (x1 - x0);
        (self.ln_s[i - 1] + t * (self.ln_s[i] - self.ln_s[i - 1])).exp()
    }

    fn band(&self) -> Option<(f64, f64)> {
        Some((
            self.ln_omega[0].exp(),
            self.ln_omega[self.ln_omega.len() - 1].exp(),
        ))
    }

    fn describe(&self) -> String {
        format!(
            "table `{}`: {} rows, wavelengths {:.3}-{:.3} m, log-log interpolation",
            self.name,
            self.ln_omega.len(),
            TWO_PI / self.ln_omega[self.ln_omega.len() - 1].exp(),
            TWO_PI / self.ln_omega[0].exp()
        )
    }
}
