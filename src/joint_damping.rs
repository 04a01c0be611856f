//! A figure beyond the paper: the secondary and primary damping ratios chosen together against
//! chosen one at a time, for the flexible carbody at 200 km/h over its bending frequency,
//! minimising the RMS at the centre and at the worst of the three points (the largest). The
//! one-at-a-time design is what a study of one parameter per figure gives: `zeta_c` best with
//! `zeta_b` at its default, `zeta_b` best with `zeta_c` at its default, the two together.

use std::fmt::Write as _;

use model_runtime::optimize::design::{Aggregate, Design, Target};
use model_runtime::{kmh, AnalysisError, Model, OreB176, RmsOptions};
use rayon::prelude::*;

use crate::figures::Figure;
use crate::plot::{Panel, Series, Style};

/// Speed of the figure (km/h), as Figures 7 to 10.
pub const SPEED_KMH: f64 = 200.0;

/// The bounds: Figure 7's range of `zeta_c`, Figure 9's of `zeta_b`.
pub const BOUNDS: [(&str, f64, f64); 2] = [("zeta_c", 0.05, 0.6), ("zeta_b", 0.1, 0.5)];

/// The two objectives: the centre, and the largest over the three points.
const TARGETS: [&str; 2] = ["centre", "worst point"];

/// One design: `(zeta_c, zeta_b)` and its objective (m/s^2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Choice {
    /// Secondary damping ratio.
    pub zeta_c: f64,
    /// Primary damping ratio.
    pub zeta_b: f64,
    /// The objective there.
    pub rms: f64,
}

/// Both designs for one bending frequency and one objective.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compared {
    /// One parameter at a time.
    pub one_at_a_time: Choice,
    /// Both together.
    pub joint: Choice,
    /// The objective at the defaults (zeta_c = 0.12, zeta_b = 0.22), for scale.
    pub default_rms: f64,
    /// Whether the joint optimisation met its first-order tolerance.
    pub converged: bool,
}

impl Compared {
    /// The RMS gained by choosing together (%, of the one-at-a-time design's).
    pub fn gain_percent(&self) -> f64 {
        100.0 * (1.0 - self.joint.rms / self.one_at_a_time.rms)
    }
}

/// `[fvb][target]` over the bending frequencies.
pub struct JointDamping {
    /// Bending frequencies (Hz).
    pub fvb: Vec<f64>,
    /// `[fvb][0: centre, 1: worst point]`.
    pub compared: Vec<[Compared; 2]>,
    /// Objective evaluations made (each an RMS, with its gradient in the local searches).
    pub evaluations: usize,
}

fn design<'a>(
    model: &'a dyn Model,
    track: &'a OreB176,
    fvb: f64,
    target: &Target,
    free: &[usize],
) -> Design<'a> {
    Design {
        model,
        base: vec![("fvb".into(), fvb)],
        params: free
            .iter()
            .map(|&k| (BOUNDS[k].0.to_string(), BOUNDS[k].1, BOUNDS[k].2))
            .collect(),
        target: target.clone(),
        speeds: vec![kmh(SPEED_KMH)],
        aggregate: Aggregate::Max,
        track,
        opts: RmsOptions::default(),
        margin: None,
    }
}

fn compare(
    model: &dyn Model,
    fvb: f64,
    target: &Target,
) -> Result<(Compared, usize), AnalysisError> {
    let track = OreB176::default();
    let zc = design(model, &track, fvb, target, &[0]).optimise(&|_| {})?;
    let zb = design(model, &track, fvb, target, &[1]).optimise(&|_| {})?;
    let both = design(model, &track, fvb, target, &[0, 1]);
    let joint = both.optimise(&|_| {})?;
    let (c, b) = (zc.optimum[0].1, zb.optimum[0].1);
    let one = Choice {
        zeta_c: c,
        zeta_b: b,
        rms: both.objective(&[c, b])?,
    };
    let joint_choice = Choice {
        zeta_c: joint.optimum[0].1,
        zeta_b: joint.optimum[1].1,
        rms: joint.objective,
    };
    let default = |name: &str| model.info().default_of(name).unwrap_or(f64::NAN);
    let default_rms = both.objective(&[default("zeta_c"), default("zeta_b")])?;
    let evaluations = zc.evaluations + zb.evaluations + joint.evaluations + 2;
    Ok((
        Compared {
            one_at_a_time: one,
            joint: joint_choice,
            default_rms,
            converged: joint.converged,
        },
        evaluations,
    ))
}

impl JointDamping {
    /// Computes the comparison for fvb = 6, 7, .., 12 Hz, in parallel over the frequencies.
    pub fn compute() -> Result<Self, AnalysisError> {
        let model = crate::models::find("flexible").expect("paper models are compiled in");
        let fvb: Vec<f64> = (6..=12).map(f64::from).collect();
        let targets = [Target::Output("centre".into()), Target::Max];
        let rows = fvb
            .par_iter()
            .map(|&f| {
                let (a, na) = compare(model, f, &targets[0])?;
                let (b, nb) = compare(model, f, &targets[1])?;
                Ok(([a, b], na + nb))
            })
            .collect::<Result<Vec<_>, AnalysisError>>()?;
        Ok(JointDamping {
            fvb,
            evaluations: rows.iter().map(|(_, n)| n).sum(),
            compared: rows.into_iter().map(|(c, _)| c).collect(),
        })
    }

