//! The spectrum of a measured profile's irregularities: Welch's estimate on the profile
//! resampled at its mean spacing, written as a table a spectrum can be read from
//! ([`crate::track::TableSpectrum`], `--track-file`).

use std::fmt::Write as _;

use model_frontend::Channel;

use super::measured::MeasuredProfile;
use super::signal::welch_psd;
use crate::ground::error::AnalysisError;

/// The longest segment (samples): 2^17, so the table stays within a spectrum table's rows.
pub const MAX_SEGMENT_SAMPLES: usize = 1 << 17;

/// Welch's estimate of one channel's one-sided PSD per cycle/m.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileSpectrum {
    /// The channel.
    pub channel: Channel,
    /// Wavenumbers (cycles/m), from one cycle per segment to below the Nyquist wavenumber.
    pub wavenumber: Vec<f64>,
    /// One-sided PSD per cycle/m (m^2/(1/m), rad^2/(1/m) for the cross-level).
    pub psd: Vec<f64>,
    /// The resampling step (m): the profile's mean spacing.
    pub dx: f64,
    /// Samples per segment (a power of two).
    pub segment: usize,
    /// Segments averaged (Hann windows, half overlap).
    pub segments: usize,
}

impl MeasuredProfile {
    /// Welch's estimate of `channel`'s spectrum: the profile resampled at its mean spacing,
    /// Hann segments of about `segment_m` metres (the nearest power of two of samples, on a
    /// log scale), half overlap, mean removed per segment. The longest wavelength it resolves
    /// is the segment's length; the shortest, twice the spacing.
    pub fn spectrum(
        &self,
        channel: Channel,
        segment_m: f64,
    ) -> Result<ProfileSpectrum, AnalysisError> {
        let dx = self.mean_spacing();
        let (a, b) = self.extent();
        if !(segment_m.is_finite() && segment_m > 0.0 && segment_m <= b - a) {
            return Err(AnalysisError::out_of_range(
                "segment (m)",
                segment_m,
                format!("a length within the profile's {} m", b - a),
            ));
        }
        let samples = (segment_m / dx).floor();
        if samples < 16.0 {
            return Err(AnalysisError::out_of_range(
                "segment (m)",
                segment_m,
                format!("at least 16 rows' spacing ({} m)", 16.0 * dx),
            ));
        }
        let Some(z) = self.resampled(channel, dx) else {
            return Err(AnalysisError::out_of_range(
                "channel",
                channel.name(),
                format!(
                    "one the profile `{}` has: add {}",
                    self.name(),
                    MeasuredProfile::column_for(channel)
                ),
            ));
        };
        // At least 16 samples (checked above), within the profile.
        let segment = (1usize << (samples.log2().round() as u32))
            .min(MAX_SEGMENT_SAMPLES)
            .min(1 << (z.len() as f64).log2().floor() as u32);
        let (n, psd) = welch_psd(&z, dx, segment);
        let segments = (z.len() - segment) / (segment / 2) + 1;
        // Neither the mean (removed) nor the Nyquist bin.
        let keep = 1..n.len() - 1;
        Ok(ProfileSpectrum {
            channel,
            wavenumber: n[keep.clone()].to_vec(),
            psd: psd[keep].to_vec(),
            dx,
            segment,
            segments,
        })
    }
}

impl ProfileSpectrum {
    /// The estimate as a spectrum table: comments saying how it was made, the header
    /// `wavenumber [1/m], psd [m^2/(1/m)]` (`rad^2` for the cross-level), then the rows
    /// with a positive estimate.
    pub fn table(&self, source: &str) -> String {
        let (unit, what) = match self.channel {
            Channel::Vertical => ("m", "vertical level"),
            Channel::CrossLevel => ("rad", "cross-level angle"),
            Channel::Alignment => ("m", "alignment"),
        };
        let round = |x: f64| (x * 1e9).round() / 1e9;
        let mut t = format!(
            "# Welch estimate of the {} of {source}: resampled at {} m, Hann segments of {} \
             samples ({} m), half overlap, {} segments\n",
            what,
            round(self.dx),
            self.segment,
            round(self.segment as f64 * self.dx),
            self.segments
        );
        let _ = writeln!(t, "wavenumber [1/m], psd [{unit}^2/(1/m)]");
        for (n, p) in self.wavenumber.iter().zip(&self.psd) {
            if *p > 0.0 {
                let _ = writeln!(t, "{n:.6e}, {p:.6e}");
            }
        }
        t
    }
}
