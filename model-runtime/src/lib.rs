//! railvib runtime: the [`Model`] interface that compiled vehicles implement, their system
//! matrices, and a by-name registry interface for compiled vehicles.

pub mod model;
pub mod system;

pub use model::{Compiled, DynModel, Model, ModelInfo, ParamSet, ParamSpec};
pub use model_compiler::ValueError as ParamError;
pub use system::{DynSystem, FixedSystem};

/// Re-exported so that generated code names one crate.
pub use nalgebra;
