//! CLI errors and their exit statuses: 2 for usage, 1 for a failed analysis or invalid file.

use std::fmt;

use model_runtime::AnalysisError;

/// An error that ends the command.
#[derive(Debug)]
pub struct CliError {
    /// Exit status.
    pub code: i32,
    /// What to print.
    pub message: String,
    /// Whether the message already carries its own `error:` lines (DSL diagnostics).
    pub rendered: bool,
}

impl CliError {
    /// A usage error: the arguments are wrong (exit 2).
    pub fn usage(message: impl Into<String>) -> Self {
        CliError {
            code: 2,
            message: message.into(),
            rendered: false,
        }
    }

    /// The command could not complete (exit 1).
    pub fn failure(message: impl Into<String>) -> Self {
        CliError {
            code: 1,
            message: message.into(),
            rendered: false,
        }
    }

    /// A file's diagnostics, already rendered with `error:` lines (exit 1).
    pub fn diagnostics(d: &model_frontend::Diagnostics) -> Self {
        CliError {
            code: 1,
            message: d.to_string(),
            rendered: true,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message)
    }
}

impl From<AnalysisError> for CliError {
    /// Bad arguments (parameters, speeds, outputs, ranges) are usage errors; a model that
    /// cannot be analysed is a failure.
    fn from(e: AnalysisError) -> Self {
        match e {
            AnalysisError::Param(_)
            | AnalysisError::BadSpeed(_)
            | AnalysisError::UnknownOutput { .. }
            | AnalysisError::BadArgument(_) => CliError::usage(e.to_string()),
            _ => CliError::failure(e.to_string()),
        }
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        CliError::failure(format!("i/o error: {e}"))
    }
}
