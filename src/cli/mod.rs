//! The `railvib` command line: argument definitions and dispatch to the commands.

pub mod commands;
pub mod error;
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

/// The track and speed.
#[derive(Debug, Args)]
pub struct TrackArgs {
    /// Track spectrum: ore-b176-high (default, A = 1.080e-6 m rad), ore-b176-low, or A=<m rad>.
    #[arg(long, default_value = "ore-b176-high")]
    pub track: String,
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
    /// Regenerate the paper's Figures 2 to 10 (SVG and CSV) and report.md.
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
        Command::Matrices { model, symbolic } => c::matrices(&model, symbolic),
        Command::Modes { model, format } => c::modes(&model, format),
        Command::Rms {
            model,
            speed,
            track,
            method,
            format,
        } => c::rms(&model, speed, &track.track, method, format),
        Command::Psd {
            model,
            speed,
            fmax,
            df,
            track,
            out,
        } => c::psd(&model, speed, fmax, df, &track.track, out.as_deref()),
        Command::Sweep {
            model,
            speed,
            param,
            track,
            method,
            out,
        } => c::sweep(
            &model,
            speed.as_deref(),
            param.as_deref(),
            &track.track,
            method,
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
            &model,
            &param,
            &range,
            &output,
            speed,
            &track.track,
            method,
            format,
        ),
        Command::Reproduce { out } => crate::reproduce::run(&out),
    }
}
