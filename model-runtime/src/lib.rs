//! railvib runtime: the [`Model`] interface of compiled and interpreted vehicles, their system
//! matrices, and the analyses: frequency response, PSD, RMS, modes, sweeps and optimisation.

// Floors, from the ground up: each folder imports only from those above it in this list.
mod eigen;
mod frequency;
mod ground;
mod spectra;
mod studies;
pub mod system;

// The modules at their paths of old, for the crates, tests and bindings that name them.
pub use eigen::{cluster, components, label, modes, shapes};
pub use frequency::{bounded, modal, peaks, response, rms};
pub use ground::{error, hqr, jet, mean_square, mean_square_derivative, quadrature};
pub use spectra::{track, weighting};
pub use studies::{
    analysis, comfort, complete_comfort, mean_comfort, mean_profile, optimize, percentile,
    percentile_gradient, sensitivity, stability, sweep, transmissibility,
};
pub use system::{interpreted, model, sparse, state, tape, timedomain};

pub use analysis::{Prepared, RmsGradient};
pub use error::{AnalysisError, ErrorKind};
pub use interpreted::{Interpreted, LoadError};
pub use model::{Model, ModelInfo, ParamSet, ParamSpec};
pub use model_frontend::ast::Direction;
pub use model_frontend::beam::FreeFreeMode;
pub use model_frontend::ir::{FileMode, ModeShape, SPEED};
pub use model_frontend::layout::{
    self, BodyLayout, ElementLayout, Extent, Layout, ModeLayout, OutputLayout,
};
pub use model_frontend::ValueError as ParamError;
pub use model_frontend::{Axis, MatrixKind};
pub use modes::Mode;
pub use response::{Quantity, ReceptanceTable, Response};
pub use rms::{RmsMethod, RmsOptions, RmsResult};
pub use system::{CompiledSystem, DynSystem, FixedSystem, LinearSystem, System};
pub use track::{Channel, OreB176, TrackChannels, TrackSpectrum};
pub use weighting::Weighting;

/// Re-exported so that generated code names one crate.
pub use nalgebra;
/// Re-exported so that generated code names one crate.
pub use num_complex;

/// km/h to m/s.
pub fn kmh(v_kmh: f64) -> f64 {
    v_kmh / 3.6
}
