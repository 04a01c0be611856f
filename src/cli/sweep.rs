//! `railvib sweep`: the RMS at every output over a speed or a parameter range.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use model_runtime::kmh;
use model_runtime::sweep::{sweep_with_progress, Axis};
use serde_json::json;

use clap::ValueEnum;

use super::args::{AnalysisArgs, WeightingArg};
use super::error::CliError;
use super::loaded::Loaded;
use super::rms::by_output;
use super::spec;
use crate::output::sig;

/// CSV of the RMS at every output over a speed range or a parameter range.
#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub setup: AnalysisArgs,
    /// Speeds A:B:STEP in km/h, or with --param a single speed in km/h.
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<String>,
    /// Parameter range NAME=A:B:STEP.
    #[arg(long)]
    pub param: Option<String>,
    /// The frequency-weighted RMS (as in `comfort`): the acceleration through this weighting.
    #[arg(long, value_enum)]
    pub weighting: Option<WeightingArg>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = SweepFormat::Csv)]
    pub format: SweepFormat,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The formats `sweep` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SweepFormat {
    /// A row per point: the axis, each output's RMS, the method.
    Csv,
    /// `{"model", "rows": [..], "direction", "unit"}`.
    Json,
}

impl SweepArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let (args, speed, param, track, format, out) = (
            &self.setup.model,
            self.speed.as_deref(),
            self.param.as_deref(),
            &self.setup.track,
            self.format,
            self.out.as_deref(),
        );
        let track = track.spectrum()?;
        let (axis, header, fixed_speed) = match (param, speed) {
            (Some(p), speed) => {
                let (name, range) = p.split_once('=').ok_or_else(|| {
                    CliError::usage(format!(
                        "--param `{p}`: expected NAME=A:B:STEP, e.g. zeta_c=0.05:0.6:0.01"
                    ))
                })?;
                let values = spec::steps(range)?;
                let v = speed.ok_or_else(|| CliError::usage("--param needs --speed KMH"))?;
                let v = spec::speed_kmh(spec::number(v, "--speed")?)?;
                (
                    Axis::Param(name.trim().to_string(), values),
                    name.trim().to_string(),
                    Some(kmh(v)),
                )
            }
            (None, Some(s)) => {
                let speeds = spec::steps(s)?;
                for v in &speeds {
                    spec::speed_kmh(*v)?;
                }
                (
                    Axis::Speed(speeds.iter().map(|v| kmh(*v)).collect()),
                    "speed_kmh".to_string(),
                    None,
                )
            }
            (None, None) => {
                return Err(CliError::usage(
                    "sweep needs --speed A:B:STEP, or --param NAME=A:B:STEP with --speed KMH",
                ))
            }
        };
        let l = Loaded::checked(args)?;
        let progress = super::progress::Progress::on_terminal();
        let points = sweep_with_progress(
            l.get(),
            &l.overrides(),
            &[axis],
            fixed_speed,
            &track,
            &model_runtime::RmsOptions {
                weighting: self.weighting.map(WeightingArg::weighting),
                ..self.setup.options()
            },
            &|f| progress.show(f, "sweep"),
        )?;
        let info = l.get().info();
        let x = |p: &model_runtime::sweep::SweepPoint| {
            let x = if header == "speed_kmh" {
                p.speed * 3.6
            } else {
                p.coords[0]
            };
            (x * 1e9).round() / 1e9
        };
        let t = match format {
            SweepFormat::Json => {
                let rows: Vec<_> = points
                    .iter()
                    .map(|p| {
                        let (r, names) = (&p.result, &info.outputs);
                        json!({header.as_str(): x(p), "method": r.method.name(),
                            "rms": by_output(names, |o| json!(r.rms[o])),
                            "error": by_output(names, |o| json!(r.error[o])),
                            "converged": by_output(names, |o| json!(r.output_converged[o]))})
                    })
                    .collect();
                let directions = by_output(&info.outputs, |o| json!(info.directions[o].keyword()));
                let mut doc = json!({"model": info.name, "rows": rows, "direction": directions,
                    "unit": "m/s^2"});
                if let Some(w) = self.weighting {
                    doc["weighting"] = json!(w.weighting().name());
                }
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&doc).unwrap_or_default()
                )
            }
            SweepFormat::Csv => {
                let labels: Vec<String> = (0..info.outputs.len())
                    .map(|o| info.output_label(o))
                    .collect();
                let mut t = format!("{header},{}_m_s2,method\n", labels.join("_m_s2,"));
                for p in &points {
                    let _ = write!(t, "{}", x(p));
                    for r in &p.result.rms {
                        let _ = write!(t, ",{}", sig(*r));
                    }
                    let _ = writeln!(t, ",{}", p.result.method);
                }
                t
            }
        };
        super::loaded::write_out(out, &t)
    }
}
