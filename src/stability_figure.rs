//! The `stability --plot` figure: (a) the root locus, every eigenvalue of the scan coloured by
//! speed, the imaginary axis as the stability boundary; (b) the least damping ratio against
//! speed with the threshold and the critical speed. SVG, text measured with the bundled DejaVu
//! Sans; [`draw`] takes any plotters backend.

use std::f64::consts::TAU;

use model_runtime::stability::{Critical, Crossing, StabilityPoint};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

mod place;

use crate::plot::PALETTE;
use place::{corners, place, LOWER_LEFT, LOWER_RIGHT, UPPER_LEFT, UPPER_RIGHT};

/// The figure's size in pixels.
pub const SIZE: (u32, u32) = (1240, 640);
/// Roots more damped than this do not widen the root locus's view of Re s.
pub const VIEW_DAMPING: f64 = 0.5;
/// The view's frequency cap: this many times the scan's highest least-damped frequency ...
pub const FREQ_FACTOR: f64 = 3.0;
/// ... or this (Hz), whichever is higher.
pub const MIN_FREQ_CAP_HZ: f64 = 30.0;

const CAPTION_H: f64 = 92.0;
const MARGIN: f64 = 12.0;
const X_LABELS: f64 = 80.0;
const BAR_W: f64 = 124.0;
/// Tick labels and notes (pt).
const TICK: f64 = crate::plot::page::TICK_PT;
const GREY: RGBColor = RGBColor(100, 100, 100);
const UNSTABLE: RGBColor = PALETTE[1];

/// What the figure shows.
pub struct StabilityFigure<'a> {
    /// The model's name, in the title.
    pub model: &'a str,
    /// The scan, by speed.
    pub points: &'a [StabilityPoint],
    /// The damping ratio the critical speed is defined by.
    pub threshold: f64,
    /// The critical speed searched over the scan's range, if it was.
    pub critical: Option<&'a Critical>,
    /// What goes before the title, e.g. `Figure 14`.
    pub number: Option<&'a str>,
}

/// The root locus's view: its ranges and how many of the roots fall inside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Re s (1/s).
    pub re: (f64, f64),
    /// Im s / 2 pi (Hz).
    pub freq: (f64, f64),
    /// Roots inside the view.
    pub shown: usize,
    /// All roots of the scan.
    pub total: usize,
}

impl View {
    fn contains(&self, re: f64, hz: f64) -> bool {
        re.is_finite()
            && hz.is_finite()
            && (self.re.0..=self.re.1).contains(&re)
            && (self.freq.0..=self.freq.1).contains(&hz)
    }
}

fn hz(im: f64) -> f64 {
    im / TAU
}

fn err(e: impl ToString) -> String {
    e.to_string()
}

/// The root locus's view of `points`: frequencies up to the highest root below the cap
/// ([`FREQ_FACTOR`] times the highest least-damped frequency, at least [`MIN_FREQ_CAP_HZ`]);
/// Re s over the roots below the cap damped at most [`VIEW_DAMPING`] and every least damped
/// root, always with the imaginary axis. Stiff and heavily damped roots fall outside.
pub fn view(points: &[StabilityPoint]) -> View {
    let roots = || {
        points
            .iter()
            .flat_map(|p| p.eigenvalues.iter())
            .filter(|s| s.re.is_finite() && s.im.is_finite())
    };
    let f_least = points
        .iter()
        .map(|p| p.least.frequency_hz)
        .filter(|f| f.is_finite())
        .fold(0.0, f64::max);
    let cap = (FREQ_FACTOR * f_least).max(MIN_FREQ_CAP_HZ);
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for s in roots().filter(|s| hz(s.im) <= cap && -s.re <= VIEW_DAMPING * s.norm()) {
        (lo, hi) = (lo.min(s.re), hi.max(s.re));
    }
    for s in points.iter().map(|p| p.least.eigenvalue) {
        if s.re.is_finite() {
            (lo, hi) = (lo.min(s.re), hi.max(s.re));
        }
    }
    let top = roots()
        .filter(|s| hz(s.im) <= cap && s.re >= lo)
        .map(|s| hz(s.im))
        .fold(1.0, f64::max);
    let span = (hi - lo).max(1e-3 * lo.abs().max(1.0));
    let (top, span_f) = ((top * 1.06).min(cap), top);
    let mut v = View {
        re: (lo - 0.06 * span, (hi + 0.06 * span).max(0.12 * span)),
        freq: (-0.035 * span_f, top),
        shown: 0,
        total: roots().count(),
    };
    v.shown = roots().filter(|s| v.contains(s.re, hz(s.im))).count();
    v
}

