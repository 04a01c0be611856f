//! Frequency response of the outputs to the track: receptances, input delays, and PSD.
//!
//! `y(w) = O (K - w^2 M + i w C)^-1 (-(Ku + i w Cu)) e(w)`, `e_j = exp(-i w tau_j)` with
//! `tau_j = (xi_lead - xi_j) / V`: the leading (front-most) input has zero delay.

use num_complex::Complex64;

use crate::ground::error::{check_speed, AnalysisError};
use crate::spectra::track::TrackSpectrum;
use crate::system::LinearSystem;

/// What an output measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Quantity {
    /// Vertical displacement (m).
    Displacement,
    /// Vertical acceleration (m/s^2).
    #[default]
    Acceleration,
}

impl Quantity {
    /// The power of w that turns a displacement PSD into this quantity's PSD.
    pub fn w_power(self) -> i32 {
        match self {
            Quantity::Displacement => 0,
            Quantity::Acceleration => 4,
        }
    }
}

/// Delays of the inputs at speed `v` (m/s), relative to the front-most input.
pub fn delays(positions: &[f64], v: f64) -> Vec<f64> {
    let lead = positions.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    positions.iter().map(|x| (lead - x) / v).collect()
}

/// The derivatives of [`delays`] when the input positions move by `dpositions` (m per unit
/// of the parameter): `dtau_j = (dx_lead - dx_j) / v`.
pub fn delay_derivatives(positions: &[f64], dpositions: &[f64], v: f64) -> Vec<f64> {
    let lead = (0..positions.len())
        .max_by(|&a, &b| positions[a].total_cmp(&positions[b]))
        .unwrap_or(0);
    dpositions
        .iter()
        .map(|dx| (dpositions.get(lead).copied().unwrap_or(0.0) - dx) / v)
        .collect()
}

/// Evaluates output transfer functions at one speed; reuses its buffers, so the per-frequency
/// work allocates nothing beyond what the system's solve needs (nothing for fixed-size ones).
pub struct Response<'s, S: LinearSystem + ?Sized> {
    sys: &'s S,
    tau: Vec<f64>,
    y: Vec<Complex64>,
    phases: Vec<Complex64>,
    ni: usize,
    no: usize,
}

/// `|sum_j Y_oj e_j|^2` for each output row of `y` (row-major, `phases.len()` columns).
fn delayed_squared(y: &[Complex64], phases: &[Complex64], out: &mut [f64]) {
    for (slot, row) in out.iter_mut().zip(y.chunks_exact(phases.len())) {
        let acc: Complex64 = row.iter().zip(phases).map(|(a, e)| a * e).sum();
        *slot = acc.norm_sqr();
    }
}

/// The delay phases `e^{-i w tau_j}`.
fn phases(w: f64, tau: &[f64], out: &mut [Complex64]) {
    for (e, t) in out.iter_mut().zip(tau) {
        *e = Complex64::from_polar(1.0, -w * t);
    }
}

impl<'s, S: LinearSystem + ?Sized> Response<'s, S> {
    /// The response at speed `v` (m/s).
    pub fn new(sys: &'s S, v: f64) -> Result<Self, AnalysisError> {
        let v = check_speed(v)?;
        let (_, ni, no) = sys.dims();
        Ok(Response {
            sys,
            tau: delays(sys.input_positions(), v),
            y: vec![Complex64::new(0.0, 0.0); ni * no],
            phases: vec![Complex64::new(0.0, 0.0); ni],
            ni,
            no,
        })
    }

    /// Input delays (s).
    pub fn delays(&self) -> &[f64] {
        &self.tau
    }

    /// Output receptances to each input at `w`, row-major (NO x NI), before the delays.
    pub fn receptances(&mut self, w: f64) -> Option<&[Complex64]> {
        if self.sys.output_receptance(w, &mut self.y) {
            Some(&self.y)
        } else {
            None
        }
    }

    /// `|sum_j Y_oj(w) e^{-i w tau_j}|^2` for each output: the displacement response to a
    /// unit track amplitude. False when the dynamic stiffness is singular at `w`.
    pub fn transfer_squared(&mut self, w: f64, out: &mut [f64]) -> bool {
        if !self.sys.output_receptance(w, &mut self.y) {
            return false;
        }
        phases(w, &self.tau, &mut self.phases);
        delayed_squared(&self.y[..self.no * self.ni], &self.phases, out);
        true
    }
}

/// Output receptances on a frequency grid, computed once per parameter set and reused for
/// the PSD at any speed (they do not depend on V).
#[derive(Debug, Clone)]
pub struct ReceptanceTable {
    /// The grid (Hz).
    pub freqs_hz: Vec<f64>,
    positions: Vec<f64>,
    ni: usize,
    no: usize,
    y: Vec<Complex64>,
}

impl ReceptanceTable {
    /// Receptances of `sys` at each frequency of `freqs_hz`.
    pub fn new<S: LinearSystem + ?Sized>(sys: &S, freqs_hz: &[f64]) -> Result<Self, AnalysisError> {
        let (_, ni, no) = sys.dims();
        let mut y = vec![Complex64::new(0.0, 0.0); ni * no * freqs_hz.len()];
        for (k, f) in freqs_hz.iter().enumerate() {
            if !(f.is_finite() && *f >= 0.0) {
                return Err(AnalysisError::out_of_range(
                    "frequency (Hz)",
                    f,
                    "a finite frequency >= 0",
                ));
            }
            let w = 2.0 * std::f64::consts::PI * f;
            if !sys.output_receptance(w, &mut y[k * ni * no..(k + 1) * ni * no]) {
                return Err(AnalysisError::SingularAt { hz: Some(*f) });
            }
        }
        Ok(ReceptanceTable {
            freqs_hz: freqs_hz.to_vec(),
            positions: sys.input_positions().to_vec(),
            ni,
            no,
            y,
        })
    }

    /// One-sided PSD per Hz of each output at speed `v` (m/s): `psd[output][frequency]`, in
    /// (m/s^2)^2/Hz for acceleration. Its integral over f is the variance:
    /// `2 G(w) w^4 |y(w)|^2` at `w = 2 pi f` (docs/model.md section 7 with `dw = 2 pi df`).
    pub fn psd(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        quantity: Quantity,
    ) -> Result<Vec<Vec<f64>>, AnalysisError> {
        let v = check_speed(v)?;
        let tau = delays(&self.positions, v);
        let mut out = vec![vec![0.0; self.freqs_hz.len()]; self.no];
        let mut e = vec![Complex64::new(0.0, 0.0); self.ni];
        let mut squared = vec![0.0; self.no];
        for (k, f) in self.freqs_hz.iter().enumerate() {
            let w = 2.0 * std::f64::consts::PI * f;
            let g = 2.0 * track.angular_psd_times_w_power(w, v, quantity.w_power());
            phases(w, &tau, &mut e);
            delayed_squared(
                &self.y[k * self.ni * self.no..(k + 1) * self.ni * self.no],
                &e,
                &mut squared,
            );
            for (row, s2) in out.iter_mut().zip(&squared) {
                row[k] = g * s2;
            }
        }
        Ok(out)
    }
}

/// One-sided PSD per Hz of each output at speed `v` on `freqs_hz` (see [`ReceptanceTable::psd`]).
pub fn psd<S: LinearSystem + ?Sized>(
    sys: &S,
    track: &dyn TrackSpectrum,
    v: f64,
    freqs_hz: &[f64],
    quantity: Quantity,
) -> Result<Vec<Vec<f64>>, AnalysisError> {
    check_speed(v)?;
    ReceptanceTable::new(sys, freqs_hz)?.psd(track, v, quantity)
}
