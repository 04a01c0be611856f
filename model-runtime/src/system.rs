//! System matrices `M q'' + C q' + K q = -(Cu u' + Ku u)`, `y = O q`: fixed-size and dynamic.

use nalgebra::{DMatrix, DVector, SMatrix, SVector};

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