    /// The figure: the two designs' damping ratios for each objective, and the RMS gained.
    pub fn figure(&self) -> Figure {
        let mut csv = "fvb_hz".to_string();
        for t in ["centre", "worst"] {
            for d in ["one_at_a_time", "joint"] {
                let _ = write!(csv, ",{t}:{d}:zeta_c,{t}:{d}:zeta_b,{t}:{d}:rms_m_s2");
            }
            let _ = write!(csv, ",{t}:default_rms_m_s2,{t}:gain_percent");
        }
        csv.push('\n');
        for (f, row) in self.fvb.iter().zip(&self.compared) {
            let _ = write!(csv, "{f}");
            for c in row {
                for d in [c.one_at_a_time, c.joint] {
                    let _ = write!(csv, ",{},{},{}", d.zeta_c, d.zeta_b, d.rms);
                }
                let _ = write!(csv, ",{},{}", c.default_rms, c.gain_percent());
            }
            csv.push('\n');
        }
        let line = |label: &str, color, style, y: &dyn Fn(&[Compared; 2]) -> f64| Series {
            label: label.to_string(),
            points: self
                .fvb
                .iter()
                .copied()
                .zip(self.compared.iter().map(y))
                .collect(),
            color,
            style,
        };
        let mut panels: Vec<Panel> = (0..2)
            .map(|t| {
                let series = vec![
                    line("zeta_c joint", 1, Style::LineMarkers, &|r| {
                        r[t].joint.zeta_c
                    }),
                    line("zeta_c one at a time", 1, Style::Dashed, &|r| {
                        r[t].one_at_a_time.zeta_c
                    }),
                    line("zeta_b joint", 2, Style::LineMarkers, &|r| {
                        r[t].joint.zeta_b
                    }),
                    line("zeta_b one at a time", 2, Style::Dashed, &|r| {
                        r[t].one_at_a_time.zeta_b
                    }),
                ];
                Panel::new(
                    format!(
                        "({}) minimising the RMS at the {}",
                        ["a", "b"][t],
                        TARGETS[t]
                    ),
                    "bending frequency fvb [Hz]",
                    "damping ratio [-]",
                    series,
                )
            })
            .collect();
        panels.push(Panel::new(
            "(c) RMS gained by the joint choice",
            "bending frequency fvb [Hz]",
            "RMS gained [%]",
            vec![
                line("centre", 3, Style::LineMarkers, &|r| r[0].gain_percent()),
                line("worst point", 4, Style::LineMarkers, &|r| {
                    r[1].gain_percent()
                }),
            ],
        ));
        Figure {
            name: "fig13_joint_damping",
            title: format!(
                "Figure 13 (beyond the paper): damping ratios chosen together vs one at a time, \
                 flexible carbody at {SPEED_KMH} km/h"
            ),
            panels,
            csv,
        }
    }

    /// The report's section: a table per objective.
    pub fn report_section(&self) -> String {
        let mut t = String::from("\n## Damping chosen together (beyond the paper)\n\n");
        let _ = writeln!(
            t,
            "Flexible carbody at {SPEED_KMH} km/h on ORE B176 (high), zeta_c in [{}, {}], zeta_b \
             in [{}, {}]. One at a time: each ratio minimised with the other at its default \
             (zeta_c = 0.12, zeta_b = 0.22), the two optima together; jointly: both minimised \
             together by `optimize` (exact gradients; the worst point through a smoothed \
             maximum). {} objective evaluations.\n",
            BOUNDS[0].1, BOUNDS[0].2, BOUNDS[1].1, BOUNDS[1].2, self.evaluations
        );
        for (k, target) in TARGETS.iter().enumerate() {
            let _ = writeln!(
                t,
                "RMS at the {target}:\n\n| fvb [Hz] | defaults RMS [m/s²] | one at a time (zeta_c, \
                 zeta_b) | RMS [m/s²] | jointly (zeta_c, zeta_b) | RMS [m/s²] | gained |\n\
                 |---|---|---|---|---|---|---|"
            );
            for (f, row) in self.fvb.iter().zip(&self.compared) {
                let c = row[k];
                let (o, j) = (c.one_at_a_time, c.joint);
                let _ = writeln!(
                    t,
                    "| {f} | {:.5} | ({:.4}, {:.4}) | {:.5} | ({:.4}, {:.4}){} | {:.5} | {:.2} % |",
                    c.default_rms,
                    o.zeta_c,
                    o.zeta_b,
                    o.rms,
                    j.zeta_c,
                    j.zeta_b,
                    if c.converged { "" } else { " (not converged)" },
                    j.rms,
                    c.gain_percent()
                );
            }
            t.push('\n');
        }
        t
    }
}