/// A length in the figure's layout pixels (of its [`SIZE`], 16 cm wide) as canvas units.
fn u(px: f64) -> u32 {
    (px * crate::plot::page::pt(crate::plot::page::WIDTH_PT) as f64 / SIZE.0 as f64).round() as u32
}

/// [`u`] as a signed offset.
fn ui(px: f64) -> i32 {
    let c = crate::plot::page::pt(crate::plot::page::WIDTH_PT) as f64 / SIZE.0 as f64;
    (px * c).round() as i32
}

/// A font of `points` (canvas units).
fn font(points: f64) -> f64 {
    crate::plot::page::font(points)
}

/// Viridis from dark purple to green (its pale yellow end left out: unreadable on white),
/// `t` in [0, 1].
pub fn speed_colour(t: f64) -> RGBColor {
    const STOPS: [u8; 27] = [
        68, 1, 84, 72, 40, 120, 62, 73, 137, 49, 104, 142, 38, 130, 142, 31, 158, 137, 53, 183,
        121, 110, 206, 88, 253, 231, 37,
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.5
    };
    let x = 0.9 * t * 8.0;
    let k = (x.floor() as usize).min(7);
    let f = x - k as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let c = |i: usize| mix(STOPS[3 * k + i], STOPS[3 * k + 3 + i]);
    RGBColor(c(0), c(1), c(2))
}

/// The scan's speed range (km/h).
fn speed_range(points: &[StabilityPoint]) -> (f64, f64) {
    let v = points.iter().map(|p| p.speed * 3.6);
    let lo = v.clone().fold(f64::INFINITY, f64::min);
    let hi = v.fold(f64::NEG_INFINITY, f64::max);
    if lo.is_finite() {
        (lo, hi)
    } else {
        (0.0, 1.0)
    }
}

/// The colour of speed `v` (km/h) on the scan's scale.
fn colour_of(v: f64, (lo, hi): (f64, f64)) -> RGBColor {
    speed_colour(if hi > lo { (v - lo) / (hi - lo) } else { 0.5 })
}

/// Renders the figure as an SVG document.
pub fn render_svg(fig: &StabilityFigure) -> Result<String, String> {
    let mut svg = String::new();
    {
        let size = (u(SIZE.0 as f64), u(SIZE.1 as f64));
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw(&root, fig)?;
        root.present().map_err(err)?;
    }
    Ok(crate::plot::page::finish(&svg))
}

/// Draws the figure on `area` (white background, title, both panels).
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &StabilityFigure,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    crate::plot::page::register_font();
    area.fill(&WHITE).map_err(err)?;
    let (v0, v1) = speed_range(fig.points);
    let title = if v1 > v0 {
        format!(
            "Running stability of {}: {} speeds from {} to {} km/h",
            fig.model,
            fig.points.len(),
            tick(v0),
            tick(v1)
        )
    } else {
        format!("Running stability of {} at {} km/h", fig.model, tick(v0))
    };
    let title = match fig.number {
        Some(n) => format!("{n}: {}{}", title[..1].to_lowercase(), &title[1..]),
        None => title,
    };
    let page = crate::plot::page::TITLE_PT;
    let width = area.dim_in_pixel().0 - u(40.0);
    let lines = crate::plot::draw::wrap(&crate::plot::page::notation(&title), page, width);
    let (top, body) = area.split_vertically(u(14.0 + 40.0 * lines.len() as f64));
    crate::plot::draw::centred_lines(&top, &lines, page, (u(10.0), u(40.0)))?;
    let w = body.dim_in_pixel().0;
    let (left, right) = body.split_horizontally(w * 53 / 100);
    locus(&left, fig)?;
    damping_panel(&right, fig)?;
    Ok(())
}

