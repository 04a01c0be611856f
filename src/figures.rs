//! Figures 2 to 10 of the paper from a [`Study`]: their panels and the CSV behind each.

use std::fmt::Write as _;

use crate::plot::{key, share_y, Panel, Series, Style};
use crate::study::{Study, POINTS, VARIANTS};

/// One figure: file stem, title, panels and CSV.
pub struct Figure {
    /// File stem, e.g. `fig04_rms_vs_speed`.
    pub name: &'static str,
    /// Title above the panels.
    pub title: String,
    /// The panels, side by side.
    pub panels: Vec<Panel>,
    /// The data behind the figure.
    pub csv: String,
}

pub(crate) const POINT_TITLES: [&str; 3] = [
    "(a) carbody centre",
    "(b) above the front bogie",
    "(c) above the rear bogie",
];
const PSD_Y: &str = "PSD of acceleration [(m/s²)²/Hz]";
const RMS_Y: &str = "RMS acceleration [m/s²]";

/// A CSV with an x column and one column per named series.
pub(crate) fn csv(x_name: &str, x: &[f64], columns: &[(String, Vec<f64>)]) -> String {
    let mut t = String::from(x_name);
    for (name, _) in columns {
        let _ = write!(t, ",{name}");
    }
    t.push('\n');
    for (i, xv) in x.iter().enumerate() {
        let _ = write!(t, "{}", (xv * 1e9).round() / 1e9);
        for (_, c) in columns {
            let _ = write!(t, ",{:e}", c[i]);
        }
        t.push('\n');
    }
    t
}

fn zip(x: &[f64], y: impl IntoIterator<Item = f64>) -> Vec<(f64, f64)> {
    x.iter().copied().zip(y).collect()
}

fn slug(label: &str) -> String {
    label.replace("fvb = ", "fvb").replace(' ', "")
}

/// Panels of `[variant][x][point]` data, one per point, a curve per variant.
fn per_point_panels(
    x: &[f64],
    data: &[Vec<Vec<f64>>],
    x_label: &str,
    y_label: &str,
    variants: &[usize],
) -> (Vec<Panel>, Vec<(String, Vec<f64>)>) {
    let mut columns = Vec::new();
    let panels = (0..3)
        .map(|p| {
            let series = variants
                .iter()
                .map(|&v| {
                    let ys: Vec<f64> = data[v].iter().map(|r| r[p]).collect();
                    columns.push((
                        format!("{}:{}", slug(VARIANTS[v].label), POINTS[p]),
                        ys.clone(),
                    ));
                    Series {
                        label: VARIANTS[v].label.into(),
                        points: zip(x, ys),
                        color: v,
                        style: Style::Line,
                    }
                })
                .collect();
            Panel::new(POINT_TITLES[p], x_label, y_label, series)
        })
        .collect();
    (panels, columns)
}

/// All nine figures.
pub fn figures(s: &Study) -> Vec<Figure> {
    // The panels of one comparison (the centre against the bogies) on one scale.
    let shared = |mut f: Figure| {
        share_y(&mut f.panels);
        f
    };
    vec![
        shared(fig02(s)),
        shared(fig03(s)),
        shared(fig04(s)),
        fig05(s),
        shared(fig06(s)),
        shared(fig07(s)),
        fig08(s),
        shared(fig09(s)),
        shared(fig10(s)),
    ]
}

/// Figure 2: PSD at the three points for several speeds, flexible 8 Hz.
fn fig02(s: &Study) -> Figure {
    let mut columns = Vec::new();
    let panels = (0..3)
        .map(|p| {
            let series = s
                .fig2_speeds
                .iter()
                .enumerate()
                .map(|(k, v)| {
                    columns.push((format!("{v}kmh:{}", POINTS[p]), s.fig2[k][p].clone()));
                    Series {
                        label: format!("{v} km/h"),
                        points: zip(&s.freqs, s.fig2[k][p].iter().copied()),
                        color: k + 1,
                        style: Style::Line,
                    }
                })
                .collect();
            Panel::new(POINT_TITLES[p], "frequency [Hz]", PSD_Y, series).log_y()
        })
        .collect();
    Figure {
        name: "fig02_psd_vs_speed",
        title: "Figure 2: acceleration PSD of the flexible carbody (fvb = 8 Hz) at several speeds"
            .into(),
        panels,
        csv: csv("frequency_hz", &s.freqs, &columns),
    }
}

