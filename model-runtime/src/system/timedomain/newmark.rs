//! Newmark integration of `M q'' + C q' + K q = -(Ku u + Cu u')` on a track profile: on the
//! generated fixed-size matrices (no allocation per step), or on a loaded file's.
//!
//! The average-acceleration scheme (gamma = 1/2, beta = 1/4) is unconditionally stable and
//! second order; its relative period error is `(w h)^2 / 12`, 3e-4 at 10 Hz for the default
//! step h = 1 ms, and it adds no numerical damping. The effective stiffness is factorised
//! once; each step is one fixed-size solve (no allocation). Each input meets the same profile
//! with its delay: `u_j(t) = r(V t - d_j)`, `d_j` its distance behind the leading input,
//! `u_j' = V r'`. The run starts from the static position on the profile and the first
//! `transient_s` seconds are discarded. A system that is not symmetric is first checked for
//! growing modes (module `stability`).

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, U1};

/// The allocations the integration of a system of `N` coordinates, `NI` input columns and
/// `NO` outputs makes: its matrices and its state, input and output vectors.
pub trait Simulated<N: Dim, NI: Dim, NO: Dim>:
    Allocator<N, N> + Allocator<N, NI> + Allocator<NO, N> + Allocator<N> + Allocator<NI> + Allocator<NO>
{
}

impl<N: Dim, NI: Dim, NO: Dim, A> Simulated<N, NI, NO> for A where
    A: Allocator<N, N>
        + Allocator<N, NI>
        + Allocator<NO, N>
        + Allocator<N>
        + Allocator<NI>
        + Allocator<NO>
{
}

use model_frontend::Channel;

use super::measured::MeasuredProfile;
use super::realisation::{Profile, ProfileOptions};
use crate::ground::error::{check_speed, AnalysisError, SimulationFailure};
use crate::spectra::track::TrackSpectrum;
use crate::system::matrices::System;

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

/// An inerter with a track end needs the track's acceleration, which a realisation on a
/// grid does not have (its spectrum does not decay): refused.
fn refuse_track_inertance(mu: &[f64]) -> Result<(), AnalysisError> {
    if mu.iter().any(|&x| x != 0.0) {
        Err(AnalysisError::Simulation(
            SimulationFailure::TrackAcceleration,
        ))
    } else {
        Ok(())
    }
}

/// Checks the step, the run-in and the track length.
fn check_options(opts: &SimulationOptions, length: f64) -> Result<(), AnalysisError> {
    let h = opts.dt;
    if !(h.is_finite() && h > 0.0 && h <= 0.1) {
        return Err(AnalysisError::out_of_range(
            "time step (s)",
            h,
            "0 < dt <= 0.1 s",
        ));
    }
    if !(opts.transient_s.is_finite() && opts.transient_s >= 0.0) {
        return Err(AnalysisError::out_of_range(
            "transient (s)",
            opts.transient_s,
            "a finite value >= 0",
        ));
    }
    if !(length.is_finite() && length > 0.0) {
        return Err(AnalysisError::out_of_range(
            "track length (m)",
            length,
            "a positive length",
        ));
    }
    Ok(())
}

/// Refuses what no profile can drive: a track inertance, or growth (checked for a system
/// that is not symmetric).
fn check_system<N: Dim, NI: Dim, NO: Dim>(sys: &System<N, NI, NO>) -> Result<(), AnalysisError>
where
    DefaultAllocator: Simulated<N, NI, NO>,
{
    refuse_track_inertance(sys.mu.as_slice())?;
    if !sys.is_symmetric() {
        super::stability::refuse_unstable(&sys.to_dyn())?;
    }
    Ok(())
}

/// Distances of the inputs behind the leading one (m).
fn behind(positions: &[f64]) -> Vec<f64> {
    let lead = positions.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    positions.iter().map(|x| lead - x).collect()
}