/// Two centred caption lines at the top of `area`; the rest below.
fn captioned<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    note: &str,
) -> Result<DrawingArea<DB, Shift>, String>
where
    DB::ErrorType: 'static,
{
    let (top, rest) = area.split_vertically(u(CAPTION_H));
    let (w, _) = top.dim_in_pixel();
    let cx = w as i32 / 2;
    let centre = Pos::new(HPos::Center, VPos::Top);
    let big = ("sans-serif", font(crate::plot::page::CAPTION_PT))
        .into_font()
        .color(&BLACK)
        .pos(centre);
    top.draw_text(caption, &big, (cx, ui(4.0))).map_err(err)?;
    let small = ("sans-serif", font(TICK))
        .into_font()
        .color(&GREY)
        .pos(centre);
    // The note in as many lines as the panel's width needs (two at most fit).
    let lines = crate::plot::draw::wrap(note, TICK, w - u(20.0));
    for (k, line) in lines.iter().take(2).enumerate() {
        let y = ui(36.0) + k as i32 * ui(26.0);
        top.draw_text(line, &small, (cx, y)).map_err(err)?;
    }
    Ok(rest)
}

fn crossing<'a>(fig: &StabilityFigure<'a>) -> Option<&'a Crossing> {
    match fig.critical {
        Some(Critical::Crossing(c)) => Some(c),
        _ => None,
    }
}

