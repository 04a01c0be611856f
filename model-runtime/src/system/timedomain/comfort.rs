//! Ride comfort from a time history: RMS, Wb-weighted RMS and EN 12299's N_MV,z as 6 times the
//! 95th percentile of the 5-s RMS values of the weighted acceleration.

use super::{percentile_95, rms, running_rms, DigitalWeighting};
use crate::spectra::weighting::Weighting;
use crate::spectra::weighting::N_MV_AVERAGING_S;

/// Comfort of one acceleration history.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HistoryComfort {
    /// RMS acceleration (m/s^2).
    pub rms: f64,
    /// Wb-weighted (EN 12299) RMS acceleration (m/s^2).
    pub weighted_rms: f64,
    /// `6 a_P95` of the 5-s RMS values; `None` for a history shorter than 5 s.
    pub n_mv: Option<f64>,
}

/// The comfort of each history in `accelerations` (m/s^2, sampled every `dt` seconds).
pub fn history_comfort(accelerations: &[Vec<f64>], dt: f64) -> Vec<HistoryComfort> {
    // Wb is a cascade of second-order sections: it always has a digital form.
    let wb = DigitalWeighting::new(Weighting::WbEn12299, dt).expect("Wb has a filter form");
    let window = (N_MV_AVERAGING_S / dt).round() as usize;
    accelerations
        .iter()
        .map(|a| {
            let weighted = wb.apply(a);
            HistoryComfort {
                rms: rms(a),
                weighted_rms: rms(&weighted),
                n_mv: percentile_95(&running_rms(&weighted, window)).map(|p| 6.0 * p),
            }
        })
        .collect()
}
