//! Running stability of the paper's vehicle in three planes on its wheelsets (`rigid3d`), for
//! `reproduce`: the root locus and least damping ratio over speed (Figure 14), and the critical
//! speed against the primary yaw stiffness with the elasticities `(p / V) dV_crit/dp` of the
//! parameters that move it most (Figure 15), each with the exact method the `stability`
//! command uses.

use std::fmt::Write as _;

use model_runtime::stability::{critical_gradient, critical_speed, scan, Critical, StabilityPoint};
use model_runtime::{kmh, AnalysisError, Model};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use rayon::prelude::*;

use crate::plot::{axes, draw, page};
use crate::stability_figure::{render_svg, StabilityFigure};

/// The scan's speeds (km/h): 100 to 500 in steps of 10.
const SCAN_KMH: (f64, f64, f64) = (100.0, 500.0, 10.0);

/// The critical speed's search (km/h).
const SEARCH_KMH: (f64, f64) = (50.0, 900.0);

/// Factors on the primary longitudinal stiffness `kxp` (the primary yaw stiffness is
/// `2 kxp bp^2` per wheelset).
const KXP_FACTORS: [f64; 12] = [0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.25, 1.5, 2.0];

/// Parameters shown in the elasticity bars.
const BARS: usize = 10;

/// The study's results.
pub struct StabilityStudy {
    points: Vec<StabilityPoint>,
    critical: Critical,
    /// `(primary yaw stiffness [N m/rad], critical speed [km/h] or None when stable)`.
    yaw: Vec<(f64, Option<f64>)>,
    /// `(parameter, elasticity, dV_crit/dp in km/h per SI unit)`, largest first.
    elasticities: Vec<(String, f64, f64)>,
}

fn model() -> &'static dyn Model {
    *crate::models::registry()
        .iter()
        .find(|m| m.info().name == "rigid3d")
        .expect("rigid3d is registered")
}

fn default(m: &dyn Model, name: &str) -> f64 {
    m.info().default_of(name).unwrap_or(f64::NAN)
}

impl StabilityStudy {
    /// Scans, searches and differentiates.
    pub fn compute() -> Result<Self, AnalysisError> {
        let m = model();
        let (a, b, step) = SCAN_KMH;
        let n = ((b - a) / step).round() as usize;
        let speeds: Vec<f64> = (0..=n).map(|k| kmh(a + step * k as f64)).collect();
        let points = scan(m, &[], &speeds)?;
        let search = (kmh(SEARCH_KMH.0), kmh(SEARCH_KMH.1));
        let critical = critical_speed(m, &[], search, 0.0)?;
        let (kxp, bp) = (default(m, "kxp"), default(m, "bp"));
        let yaw = KXP_FACTORS
            .par_iter()
            .map(|f| {
                let found = critical_speed(m, &[("kxp", f * kxp)], search, 0.0)?;
                let v = match found {
                    Critical::Crossing(c) => Some(c.speed * 3.6),
                    _ => None,
                };
                Ok((2.0 * f * kxp * bp * bp, v))
            })
            .collect::<Result<Vec<_>, AnalysisError>>()?;
        let mut elasticities = Vec::new();
        if let Critical::Crossing(c) = &critical {
            let params = m.info().design_names();
            let g = critical_gradient(m, &[], c, &params)?;
            for (p, dv) in params.iter().zip(g) {
                let e = default(m, p) * dv / c.speed;
                if e.is_finite() && e != 0.0 {
                    elasticities.push((p.to_string(), e, 3.6 * dv));
                }
            }
            elasticities.sort_by(|x, y| y.1.abs().total_cmp(&x.1.abs()));
        }
        Ok(StabilityStudy {
            points,
            critical,
            yaw,
            elasticities,
        })
    }

    /// The critical speed at the defaults (km/h).
    pub fn critical_kmh(&self) -> Option<f64> {
        match &self.critical {
            Critical::Crossing(c) => Some(c.speed * 3.6),
            _ => None,
        }
    }

    /// The scan over speed (Figure 14).
    pub fn points(&self) -> &[StabilityPoint] {
        &self.points
    }

    /// The critical speed's search at the defaults.
    pub fn critical(&self) -> &Critical {
        &self.critical
    }

    /// `(primary yaw stiffness [N m/rad], critical speed [km/h] or None when stable)`.
    pub fn yaw(&self) -> &[(f64, Option<f64>)] {
        &self.yaw
    }

    /// `(parameter, elasticity, dV_crit/dp in km/h per SI unit)`, largest first.
    pub fn elasticities(&self) -> &[(String, f64, f64)] {
        &self.elasticities
    }

