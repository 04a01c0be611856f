//! Errors of the analyses, typed: wrong requests ([`ErrorKind::Usage`]) and models that cannot
//! be analysed ([`ErrorKind::Analysis`]).

use std::fmt;

use model_frontend::MatrixKind;

use model_frontend::ValueError as ParamError;

/// The damping ratio at or below which a mode counts as undamped: its eigenvalue's real part
/// is then within a few thousand roundings of zero, so even its sign is unknown.
pub const ZERO_DAMPING: f64 = 1e-12;

/// Why an analysis could not run. [`AnalysisError::kind`] tells a wrong request (usage) from
/// a model that cannot be analysed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// A parameter could not be set.
    #[error("{0}")]
    Param(#[from] ParamError),
    /// The speed is outside [`MIN_SPEED`]..[`MAX_SPEED`] (m/s).
    #[error("speed {0} m/s is not allowed: railway speeds lie in {MIN_SPEED}..{MAX_SPEED} m/s")]
    BadSpeed(f64),
    /// The model's inputs carry a track channel that the track has no spectrum for.
    #[error("the model sees the track's {channel} (its input columns {columns}), but {reason}: give a track with that channel (`--track ore-b176-high` or `ore-b176-low` has all three)")]
    MissingChannel {
        /// The channel (`cross-level`, `alignment`).
        channel: String,
        /// The input columns that carry it.
        columns: String,
        /// Why the track lacks it.
        reason: String,
    },
    /// The model's inputs carry a track channel that a measured profile has no column for.
    #[error("the model sees the track's {channel} (its input columns {columns}), but the profile `{profile}` has no column for it: add {column} (zeros for a perfect track)")]
    MissingProfileChannel {
        /// The channel.
        channel: String,
        /// The input columns that carry it.
        columns: String,
        /// The profile's file.
        profile: String,
        /// The column that would give it.
        column: String,
    },
    /// A model whose matrices depend on the speed, built at one speed, asked at another.
    #[error("the model's matrices depend on the running speed and were built at {built} m/s, not at {asked} m/s: build it at the speed of the analysis (`Prepared::at_speed`)")]
    SpeedMismatch {
        /// The speed of the build (m/s).
        built: f64,
        /// The speed asked (m/s).
        asked: f64,
    },
    /// A stability analysis of a model without wheelsets.
    #[error("the model `{model}` has no wheelsets: its running stability is not modelled (declare `body NAME: wheelset {{ .. on INPUT .. }}`)")]
    NoWheelsets {
        /// The model's name.
        model: String,
    },
    /// The RMS's derivative by the running speed was asked for.
    #[error("the RMS is not differentiated by `speed`: the speed moves the track's spectrum and delays as well as the matrices; sweep the speed instead")]
    GradientBySpeed,
    /// No output of that name.
    #[error("unknown output `{name}`; valid outputs: {}", .valid.join(", "))]
    UnknownOutput {
        /// The name asked for.
        name: String,
        /// The model's outputs.
        valid: Vec<String>,
    },
    /// No body of that name.
    #[error("unknown body `{name}`; bodies are: {}", .valid.join(", "))]
    UnknownBody {
        /// The name asked for.
        name: String,
        /// The model's bodies.
        valid: Vec<String>,
    },
    /// A numeric option outside its valid range.
    #[error("{what} {value}: need {allowed}")]
    OutOfRange {
        /// The option, e.g. `time step (s)`.
        what: &'static str,
        /// The value given, as printed.
        value: String,
        /// The valid range, e.g. `0 < dt <= 0.1 s`.
        allowed: String,
    },
    /// The RMS gradient is not available for this request: the residue form does not apply
    /// and the quadrature needs a finite band.
    #[error(
        "the RMS gradient needs a rational track (ORE B176, white acceleration) over the whole \
         axis (by residues) or a band-limited track or band (by quadrature); {0}"
    )]
    GradientNeedsBand(String),
    /// The exact RMS does not apply to this request.
    #[error("the exact RMS {0}; use the quadrature")]
    ExactNeeds(ExactRequirement),
    /// The variance asked for is infinite: the spectrum's density times `w^power` is not
    /// integrable at 0 (a displacement on a white-acceleration track over a band from 0 Hz).
    #[error(
        "the variance is infinite on {0}: the density grows faster than w^-1 at 0 Hz; ask for the \
         acceleration or integrate a band above 0 Hz"
    )]
    InfiniteAtZero(String),
    /// The comfort index needs a filter weighting.
    #[error(
        "the comfort index needs a filter weighting (wb-en12299, wb-iso8041, wk, wd), not \
         `{0}`; Sperling's Wz is computed alongside"
    )]
    NeedsFilterWeighting(String),
    /// The axes of a sweep do not make a sweep.
    #[error("{0}")]
    BadSweep(SweepProblem),
    /// Output rows given to [`crate::Prepared::with_outputs`] of the wrong shape or not finite.
    #[error(
        "output rows are {rows}x{cols} (all finite: {finite}); need {need_rows}x{need_cols}, \
         all finite"
    )]
    BadOutputRows {
        /// Rows given.
        rows: usize,
        /// Columns given.
        cols: usize,
        /// Whether every entry is finite.
        finite: bool,
        /// Rows needed (one per name).
        need_rows: usize,
        /// Columns needed (the coordinates).
        need_cols: usize,
    },
    /// A body without a length observed at fewer than two points has no extent.
    #[error("body `{0}` has no length: give it outputs at two points or make it a beam")]
    NoExtent(String),
    /// The RMS asked for does not exist: the integrand is not integrable. No method returns a
    /// number for it.
    #[error("the RMS is unbounded: {0}")]
    Unbounded(Unbounded),
    /// A quadrature did not meet its tolerance (within its budget, or against the rounding
    /// of a very lightly damped resonance), and the request did not allow that.
    #[error(
        "the RMS of `{output}` did not converge: error estimate {error:.2e} of {rms:.6e} \
         (relative {:.1e}) by {method}, beyond the tolerance {:.0e} on the RMS ({tolerance:.0e} \
         on the variance); \
         a mode damped below about 1e-9 loses that much to rounding, or the evaluation budget \
         ran out (pass --allow-unconverged to accept it, or loosen the tolerance)",
        .error / .rms.max(f64::MIN_POSITIVE),
        .tolerance / 2.0
    )]
    NotConverged {
        /// The first output that did not converge.
        output: String,
        /// Its RMS.
        rms: f64,
        /// Its estimated absolute error.
        error: f64,
        /// The method.
        method: crate::ground::rms_method::RmsMethod,
        /// The relative tolerance of the variance.
        tolerance: f64,
    },
    /// The exact percentiles of 5-s RMS values could not be computed to their tolerance.
    #[error(
        "the exact percentiles of 5-s RMS values at `{output}` did not converge: {reason} \
         (`--percentile bandwidth` gives the approximation)"
    )]
    PercentileNotConverged {
        /// The output.
        output: String,
        /// What failed.
        reason: &'static str,
    },
    /// N_MV's gradient is asked on a track whose spectrum gives no exact percentile.
    #[error(
        "the gradient of N_MV is that of its exact percentiles, which need a rational track \
         spectrum (ORE B176, white acceleration); a band-limited track gives the bandwidth \
         approximation only"
    )]
    PercentileGradientNeedsRationalTrack,
    /// A comfort method needs a direction at a point that no output observes.
    #[error("the {role} `{point}` is not observed in {axis}: give it an output in that direction")]
    UnobservedDirection {
        /// The point.
        point: String,
        /// Its role in the method.
        role: &'static str,
        /// The axis letter.
        axis: &'static str,
    },
    /// The model has no output (to find the body of an analysis along a body).
    #[error("the model has no output to find its body")]
    NoOutputs,
    /// A matrix entry is NaN or infinite.
    #[error(
        "{matrix}[{}, {}] is not finite: check the parameters (a derived value may divide by \
         zero or take the root of a negative number)",
        .at.0, .at.1
    )]
    NotFinite {
        /// Which matrix.
        matrix: MatrixKind,
        /// Row and column names.
        at: (String, String),
    },
    /// A matrix that must be invertible is singular.
    #[error(
        "{matrix} is singular: coordinate `{dof}` is unrestrained (attach it to an element with \
         stiffness, or give it mass){}",
        zero_stiffness_note(.zero_stiffness)
    )]
    Singular {
        /// Which matrix.
        matrix: MatrixKind,
        /// The coordinate that dominates its null space.
        dof: String,
        /// Elements whose stiffness is zero at these parameters (a likely cause).
        zero_stiffness: Vec<String>,
    },
    /// The dynamic stiffness `K - w^2 M + i w C` is singular on the frequency axis.
    #[error("the dynamic stiffness is singular {} (an undamped resonance?)", at_hz(.hz))]
    SingularAt {
        /// The frequency (Hz), when known.
        hz: Option<f64>,
    },
    /// A mode grows in time.
    #[error(
        "the model is unstable: a mode at {frequency_hz:.4} Hz dominated by `{dof}` grows in \
         time (check for negative stiffness or damping)"
    )]
    Unstable {
        /// Its frequency (Hz).
        frequency_hz: f64,
        /// Its dominant coordinate.
        dof: String,
    },
    /// The model cannot be analysed accurately: parameters many orders of magnitude apart,
    /// or a result that is not finite.
    #[error("{0}")]
    IllConditioned(IllCondition),
    /// The time-domain integration failed.
    #[error("the simulation failed: {0}")]
    Simulation(SimulationFailure),
    /// The exact method cannot answer for this model: its pole-residue form failed the
    /// self-check against the direct solve, or a cluster of poles could not be summed.
    #[error(
        "the exact method cannot answer for this model: {reason}; modes concerned: {}; use the \
         quadrature (`--method quadrature`, or `auto`, which falls back to it)",
        .modes.join(", ")
    )]
    NotExact {
        /// What failed.
        reason: String,
        /// The modes concerned, as `frequency Hz (dominant coordinate)`.
        modes: Vec<String>,
    },
}

