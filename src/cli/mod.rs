//! The `railvib` command line (feature `cli`): one module per subcommand, each with its
//! arguments (clap) and `run()`; the shared argument groups in `args`; [`main`] is the whole
//! program, for the binary and for the Python package's `railvib` command.

pub mod args;
pub mod check;
pub mod comfort;
mod entry;
pub mod error;
pub mod explain;
pub mod frf;
pub mod loaded;
pub mod matrices;
pub mod modes;
pub mod optimize;
pub mod plot;
pub mod progress;
pub mod psd;
pub mod reproduce;
pub mod rms;
pub mod shell;
pub mod simulate;
pub mod spec;
pub mod stability;
pub mod sweep;

use clap::{Parser, Subcommand};

pub use crate::png;
pub use entry::main;
pub use error::CliError;

/// railvib: ride dynamics and running stability of railway vehicles declared in a DSL.
#[derive(Debug, Parser)]
#[command(name = "railvib", version, about, propagate_version = true)]
pub struct Cli {
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the compiled vehicles, or one's coordinates, inputs, outputs and parameters.
    Models(check::ModelsArgs),
    /// Parse and check a vehicle file; print every diagnostic (exit 1 on errors).
    Check(check::CheckArgs),
    /// Print a vehicle file flattened: no `extends`, `assembly` or `use` left.
    Expand(check::ExpandArgs),
    /// Explain an error code of the vehicle DSL (`E0015`), with an example and its correction.
    Explain(explain::ExplainArgs),
    /// Print M, C, K, Ku, Cu and the output matrix O.
    Matrices(matrices::MatricesArgs),
    /// Natural frequencies, damping ratios and the coordinates of the modes (--shapes too).
    Modes(modes::ModesArgs),
    /// RMS acceleration (m/s^2) at every output, its gradient, or a weighted RMS.
    Rms(rms::RmsArgs),
    /// CSV of the acceleration PSD at every output: one-sided, (m/s^2)^2/Hz, over Hz; or a
    /// measured profile's spectrum (--from-profile).
    Psd(psd::PsdArgs),
    /// Frequency responses of every output: per input and, at a speed, to the whole track.
    Frf(frf::FrfArgs),
    /// A figure of the vehicle (frf, psd, rms-speed, modes, comfort) as SVG or PNG.
    Plot(plot::PlotArgs),
    /// CSV of the RMS at every output over a speed range or a parameter range.
    Sweep(sweep::SweepArgs),
    /// Running stability on the wheelsets: the least damping ratio over speed, the critical
    /// speed and its sensitivities.
    Stability(stability::StabilityArgs),
    /// The parameter values in a box that minimise an RMS or N_MV, or maximise the critical
    /// speed.
    Optimize(optimize::OptimizeArgs),
    /// Ride comfort at every output and along the carbody: RMS, weighted RMS, N_MV, Sperling Wz.
    Comfort(comfort::ComfortArgs),
    /// Time-domain simulation on a seeded random track or a measured profile: RMS summary and
    /// time histories (CSV).
    Simulate(simulate::SimulateArgs),
    /// Regenerate the paper's Figures 2 to 10 and Figures 11 to 18 beyond it (SVG and CSV)
    /// and report.md.
    Reproduce(reproduce::ReproduceArgs),
    /// Print the completion script for a shell.
    Completions(shell::CompletionsArgs),
    /// Print the manual page (roff).
    Man,
}

/// Runs a parsed command line.
pub fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Models(a) => check::models(a.name.as_deref()),
        Command::Check(a) => a.run(),
        Command::Expand(a) => a.run(),
        Command::Explain(a) => a.run(),
        Command::Matrices(a) => a.run(),
        Command::Modes(a) => a.run(),
        Command::Rms(a) => a.run(),
        Command::Psd(a) => a.run(),
        Command::Frf(a) => a.run(),
        Command::Plot(a) => a.run(),
        Command::Sweep(a) => a.run(),
        Command::Stability(a) => a.run(),
        Command::Optimize(a) => a.run(),
        Command::Comfort(a) => a.run(),
        Command::Simulate(a) => a.run(),
        Command::Reproduce(a) => a.run(),
        Command::Completions(a) => a.run(),
        Command::Man => shell::man(),
    }
}

#[cfg(test)]
mod tests {
    /// clap's own consistency checks of every argument (run in debug builds only when a
    /// command is parsed: here for all of them).
    #[test]
    fn the_command_line_is_well_formed() {
        use clap::CommandFactory;
        super::Cli::command().debug_assert();
    }
}
