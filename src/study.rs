//! The reference study of Dumitriu & Dihoru (2021): the computations behind Figures 2 to 10
//! and the published claims, on the compiled paper models.

use model_runtime::optimize::minimise;
use model_runtime::sweep::{critical_point, param_sweep, speed_sweep};
use model_runtime::{kmh, AnalysisError, Model, OreB176, Prepared, Quantity, RmsOptions};

/// One of the five vehicles compared throughout the paper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variant {
    /// Legend label.
    pub label: &'static str,
    /// Bending frequency (Hz) of the flexible model, `None` for the rigid one.
    pub fvb: Option<f64>,
}

impl Variant {
    /// The model.
    pub fn model(&self) -> &'static dyn Model {
        let name = if self.fvb.is_some() {
            "flexible"
        } else {
            "rigid"
        };
        crate::models::find(name).expect("paper models are compiled in")
    }

    /// Parameter overrides.
    pub fn set(&self) -> Vec<(&'static str, f64)> {
        self.fvb.map(|f| vec![("fvb", f)]).unwrap_or_default()
    }
}

/// Rigid, then flexible at 6, 8, 10 and 12 Hz.
pub const VARIANTS: [Variant; 5] = [
    Variant {
        label: "rigid",
        fvb: None,
    },
    Variant {
        label: "fvb = 6 Hz",
        fvb: Some(6.0),
    },
    Variant {
        label: "fvb = 8 Hz",
        fvb: Some(8.0),
    },
    Variant {
        label: "fvb = 10 Hz",
        fvb: Some(10.0),
    },
    Variant {
        label: "fvb = 12 Hz",
        fvb: Some(12.0),
    },
];

/// The output points, in model order.
pub const POINTS: [&str; 3] = ["centre", "front", "rear"];

/// Everything the figures and the report need.
#[derive(Debug, Clone)]
pub struct Study {
    /// Figure 2: speeds (km/h) of the PSD family.
    pub fig2_speeds: Vec<f64>,
    /// PSD grid (Hz) of Figures 2 and 3.
    pub freqs: Vec<f64>,
    /// Figure 2: `[speed][point][freq]`, flexible 8 Hz, one-sided (m/s^2)^2/Hz.
    pub fig2: Vec<Vec<Vec<f64>>>,
    /// Figure 3: `[variant][point][freq]` at 180 km/h.
    pub fig3: Vec<Vec<Vec<f64>>>,
    /// Speeds (km/h) of Figures 4 to 6: 20 to 220 in 1 km/h steps.
    pub speeds: Vec<f64>,
    /// Figures 4-6: RMS `[variant][speed][point]` (m/s^2).
    pub by_speed: Vec<Vec<Vec<f64>>>,
    /// Secondary damping ratios of Figure 7.
    pub zeta_c: Vec<f64>,
    /// Figure 7: RMS `[variant][zeta_c][point]` at 200 km/h.
    pub by_zeta_c: Vec<Vec<Vec<f64>>>,
    /// Figure 8: minimising zeta_c `[variant][point]` at 200 km/h.
    pub optima: Vec<Vec<f64>>,
    /// Primary damping ratios of Figures 9 and 10.
    pub zeta_b: Vec<f64>,
    /// Figure 9: RMS `[variant][zeta_b][point]` at 200 km/h.
    pub by_zeta_b: Vec<Vec<Vec<f64>>>,
    /// Modes of each variant: `(natural Hz, damped Hz, dominant coordinate)`.
    pub modes: Vec<Vec<(f64, f64, String)>>,
    /// Pitch mode of the flexible model without traction links: `(natural, damped)` Hz.
    pub pitch_without_link: (f64, f64),
    /// Number of RMS evaluations made.
    pub rms_evaluations: usize,
}

/// The steps of [`Study::compute`], for progress reporting.
pub const STEPS: [&str; 7] = [
    "modes",
    "PSD (figures 2, 3)",
    "RMS vs speed (figures 4-6)",
    "RMS vs zeta_c (figure 7)",
    "optimal zeta_c (figure 8)",
    "RMS vs zeta_b (figures 9, 10)",
    "done",
];

