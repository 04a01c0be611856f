//! Frequency-domain response on the modes: receptances, peaks, the pole-residue (modal)
//! form, RMS and whether an RMS exists at all.

pub mod bounded;
pub mod modal;
pub mod peaks;
pub mod response;
pub mod rms;