/// Panel (a): the root locus and, beside it, the speed colour bar.
fn locus<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &StabilityFigure,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let v = view(fig.points);
    let note = clipped_note(fig.points, &v);
    let rest = captioned(area, "(a) root locus, coloured by speed", &note)?;
    let w = rest.dim_in_pixel().0;
    let (plot_area, bar_area) = rest.split_horizontally(w - u(BAR_W));
    let mut chart = ChartBuilder::on(&plot_area)
        .margin(u(MARGIN))
        .margin_right(u(8.0))
        .x_label_area_size(u(X_LABELS))
        .y_label_area_size(u(92.0))
        .build_cartesian_2d(v.re.0..v.re.1, v.freq.0..v.freq.1)
        .map_err(err)?;
    mesh(
        &mut chart,
        "real part Re s [1/s]",
        "damped frequency Im s / 2π [Hz]",
    )?;
    let (f0, f1) = v.freq;
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(0.0, f0), (v.re.1, f1)],
            UNSTABLE.mix(0.07).filled(),
        )))
        .map_err(err)?;
    let speeds = speed_range(fig.points);
    // Lower speeds first, so that the last drawn (fastest) lie on top.
    let mut order: Vec<&StabilityPoint> = fig.points.iter().collect();
    order.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    for p in order {
        let c = colour_of(p.speed * 3.6, speeds);
        let pts = p
            .eigenvalues
            .iter()
            .map(|s| (s.re, hz(s.im)))
            .filter(|&(x, y)| v.contains(x, y));
        chart
            .draw_series(pts.map(|q| Circle::new(q, u(3.5), c.filled())))
            .map_err(err)?;
    }
    chart
        .draw_series(LineSeries::new(
            vec![(0.0, f0), (0.0, f1)],
            BLACK.stroke_width(u(2.0)),
        ))
        .map_err(err)?;
    // What the labels must not cover: the roots and the threshold's ray.
    let mut avoid: Vec<(f64, f64)> = fig
        .points
        .iter()
        .flat_map(|p| p.eigenvalues.iter().map(|s| (s.re, hz(s.im))))
        .filter(|&(x, y)| v.contains(x, y))
        .collect();
    let small = ("sans-serif", font(TICK)).into_font();
    let mut taken = Vec::new();
    let mut labels = vec![
        ("stable".to_string(), vec![((0.0, f1), false, true)], BLACK),
        ("unstable".to_string(), vec![((0.0, f1), true, true)], BLACK),
    ];
    if fig.threshold != 0.0 && fig.threshold.abs() < 1.0 {
        // Roots on the ray Re s = -zeta |s| have damping ratio zeta.
        let slope = -fig.threshold / (1.0 - fig.threshold * fig.threshold).sqrt() * TAU;
        let mut end = (slope * f1, f1);
        if end.0 < v.re.0 {
            end = (v.re.0, v.re.0 / slope);
        } else if end.0 > v.re.1 {
            end = (v.re.1, v.re.1 / slope);
        }
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, 0.0), end],
                u(7.0),
                u(4.0),
                GREY.stroke_width(u(2.0)),
            ))
            .map_err(err)?;
        avoid.extend((0..=40).map(|k| (end.0 * f64::from(k) / 40.0, end.1 * f64::from(k) / 40.0)));
        // Beside the ray, from its end down, on the sides clear of it first.
        let order = if slope < 0.0 {
            [LOWER_LEFT, UPPER_RIGHT, LOWER_RIGHT, UPPER_LEFT]
        } else {
            [LOWER_RIGHT, UPPER_LEFT, LOWER_LEFT, UPPER_RIGHT]
        };
        let spots = (0..6)
            .map(|k| 1.0 - 0.08 * f64::from(k))
            .flat_map(|t| corners((t * end.0, t * end.1), order))
            .collect();
        labels.push((format!("ζ = {}", fig.threshold), spots, GREY));
    }
    let (xr, _) = chart.plotting_area().get_pixel_range();
    for (text, spots, colour) in labels {
        let (at, pos, offset, r) = place(&chart, &spots, (&small, &text), &avoid, &taken, ui(5.0));
        // A label with no room inside the view is left out (the shading says as much).
        if r.0 < xr.start || r.2 > xr.end {
            continue;
        }
        taken.push(r);
        chart
            .draw_series(std::iter::once(
                EmptyElement::at(at) + Text::new(text, offset, small.color(&colour).pos(pos)),
            ))
            .map_err(err)?;
    }
    if let Some(c) = crossing(fig) {
        let s = (c.root.eigenvalue.re, c.root.frequency_hz);
        if v.contains(s.0, s.1) {
            let label = format!("root at {:.1} km/h", c.speed * 3.6);
            let spots = corners(s, [UPPER_LEFT, LOWER_RIGHT, UPPER_RIGHT, LOWER_LEFT]);
            let (_, pos, offset, _) =
                place(&chart, &spots, (&small, &label), &avoid, &taken, ui(13.0));
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at(s)
                        + Circle::new((0, 0), u(9.0), UNSTABLE.stroke_width(u(2.0)))
                        + Text::new(label, offset, small.color(&UNSTABLE).pos(pos)),
                ))
                .map_err(err)?;
        }
    }
    colour_bar(&bar_area, speeds)
}

/// The speed colour bar, its plotting area level with the locus's.
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lo, hi): (f64, f64),
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (lo_r, hi_r) = if hi > lo {
        (lo, hi)
    } else {
        (lo - 1.0, lo + 1.0)
    };
    let mut chart = ChartBuilder::on(area)
        .margin(u(MARGIN))
        .margin_left(u(6.0))
        .margin_right(u(4.0))
        .x_label_area_size(u(X_LABELS))
        .right_y_label_area_size(u(84.0))
        .build_cartesian_2d(0.0..1.0, lo_r..hi_r)
        .map_err(err)?;
    let n = 120;
    let step = (hi_r - lo_r) / n as f64;
    chart
        .draw_series((0..n).map(|k| {
            let y = lo_r + step * k as f64;
            let c = colour_of(y + 0.5 * step, (lo, hi));
            Rectangle::new([(0.0, y), (1.0, (y + 1.6 * step).min(hi_r))], c.filled())
        }))
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(6)
        .y_desc("speed [km/h]")
        .label_style(("sans-serif", font(TICK)))
        .axis_desc_style(("sans-serif", font(crate::plot::page::LABEL_PT)))
        .y_label_formatter(&|y| tick(*y))
        .draw()
        .map_err(err)?;
    Ok(())
}