fn per_point(results: Vec<model_runtime::RmsResult>) -> Vec<Vec<f64>> {
    results.into_iter().map(|r| r.rms).collect()
}

impl Study {
    /// Runs the study; `progress(k)` is called before step `k` of [`STEPS`].
    pub fn compute(progress: &mut dyn FnMut(usize)) -> Result<Study, AnalysisError> {
        let track = OreB176::default();
        let opts = RmsOptions::default();
        let mut evaluations = 0;

        progress(0);
        let (modes, pitch) = variant_modes()?;

        progress(1);
        let freqs: Vec<f64> = (0..=1000).map(|i| i as f64 * 0.02).collect();
        let fig2_speeds = vec![80.0, 120.0, 160.0, 200.0];
        let (fig2, fig3) = psd_figures(&freqs, &fig2_speeds, &track)?;

        progress(2);
        let speeds: Vec<f64> = (20..=220).map(f64::from).collect();
        let ms: Vec<f64> = speeds.iter().map(|v| kmh(*v)).collect();
        let mut by_speed = Vec::new();
        for v in VARIANTS {
            by_speed.push(per_point(speed_sweep(
                v.model(),
                &v.set(),
                &ms,
                &track,
                &opts,
            )?));
            evaluations += ms.len();
        }

        progress(3);
        let zeta_c: Vec<f64> = (0..=55).map(|i| 0.05 + 0.01 * i as f64).collect();
        let by_zeta_c = damping_sweep("zeta_c", &zeta_c, &track, &opts)?;
        evaluations += VARIANTS.len() * zeta_c.len();

        progress(4);
        let (optima, optimum_evaluations) = optimal_secondary_damping(&track, &opts)?;
        evaluations += optimum_evaluations;

        progress(5);
        let zeta_b: Vec<f64> = (0..=40).map(|i| 0.1 + 0.01 * i as f64).collect();
        let by_zeta_b = damping_sweep("zeta_b", &zeta_b, &track, &opts)?;
        evaluations += VARIANTS.len() * zeta_b.len();
        progress(6);
        Ok(Study {
            fig2_speeds,
            freqs,
            fig2,
            fig3,
            speeds,
            by_speed,
            zeta_c,
            by_zeta_c,
            optima,
            zeta_b,
            by_zeta_b,
            modes,
            pitch_without_link: pitch,
            rms_evaluations: evaluations,
        })
    }

    /// Percentage increase of each flexible variant's RMS over the rigid one, `[variant-1][speed][point]`.
    pub fn increase(&self) -> Vec<Vec<Vec<f64>>> {
        self.by_speed[1..]
            .iter()
            .map(|flex| {
                flex.iter()
                    .zip(&self.by_speed[0])
                    .map(|(f, r)| {
                        f.iter()
                            .zip(r)
                            .map(|(a, b)| 100.0 * (a / b - 1.0))
                            .collect()
                    })
                    .collect()
            })
            .collect()
    }

    /// Index of the speed closest to `v` km/h.
    pub fn speed_index(&self, v: f64) -> usize {
        (0..self.speeds.len())
            .min_by(|&a, &b| {
                (self.speeds[a] - v)
                    .abs()
                    .total_cmp(&(self.speeds[b] - v).abs())
            })
            .unwrap_or(0)
    }

    /// The critical point (index into [`POINTS`]) of a variant at every speed.
    pub fn critical(&self, variant: usize) -> Vec<usize> {
        self.by_speed[variant]
            .iter()
            .map(|r| critical_point(r))
            .collect()
    }

    /// The band of speeds (km/h) over which the front point is critical without interruption,
    /// the longest such band.
    pub fn front_band(&self, variant: usize) -> (f64, f64) {
        let crit = self.critical(variant);
        let (mut best, mut start) = ((0, 0), None);
        for (i, c) in crit
            .iter()
            .enumerate()
            .chain(std::iter::once((crit.len(), &usize::MAX)))
        {
            match (start, *c == 1) {
                (None, true) => start = Some(i),
                (Some(s), false) => {
                    if i - s > best.1 - best.0 {
                        best = (s, i);
                    }
                    start = None;
                }
                _ => {}
            }
        }
        (self.speeds[best.0], self.speeds[best.1.saturating_sub(1)])
    }

