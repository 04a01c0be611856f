//! The `railvib` command line: argument definitions and dispatch to the commands.

pub mod comfort;
pub mod commands;
pub mod error;
pub mod reproduce;
pub mod simulate;
pub mod spec;

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

pub use error::CliError;

/// railvib: vertical ride dynamics of railway vehicles declared in a DSL.
#[derive(Debug, Parser)]
#[command(name = "railvib", version, about, propagate_version = true)]
pub struct Cli {
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// Output formats of the tabular commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned text for reading.
    Table,
    /// JSON (field names are a stable contract).
    Json,
    /// Comma-separated values with a header row.
    Csv,
}

/// The model and its parameters.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// A compiled model (rigid, flexible) or the path of a vehicle file (.rv).
    #[arg(long)]
    pub model: String,
    /// Set a primary parameter, NAME=VALUE (SI units); repeatable. Derived ones follow.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

/// The track spectrum.
#[derive(Debug, Args)]
pub struct TrackArgs {
    /// Track spectrum: ore-b176-high (default, A = 1.080e-6 m rad), ore-b176-low, fra-1 ..
    /// fra-6 (US FRA classes), china-hsr (TB/T 3352-2014), or A=<m rad> (ORE B176 form).
    #[arg(long, default_value = "ore-b176-high")]
    pub track: String,
    /// A tabulated spectrum instead: header `wavelength [m]` or `wavenumber [rad/m]` or
    /// `wavenumber [1/m]`, then `psd [L^2/(rad/m)]` or `psd [L^2/(1/m)]` (L: m, cm, mm).
    #[arg(long, value_name = "FILE", conflicts_with = "track")]
    pub track_file: Option<PathBuf>,
}

impl TrackArgs {
    /// The spectrum these arguments name.
    pub fn spectrum(&self) -> Result<Box<dyn model_runtime::TrackSpectrum>, CliError> {
        match &self.track_file {
            Some(path) => spec::track_file(path),
            None => spec::track(&self.track),
        }
    }
}

/// How the RMS is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Exact residues on ORE B176 tracks (the default).
    Auto,
    /// Exact residues.
    Exact,
    /// Adaptive quadrature to 1e-6 relative (the reference).
    Quadrature,
}

impl Method {
    /// The runtime's RMS options for this method.
    pub fn options(self) -> model_runtime::RmsOptions {
        use model_runtime::RmsMethod;
        let method = match self {
            Method::Auto => RmsMethod::Auto,
            Method::Exact => RmsMethod::Exact,
            Method::Quadrature => RmsMethod::Quadrature,
        };
        model_runtime::RmsOptions {
            method,
            ..Default::default()
        }
    }
}

/// Comfort weightings on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WeightingArg {
    /// Wb of EN 12299 (railway comfort index N_MV).
    #[value(name = "wb-en12299")]
    WbEn12299,
    /// Wb of ISO 2631-4 / ISO 8041 (about 10 % lower at 10-16 Hz).
    #[value(name = "wb-iso8041")]
    WbIso8041,
    /// Wk of ISO 2631-1.
    Wk,
    /// Wd of ISO 2631-1.
    Wd,
}

