//! `railvib models`, `railvib check` and `railvib expand`: what is compiled in, whether a file
//! is valid, and the file flattened.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::json::diagnostics as diagnostics_json;
use crate::request;
use clap::Args;
use model_frontend::FsLoader;

use super::args::{Format, LintArgs};
use super::error::CliError;
use super::loaded::print;

/// Parse and check a vehicle file; print every diagnostic, errors or else warnings (exit 1
/// on errors).
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The vehicle file.
    pub file: PathBuf,
    /// `table`: the diagnostics as text on standard error (coloured on a terminal unless
    /// NO_COLOR is set); `json`: one document on standard output for editors and scripts.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    #[command(flatten)]
    pub lints: LintArgs,
}

/// Reads a vehicle file given on the command line: its name as shown and its text. A file
/// that cannot be read (missing, a directory, a FIFO, a device) is a usage error, as for
/// `--model`; one over the size limit or not UTF-8 a diagnostic.
fn read(file: &Path) -> Result<(String, String), CliError> {
    let shown = file.display().to_string();
    let bytes = model_frontend::read_file(file).map_err(|e| match e.diagnostics(&shown) {
        Some(d) => d.into(),
        None => CliError::usage(format!("cannot read model file `{shown}`: {e}")),
    })?;
    let text = model_frontend::decode(&shown, &bytes)?.to_string();
    Ok((shown, text))
}

/// Print a vehicle file flattened: no `extends`, `assembly` or `use` left, every item of an
/// instance under its dotted name. The output checks and computes exactly like the file.
#[derive(Debug, Args)]
pub struct ExpandArgs {
    /// The vehicle file.
    pub file: PathBuf,
    #[command(flatten)]
    pub lints: LintArgs,
}

impl ExpandArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let (shown, text) = read(&self.file)?;
        let (flat, m) = model_frontend::expand_checked(&shown, &text, &mut FsLoader::new(""))?;
        self.lints.report(&m.warnings)?;
        print(&flat)
    }
}

impl CheckArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        if self.format == Format::Csv {
            return Err(CliError::usage(
                "check prints text or JSON (--format table|json), not CSV",
            ));
        }
        let json = self.format == Format::Json;
        let (shown, text) = match read(&self.file) {
            Ok(read) => read,
            Err(CliError::Request(request::Error::Invalid(d))) if json => {
                return print_json(d.file(), &d)
            }
            Err(e) => return Err(e),
        };
        let m = match model_frontend::check(&shown, &text) {
            Ok(m) if self.lints.denied() && !m.warnings.errors.is_empty() => {
                Err(m.warnings.denied())
            }
            checked => checked,
        };
        match m {
            Ok(m) if json => {
                let v = &m.vehicle;
                let doc = serde_json::json!({"file": shown, "ok": true, "vehicle": v.name,
                    "coordinates": v.dofs.len(), "converted": converted_json(v),
                    "modal_points": modal_points_json(v), "errors": [],
                    "warnings": diagnostics_json(&m.warnings)});
                print(&format!(
                    "{}\n",
                    serde_json::to_string_pretty(&doc).unwrap_or_default()
                ))
            }
            Ok(m) => {
                self.lints.report(&m.warnings)?;
                let v = &m.vehicle;
                let warned = match m.warnings.errors.len() {
                    0 => String::new(),
                    _ => format!("; {}", m.warnings.count()),
                };
                print(&format!(
                    "{shown}: ok: vehicle `{}` with {}, {}, {}, {}{warned}\n{}{}",
                    v.name,
                    plural(v.dofs.len(), "coordinate"),
                    plural(v.inputs.len(), "input"),
                    plural(v.outputs.len(), "output"),
                    plural(v.params.len(), "parameter"),
                    converted(v),
                    modal_points(v)
                ))
            }
            Err(d) if json => print_json(&shown, &d),
            Err(d) => Err(d.into()),
        }
    }
}

/// The JSON document of a file refused, then exit 1.
fn print_json(shown: &str, d: &model_frontend::Diagnostics) -> Result<(), CliError> {
    let doc = serde_json::json!({"file": shown, "ok": false, "errors": diagnostics_json(d),
        "warnings": []});
    print(&format!(
        "{}\n",
        serde_json::to_string_pretty(&doc).unwrap_or_default()
    ))?;
    Err(CliError::Reported)
}

/// A line per parameter whose default is not in SI, with both values:
/// `  kz = 3500 kN/m = 3.5e6 N/m`.
fn converted(v: &model_frontend::Vehicle) -> String {
    let mut t = String::new();
    for p in &v.params {
        if let (Some((value, unit)), model_frontend::ir::ParamValue::Primary(si)) =
            (&p.written, &p.value)
        {
            let _ = writeln!(t, "  {} = {value} {unit} = {si:e} {}", p.name, p.unit);
        }
    }
    t
}

