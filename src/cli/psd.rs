//! `railvib psd`: the acceleration PSD at every output as CSV, or a measured profile's
//! spectrum as a table `--track-file` reads.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use model_runtime::{kmh, Channel, Quantity};

use super::args::{ModelArgs, TrackArgs, WeightingArg};
use super::error::CliError;
use super::loaded::Loaded;
use super::spec;
use crate::output::sig;
use crate::request::frequencies;

/// CSV of the acceleration PSD at every output: one-sided, (m/s^2)^2/Hz, over Hz.
#[derive(Debug, Args)]
#[command(mut_arg("model", |a| a
    .required(false)
    .required_unless_present("from_profile")
    .default_value("")
    .hide_default_value(true)))]
pub struct PsdArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Speed in km/h.
    #[arg(
        long,
        allow_negative_numbers = true,
        required_unless_present = "from_profile"
    )]
    pub speed: Option<f64>,
    /// Instead of a vehicle's response: Welch's estimate of a measured profile's spectrum
    /// (the `--track-profile` format of `simulate`), written as a table `--track-file` reads.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["model", "set", "speed", "weighting", "track", "track_file", "fmax", "df"])]
    pub from_profile: Option<PathBuf>,
    /// With --from-profile: the channel whose spectrum is estimated.
    #[arg(long, value_enum, default_value_t = ChannelArg::Vertical, requires = "from_profile")]
    pub channel: ChannelArg,
    /// With --from-profile: the length of Welch's segments (m), the longest wavelength
    /// estimated; rounded to a power of two of the profile's spacing.
    #[arg(long, default_value_t = 204.8, requires = "from_profile")]
    pub segment: f64,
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

/// A track channel, as `--channel` names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ChannelArg {
    /// The vertical level.
    Vertical,
    /// The cross-level angle.
    CrossLevel,
    /// The alignment.
    Alignment,
}

impl ChannelArg {
    fn channel(self) -> Channel {
        match self {
            ChannelArg::Vertical => Channel::Vertical,
            ChannelArg::CrossLevel => Channel::CrossLevel,
            ChannelArg::Alignment => Channel::Alignment,
        }
    }
}

impl PsdArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        if let Some(path) = &self.from_profile {
            let profile = crate::request::measured_profile("--from-profile", path)?;
            let spectrum = profile.spectrum(self.channel.channel(), self.segment)?;
            let table = spectrum.table(&format!("`{}`", path.display()));
            return super::loaded::write_out(self.out.as_deref(), &table);
        }
        let (args, Some(speed)) = (&self.model, self.speed) else {
            return Err(CliError::usage(
                "psd needs --speed (or --from-profile FILE)",
            ));
        };
        let (fmax, df, track, out) = (self.fmax, self.df, &self.track, self.out.as_deref());
        let speed = spec::speed_kmh(speed)?;
        let track = track.spectrum()?;
        let freqs = frequencies(fmax, df)?;
        let l = Loaded::new(args)?.at_speed(Some(speed))?;
        let p = l.prepared()?;
        // In chunks, for the progress bar: each frequency's PSD is its own.
        let progress = super::progress::Progress::on_terminal();
        let chunk = freqs.len().div_ceil(50).max(1);
        let mut q: Vec<Vec<f64>> = Vec::new();
        for (k, part) in freqs.chunks(chunk).enumerate() {
            let rows = p.psd(&track, kmh(speed), part, Quantity::Acceleration)?;
            q.resize(rows.len(), Vec::new());
            for (all, row) in q.iter_mut().zip(rows) {
                all.extend(row);
            }
            progress.show(
                ((k + 1) * chunk).min(freqs.len()) as f64 / freqs.len() as f64,
                "psd",
            );
        }
        if let Some(w) = self.weighting.map(WeightingArg::weighting) {
            w.weigh(&freqs, &mut q);
        }
        let info = l.get().info();
        let labels: Vec<String> = (0..info.outputs.len())
            .map(|o| info.output_label(o))
            .collect();
        // (m/s^2)^2/Hz.
        let mut t = format!(
            "frequency_hz,{}\n",
            labels.join("_m2_per_s4_hz,") + "_m2_per_s4_hz"
        );
        for (k, f) in freqs.iter().enumerate() {
            let _ = write!(t, "{f}");
            for row in &q {
                let _ = write!(t, ",{}", sig(row[k]));
            }
            t.push('\n');
        }
        super::loaded::write_out(out, &t)
    }
}
