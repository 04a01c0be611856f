//! `railvib optimize`: the parameter values in a box that minimise an RMS. One parameter
//! (`--param NAME --range A:B`, the original form and JSON): grid and golden section. Several
//! (`--param NAME=A:B`, repeatable): exact gradients and a projected quasi-Newton method from
//! the best points of a coarse grid, at one output or the largest, at one speed or over a
//! range (largest or mean); or N_MV at a floor point or the worst (`--objective n_mv`), or the
//! critical speed (`--objective critical_speed`).

use std::fmt::Write as _;

use clap::{Args, ValueEnum};
use model_runtime::kmh;
use model_runtime::optimize::comfort_target::ComfortTarget;
use model_runtime::optimize::design::{Aggregate, Design, DesignOptimum, Target};
use model_runtime::optimize::margin::{CriticalSearch, StabilityMargin};
use model_runtime::optimize::minimise;
use serde_json::json;

use super::args::{AnalysisArgs, Format, WeightingArg};
use super::error::CliError;
use super::loaded::{print, Loaded};
use super::progress::Progress;
use super::spec;
use crate::output::sig;

/// The parameter values in a box that minimise an RMS at one output or the largest over them.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    #[command(flatten)]
    pub setup: AnalysisArgs,
    /// A design parameter and its bounds, NAME=A:B (repeatable); or, with --range, the one
    /// parameter's NAME.
    #[arg(long, value_name = "NAME=A:B", required = true)]
    pub param: Vec<String>,
    /// The range A:B of a single --param NAME (the one-parameter form).
    #[arg(long)]
    pub range: Option<String>,
    /// The output whose RMS is minimised, or `max`: the largest over the outputs; with
    /// `--objective n_mv`, the floor point (as `comfort` names it) or `max`: the worst.
    #[arg(long)]
    pub output: Option<String>,
    /// With `--objective n_mv --output max`: the worst of this body's floor points only.
    #[arg(long, value_name = "BODY")]
    pub along: Option<String>,
    /// Speed in km/h, or a range A:B:STEP (km/h) combined by --aggregate; with
    /// `--objective critical_speed`, the range A:B searched.
    #[arg(long, allow_negative_numbers = true)]
    pub speed: String,
    /// What is optimised: the RMS (minimised), EN 12299's N_MV (minimised, exact
    /// percentiles), or the critical speed (maximised; a model on wheelsets).
    #[arg(long, value_enum, default_value_t = ObjectiveArg::Rms)]
    pub objective: ObjectiveArg,
    /// A stability margin the optimum must meet: "critical_speed >= KMH".
    #[arg(long)]
    pub constraint: Option<String>,
    /// The least damping ratio that defines the critical speed (0: the hunting speed).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub threshold: f64,
    /// How the speeds of a range combine: the largest (worst speed) or the mean.
    #[arg(long, value_enum, default_value_t = AggregateArg::Max)]
    pub aggregate: AggregateArg,
    /// Minimise the frequency-weighted RMS (as in `comfort`); with `--objective n_mv`, Wb's
    /// variant on z (wb-en12299, the default, or wb-iso8041).
    #[arg(long, value_enum)]
    pub weighting: Option<WeightingArg>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `--objective`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ObjectiveArg {
    /// The RMS at `--output`, minimised.
    Rms,
    /// The critical speed, maximised.
    #[value(name = "critical_speed")]
    CriticalSpeed,
    /// EN 12299's mean comfort N_MV at `--output` (a floor point, or `max`), minimised.
    #[value(name = "n_mv")]
    NMv,
}

/// `--aggregate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AggregateArg {
    /// The largest over the speeds.
    Max,
    /// The mean over the speeds.
    Mean,
}

