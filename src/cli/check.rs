//! `railvib models`, `railvib check` and `railvib expand`: what is compiled in, whether a file
//! is valid, and the file flattened.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use model_frontend::FsLoader;

use super::error::CliError;
use super::loaded::print;

/// Parse and check a vehicle file; print every diagnostic (exit 1 on errors).
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The vehicle file.
    pub file: PathBuf,
}

/// Reads a vehicle file given on the command line: its name as shown and its text.
fn read(file: &Path) -> Result<(String, String), CliError> {
    let shown = file.display().to_string();
    let bytes =
        std::fs::read(file).map_err(|e| CliError::usage(format!("cannot read `{shown}`: {e}")))?;
    let text = model_frontend::decode(&shown, &bytes)?.to_string();
    Ok((shown, text))
}

/// Print a vehicle file flattened: no `extends`, `assembly` or `use` left, every item of an
/// instance under its dotted name. The output checks and computes exactly like the file.
#[derive(Debug, Args)]
pub struct ExpandArgs {
    /// The vehicle file.
    pub file: PathBuf,
}

impl ExpandArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let (shown, text) = read(&self.file)?;
        let flat = model_frontend::expand(&shown, &text, &mut FsLoader::new(""))?;
        print(&flat)
    }
}

impl CheckArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let (shown, text) = read(&self.file)?;
        match model_frontend::check(&shown, &text) {
            Ok(m) => {
                let v = &m.vehicle;
                print(&format!(
                    "{shown}: ok: vehicle `{}` with {} coordinates, {} inputs, {} outputs, {} parameters\n",
                    v.name,
                    v.dofs.len(),
                    v.inputs.len(),
                    v.outputs.len(),
                    v.params.len()
                ))
            }
            Err(d) => Err(d.into()),
        }
    }
}

/// `railvib models`.
pub fn models() -> Result<(), CliError> {
    let mut t = String::new();
    for m in crate::models::registry() {
        let info = m.info();
        let _ = writeln!(t, "{}: {}", info.name, info.doc);
        let _ = writeln!(t, "  coordinates: {}", info.dofs.join(", "));
        let _ = writeln!(t, "  inputs: {}", info.inputs.join(", "));
        let _ = writeln!(t, "  outputs: {}", info.outputs.join(", "));
        let _ = writeln!(t, "  parameters:");
        for p in &info.params {
            let kind = match &p.definition {
                Some(d) => format!("derived = {d}"),
                None => "primary".to_string(),
            };
            let _ = writeln!(
                t,
                "    {:<8} {:>14} {:<10} {}  ({kind})",
                p.name,
                format_g(p.default),
                p.unit,
                p.doc
            );
        }
        t.push('\n');
    }
    print(&t)
}

fn format_g(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e6 || x.abs() < 1e-3) {
        format!("{x:.6e}")
    } else {
        format!("{}", (x * 1e6).round() / 1e6)
    }
}
