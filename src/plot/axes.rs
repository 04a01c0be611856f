//! A panel's axes in plotted coordinates (`log10 y` on a logarithmic axis): their ranges,
//! whole decades on a logarithmic axis, tick labels, and curves clipped at the plot's edge.

use super::{Panel, Style};

/// Decades a logarithmic axis shows below its top at most, by default.
const LOG_DECADES: f64 = 5.0;

/// The points as plotted: `log10 y` on a logarithmic axis, where non-positive values have no
/// place (they break the curve: `NaN`).
pub fn plotted(panel: &Panel, points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    points
        .iter()
        .map(|&(x, y)| match panel.log_y {
            true if y > 0.0 => (x, y.log10()),
            true => (x, f64::NAN),
            false => (x, y),
        })
        .collect()
}

/// The x and y ranges of `panel` in plotted coordinates.
pub fn bounds(panel: &Panel) -> ((f64, f64), (f64, f64)) {
    let all: Vec<(f64, f64)> = panel
        .series
        .iter()
        .flat_map(|s| plotted(panel, &s.points))
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let fold = |f: fn(&(f64, f64)) -> f64| {
        all.iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            })
    };
    let ((x0, x1), (y0, y1)) = (fold(|p| p.0), fold(|p| p.1));
    if !x0.is_finite() {
        return ((0.0, 1.0), (0.0, 1.0));
    }
    let markers = panel
        .series
        .iter()
        .any(|s| matches!(s.style, Style::Markers | Style::LineMarkers));
    let pad = if markers { 0.04 * (x1 - x0) } else { 0.0 };
    let x = (x0 - pad, x1.max(x0 + 1e-12) + pad);
    if let Some((lo, hi)) = panel.y_range {
        let axis = |y: f64| if panel.log_y { y.log10() } else { y };
        return (x, (axis(lo), axis(hi)));
    }
    if panel.log_y {
        // Whole decades: the top's, and at most LOG_DECADES below it.
        let top = y1.ceil().max(y0.floor() + 1.0);
        let low = y0.floor().max(top - LOG_DECADES);
        return (x, (low, top));
    }
    // Start at zero for non-negative data; a little room above the top.
    let y0 = if y0 >= 0.0 {
        0.0
    } else {
        y0 - 0.05 * (y1 - y0)
    };
    let span = (y1 - y0).max(1e-12 * y1.abs().max(1.0));
    (x, (y0, y1 + 0.05 * span))
}

/// The curve through `points` (plotted coordinates) within the rectangle `x` by `y`: pieces
/// that end where the curve leaves it (Liang-Barsky on each segment), never drawn along an
/// edge; a non-finite point breaks the curve.
pub fn clip(points: &[(f64, f64)], x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut open = false;
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let finite = [a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite());
        let Some((p, q)) = finite.then(|| segment(a, b, x, y)).flatten() else {
            open = false;
            continue;
        };
        match pieces.last_mut() {
            Some(piece) if open && piece.last() == Some(&p) => piece.push(q),
            _ => pieces.push(vec![p, q]),
        }
        // The piece goes on only if the segment ended inside (at its own end point).
        open = q == b;
    }
    if let [only] = points {
        let inside = only.0 >= x.0 && only.0 <= x.1 && only.1 >= y.0 && only.1 <= y.1;
        if inside {
            pieces.push(vec![*only]);
        }
    }
    pieces
}

/// The part of segment `a b` inside the rectangle, if any.
fn segment(
    a: (f64, f64),
    b: (f64, f64),
    x: (f64, f64),
    y: (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - x.0),
        (dx, x.1 - a.0),
        (-dy, a.1 - y.0),
        (dy, y.1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| {
        if t == 0.0 {
            a
        } else if t == 1.0 {
            b
        } else {
            (a.0 + t * dx, a.1 + t * dy)
        }
    };
    Some((at(t0), at(t1)))
}

/// A logarithmic axis's tick label at `v = log10 y`: `10ⁿ` at whole decades, none between.
pub fn power_label(v: f64) -> String {
    if (v - v.round()).abs() > 1e-9 {
        return String::new();
    }
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let n = v.round() as i64;
    let mut s = String::from("10");
    if n < 0 {
        s.push('⁻');
    }
    for d in n.unsigned_abs().to_string().bytes() {
        s.push(DIGITS[(d - b'0') as usize]);
    }
    s
}

/// A linear axis's tick label: plain for ordinary magnitudes, `a×10ⁿ` for very small or large
/// ones; a minus sign, not a hyphen.
pub fn tick_label(v: f64) -> String {
    let a = v.abs();
    let s = if v == 0.0 {
        "0".to_string()
    } else if !(1e-3..1e5).contains(&a) {
        let n = a.log10().floor();
        let m = v / 10f64.powf(n);
        let m = format!("{m:.1}");
        format!("{}×{}", m.trim_end_matches(".0"), power_label(n))
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    s.replacen('-', "−", 1)
}

/// The minor ticks of a logarithmic axis over `(lo, hi)`: `log10(k 10ⁿ)`, k = 2..9.
pub fn minor_decades(lo: f64, hi: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut n = lo.floor();
    while n < hi {
        for k in 2..10 {
            let v = n + (k as f64).log10();
            if v > lo && v < hi {
                out.push(v);
            }
        }
        n += 1.0;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curves_end_at_the_edge_and_break_at_gaps() {
        let pts = [
            (0.0, 0.5),
            (1.0, 1.5),
            (2.0, 0.5),
            (3.0, f64::NAN),
            (4.0, 0.5),
            (5.0, 0.6),
        ];
        let pieces = clip(&pts, (0.0, 5.0), (0.0, 1.0));
        assert_eq!(pieces.len(), 3, "{pieces:?}");
        assert_eq!(pieces[0], [(0.0, 0.5), (0.5, 1.0)]);
        assert_eq!(pieces[1], [(1.5, 1.0), (2.0, 0.5)]);
        assert_eq!(pieces[2], [(4.0, 0.5), (5.0, 0.6)]);
        // Entirely outside: nothing, not a line along the edge.
        assert!(clip(&[(0.0, -1.0), (1.0, -2.0)], (0.0, 1.0), (0.0, 1.0)).is_empty());
    }

    #[test]
    fn labels_use_powers_of_ten_and_minus_signs() {
        assert_eq!(power_label(-5.0), "10⁻⁵");
        assert_eq!(power_label(0.0), "10⁰");
        assert_eq!(power_label(12.0), "10¹²");
        assert_eq!(power_label(-0.5), "");
        assert_eq!(tick_label(-0.25), "−0.25");
        assert_eq!(tick_label(2.5e-6), "2.5×10⁻⁶");
        assert_eq!(tick_label(3e7), "3×10⁷");
        assert_eq!(minor_decades(-1.0, 0.0).len(), 8);
    }
}