impl OptimizeArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let rms = self.objective == ObjectiveArg::Rms;
        let comfort = self.objective == ObjectiveArg::NMv;
        if rms && self.output.is_none() {
            return Err(CliError::usage(
                "--output NAME (or max) names the RMS minimised; or give --objective critical_speed",
            ));
        }
        if comfort && self.output.is_none() {
            return Err(CliError::usage(
                "--objective n_mv needs --output POINT (a floor point) or --output max (the worst)",
            ));
        }
        if self.along.is_some() && !(comfort && self.output.as_deref() == Some("max")) {
            return Err(CliError::usage(
                "--along BODY goes with --objective n_mv --output max (the worst of its points)",
            ));
        }
        if comfort && self.range.is_some() {
            return Err(CliError::usage(
                "--objective n_mv needs the --param NAME=A:B form",
            ));
        }
        if !rms && !comfort && self.output.is_some() {
            return Err(CliError::usage(
                "--output with --objective critical_speed: the critical speed has no output",
            ));
        }
        if (!rms || self.constraint.is_some()) && self.range.is_some() {
            return Err(CliError::usage(
                "--objective critical_speed and --constraint need the --param NAME=A:B form",
            ));
        }
        match &self.range {
            Some(range) => self.run_one(range),
            None => self.run_design(),
        }
    }

    /// The one-parameter form: `--param NAME --range A:B --output NAME --speed KMH`.
    fn run_one(&self, range: &str) -> Result<(), CliError> {
        let [param] = &self.param[..] else {
            return Err(CliError::usage(
                "--range goes with a single --param NAME; for several give --param NAME=A:B each",
            ));
        };
        if param.contains('=') {
            return Err(CliError::usage(format!(
                "--param `{param}` with --range: give the name alone (or drop --range)"
            )));
        }
        let output = self.output.as_deref().unwrap_or_default();
        if self.weighting.is_some() || output == "max" {
            return Err(CliError::usage(
                "--weighting and --output max need the --param NAME=A:B form",
            ));
        }
        let speed = spec::number(&self.speed, "--speed")
            .map_err(|_| CliError::usage("--range goes with one --speed KMH, not a range"))?;
        let speed = spec::speed_kmh(speed)?;
        let (track, format) = (self.setup.track.spectrum()?, self.format);
        let range = spec::range(range)?;
        let l = Loaded::checked(&self.setup.model)?;
        let info = l.get().info();
        info.output_index(output)?;
        check_primary(info, param)?;
        let o = minimise(
            l.get(),
            &l.overrides(),
            param,
            range,
            output,
            kmh(speed),
            &track,
            &self.setup.options(),
        )?;
        let text = match format {
            Format::Json => format!("{}\n", serde_json::to_string_pretty(&json!({"param": param, "optimum": o.value, "rms": o.rms})).unwrap_or_default()),
            Format::Csv => format!("param,optimum,rms_m_s2\n{param},{},{}\n", sig(o.value), sig(o.rms)),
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

    /// The several-parameter form.
    fn run_design(&self) -> Result<(), CliError> {
        let params = self
            .param
            .iter()
            .map(|p| bounded(p))
            .collect::<Result<Vec<_>, _>>()?;
        let critical = self.objective == ObjectiveArg::CriticalSpeed;
        let comfort = self.objective == ObjectiveArg::NMv;
        let search = if critical {
            let (a, b) = spec::range(&self.speed)?;
            let (a, b) = (spec::speed_kmh(a)?, spec::speed_kmh(b)?);
            Some(CriticalSearch {
                range: (kmh(a), kmh(b)),
                threshold: self.threshold,
            })
        } else {
            None
        };
        let speeds = if critical {
            Vec::new()
        } else {
            speeds(&self.speed)?
        };
        let margin = self
            .constraint
            .as_deref()
            .map(|c| {
                crate::request::stability_margin(c)
                    .map(|v| StabilityMargin::at_least(kmh(v), self.threshold))
            })
            .transpose()?;
        let track = self.setup.track.spectrum()?;
        let l = Loaded::checked(&self.setup.model)?;
        let info = l.get().info();
        for (k, (name, _, _)) in params.iter().enumerate() {
            check_primary(info, name)?;
            if params[..k].iter().any(|(n, _, _)| n == name) {
                return Err(CliError::usage(format!("--param `{name}` is given twice")));
            }
            if l.overrides().iter().any(|(n, _)| n == name) {
                return Err(CliError::usage(format!(
                    "`{name}` is both a --param and a --set: it is either varied or held"
                )));
            }
        }
        let target = match (search, self.output.as_deref()) {
            (Some(search), _) => Target::CriticalSpeed(search),
            (None, output) if self.objective == ObjectiveArg::NMv => {
                Target::MeanComfort(ComfortTarget {
                    point: output.filter(|o| *o != "max").map(str::to_string),
                    body: self.along.clone(),
                    vertical: self.comfort_weighting()?,
                })
            }
            (None, Some("max")) => Target::Max,
            (None, output) => {
                let output = output.unwrap_or_default();
                info.output_index(output)?;
                Target::Output(output.to_string())
            }
        };
        let design = Design {
            model: l.get(),
            base: l
                .overrides()
                .iter()
                .map(|(n, v)| (n.to_string(), *v))
                .collect(),
            params,
            target,
            speeds: speeds.iter().map(|&v| kmh(v)).collect(),
            aggregate: match self.aggregate {
                AggregateArg::Max => Aggregate::Max,
                AggregateArg::Mean => Aggregate::Mean,
            },
            track: &track,
            opts: model_runtime::RmsOptions {
                weighting: self
                    .weighting
                    .filter(|_| !comfort)
                    .map(WeightingArg::weighting),
                ..self.setup.options()
            },
            margin,
        };
        let progress = Progress::on_terminal();
        let o = design.optimise(&|f| progress.show(f, "optimize"))?;
        let text = match self.format {
            Format::Json => {
                let mut optimum = serde_json::Map::new();
                for (n, v) in &o.optimum {
                    optimum.insert(n.clone(), json!(v));
                }
                let mut doc = json!({"model": info.name, "output": self.output,
                    "objective_kind": objective_name(self.objective),
                    "speeds_kmh": speeds, "aggregate": aggregate_name(self.aggregate),
                    "weighting": match &design.target {
                        Target::MeanComfort(c) => Some(c.vertical.name()),
                        _ => self.weighting.map(|w| w.weighting().name()),
                    },
                    "optimum": optimum, "objective": o.objective,
                    "evaluations": o.evaluations, "converged": o.converged,
                    "gradient_method": o.gradient_method.name()});
                if critical || margin.is_some() {
                    doc["critical_speed_kmh"] = json!(o.critical_speed.map(|v| v * 3.6));
                    doc["threshold"] = json!(self.threshold);
                }
                if let Some(m) = &margin {
                    doc["constraint"] = json!({"critical_speed_kmh_at_least": m.min_speed * 3.6});
                    doc["margin_met"] = json!(o.margin_met);
                }
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&doc).unwrap_or_default()
                )
            }
            Format::Csv => {
                let mut t = "param,optimum,at_bound\n".to_string();
                for ((n, v), b) in o.optimum.iter().zip(&o.at_bound) {
                    let _ = writeln!(t, "{n},{},{b}", sig(*v));
                }
                t
            }
            Format::Table => self.table(&info.name, &speeds, &o),
        };
        print(&text)
    }

    /// Wb's variant on z for `--objective n_mv`.
    fn comfort_weighting(&self) -> Result<model_runtime::Weighting, CliError> {
        match self.weighting {
            None | Some(WeightingArg::WbEn12299) => Ok(model_runtime::Weighting::WbEn12299),
            Some(WeightingArg::WbIso8041) => Ok(model_runtime::Weighting::WbIso8041),
            Some(_) => Err(CliError::usage(
                "--objective n_mv weights z by Wb (x and y by Wd): --weighting wb-en12299 or \
                 wb-iso8041",
            )),
        }
    }

    fn table(&self, model: &str, speeds: &[f64], o: &DesignOptimum) -> String {
        if self.objective == ObjectiveArg::CriticalSpeed {
            let mut t = format!(
                "maximising the critical speed of `{model}` (least damping ratio {}) over {} km/h:\n",
                self.threshold, self.speed
            );
            for ((n, v), b) in o.optimum.iter().zip(&o.at_bound) {
                let bound = if *b { "  (at a bound)" } else { "" };
                let _ = writeln!(t, "  {n:<12} = {v:.6e}{bound}");
            }
            let _ = match o.critical_speed {
                Some(v) => writeln!(
                    t,
                    "critical speed {:.4} km/h after {} evaluations ({}; exact gradients)",
                    v * 3.6,
                    o.evaluations,
                    if o.converged {
                        "converged"
                    } else {
                        "NOT converged"
                    }
                ),
                None => writeln!(t, "stable over the whole range at the optimum"),
            };
            return t;
        }
        let comfort = self.objective == ObjectiveArg::NMv;
        let what = match self.weighting {
            _ if comfort => "N_MV (EN 12299, exact percentiles)".to_string(),
            Some(w) => format!("{}-weighted RMS", w.weighting().name()),
            None => "RMS".to_string(),
        };
        let output = self.output.as_deref().unwrap_or_default();
        let at = match (output, &self.along) {
            ("max", Some(body)) => format!("the worst floor point of `{body}`"),
            ("max", None) if comfort => "the worst floor point".to_string(),
            ("max", None) => "the largest over the outputs".to_string(),
            _ => format!("`{output}`"),
        };
        let over = match speeds {
            [v] => format!("at {v} km/h"),
            _ => format!(
                "the {} over {}-{} km/h ({} speeds)",
                aggregate_name(self.aggregate),
                speeds[0],
                speeds[speeds.len() - 1],
                speeds.len()
            ),
        };
        let mut t = format!("minimising the {what} at {at} of `{model}`, {over}:\n");
        if let (Some(c), Some(met)) = (&self.constraint, o.margin_met) {
            let _ = writeln!(
                t,
                "subject to {c} (least damping ratio {}): {}",
                self.threshold,
                match (met, o.critical_speed) {
                    (true, Some(v)) => format!("met, critical speed {:.4} km/h", v * 3.6),
                    (true, None) => "met, stable over the search".to_string(),
                    (false, Some(v)) => format!("NOT met, critical speed {:.4} km/h", v * 3.6),
                    (false, None) => "NOT met".to_string(),
                }
            );
        }
        for ((n, v), b) in o.optimum.iter().zip(&o.at_bound) {
            let bound = if *b {
                "  (at a bound: the optimum may lie beyond)"
            } else {
                ""
            };
            let _ = writeln!(t, "  {n:<12} = {v:.6e}{bound}");
        }
        let _ = writeln!(
            t,
            "objective {:.6}{} after {} evaluations ({}; gradients {})",
            o.objective,
            if comfort { "" } else { " m/s^2" },
            o.evaluations,
            if o.converged {
                "converged"
            } else {
                "NOT converged: the tolerance was not met"
            },
            match o.gradient_method {
                _ if comfort => "exact, through the percentiles' law",
                model_runtime::RmsMethod::Exact => "exact, by residues",
                _ => "by quadrature",
            }
        );
        t
    }
}