/// What kind of failure an error is: what the command line's exit status follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// The request is wrong (a parameter, speed, name, option or range): exit 2.
    Usage,
    /// The model cannot be analysed, or the analysis failed: exit 1.
    Analysis,
}

impl AnalysisError {
    /// Whether the request or the model is at fault.
    pub fn kind(&self) -> ErrorKind {
        use AnalysisError as E;
        match self {
            E::Param(_)
            | E::BadSpeed(_)
            | E::MissingChannel { .. }
            | E::MissingProfileChannel { .. }
            | E::SpeedMismatch { .. }
            | E::GradientBySpeed
            | E::NoWheelsets { .. }
            | E::UnknownOutput { .. }
            | E::UnknownBody { .. }
            | E::OutOfRange { .. }
            | E::ExactNeeds(_)
            | E::NeedsFilterWeighting(_)
            | E::GradientNeedsBand(_)
            | E::InfiniteAtZero(_)
            | E::BadSweep(_)
            | E::BadOutputRows { .. }
            | E::UnobservedDirection { .. }
            | E::PercentileGradientNeedsRationalTrack => ErrorKind::Usage,
            E::NoExtent(_)
            | E::NoOutputs
            | E::NotFinite { .. }
            | E::Singular { .. }
            | E::SingularAt { .. }
            | E::Unstable { .. }
            | E::IllConditioned(_)
            | E::Simulation(_)
            | E::Unbounded(_)
            | E::NotConverged { .. }
            | E::PercentileNotConverged { .. }
            | E::NotExact { .. } => ErrorKind::Analysis,
        }
    }

