//! The commands: each builds its text (table, JSON or CSV) and writes it out.

use std::fmt::Write as _;
use std::path::Path;

use model_runtime::optimize::minimise;
use model_runtime::sweep::{sweep as run_sweep, Axis};
use model_runtime::{kmh, MatrixKind, Model, Prepared, Quantity, RmsMethod, RmsResult};
use serde_json::json;

use super::error::CliError;
use super::spec::{self, show, ModelRef};
use super::{Format, Method, ModelArgs, TrackArgs};
use crate::output::emit;

/// The model and its overrides, parsed.
pub(crate) struct Loaded {
    model: ModelRef,
    set: Vec<(String, f64)>,
}

impl Loaded {
    pub(crate) fn new(args: &ModelArgs) -> Result<Self, CliError> {
        let model = spec::model(&args.model)?;
        let set = args
            .set
            .iter()
            .map(|s| spec::assignment(s))
            .collect::<Result<_, _>>()?;
        let loaded = Loaded { model, set };
        // Reject unknown or derived names before any work.
        loaded.model.get().build(&loaded.overrides())?;
        Ok(loaded)
    }

    fn overrides(&self) -> Vec<(&str, f64)> {
        self.set.iter().map(|(n, v)| (n.as_str(), *v)).collect()
    }

    pub(crate) fn get(&self) -> &dyn Model {
        self.model.get()
    }

    pub(crate) fn prepared(&self) -> Result<Prepared<'_>, CliError> {
        Ok(Prepared::new(self.get(), &self.overrides())?)
    }
}

