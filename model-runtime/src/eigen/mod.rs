//! Eigenvalues and modes of the system: clusters of eigenvalues, null vectors, inverse
//! iteration, uncoupled components and mode shapes, gathered in `modes`.

pub mod cluster;
pub mod components;
pub(crate) mod invit;
pub mod label;
pub mod modes;
pub(crate) mod nullvec;
pub mod shapes;
