//! Time-domain simulation on a random track realisation: an independent, statistical check
//! of the frequency-domain results, and time histories.

mod comfort;
mod filter;
mod newmark;
mod realisation;
mod signal;

pub use comfort::{history_comfort, HistoryComfort};
pub use filter::DigitalWeighting;
pub use newmark::{simulate, simulate_dyn, Simulation, SimulationOptions};
pub use realisation::{BandLimited, Profile, ProfileOptions};
pub use signal::{percentile_95, rms, running_rms, welch_psd};