/// Figure 3: PSD at 180 km/h, rigid against the four flexibilities.
fn fig03(s: &Study) -> Figure {
    let all: Vec<usize> = (0..VARIANTS.len()).collect();
    let fig3: Vec<Vec<Vec<f64>>> = s
        .fig3
        .iter()
        .map(|v| {
            (0..s.freqs.len())
                .map(|i| v.iter().map(|p| p[i]).collect())
                .collect()
        })
        .collect();
    let (panels, columns) = per_point_panels(&s.freqs, &fig3, "frequency [Hz]", PSD_Y, &all);
    let panels = panels.into_iter().map(Panel::log_y).collect();
    Figure {
        name: "fig03_psd_flexibility",
        title:
            "Figure 3: acceleration PSD at 180 km/h, rigid carbody against four bending frequencies"
                .into(),
        panels,
        csv: csv("frequency_hz", &s.freqs, &columns),
    }
}

/// Figure 4: RMS vs speed.
fn fig04(s: &Study) -> Figure {
    let all: Vec<usize> = (0..VARIANTS.len()).collect();
    let (panels, columns) = per_point_panels(&s.speeds, &s.by_speed, "speed [km/h]", RMS_Y, &all);
    Figure {
        name: "fig04_rms_vs_speed",
        title: "Figure 4: RMS acceleration against speed, rigid carbody against four bending frequencies".into(),
        panels,
        csv: csv("speed_kmh", &s.speeds, &columns),
    }
}

/// Figure 5: increase at the centre.
fn fig05(s: &Study) -> Figure {
    let inc = s.increase();
    let mut columns = Vec::new();
    let series = (1..VARIANTS.len())
        .map(|v| {
            let ys: Vec<f64> = inc[v - 1].iter().map(|r| r[0]).collect();
            columns.push((slug(VARIANTS[v].label), ys.clone()));
            Series {
                label: VARIANTS[v].label.into(),
                points: zip(&s.speeds, ys),
                color: v,
                style: Style::Line,
            }
        })
        .collect();
    Figure {
        name: "fig05_increase_centre",
        title: "Figure 5: increase of the RMS acceleration at the carbody centre due to bending"
            .into(),
        panels: vec![Panel::new(
            "flexible against rigid carbody, centre",
            "speed [km/h]",
            "increase of RMS acceleration [%]",
            series,
        )],
        csv: csv("speed_kmh", &s.speeds, &columns),
    }
}

/// Figure 6: the three points, rigid and 6 Hz: the critical point.
fn fig06(s: &Study) -> Figure {
    let mut columns = Vec::new();
    let panels = [
        (0usize, "(a) rigid carbody"),
        (1, "(b) flexible carbody, fvb = 6 Hz"),
    ]
    .into_iter()
    .map(|(v, title)| {
        let (a, b) = s.front_band(v);
        let series = (0..3)
            .map(|p| {
                let ys: Vec<f64> = s.by_speed[v].iter().map(|r| r[p]).collect();
                columns.push((
                    format!("{}:{}", slug(VARIANTS[v].label), POINTS[p]),
                    ys.clone(),
                ));
                Series {
                    label: POINTS[p].into(),
                    points: zip(&s.speeds, ys),
                    color: p + 1,
                    style: Style::Line,
                }
            })
            .collect();
        let title = format!("{title}: front critical {a}–{b} km/h");
        Panel::new(title, "speed [km/h]", RMS_Y, series)
            .marks(vec![(a, format!("{a} km/h")), (b, format!("{b} km/h"))])
    })
    .collect();
    Figure {
        name: "fig06_critical_point",
        title: "Figure 6: RMS acceleration at the three points: the critical point".into(),
        panels,
        csv: csv("speed_kmh", &s.speeds, &columns),
    }
}

