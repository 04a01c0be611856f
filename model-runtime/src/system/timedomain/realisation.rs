//! Random track profiles with a given spectrum, by harmonic superposition evaluated with an
//! inverse FFT on a uniform grid.
//!
//! `r(x) = sum_k a_k cos(2 pi n_k x + phi_k)`, `n_k = k / L` (1/m) over the band
//! `[1/lambda_max, 1/lambda_min]`, `phi_k` uniform on `[0, 2 pi)` from a seeded generator, and
//! `a_k = sqrt(2 Phi(n_k) dn)` with `Phi(n) = 2 S(2 pi n)` the one-sided density per cycle/m
//! (railvib's convention, [`crate::track`]): so `E[r^2] = sum a_k^2 / 2 = (1/pi) int S dOmega`
//! over the band, and the profile's PSD matches the spectrum there. The profile is periodic
//! with period L (the FFT length times the grid step), longer than the simulated track.

use std::f64::consts::PI;

use num_complex::Complex64;
use rustfft::FftPlanner;

use crate::ground::error::AnalysisError;
use crate::spectra::track::TrackSpectrum;

/// The most grid points of a profile (the inverse FFT's length): 2^24, 839 km on the
/// default 5 cm grid.
pub const MAX_PROFILE_POINTS: usize = 1 << 24;
/// The memory of a profile's generation per grid point (bytes): the spectrum, the FFT's
/// scratch and its twiddles (16 bytes each).
pub const PROFILE_BYTES_PER_POINT: usize = 48;

/// How a profile is generated.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileOptions {
    /// Shortest wavelength (m).
    pub lambda_min: f64,
    /// Longest wavelength (m).
    pub lambda_max: f64,
    /// Grid step (m); the profile is interpolated linearly between grid points.
    pub dx: f64,
    /// Seed of the random phases.
    pub seed: u64,
}

impl Default for ProfileOptions {
    /// Wavelengths 1-200 m (at 200 km/h: 0.28-56 Hz), a 5 cm grid.
    fn default() -> Self {
        ProfileOptions {
            lambda_min: 1.0,
            lambda_max: 200.0,
            dx: 0.05,
            seed: 1,
        }
    }
}

impl ProfileOptions {
    /// Checks the grid and the band: `4 dx <= lambda_min < lambda_max`.
    pub fn validate(&self) -> Result<(), AnalysisError> {
        let (dx, lo, hi) = (self.dx, self.lambda_min, self.lambda_max);
        if dx.is_finite() && dx > 0.0 && lo >= 4.0 * dx && hi > lo && hi.is_finite() {
            return Ok(());
        }
        Err(AnalysisError::out_of_range(
            "wavelengths (m)",
            format!("{lo}-{hi} on a {dx} m grid"),
            "4 dx <= lambda_min < lambda_max, finite",
        ))
    }
}

/// A vertical track profile on a uniform grid (m), periodic.
#[derive(Debug, Clone)]
pub struct Profile {
    /// Heights (m) at `x = i dx`.
    pub z: Vec<f64>,
    /// Grid step (m).
    pub dx: f64,
}

/// A spectrum zeroed outside a wavelength band: what a profile of that band realises.
pub struct BandLimited<'t> {
    /// The spectrum.
    pub inner: &'t dyn TrackSpectrum,
    /// Shortest wavelength (m).
    pub lambda_min: f64,
    /// Longest wavelength (m).
    pub lambda_max: f64,
}

impl TrackSpectrum for BandLimited<'_> {
    fn wavenumber_psd(&self, omega: f64) -> f64 {
        let (lo, hi) = self.band().unwrap_or((0.0, f64::INFINITY));
        if omega < lo || omega > hi {
            0.0
        } else {
            self.inner.wavenumber_psd(omega)
        }
    }

    fn band(&self) -> Option<(f64, f64)> {
        let (lo, hi) = (2.0 * PI / self.lambda_max, 2.0 * PI / self.lambda_min);
        Some(match self.inner.band() {
            Some((a, b)) => (lo.max(a), hi.min(b)),
            None => (lo, hi),
        })
    }

    fn describe(&self) -> String {
        format!(
            "{}, wavelengths {}-{} m",
            self.inner.describe(),
            self.lambda_min,
            self.lambda_max
        )
    }
}

/// SplitMix64: a small, well-mixed, seedable generator (Steele, Lea and Flood 2014).
struct SplitMix(u64);

impl SplitMix {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

impl Profile {
    /// The grid points (the FFT's length, a power of two) of a profile at least `length` m
    /// long, as a float (it may be past any integer's range before it is checked).
    pub fn grid_points(length: f64, opts: &ProfileOptions) -> f64 {
        let needed = (length.max(opts.lambda_max) / opts.dx).ceil() + 2.0;
        needed.log2().ceil().exp2()
    }

    /// A realisation of `track` at least `length` metres long.
    pub fn generate(
        track: &dyn TrackSpectrum,
        length: f64,
        opts: &ProfileOptions,
    ) -> Result<Profile, AnalysisError> {
        if !(length.is_finite() && length > 0.0 && length <= 1e7) {
            return Err(AnalysisError::out_of_range(
                "track length (m)",
                length,
                "0 < length <= 1e7 m",
            ));
        }
        opts.validate()?;
        let ProfileOptions {
            lambda_min,
            lambda_max,
            dx,
            seed,
        } = *opts;
        let points = Self::grid_points(length, opts);
        if points.is_nan() || points > MAX_PROFILE_POINTS as f64 {
            return Err(AnalysisError::out_of_range(
                "profile grid points",
                points,
                format!("at most {MAX_PROFILE_POINTS}: use a coarser grid or a shorter track"),
            ));
        }
        let n = points as usize;
        let period = n as f64 * dx;
        let dn = 1.0 / period;
        let mut spectrum = vec![Complex64::new(0.0, 0.0); n];
        let mut rng = SplitMix(seed);
        let (k_lo, k_hi) = (
            (1.0 / (lambda_max * dn)).ceil() as usize,
            ((1.0 / (lambda_min * dn)).floor() as usize).min(n / 2 - 1),
        );
        for (k, slot) in spectrum
            .iter_mut()
            .enumerate()
            .take(k_hi + 1)
            .skip(k_lo.max(1))
        {
            let nk = k as f64 * dn;
            let phi = 2.0 * track.wavenumber_psd(2.0 * PI * nk);
            let a = (2.0 * phi * dn).sqrt();
            let phase = 2.0 * PI * rng.next_f64();
            // cos(2 pi k i / n + phase) = Re(e^{i phase} e^{2 pi i k i / n}).
            *slot = Complex64::from_polar(a, phase);
        }
        FftPlanner::new().plan_fft_inverse(n).process(&mut spectrum);
        Ok(Profile {
            z: spectrum.iter().map(|c| c.re).collect(),
            dx,
        })
    }

    /// Height and slope at `x` (m), linear between grid points, periodic.
    pub fn at(&self, x: f64) -> (f64, f64) {
        let n = self.z.len();
        let s = (x / self.dx).rem_euclid(n as f64);
        let i = (s.floor() as usize).min(n - 1);
        let t = s - i as f64;
        let (a, b) = (self.z[i], self.z[(i + 1) % n]);
        (a + t * (b - a), (b - a) / self.dx)
    }
}
