//! `railvib rms`: RMS vertical acceleration at every output, saying how it was obtained.

use std::fmt::Write as _;

use clap::Args;
use model_runtime::{kmh, Prepared, RmsMethod, RmsResult};
use serde_json::json;

use super::args::{AnalysisArgs, Format};
use super::error::CliError;
use super::loaded::{print, Loaded};
use super::spec;

/// RMS vertical acceleration (m/s^2) at every output.
#[derive(Debug, Args)]
pub struct RmsArgs {
    #[command(flatten)]
    pub setup: AnalysisArgs,
    /// Speed in km/h.
    #[arg(long, allow_negative_numbers = true)]
    pub speed: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

impl RmsArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let (args, speed, track, method, format) = (
            &self.setup.model,
            self.speed,
            &self.setup.track,
            self.setup.method,
            self.format,
        );
        let speed = spec::speed_kmh(speed)?;
        let track = track.spectrum()?;
        let l = Loaded::new(args)?;
        let p = l.prepared()?;
        let r = p.rms(track.as_ref(), kmh(speed), &method.options())?;
        let info = l.get().info();
        let text = match format {
            Format::Json => {
                let mut rms = serde_json::Map::new();
                for (o, name) in info.outputs.iter().enumerate() {
                    rms.insert(name.clone(), json!(r.rms[o]));
                }
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&json!({"model": info.name, "speed_kmh": speed,
                        "method": r.method.name(), "rms": rms}))
                    .unwrap_or_default()
                )
            }
            Format::Csv => {
                let mut t = "output,rms_m_s2,error_m_s2,method\n".to_string();
                for (o, name) in info.outputs.iter().enumerate() {
                    let _ = writeln!(t, "{name},{},{},{}", r.rms[o], r.error[o], r.method);
                }
                t
            }
            Format::Table => {
                let mut t = format!(
                    "RMS vertical acceleration of `{}` at {speed} km/h on {}\n",
                    info.name,
                    track.describe()
                );
                let _ = writeln!(
                    t,
                    "{:<12} {:>14} {:>12}",
                    "output", "RMS [m/s^2]", "error est."
                );
                for (o, name) in info.outputs.iter().enumerate() {
                    let _ = writeln!(t, "{name:<12} {:>14.6} {:>12.1e}", r.rms[o], r.error[o]);
                }
                t.push_str(&method_note(&p, &r));
                t
            }
        };
        print(&text)
    }
}

/// The line under a table that says how its RMS values were obtained.
pub(crate) fn method_note(p: &Prepared, r: &RmsResult) -> String {
    let check = p.modal_check();
    match r.method {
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