pub(crate) fn print(content: &str) -> Result<(), CliError> {
    Ok(emit(None, content)?)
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

/// `railvib check FILE`.
pub fn check(file: &Path) -> Result<(), CliError> {
    let shown = file.display().to_string();
    let bytes =
        std::fs::read(file).map_err(|e| CliError::usage(format!("cannot read `{shown}`: {e}")))?;
    let text = model_frontend::decode(&shown, &bytes)?;
    match model_frontend::check(&shown, text) {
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

/// `railvib matrices`.
pub fn matrices(args: &ModelArgs, symbolic: bool, format: Format) -> Result<(), CliError> {
    let l = Loaded::new(args)?;
    let info = l.get().info();
    if symbolic {
        if format == Format::Json {
            return Err(CliError::usage(
                "--symbolic prints text; --format json gives the numbers",
            ));
        }
        return print(&info.symbolic);
    }
    let sys = l.get().build(&l.overrides())?.to_dyn();
    let labels = |kind: MatrixKind| kind.labels(&info.dofs, &info.inputs, &info.outputs);
    if format == Format::Json {
        let mut doc = serde_json::Map::new();
        for (name, m) in sys.named() {
            let (rows, cols) = labels(name);
            let values: Vec<Vec<f64>> = (0..rows.len())
                .map(|i| (0..cols.len()).map(|j| m[(i, j)]).collect())
                .collect();
            doc.insert(
                name.to_string(),
                json!({"rows": rows, "columns": cols, "values": values}),
            );
        }
        let doc = json!({"model": info.name, "matrices": doc});
        return print(&format!(
            "{}\n",
            serde_json::to_string_pretty(&doc).unwrap_or_default()
        ));
    }
    let mut t = String::new();
    for (name, m) in sys.named() {
        let (rows, cols) = labels(name);
        let _ = writeln!(t, "{name}:");
        let _ = write!(t, "{:>8}", "");
        for c in cols {
            let _ = write!(t, " {c:>13}");
        }
        t.push('\n');
        for (i, r) in rows.iter().enumerate() {
            let _ = write!(t, "{r:>8}");
            for j in 0..cols.len() {
                let _ = write!(t, " {:>13.6e}", m[(i, j)]);
            }
            t.push('\n');
        }
        t.push('\n');
    }
    print(&t)
}

/// `railvib modes`.
pub fn modes(args: &ModelArgs, format: Format) -> Result<(), CliError> {
    let l = Loaded::new(args)?;
    let p = l.prepared()?;
    let dofs = &l.get().info().dofs;
    let text = match format {
        Format::Json => {
            let modes: Vec<_> = p
                .modes()
                .iter()
                .map(|m| json!({"frequency_hz": m.frequency_hz, "damped_hz": m.damped_hz, "damping_ratio": m.damping_ratio, "dominant": dofs[m.dominant], "multiplicity": m.multiplicity, "defective": m.defective}))
                .collect();
            format!(
                "{}\n",
                serde_json::to_string_pretty(&json!({ "modes": modes })).unwrap_or_default()
            )
        }
        Format::Csv => {
            let mut t = "frequency_hz,damped_hz,damping_ratio,dominant,multiplicity,defective\n"
                .to_string();
            for m in p.modes() {
                let _ = writeln!(
                    t,
                    "{},{},{},{},{},{}",
                    m.frequency_hz,
                    m.damped_hz,
                    m.damping_ratio,
                    dofs[m.dominant],
                    m.multiplicity,
                    m.defective
                );
            }
            t
        }
        Format::Table => {
            let mut t = format!(
                "modes of `{}`\n{:>3}  {:>14}  {:>12}  {:>13}  {}\n",
                l.get().info().name,
                "#",
                "frequency [Hz]",
                "damped [Hz]",
                "damping ratio",
                "dominant (kinetic energy share)"
            );
            for (i, m) in p.modes().iter().enumerate() {
                let cluster = match (m.multiplicity, m.defective) {
                    (1, _) => String::new(),
                    (k, false) => format!("  [repeated eigenvalue, {k} modes]"),
                    (k, true) => format!("  [defective eigenvalue of multiplicity {k}]"),
                };
                let _ = writeln!(
                    t,
                    "{:>3}  {:>14.4}  {:>12.4}  {:>13.4}  {} ({:.0} %){cluster}",
                    i + 1,
                    m.frequency_hz,
                    m.damped_hz,
                    m.damping_ratio,
                    dofs[m.dominant],
                    100.0 * m.energy[m.dominant]
                );
            }
            t
        }
    };
    print(&text)
}

/// `railvib rms`.
pub fn rms(
    args: &ModelArgs,
    speed: f64,
    track: &TrackArgs,
    method: Method,
    format: Format,
) -> Result<(), CliError> {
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

/// `railvib psd`.
pub fn psd(
    args: &ModelArgs,
    speed: f64,
    fmax: f64,
    df: f64,
    track: &TrackArgs,
    out: Option<&Path>,
) -> Result<(), CliError> {
    let speed = spec::speed_kmh(speed)?;
    let track = track.spectrum()?;
    let top = model_runtime::rms::MAX_BAND_HZ;
    if !(fmax > 0.0 && fmax <= top && df >= 1e-6 && df <= fmax && fmax / df <= 1e6) {
        return Err(CliError::usage(format!(
            "--fmax {} --df {}: need 0 < fmax <= {top} Hz, 1e-6 Hz <= df <= fmax, \
             at most 1e6 points",
            show(fmax),
            show(df)
        )));
    }
    let l = Loaded::new(args)?;
    let p = l.prepared()?;
    let n = (fmax / df + 1e-9).floor() as usize;
    let freqs: Vec<f64> = (0..=n).map(|i| i as f64 * df).collect();
    let q = p.psd(track.as_ref(), kmh(speed), &freqs, Quantity::Acceleration)?;
    let info = l.get().info();
    let mut t = format!("frequency_hz,{}\n", info.outputs.join(","));
    for (k, f) in freqs.iter().enumerate() {
        let _ = write!(t, "{f}");
        for row in &q {
            let _ = write!(t, ",{:e}", row[k]);
        }
        t.push('\n');
    }
    Ok(emit(out, &t)?)
}

/// `railvib sweep`.
pub fn sweep(
    args: &ModelArgs,
    speed: Option<&str>,
    param: Option<&str>,
    track: &TrackArgs,
    method: Method,
    format: Format,
    out: Option<&Path>,
) -> Result<(), CliError> {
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
    let l = Loaded::new(args)?;
    let points = run_sweep(
        l.get(),
        &l.overrides(),
        &[axis],
        fixed_speed,
        track.as_ref(),
        &method.options(),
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
        Format::Json => {
            let rows: Vec<_> = points
                .iter()
                .map(|p| {
                    let rms: serde_json::Map<String, serde_json::Value> = info
                        .outputs
                        .iter()
                        .zip(&p.result.rms)
                        .map(|(n, r)| (n.clone(), json!(r)))
                        .collect();
                    json!({header.as_str(): x(p), "method": p.result.method.name(), "rms": rms})
                })
                .collect();
            let doc = json!({"model": info.name, "rows": rows});
            format!(
                "{}\n",
                serde_json::to_string_pretty(&doc).unwrap_or_default()
            )
        }
        _ => {
            let mut t = format!("{header},{},method\n", info.outputs.join(","));
            for p in &points {
                let _ = write!(t, "{}", x(p));
                for r in &p.result.rms {
                    let _ = write!(t, ",{r}");
                }
                let _ = writeln!(t, ",{}", p.result.method);
            }
            t
        }
    };
    Ok(emit(out, &t)?)
}

/// `railvib optimize`.
#[allow(clippy::too_many_arguments)]
pub fn optimize(
    args: &ModelArgs,
    param: &str,
    range: &str,
    output: &str,
    speed: f64,
    track: &TrackArgs,
    method: Method,
    format: Format,
) -> Result<(), CliError> {
    let speed = spec::speed_kmh(speed)?;
    let track = track.spectrum()?;
    let range = spec::range(range)?;
    let l = Loaded::new(args)?;
    let info = l.get().info();
    info.output_index(output)?;
    if !info.primary_names().contains(&param) {
        return Err(CliError::usage(format!(
            "--param `{param}`: not a primary parameter of `{}`; valid: {}",
            info.name,
            info.primary_names().join(", ")
        )));
    }
    let o = minimise(
        l.get(),
        &l.overrides(),
        param,
        range,
        output,
        kmh(speed),
        track.as_ref(),
        &method.options(),
    )?;
    let text = match format {
        Format::Json => format!("{}\n", serde_json::to_string_pretty(&json!({"param": param, "optimum": o.value, "rms": o.rms})).unwrap_or_default()),
        Format::Csv => format!("param,optimum,rms\n{param},{},{}\n", o.value, o.rms),
        Format::Table => format!(
            "{param} = {:.6} minimises the RMS at `{output}` of `{}` at {speed} km/h: {:.6} m/s^2{}\n",
            o.value,
            info.name,
            o.rms,
            if o.at_bound { " (at the end of the range: the optimum may lie beyond)" } else { "" }
        ),
    };
    print(&text)
}
