//! `railvib stability`: the eigenvalues of a vehicle on its wheelsets over a speed range, the
//! least damping ratio and its mode; with `--critical`, the critical speed and (`--gradient`)
//! its derivative by every parameter; with `--plot`, a figure of the scan (the root locus and
//! the least damping ratio against speed, the critical speed marked).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use model_runtime::stability::{
    critical_gradient, critical_speed, scan, Critical, StabilityPoint, BRACKET_SAMPLES,
};
use model_runtime::{kmh, Model};
use serde_json::{json, Value};

use super::args::{Format, ModelArgs};
use super::error::CliError;
use super::loaded::Loaded;
use super::spec;
use crate::output::{emit, sig, Sig};
use crate::stability_figure::{render_svg, StabilityFigure};

/// Eigenvalues and the least damping ratio over a speed range, or the critical speed.
#[derive(Debug, Args)]
pub struct StabilityArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Speeds A:B:STEP in km/h (a scan), or with --critical the range A:B searched.
    #[arg(long, allow_negative_numbers = true)]
    pub speed: String,
    /// The critical speed: the lowest in the range at which the least damping ratio falls to
    /// the threshold.
    #[arg(long)]
    pub critical: bool,
    /// The damping ratio the critical speed is defined by (0: the linear hunting speed).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub threshold: f64,
    /// With --critical: dV_crit/dp (km/h per SI unit) for every primary parameter.
    #[arg(long)]
    pub gradient: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Also draw the scan (with --critical: the range in 64 steps) as an SVG figure, written
    /// atomically: the root locus coloured by speed, and the least damping ratio against speed
    /// with the threshold and the critical speed.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

