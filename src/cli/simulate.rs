//! `railvib simulate`: a time-domain run on a seeded track realisation or a measured profile.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;

use model_runtime::kmh;
use model_runtime::timedomain::{history_comfort, SimulationOptions};
use serde_json::json;

use super::args::{Format, ModelArgs, TrackArgs};
use super::error::CliError;
use super::loaded::{print, Loaded};
use super::spec;
use crate::output::{sig, Sig};

/// Time-domain simulation on a seeded random track or a measured profile: RMS summary and
/// time histories (CSV).
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Speed in km/h.
    #[arg(long, allow_negative_numbers = true)]
    pub speed: f64,
    /// Length of track recorded (m), after a 20 s run-in; on a measured profile, from its
    /// first row (default: all of it), with no run-in.
    #[arg(
        long,
        allow_negative_numbers = true,
        required_unless_present = "track_profile"
    )]
    pub length: Option<f64>,
    /// Seed of the track realisation.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    #[command(flatten)]
    pub track: TrackArgs,
    /// A measured profile instead of a random track: header `distance [m]`, then `level
    /// [mm]` (or `left [mm]` and `right [mm]`, the rails), `cross-level [mrad]`, `alignment
    /// [mm]` (m, cm, mm; rad, mrad); rows of numbers separated by commas or spaces. The
    /// vehicle starts on level track at the first row.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["seed", "track", "track_file"])]
    pub track_profile: Option<PathBuf>,
    /// Time step (s) of the Newmark integration.
    #[arg(long, default_value_t = 1e-3)]
    pub dt: f64,
    /// Samples per second written to --out (the integration step is kept for the RMS).
    #[arg(long, default_value_t = 200.0)]
    pub sample_rate: f64,
    /// Write the time histories (t, track under each input, output accelerations) here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Output format of the summary.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

