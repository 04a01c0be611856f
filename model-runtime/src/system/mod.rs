//! The system and its solvers: the matrices (`matrices`) and what every analysis asks of
//! them (`linear`), the checks before an analysis, the first-order form, sparse and taped
//! evaluation, the [`Model`](model::Model) interface and interpreted files, and the
//! time-domain integrator.

pub mod channels;
pub mod check;
pub mod interpreted;
mod linear;
mod matrices;
pub mod model;
pub mod sparse;
pub mod state;
pub mod tape;
pub mod timedomain;

pub use linear::{CompiledSystem, LinearSystem, MeasuredRun};
pub use matrices::{DynSystem, FixedSystem, System};
