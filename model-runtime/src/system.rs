//! System matrices `M q'' + C q' + K q = -(Cu u' + Ku u)`, `y = O q`: fixed-size and dynamic.

use nalgebra::{DMatrix, DVector, SMatrix, SVector};
use num_complex::Complex64;

/// Matrices that can be solved in the frequency domain: what every analysis needs.
pub trait LinearSystem: Send + Sync {
    /// Numbers of coordinates, inputs and outputs.
    fn dims(&self) -> (usize, usize, usize);
    /// Longitudinal positions of the inputs (m).
    fn input_positions(&self) -> &[f64];
    /// Receptance of every coordinate to each input at `w` (rad/s),
    /// `(K - w^2 M + i w C)^-1 (-(Ku + i w Cu))`, written row-major (N x NI) into `out`.
    /// Returns false when the dynamic stiffness is singular at `w`.
    fn dof_receptance(&self, w: f64, out: &mut [Complex64]) -> bool;
    /// Receptance of every output to each input, `O` times the above, row-major (NO x NI).
    fn output_receptance(&self, w: f64, out: &mut [Complex64]) -> bool;
    /// The matrices with dynamic sizes.
    fn to_dyn(&self) -> DynSystem;
}

/// Matrices of a vehicle with `N` coordinates, `NI` inputs and `NO` outputs, fixed-size.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedSystem<const N: usize, const NI: usize, const NO: usize> {
    /// Mass matrix.
    pub m: SMatrix<f64, N, N>,
    /// Damping matrix.
    pub c: SMatrix<f64, N, N>,
    /// Stiffness matrix.
    pub k: SMatrix<f64, N, N>,
    /// Stiffness coupling to the inputs.
    pub ku: SMatrix<f64, N, NI>,
    /// Damping coupling to the inputs.
    pub cu: SMatrix<f64, N, NI>,
    /// Output rows: vertical displacement at each output point.
    pub out: SMatrix<f64, NO, N>,
    /// Longitudinal positions of the inputs (m, positive to the front).
    pub input_positions: SVector<f64, NI>,
}

impl<const N: usize, const NI: usize, const NO: usize> FixedSystem<N, NI, NO> {
    /// All matrices zero.
    pub fn zeros() -> Self {
        FixedSystem {
            m: SMatrix::zeros(),
            c: SMatrix::zeros(),
            k: SMatrix::zeros(),
            ku: SMatrix::zeros(),
            cu: SMatrix::zeros(),
            out: SMatrix::zeros(),
            input_positions: SVector::zeros(),
        }
    }

    /// The same matrices with dynamic sizes.
    pub fn to_dyn(&self) -> DynSystem {
        DynSystem {
            m: DMatrix::from_column_slice(N, N, self.m.as_slice()),
            c: DMatrix::from_column_slice(N, N, self.c.as_slice()),
            k: DMatrix::from_column_slice(N, N, self.k.as_slice()),
            ku: DMatrix::from_column_slice(N, NI, self.ku.as_slice()),
            cu: DMatrix::from_column_slice(N, NI, self.cu.as_slice()),
            out: DMatrix::from_column_slice(NO, N, self.out.as_slice()),
            input_positions: DVector::from_column_slice(self.input_positions.as_slice()),
        }
    }
}

impl<const N: usize, const NI: usize, const NO: usize> FixedSystem<N, NI, NO> {
    /// Coordinate receptances at `w` as a fixed-size matrix; no heap allocation.
    pub fn receptance(&self, w: f64) -> Option<SMatrix<Complex64, N, NI>> {
        let d = SMatrix::<Complex64, N, N>::from_fn(|i, j| {
            Complex64::new(self.k[(i, j)] - w * w * self.m[(i, j)], w * self.c[(i, j)])
        });
        let rhs = SMatrix::<Complex64, N, NI>::from_fn(|i, j| {
            Complex64::new(-self.ku[(i, j)], -w * self.cu[(i, j)])
        });
        solve(d, rhs)
    }
}