/// Figure 7: RMS vs zeta_c.
fn fig07(s: &Study) -> Figure {
    let all: Vec<usize> = (0..VARIANTS.len()).collect();
    let (panels, columns) = per_point_panels(
        &s.zeta_c,
        &s.by_zeta_c,
        "secondary damping ζc [-]",
        RMS_Y,
        &all,
    );
    Figure {
        name: "fig07_rms_vs_zeta_c",
        title:
            "Figure 7: RMS acceleration at 200 km/h against the secondary suspension damping ratio"
                .into(),
        panels,
        csv: csv("zeta_c", &s.zeta_c, &columns),
    }
}

/// Figure 8: optimal zeta_c against the bending frequency; rigid as dashed reference.
fn fig08(s: &Study) -> Figure {
    let fvbs: Vec<f64> = VARIANTS[1..].iter().filter_map(|v| v.fvb).collect();
    let published: [&[(f64, f64)]; 3] =
        [&[(6.0, 0.10), (12.0, 0.18)], &[(6.0, 0.30)], &[(6.0, 0.40)]];
    let mut series = Vec::new();
    let mut columns = Vec::new();
    for p in 0..3 {
        let ys: Vec<f64> = (1..VARIANTS.len()).map(|v| s.optima[v][p]).collect();
        columns.push((format!("flexible:{}", POINTS[p]), ys.clone()));
        columns.push((
            format!("rigid:{}", POINTS[p]),
            vec![s.optima[0][p]; fvbs.len()],
        ));
        series.push(Series {
            label: POINTS[p].into(),
            points: zip(&fvbs, ys),
            color: p + 1,
            style: Style::LineMarkers,
        });
        series.push(Series {
            label: String::new(),
            points: vec![(6.0, s.optima[0][p]), (12.0, s.optima[0][p])],
            color: p + 1,
            style: Style::Dashed,
        });
        // The paper's readings where it publishes them (its rigid values have no bending
        // frequency to stand at: the report compares them).
        series.push(Series {
            label: String::new(),
            points: published[p].to_vec(),
            color: p + 1,
            style: Style::Markers,
        });
    }
    series.push(key("flexible carbody", Style::Line));
    series.push(key("rigid carbody", Style::Dashed));
    series.push(key("the paper's reading", Style::Markers));
    Figure {
        name: "fig08_optimal_zeta_c",
        title: "Figure 8: secondary damping ratio minimising the RMS acceleration at 200 km/h"
            .into(),
        panels: vec![Panel::new(
            "minimising ζc against the bending frequency",
            "bending frequency fvb [Hz]",
            "optimal ζc [-]",
            series,
        )],
        csv: csv("fvb_hz", &fvbs, &columns),
    }
}

/// Figure 9: RMS vs zeta_b.
fn fig09(s: &Study) -> Figure {
    let all: Vec<usize> = (0..VARIANTS.len()).collect();
    let (panels, columns) = per_point_panels(
        &s.zeta_b,
        &s.by_zeta_b,
        "primary damping ζb [-]",
        RMS_Y,
        &all,
    );
    Figure {
        name: "fig09_rms_vs_zeta_b",
        title:
            "Figure 9: RMS acceleration at 200 km/h against the primary suspension damping ratio"
                .into(),
        panels,
        csv: csv("zeta_b", &s.zeta_b, &columns),
    }
}

/// Figure 10: rate of decrease with zeta_b, relative to zeta_b = 0.1.
fn fig10(s: &Study) -> Figure {
    let all: Vec<usize> = (0..VARIANTS.len()).collect();
    let rate: Vec<Vec<Vec<f64>>> = s
        .by_zeta_b
        .iter()
        .map(|r| {
            r.iter()
                .map(|row| {
                    row.iter()
                        .zip(&r[0])
                        .map(|(a, b)| 100.0 * (1.0 - a / b))
                        .collect()
                })
                .collect()
        })
        .collect();
    let (panels, columns) = per_point_panels(
        &s.zeta_b,
        &rate,
        "primary damping ζb [-]",
        "decrease from ζb = 0.1 [%]",
        &all,
    );
    Figure {
        name: "fig10_decrease_vs_zeta_b",
        title: "Figure 10: decrease of the RMS acceleration with the primary damping ratio (from ζb = 0.1)".into(),
        panels,
        csv: csv("zeta_b", &s.zeta_b, &columns),
    }
}
