//! The error of a request: a wrong request (a caller's mistake) or a model or analysis that
//! failed, each kept with its source.

use model_runtime::{AnalysisError, ErrorKind, LoadError};

/// A request that cannot be answered.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The request is wrong; the message says what is allowed.
    #[error("{0}")]
    Usage(String),
    /// Values outside what is allowed, named as the library's arguments (`fmax`, `length_m`),
    /// with what is allowed: `length_m -3: a positive track length in metres, at most 1e7`.
    #[error("{}: {need}", given(.values))]
    OutOfRange {
        /// Each argument with its value as shown.
        values: Vec<(Arg, String)>,
        /// What the arguments must be.
        need: String,
    },
    /// Track tables that do not make a track, worded for `track_file` (the command line words
    /// them for `--track-file`).
    #[error("{0}")]
    TrackFile(super::TrackFileError),
    /// An analysis refused the request or could not be done.
    #[error("{0}")]
    Analysis(#[from] AnalysisError),
    /// A vehicle file could not be read or has errors.
    #[error("{0}")]
    Load(#[from] LoadError),
    /// A file's diagnostics, rendered with their `error:` lines.
    #[error("{0}")]
    Invalid(#[from] model_frontend::Diagnostics),
}

/// An argument [`Error::OutOfRange`] names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arg {
    /// The PSD's highest frequency (Hz).
    Fmax,
    /// The PSD's frequency step (Hz).
    Df,
    /// The simulated track length (m).
    Length,
    /// The points scanned along a body for comfort.
    Points,
}

impl Arg {
    /// Its name as an argument of the library (and of the Python package).
    pub fn name(self) -> &'static str {
        match self {
            Arg::Fmax => "fmax",
            Arg::Df => "df",
            Arg::Length => "length_m",
            Arg::Points => "points",
        }
    }
}

fn given(values: &[(Arg, String)]) -> String {
    let named: Vec<String> = values
        .iter()
        .map(|(a, v)| format!("{} {v}", a.name()))
        .collect();
    named.join(", ")
}

impl Error {
    /// A wrong request.
    pub fn usage(message: impl Into<String>) -> Self {
        Error::Usage(message.into())
    }

    /// Whether the request is wrong (the caller's mistake: arguments, names, a file that
    /// cannot be read) rather than a model or analysis that failed.
    pub fn is_usage(&self) -> bool {
        match self {
            Error::Usage(_)
            | Error::OutOfRange { .. }
            | Error::TrackFile(_)
            | Error::Load(LoadError::Io { .. }) => true,
            Error::Analysis(e) => e.kind() == ErrorKind::Usage,
            Error::Load(LoadError::Invalid(_)) | Error::Invalid(_) => false,
        }
    }

    /// A file's diagnostics, if that is the error.
    pub fn diagnostics(&self) -> Option<&model_frontend::Diagnostics> {
        match self {
            Error::Invalid(d) | Error::Load(LoadError::Invalid(d)) => Some(d),
            _ => None,
        }
    }
}

impl From<model_runtime::ParamError> for Error {
    fn from(e: model_runtime::ParamError) -> Self {
        Error::Analysis(e.into())
    }
}