    /// An [`AnalysisError::OutOfRange`].
    pub fn out_of_range(
        what: &'static str,
        value: impl fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        AnalysisError::OutOfRange {
            what,
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

fn zero_stiffness_note(elements: &[String]) -> String {
    if elements.is_empty() {
        String::new()
    } else {
        format!(
            "; elements with zero stiffness at these parameters: {}",
            elements.join(", ")
        )
    }
}

fn at_hz(hz: &Option<f64>) -> String {
    match hz {
        Some(f) => format!("at {f:.6} Hz"),
        None => "on the frequency axis".to_string(),
    }
}

/// Why an RMS does not exist.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Unbounded {
    /// An inerter with a track end passes the track's acceleration on, whose spectrum does not
    /// decay: the acceleration RMS over the whole axis diverges.
    #[error(
        "the inerter of {} passes the track's acceleration on, whose spectrum tends to a \
         constant (G(w) w^4 -> A Oc^2 V^3); the RMS over a band, or of displacement or \
         velocity, is finite",
        .elements.join(", ")
    )]
    TrackInertance {
        /// The inerters with a track end.
        elements: Vec<String>,
    },
    /// A mode without damping that the track excites and an output sees: its response grows
    /// without bound at resonance, so the integral diverges under every method.
    #[error(
        "the mode at {frequency_hz:.4} Hz dominated by `{dof}` is undamped (damping ratio \
         {damping_ratio:.1e}, zero to double precision at or below {zero:.0e}) and output \
         `{output}` sees it, so its response at resonance grows without bound; damp it (give \
         an element acting on `{dof}` damping, or a bending mode its `zeta`)",
        zero = ZERO_DAMPING
    )]
    UndampedMode {
        /// Its natural frequency (Hz).
        frequency_hz: f64,
        /// Its damping ratio (zero or negative to rounding).
        damping_ratio: f64,
        /// Its dominant coordinate.
        dof: String,
        /// The first output that sees it.
        output: String,
    },
}