impl WeightingArg {
    /// The runtime's weighting.
    pub fn weighting(self) -> model_runtime::Weighting {
        use model_runtime::Weighting as W;
        match self {
            WeightingArg::WbEn12299 => W::WbEn12299,
            WeightingArg::WbIso8041 => W::WbIso8041,
            WeightingArg::Wk => W::Wk,
            WeightingArg::Wd => W::Wd,
        }
    }
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the compiled vehicles and their parameters.
    Models,
    /// Parse and check a vehicle file; print every diagnostic (exit 1 on errors).
    Check {
        /// The vehicle file.
        file: PathBuf,
    },
    /// Print M, C, K, Ku, Cu and the output matrix O.
    Matrices {
        #[command(flatten)]
        model: ModelArgs,
        /// Print the symbolic form instead of the numbers.
        #[arg(long)]
        symbolic: bool,
        /// Output format (json: each matrix's rows of numbers with its row and column labels,
        /// exact to the last bit).
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Natural frequencies, damping ratios and dominant coordinates of the modes.
    Modes {
        #[command(flatten)]
        model: ModelArgs,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// RMS vertical acceleration (m/s^2) at every output.
    Rms {
        #[command(flatten)]
        model: ModelArgs,
        /// Speed in km/h.
        #[arg(long, allow_negative_numbers = true)]
        speed: f64,
        #[command(flatten)]
        track: TrackArgs,
        /// RMS method.
        #[arg(long, value_enum, default_value_t = Method::Auto)]
        method: Method,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// CSV of the acceleration PSD at every output: one-sided, (m/s^2)^2/Hz, over Hz.
    Psd {
        #[command(flatten)]
        model: ModelArgs,
        /// Speed in km/h.
        #[arg(long, allow_negative_numbers = true)]
        speed: f64,
        /// Highest frequency (Hz).
        #[arg(long, default_value_t = 20.0)]
        fmax: f64,
        /// Frequency step (Hz).
        #[arg(long, default_value_t = 0.01)]
        df: f64,
        #[command(flatten)]
        track: TrackArgs,
        /// Write to this file (atomically) instead of standard output.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// CSV of the RMS at every output over a speed range or a parameter range.
    Sweep {
        #[command(flatten)]
        model: ModelArgs,
        /// Speeds A:B:STEP in km/h, or with --param a single speed in km/h.
        #[arg(long, allow_negative_numbers = true)]
        speed: Option<String>,
        /// Parameter range NAME=A:B:STEP.
        #[arg(long)]
        param: Option<String>,
        #[command(flatten)]
        track: TrackArgs,
        /// RMS method.
        #[arg(long, value_enum, default_value_t = Method::Auto)]
        method: Method,
        /// Output format (csv by default; table is csv).
        #[arg(long, value_enum, default_value_t = Format::Csv)]
        format: Format,
        /// Write to this file (atomically) instead of standard output.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// The value of one parameter in a range that minimises the RMS at one output.
    Optimize {
        #[command(flatten)]
        model: ModelArgs,
        /// The parameter to vary.
        #[arg(long)]
        param: String,
        /// Its range A:B.
        #[arg(long)]
        range: String,
        /// The output whose RMS is minimised.
        #[arg(long)]
        output: String,
        /// Speed in km/h.
        #[arg(long, allow_negative_numbers = true)]
        speed: f64,
        #[command(flatten)]
        track: TrackArgs,
        /// RMS method.
        #[arg(long, value_enum, default_value_t = Method::Auto)]
        method: Method,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Ride comfort at every output and along the carbody: RMS, weighted RMS, N_MV, Sperling Wz.
    Comfort {
        #[command(flatten)]
        model: ModelArgs,
        /// Speed in km/h.
        #[arg(long, allow_negative_numbers = true)]
        speed: f64,
        /// Frequency weighting of the comfort index.
        #[arg(long, value_enum, default_value_t = WeightingArg::WbEn12299)]
        weighting: WeightingArg,
        #[command(flatten)]
        track: TrackArgs,
        /// The body scanned for the worst point (default: the body of the first output).
        #[arg(long)]
        body: Option<String>,
        /// Evenly spaced points along the body (the worst is then refined between them).
        #[arg(long, default_value_t = 53)]
        points: usize,
        /// Output format (csv: the profile along the body).
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Time-domain simulation on a seeded random track: RMS summary and time histories (CSV).
    Simulate {
        #[command(flatten)]
        model: ModelArgs,
        /// Speed in km/h.
        #[arg(long, allow_negative_numbers = true)]
        speed: f64,
        /// Length of track recorded (m), after a 20 s run-in.
        #[arg(long, allow_negative_numbers = true)]
        length: f64,
        /// Seed of the track realisation.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[command(flatten)]
        track: TrackArgs,
        /// Time step (s) of the Newmark integration.
        #[arg(long, default_value_t = 1e-3)]
        dt: f64,
        /// Samples per second written to --out (the integration step is kept for the RMS).
        #[arg(long, default_value_t = 200.0)]
        sample_rate: f64,
        /// Write the time histories (t, track under each input, output accelerations) here.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Output format of the summary.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Regenerate the paper's Figures 2 to 10, two comfort figures (SVG and CSV) and report.md.
    Reproduce {
        /// Output directory.
        #[arg(long, default_value = "results")]
        out: PathBuf,
    },
}

/// Runs a parsed command line.
pub fn run(cli: Cli) -> Result<(), CliError> {
    use commands as c;
    match cli.command {
        Command::Models => c::models(),
        Command::Check { file } => c::check(&file),
        Command::Matrices {
            model,
            symbolic,
            format,
        } => c::matrices(&model, symbolic, format),
        Command::Modes { model, format } => c::modes(&model, format),
        Command::Rms {
            model,
            speed,
            track,
            method,
            format,
        } => c::rms(&model, speed, &track, method, format),
        Command::Psd {
            model,
            speed,
            fmax,
            df,
            track,
            out,
        } => c::psd(&model, speed, fmax, df, &track, out.as_deref()),
        Command::Sweep {
            model,
            speed,
            param,
            track,
            method,
            format,
            out,
        } => c::sweep(
            &model,
            speed.as_deref(),
            param.as_deref(),
            &track,
            method,
            format,
            out.as_deref(),
        ),
        Command::Optimize {
            model,
            param,
            range,
            output,
            speed,
            track,
            method,
            format,
        } => c::optimize(
            &model, &param, &range, &output, speed, &track, method, format,
        ),
        Command::Comfort {
            model,
            speed,
            weighting,
            track,
            body,
            points,
            format,
        } => crate::cli::comfort::run(
            &model,
            speed,
            weighting.weighting(),
            &track,
            body.as_deref(),
            points,
            format,
        ),
        Command::Simulate {
            model,
            speed,
            length,
            seed,
            track,
            dt,
            sample_rate,
            out,
            format,
        } => crate::cli::simulate::run(&crate::cli::simulate::Request {
            model: &model,
            speed,
            length,
            seed,
            track: &track,
            dt,
            sample_rate,
            out: out.as_deref(),
            format,
        }),
        Command::Reproduce { out } => reproduce::run(&out),
    }
}