    /// Drop (%) of each point's RMS from the first to the last zeta_b, `[variant][point]`.
    pub fn zeta_b_drop(&self) -> Vec<Vec<f64>> {
        self.by_zeta_b
            .iter()
            .map(|r| {
                let (first, last) = (&r[0], &r[r.len() - 1]);
                first
                    .iter()
                    .zip(last)
                    .map(|(a, b)| 100.0 * (1.0 - b / a))
                    .collect()
            })
            .collect()
    }
}

/// Modes of every variant as (natural Hz, damped Hz, dominant coordinate), and the flexible
/// carbody's pitch (natural, damped Hz) without the traction links.
type VariantModes = (Vec<Vec<(f64, f64, String)>>, (f64, f64));

fn variant_modes() -> Result<VariantModes, AnalysisError> {
    let mut modes = Vec::new();
    for v in VARIANTS {
        let p = Prepared::new(v.model(), &v.set())?;
        let dofs = &v.model().info().dofs;
        modes.push(
            p.modes()
                .iter()
                .map(|m| (m.frequency_hz, m.damped_hz, dofs[m.dominant].clone()))
                .collect(),
        );
    }
    let flex = crate::models::find("flexible").expect("compiled");
    let nolink = Prepared::new(flex, &[("kxc", 0.0), ("cxc", 0.0)])?;
    let thc = flex
        .info()
        .dofs
        .iter()
        .position(|d| d == "thc")
        .unwrap_or(1);
    let pitch = nolink
        .modes()
        .iter()
        .find(|m| m.dominant == thc)
        .map_or((f64::NAN, f64::NAN), |m| (m.frequency_hz, m.damped_hz));
    Ok((modes, pitch))
}

/// PSD over `freqs` of Figure 2 (flexible 8 Hz at `speeds`) and Figure 3 (every variant at
/// 180 km/h), `[curve][point][frequency]`.
type PsdFigures = (Vec<Vec<Vec<f64>>>, Vec<Vec<Vec<f64>>>);

fn psd_figures(
    freqs: &[f64],
    speeds: &[f64],
    track: &OreB176,
) -> Result<PsdFigures, AnalysisError> {
    let flex = crate::models::find("flexible").expect("compiled");
    let p8 = Prepared::new(flex, &[("fvb", 8.0)])?;
    let table = model_runtime::ReceptanceTable::new(p8.system(), freqs)?;
    let fig2 = speeds
        .iter()
        .map(|v| table.psd(track, kmh(*v), Quantity::Acceleration))
        .collect::<Result<_, _>>()?;
    let fig3 = VARIANTS
        .iter()
        .map(|v| {
            Prepared::new(v.model(), &v.set())?.psd(
                track,
                kmh(180.0),
                freqs,
                Quantity::Acceleration,
            )
        })
        .collect::<Result<_, _>>()?;
    Ok((fig2, fig3))
}

/// RMS at the points of every variant against a damping ratio at 200 km/h,
/// `[variant][value][point]`.
fn damping_sweep(
    param: &str,
    values: &[f64],
    track: &OreB176,
    opts: &RmsOptions,
) -> Result<Vec<Vec<Vec<f64>>>, AnalysisError> {
    VARIANTS
        .iter()
        .map(|v| {
            let r = param_sweep(v.model(), &v.set(), param, values, kmh(200.0), track, opts)?;
            Ok(per_point(r))
        })
        .collect()
}

/// The secondary damping ratio minimising the RMS at each point of every variant at
/// 200 km/h, `[variant][point]`, and the RMS evaluations it took.
fn optimal_secondary_damping(
    track: &OreB176,
    opts: &RmsOptions,
) -> Result<(Vec<Vec<f64>>, usize), AnalysisError> {
    let mut evaluations = 0;
    let mut optima = Vec::new();
    for v in VARIANTS {
        let mut row = Vec::new();
        for point in POINTS {
            let o = minimise(
                v.model(),
                &v.set(),
                "zeta_c",
                (0.02, 0.8),
                point,
                kmh(200.0),
                track,
                opts,
            )?;
            evaluations += o.evaluations;
            row.push(o.value);
        }
        optima.push(row);
    }
    Ok((optima, evaluations))
}
