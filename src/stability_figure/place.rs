//! Where the stability figure's labels go: the corner around a point whose box stays in the
//! plotting area and covers the fewest roots, curve samples and other labels.

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{u, ui};

/// A text box in pixels: left, top, right, bottom.
pub(super) type Rect = (i32, i32, i32, i32);

/// A place a label may take: a point, and whether the text lies right of it and below it.
pub(super) type Spot = ((f64, f64), bool, bool);

/// The four corners around `at`, in order of preference.
pub(super) fn corners(at: (f64, f64), order: [(bool, bool); 4]) -> [Spot; 4] {
    order.map(|(right, below)| (at, right, below))
}

pub(super) const UPPER_LEFT: (bool, bool) = (false, false);
pub(super) const UPPER_RIGHT: (bool, bool) = (true, false);
pub(super) const LOWER_LEFT: (bool, bool) = (false, true);
pub(super) const LOWER_RIGHT: (bool, bool) = (true, true);

/// Where a label goes: the first of `spots` whose box, `gap` pixels off its point, stays
/// inside the plotting area and covers the fewest `obstacles` (points) and `taken` boxes.
/// Returns the point, the text's anchor and offset, and its box.
pub(super) fn place<DB: DrawingBackend>(
    chart: &ChartContext<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    spots: &[Spot],
    (font, text): (&FontDesc, &str),
    obstacles: &[(f64, f64)],
    taken: &[Rect],
    gap: i32,
) -> ((f64, f64), Pos, (i32, i32), Rect) {
    let (w, h) = font
        .box_size(text)
        .unwrap_or((u(8.0) * text.len() as u32, u(16.0)));
    // The measured box is the glyphs' ink: a little more keeps neighbours apart.
    let (w, h) = (w as i32 + ui(2.0), h as i32 + ui(5.0));
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    // Distinct pixels (2 px apart): a root that stays put over the scan counts once.
    let two = ui(2.0);
    let mut pixels: Vec<(i32, i32)> = obstacles
        .iter()
        .map(|p| chart.backend_coord(p))
        .map(|(x, y)| (x / two * two, y / two * two))
        .collect();
    pixels.sort_unstable();
    pixels.dedup();
    let rect = |&(at, right, below): &Spot| {
        let (ax, ay) = chart.backend_coord(&at);
        let x0 = if right { ax + gap } else { ax - gap - w };
        let y0 = if below { ay + gap } else { ay - gap - h };
        (x0, y0, x0 + w, y0 + h)
    };
    let cost = |spot: &Spot| {
        let r = rect(spot);
        let inside = r.0 >= xr.start && r.2 <= xr.end && r.1 >= yr.start && r.3 <= yr.end;
        let m = ui(5.0);
        let near =
            |&(x, y): &(i32, i32)| x >= r.0 - m && x <= r.2 + m && y >= r.1 - m && y <= r.3 + m;
        let overlaps = taken
            .iter()
            .filter(|t| t.0 < r.2 && r.0 < t.2 && t.1 < r.3 && r.1 < t.3)
            .count();
        (
            !inside,
            100 * overlaps + pixels.iter().filter(|p| near(p)).count(),
        )
    };
    let best = spots.iter().min_by_key(|s| cost(s)).copied();
    let spot = best.unwrap_or(((0.0, 0.0), true, false));
    let (at, right, below) = spot;
    let hpos = if right { HPos::Left } else { HPos::Right };
    let vpos = if below { VPos::Top } else { VPos::Bottom };
    let offset = (
        if right { gap } else { -gap },
        if below { gap } else { -gap },
    );
    (at, Pos::new(hpos, vpos), offset, rect(&spot))
}
