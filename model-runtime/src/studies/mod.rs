//! Analyses on top of everything: prepared RMS analyses and their gradients, sensitivities,
//! ride comfort, speed and parameter sweeps, and optimisation.

pub mod analysis;
mod channels;
pub mod comfort;
pub mod complete_comfort;
pub mod mean_comfort;
pub mod mean_profile;
pub mod optimize;
pub mod percentile;
pub mod percentile_gradient;
pub mod sensitivity;
pub mod stability;
pub mod sweep;
pub mod transmissibility;
