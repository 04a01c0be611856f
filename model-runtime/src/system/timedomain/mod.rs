//! Time-domain simulation on a random track realisation (an independent, statistical check
//! of the frequency-domain results) or on a measured profile, and time histories.

mod budget;
mod comfort;
mod filter;
mod measured;
mod measured_spectrum;
mod newmark;
mod realisation;
mod signal;
mod stability;

pub use budget::{MAX_SIMULATION_BYTES, MAX_STEPS, MAX_WORK};
pub use comfort::{history_comfort, HistoryComfort};
pub use filter::DigitalWeighting;
pub use measured::{
    MeasuredProfile, ProfileError, MAX_PROFILE_FILE_BYTES, MAX_PROFILE_ROWS, RAIL_BASE,
};
pub use measured_spectrum::{ProfileSpectrum, MAX_SEGMENT_SAMPLES};
pub use newmark::{simulate, simulate_measured, Simulated, Simulation, SimulationOptions};
pub use realisation::{BandLimited, Profile, ProfileOptions, MAX_PROFILE_POINTS};
pub use signal::{percentile_95, rms, running_rms, welch_psd};
