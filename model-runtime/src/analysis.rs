//! One vehicle at one parameter set, checked and with its modes: the entry point of the
//! analyses (RMS, PSD, modes) for compiled and interpreted models alike.

use crate::error::AnalysisError;
use crate::model::{DynModel, ModelInfo};
use crate::modes::{check, modes, Mode};
use crate::response::{psd, Quantity};
use crate::rms::{rms, RmsOptions, RmsResult};
use crate::system::LinearSystem;
use crate::track::TrackSpectrum;

/// A checked system with its modes.
pub struct Prepared<'m> {
    info: &'m ModelInfo,
    system: Box<dyn LinearSystem>,
    modes: Vec<Mode>,
}

impl<'m> Prepared<'m> {
    /// Builds `model` at the defaults with `overrides`, checks it and computes its modes.
    pub fn new<M: DynModel + ?Sized>(
        model: &'m M,
        overrides: &[(&str, f64)],
    ) -> Result<Self, AnalysisError> {
        let info = model.info();
        let system = model.build_dyn(overrides)?;
        let dense = system.to_dyn();
        check(&dense, &info.dofs, &info.inputs, &info.outputs)?;
        let modes = modes(&dense, &info.dofs)?;
        Ok(Prepared {
            info,
            system,
            modes,
        })
    }

    /// Names and parameters.
    pub fn info(&self) -> &ModelInfo {
        self.info
    }

    /// The matrices.
    pub fn system(&self) -> &dyn LinearSystem {
        self.system.as_ref()
    }

    /// The modes, by natural frequency.
    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }

    /// RMS of every output at speed `v` (m/s).
    pub fn rms(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        opts: &RmsOptions,
    ) -> Result<RmsResult, AnalysisError> {
        rms(self.system.as_ref(), &self.modes, track, v, opts)
    }

    /// One-sided PSD per Hz of every output at speed `v` (m/s) on `freqs_hz`.
    pub fn psd(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        freqs_hz: &[f64],
        quantity: Quantity,
    ) -> Result<Vec<Vec<f64>>, AnalysisError> {
        psd(self.system.as_ref(), track, v, freqs_hz, quantity)
    }
}
