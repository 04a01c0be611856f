//! [`LinearSystem`]: what every analysis asks of the matrices (receptances, sizes, a time-domain
//! simulation), for fixed-size, dynamic and compiled systems.

use num_complex::Complex64;

use super::matrices::{eliminate, DynSystem, FixedSystem, System};
use super::timedomain::{MeasuredProfile, Simulation, SimulationOptions};
use crate::ground::error::AnalysisError;
use crate::spectra::track::TrackSpectrum;

/// Matrices that can be solved in the frequency domain: what every analysis needs.
pub trait LinearSystem: Send + Sync {
    /// Numbers of coordinates, inputs and outputs.
    fn dims(&self) -> (usize, usize, usize);
    /// Longitudinal positions of the inputs (m).
    fn input_positions(&self) -> &[f64];
    /// Receptance of every coordinate to each input at `w` (rad/s),
    /// `(K - w^2 M + i w C)^-1 (-(Ku + i w Cu - w^2 Mu))`, written row-major (N x NI) into `out`.
    /// Returns false when the dynamic stiffness is singular at `w`.
    fn dof_receptance(&self, w: f64, out: &mut [Complex64]) -> bool;
    /// Receptance of every output to each input, `O` times the above, row-major (NO x NI).
    fn output_receptance(&self, w: f64, out: &mut [Complex64]) -> bool;
    /// The matrices with dynamic sizes.
    fn to_dyn(&self) -> DynSystem;
    /// A time-domain simulation on these matrices ([`crate::timedomain`]); fixed-size systems
    /// run the integrator on their own sizes, on the stack.
    fn simulate(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        length: f64,
        opts: &SimulationOptions,
    ) -> Result<Simulation, AnalysisError> {
        super::timedomain::simulate(&self.to_dyn(), track, v, length, opts)
    }
    /// A time-domain simulation on a measured profile ([`crate::timedomain::simulate_measured`]).
    fn simulate_measured(&self, run: &MeasuredRun) -> Result<Simulation, AnalysisError> {
        run.on(&self.to_dyn())
    }
}

/// A run on a measured profile: what [`LinearSystem::simulate_measured`] needs beside the
/// matrices.
pub struct MeasuredRun<'a> {
    /// The profile.
    pub profile: &'a MeasuredProfile,
    /// The channel of each input column.
    pub channels: &'a [model_frontend::Channel],
    /// The label of each input column.
    pub labels: &'a [String],
    /// Speed (m/s).
    pub v: f64,
    /// Length run (m); the whole profile when `None`.
    pub length: Option<f64>,
    /// Time step (s).
    pub dt: f64,
}

impl MeasuredRun<'_> {
    fn on<N: nalgebra::Dim, NI: nalgebra::Dim, NO: nalgebra::Dim>(
        &self,
        sys: &System<N, NI, NO>,
    ) -> Result<Simulation, AnalysisError>
    where
        nalgebra::DefaultAllocator: super::timedomain::Simulated<N, NI, NO>,
    {
        super::timedomain::simulate_measured(
            sys,
            self.profile,
            self.channels,
            self.labels,
            self.v,
            self.length,
            self.dt,
        )
    }
}

impl<const N: usize, const NI: usize, const NO: usize> LinearSystem for FixedSystem<N, NI, NO> {
    fn dims(&self) -> (usize, usize, usize) {
        (N, NI, NO)
    }

    fn input_positions(&self) -> &[f64] {
        self.input_positions.as_slice()
    }

    fn dof_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        let Some(h) = self.solve_rows(w) else {
            return false;
        };
        for (chunk, row) in out.chunks_exact_mut(NI).zip(&h) {
            chunk.copy_from_slice(row);
        }
        true
    }

    fn output_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        // Y = O D^-1 B = (D^-T O^T)^T B: NO right-hand sides instead of NI.
        let mut dt = self.dynamic_stiffness(w, true);
        let mut z = [[Complex64::new(0.0, 0.0); NO]; N];
        let o = self.out.as_slice();
        for (i, row) in z.iter_mut().enumerate() {
            for (slot, &v) in row.iter_mut().zip(&o[i * NO..(i + 1) * NO]) {
                *slot = Complex64::new(v, 0.0);
            }
        }
        if !eliminate(&mut dt, &mut z) {
            return false;
        }
        out[..NO * NI].fill(Complex64::new(0.0, 0.0));
        let (ku, cu, mu) = (self.ku.as_slice(), self.cu.as_slice(), self.mu.as_slice());
        for j in 0..NI {
            for i in 0..N {
                let (kk, cc, mm) = (ku[j * N + i], cu[j * N + i], mu[j * N + i]);
                if kk == 0.0 && cc == 0.0 && mm == 0.0 {
                    continue;
                }
                let b = Complex64::new(w * w * mm - kk, -w * cc);
                for (o, zz) in z[i].iter().enumerate() {
                    out[o * NI + j] += zz * b;
                }
            }
        }
        true
    }

    fn to_dyn(&self) -> DynSystem {
        System::to_dyn(self)
    }

    fn simulate(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        length: f64,
        opts: &SimulationOptions,
    ) -> Result<Simulation, AnalysisError> {
        super::timedomain::simulate(self, track, v, length, opts)
    }

    fn simulate_measured(&self, run: &MeasuredRun) -> Result<Simulation, AnalysisError> {
        run.on(self)
    }
}

impl LinearSystem for DynSystem {
    fn dims(&self) -> (usize, usize, usize) {
        self.sizes()
    }

    fn input_positions(&self) -> &[f64] {
        self.input_positions.as_slice()
    }

    fn dof_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        let Some(h) = self.receptance(w) else {
            return false;
        };
        let ni = h.ncols();
        for i in 0..h.nrows() {
            for j in 0..ni {
                out[i * ni + j] = h[(i, j)];
            }
        }
        true
    }

    fn output_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        let Some(h) = self.receptance(w) else {
            return false;
        };
        let o = self.out.map(|x| Complex64::new(x, 0.0)) * h;
        let ni = o.ncols();
        for r in 0..o.nrows() {
            for j in 0..ni {
                out[r * ni + j] = o[(r, j)];
            }
        }
        true
    }

    fn to_dyn(&self) -> DynSystem {
        self.clone()
    }
}

/// Fixed-size matrices with the output solver the compiler planned for their sparsity
/// (`vehicle!` code); everything else as [`FixedSystem`].
#[derive(Debug, Clone)]
pub struct CompiledSystem<const N: usize, const NI: usize, const NO: usize> {
    /// The matrices.
    pub system: FixedSystem<N, NI, NO>,
    /// The generated output receptance (falls back to the dense solve when a planned pivot
    /// is zero).
    pub solver: fn(&FixedSystem<N, NI, NO>, f64, &mut [Complex64]) -> bool,
}

impl<const N: usize, const NI: usize, const NO: usize> LinearSystem for CompiledSystem<N, NI, NO> {
    fn dims(&self) -> (usize, usize, usize) {
        (N, NI, NO)
    }

    fn input_positions(&self) -> &[f64] {
        self.system.input_positions.as_slice()
    }

    fn dof_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        self.system.dof_receptance(w, out)
    }

    fn output_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        (self.solver)(&self.system, w, out)
    }

    fn to_dyn(&self) -> DynSystem {
        self.system.to_dyn()
    }

    fn simulate(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        length: f64,
        opts: &SimulationOptions,
    ) -> Result<Simulation, AnalysisError> {
        self.system.simulate(track, v, length, opts)
    }

    fn simulate_measured(&self, run: &MeasuredRun) -> Result<Simulation, AnalysisError> {
        self.system.simulate_measured(run)
    }
}