fn mesh<DB: DrawingBackend>(
    chart: &mut ChartContext<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    x: &str,
    y: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_mesh()
        .x_desc(x)
        .y_desc(y)
        .label_style(("sans-serif", font(TICK)))
        .axis_desc_style(("sans-serif", font(crate::plot::page::LABEL_PT)))
        .light_line_style(RGBColor(240, 240, 240).stroke_width(u(0.6)))
        .bold_line_style(RGBColor(214, 214, 214).stroke_width(u(0.8)))
        .axis_style(BLACK.stroke_width(u(1.2)))
        .set_all_tick_mark_size(u(5.0))
        .max_light_lines(1)
        .x_labels(7)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(err)
}

/// Panel (b): the least damping ratio against speed.
fn damping_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &StabilityFigure,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let thr = fig.threshold;
    let (v0, v1) = speed_range(fig.points);
    let note = match fig.critical {
        Some(Critical::Crossing(c)) => format!(
            "critical mode: {:.2} Hz, dominant {}",
            c.root.frequency_hz, c.root.dominant
        ),
        Some(Critical::Stable) => format!("stable over the scan: ζ above {thr} throughout"),
        Some(Critical::UnstableFrom(_)) => {
            format!(
                "unstable over the scan: ζ at or below {thr} from {} km/h",
                tick(v0)
            )
        }
        None => "a single speed: no critical speed searched".into(),
    };
    let rest = captioned(area, "(b) least damping ratio against speed", &note)?;
    let pts: Vec<(f64, f64)> = fig
        .points
        .iter()
        .map(|p| (p.speed * 3.6, p.least.damping_ratio))
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let (lo, hi) = pts
        .iter()
        .fold((thr, thr), |(lo, hi), p| (lo.min(p.1), hi.max(p.1)));
    let span = (hi - lo).max(0.01);
    let (y0, y1) = (lo - 0.08 * span, hi + 0.12 * span);
    let pad = if v1 > v0 { 0.03 * (v1 - v0) } else { 5.0 };
    let (x0, x1) = (v0 - pad, v1 + pad);
    let mut chart = ChartBuilder::on(&rest)
        .margin(u(MARGIN))
        .margin_right(u(24.0))
        .x_label_area_size(u(X_LABELS))
        .y_label_area_size(u(100.0))
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    mesh(&mut chart, "speed [km/h]", "least damping ratio ζ [-]")?;
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(x0, y0), (x1, thr)],
            UNSTABLE.mix(0.07).filled(),
        )))
        .map_err(err)?;
    chart
        .draw_series(DashedLineSeries::new(
            vec![(x0, thr), (x1, thr)],
            u(7.0),
            u(4.0),
            GREY.stroke_width(u(2.0)),
        ))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(pts.clone(), BLACK.stroke_width(u(1.2))))
        .map_err(err)?;
    // The curve, sampled between its markers, is what the labels must not cover.
    let curve: Vec<(f64, f64)> = pts
        .windows(2)
        .flat_map(|w| {
            (0..8).map(move |k| {
                let t = f64::from(k) / 8.0;
                (
                    w[0].0 + t * (w[1].0 - w[0].0),
                    w[0].1 + t * (w[1].1 - w[0].1),
                )
            })
        })
        .chain(pts.last().copied())
        .collect();
    let small = ("sans-serif", font(TICK)).into_font();
    let mut taken = Vec::new();
    let below = if thr == 0.0 {
        "unstable"
    } else {
        "below the threshold"
    };
    let labels = [
        (
            format!("threshold ζ = {thr}"),
            vec![
                ((x1, thr), false, false),
                ((x1, thr), false, true),
                ((x0, thr), true, false),
                ((x0, thr), true, true),
            ],
            ui(5.0),
        ),
        (below.to_string(), vec![((x0, y0), true, false)], ui(6.0)),
    ];
    for (text, spots, gap) in labels {
        let (at, pos, offset, r) = place(&chart, &spots, (&small, &text), &curve, &taken, gap);
        taken.push(r);
        chart
            .draw_series(std::iter::once(
                EmptyElement::at(at) + Text::new(text, offset, small.color(&GREY).pos(pos)),
            ))
            .map_err(err)?;
    }
    let speeds = speed_range(fig.points);
    chart
        .draw_series(pts.iter().map(|&(x, y)| {
            EmptyElement::at((x, y))
                + Circle::new((0, 0), u(4.5), colour_of(x, speeds).filled())
                + Circle::new((0, 0), u(4.5), BLACK.stroke_width(u(1.0)))
        }))
        .map_err(err)?;
    if let Some(c) = crossing(fig) {
        let vc = c.speed * 3.6;
        chart
            .draw_series(DashedLineSeries::new(
                vec![(vc, y0), (vc, thr)],
                u(3.0),
                u(3.0),
                UNSTABLE.stroke_width(u(2.0)),
            ))
            .map_err(err)?;
        let label = format!("critical speed {vc:.1} km/h");
        let font = ("sans-serif", font(crate::plot::page::LABEL_PT)).into_font();
        let spots = corners(
            (vc, thr),
            [UPPER_RIGHT, LOWER_LEFT, UPPER_LEFT, LOWER_RIGHT],
        );
        let (_, pos, offset, _) = place(&chart, &spots, (&font, &label), &curve, &taken, ui(10.0));
        let style = font.color(&UNSTABLE).pos(pos);
        chart
            .draw_series(std::iter::once(
                EmptyElement::at((vc, thr))
                    + Circle::new((0, 0), u(6.5), UNSTABLE.filled())
                    + Circle::new((0, 0), u(6.5), WHITE.stroke_width(u(1.0)))
                    + Text::new(label, offset, style),
            ))
            .map_err(err)?;
    }
    Ok(())
}