    /// `(file stem, title, SVG, CSV)` of Figures 14 and 15.
    pub fn figures(&self) -> Result<Vec<(String, String, String, String)>, String> {
        let locus = render_svg(&StabilityFigure {
            model: "rigid3d",
            points: &self.points,
            threshold: 0.0,
            critical: Some(&self.critical),
            number: Some("Figure 14 (beyond the paper)"),
        })?;
        let mut scan_csv = "speed_kmh,min_damping_ratio,frequency_hz,dominant\n".to_string();
        for p in &self.points {
            let l = &p.least;
            let _ = writeln!(
                scan_csv,
                "{},{},{},{}",
                (p.speed * 3.6 * 1e9).round() / 1e9,
                l.damping_ratio,
                l.frequency_hz,
                l.dominant
            );
        }
        let mut yaw_csv = "primary_yaw_stiffness_n_m_per_rad,critical_speed_kmh\n".to_string();
        for (k, v) in &self.yaw {
            let _ = writeln!(
                yaw_csv,
                "{k},{}",
                v.map_or(String::new(), |v| v.to_string())
            );
        }
        yaw_csv.push_str("\nparameter,elasticity,dvcrit_dp_kmh_per_si\n");
        for (p, e, d) in &self.elasticities {
            let _ = writeln!(yaw_csv, "{p},{e},{d}");
        }
        Ok(vec![
            (
                "fig14_rigid3d_stability".into(),
                "Figure 14 (beyond the paper): running stability of rigid3d on its wheelsets"
                    .into(),
                locus,
                scan_csv,
            ),
            (
                "fig15_rigid3d_critical_speed".into(),
                "Figure 15 (beyond the paper): the critical speed of rigid3d and what moves it"
                    .into(),
                self.sensitivity_svg()?,
                yaw_csv,
            ),
        ])
    }

    /// Figure 15: the critical speed against the primary yaw stiffness, and the elasticities,
    /// on the figures' page ([`crate::plot::page`]: 16 cm wide, 8 pt text, a 0.1 px grid).
    fn sensitivity_svg(&self) -> Result<String, String> {
        let err = |e: &dyn std::fmt::Display| e.to_string();
        page::register_font();
        let mut svg = String::new();
        {
            let size = (page::pt(page::WIDTH_PT), page::pt(230.0));
            let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
            root.fill(&WHITE).map_err(|e| err(&e))?;
            let title = match self.critical_kmh() {
                Some(v) => format!(
                    "Figure 15 (beyond the paper): critical speed of rigid3d, {v:.1} km/h at the \
                     defaults, and its sensitivities"
                ),
                None => "Figure 15 (beyond the paper): critical speed of rigid3d".to_string(),
            };
            let (top, body) = root.split_vertically(page::pt(24.0));
            let lines = [page::notation(&title)];
            draw::centred_lines(&top, &lines, page::TITLE_PT, (page::pt(5.0), 0))?;
            let (left, right) = body.split_horizontally(size.0 * 52 / 100);
            self.yaw_panel(&left).map_err(|e| err(&e))?;
            self.bars_panel(&right).map_err(|e| err(&e))?;
            root.present().map_err(|e| err(&e))?;
        }
        Ok(page::finish(&svg))
    }

