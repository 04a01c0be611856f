//! Drawing a figure: its title, its legend in rows above the panels, and each panel (bands,
//! grid, decades, reference lines, clipped curves).

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axes::{bounds, clip, minor_decades, plotted, power_label, tick_label};
use super::page::{font, pt, CAPTION_PT, LABEL_PT, TICK_PT};
use super::{Panel, Style, BAND_TINTS, PALETTE};

type Chart<'a, 'b, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A legend entry: label, colour index, style.
pub type Entry = (String, usize, Style);

const GRID: RGBColor = RGBColor(222, 222, 222);
const MINOR: RGBColor = RGBColor(240, 240, 240);
const NOTE: RGBColor = RGBColor(70, 70, 70);

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// The figure's legend, above its panels: every labelled curve once, in order of first
/// appearance (a curve that several panels draw is listed once).
pub fn shared_legend(panels: &[Panel]) -> Option<Vec<Entry>> {
    let mut entries: Vec<Entry> = Vec::new();
    for s in panels.iter().flat_map(|p| &p.series) {
        let entry = (s.label.clone(), s.color, s.style);
        if !s.label.is_empty() && !entries.contains(&entry) {
            entries.push(entry);
        }
    }
    (!entries.is_empty()).then_some(entries)
}

/// The legend's rows for a figure `width` wide (canvas units): entries' indices per row.
pub fn legend_rows(entries: &[Entry], width: u32) -> Vec<Vec<usize>> {
    let mut rows: Vec<Vec<usize>> = Vec::new();
    let mut used = 0;
    for (k, (label, _, _)) in entries.iter().enumerate() {
        let w = entry_width(label);
        match rows.last_mut() {
            Some(row) if used + LEGEND_SPACE + w <= width => {
                row.push(k);
                used += LEGEND_SPACE + w;
            }
            _ => {
                rows.push(vec![k]);
                used = w;
            }
        }
    }
    rows
}

/// The space between legend entries, and an entry's width (sample, gap, label).
const LEGEND_SPACE: u32 = (10.0 * super::page::PER_PT) as u32;
fn entry_width(label: &str) -> u32 {
    pt(14.0) + pt(3.0) + text_width(label, TICK_PT)
}

/// The width `text` takes in `font` (canvas units), its subscripts' markup not counted.
pub fn text_width(text: &str, points: f64) -> u32 {
    let shown = text.replace("_{", "").replace('}', "");
    let f = ("sans-serif", font(points)).into_font();
    f.box_size(&shown).map_or(0, |(w, _)| w)
}

/// `text` broken into lines no wider than `width` (canvas units) at `points`.
pub fn wrap(text: &str, points: f64, width: u32) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(line) if text_width(&format!("{line} {word}"), points) <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// Lines of text centred in `area`, `leading` apart from `top` (canvas units).
pub fn centred_lines<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    lines: &[String],
    points: f64,
    (top, leading): (u32, u32),
) -> Result<(), String> {
    let (w, _) = area.dim_in_pixel();
    let style = ("sans-serif", font(points))
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Top));
    for (k, line) in lines.iter().enumerate() {
        let y = top + leading * k as u32;
        area.draw_text(line, &style, ((w / 2) as i32, y as i32))
            .map_err(err)?;
    }
    Ok(())
}

/// The line sample of a legend entry, `length` wide from `(x, y)`.
fn sample<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    length: i32,
    color: RGBColor,
    style: Style,
) -> Result<(), String> {
    let line = color.stroke_width(pt(1.0));
    match style {
        Style::Line | Style::LineMarkers => {
            area.draw(&PathElement::new(vec![(x, y), (x + length, y)], line))
                .map_err(err)?;
            if style == Style::LineMarkers {
                let c = Circle::new((x + length / 2, y), pt(1.8), color.filled());
                area.draw(&c).map_err(err)?;
            }
        }
        Style::Dashed => {
            let dash = length * 2 / 5;
            area.draw(&PathElement::new(vec![(x, y), (x + dash, y)], line))
                .map_err(err)?;
            let right = vec![(x + length - dash, y), (x + length, y)];
            area.draw(&PathElement::new(right, line)).map_err(err)?;
        }
        Style::Markers => {
            let c = Cross::new((x + length / 2, y), pt(2.5), line);
            area.draw(&c).map_err(err)?;
        }
    }
    Ok(())
}

/// The legend's rows, each centred, `leading` apart.
pub fn legend_row<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
    leading: u32,
) -> Result<(), String> {
    let (w, _) = area.dim_in_pixel();
    let style = ("sans-serif", font(TICK_PT))
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (r, row) in legend_rows(entries, w).iter().enumerate() {
        let widths: Vec<u32> = row.iter().map(|&k| entry_width(&entries[k].0)).collect();
        let total = widths.iter().sum::<u32>() + LEGEND_SPACE * (row.len() as u32 - 1);
        let y = (leading / 2 + leading * r as u32) as i32;
        let mut x = (w.saturating_sub(total) / 2) as i32;
        for (&k, width) in row.iter().zip(&widths) {
            let (label, color, kind) = &entries[k];
            sample(
                area,
                (x, y),
                pt(14.0) as i32,
                PALETTE[color % PALETTE.len()],
                *kind,
            )?;
            area.draw_text(label, &style, (x + pt(17.0) as i32, y))
                .map_err(err)?;
            x += (width + LEGEND_SPACE) as i32;
        }
    }
    Ok(())
}

