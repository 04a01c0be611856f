//! The numeric fields of a line, read fast: a modal file of 100 000 nodes and 50 modes holds
//! some 15 million numbers.
//!
//! A field of at most 19 significant digits whose decimal exponent (after the digits) lies
//! within 10^22 is the product or quotient of two exactly representable numbers, so one IEEE
//! operation rounds it correctly (Clinger's fast path): the same value `str::parse` gives.
//! Every other field (more digits, larger exponents, `inf`, Fortran's `D` exponents) goes to
//! `str::parse`.

/// Powers of ten exactly representable in an `f64`.
const POWERS: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// The fields of `line` separated by ASCII white space.
pub fn split(line: &str) -> impl Iterator<Item = &str> {
    line.split_ascii_whitespace()
}

/// `field` as a number: by the fast path where it applies, else by `str::parse` (with `D`
/// exponents read as `E`); `None` when it is no finite number.
pub fn number(field: &str) -> Option<f64> {
    fast(field.as_bytes())
        .or_else(|| field.parse::<f64>().ok())
        .or_else(|| field.replace(['D', 'd'], "E").parse().ok())
        .filter(|x| x.is_finite())
}

/// Clinger's fast path, or `None`.
fn fast(b: &[u8]) -> Option<f64> {
    let n = b.len();
    let mut i = 0;
    let negative = n > 0 && b[0] == b'-';
    if n > 0 && (b[0] == b'-' || b[0] == b'+') {
        i = 1;
    }
    let mut mantissa: u64 = 0;
    let mut digits = 0usize;
    let mut seen = 0usize;
    let mut exponent: i64 = 0;
    let mut fraction = false;
    while i < n {
        let c = b[i];
        if c.is_ascii_digit() {
            seen += 1;
            if mantissa != 0 || c != b'0' {
                digits += 1;
            }
            mantissa = mantissa.wrapping_mul(10).wrapping_add(u64::from(c - b'0'));
            if fraction {
                exponent -= 1;
            }
        } else if c == b'.' && !fraction {
            fraction = true;
        } else {
            break;
        }
        i += 1;
    }
    if seen == 0 || digits > 19 {
        return None;
    }
    if i < n && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        let mut sign = 1;
        if i < n && (b[i] == b'-' || b[i] == b'+') {
            if b[i] == b'-' {
                sign = -1;
            }
            i += 1;
        }
        let start = i;
        let mut e: i64 = 0;
        while i < n && b[i].is_ascii_digit() {
            e = e.saturating_mul(10).saturating_add(i64::from(b[i] - b'0'));
            i += 1;
        }
        if i == start {
            return None;
        }
        exponent = exponent.saturating_add(sign * e);
    }
    if i != n || mantissa >= 1 << 53 {
        return None;
    }
    let m = mantissa as f64;
    let value = match exponent {
        0 => m,
        1..=22 => m * POWERS[exponent as usize],
        -22..=-1 => m / POWERS[(-exponent) as usize],
        _ if mantissa == 0 => 0.0,
        _ => return None,
    };
    Some(if negative { -value } else { value })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fast_path_is_what_parse_gives() {
        let mut fields: Vec<String> = [
            "0",
            "-0",
            "1",
            "+1",
            "1.5",
            "-2.25E+03",
            "6.00000E+00",
            "1.00000e-1",
            "3.1415926535",
            "1.2345678901234567E-22",
            "9007199254740991",
            "123456789012345678",
            "0.000001",
            "5.0000000000000000D-1",
            "1e400",
            "1e-400",
            "inf",
            "1.",
            ".5",
            "-.5e2",
            "00000000000000000000012",
            "1.0000000000000000000001",
        ]
        .map(String::from)
        .to_vec();
        // Deterministic variety: the formats FE programs write.
        let mut x = 0.123_456_789_f64;
        for k in 0..20_000 {
            x = (x * 7.77 + 0.31).fract();
            let v = (x - 0.5) * 10f64.powi((k % 40) - 20);
            fields.push(format!("{v:13.5E}").trim().to_string());
            fields.push(format!("{v:25.16E}").trim().to_string());
            fields.push(format!("{v:.6}"));
            fields.push(format!("{v}"));
        }
        for f in &fields {
            let expected = f
                .parse::<f64>()
                .ok()
                .or_else(|| f.replace('D', "E").parse().ok())
                .filter(|x| x.is_finite());
            let got = number(f);
            assert_eq!(
                got.map(f64::to_bits),
                expected.map(f64::to_bits),
                "`{f}`: {got:?} vs {expected:?}"
            );
        }
        assert_eq!(number("x"), None);
        assert_eq!(number("1e"), None);
        assert_eq!(number("-"), None);
    }
}
