//! railvib's code generator: a checked vehicle from `model-frontend` becomes a Rust type
//! implementing `model_runtime::Model`, with fixed-size matrices assembled in straight-line
//! code and a vehicle-specific sparse solver planned at compile time. Used by the
//! `vehicle!` macro; the runtime does not depend on it.

pub mod emit;
mod emit_derivative;
mod emit_layout;
mod emit_params;
pub mod emit_solver;
mod emit_tables;
mod tokens;

pub use emit::{emit, EmitOptions};