impl SimulateArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let r = self;
        let speed = spec::speed_kmh(r.speed)?;
        if !(r.dt.is_finite() && r.dt > 0.0 && r.dt <= 0.01) {
            return Err(CliError::usage(format!(
                "--dt {}: a time step in seconds, 0 < dt <= 0.01",
                r.dt
            )));
        }
        if !(r.sample_rate.is_finite() && r.sample_rate > 0.0 && r.sample_rate <= 1.0 / r.dt) {
            return Err(CliError::usage(format!(
                "--sample-rate {}: between 0 and 1/dt = {} per second",
                r.sample_rate,
                1.0 / r.dt
            )));
        }
        let loaded = Loaded::new(&r.model)?.at_speed(Some(speed))?;
        let (model, overrides) = (loaded.get(), loaded.overrides());
        let v = kmh(speed);
        let (sim, length, track) = match &r.track_profile {
            Some(path) => {
                let profile = crate::request::measured_profile("--track-profile", path)?;
                let (a, b) = profile.extent();
                let length = r.length.unwrap_or(b - a);
                crate::request::track_length(length)?;
                if r.out.is_some() {
                    check_csv_size(r, v, length, model.info())?;
                }
                let sim = model.simulate_measured(&overrides, &profile, v, Some(length), r.dt)?;
                (sim, length, profile.describe())
            }
            None => {
                let track = r.track.spectrum()?;
                let length = r.length.unwrap_or_default();
                crate::request::track_length(length)?;
                let mut opts = SimulationOptions {
                    dt: r.dt,
                    ..Default::default()
                };
                opts.profile.seed = r.seed;
                if r.out.is_some() {
                    check_csv_size(r, v, length, model.info())?;
                }
                let sim = model.simulate(&overrides, &track, v, length, &opts)?;
                let info = model.info();
                let what = model_runtime::system::channels::describe(&track, &info.channels);
                (sim, length, format!("{what} (seed {})", r.seed))
            }
        };
        let info = model.info();
        if let Some(path) = &r.out {
            let every = ((1.0 / r.sample_rate) / r.dt).round().max(1.0) as usize;
            let mut t = "time_s".to_string();
            for (i, c) in info.inputs.iter().zip(&info.channels) {
                let _ = write!(t, ",{i}_{}", c.unit());
            }
            for o in 0..info.outputs.len() {
                let _ = write!(t, ",{}_m_s2", info.output_label(o));
            }
            t.push('\n');
            let steps = sim.acceleration.first().map_or(0, Vec::len);
            for k in (0..steps).step_by(every) {
                let _ = write!(t, "{}", (k as f64 * sim.dt * 1e9).round() / 1e9);
                for series in sim.inputs.iter().chain(&sim.acceleration) {
                    let _ = write!(t, ",{}", sig(series[k]));
                }
                t.push('\n');
            }
            super::loaded::write_out(Some(path.as_path()), &t)?;
        }
        let comfort = history_comfort(&sim.acceleration, sim.dt);
        let text = match r.format {
            Format::Json => {
                let (mut m, mut wm, mut nm) = (
                    serde_json::Map::new(),
                    serde_json::Map::new(),
                    serde_json::Map::new(),
                );
                for (o, c) in info.outputs.iter().zip(&comfort) {
                    let (v, w, n) = (c.rms, c.weighted_rms, c.n_mv);
                    m.insert(o.clone(), json!(v));
                    wm.insert(o.clone(), json!(w));
                    nm.insert(o.clone(), json!(n));
                }
                let seed = r.track_profile.is_none().then_some(r.seed);
                let doc = json!({"model": info.name, "speed_kmh": speed, "rms": m, "seed": seed,
                                 "length_m": length, "dt_s": r.dt, "track": track,
                                 "weighted_rms": wm, "n_mv": nm});
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&doc).unwrap_or_default()
                )
            }
            Format::Csv => {
                let mut t = "output,rms_m_s2,weighted_rms_m_s2,n_mv\n".to_string();
                for (o, c) in info.outputs.iter().zip(&comfort) {
                    let (v, w, n) = (c.rms, c.weighted_rms, c.n_mv);
                    let _ = writeln!(t, "{o},{},{},{}", sig(v), sig(w), Sig(n));
                }
                t
            }
            Format::Table => {
                let mut t = format!(
                    "Simulated RMS acceleration of `{}` at {speed} km/h over {length} m (dt {} s) on {track}\n",
                    info.name, r.dt
                );
                let _ = writeln!(
                    t,
                    "{:<12} {:>12} {:>14} {:>8}",
                    "output", "RMS [m/s^2]", "Wb RMS", "N_MV"
                );
                for (o, c) in info.outputs.iter().zip(&comfort) {
                    let (v, w, n) = (c.rms, c.weighted_rms, c.n_mv);
                    let n = n.map_or("-".to_string(), |n| format!("{n:.3}"));
                    let _ = writeln!(t, "{o:<12} {v:>12.6} {w:>14.6} {n:>8}");
                }
                let _ = writeln!(
                    t,
                    "N_MV = 6 x the 95th percentile of the 5-s RMS values of the Wb-weighted acceleration (EN 12299)."
                );
                t
            }
        };
        print(&text)
    }
}

/// The most values `--out` writes (time, inputs and outputs at each sample): about 200 MB.
pub const MAX_CSV_VALUES: f64 = (1u64 << 23) as f64;

/// Refuses, before simulating, time histories of more than [`MAX_CSV_VALUES`].
fn check_csv_size(
    r: &SimulateArgs,
    v: f64,
    length: f64,
    info: &model_runtime::ModelInfo,
) -> Result<(), CliError> {
    let every = ((1.0 / r.sample_rate) / r.dt).round().max(1.0);
    let rows = ((length / (v * r.dt)).floor() / every).ceil();
    let values = rows * (1 + info.inputs.len() + info.outputs.len()) as f64;
    if values > MAX_CSV_VALUES {
        return Err(CliError::usage(format!(
            "--out: {rows} samples of {} columns are {values} values, at most {MAX_CSV_VALUES}: \
             lower --sample-rate or shorten --length",
            1 + info.inputs.len() + info.outputs.len()
        )));
    }
    Ok(())
}
