//! The three-plane figures added to the reproduction, for the paper's vehicle in three planes
//! (`rigid3d`, `flexible3d`) on the three channels of ORE B176 (high): EN 12299's mean comfort
//! N_MV in three directions against speed at the floor points, and the lateral acceleration's
//! PSD at those points.

use std::fmt::Write as _;

use model_runtime::comfort::{comfort, Percentile};
use model_runtime::mean_comfort::{mean_comfort_reusing, ComfortClass, MeanComfort};
use model_runtime::track::OreDisturbance;
use model_runtime::{kmh, AnalysisError, Model, Prepared, Quantity, TrackChannels, Weighting};
use rayon::prelude::*;

use crate::comfort_figures::speeds;
use crate::figures::{csv, Figure, POINT_TITLES};
use crate::plot::{key, share_y, Panel, Series, Style};
use crate::study::POINTS;

/// The vehicles, with their colours in the figures (those of rigid and fvb = 8 Hz elsewhere).
pub const MODELS: [(&str, usize); 2] = [("rigid3d", 0), ("flexible3d", 2)];
/// The lateral outputs at [`POINTS`], in that order.
pub const LATERAL: [&str; 3] = ["centre_lat", "front_lat", "rear_lat"];
/// Speed of the PSD figure and of the report's table (km/h).
pub const PSD_SPEED_KMH: f64 = 200.0;

/// The compiled model called `name`.
fn model(name: &str) -> &'static dyn Model {
    crate::models::find(name).expect("the three-plane models are compiled in")
}

/// The legend label of a model: its name, with the vertical bending frequency of a flexible one.
fn label(name: &str) -> String {
    match model(name).info().default_of("fvb") {
        Some(f) => format!("{name}, vertical fvb = {f} Hz"),
        None => name.to_string(),
    }
}

/// The top of Figure 16's y axis: a multiple of 0.5 leaving at least its upper 3/8 to the legend.
/// EN 12299's classes as a panel's bands.
pub(crate) fn class_bands() -> Vec<(f64, f64, String)> {
    ComfortClass::SCALE
        .iter()
        .enumerate()
        .map(|(k, (class, low))| {
            let high = ComfortClass::SCALE
                .get(k + 1)
                .map_or(f64::INFINITY, |c| c.1);
            (*low, high, class.name().to_string())
        })
        .collect()
}

pub(crate) fn comfort_top(largest: f64) -> f64 {
    (3.2 * largest).ceil() / 2.0
}

/// The frequencies of the PSD figure: 0.1 to 20 Hz every 0.01 Hz (the carbody's lateral mode
/// near 0.46 Hz, 8.7 % damped, is 0.08 Hz wide at half power).
pub fn psd_freqs() -> Vec<f64> {
    (10..=2000).map(|i| 0.01 * f64::from(i)).collect()
}

/// `N_MV,z = 6 a_zP95`: the vertical direction's part of a point's mean comfort.
pub fn n_mv_z(m: &MeanComfort) -> f64 {
    6.0 * m.a_p95[2]
}

/// The computations: mean comfort `by_speed[model][speed][point]` and the lateral PSD.
pub struct Comfort3dStudy {
    /// Speeds (km/h).
    pub speeds: Vec<f64>,
    /// Mean comfort at [`POINTS`] for each of [`MODELS`] and speed.
    pub by_speed: Vec<Vec<Vec<MeanComfort>>>,
    /// Frequencies of the PSD (Hz).
    pub freqs: Vec<f64>,
    /// One-sided PSD of the lateral acceleration ((m/s²)²/Hz) at [`PSD_SPEED_KMH`],
    /// `psd[model][point][frequency]`.
    pub psd: Vec<Vec<Vec<f64>>>,
}

/// Mean comfort at [`POINTS`] (in that order) of `name` at `speed` km/h. The Wd indices of x
/// and y come from one analysis of every output: a quarter faster than one per direction, and
/// the same to rounding.
fn floor_comfort(
    name: &str,
    speed: f64,
    track: &TrackChannels,
) -> Result<Vec<MeanComfort>, AnalysisError> {
    let v = kmh(speed);
    let p = Prepared::at_speed(model(name), &[], v)?;
    let wd = comfort(&p, track, v, Weighting::Wd)?;
    let known = Some((Weighting::Wd, wd.as_slice()));
    let vertical = Weighting::WbEn12299;
    let all = mean_comfort_reusing(&p, track, v, vertical, Percentile::Bandwidth, known)?;
    POINTS
        .iter()
        .map(|&n| {
            let found = all.iter().find(|m| m.point.name == n).cloned();
            found.ok_or_else(|| AnalysisError::UnknownOutput {
                name: n.into(),
                valid: all.iter().map(|m| m.point.name.clone()).collect(),
            })
        })
        .collect()
}

