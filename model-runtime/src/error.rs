//! Errors of the analyses: bad inputs, and models that cannot be analysed.

use std::fmt;

use model_frontend::MatrixKind;

use crate::ParamError;

/// Why an analysis could not run.
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisError {
    /// A parameter could not be set.
    Param(ParamError),
    /// The speed is not a positive finite number (m/s).
    BadSpeed(f64),
    /// No output of that name.
    UnknownOutput {
        /// The name asked for.
        name: String,
        /// The model's outputs.
        valid: Vec<String>,
    },
    /// A matrix entry is NaN or infinite.
    NotFinite {
        /// Which matrix.
        matrix: MatrixKind,
        /// Row and column names.
        at: (String, String),
    },
    /// A matrix that must be invertible is singular.
    Singular {
        /// Which matrix.
        matrix: MatrixKind,
        /// The coordinate that dominates its null space.
        dof: String,
        /// Elements whose stiffness is zero at these parameters (a likely cause).
        zero_stiffness: Vec<String>,
    },
    /// A mode grows in time.
    Unstable {
        /// Its frequency (Hz).
        frequency_hz: f64,
        /// Its dominant coordinate.
        dof: String,
    },
    /// An argument outside its valid range.
    BadArgument(String),
    /// The model cannot be analysed accurately: parameters many orders of magnitude apart
    /// (a coordinate's rate beyond the allowed range) or a result that is not finite.
    IllConditioned(String),
    /// The exact method cannot answer for this model: its pole-residue form failed the
    /// self-check against the direct solve, or a cluster of poles could not be summed.
    NotExact {
        /// What failed.
        reason: String,
        /// The modes concerned, as `frequency Hz (dominant coordinate)`.
        modes: Vec<String>,
    },
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::Param(e) => write!(f, "{e}"),
            AnalysisError::BadSpeed(v) => write!(
                f,
                "speed {v} m/s is not allowed: railway speeds lie in {MIN_SPEED}..{MAX_SPEED} m/s"
            ),
            AnalysisError::UnknownOutput { name, valid } => {
                write!(f, "unknown output `{name}`; valid outputs: {}", valid.join(", "))
            }
            AnalysisError::NotFinite { matrix, at } => write!(
                f,
                "{matrix}[{}, {}] is not finite: check the parameters (a derived value may divide by zero or take the root of a negative number)",
                at.0, at.1
            ),
            AnalysisError::Singular {
                matrix,
                dof,
                zero_stiffness,
            } => {
                write!(
                    f,
                    "{matrix} is singular: coordinate `{dof}` is unrestrained (attach it to an element with stiffness, or give it mass)"
                )?;
                if !zero_stiffness.is_empty() {
                    write!(
                        f,
                        "; elements with zero stiffness at these parameters: {}",
                        zero_stiffness.join(", ")
                    )?;
                }
                Ok(())
            }
            AnalysisError::Unstable { frequency_hz, dof } => write!(
                f,
                "the model is unstable: a mode at {frequency_hz:.4} Hz dominated by `{dof}` grows in time (check for negative stiffness or damping)"
            ),
            AnalysisError::BadArgument(s) | AnalysisError::IllConditioned(s) => write!(f, "{s}"),
            AnalysisError::NotExact { reason, modes } => write!(
                f,
                "the exact method cannot answer for this model: {reason}; modes concerned: {}; \
                 use the quadrature (`--method quadrature`, or `auto`, which falls back to it)",
                modes.join(", ")
            ),
        }
    }
}

impl std::error::Error for AnalysisError {}

/// Checks that every value of a result is finite: an ill-conditioned system (parameters many
/// orders of magnitude apart) must fail, never print NaN.
pub fn check_result(what: &str, values: &[f64]) -> Result<(), AnalysisError> {
    if values.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(AnalysisError::IllConditioned(format!(
            "the {what} is not finite: the matrices are too ill-conditioned to solve; check \
             the parameters for extreme values (many orders of magnitude apart)"
        )))
    }
}

impl From<ParamError> for AnalysisError {
    fn from(e: ParamError) -> Self {
        AnalysisError::Param(e)
    }
}

/// The slowest speed analysed (m/s): below it the track's frequencies leave the double range
/// of the spectra.
pub const MIN_SPEED: f64 = 0.01;
/// The fastest speed analysed (m/s), 1080 km/h.
pub const MAX_SPEED: f64 = 300.0;

/// Checks a speed in m/s: within [`MIN_SPEED`]..[`MAX_SPEED`].
pub fn check_speed(v: f64) -> Result<f64, AnalysisError> {
    if (MIN_SPEED..=MAX_SPEED).contains(&v) {
        Ok(v)
    } else {
        Err(AnalysisError::BadSpeed(v))
    }
}
