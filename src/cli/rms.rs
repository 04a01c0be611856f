//! `railvib rms`: RMS acceleration at every output in its direction, saying how it was
//! obtained.

use std::fmt::Write as _;

use clap::Args;
use model_runtime::modal::ModalCheck;
use model_runtime::{kmh, Direction, Prepared, RmsMethod, RmsResult};
use serde_json::json;

use super::args::{AnalysisArgs, Format, WeightingArg};
use super::error::CliError;
use super::loaded::{print, Loaded};
use super::spec;
use crate::output::sig;

/// RMS vertical acceleration (m/s^2) at every output.
#[derive(Debug, Args)]
pub struct RmsArgs {
    #[command(flatten)]
    pub setup: AnalysisArgs,
    /// Speed in km/h.
    #[arg(long, allow_negative_numbers = true)]
    pub speed: f64,
    /// Frequency-weighted RMS (as in `comfort`): the acceleration through this weighting.
    #[arg(long, value_enum)]
    pub weighting: Option<WeightingArg>,
    /// Add the derivatives of each RMS with respect to every primary parameter: exact by
    /// residues on rational tracks, by quadrature on band-limited ones; plain or weighted.
    #[arg(long)]
    pub gradient: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

impl RmsArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let (args, speed, track, format) = (
            &self.setup.model,
            self.speed,
            &self.setup.track,
            self.format,
        );
        let speed = spec::speed_kmh(speed)?;
        if self.gradient && format == Format::Csv {
            return Err(CliError::usage(
                "--gradient gives a table or JSON (--format table|json), not CSV",
            ));
        }
        let track = track.spectrum()?;
        let l = Loaded::new(args)?.at_speed(Some(speed))?;
        let p = l.prepared()?;
        let opts = model_runtime::RmsOptions {
            weighting: self.weighting.map(WeightingArg::weighting),
            ..self.setup.options()
        };
        let r = p.rms(&track, kmh(speed), &opts)?;
        let info = l.get().info();
        let gradient = if self.gradient {
            let names = info.design_names();
            Some(p.rms_gradient(&track, kmh(speed), &opts, &names)?)
        } else {
            None
        };
        let text = match format {
            Format::Json => {
                let rms = by_output(&info.outputs, |o| json!(r.rms[o]));
                let error = by_output(&info.outputs, |o| json!(r.error[o]));
                let converged = by_output(&info.outputs, |o| json!(r.output_converged[o]));
                let directions = by_output(&info.outputs, |o| json!(info.directions[o].keyword()));
                let mut doc = json!({"model": info.name, "speed_kmh": speed,
                    "method": r.method.name(), "rms": rms, "error": error,
                    "converged": converged, "direction": directions, "unit": "m/s^2"});
                if let Some(w) = self.weighting {
                    doc["weighting"] = json!(w.weighting().name());
                }
                if let Some(g) = &gradient {
                    let mut by_output = serde_json::Map::new();
                    for (o, name) in info.outputs.iter().enumerate() {
                        let mut by_param = serde_json::Map::new();
                        for (k, p) in g.params.iter().enumerate() {
                            by_param.insert(p.clone(), json!(g.gradient[k][o]));
                        }
                        by_output.insert(name.clone(), by_param.into());
                    }
                    doc["gradient"] = by_output.into();
                    doc["gradient_method"] = json!(g.method.name());
                }
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&doc).unwrap_or_default()
                )
            }
            Format::Csv => {
                let mut t = "output,rms_m_s2,error_m_s2,method,direction\n".to_string();
                for (o, name) in info.outputs.iter().enumerate() {
                    let d = info.directions[o].keyword();
                    let _ = writeln!(
                        t,
                        "{name},{},{},{},{d}",
                        sig(r.rms[o]),
                        sig(r.error[o]),
                        r.method
                    );
                }
                t
            }
            Format::Table => {
                // One direction is named in the title; several get a column.
                let vertical = info.directions.iter().all(|d| *d == Direction::Vertical);
                let direction = if vertical {
                    "vertical acceleration"
                } else {
                    "acceleration"
                };
                let what = match self.weighting {
                    Some(w) => format!("{}-weighted RMS {direction}", w.weighting().name()),
                    None => format!("RMS {direction}"),
                };
                let mut t = format!(
                    "{what} of `{}` at {speed} km/h on {}\n",
                    info.name,
                    p.describe_track(&track)
                );
                let longest = info.outputs.iter().map(|o| o.len()).max().unwrap_or(0);
                let width = if vertical { 12 } else { longest.max(12) };
                let column = |d: &str| {
                    if vertical {
                        String::new()
                    } else {
                        format!(" {d:<12}")
                    }
                };
                let _ = writeln!(
                    t,
                    "{:<width$}{} {:>14} {:>12}",
                    "output",
                    column("direction"),
                    "RMS [m/s^2]",
                    "error est."
                );
                for (o, name) in info.outputs.iter().enumerate() {
                    let _ = writeln!(
                        t,
                        "{name:<width$}{} {:>14.6} {:>12.1e}",
                        column(info.directions[o].keyword()),
                        r.rms[o],
                        r.error[o]
                    );
                }
                t.push_str(&method_note(&p, &r));
                if let Some(g) = &gradient {
                    t.push_str(&gradient_table(&info.outputs, g, &info.params));
                }
                t
            }
        };
        print(&text)
    }
}

