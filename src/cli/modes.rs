//! `railvib modes`: natural frequencies, damping ratios and the coordinates each mode moves,
//! named with their phases (`bogie1.z + bogie2.z, in phase`), and with `--shapes` the mode
//! shapes themselves.

use std::fmt::Write as _;

use clap::Args;
use model_runtime::label::{label, named_coordinates};
use model_runtime::modes::Mode;
use serde_json::json;

use super::args::{Format, ModelArgs};
use super::error::CliError;
use super::loaded::{print, Loaded};
use crate::output::sig;

/// Natural frequencies, damping ratios and the coordinates of the modes.
#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Running speed (km/h), for a model whose matrices depend on it (the symbolic form
    /// keeps `speed`).
    #[arg(long, value_name = "KMH")]
    pub speed: Option<f64>,
    /// Also give each mode's shape: every coordinate's magnitude (the largest 1) and phase.
    #[arg(long)]
    pub shapes: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// A shape component's magnitude and phase (degrees, in (-180, 180]).
fn polar(z: nalgebra::Complex<f64>) -> (f64, f64) {
    (z.norm(), z.arg().to_degrees())
}

impl ModesArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let speed = self.speed.map(super::spec::speed_kmh).transpose()?;
        let l = Loaded::new(&self.model)?.at_speed(speed)?;
        let p = l.prepared()?;
        let info = l.get().info();
        let dofs = &info.dofs;
        let text = match self.format {
            Format::Json => {
                let modes: Vec<_> = p.modes().iter().map(|m| self.json(m, dofs)).collect();
                let doc = json!({"model": info.name, "modes": modes});
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&doc).unwrap_or_default()
                )
            }
            Format::Csv if self.shapes => {
                let mut t = "mode,frequency_hz,dof,magnitude,phase_deg\n".to_string();
                for (i, m) in p.modes().iter().enumerate() {
                    for (d, z) in dofs.iter().zip(&m.shape) {
                        let (r, a) = polar(*z);
                        let (f, r, a) = (sig(m.frequency_hz), sig(r), sig(a));
                        let _ = writeln!(t, "{},{f},{d},{r},{a}", i + 1);
                    }
                }
                t
            }
            Format::Csv => {
                let mut t = "frequency_hz,damped_hz,damping_ratio,dominant,multiplicity,\
                             defective,label\n"
                    .to_string();
                for m in p.modes() {
                    let _ = writeln!(
                        t,
                        "{},{},{},{},{},{},\"{}\"",
                        sig(m.frequency_hz),
                        sig(m.damped_hz),
                        sig(m.damping_ratio),
                        dofs[m.dominant],
                        m.multiplicity,
                        m.defective,
                        label(m, dofs)
                    );
                }
                t
            }
            Format::Table => self.table(&info.name, p.modes(), dofs),
        };
        print(&text)
    }

    fn json(&self, m: &Mode, dofs: &[String]) -> serde_json::Value {
        let shares: serde_json::Map<String, serde_json::Value> = named_coordinates(m)
            .into_iter()
            .map(|(i, share, _)| (dofs[i].clone(), json!(share)))
            .collect();
        let mut doc = json!({"frequency_hz": m.frequency_hz, "damped_hz": m.damped_hz,
            "damping_ratio": m.damping_ratio, "dominant": dofs[m.dominant],
            "label": label(m, dofs), "shares": shares, "multiplicity": m.multiplicity,
            "defective": m.defective});
        if self.shapes {
            let shape: Vec<_> = dofs
                .iter()
                .zip(&m.shape)
                .map(|(d, z)| {
                    let (r, a) = polar(*z);
                    json!({"dof": d, "magnitude": r, "phase_deg": a, "re": z.re, "im": z.im})
                })
                .collect();
            doc["shape"] = json!(shape);
        }
        doc
    }

    fn table(&self, name: &str, modes: &[Mode], dofs: &[String]) -> String {
        let mut t = format!(
            "modes of `{name}`\n{:>3}  {:>14}  {:>12}  {:>13}  {}\n",
            "#", "frequency [Hz]", "damped [Hz]", "damping ratio", "coordinates (energy shares)"
        );
        for (i, m) in modes.iter().enumerate() {
            let cluster = match (m.multiplicity, m.defective) {
                (1, _) => String::new(),
                (k, false) => format!("  [repeated eigenvalue, {k} modes]"),
                (k, true) => format!("  [defective eigenvalue of multiplicity {k}]"),
            };
            let shares: Vec<String> = named_coordinates(m)
                .iter()
                .map(|(_, s, _)| format!("{:.0} %", 100.0 * s))
                .collect();
            let _ = writeln!(
                t,
                "{:>3}  {:>14.4}  {:>12.4}  {:>13.4}  {} ({}){cluster}",
                i + 1,
                m.frequency_hz,
                m.damped_hz,
                m.damping_ratio,
                label(m, dofs),
                shares.join(", ")
            );
            if self.shapes {
                for (d, z) in dofs.iter().zip(&m.shape).filter(|(_, z)| z.norm() >= 1e-3) {
                    let (r, a) = polar(*z);
                    let _ = writeln!(t, "       {d:<14} {r:>8.4}  {a:>7.1}°");
                }
            }
        }
        t
    }
}
