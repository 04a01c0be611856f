//! The page a figure is drawn for: sizes in points on a 16 cm column, drawn on a canvas ten
//! times finer than the SVG's size (so every path lies on a 0.1 px grid, not on whole pixels),
//! and the SVG finished: its displayed size, and `_{..}` in text set as a subscript.

use std::sync::Once;

use plotters::style::FontStyle;

/// Canvas units per CSS pixel: paths are drawn on a grid this much finer than the display.
pub const FINE: f64 = 10.0;
/// Canvas units per point (1 pt = 96/72 CSS px).
pub const PER_PT: f64 = FINE * 96.0 / 72.0;
/// A figure's width: a 16 cm column (453.5 pt).
pub const WIDTH_PT: f64 = 16.0 / 2.54 * 72.0;

/// Type sizes (pt): every text at least 8 pt at the column's width.
pub const TICK_PT: f64 = 8.0;
/// Axis titles.
pub const LABEL_PT: f64 = 8.5;
/// Panel captions.
pub const CAPTION_PT: f64 = 9.0;
/// The figure's title.
pub const TITLE_PT: f64 = 10.0;

/// A length in points as canvas units.
pub fn pt(points: f64) -> u32 {
    (points * PER_PT).round() as u32
}

/// A font size in points as plotters takes it: canvas units times 1.24, which its SVG
/// backend divides the size it writes by (so the text shows at `points`).
pub fn font(points: f64) -> f64 {
    points * PER_PT * 1.24
}

/// Registers the bundled DejaVu Sans as `sans-serif` (it measures text; no system fonts).
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
        // The font is bundled and valid; failure would only lose text measurement.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

/// The notation of every figure: symbols with their subscripts (`_{..}`), whichever way a
/// figure's text spells them (`zeta_c`, `ζc`, `N_MV,z`, `fvb`, ..).
const NOTATION: [(&str, &str); 15] = [
    ("N_MV,z", "N_{MV,z}"),
    ("N_MV", "N_{MV}"),
    ("a_xP95", "a_{xP95}"),
    ("a_yP95", "a_{yP95}"),
    ("a_zP95", "a_{zP95}"),
    ("a_P95", "a_{P95}"),
    ("a_P50", "a_{P50}"),
    ("zeta_c", "ζ_{c}"),
    ("zeta_b", "ζ_{b}"),
    ("ζc", "ζ_{c}"),
    ("ζb", "ζ_{b}"),
    ("fvb", "f_{vb}"),
    ("V_crit", "V_{crit}"),
    ("dV_crit", "dV_{crit}"),
    ("Wz", "W_{z}"),
];

/// `text` in the figures' [`NOTATION`]: each symbol replaced where it stands as a word.
pub fn notation(text: &str) -> String {
    let word = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
    let mut out = String::with_capacity(text.len() + 16);
    let mut i = 0;
    'scan: while i < text.len() {
        let before = text[..i].chars().next_back();
        if !word(before) {
            for (from, to) in NOTATION {
                if text[i..].starts_with(from) && !word(text[i + from.len()..].chars().next()) {
                    out.push_str(to);
                    i += from.len();
                    continue 'scan;
                }
            }
        }
        let c = text[i..].chars().next().unwrap_or(' ');
        out.push(c);
        i += c.len_utf8();
    }
    out
}

/// The SVG as displayed: the root's `width` and `height` a [`FINE`]th of the canvas (its
/// `viewBox`), and each `_{..}` in a text set as a subscript `tspan`.
pub fn finish(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len() + 256);
    let (root, rest) = svg.split_once('\n').unwrap_or((svg, ""));
    out.push_str(&displayed_root(root));
    out.push('\n');
    let mut rest = rest;
    while let Some(at) = rest.find("_{") {
        let Some(close) = rest[at..].find('}') else {
            break;
        };
        out.push_str(&rest[..at]);
        out.push_str("<tspan baseline-shift=\"sub\" font-size=\"80%\">");
        out.push_str(&rest[at + 2..at + close]);
        out.push_str("</tspan>");
        rest = &rest[at + close + 1..];
    }
    out.push_str(rest);
    out
}

/// `<svg width="W" height="H" viewBox="0 0 W H" ..>` with the width and height divided by
/// [`FINE`].
fn displayed_root(root: &str) -> String {
    let attr = |name: &str| -> Option<(usize, usize, f64)> {
        let key = format!(" {name}=\"");
        let start = root.find(&key)? + key.len();
        let len = root[start..].find('"')?;
        Some((start, start + len, root[start..start + len].parse().ok()?))
    };
    let (Some(w), Some(h)) = (attr("width"), attr("height")) else {
        return root.to_string();
    };
    let shown = |v: f64| format!("{}", (v / FINE * 100.0).round() / 100.0);
    format!(
        "{}{}{}{}{}",
        &root[..w.0],
        shown(w.2),
        &root[w.1..h.0],
        shown(h.2),
        &root[h.1..]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_root_is_shown_smaller_and_subscripts_are_set() {
        let svg = "<svg width=\"6047\" height=\"2000\" viewBox=\"0 0 6047 2000\">\n<text>\nN_{MV,z} and ζ_{c}\n</text>\n</svg>";
        let done = finish(svg);
        assert!(done.starts_with("<svg width=\"604.7\" height=\"200\" viewBox=\"0 0 6047 2000\">"));
        assert!(done
            .contains("N<tspan baseline-shift=\"sub\" font-size=\"80%\">MV,z</tspan> and ζ<tspan"));
        assert!(!done.contains("_{"));
    }

    #[test]
    fn symbols_get_one_notation_as_words_only() {
        assert_eq!(notation("optimal zeta_c and ζb"), "optimal ζ_{c} and ζ_{b}");
        assert_eq!(
            notation("N_MV,z = 6 a_P95 (N_MV)"),
            "N_{MV,z} = 6 a_{P95} (N_{MV})"
        );
        assert_eq!(
            notation("fvb = 8 Hz, fvb_hz, xfvb"),
            "f_{vb} = 8 Hz, fvb_hz, xfvb"
        );
    }
}