fn objective_name(o: ObjectiveArg) -> &'static str {
    match o {
        ObjectiveArg::Rms => "rms",
        ObjectiveArg::CriticalSpeed => "critical_speed",
        ObjectiveArg::NMv => "n_mv",
    }
}

fn aggregate_name(a: AggregateArg) -> &'static str {
    match a {
        AggregateArg::Max => "max",
        AggregateArg::Mean => "mean",
    }
}

/// `NAME=A:B`.
fn bounded(text: &str) -> Result<(String, f64, f64), CliError> {
    let Some((name, range)) = text.split_once('=') else {
        return Err(CliError::usage(format!(
            "--param `{text}`: expected NAME=A:B (bounds), or NAME with --range A:B"
        )));
    };
    let (lo, hi) = spec::range(range)?;
    Ok((name.trim().to_string(), lo, hi))
}

/// `KMH` or `A:B:STEP`, each speed checked.
fn speeds(text: &str) -> Result<Vec<f64>, CliError> {
    let speeds = if text.contains(':') {
        spec::steps(text)?
    } else {
        vec![spec::number(text, "--speed")?]
    };
    Ok(speeds
        .into_iter()
        .map(spec::speed_kmh)
        .collect::<Result<_, _>>()?)
}

fn check_primary(info: &model_runtime::ModelInfo, param: &str) -> Result<(), CliError> {
    if param == model_frontend::ir::SPEED {
        return Err(CliError::usage(
            "--param speed: the running speed is not a design parameter (it moves the track \
             as well); give the speeds with --speed",
        ));
    }
    if info.primary_names().contains(&param) {
        return Ok(());
    }
    Err(CliError::usage(format!(
        "--param `{param}`: not a primary parameter of `{}`; valid: {}",
        info.name,
        info.primary_names().join(", ")
    )))
}
