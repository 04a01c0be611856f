//! `railvib frf`: frequency response functions of every output, per input column and, at a
//! running speed, to the whole track of each channel (the wheels' delays included):
//! magnitude and phase, as CSV or JSON.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use model_runtime::transmissibility::{frequency_response, FrequencyResponse};
use model_runtime::{kmh, ModelInfo, Quantity};
use nalgebra::Complex;

type Complex64 = Complex<f64>;
use serde_json::json;

use super::args::ModelArgs;
use super::error::CliError;
use super::loaded::Loaded;
use super::spec;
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

/// The unit of a response to an input in `unit` (`m` or `rad`).
fn unit(quantity: Quantity, input: &str) -> String {
    match quantity {
        Quantity::Displacement => format!("m/{input}"),
        Quantity::Acceleration => format!("m/s^2/{input}"),
    }
}

/// Every response's name and series: `OUTPUT/INPUT` per input, `OUTPUT/track` (or
/// `OUTPUT/track:CHANNEL` beside the vertical one) for the whole track.
fn series<'r>(
    info: &ModelInfo,
    r: &'r FrequencyResponse,
) -> Vec<(String, String, &'r [Complex64])> {
    let mut out = Vec::new();
    for o in 0..info.outputs.len() {
        let name = info.output_label(o);
        for (j, input) in info.inputs.iter().enumerate() {
            let u = unit(r.quantity, info.channels[j].unit());
            out.push((format!("{name}/{input}"), u, r.per_input[o][j].as_slice()));
        }
        for (c, total) in &r.total {
            let track = match c {
                model_frontend::Channel::Vertical => "track".to_string(),
                c => format!("track:{}", c.name()),
            };
            let u = unit(r.quantity, c.unit());
            out.push((format!("{name}/{track}"), u, total[o].as_slice()));
        }
    }
    out
}

fn csv(info: &ModelInfo, r: &FrequencyResponse) -> String {
    let all = series(info, r);
    let mut t = "frequency_hz".to_string();
    for (name, u, _) in &all {
        let u = u.replace('/', "_per_").replace('^', "");
        let _ = write!(t, ",{name}:magnitude_{u},{name}:phase_deg");
    }
    t.push('\n');
    for (k, f) in r.freqs_hz.iter().enumerate() {
        let _ = write!(t, "{f}");
        for (_, _, s) in &all {
            let _ = write!(t, ",{:e},{}", s[k].norm(), s[k].arg().to_degrees());
        }
        t.push('\n');
    }
    t
}

fn json(info: &ModelInfo, r: &FrequencyResponse, speed: Option<f64>) -> String {
    let mut outputs = serde_json::Map::new();
    for (name, u, s) in series(info, r) {
        let (output, of) = name.split_once('/').unwrap_or((&name, ""));
        let entry = outputs
            .entry(output.to_string())
            .or_insert_with(|| json!({}));
        entry[of] = json!({
            "unit": u,
            "magnitude": s.iter().map(|z| z.norm()).collect::<Vec<_>>(),
            "phase_deg": s.iter().map(|z| z.arg().to_degrees()).collect::<Vec<_>>(),
        });
    }
    let quantity = match r.quantity {
        Quantity::Displacement => "displacement",
        Quantity::Acceleration => "acceleration",
    };
    let doc = json!({"model": info.name, "speed_kmh": speed, "quantity": quantity,
        "frequency_hz": r.freqs_hz, "outputs": outputs});
    format!(
        "{}\n",
        serde_json::to_string_pretty(&doc).unwrap_or_default()
    )
}