impl StabilityArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let loaded = Loaded::new(&self.model)?;
        let overrides = loaded.overrides();
        if overrides
            .iter()
            .any(|(n, _)| *n == model_frontend::ir::SPEED)
        {
            return Err(CliError::usage(
                "--set speed: the stability command takes its speeds from --speed",
            ));
        }
        if self.gradient && !self.critical {
            return Err(CliError::usage("--gradient needs --critical"));
        }
        if let Some(p) = &self.plot {
            self.check_plot(p)?;
        }
        let model = loaded.get();
        let (text, figure) = if self.critical {
            let (a, b) = range(&self.speed)?;
            let text = self.critical_text(model, &overrides, (a, b))?;
            let figure = match &self.plot {
                Some(_) => {
                    let n = BRACKET_SAMPLES;
                    let speeds: Vec<f64> = (0..=n)
                        .map(|k| kmh(a + (b - a) * k as f64 / n as f64))
                        .collect();
                    let points = scan(model, &overrides, &speeds)?;
                    Some(self.figure(model, &overrides, &points)?)
                }
                None => None,
            };
            (text, figure)
        } else {
            let speeds = spec::steps(&self.speed)?;
            for v in &speeds {
                spec::speed_kmh(*v)?;
            }
            let si: Vec<f64> = speeds.iter().map(|v| kmh(*v)).collect();
            let points = scan(model, &overrides, &si)?;
            let figure = match &self.plot {
                Some(_) => Some(self.figure(model, &overrides, &points)?),
                None => None,
            };
            (self.scan_text(model, &points, &speeds), figure)
        };
        // Both rendered before either is written; the figure first, replaced atomically.
        if let (Some(p), Some(svg)) = (&self.plot, &figure) {
            emit(Some(p), svg)?;
        }
        super::loaded::write_out(self.out.as_deref(), &text)
    }

    /// `--plot`: a directory is refused, and so are another image format and `--out`'s file.
    fn check_plot(&self, p: &Path) -> Result<(), CliError> {
        if p.is_dir() {
            return Err(CliError::usage(format!(
                "--plot `{}`: a directory; give the SVG file to write, e.g. {}/stability.svg",
                p.display(),
                p.display()
            )));
        }
        if let Some(ext) = p.extension().and_then(|x| x.to_str()) {
            if !ext.eq_ignore_ascii_case("svg") {
                return Err(CliError::usage(format!(
                    "--plot `{}`: the figure is SVG; name the file .svg",
                    p.display()
                )));
            }
        }
        if self.out.as_deref() == Some(p) {
            return Err(CliError::usage("--plot and --out name the same file"));
        }
        Ok(())
    }

    /// The figure of `points`, the critical speed searched over their range.
    fn figure(
        &self,
        model: &dyn Model,
        overrides: &[(&str, f64)],
        points: &[StabilityPoint],
    ) -> Result<String, CliError> {
        let v = points.iter().map(|p| p.speed);
        let (lo, hi) = (
            v.clone().fold(f64::INFINITY, f64::min),
            v.fold(f64::NEG_INFINITY, f64::max),
        );
        let critical = if lo < hi {
            Some(critical_speed(model, overrides, (lo, hi), self.threshold)?)
        } else {
            None
        };
        let fig = StabilityFigure {
            model: &model.info().name,
            points,
            threshold: self.threshold,
            critical: critical.as_ref(),
            number: None,
        };
        render_svg(&fig).map_err(|e| CliError::failure(format!("--plot: {e}")))
    }

    fn scan_text(
        &self,
        model: &dyn Model,
        points: &[StabilityPoint],
        speeds_kmh: &[f64],
    ) -> String {
        let name = &model.info().name;
        match self.format {
            Format::Json => {
                let rows: Vec<Value> = points
                    .iter()
                    .zip(speeds_kmh)
                    .map(|(p, v)| {
                        let eig: Vec<Value> = p
                            .eigenvalues
                            .iter()
                            .map(|s| json!({"re": s.re, "im": s.im}))
                            .collect();
                        json!({"speed_kmh": v, "min_damping_ratio": p.least.damping_ratio,
                               "frequency_hz": p.least.frequency_hz, "dominant": p.least.dominant,
                               "eigenvalues": eig})
                    })
                    .collect();
                pretty(&json!({"model": name, "rows": rows}))
            }
            Format::Csv => {
                let mut t = "speed_kmh,min_damping_ratio,frequency_hz,dominant\n".to_string();
                for (p, v) in points.iter().zip(speeds_kmh) {
                    let l = &p.least;
                    let _ = writeln!(
                        t,
                        "{v},{},{},{}",
                        sig(l.damping_ratio),
                        sig(l.frequency_hz),
                        l.dominant
                    );
                }
                t
            }
            Format::Table => {
                let mut t = format!(
                    "Running stability of `{name}`: the least damped mode at each speed\n\
                     {:>12}  {:>13}  {:>14}  dominant\n",
                    "speed [km/h]", "damping ratio", "frequency [Hz]"
                );
                for (p, v) in points.iter().zip(speeds_kmh) {
                    let l = &p.least;
                    let _ = writeln!(
                        t,
                        "{v:>12}  {:>13.5}  {:>14.4}  {}{}",
                        l.damping_ratio,
                        l.frequency_hz,
                        l.dominant,
                        if l.damping_ratio < 0.0 {
                            "  (unstable)"
                        } else {
                            ""
                        }
                    );
                }
                t
            }
        }
    }

    fn critical_text(
        &self,
        model: &dyn Model,
        overrides: &[(&str, f64)],
        (a, b): (f64, f64),
    ) -> Result<String, CliError> {
        let threshold = self.threshold;
        let found = critical_speed(model, overrides, (kmh(a), kmh(b)), threshold)?;
        let info = model.info();
        let params = info.design_names();
        let gradient = match (&found, self.gradient) {
            (Critical::Crossing(c), true) => {
                let g = critical_gradient(model, overrides, c, &params)?;
                Some(g.into_iter().map(|x| 3.6 * x).collect::<Vec<f64>>())
            }
            _ => None,
        };
        let name = &info.name;
        let mut doc = json!({"model": name, "threshold": threshold, "range_kmh": [a, b]});
        let text = match &found {
            Critical::Stable => {
                doc["critical_speed_kmh"] = Value::Null;
                doc["stable"] = json!(true);
                format!(
                    "`{name}`: the least damping ratio stays above {threshold} from {a} to {b} km/h: stable over the whole range\n"
                )
            }
            Critical::UnstableFrom(v) => {
                doc["critical_speed_kmh"] = Value::Null;
                doc["stable"] = json!(false);
                doc["unstable_from_kmh"] = json!(v * 3.6);
                format!(
                    "`{name}`: the least damping ratio is at or below {threshold} already at {a} km/h: unstable over the whole range\n"
                )
            }
            Critical::Crossing(c) => {
                let v = c.speed * 3.6;
                doc["critical_speed_kmh"] = json!(v);
                doc["stable"] = json!(false);
                doc["frequency_hz"] = json!(c.root.frequency_hz);
                doc["damping_ratio"] = json!(c.root.damping_ratio);
                doc["dominant"] = json!(c.root.dominant);
                let mut t = format!(
                    "Critical speed of `{name}` (least damping ratio {threshold}): {v:.4} km/h\n\
                     mode: {:.4} Hz, dominant {}, d(zeta)/dV = {:.4e} per km/h\n\
                     found by bracketing over {a}-{b} km/h and Newton's method on the exact \
                     eigenvalue derivative ({} steps), to 1e-9 relative\n",
                    c.root.frequency_hz,
                    c.root.dominant,
                    c.dzeta_dspeed / 3.6,
                    c.iterations
                );
                if let Some(g) = &gradient {
                    let _ = writeln!(t, "dV_crit/dp [km/h per SI unit]:");
                    for (p, x) in params.iter().zip(g) {
                        let _ = writeln!(t, "  {p:<16} {x:>14.6e}");
                    }
                }
                t
            }
        };
        if let Some(g) = &gradient {
            doc["gradient"] = params
                .iter()
                .zip(g)
                .map(|(p, x)| (p.to_string(), json!(x)))
                .collect::<serde_json::Map<_, _>>()
                .into();
        }
        Ok(match self.format {
            Format::Json => pretty(&doc),
            Format::Csv => {
                let v = doc["critical_speed_kmh"].as_f64();
                let mut t = "critical_speed_kmh,frequency_hz,damping_ratio,dominant,threshold\n"
                    .to_string();
                let _ = writeln!(
                    t,
                    "{},{},{},{},{threshold}",
                    Sig(v),
                    Sig(doc["frequency_hz"].as_f64()),
                    Sig(doc["damping_ratio"].as_f64()),
                    doc["dominant"].as_str().unwrap_or("")
                );
                t
            }
            Format::Table => text,
        })
    }
}

/// `A:B` (km/h), each a valid speed, A below B.
fn range(text: &str) -> Result<(f64, f64), CliError> {
    let Some((a, b)) = text.split_once(':') else {
        return Err(CliError::usage(format!(
            "--speed `{text}`: with --critical, the range A:B in km/h, e.g. 100:400"
        )));
    };
    let (a, b) = (spec::number(a, "--speed")?, spec::number(b, "--speed")?);
    let (a, b) = (spec::speed_kmh(a)?, spec::speed_kmh(b)?);
    if a >= b {
        return Err(CliError::usage(format!(
            "--speed `{text}`: the lower speed must be below the upper"
        )));
    }
    Ok((a, b))
}

fn pretty(v: &Value) -> String {
    format!("{}\n", serde_json::to_string_pretty(v).unwrap_or_default())
}
