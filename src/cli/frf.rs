//! `railvib frf`: frequency response functions of every output, per input column and, at a
//! running speed, to the whole track of each channel (the wheels' delays included):
//! magnitude and phase, as CSV or JSON (the responses named by the library's [`crate::frf`]).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use model_runtime::transmissibility::{frequency_response, FrequencyResponse};
use model_runtime::{kmh, ModelInfo, Quantity};

use super::args::ModelArgs;
use super::error::CliError;
use super::loaded::Loaded;
use super::spec;
use crate::frf::{frf_json, responses};
use crate::output::sig;
use crate::request::frequencies;

/// Frequency responses of every output: per input and, at a speed, to the whole track.
#[derive(Debug, Args)]
pub struct FrfArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Speed in km/h: adds the response to the whole track (every wheel's input delayed).
    #[arg(long, allow_negative_numbers = true, value_name = "KMH")]
    pub speed: Option<f64>,
    /// Highest frequency (Hz), included.
    #[arg(long, default_value_t = 20.0, allow_negative_numbers = true)]
    pub fmax: f64,
    /// Frequency step (Hz).
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub df: f64,
    /// Displacement per input (a transmissibility) or acceleration per input.
    #[arg(long, value_enum, default_value_t = QuantityArg::Displacement)]
    pub quantity: QuantityArg,
    /// Output format.
    #[arg(long, value_enum, default_value_t = FrfFormat::Csv)]
    pub format: FrfFormat,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `--quantity`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum QuantityArg {
    /// The output's displacement per unit input (m/m; m/rad for cross-level).
    Displacement,
    /// The output's acceleration per unit input ((m/s²)/m).
    Acceleration,
}

/// The formats `frf` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FrfFormat {
    /// A column of magnitudes and one of phases per response.
    Csv,
    /// `{"model", "quantity", "frequency_hz", "outputs": {..}}`.
    Json,
}

impl FrfArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let speed = self.speed.map(spec::speed_kmh).transpose()?;
        let freqs = frequencies(self.fmax, self.df)?;
        let l = Loaded::new(&self.model)?.at_speed(speed)?;
        let p = l.prepared()?;
        let quantity = match self.quantity {
            QuantityArg::Displacement => Quantity::Displacement,
            QuantityArg::Acceleration => Quantity::Acceleration,
        };
        let r = frequency_response(&p, &freqs, quantity, speed.map(kmh))?;
        let info = l.get().info();
        let text = match self.format {
            FrfFormat::Csv => csv(info, &r),
            FrfFormat::Json => json(info, &r, speed),
        };
        super::loaded::write_out(self.out.as_deref(), &text)
    }
}

fn csv(info: &ModelInfo, r: &FrequencyResponse) -> String {
    let all = responses(info, r);
    let mut t = "frequency_hz".to_string();
    for s in &all {
        let (name, u) = (format!("{}/{}", s.output, s.of), &s.unit);
        let u = u.replace('/', "_per_").replace('^', "");
        let _ = write!(t, ",{name}:magnitude_{u},{name}:phase_deg");
    }
    t.push('\n');
    for (k, f) in r.freqs_hz.iter().enumerate() {
        let _ = write!(t, "{f}");
        for s in &all {
            let z = s.values[k];
            let _ = write!(t, ",{},{}", sig(z.norm()), sig(z.arg().to_degrees()));
        }
        t.push('\n');
    }
    t
}

fn json(info: &ModelInfo, r: &FrequencyResponse, speed: Option<f64>) -> String {
    let doc = frf_json(info, r, speed);
    format!(
        "{}\n",
        serde_json::to_string_pretty(&doc).unwrap_or_default()
    )
}
