//! CLI errors, typed; the exit status follows the kind: 2 for a wrong request (a file that
//! cannot be read among them), 1 for an invalid model file or a failed analysis.

use crate::request::{self, Arg};
use model_runtime::{AnalysisError, LoadError};

/// An error that ends the command.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The arguments are wrong (exit 2).
    #[error("{0}")]
    Usage(String),
    /// A request the library refused (exit 2) or could not answer (exit 1); values out of
    /// range and track tables are named by their flags.
    #[error("{}", message(.0))]
    Request(#[from] request::Error),
    /// An output could not be written (exit 1); the error names it.
    #[error("{0}")]
    Output(#[from] crate::output::OutputError),
    /// The command could not complete (exit 1).
    #[error("{0}")]
    Failure(String),
    /// The errors were printed already, in the form asked for (`check --format json`): exit 1
    /// with nothing more to say.
    #[error("")]
    Reported,
}

/// The library's message, values out of range named by their flags:
/// `--fmax -1 --df 0.01: need ..`, track tables by `--track-file`.
fn message(e: &request::Error) -> String {
    match e {
        request::Error::OutOfRange { values, need } => {
            let given: Vec<String> = values
                .iter()
                .map(|(a, v)| format!("{} {v}", flag(*a)))
                .collect();
            format!("{}: {need}", given.join(" "))
        }
        request::Error::TrackFile(e) => e.message("--track-file", "`FILE` or `vertical=FILE`"),
        e => e.to_string(),
    }
}

fn flag(a: Arg) -> &'static str {
    match a {
        Arg::Fmax => "--fmax",
        Arg::Df => "--df",
        Arg::Length => "--length",
        Arg::Points => "--points",
    }
}

impl CliError {
    /// A usage error: the arguments are wrong (exit 2).
    pub fn usage(message: impl Into<String>) -> Self {
        CliError::Usage(message.into())
    }

    /// The command could not complete (exit 1).
    pub fn failure(message: impl Into<String>) -> Self {
        CliError::Failure(message.into())
    }

    /// The exit status: 2 for a wrong request, 1 otherwise.
    pub fn code(&self) -> i32 {
        match self {
            CliError::Usage(_) => 2,
            CliError::Request(e) if e.is_usage() => 2,
            _ => 1,
        }
    }

    /// A file's diagnostics, if that is the error.
    pub fn diagnostics(&self) -> Option<&model_frontend::Diagnostics> {
        match self {
            CliError::Request(e) => e.diagnostics(),
            _ => None,
        }
    }
}

impl From<AnalysisError> for CliError {
    fn from(e: AnalysisError) -> Self {
        CliError::Request(e.into())
    }
}

impl From<LoadError> for CliError {
    fn from(e: LoadError) -> Self {
        CliError::Request(e.into())
    }
}

impl From<model_frontend::Diagnostics> for CliError {
    fn from(e: model_frontend::Diagnostics) -> Self {
        CliError::Request(e.into())
    }
}

impl From<model_runtime::ParamError> for CliError {
    fn from(e: model_runtime::ParamError) -> Self {
        CliError::Request(e.into())
    }
}
