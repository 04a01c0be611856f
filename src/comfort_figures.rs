//! The comfort figures added to the reproduction: the EN 12299 comfort index against speed for
//! the paper's five vehicles, and the weighted RMS along the carbody with its worst point.

use std::fmt::Write as _;

use model_runtime::comfort::{comfort, profile, ComfortIndices, ComfortProfile};
use model_runtime::{kmh, AnalysisError, OreB176, Prepared, Weighting};
use rayon::prelude::*;

use crate::comfort3d_figures::{class_bands, comfort_top};
use crate::figures::Figure;
use crate::plot::{Panel, Series, Style};
use crate::study::{POINTS, VARIANTS};

/// Speeds of the comfort-against-speed figure (km/h).
pub fn speeds() -> Vec<f64> {
    (0..=18).map(|i| 40.0 + 10.0 * f64::from(i)).collect()
}

/// Speed of the profile figure (km/h).
pub const PROFILE_SPEED_KMH: f64 = 200.0;
/// Points of the profile along the carbody.
pub const PROFILE_POINTS: usize = 67;

/// The comfort computations: `by_speed[variant][speed][point]` and a profile per variant.
pub struct ComfortStudy {
    /// Speeds (km/h).
    pub speeds: Vec<f64>,
    /// Indices at the three points for each variant and speed.
    pub by_speed: Vec<Vec<Vec<ComfortIndices>>>,
    /// Weighted RMS along the carbody at [`PROFILE_SPEED_KMH`], per variant.
    pub profiles: Vec<ComfortProfile>,
}

impl ComfortStudy {
    /// Computes both figures' data (EN 12299 Wb, ORE B176 high), in parallel over the cases.
    pub fn compute() -> Result<Self, AnalysisError> {
        let track = OreB176::default();
        let w = Weighting::WbEn12299;
        let speeds = speeds();
        let by_speed = VARIANTS
            .par_iter()
            .map(|variant| {
                let p = Prepared::new(variant.model(), &variant.set())?;
                speeds
                    .par_iter()
                    .map(|v| comfort(&p, &track, kmh(*v), w))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        let profiles = VARIANTS
            .par_iter()
            .map(|variant| {
                let p = Prepared::new(variant.model(), &variant.set())?;
                profile(&p, None, PROFILE_POINTS, &track, kmh(PROFILE_SPEED_KMH), w)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(ComfortStudy {
            speeds,
            by_speed,
            profiles,
        })
    }

    /// The two figures.
    pub fn figures(&self) -> Vec<Figure> {
        vec![self.index_vs_speed(), self.along_carbody()]
    }

    fn index_vs_speed(&self) -> Figure {
        const TITLES: [&str; 3] = [
            "(a) carbody centre",
            "(b) above the front bogie",
            "(c) above the rear bogie",
        ];
        let mut csv = "speed_kmh".to_string();
        for v in VARIANTS {
            for p in POINTS {
                let _ = write!(
                    csv,
                    ",{}:{p}",
                    v.label.replace("fvb = ", "fvb").replace(' ', "")
                );
            }
        }
        csv.push('\n');
        for (k, s) in self.speeds.iter().enumerate() {
            let _ = write!(csv, "{s}");
            for v in &self.by_speed {
                for c in &v[k] {
                    let _ = write!(csv, ",{:e}", c.n_mv);
                }
            }
            csv.push('\n');
        }
        let largest = self.by_speed.iter().flatten().flatten();
        let top = comfort_top(largest.fold(0.0, |a, c| c.n_mv.max(a)));
        let panels = (0..3)
            .map(|p| {
                let series = self
                    .by_speed
                    .iter()
                    .enumerate()
                    .map(|(v, rows)| Series {
                        label: VARIANTS[v].label.into(),
                        points: self
                            .speeds
                            .iter()
                            .zip(rows)
                            .map(|(s, r)| (*s, r[p].n_mv))
                            .collect(),
                        color: v,
                        style: Style::LineMarkers,
                    })
                    .collect();
                Panel::new(
                    TITLES[p],
                    "speed [km/h]",
                    "comfort index N_MV,z [-]",
                    series,
                )
                .bands(class_bands())
                .y_range(0.0, top)
            })
            .collect();
        Figure {
            name: "fig11_comfort_vs_speed",
            title: "Figure 11 (beyond the paper): comfort index N_MV,z = 6 a_P95 (EN 12299, Wb) \
                    against speed, rigid carbody and four bending frequencies, classes shaded"
                .into(),
            panels,
            csv,
        }
    }

    fn along_carbody(&self) -> Figure {
        let xs = &self.profiles[0].positions_m;
        let mut csv = "position_m".to_string();
        for v in VARIANTS {
            let _ = write!(
                csv,
                ",{}",
                v.label.replace("fvb = ", "fvb").replace(' ', "")
            );
        }
        csv.push('\n');
        for (i, x) in xs.iter().enumerate() {
            let _ = write!(csv, "{}", (x * 1e9).round() / 1e9);
            for pr in &self.profiles {
                let _ = write!(csv, ",{:e}", pr.indices[i].weighted_rms);
            }
            csv.push('\n');
        }
        let series = self
            .profiles
            .iter()
            .enumerate()
            .map(|(v, pr)| Series {
                label: VARIANTS[v].label.into(),
                points: pr
                    .positions_m
                    .iter()
                    .zip(&pr.indices)
                    .map(|(x, c)| (*x, c.weighted_rms))
                    .collect(),
                color: v,
                style: Style::Line,
            })
            .collect();
        let ac = VARIANTS[0]
            .model()
            .info()
            .default_of("ac")
            .unwrap_or(f64::NAN);
        let panel = Panel::new(
            format!("at {PROFILE_SPEED_KMH} km/h; the front is to the right"),
            "position along the carbody from its centre [m]",
            "Wb-weighted RMS acceleration [m/s²]",
            series,
        )
        .marks(vec![(-ac, "rear bogie".into()), (ac, "front bogie".into())]);
        Figure {
            name: "fig12_comfort_along_carbody",
            title: "Figure 12 (beyond the paper): Wb-weighted RMS acceleration along the carbody \
                 (EN 12299), with the bogie pivots"
                .into(),
            panels: vec![panel],
            csv,
        }
    }

    /// A section of `report.md`: the worst point of each variant.
    pub fn report_section(&self) -> String {
        let mut t = String::from("\n## Comfort (beyond the paper)\n\n");
        let _ = writeln!(
            t,
            "EN 12299 Wb weighting, N_MV,z = 6 a_P95 with a_P95 from the weighted RMS and its \
             statistical bandwidth (stationary Gaussian, 5-s RMS values; see \
             `model-runtime/src/comfort.rs`). Worst point along the carbody at \
             {PROFILE_SPEED_KMH} km/h:\n"
        );
        let _ = writeln!(
            t,
            "| vehicle | worst position [m] | weighted RMS [m/s²] | N_MV,z | Wz | centre N_MV,z |\n|---|---|---|---|---|---|"
        );
        let k200 = self.speeds.iter().position(|s| *s == PROFILE_SPEED_KMH);
        for (v, pr) in self.profiles.iter().enumerate() {
            let (x, c) = pr.worst;
            let centre = k200.map_or(f64::NAN, |k| self.by_speed[v][k][0].n_mv);
            let _ = writeln!(
                t,
                "| {} | {x:+.2} | {:.4} | {:.3} | {:.3} | {centre:.3} |",
                VARIANTS[v].label, c.weighted_rms, c.n_mv, c.wz
            );
        }
        t
    }
}