/// The lateral acceleration's PSD at [`LATERAL`] of `name` at [`PSD_SPEED_KMH`].
fn lateral_psd(
    name: &str,
    freqs: &[f64],
    track: &TrackChannels,
) -> Result<Vec<Vec<f64>>, AnalysisError> {
    let v = kmh(PSD_SPEED_KMH);
    let p = Prepared::at_speed(model(name), &[], v)?;
    let which = LATERAL
        .iter()
        .map(|n| p.info().output_index(n))
        .collect::<Result<Vec<_>, _>>()?;
    p.select_outputs(&which)?
        .psd(track, v, freqs, Quantity::Acceleration)
}

impl Comfort3dStudy {
    /// Computes both figures' data, in parallel over the models and speeds.
    pub fn compute() -> Result<Self, AnalysisError> {
        let track = TrackChannels::ore_b176(OreDisturbance::High);
        let speeds = speeds();
        let freqs = psd_freqs();
        let by_speed = MODELS
            .par_iter()
            .map(|(name, _)| {
                speeds
                    .par_iter()
                    .map(|s| floor_comfort(name, *s, &track))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        let psd = MODELS
            .par_iter()
            .map(|(name, _)| lateral_psd(name, &freqs, &track))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Comfort3dStudy {
            speeds,
            by_speed,
            freqs,
            psd,
        })
    }

    /// The two figures.
    pub fn figures(&self) -> Vec<Figure> {
        vec![self.mean_comfort_vs_speed(), self.lateral_psd_floor()]
    }

    /// One of [`MODELS`]' series at point `p`: `f` of its mean comfort against speed.
    fn comfort_series(
        &self,
        m: usize,
        p: usize,
        style: Style,
        f: fn(&MeanComfort) -> f64,
    ) -> Series {
        let (name, color) = MODELS[m];
        Series {
            label: if style == Style::Dashed {
                String::new()
            } else {
                label(name)
            },
            points: self
                .speeds
                .iter()
                .zip(&self.by_speed[m])
                .map(|(s, r)| (*s, f(&r[p])))
                .collect(),
            color,
            style,
        }
    }

    /// The CSV of Figure 16: N_MV, N_MV,z and the three a_P95 per model and point.
    fn comfort_csv(&self) -> String {
        let mut columns = Vec::new();
        for (m, (name, _)) in MODELS.iter().enumerate() {
            for (p, point) in POINTS.iter().enumerate() {
                let column = |f: &dyn Fn(&MeanComfort) -> f64| -> Vec<f64> {
                    self.by_speed[m].iter().map(|r| f(&r[p])).collect()
                };
                columns.push((format!("{name}:{point}:n_mv"), column(&|c| c.n_mv)));
                columns.push((format!("{name}:{point}:n_mv_z"), column(&n_mv_z)));
                for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                    let a = column(&|c| c.a_p95[k]);
                    columns.push((format!("{name}:{point}:a_{axis}p95"), a));
                }
            }
        }
        csv("speed_kmh", &self.speeds, &columns)
    }

    fn mean_comfort_vs_speed(&self) -> Figure {
        let bands = class_bands();
        let largest = self.by_speed.iter().flatten().flatten();
        let top = comfort_top(largest.fold(0.0, |a, c| c.n_mv.max(a)));
        let panels = (0..3)
            .map(|p| {
                let mut series = Vec::new();
                for m in 0..MODELS.len() {
                    series.push(self.comfort_series(m, p, Style::LineMarkers, |c| c.n_mv));
                    series.push(self.comfort_series(m, p, Style::Dashed, n_mv_z));
                }
                series.push(key("N_MV (x, y, z)", Style::LineMarkers));
                series.push(key("N_MV,z = 6 a_zP95", Style::Dashed));
                Panel::new(
                    POINT_TITLES[p],
                    "speed [km/h]",
                    "mean comfort N_MV [-]",
                    series,
                )
                .bands(bands.clone())
                .y_range(0.0, top)
            })
            .collect();
        Figure {
            name: "fig16_mean_comfort_vs_speed",
            title: "Figure 16 (beyond the paper): EN 12299 mean comfort N_MV in three directions \
                    against speed, percentiles by the statistical bandwidth"
                .into(),
            panels,
            csv: self.comfort_csv(),
        }
    }

    fn lateral_psd_floor(&self) -> Figure {
        let mut columns = Vec::new();
        let mut panels: Vec<Panel> = (0..3)
            .map(|p| {
                let series = MODELS
                    .iter()
                    .enumerate()
                    .map(|(m, (name, color))| {
                        let ys = self.psd[m][p].clone();
                        columns.push((format!("{name}:{}", LATERAL[p]), ys.clone()));
                        Series {
                            label: label(name),
                            points: self.freqs.iter().copied().zip(ys).collect(),
                            color: *color,
                            style: if m == 0 { Style::Line } else { Style::Dashed },
                        }
                    })
                    .collect();
                let y = "PSD of lateral acceleration [(m/s²)²/Hz]";
                Panel::new(POINT_TITLES[p], "frequency [Hz]", y, series).log_y()
            })
            .collect();
        share_y(&mut panels);
        Figure {
            name: "fig17_lateral_psd_floor",
            title: format!(
                "Figure 17 (beyond the paper): lateral acceleration PSD of the floor at \
                 {PSD_SPEED_KMH} km/h, ORE B176 high in three channels"
            ),
            panels,
            csv: csv("frequency_hz", &self.freqs, &columns),
        }
    }