/// Simulates `sys` (generated fixed-size matrices, on the stack, or a file's dynamic ones) at
/// speed `v` (m/s) over `length` metres of a realisation of `track`.
pub fn simulate<N: Dim, NI: Dim, NO: Dim>(
    sys: &System<N, NI, NO>,
    track: &dyn TrackSpectrum,
    v: f64,
    length: f64,
    opts: &SimulationOptions,
) -> Result<Simulation, AnalysisError>
where
    DefaultAllocator: Simulated<N, NI, NO>,
{
    check_system(sys)?;
    let v = check_speed(v)?;
    let h = opts.dt;
    check_options(opts, length)?;
    let behind = behind(sys.input_positions.as_slice());
    let span = behind.iter().copied().fold(0.0, f64::max);
    let total = v * opts.transient_s + length;
    let steps = (total / (v * h)).ceil();
    let recorded = (length / (v * h)).floor();
    let profile_length = total + span + 1.0;
    super::budget::Size {
        profile: Some((profile_length, &opts.profile)),
        steps,
        recorded,
        series: sys.ku.ncols() + sys.out.nrows(),
        dofs: sys.k.nrows(),
    }
    .check()?;
    // The profile starts `span` behind the leading axle, so every axle stays on it.
    let profile = Profile::generate(track, profile_length, &opts.profile)?;
    integrate(sys, h, steps as usize, recorded as usize, |j, t| {
        let (z, slope) = profile.at(span + v * t - behind[j]);
        (z, v * slope)
    })
}

/// Simulates `sys` at speed `v` (m/s) on a measured profile: input column `j` sees its
/// channel `channels[j]` of `profile` (its label `labels[j]`, for messages). The vehicle
/// stands on level track at the profile's first values, its leading axle at the first row;
/// it then runs `length` metres (the whole profile when `None`), every step recorded: there
/// is no run-in, since the start is an equilibrium.
pub fn simulate_measured<N: Dim, NI: Dim, NO: Dim>(
    sys: &System<N, NI, NO>,
    profile: &MeasuredProfile,
    channels: &[Channel],
    labels: &[String],
    v: f64,
    length: Option<f64>,
    dt: f64,
) -> Result<Simulation, AnalysisError>
where
    DefaultAllocator: Simulated<N, NI, NO>,
{
    check_system(sys)?;
    let v = check_speed(v)?;
    if let Some(c) = channels.iter().copied().find(|&c| !profile.has(c)) {
        return Err(AnalysisError::MissingProfileChannel {
            channel: c.name().to_string(),
            columns: super::super::channels::labels_of(labels, channels, c),
            profile: profile.name().to_string(),
            column: MeasuredProfile::column_for(c).to_string(),
        });
    }
    let (x0, x1) = profile.extent();
    let length = length.unwrap_or(x1 - x0);
    let opts = SimulationOptions {
        dt,
        transient_s: 0.0,
        ..Default::default()
    };
    check_options(&opts, length)?;
    if length > x1 - x0 {
        return Err(AnalysisError::out_of_range(
            "track length (m)",
            length,
            format!("at most the profile's {} m", x1 - x0),
        ));
    }
    // Whole steps, not one short where the length is a whole number of steps but for rounding.
    let steps = (length / (v * dt) * (1.0 + 1e-12)).floor();
    super::budget::Size {
        profile: None,
        steps,
        recorded: steps,
        series: sys.ku.ncols() + sys.out.nrows(),
        dofs: sys.k.nrows(),
    }
    .check()?;
    let behind = behind(sys.input_positions.as_slice());
    integrate(sys, dt, steps as usize, steps as usize, |j, t| {
        let (z, slope) = profile
            .at(channels[j], x0 + v * t - behind[j])
            .unwrap_or_default();
        (z, v * slope)
    })
}

