//! `railvib optimize`: the value of one parameter that minimises the RMS at one output.

use clap::Args;
use model_runtime::kmh;
use model_runtime::optimize::minimise;
use serde_json::json;

use super::args::{AnalysisArgs, Format};
use super::error::CliError;
use super::loaded::{print, Loaded};
use super::spec;

/// The value of one parameter in a range that minimises the RMS at one output.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    #[command(flatten)]
    pub setup: AnalysisArgs,
    /// The parameter to vary.
    #[arg(long)]
    pub param: String,
    /// Its range A:B.
    #[arg(long)]
    pub range: String,
    /// The output whose RMS is minimised.
    #[arg(long)]
    pub output: String,
    /// Speed in km/h.
    #[arg(long, allow_negative_numbers = true)]
    pub speed: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

impl OptimizeArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let (args, param, range, output, speed, track, method, format) = (
            &self.setup.model,
            self.param.as_str(),
            self.range.as_str(),
            self.output.as_str(),
            self.speed,
            &self.setup.track,
            self.setup.method,
            self.format,
        );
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
}