    /// A panel's caption row; the area below it.
    fn captioned<DB: DrawingBackend>(
        area: &DrawingArea<DB, plotters::coord::Shift>,
        caption: &str,
    ) -> Result<DrawingArea<DB, plotters::coord::Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
        let (row, rest) = area.split_vertically(page::pt(page::CAPTION_PT * 1.24 + 4.0));
        let (w, _) = row.dim_in_pixel();
        let style = ("sans-serif", page::font(page::CAPTION_PT))
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Top));
        row.draw_text(
            &page::notation(caption),
            &style,
            ((w / 2) as i32, page::pt(2.0) as i32),
        )?;
        Ok(rest)
    }

    fn yaw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let found: Vec<(f64, f64)> = self
            .yaw
            .iter()
            .filter_map(|(k, v)| v.map(|v| (k / 1e6, v)))
            .collect();
        let x1 = self.yaw.iter().map(|(k, _)| k / 1e6).fold(0.0, f64::max) * 1.05;
        let y1 = found.iter().map(|p| p.1).fold(0.0, f64::max) * 1.15;
        let area = Self::captioned(area, "(a) critical speed against the primary yaw stiffness")?;
        let mut chart = ChartBuilder::on(&area)
            .margin(page::pt(3.0))
            .margin_top(page::pt(5.0))
            .margin_right(page::pt(7.0))
            .x_label_area_size(page::pt(30.0))
            .y_label_area_size(page::pt(44.0))
            .build_cartesian_2d(0.0..x1.max(1.0), 0.0..y1.max(1.0))?;
        chart
            .configure_mesh()
            .x_desc("primary yaw stiffness 2 kxp bp² per wheelset [MN m/rad]")
            .y_desc("critical speed [km/h]")
            .label_style(("sans-serif", page::font(page::TICK_PT)))
            .axis_desc_style(("sans-serif", page::font(page::LABEL_PT)))
            .axis_style(BLACK.stroke_width(page::pt(0.6)))
            .bold_line_style(RGBColor(222, 222, 222).stroke_width(page::pt(0.4)))
            .max_light_lines(1)
            .light_line_style(RGBColor(240, 240, 240).stroke_width(page::pt(0.3)))
            .set_all_tick_mark_size(page::pt(2.5))
            .x_labels(6)
            .y_labels(6)
            .x_label_formatter(&|x| axes::tick_label(*x))
            .y_label_formatter(&|y| axes::tick_label(*y))
            .draw()?;
        let blue = RGBColor(0, 114, 178);
        let line = blue.stroke_width(page::pt(1.0));
        chart.draw_series(LineSeries::new(found.iter().copied(), line))?;
        let dot = |p| Circle::new(p, page::pt(1.8), blue.filled());
        chart.draw_series(found.iter().map(|&p| dot(p)))?;
        if let (Some(v), Some(&(k, _))) = (self.critical_kmh(), self.yaw.get(8)) {
            let orange = RGBColor(213, 94, 0);
            let ring = orange.stroke_width(page::pt(1.0));
            chart.draw_series(std::iter::once(Circle::new(
                (k / 1e6, v),
                page::pt(3.5),
                ring,
            )))?;
            let font = ("sans-serif", page::font(page::TICK_PT))
                .into_font()
                .color(&orange)
                .pos(Pos::new(HPos::Left, VPos::Bottom));
            chart.draw_series(std::iter::once(Text::new(
                format!("defaults: {v:.1} km/h"),
                (k / 1e6, v * 1.04),
                font,
            )))?;
        }
        Ok(())
    }

    fn bars_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let bars: Vec<&(String, f64, f64)> = self.elasticities.iter().take(BARS).collect();
        let top = bars.iter().map(|b| b.1.abs()).fold(0.0, f64::max).max(1e-3) * 1.25;
        let n = bars.len().max(1);
        let area = Self::captioned(area, "(b) elasticities (p / V_crit) dV_crit/dp, exact")?;
        let mut chart = ChartBuilder::on(&area)
            .margin(page::pt(3.0))
            .margin_top(page::pt(5.0))
            .margin_right(page::pt(7.0))
            .x_label_area_size(page::pt(30.0))
            .y_label_area_size(page::pt(4.0))
            .build_cartesian_2d(-top..top, 0.0..n as f64)?;
        chart
            .configure_mesh()
            .disable_y_mesh()
            .disable_y_axis()
            .x_labels(6)
            .x_label_formatter(&|x| axes::tick_label((x * 10.0).round() / 10.0 + 0.0))
            .x_desc(page::notation(
                "relative change of V_crit per relative change of p",
            ))
            .label_style(("sans-serif", page::font(page::TICK_PT)))
            .axis_desc_style(("sans-serif", page::font(page::LABEL_PT)))
            .axis_style(BLACK.stroke_width(page::pt(0.6)))
            .bold_line_style(RGBColor(222, 222, 222).stroke_width(page::pt(0.4)))
            .max_light_lines(0)
            .set_all_tick_mark_size(page::pt(2.5))
            .draw()?;
        for (i, b) in bars.iter().enumerate() {
            let y = n as f64 - i as f64;
            let colour = if b.1 >= 0.0 {
                RGBColor(0, 158, 115)
            } else {
                RGBColor(213, 94, 0)
            };
            chart.draw_series(std::iter::once(Rectangle::new(
                [(0.0, y - 0.8), (b.1, y - 0.2)],
                colour.filled(),
            )))?;
            // The name on the other side of the axis.
            let (x, h) = if b.1 >= 0.0 {
                (-0.02 * top, HPos::Right)
            } else {
                (0.02 * top, HPos::Left)
            };
            let font = ("sans-serif", page::font(page::TICK_PT))
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(h, VPos::Center));
            chart.draw_series(std::iter::once(Text::new(b.0.clone(), (x, y - 0.5), font)))?;
        }
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (0.0, n as f64)],
            BLACK.stroke_width(page::pt(0.6)),
        )))?;
        Ok(())
    }

    /// The report's section.
    pub fn report_section(&self) -> String {
        let mut t = String::from(
            "\n## Running stability of the vehicle in three planes (beyond the paper)\n\n",
        );
        match self.critical_kmh() {
            Some(v) => {
                let _ = writeln!(
                    t,
                    "`rigid3d` on its four wheelsets (linear Kalker creep, conicity 0.15 assumed): \
                     the least damping ratio falls to zero at **{v:.2} km/h** (bracketed over \
                     {}-{} km/h, Newton on the exact eigenvalue derivative, 1e-9). No published \
                     critical speed of this vehicle was at hand to compare with.\n",
                    SEARCH_KMH.0, SEARCH_KMH.1
                );
            }
            None => {
                let _ = writeln!(
                    t,
                    "`rigid3d`: no critical speed in {}-{} km/h.\n",
                    SEARCH_KMH.0, SEARCH_KMH.1
                );
            }
        }
        t.push_str("| parameter | elasticity (p/V) dV/dp | dV_crit/dp [km/h per SI unit] |\n|---|---|---|\n");
        for (p, e, d) in self.elasticities.iter().take(BARS) {
            let _ = writeln!(t, "| {p} | {e:.4} | {d:.4e} |");
        }
        t.push_str("\n| primary yaw stiffness [MN m/rad] | critical speed [km/h] |\n|---|---|\n");
        for (k, v) in &self.yaw {
            let _ = writeln!(
                t,
                "| {:.2} | {} |",
                k / 1e6,
                v.map_or("stable over the search".into(), |v| format!("{v:.1}"))
            );
        }
        t
    }
}