/// The parameters converted to SI, for `check --format json`: name, value and unit as
/// written, and in SI.
fn converted_json(v: &model_frontend::Vehicle) -> serde_json::Value {
    v.params
        .iter()
        .filter_map(|p| match (&p.written, &p.value) {
            (Some((value, unit)), model_frontend::ir::ParamValue::Primary(si)) => Some(
                serde_json::json!({"name": p.name, "written": value, "written_unit": unit,
                    "value": si, "unit": p.unit}),
            ),
            _ => None,
        })
        .collect()
}

/// `railvib models`.
/// `railvib models [NAME]`.
#[derive(Debug, clap::Args)]
pub struct ModelsArgs {
    /// A compiled model to describe in full.
    pub name: Option<String>,
}

/// Lists the compiled models, or describes the one called `name`.
pub fn models(name: Option<&str>) -> Result<(), CliError> {
    let registry = crate::models::registry();
    let Some(name) = name else {
        // One line each; `railvib models NAME` gives the parameters.
        let mut t = String::new();
        for m in registry {
            let info = m.info();
            let _ = writeln!(
                t,
                "{:<18} {} ({}, {}, {})",
                info.name,
                info.doc,
                plural(info.dofs.len(), "coordinate"),
                plural(info.outputs.len(), "output"),
                plural(info.params.len(), "parameter")
            );
        }
        t.push_str(
            "
`railvib models NAME` lists one's coordinates, inputs, outputs and parameters.
",
        );
        return print(&t);
    };
    let Some(m) = registry.iter().find(|m| m.info().name == name) else {
        let names: Vec<String> = registry.iter().map(|m| m.info().name.clone()).collect();
        let hint = crate::request::did_you_mean(name, &names)
            .map_or(String::new(), |n| format!(" (did you mean `{n}`?)"));
        return Err(CliError::usage(format!(
            "unknown model `{name}`{hint}; the compiled models: {}",
            names.join(", ")
        )));
    };
    let info = m.info();
    let mut t = String::new();
    let _ = writeln!(t, "{}: {}", info.name, info.doc);
    let _ = writeln!(t, "  coordinates: {}", info.dofs.join(", "));
    let _ = writeln!(t, "  inputs: {}", info.inputs.join(", "));
    let _ = writeln!(t, "  outputs: {}", info.outputs.join(", "));
    let _ = writeln!(t, "  parameters:");
    for p in &info.params {
        let kind = match (&p.definition, &p.written) {
            (Some(d), _) => format!("derived = {d}"),
            (None, Some((value, unit))) => format!("primary, written {value} {unit}"),
            (None, None) => "primary".to_string(),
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
    print(&t)
}

/// `n thing` or `n things`.
pub fn plural(n: usize, thing: &str) -> String {
    if n == 1 {
        format!("1 {thing}")
    } else {
        format!("{n} {thing}s")
    }
}

fn format_g(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e6 || x.abs() < 1e-3) {
        format!("{x:.6e}")
    } else {
        format!("{}", (x * 1e6).round() / 1e6)
    }
}

/// For each modal body, its file's modes and the node that serves each point; the
/// parameters those points fix.
fn modal_points(v: &model_frontend::Vehicle) -> String {
    use model_frontend::ir::ModeShape;
    use std::f64::consts::TAU;
    let mut t = String::new();
    let values = model_frontend::Values::defaults(v);
    for (bi, b) in v.bodies.iter().enumerate() {
        let modes: Vec<String> = b
            .modes
            .iter()
            .filter_map(|&mi| {
                let m = &v.modes[mi];
                let ModeShape::File(f) = &m.shape else {
                    return None;
                };
                let (k, mass) = (values.get(&m.modal_stiffness), values.get(&m.modal_mass));
                let hz = k.zip(mass).map_or(0.0, |(k, mass)| (k / mass).sqrt()) / TAU;
                Some(format!(
                    "mode {} of `{}` as `{}`, {hz:.6} Hz",
                    f.number, f.file, m.dof
                ))
            })
            .collect();
        if modes.is_empty() {
            continue;
        }
        let _ = writeln!(t, "modal body `{}`: {}", b.name, modes.join("; "));
        for p in v.modal_points.iter().filter(|p| p.body == bi) {
            let [x, y, z] = p.position;
            let rotations = if p.rotations_from_file {
                "the file's rotations"
            } else {
                "rotations from the shape between neighbouring nodes"
            };
            let _ = writeln!(
                t,
                "  {} at ({x:.3}, {y:.3}, {z:.3}) m: {}; {rotations}",
                p.point, p.nodes
            );
        }
    }
    let mut pinned: Vec<&str> = v.pinned.iter().map(|p| p.param.as_str()).collect();
    pinned.sort_unstable();
    pinned.dedup();
    if !pinned.is_empty() {
        let _ = writeln!(
            t,
            "  kept at their defaults (they place these points): {}",
            pinned.join(", ")
        );
    }
    t
}

/// [`modal_points`] as JSON.
fn modal_points_json(v: &model_frontend::Vehicle) -> serde_json::Value {
    v.modal_points
        .iter()
        .map(|p| {
            serde_json::json!({"body": v.bodies[p.body].name, "point": p.point,
                "position_m": p.position, "nodes": p.nodes,
                "rotations_from_file": p.rotations_from_file})
        })
        .collect()
}
