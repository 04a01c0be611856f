//! The argument groups the subcommands share: the model and its parameters, the track, the RMS
//! method, the output format and the comfort weighting.

use clap::{Args, ValueEnum};

use super::error::CliError;
use super::spec;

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
    /// A compiled model (`railvib models` lists them) or the path of a vehicle file (.rv).
    #[arg(long)]
    pub model: String,
    /// Set a primary parameter, NAME=VALUE: in SI, or with a unit (`kzc=600kN/m`,
    /// `mc=36 t`) converted to SI and checked against the parameter's; repeatable. Derived
    /// ones follow.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    #[command(flatten)]
    pub lints: LintArgs,
}

impl ModelArgs {
    /// The model named by `--model`; a vehicle file's warnings printed to standard error, or
    /// under `--deny warnings` its errors. A compiled model's were the macro's to report,
    /// which cannot (see `model-macro`).
    pub fn load(&self) -> Result<spec::ModelRef, CliError> {
        let model = spec::model(&self.model)?;
        if let spec::ModelRef::Loaded(m) = &model {
            self.lints.report(&m.checked().warnings)?;
        }
        Ok(model)
    }
}

/// What the diagnostics a valid model file may have, its warnings, do to a command.
#[derive(Debug, Args)]
pub struct LintArgs {
    /// `--deny warnings`: a vehicle file's warnings are errors (exit 1).
    #[arg(long, value_enum, value_name = "LINTS")]
    pub deny: Option<Lints>,
}

/// The diagnostics `--deny` names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Lints {
    /// Every warning (W0001..).
    Warnings,
}

impl LintArgs {
    /// Whether the warnings are errors.
    pub fn denied(&self) -> bool {
        self.deny == Some(Lints::Warnings)
    }

    /// Prints `warnings` to standard error (coloured on a terminal), or, denied, returns
    /// them as errors.
    pub fn report(&self, warnings: &model_frontend::Diagnostics) -> Result<(), CliError> {
        if warnings.errors.is_empty() {
            return Ok(());
        }
        if self.denied() {
            return Err(warnings.clone().denied().into());
        }
        use std::io::IsTerminal;
        let style = model_frontend::Style::for_terminal(std::io::stderr().is_terminal());
        eprintln!("{}", warnings.render_all(style));
        Ok(())
    }
}

/// The track spectrum.
#[derive(Debug, Args)]
pub struct TrackArgs {
    /// Track spectrum: ore-b176-high (default, A = 1.080e-6 m rad), ore-b176-low, fra-1 ..
    /// fra-6 (US FRA classes), china-hsr (TB/T 3352-2014), A=VALUE in m rad (ORE B176 form), or
    /// white-acceleration:A=VALUE (S = A/Omega^4 in rad^3/m: a white acceleration, for H2 studies).
    #[arg(long, default_value = "ore-b176-high")]
    pub track: String,
    /// A tabulated spectrum instead: header `wavelength [m]` or `wavenumber [rad/m]` or
    /// `wavenumber [1/m]`, then `psd [L^2/(rad/m)]` or `psd [L^2/(1/m)]` (L: m, cm, mm; rad
    /// for the cross-level angle); used over wavelengths 0.1-1000 m, at most 100 000 rows.
    /// One file per channel: `FILE` or `vertical=FILE` for the vertical level,
    /// `cross-level=FILE`, `alignment=FILE` for the others (repeat the option).
    #[arg(long, value_name = "[CHANNEL=]FILE", conflicts_with = "track")]
    pub track_file: Vec<String>,
}

impl TrackArgs {
    /// The track these arguments name: a preset's channels, or the tables' channels.
    pub fn spectrum(&self) -> Result<model_runtime::TrackChannels, CliError> {
        if self.track_file.is_empty() {
            return Ok(spec::track(&self.track)?);
        }
        spec::track_files(&self.track_file)
    }
}

/// The model, the track and the RMS method: what `rms`, `sweep` and `optimize` share.
#[derive(Debug, Args)]
pub struct AnalysisArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub track: TrackArgs,
    /// RMS method.
    #[arg(long, value_enum, default_value_t = Method::Auto)]
    pub method: Method,
    /// Accept a quadrature that did not meet its tolerance (its `converged` false in the
    /// output) instead of failing with exit status 1.
    #[arg(long)]
    pub allow_unconverged: bool,
}

impl AnalysisArgs {
    /// The runtime's RMS options: the method, and whether an unconverged result is accepted.
    pub fn options(&self) -> model_runtime::RmsOptions {
        model_runtime::RmsOptions {
            allow_unconverged: self.allow_unconverged,
            ..self.method.options()
        }
    }
}

/// How the RMS is computed: [`crate::request::Method`] as a `--method` value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Exact residues on rational tracks (ORE B176, white acceleration), else quadrature (the
    /// default).
    Auto,
    /// Exact residues.
    Exact,
    /// Adaptive quadrature to 1e-6 relative (the reference).
    Quadrature,
}

impl Method {
    /// The runtime's RMS options for this method.
    pub fn options(self) -> model_runtime::RmsOptions {
        use crate::request::Method as M;
        match self {
            Method::Auto => M::Auto,
            Method::Exact => M::Exact,
            Method::Quadrature => M::Quadrature,
        }
        .options()
    }
}

/// Comfort weightings on the command line: [`crate::request::ComfortWeighting`] as a
/// `--weighting` value.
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
    /// Wc of ISO 2631-1 (seat back, x).
    Wc,
    /// Wf of ISO 2631-1 (motion sickness).
    Wf,
}

impl WeightingArg {
    /// The runtime's weighting.
    pub fn weighting(self) -> model_runtime::Weighting {
        use crate::request::ComfortWeighting as W;
        match self {
            WeightingArg::WbEn12299 => W::WbEn12299,
            WeightingArg::WbIso8041 => W::WbIso8041,
            WeightingArg::Wk => W::Wk,
            WeightingArg::Wd => W::Wd,
            WeightingArg::Wc => W::Wc,
            WeightingArg::Wf => W::Wf,
        }
        .weighting()
    }
}

/// How `comfort` obtains the percentiles of 5-s RMS values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PercentileArg {
    /// From the law of the 5-s mean square (Nystrom eigenvalues, Imhof), to 1e-6.
    Exact,
    /// The fast approximation by the statistical bandwidth (chi-square).
    Bandwidth,
}

impl PercentileArg {
    /// The runtime's choice.
    pub fn percentile(self) -> model_runtime::comfort::Percentile {
        match self {
            PercentileArg::Exact => model_runtime::comfort::Percentile::Exact,
            PercentileArg::Bandwidth => model_runtime::comfort::Percentile::Bandwidth,
        }
    }
}
