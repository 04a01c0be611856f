//! A figure beyond the paper: the paper's analytic carbody (models/flexible.rv) against the
//! same beam's modes from finite elements, imported from a Universal File
//! (examples/fe_carbody/carbody.rv): the RMS at the three points over the bending frequency.
//!
//! At a bending frequency `f` the finite-element beam is the file's with EI scaled, so its
//! frequency is the file's times `f / 8` (the file's beam bends at 8 Hz analytically); its
//! modal damping is held at `cmc`, as the analytic model holds it (the file's damping ratio is
//! `cmc`'s at 8 Hz, so `cmc` is set to `cmc 8 / f`).

use std::fmt::Write as _;

use model_runtime::{kmh, AnalysisError, Model, OreB176, Prepared, RmsOptions};
use rayon::prelude::*;

use crate::figures::Figure;
use crate::plot::{key, Panel, Series, Style};

model_macro::vehicle!(FeCarbody = "examples/fe_carbody/carbody.rv");

/// Speed of the figure (km/h), as Figures 7 to 10.
pub const SPEED_KMH: f64 = 200.0;

/// The analytic beam's bending frequency the file's modes were computed at (Hz).
const FILE_BENDING_HZ: f64 = 8.0;

const POINTS: [&str; 3] = ["centre", "front", "rear"];

/// The RMS at the three points, analytic and imported, over the bending frequency.
pub struct FeComparison {
    /// Bending frequencies (Hz).
    pub fvb: Vec<f64>,
    /// `[fvb][point]`: the analytic beam's RMS (m/s^2).
    pub analytic: Vec<[f64; 3]>,
    /// `[fvb][point]`: the imported modes' RMS (m/s^2).
    pub imported: Vec<[f64; 3]>,
    /// The file's first bending frequency (Hz): the finite elements' discretisation error.
    pub file_hz: f64,
}

impl FeComparison {
    /// Computes both at fvb = 6, 6.5, .., 12 Hz.
    pub fn compute() -> Result<Self, AnalysisError> {
        let analytic = crate::models::find("flexible").expect("paper models are compiled in");
        let imported: &dyn Model = &FeCarbody;
        let default = |m: &dyn Model, name: &str| m.info().default_of(name).unwrap_or(f64::NAN);
        let file_hz = default(imported, "f_Tc");
        let cmc = default(imported, "cmc");
        let fvb: Vec<f64> = (0..=12).map(|k| 6.0 + 0.5 * f64::from(k)).collect();
        let rms = |m: &dyn Model, set: &[(&str, f64)]| -> Result<[f64; 3], AnalysisError> {
            let r = Prepared::new(m, set)?.rms(
                &OreB176::default(),
                kmh(SPEED_KMH),
                &RmsOptions::default(),
            )?;
            let at = |name: &str| {
                let i = m.info().outputs.iter().position(|o| o == name);
                i.map_or(f64::NAN, |i| r.rms[i])
            };
            Ok(POINTS.map(at))
        };
        let rows = fvb
            .par_iter()
            .map(|&f| {
                let a = rms(analytic, &[("fvb", f)])?;
                let ratio = f / FILE_BENDING_HZ;
                let b = rms(imported, &[("f_Tc", file_hz * ratio), ("cmc", cmc / ratio)])?;
                Ok((a, b))
            })
            .collect::<Result<Vec<_>, AnalysisError>>()?;
        Ok(FeComparison {
            fvb,
            analytic: rows.iter().map(|r| r.0).collect(),
            imported: rows.iter().map(|r| r.1).collect(),
            file_hz,
        })
    }

    /// The largest relative difference, over the frequencies and points.
    pub fn largest_gap(&self) -> f64 {
        self.analytic
            .iter()
            .zip(&self.imported)
            .flat_map(|(a, b)| (0..3).map(move |k| (b[k] / a[k] - 1.0).abs()))
            .fold(0.0, f64::max)
    }