/// What the exact RMS needs that the request lacks.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExactRequirement {
    /// A rational track spectrum (ORE B176, white acceleration).
    #[error("needs a rational track spectrum (ORE B176 or white acceleration)")]
    RationalTrack,
    /// The whole frequency axis, not a band.
    #[error("integrates the whole axis, not a band")]
    WholeAxis,
    /// Acceleration, when weighted.
    #[error("weighted is of acceleration")]
    WeightedAcceleration,
    /// A rational weighting (one with filter sections).
    #[error("needs a rational weighting, not `{0}`")]
    RationalWeighting(String),
}

/// Why the axes of a sweep are not a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum SweepProblem {
    /// Two or more speed axes.
    #[error("at most one speed axis")]
    TwoSpeedAxes,
    /// A parameter sweep without a speed.
    #[error("a parameter sweep needs a speed")]
    NoSpeed,
    /// An axis without values.
    #[error("a sweep axis has no values")]
    EmptyAxis,
    /// The running speed as a parameter axis: it moves the track as well.
    #[error("the running speed is swept as a speed axis (--speed A:B:STEP), not as a parameter")]
    SpeedAsParameter,
}

/// Why a model cannot be analysed accurately.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IllCondition {
    /// A coordinate's rate `sqrt(K_ii / M_ii)` or `C_ii / M_ii` beyond or below the allowed.
    #[error(
        "coordinate `{dof}`: {what} is {rate:.3e} rad/s, {bound}: check the parameters for \
         extreme values"
    )]
    Rate {
        /// The coordinate.
        dof: String,
        /// `sqrt(stiffness / mass)` or `damping / mass`.
        what: &'static str,
        /// Its value (rad/s).
        rate: f64,
        /// The bound passed, as printed.
        bound: String,
    },
    /// A result that is not finite.
    #[error(
        "the {0} is not finite: the matrices are too ill-conditioned to solve; check the \
         parameters for extreme values (many orders of magnitude apart)"
    )]
    NotFinite(&'static str),
}

/// Why a time-domain integration failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum SimulationFailure {
    /// A matrix the integrator factorises is singular.
    #[error("{0} is singular")]
    Singular(&'static str),
    /// The response grew without bound.
    #[error("it diverged (non-finite acceleration)")]
    Diverged,
    /// An inerter with a track end needs the track's acceleration.
    #[error(
        "an inerter with a track end needs the track's acceleration, which does not exist for \
         these spectra; simulate with the inerter between bodies"
    )]
    TrackAcceleration,
}

/// Checks that every value of a result is finite: an ill-conditioned system (parameters many
/// orders of magnitude apart) must fail, never print NaN.
pub fn check_result(what: &'static str, values: &[f64]) -> Result<(), AnalysisError> {
    if values.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(AnalysisError::IllConditioned(IllCondition::NotFinite(what)))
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