/// One panel (its curves' legend is the figure's).
pub fn panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let ((x0, x1), (y0, y1)) = bounds(panel);
    // The caption in its own rows (as many as its width needs), clear of the top tick label.
    let lines = wrap(
        &panel.title,
        CAPTION_PT,
        area.dim_in_pixel().0.saturating_sub(pt(6.0)),
    );
    let leading = CAPTION_PT * 1.3;
    let height = leading * (lines.len() as f64 - 1.0) + CAPTION_PT * 1.24 + 4.0;
    let (caption, area) = area.split_vertically(pt(height));
    centred_lines(&caption, &lines, CAPTION_PT, (pt(2.0), pt(leading)))?;
    let mut chart = ChartBuilder::on(&area)
        .margin(pt(3.0))
        .margin_top(pt(5.0))
        .margin_right(pt(10.0))
        .x_label_area_size(pt(30.0))
        .y_label_area_size(pt(44.0))
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    draw_bands(&mut chart, panel, false)?;
    if panel.log_y {
        for v in minor_decades(y0, y1) {
            let line = LineSeries::new([(x0, v), (x1, v)], MINOR.stroke_width(pt(0.4)));
            chart.draw_series(line).map_err(err)?;
        }
    }
    let decades = (y1 - y0).round().max(1.0) as usize + 1;
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .label_style(("sans-serif", font(TICK_PT)))
        .axis_desc_style(("sans-serif", font(LABEL_PT)))
        .axis_style(BLACK.stroke_width(pt(0.6)))
        .bold_line_style(GRID.stroke_width(pt(0.4)))
        .light_line_style(MINOR.stroke_width(pt(0.3)))
        .set_all_tick_mark_size(pt(2.5))
        .x_labels(6)
        .max_light_lines(if panel.log_y { 0 } else { 1 })
        .x_label_formatter(&|x| tick_label(*x));
    if panel.log_y {
        mesh.y_labels(decades)
            .y_label_formatter(&|y| power_label(*y));
    } else {
        mesh.y_labels(6).y_label_formatter(&|y| tick_label(*y));
    }
    mesh.draw().map_err(err)?;
    draw_bands(&mut chart, panel, true)?;
    draw_marks(&mut chart, panel, (y0, y1))?;
    for s in &panel.series {
        let color = PALETTE[s.color % PALETTE.len()];
        let line = color.stroke_width(pt(1.0));
        let pieces = clip(&plotted(panel, &s.points), (x0, x1), (y0, y1));
        match s.style {
            Style::Line | Style::LineMarkers => {
                for piece in &pieces {
                    chart
                        .draw_series(LineSeries::new(piece.clone(), line))
                        .map_err(err)?;
                }
            }
            Style::Dashed => {
                for piece in &pieces {
                    let dashed = DashedLineSeries::new(piece.clone(), pt(4.0), pt(2.5), line);
                    chart.draw_series(dashed).map_err(err)?;
                }
            }
            Style::Markers => {
                let crosses = plotted(panel, &s.points)
                    .into_iter()
                    .filter(|&(x, y)| x >= x0 && x <= x1 && y >= y0 && y <= y1)
                    .map(|p| Cross::new(p, pt(2.5), line));
                chart.draw_series(crosses).map_err(err)?;
            }
        }
        if s.style == Style::LineMarkers {
            let inside = pieces.iter().flatten();
            let dots = inside.map(|&p| Circle::new(p, pt(1.8), color.filled()));
            chart.draw_series(dots).map_err(err)?;
        }
    }
    Ok(())
}

/// Vertical reference lines, their labels near the bottom.
fn draw_marks<DB: DrawingBackend>(
    chart: &mut Chart<'_, '_, DB>,
    panel: &Panel,
    (y0, y1): (f64, f64),
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let x = chart.x_range();
    for (at, label) in &panel.marks {
        let style = NOTE.stroke_width(pt(0.6));
        let line = DashedLineSeries::new(vec![(*at, y0), (*at, y1)], pt(3.0), pt(2.0), style);
        chart.draw_series(line).map_err(err)?;
        // To the right of the line, or to its left in the right third of the panel.
        let right_third = *at > x.start + 0.66 * (x.end - x.start);
        let (pos, text) = match right_third {
            true => (HPos::Right, format!("{label} ")),
            false => (HPos::Left, format!(" {label}")),
        };
        let font = ("sans-serif", font(TICK_PT))
            .into_font()
            .color(&NOTE)
            .pos(Pos::new(pos, VPos::Bottom));
        let place = (*at, y0 + 0.03 * (y1 - y0));
        chart
            .draw_series(std::iter::once(Text::new(text, place, font)))
            .map_err(err)?;
    }
    Ok(())
}

/// The panel's bands within the axis: their tints (`labels` false, under the grid) or their
/// labels in each band's upper left corner (`labels` true, over the grid).
fn draw_bands<DB: DrawingBackend>(
    chart: &mut Chart<'_, '_, DB>,
    panel: &Panel,
    labels: bool,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (x, y) = (chart.x_range(), chart.y_range());
    let axis = |v: f64| if panel.log_y { v.log10() } else { v };
    for (k, (lo, hi, label)) in panel.bands.iter().enumerate() {
        let (lo, hi) = (axis(*lo).max(y.start), axis(*hi).min(y.end));
        if lo >= hi {
            continue;
        }
        if labels {
            let font = ("sans-serif", font(TICK_PT))
                .into_font()
                .color(&NOTE)
                .pos(Pos::new(HPos::Left, VPos::Top));
            let span = (x.end - x.start, y.end - y.start);
            let at = (x.start + 0.015 * span.0, hi - 0.012 * span.1);
            chart.draw_series(std::iter::once(Text::new(label.clone(), at, font)))
        } else {
            let tint = BAND_TINTS[k % BAND_TINTS.len()];
            let corners = [(x.start, lo), (x.end, hi)];
            chart.draw_series(std::iter::once(Rectangle::new(corners, tint.filled())))
        }
        .map_err(err)?;
    }
    Ok(())
}
