//! Line charts as SVG for a journal column (plotters' SVG backend, text measured with the
//! bundled DejaVu Sans so no system font library is needed): one figure of side-by-side
//! panels under a numbered title, one legend for the figure when its panels share their
//! curves, axis labels, logarithmic axes in whole decades. [`page`] sets the sizes (16 cm
//! wide, text of 8 pt and more) and the 0.1 px drawing grid; [`axes`] the ranges, ticks and
//! clipping; [`draw`] the drawing. Text may carry `_{..}` for a subscript.

pub mod axes;
pub(crate) mod draw;
pub mod page;

use plotters::prelude::*;

/// Okabe-Ito colours, readable by colour-blind readers: black, vermillion, blue, green,
/// reddish purple, orange, sky blue.
pub const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 0, 0),
    RGBColor(213, 94, 0),
    RGBColor(0, 114, 178),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// Light tints of horizontal bands, in band order: green to red, from good to bad.
pub const BAND_TINTS: [RGBColor; 5] = [
    RGBColor(223, 242, 227),
    RGBColor(236, 245, 214),
    RGBColor(252, 244, 212),
    RGBColor(252, 228, 206),
    RGBColor(248, 212, 208),
];

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
    /// Markers only.
    Markers,
    /// A line with markers.
    LineMarkers,
}

/// One curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
    /// Colour index into [`PALETTE`].
    pub color: usize,
    /// Drawing style.
    pub style: Style,
}

/// One panel: axes, labels and curves.
#[derive(Debug, Clone)]
pub struct Panel {
    /// Caption above the panel.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
    /// Vertical reference lines: (x, label).
    pub marks: Vec<(f64, String)>,
    /// Logarithmic y axis (five decades below the largest value).
    pub log_y: bool,
    /// The y axis's range in data units, instead of one fitted to the data ([`share_y`]).
    pub y_range: Option<(f64, f64)>,
    /// Horizontal bands behind the curves: (low y, high y, label) in data units, tinted by
    /// [`BAND_TINTS`] in order; only their part within the axis is drawn.
    pub bands: Vec<(f64, f64, String)>,
}

impl Panel {
    /// A linear panel with no reference lines.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        series: Vec<Series>,
    ) -> Self {
        Panel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series,
            marks: Vec::new(),
            log_y: false,
            y_range: None,
            bands: Vec::new(),
        }
    }

    /// With a logarithmic y axis.
    pub fn log_y(mut self) -> Self {
        self.log_y = true;
        self
    }

    /// With vertical reference lines.
    pub fn marks(mut self, marks: Vec<(f64, String)>) -> Self {
        self.marks = marks;
        self
    }

    /// With the y axis over `low..high` (data units).
    pub fn y_range(mut self, low: f64, high: f64) -> Self {
        self.y_range = Some((low, high));
        self
    }

    /// With labelled horizontal bands behind the curves.
    pub fn bands(mut self, bands: Vec<(f64, f64, String)>) -> Self {
        self.bands = bands;
        self
    }
}

/// Gives every panel the y range that fits them all (panels of the same kind of axis), so
/// that panels which compare share one scale.
pub fn share_y(panels: &mut [Panel]) {
    let (lo, hi) = panels
        .iter()
        .map(|p| axes::bounds(p).1)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (y0, y1)| {
            (a.min(y0), b.max(y1))
        });
    for p in panels {
        let data = |y: f64| if p.log_y { 10f64.powf(y) } else { y };
        p.y_range = Some((data(lo), data(hi)));
    }
}

/// A legend entry that explains a line style, drawn in black with no data.
pub fn key(label: &str, style: Style) -> Series {
    Series {
        label: label.into(),
        points: Vec::new(),
        color: 0,
        style,
    }
}

/// The most panels side by side in a row.
pub const PER_ROW: usize = 3;

/// Renders `panels` under `title` into an SVG document 16 cm wide, in rows of at most
/// [`PER_ROW`], each panel of the aspect ratio `panel_size` (width, height) within 140 to
/// 210 pt of height.
pub fn render(title: &str, panels: &[Panel], panel_size: (u32, u32)) -> Result<String, String> {
    page::register_font();
    let title = page::notation(title);
    let mut panels: Vec<Panel> = panels.iter().map(in_notation).collect();
    // Panels on one scale under one axis title: the title once, on the first.
    let first = panels.first().map(|p| (p.y_range, p.y_label.clone()));
    let shared_axis = first.as_ref().is_some_and(|(range, label)| {
        range.is_some()
            && panels
                .iter()
                .all(|p| (p.y_range, &p.y_label) == (*range, label))
    });
    if shared_axis {
        // The axis title on the first panel of each row.
        let later = panels
            .iter_mut()
            .enumerate()
            .filter(|(i, _)| i % PER_ROW != 0);
        later.for_each(|(_, p)| p.y_label.clear());
    }
    let panels = &panels[..];
    let mut svg = String::new();
    {
        let n = panels.len().max(1);
        let (columns, rows) = (n.min(PER_ROW), n.div_ceil(PER_ROW));
        let shared = draw::shared_legend(panels);
        let panel_w = page::WIDTH_PT / columns as f64;
        let aspect = f64::from(panel_size.1) / f64::from(panel_size.0.max(1));
        let panel_h = (panel_w * aspect).clamp(140.0, 210.0);
        let lines = draw::wrap(&title, page::TITLE_PT, page::pt(page::WIDTH_PT - 20.0));
        let leading = page::TITLE_PT * 1.45;
        let title_h = 8.0 + leading * lines.len() as f64;
        let legend_leading = 15.0;
        let legend_rows = shared.as_ref().map_or(0, |e| {
            draw::legend_rows(e, page::pt(page::WIDTH_PT - 20.0)).len()
        });
        let legend_h =
            legend_leading * legend_rows as f64 + if legend_rows > 0 { 3.0 } else { 0.0 };
        let size = (
            page::pt(page::WIDTH_PT),
            page::pt(panel_h * rows as f64 + title_h + legend_h),
        );
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (top, body) = root.split_vertically(page::pt(title_h));
        draw::centred_lines(
            &top,
            &lines,
            page::TITLE_PT,
            (page::pt(5.0), page::pt(leading)),
        )?;
        let body = match &shared {
            Some(entries) => {
                let (row, body) = body.split_vertically(page::pt(legend_h));
                draw::legend_row(&row, entries, page::pt(legend_leading))?;
                body
            }
            None => body,
        };
        for (area, panel) in body.split_evenly((rows, columns)).iter().zip(panels) {
            draw::panel(area, panel)?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(page::finish(&svg))
}

/// A panel with its text in the figures' notation.
fn in_notation(p: &Panel) -> Panel {
    let mut p = p.clone();
    for text in [&mut p.title, &mut p.x_label, &mut p.y_label] {
        *text = page::notation(text);
    }
    p.series
        .iter_mut()
        .for_each(|s| s.label = page::notation(&s.label));
    p.marks.iter_mut().for_each(|m| m.1 = page::notation(&m.1));
    p.bands.iter_mut().for_each(|b| b.2 = page::notation(&b.2));
    p
}
