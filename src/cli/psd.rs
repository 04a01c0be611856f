//! `railvib psd`: the acceleration PSD at every output as CSV.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use model_runtime::{kmh, Quantity};

use super::args::{ModelArgs, TrackArgs, WeightingArg};
use super::error::CliError;
use super::loaded::Loaded;
use super::spec;
use crate::request::frequencies;

/// CSV of the acceleration PSD at every output: one-sided, (m/s^2)^2/Hz, over Hz.
#[derive(Debug, Args)]
pub struct PsdArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Speed in km/h.
    #[arg(long, allow_negative_numbers = true)]
    pub speed: f64,
    /// Highest frequency (Hz).
    #[arg(long, default_value_t = 20.0, allow_negative_numbers = true)]
    pub fmax: f64,
    /// Frequency step (Hz).
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub df: f64,
    #[command(flatten)]
    pub track: TrackArgs,
    /// The PSD of the frequency-weighted acceleration: `|W(f)|²` times it (as in `comfort`).
    #[arg(long, value_enum)]
    pub weighting: Option<WeightingArg>,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

impl PsdArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let (args, speed, fmax, df, track, out) = (
            &self.model,
            self.speed,
            self.fmax,
            self.df,
            &self.track,
            self.out.as_deref(),
        );
        let speed = spec::speed_kmh(speed)?;
        let track = track.spectrum()?;
        let freqs = frequencies(fmax, df)?;
        let l = Loaded::new(args)?.at_speed(Some(speed))?;
        let p = l.prepared()?;
        let mut q = p.psd(&track, kmh(speed), &freqs, Quantity::Acceleration)?;
        if let Some(w) = self.weighting.map(WeightingArg::weighting) {
            w.weigh(&freqs, &mut q);
        }
        let info = l.get().info();
        let labels: Vec<String> = (0..info.outputs.len())
            .map(|o| info.output_label(o))
            .collect();
        let mut t = format!("frequency_hz,{}\n", labels.join(","));
        for (k, f) in freqs.iter().enumerate() {
            let _ = write!(t, "{f}");
            for row in &q {
                let _ = write!(t, ",{:e}", row[k]);
            }
            t.push('\n');
        }
        super::loaded::write_out(out, &t)
    }
}