    /// The figure: the RMS at the three points, analytic lines and imported markers, and the
    /// relative difference.
    pub fn figure(&self) -> Figure {
        let mut csv = "fvb_hz".to_string();
        for p in POINTS {
            let _ = write!(
                csv,
                ",{p}:analytic_m_s2,{p}:imported_m_s2,{p}:relative_difference"
            );
        }
        csv.push('\n');
        for (k, f) in self.fvb.iter().enumerate() {
            let _ = write!(csv, "{f}");
            for p in 0..3 {
                let (a, b) = (self.analytic[k][p], self.imported[k][p]);
                let _ = write!(csv, ",{a},{b},{}", b / a - 1.0);
            }
            csv.push('\n');
        }
        let curve = |label: String, color, style, y: &dyn Fn(usize) -> f64| Series {
            label,
            points: self
                .fvb
                .iter()
                .enumerate()
                .map(|(k, &f)| (f, y(k)))
                .collect(),
            color,
            style,
        };
        // The colours name the points, the styles the two models (black keys); panel (b)'s
        // curves take panel (a)'s colours.
        let mut rms = Vec::new();
        let mut gaps = Vec::new();
        for (p, name) in POINTS.iter().enumerate() {
            rms.push(curve(name.to_string(), p + 1, Style::Line, &|k| {
                self.analytic[k][p]
            }));
            rms.push(curve(String::new(), p + 1, Style::Markers, &|k| {
                self.imported[k][p]
            }));
            gaps.push(curve(String::new(), p + 1, Style::LineMarkers, &|k| {
                (self.imported[k][p] / self.analytic[k][p] - 1.0).abs()
            }));
        }
        rms.push(key("analytic beam", Style::Line));
        rms.push(key("FE modes (UFF)", Style::Markers));
        Figure {
            name: "fig18_fe_carbody",
            title: format!(
                "Figure 18 (beyond the paper): the analytic carbody beam against its modes from \
                 60 Hermite finite elements, imported from a Universal File, at {SPEED_KMH} km/h"
            ),
            panels: vec![
                Panel::new(
                    "(a) RMS vertical acceleration",
                    "bending frequency fvb [Hz]",
                    "RMS acceleration [m/s²]",
                    rms,
                ),
                Panel::new(
                    "(b) relative difference of the imported modes",
                    "bending frequency fvb [Hz]",
                    "|imported / analytic - 1| [-]",
                    gaps,
                )
                .log_y(),
            ],
            csv,
        }
    }

    /// The report's section.
    pub fn report_section(&self) -> String {
        let mut t = String::from("\n## Carbody modes from finite elements (beyond the paper)\n\n");
        let _ = writeln!(
            t,
            "The paper's carbody as a free-free uniform beam of 60 Hermite elements \
             (examples/fe_carbody), its modes written as a Universal File and read by a modal \
             body, against the analytic beam, at {SPEED_KMH} km/h on ORE B176 (high). The \
             file's first bending frequency is {:.9} Hz for the analytic 8 Hz (the \
             discretisation error, {:.1e}). At each fvb the imported beam's frequency is scaled \
             with EI and its modal damping held at cmc, as the analytic model's. Largest \
             relative difference of the RMS: {:.1e}.\n",
            self.file_hz,
            self.file_hz / FILE_BENDING_HZ - 1.0,
            self.largest_gap()
        );
        t.push_str(
            "| fvb [Hz] | centre analytic / imported [m/s²] | front | rear |\n|---|---|---|---|\n",
        );
        for (k, f) in self.fvb.iter().enumerate() {
            let (a, b) = (self.analytic[k], self.imported[k]);
            let _ = writeln!(
                t,
                "| {f} | {:.6} / {:.6} | {:.6} / {:.6} | {:.6} / {:.6} |",
                a[0], b[0], a[1], b[1], a[2], b[2]
            );
        }
        t
    }
}