/// The Newmark run: `steps` steps of `h`, the last `recorded` kept; `road(j, t)` is input
/// column `j`'s value and rate at time `t`. Starts from the static position on the road at
/// `t = 0`, at rest.
fn integrate<N: Dim, NI: Dim, NO: Dim>(
    sys: &System<N, NI, NO>,
    h: f64,
    steps: usize,
    recorded: usize,
    road: impl Fn(usize, f64) -> (f64, f64),
) -> Result<Simulation, AnalysisError>
where
    DefaultAllocator: Simulated<N, NI, NO>,
{
    let (n_dim, ni_dim) = sys.ku.shape_generic();
    let no = sys.out.nrows();
    let ni = ni_dim.value();
    let zeros_i = || OVector::<f64, NI>::zeros_generic(ni_dim, U1);
    let zeros_n = || OVector::<f64, N>::zeros_generic(n_dim, U1);
    let input = |t: f64, u: &mut OVector<f64, NI>, du: &mut OVector<f64, NI>| {
        for j in 0..ni {
            (u[j], du[j]) = road(j, t);
        }
    };
    let force = |u: &OVector<f64, NI>, du: &OVector<f64, NI>| -(&sys.ku * u + &sys.cu * du);

    let (gamma, beta) = (0.5, 0.25);
    let (a0, a1, a2) = (1.0 / (beta * h * h), 1.0 / (beta * h), 0.5 / beta - 1.0);
    let (b0, b1, b2) = (
        gamma / (beta * h),
        gamma / beta - 1.0,
        h * (0.5 * gamma / beta - 1.0),
    );
    let k_eff = &sys.k + &sys.c * b0 + &sys.m * a0;
    let singular =
        |what: &'static str| AnalysisError::Simulation(SimulationFailure::Singular(what));
    let lu = Lu::new(k_eff).ok_or_else(|| singular("the effective stiffness"))?;
    let (mut u, mut du) = (zeros_i(), zeros_i());
    input(0.0, &mut u, &mut du);
    let mut q = Lu::new(sys.k.clone())
        .ok_or_else(|| singular("K"))?
        .solve(&(-(&sys.ku * &u)));
    let mut qd = zeros_n();
    // A massless coordinate has no acceleration of its own (its row of M is zero and the
    // average-acceleration step never reads it): start it at 0.
    let mut m0 = sys.m.clone();
    for i in 0..n_dim.value() {
        if (0..n_dim.value()).all(|j| m0[(i, j)] == 0.0) {
            m0[(i, i)] = 1.0;
        }
    }
    let mut qdd = Lu::new(m0)
        .ok_or_else(|| singular("M"))?
        .solve(&(force(&u, &du) - &sys.k * &q));

    let first = steps - recorded;
    let mut acceleration = vec![Vec::with_capacity(recorded); no];
    let mut inputs = vec![Vec::with_capacity(recorded); ni];
    for n in 1..=steps {
        let t = n as f64 * h;
        input(t, &mut u, &mut du);
        let rhs = force(&u, &du)
            + &sys.m * (&q * a0 + &qd * a1 + &qdd * a2)
            + &sys.c * (&q * b0 + &qd * b1 + &qdd * b2);
        let q_next = lu.solve(&rhs);
        let qdd_next = (&q_next - &q) * a0 - &qd * a1 - &qdd * a2;
        qd += (&qdd * (1.0 - gamma) + &qdd_next * gamma) * h;
        q = q_next;
        qdd = qdd_next;
        if n > first {
            let a = &sys.out * &qdd;
            for (o, series) in acceleration.iter_mut().enumerate() {
                series.push(a[o]);
            }
            for (j, series) in inputs.iter_mut().enumerate() {
                series.push(u[j]);
            }
        }
    }
    if acceleration.iter().flatten().any(|a| !a.is_finite()) {
        return Err(AnalysisError::Simulation(SimulationFailure::Diverged));
    }
    Ok(Simulation {
        dt: h,
        acceleration,
        inputs,
    })
}

/// LU factors with partial pivoting, of either size (on the stack for fixed sizes).
struct Lu<N: Dim>
where
    DefaultAllocator: Allocator<N, N> + Allocator<N>,
{
    a: OMatrix<f64, N, N>,
    perm: OVector<usize, N>,
}

impl<N: Dim> Lu<N>
where
    DefaultAllocator: Allocator<N, N> + Allocator<N>,
{
    /// Factorises `a`; `None` when a pivot vanishes relative to the matrix's scale.
    fn new(mut a: OMatrix<f64, N, N>) -> Option<Self> {
        let scale = a.amax();
        let (dim, _) = a.shape_generic();
        let n = dim.value();
        let mut perm = OVector::<usize, N>::from_fn_generic(dim, U1, |i, _| i);
        for k in 0..n {
            let p = (k..n).max_by(|&i, &j| a[(i, k)].abs().total_cmp(&a[(j, k)].abs()))?;
            // Also refuses NaN pivots.
            if a[(p, k)].abs().partial_cmp(&(1e-14 * scale)) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            if p != k {
                a.swap_rows(p, k);
                perm.swap_rows(p, k);
            }
            for i in k + 1..n {
                let f = a[(i, k)] / a[(k, k)];
                a[(i, k)] = f;
                for j in k + 1..n {
                    a[(i, j)] -= f * a[(k, j)];
                }
            }
        }
        Some(Lu { a, perm })
    }

    /// Solves `A x = b`.
    fn solve(&self, b: &OVector<f64, N>) -> OVector<f64, N> {
        let (dim, _) = self.a.shape_generic();
        let n = dim.value();
        let mut x = OVector::<f64, N>::from_fn_generic(dim, U1, |i, _| b[self.perm[i]]);
        for i in 0..n {
            for j in 0..i {
                x[i] -= self.a[(i, j)] * x[j];
            }
        }
        for i in (0..n).rev() {
            for j in i + 1..n {
                x[i] -= self.a[(i, j)] * x[j];
            }
            x[i] /= self.a[(i, i)];
        }
        x
    }
}