    /// The frequency (Hz) and value of the largest lateral PSD of model `m` at point `p`.
    pub fn psd_peak(&self, m: usize, p: usize) -> (f64, f64) {
        self.freqs
            .iter()
            .zip(&self.psd[m][p])
            .map(|(f, g)| (*f, *g))
            .fold(
                (f64::NAN, f64::NEG_INFINITY),
                |a, b| if b.1 > a.1 { b } else { a },
            )
    }

    /// The largest relative difference between the two models' lateral PSDs.
    pub fn psd_difference(&self) -> f64 {
        let pairs = self.psd[0]
            .iter()
            .flatten()
            .zip(self.psd[1].iter().flatten());
        pairs.fold(0.0, |d, (a, b)| d.max((a - b).abs() / a.abs().max(b.abs())))
    }

    /// A line of the report on model `m`: N_MV's range over speed; at speed index `k`, the
    /// worst point and how much the horizontal directions add to N_MV,z at each point.
    fn summary(&self, m: usize, k: Option<usize>) -> String {
        let all = self.by_speed[m].iter().flatten();
        let (lo, hi) = all.fold((f64::INFINITY, 0.0f64), |(a, b), c| {
            (a.min(c.n_mv), b.max(c.n_mv))
        });
        let (first, last) = (self.speeds[0], self.speeds[self.speeds.len() - 1]);
        let mut line = format!(
            "- {}: N_MV from {lo:.2} to {hi:.2} over {first}-{last} km/h at the three points \
             ({} to {})",
            MODELS[m].0,
            ComfortClass::of(lo).name(),
            ComfortClass::of(hi).name()
        );
        if let Some(k) = k {
            let row = &self.by_speed[m][k];
            let worst = row.iter().max_by(|a, b| a.n_mv.total_cmp(&b.n_mv));
            let gains: Vec<String> = row
                .iter()
                .map(|c| {
                    format!(
                        "{:.0} % ({})",
                        100.0 * (c.n_mv / n_mv_z(c) - 1.0),
                        c.point.name
                    )
                })
                .collect();
            if let Some(w) = worst {
                let _ = write!(
                    line,
                    "; at {PSD_SPEED_KMH} km/h the worst point is the {} (N_MV = {:.3}), and \
                     the horizontal directions raise N_MV above N_MV,z by {}",
                    w.point.name,
                    w.n_mv,
                    gains.join(", ")
                );
            }
        }
        line + "."
    }

    /// A section of `report.md`: N_MV at 200 km/h, its range over speed, the PSD's peaks.
    pub fn report_section(&self) -> String {
        let mut t = String::from("\n## Mean comfort in three planes (beyond the paper)\n\n");
        let _ = writeln!(
            t,
            "Figures 16 and 17: `rigid3d` and `flexible3d` on ORE B176 (high) in its three \
             channels. EN 12299's standard method, N_MV = 6 sqrt(a_xP95² + a_yP95² + a_zP95²), \
             Wd on x and y, Wb on z, the percentiles of 5-s RMS values by the statistical \
             bandwidth (`model-runtime/src/studies/mean_comfort.rs`). At {PSD_SPEED_KMH} km/h \
             (a_P95 in m/s²; N_MV,z = 6 a_zP95 is the vertical direction alone):\n"
        );
        let _ = writeln!(
            t,
            "| vehicle | point | a_xP95 | a_yP95 | a_zP95 | N_MV | N_MV,z | class | lateral PSD peak |\n\
             |---|---|---|---|---|---|---|---|---|"
        );
        let k = self.speeds.iter().position(|s| *s == PSD_SPEED_KMH);
        for (m, (name, _)) in MODELS.iter().enumerate() {
            for (p, point) in POINTS.iter().enumerate() {
                let (f, g) = self.psd_peak(m, p);
                let Some(c) = k.map(|k| &self.by_speed[m][k][p]) else {
                    continue;
                };
                let [ax, ay, az] = c.a_p95;
                let _ = writeln!(
                    t,
                    "| {name} | {point} | {ax:.4} | {ay:.4} | {az:.4} | {:.3} | {:.3} | {} | \
                     {g:.2e} (m/s²)²/Hz at {f:.2} Hz |",
                    c.n_mv,
                    n_mv_z(c),
                    c.class.name()
                );
            }
        }
        t.push('\n');
        for m in 0..MODELS.len() {
            let _ = writeln!(t, "{}", self.summary(m, k));
        }
        let same = match self.psd_difference() {
            0.0 => "equals that of `rigid3d` to the last digit".to_string(),
            d => format!("differs from that of `rigid3d` by {d:.1e} at most (relative)"),
        };
        let _ = writeln!(
            t,
            "\nThe lateral PSD of `flexible3d` {same}: its carbody bends vertically only."
        );
        t
    }
}