/// The gradient block: a row per parameter, a column per output (dRMS/dp, m/s^2 per the
/// parameter's unit).
fn gradient_table(
    outputs: &[String],
    g: &model_runtime::RmsGradient,
    params: &[model_runtime::ParamSpec],
) -> String {
    let how = match g.method {
        model_runtime::RmsMethod::Exact => "exact, by residues",
        _ => "by adaptive quadrature of the differentiated integrand",
    };
    let mut t = format!("\ngradient dRMS/dp ({how}):\n");
    let _ = write!(t, "{:<10} {:<10}", "parameter", "unit");
    for o in outputs {
        let _ = write!(t, " {o:>14}");
    }
    t.push('\n');
    for (k, p) in g.params.iter().enumerate() {
        let unit = params
            .iter()
            .find(|q| q.name == *p)
            .map_or("", |q| q.unit.as_str());
        let _ = write!(t, "{p:<10} {unit:<10}");
        for o in 0..outputs.len() {
            let _ = write!(t, " {:>14.6e}", g.gradient[k][o]);
        }
        t.push('\n');
    }
    t
}

/// The line under a table that says how its RMS values were obtained.
/// A JSON object with `value(o)` under each output's name.
pub(crate) fn by_output(
    outputs: &[String],
    value: impl Fn(usize) -> serde_json::Value,
) -> serde_json::Map<String, serde_json::Value> {
    outputs
        .iter()
        .enumerate()
        .map(|(o, name)| (name.clone(), value(o)))
        .collect()
}

pub(crate) fn method_note(p: &Prepared, r: &RmsResult) -> String {
    let check = p.modal_check();
    match r.method {
        RmsMethod::Exact if check.max_error > ModalCheck::TOLERANCE => format!(
            "method: exact (sum of residues; the pole-residue form differs from the direct solve \
             by {:.0e} at {} frequencies, the problem's own conditioning: its backward error is \
             {:.0e})\n",
            check.max_error, check.points, check.backward_error
        ),
        RmsMethod::Exact => format!(
            "method: exact (sum of residues; the pole-residue form agrees with the direct solve \
             to {:.0e} at {} frequencies)\n",
            check.max_error.max(1e-16),
            check.points
        ),
        RmsMethod::Modal => "method: adaptive quadrature of the pole-residue receptances\n".into(),
        _ => {
            let why = match p.modal() {
                Err(e) => format!("; not exact because {e}"),
                Ok(_) => String::new(),
            };
            format!("method: adaptive quadrature of the direct solve{why}\n")
        }
    }
}