/// Solves `d x = rhs` by Gaussian elimination with partial pivoting, in place on the stack.
fn solve<const N: usize, const NI: usize>(
    mut d: SMatrix<Complex64, N, N>,
    mut rhs: SMatrix<Complex64, N, NI>,
) -> Option<SMatrix<Complex64, N, NI>> {
    for col in 0..N {
        let pivot =
            (col..N).max_by(|&a, &b| d[(a, col)].norm_sqr().total_cmp(&d[(b, col)].norm_sqr()))?;
        if d[(pivot, col)].norm_sqr() == 0.0 {
            return None;
        }
        if pivot != col {
            d.swap_rows(pivot, col);
            rhs.swap_rows(pivot, col);
        }
        let inv = d[(col, col)].inv();
        for row in col + 1..N {
            let factor = d[(row, col)] * inv;
            if factor == Complex64::new(0.0, 0.0) {
                continue;
            }
            for k in col + 1..N {
                let v = d[(col, k)];
                d[(row, k)] -= factor * v;
            }
            for k in 0..NI {
                let v = rhs[(col, k)];
                rhs[(row, k)] -= factor * v;
            }
        }
    }
    for col in (0..N).rev() {
        let inv = d[(col, col)].inv();
        for k in 0..NI {
            let mut acc = rhs[(col, k)];
            for j in col + 1..N {
                acc -= d[(col, j)] * rhs[(j, k)];
            }
            rhs[(col, k)] = acc * inv;
        }
    }
    Some(rhs)
}

impl<const N: usize, const NI: usize, const NO: usize> LinearSystem for FixedSystem<N, NI, NO> {
    fn dims(&self) -> (usize, usize, usize) {
        (N, NI, NO)
    }

    fn input_positions(&self) -> &[f64] {
        self.input_positions.as_slice()
    }

    fn dof_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        let Some(h) = self.receptance(w) else {
            return false;
        };
        for i in 0..N {
            for j in 0..NI {
                out[i * NI + j] = h[(i, j)];
            }
        }
        true
    }

    fn output_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        let Some(h) = self.receptance(w) else {
            return false;
        };
        for o in 0..NO {
            for j in 0..NI {
                let mut acc = Complex64::new(0.0, 0.0);
                for i in 0..N {
                    acc += h[(i, j)] * self.out[(o, i)];
                }
                out[o * NI + j] = acc;
            }
        }
        true
    }

    fn to_dyn(&self) -> DynSystem {
        FixedSystem::to_dyn(self)
    }
}

impl<const N: usize, const NI: usize, const NO: usize> From<FixedSystem<N, NI, NO>> for DynSystem {
    fn from(s: FixedSystem<N, NI, NO>) -> Self {
        s.to_dyn()
    }
}

/// Matrices of a vehicle with sizes known at run time.
#[derive(Debug, Clone, PartialEq)]
pub struct DynSystem {
    /// Mass matrix.
    pub m: DMatrix<f64>,
    /// Damping matrix.
    pub c: DMatrix<f64>,
    /// Stiffness matrix.
    pub k: DMatrix<f64>,
    /// Stiffness coupling to the inputs.
    pub ku: DMatrix<f64>,
    /// Damping coupling to the inputs.
    pub cu: DMatrix<f64>,
    /// Output rows.
    pub out: DMatrix<f64>,
    /// Longitudinal positions of the inputs.
    pub input_positions: DVector<f64>,
}

impl DynSystem {
    /// The matrices with their names, in the order M, C, K, Ku, Cu, O.
    pub fn named(&self) -> [(&'static str, &DMatrix<f64>); 6] {
        [
            ("M", &self.m),
            ("C", &self.c),
            ("K", &self.k),
            ("Ku", &self.ku),
            ("Cu", &self.cu),
            ("O", &self.out),
        ]
    }
}

impl DynSystem {
    /// Coordinate receptances at `w` (allocates).
    pub fn receptance(&self, w: f64) -> Option<DMatrix<Complex64>> {
        let n = self.m.nrows();
        let ni = self.ku.ncols();
        let d = DMatrix::<Complex64>::from_fn(n, n, |i, j| {
            Complex64::new(self.k[(i, j)] - w * w * self.m[(i, j)], w * self.c[(i, j)])
        });
        let rhs = DMatrix::<Complex64>::from_fn(n, ni, |i, j| {
            Complex64::new(-self.ku[(i, j)], -w * self.cu[(i, j)])
        });
        d.lu().solve(&rhs)
    }
}

impl LinearSystem for DynSystem {
    fn dims(&self) -> (usize, usize, usize) {
        (self.m.nrows(), self.ku.ncols(), self.out.nrows())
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
