//! A cluster's part of the receptances, `c (sI - T)^-1 b`, and what the exact variance needs
//! of it: its value at a point, the Taylor coefficients of its value at a mirrored point, and
//! the moments `c E^d b` (`E = T - mu I`) that turn a Taylor series `h` into `c h(T) b`.

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::eigen::cluster::Block;

type C = Complex64;

/// `c (sI - T)^-1 b` for `rows` x `ni` receptances.
#[derive(Debug, Clone)]
pub struct BlockPart {
    /// The cluster's centre `mu` (rad/s).
    pub centre: C,
    /// The cluster's eigenvalues (of `T`).
    pub values: Vec<C>,
    /// `T` (m x m).
    pub t: DMatrix<C>,
    /// `c` (rows x m).
    pub c: DMatrix<C>,
    /// `b` (m x ni).
    pub b: DMatrix<C>,
}

impl BlockPart {
    /// The output (`o` = `O`) or coordinate (`o` = identity) part of `block` with inputs
    /// `Ku`, `Cu`: `-o x (sI - T)^-1 (y_f Ku + T y_f Cu)`.
    pub fn new(block: &Block, o: &DMatrix<f64>, ku: &DMatrix<f64>, cu: &DMatrix<f64>) -> Self {
        let complex = |m: &DMatrix<f64>| m.map(|x| C::new(x, 0.0));
        let yk = &block.y_f * complex(ku);
        let yc = &block.y_f * complex(cu);
        let b = -(yk + &block.t * yc);
        BlockPart {
            centre: block.centre,
            values: block.values.clone(),
            t: block.t.clone(),
            c: complex(o) * &block.x,
            b,
        }
    }

    /// The same cluster seen through `weight(T)` (`c (sI - T)^-1 W b`).
    pub fn weighted(&self, w: &DMatrix<C>) -> Self {
        BlockPart {
            b: w * &self.b,
            ..self.clone()
        }
    }

    /// The size `m`.
    pub fn size(&self) -> usize {
        self.t.nrows()
    }

    /// `(z I - T)^-1 x`; `None` at an eigenvalue.
    fn solve(&self, z: C, x: &DMatrix<C>) -> Option<DMatrix<C>> {
        let m = self.size();
        let shifted = DMatrix::<C>::identity(m, m) * z - &self.t;
        shifted.lu().solve(x)
    }

    /// Adds `c (z I - T)^-1 b` (rows x ni, row-major) to `out`.
    pub fn add_at(&self, z: C, out: &mut [C]) {
        let ni = self.b.ncols();
        if let Some(w) = self.solve(z, &self.b) {
            let y = &self.c * w;
            for (k, slot) in out.iter_mut().enumerate() {
                *slot += y[(k / ni, k % ni)];
            }
        } else {
            out.fill(C::new(f64::NAN, f64::NAN));
        }
    }

    /// `c (z0 - T)^-(d+1) b` for `d = 0..=degree`: the Taylor coefficients in `e` of
    /// `c ((z0 - e) I - T)^-1 b`.
    pub fn resolvent_series(&self, z0: C, degree: usize) -> Vec<DMatrix<C>> {
        let mut out = Vec::with_capacity(degree + 1);
        let mut w = self.b.clone();
        for _ in 0..=degree {
            match self.solve(z0, &w) {
                Some(next) => w = next,
                None => w.fill(C::new(f64::NAN, f64::NAN)),
            }
            out.push(&self.c * &w);
        }
        out
    }

    /// `c E^d b` for `d = 0..=degree`, `E = T - mu I`.
    pub fn moments(&self, degree: usize) -> Vec<DMatrix<C>> {
        let m = self.size();
        let e = &self.t - DMatrix::<C>::identity(m, m) * self.centre;
        let mut out = Vec::with_capacity(degree + 1);
        let mut w = self.b.clone();
        for _ in 0..=degree {
            out.push(&self.c * &w);
            w = &e * w;
        }
        out
    }

    /// The largest distance of an eigenvalue from the centre.
    pub fn spread(&self) -> f64 {
        self.values
            .iter()
            .map(|l| (l - self.centre).norm())
            .fold(0.0, f64::max)
    }
}
