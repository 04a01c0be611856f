//! `railvib plot KIND`: a figure of any vehicle in the reproduction's style, as SVG or PNG:
//! `frf` (frequency responses), `psd` (acceleration PSDs), `rms-speed` (RMS against speed),
//! `modes` (mode shapes along the bodies) and `comfort` (N_MV along a body, classes shaded).

use std::path::{Path, PathBuf};

use crate::model_plots::{comfort_figure, frf_figure, modes_figure, psd_figure, rms_speed_figure};
use crate::request::frequencies;
use clap::{Args, ValueEnum};
use model_runtime::kmh;

use super::args::{ModelArgs, TrackArgs, WeightingArg};
use super::error::CliError;
use super::loaded::Loaded;
use super::spec;

/// A figure of the vehicle, written as SVG or PNG (by `--out`'s extension).
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// What to draw.
    #[arg(value_enum)]
    pub kind: PlotKind,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub track: TrackArgs,
    /// Speed in km/h (psd, comfort; frf: adds the whole track's response), or A:B:STEP
    /// (rms-speed, both ends included when the step divides the range).
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<String>,
    /// Highest frequency (Hz) of frf and psd.
    #[arg(long, default_value_t = 20.0, allow_negative_numbers = true)]
    pub fmax: f64,
    /// Frequency step (Hz) of frf and psd.
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub df: f64,
    /// psd and rms-speed: of the weighted acceleration; comfort: Wb's variant on z.
    #[arg(long, value_enum)]
    pub weighting: Option<WeightingArg>,
    /// modes: how many, from the lowest (at most 12).
    #[arg(long, default_value_t = 6)]
    pub count: usize,
    /// comfort: the body (default: the first output's).
    #[arg(long, value_name = "BODY")]
    pub along: Option<String>,
    /// The figure's file: `.svg`, or `.png` (16 cm at 300 dpi); replaced atomically.
    #[arg(long)]
    pub out: PathBuf,
}

/// The figures `plot` draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PlotKind {
    /// Frequency responses of every output.
    Frf,
    /// Acceleration PSD of every output.
    Psd,
    /// RMS of every output against speed.
    RmsSpeed,
    /// Mode shapes along the bodies.
    Modes,
    /// EN 12299 mean comfort N_MV along a body.
    Comfort,
}

/// The image formats, by extension.
enum Image {
    Svg,
    Png,
}

fn image(path: &Path) -> Result<Image, CliError> {
    if path.is_dir() {
        return Err(CliError::usage(format!(
            "--out `{}`: a directory; give the figure's file, e.g. {}/figure.svg",
            path.display(),
            path.display()
        )));
    }
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
    {
        Some(e) if e == "svg" => Ok(Image::Svg),
        Some(e) if e == "png" => Ok(Image::Png),
        _ => Err(CliError::usage(format!(
            "--out `{}`: name the figure .svg or .png",
            path.display()
        ))),
    }
}

impl PlotArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let format = image(&self.out)?;
        let needs_speed = |what: &str| {
            self.speed
                .as_deref()
                .ok_or_else(|| CliError::usage(format!("plot {what} needs --speed KMH")))
        };
        let one_speed = |what: &str| -> Result<f64, CliError> {
            let s = needs_speed(what)?;
            let v = spec::number(s, "--speed")
                .map_err(|_| CliError::usage(format!("plot {what}: --speed is one speed, KMH")))?;
            Ok(spec::speed_kmh(v)?)
        };
        let track = self.track.spectrum()?;
        let name = match self.track.track_file.as_slice() {
            [] => self.track.track.clone(),
            files => files.join(", "),
        };
        let weighting = self.weighting.map(WeightingArg::weighting);
        let figure = match self.kind {
            PlotKind::Frf => {
                let speed = self.speed.as_ref().map(|_| one_speed("frf")).transpose()?;
                let l = Loaded::new(&self.model)?.at_speed(speed)?;
                let freqs = frequencies(self.fmax, self.df)?;
                frf_figure(&l.prepared()?, &freqs, speed.map(kmh))?
            }
            PlotKind::Psd => {
                let speed = one_speed("psd")?;
                let l = Loaded::new(&self.model)?.at_speed(Some(speed))?;
                let freqs = frequencies(self.fmax, self.df)?;
                psd_figure(
                    &l.prepared()?,
                    (&track, &name),
                    kmh(speed),
                    &freqs,
                    weighting,
                )?
            }
            PlotKind::RmsSpeed => {
                let speeds = spec::steps(needs_speed("rms-speed")?)?;
                let speeds: Vec<f64> = speeds
                    .into_iter()
                    .map(|v| spec::speed_kmh(v).map(kmh))
                    .collect::<Result<_, _>>()?;
                let l = Loaded::checked(&self.model)?;
                let opts = model_runtime::RmsOptions {
                    weighting,
                    ..Default::default()
                };
                rms_speed_figure(l.get(), &l.overrides(), &speeds, &track, &opts)?
            }
            PlotKind::Modes => {
                let speed = self
                    .speed
                    .as_ref()
                    .map(|_| one_speed("modes"))
                    .transpose()?;
                let l = Loaded::new(&self.model)?.at_speed(speed)?;
                modes_figure(&l.prepared()?, self.count)?
            }
            PlotKind::Comfort => {
                let speed = one_speed("comfort")?;
                let l = Loaded::new(&self.model)?.at_speed(Some(speed))?;
                let vertical = crate::json::floor_vertical_weighting(
                    weighting.unwrap_or(model_runtime::Weighting::WbEn12299),
                );
                let body = self.along.as_deref();
                comfort_figure(&l.prepared()?, body, (&track, &name), kmh(speed), vertical)?
            }
        };
        let svg = crate::model_plots::svg(&figure)
            .map_err(|e| CliError::failure(format!("the figure: {e}")))?;
        let bytes = match format {
            Image::Svg => svg.into_bytes(),
            Image::Png => super::png::rasterise(&svg)
                .map_err(|e| CliError::failure(format!("the PNG: {e}")))?,
        };
        crate::output::write_file(&self.out, &bytes)?;
        eprintln!("wrote {}", self.out.display());
        Ok(())
    }
}