/// The locus's second caption line: how many roots are outside the view, and why.
fn clipped_note(points: &[StabilityPoint], v: &View) -> String {
    if v.shown == v.total {
        return format!("all {} roots of the scan shown", v.total);
    }
    let roots = points.iter().flat_map(|p| p.eigenvalues.iter());
    let stiff = roots.clone().filter(|s| hz(s.im) > v.freq.1).count();
    let damped = roots
        .filter(|s| hz(s.im) <= v.freq.1 && !v.contains(s.re, hz(s.im)))
        .count();
    let mut parts = Vec::new();
    if damped > 0 {
        parts.push(format!("{damped} with Re s < {} 1/s", sig(v.re.0)));
    }
    if stiff > 0 {
        parts.push(format!("{stiff} above {} Hz", sig(v.freq.1)));
    }
    format!(
        "{} of {} roots shown; not shown: {}",
        v.shown,
        v.total,
        parts.join(", ")
    )
}

/// Three significant digits.
fn sig(v: f64) -> String {
    let digits = if v == 0.0 || !v.is_finite() {
        0
    } else {
        (2 - v.abs().log10().floor() as i32).max(0) as usize
    };
    format!("{v:.digits$}").replace('-', "−")
}

/// Tick labels: plain for ordinary magnitudes, scientific for very small or large ones.
fn tick(v: f64) -> String {
    let a = v.abs();
    if a < 1e-12 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.1e}")
    } else {
        let s = format!("{v:.3}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.replace('-', "−")
    }
}
