//! Newmark integration of `M q'' + C q' + K q = -(Ku u + Cu u')` on a track profile, on the
//! generated fixed-size matrices.
//!
//! The average-acceleration scheme (gamma = 1/2, beta = 1/4) is unconditionally stable and
//! second order; its relative period error is `(w h)^2 / 12`, 3e-4 at 10 Hz for the default
//! step h = 1 ms, and it adds no numerical damping. The effective stiffness is factorised
//! once; each step is one fixed-size solve (no allocation). Each input meets the same profile
//! with its delay: `u_j(t) = r(V t - d_j)`, `d_j` its distance behind the leading input,
//! `u_j' = V r'`. The run starts from the static position on the profile and the first
//! `transient_s` seconds are discarded.

use nalgebra::{SMatrix, SVector};

use super::realisation::{Profile, ProfileOptions};
use crate::error::{check_speed, AnalysisError};
use crate::system::FixedSystem;
use crate::track::TrackSpectrum;

/// Step, transient and profile of a simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationOptions {
    /// Time step (s).
    pub dt: f64,
    /// Time simulated and discarded before recording (s).
    pub transient_s: f64,
    /// The profile's band, grid and seed.
    pub profile: ProfileOptions,
}

impl Default for SimulationOptions {
    fn default() -> Self {
        SimulationOptions {
            dt: 1e-3,
            transient_s: 20.0,
            profile: ProfileOptions::default(),
        }
    }
}

/// Recorded time histories.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// Time step (s).
    pub dt: f64,
    /// Vertical acceleration of each output (m/s^2), one value per step.
    pub acceleration: Vec<Vec<f64>>,
    /// Track height under each input (m), one value per step.
    pub inputs: Vec<Vec<f64>>,
}

/// Simulates `sys` at speed `v` (m/s) over `length` metres of a realisation of `track`.
pub fn simulate<const N: usize, const NI: usize, const NO: usize>(
    sys: &FixedSystem<N, NI, NO>,
    track: &dyn TrackSpectrum,
    v: f64,
    length: f64,
    opts: &SimulationOptions,
) -> Result<Simulation, AnalysisError> {
    let v = check_speed(v)?;
    let h = opts.dt;
    if !(h.is_finite() && h > 0.0 && h <= 0.1) {
        return Err(AnalysisError::BadArgument(format!(
            "time step {h} s: need 0 < dt <= 0.1 s"
        )));
    }
    if !(opts.transient_s.is_finite() && opts.transient_s >= 0.0) {
        return Err(AnalysisError::BadArgument(format!(
            "transient {} s: need a finite value >= 0",
            opts.transient_s
        )));
    }
    if !(length.is_finite() && length > 0.0) {
        return Err(AnalysisError::BadArgument(format!(
            "track length {length} m: need a positive length"
        )));
    }
    let lead = sys
        .input_positions
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let behind: SVector<f64, NI> = sys.input_positions.map(|x| lead - x);
    let span = behind.iter().copied().fold(0.0, f64::max);
    let start = v * opts.transient_s;
    let total = start + length;
    let steps = (total / (v * h)).ceil() as usize;
    let recorded = (length / (v * h)).floor() as usize;
    if steps > 200_000_000 {
        return Err(AnalysisError::BadArgument(format!(
            "{steps} steps: use a larger step or a shorter track"
        )));
    }
    // The profile starts `span` behind the leading axle, so every axle stays on it.
    let profile = Profile::generate(track, total + span + 1.0, &opts.profile)?;
    let input = |t: f64| {
        let mut u = SVector::<f64, NI>::zeros();
        let mut du = SVector::<f64, NI>::zeros();
        for j in 0..NI {
            let (z, slope) = profile.at(span + v * t - behind[j]);
            u[j] = z;
            du[j] = v * slope;
        }
        (u, du)
    };
    let force = |u: &SVector<f64, NI>, du: &SVector<f64, NI>| -(sys.ku * u + sys.cu * du);

    let (gamma, beta) = (0.5, 0.25);
    let k_eff = sys.k + sys.c * (gamma / (beta * h)) + sys.m * (1.0 / (beta * h * h));
    let singular = |what: &str| AnalysisError::BadArgument(format!("{what} is singular"));
    let lu = Lu::new(k_eff).ok_or_else(|| singular("the effective stiffness"))?;
    let (u0, du0) = input(0.0);
    let mut q = Lu::new(sys.k)
        .ok_or_else(|| singular("K"))?
        .solve(&(-(sys.ku * u0)));
    let mut qd = SVector::<f64, N>::zeros();
    let mut qdd = Lu::new(sys.m)
        .ok_or_else(|| singular("M"))?
        .solve(&(force(&u0, &du0) - sys.k * q));

    let first = steps - recorded;
    let mut acceleration = vec![Vec::with_capacity(recorded); NO];
    let mut inputs = vec![Vec::with_capacity(recorded); NI];
    for n in 1..=steps {
        let t = n as f64 * h;
        let (u, du) = input(t);
        let rhs = force(&u, &du)
            + sys.m
                * (q * (1.0 / (beta * h * h)) + qd * (1.0 / (beta * h)) + qdd * (0.5 / beta - 1.0))
            + sys.c
                * (q * (gamma / (beta * h))
                    + qd * (gamma / beta - 1.0)
                    + qdd * (h * (0.5 * gamma / beta - 1.0)));
        let q_next = lu.solve(&rhs);
        let qdd_next = (q_next - q) * (1.0 / (beta * h * h))
            - qd * (1.0 / (beta * h))
            - qdd * (0.5 / beta - 1.0);
        qd += (qdd * (1.0 - gamma) + qdd_next * gamma) * h;
        q = q_next;
        qdd = qdd_next;
        if n > first {
            let a = sys.out * qdd;
            for (o, series) in acceleration.iter_mut().enumerate() {
                series.push(a[o]);
            }
            for (j, series) in inputs.iter_mut().enumerate() {
                series.push(u[j]);
            }
        }
    }
    if acceleration.iter().flatten().any(|a| !a.is_finite()) {
        return Err(AnalysisError::BadArgument(
            "the simulation diverged (non-finite acceleration)".into(),
        ));
    }
    Ok(Simulation {
        dt: h,
        acceleration,
        inputs,
    })
}

/// LU factors with partial pivoting of a fixed-size matrix, on the stack.
struct Lu<const N: usize> {
    a: SMatrix<f64, N, N>,
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factorises `a`; `None` when a pivot vanishes relative to the matrix's scale.
    fn new(mut a: SMatrix<f64, N, N>) -> Option<Self> {
        let scale = a.amax();
        let mut perm = [0usize; N];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        for k in 0..N {
            let p = (k..N).max_by(|&i, &j| a[(i, k)].abs().total_cmp(&a[(j, k)].abs()))?;
            // Also refuses NaN pivots.
            if a[(p, k)].abs().partial_cmp(&(1e-14 * scale)) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            if p != k {
                a.swap_rows(p, k);
                perm.swap(p, k);
            }
            for i in k + 1..N {
                let f = a[(i, k)] / a[(k, k)];
                a[(i, k)] = f;
                for j in k + 1..N {
                    a[(i, j)] -= f * a[(k, j)];
                }
            }
        }
        Some(Lu { a, perm })
    }

    /// Solves `A x = b`.
    fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let mut x = SVector::<f64, N>::from_fn(|i, _| b[self.perm[i]]);
        for i in 0..N {
            for j in 0..i {
                x[i] -= self.a[(i, j)] * x[j];
            }
        }
        for i in (0..N).rev() {
            for j in i + 1..N {
                x[i] -= self.a[(i, j)] * x[j];
            }
            x[i] /= self.a[(i, i)];
        }
        x
    }
}
