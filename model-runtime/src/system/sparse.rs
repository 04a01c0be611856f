//! The sparse output solve: a [`Program`] (the front end's elimination plan as index tables)
//! run on a system's matrices, at a real frequency `s = i w` or at any complex `s`.
//!
//! Pivots are static, so each one is checked against the entries below it (threshold partial
//! pivoting on the symmetrically scaled matrix, as the generated straight-line code does); when
//! one fails the solve returns false and the caller uses the dense solve with partial pivoting.
//! The workspace is one buffer per thread, reused: after the first call a solve allocates
//! nothing.

use std::cell::RefCell;
use std::sync::Arc;

use nalgebra::allocator::Allocator;
use nalgebra::{DMatrix, DefaultAllocator, Dim};
use num_complex::Complex64;

pub use model_frontend::elimination::{Pattern, Plan, Program};

use super::linear::LinearSystem;
use super::matrices::{DynSystem, System};

const ZERO: Complex64 = Complex64 { re: 0.0, im: 0.0 };

/// A system's matrices in nalgebra's column-major storage, as a [`Program`] indexes them.
#[derive(Debug, Clone, Copy)]
pub struct Matrices<'a> {
    pub k: &'a [f64],
    pub m: &'a [f64],
    pub c: &'a [f64],
    pub ku: &'a [f64],
    pub cu: &'a [f64],
    pub mu: &'a [f64],
    pub out: &'a [f64],
}

impl<'a> Matrices<'a> {
    /// The storage of `sys` (fixed or dynamic sizes).
    pub fn of<N: Dim, NI: Dim, NO: Dim>(sys: &'a System<N, NI, NO>) -> Self
    where
        DefaultAllocator: Allocator<N, N> + Allocator<N, NI> + Allocator<NO, N> + Allocator<NI>,
    {
        Matrices {
            k: sys.k.as_slice(),
            m: sys.m.as_slice(),
            c: sys.c.as_slice(),
            ku: sys.ku.as_slice(),
            cu: sys.cu.as_slice(),
            mu: sys.mu.as_slice(),
            out: sys.out.as_slice(),
        }
    }
}

thread_local! {
    static WORKSPACE: RefCell<Vec<Complex64>> = const { RefCell::new(Vec::new()) };
}

/// Runs `f` on a zeroed workspace of `len` entries (this thread's buffer, grown as needed).
fn with_workspace<R>(len: usize, f: impl FnOnce(&mut [Complex64]) -> R) -> R {
    WORKSPACE.with(|cell| match cell.try_borrow_mut() {
        Ok(mut buffer) => {
            if buffer.len() < len {
                buffer.resize(len, ZERO);
            }
            let work = &mut buffer[..len];
            work.fill(ZERO);
            f(work)
        }
        // Re-entered (not done by this module): a buffer of its own.
        Err(_) => f(&mut vec![ZERO; len]),
    })
}

/// Output receptances at `w` (rad/s), row-major (NO x NI) into `out`; false when a static
/// pivot fails its check.
pub fn output_receptance(prog: &Program, mats: &Matrices, w: f64, out: &mut [Complex64]) -> bool {
    let w2 = w * w;
    run(
        prog,
        out,
        |work| {
            for e in prog.d_loads.chunks_exact(2) {
                let at = e[1] as usize;
                work[e[0] as usize] = Complex64::new(mats.k[at] - w2 * mats.m[at], w * mats.c[at]);
            }
            for e in prog.b_loads.chunks_exact(2) {
                let at = e[1] as usize;
                work[e[0] as usize] =
                    Complex64::new(w2 * mats.mu[at] - mats.ku[at], -w * mats.cu[at]);
            }
        },
        mats.out,
    )
}

/// Output receptances at the complex frequency `s` (rad/s):
/// `O (K + s C + s^2 M)^-1 (-(Ku + s Cu + s^2 Mu))`, row-major; false when a static pivot
/// fails its check.
pub fn output_receptance_at(
    prog: &Program,
    mats: &Matrices,
    s: Complex64,
    out: &mut [Complex64],
) -> bool {
    let s2 = s * s;
    run(
        prog,
        out,
        |work| {
            for e in prog.d_loads.chunks_exact(2) {
                let at = e[1] as usize;
                work[e[0] as usize] = s * mats.c[at] + s2 * mats.m[at] + mats.k[at];
            }
            for e in prog.b_loads.chunks_exact(2) {
                let at = e[1] as usize;
                work[e[0] as usize] = -(s * mats.cu[at] + s2 * mats.mu[at] + mats.ku[at]);
            }
        },
        mats.out,
    )
}

/// Loads the workspace with `load`, eliminates, substitutes back and forms the outputs.
fn run(
    prog: &Program,
    out: &mut [Complex64],
    load: impl FnOnce(&mut [Complex64]),
    o: &[f64],
) -> bool {
    let pivots = prog.pivots.len() / 2;
    with_workspace(prog.slots as usize + pivots, |buffer| {
        let (work, inv) = buffer.split_at_mut(prog.slots as usize);
        load(work);
        if !eliminate(prog, work, inv) {
            return false;
        }
        let mut start = 0;
        for b in prog.back.chunks_exact(3) {
            let end = b[2] as usize;
            let mut acc = work[b[0] as usize];
            for t in prog.back_terms[2 * start..2 * end].chunks_exact(2) {
                acc -= work[t[0] as usize] * work[t[1] as usize];
            }
            work[b[0] as usize] = acc * inv[b[1] as usize];
            start = end;
        }
        let mut start = 0;
        for (slot, &end) in out.iter_mut().zip(prog.outputs.iter()) {
            let end = end as usize;
            let mut acc = ZERO;
            for t in prog.out_terms[2 * start..2 * end].chunks_exact(2) {
                acc += work[t[0] as usize] * o[t[1] as usize];
            }
            *slot = acc;
            start = end;
        }
        true
    })
}

/// Forward elimination in the planned order, each pivot checked; the pivots' inverses into
/// `inv` by step.
fn eliminate(prog: &Program, work: &mut [Complex64], inv: &mut [Complex64]) -> bool {
    let (mut below_start, mut update_start) = (0, 0);
    for (step, p) in prog.pivots.chunks_exact(2).enumerate() {
        let below_end = p[1] as usize;
        let rows = &prog.below[3 * below_start..3 * below_end];
        let dkk = work[p[0] as usize];
        let pivot = dkk.norm_sqr();
        let weak = rows.chunks_exact(3).any(|b| {
            let dik = work[b[0] as usize].norm_sqr();
            pivot * work[b[1] as usize].norm_sqr() < 1e-4 * dik * dik
        });
        if !(pivot > 0.0 && pivot.is_finite()) || weak {
            return false;
        }
        let inv_k = dkk.inv();
        inv[step] = inv_k;
        for b in rows.chunks_exact(3) {
            let f = work[b[0] as usize] * inv_k;
            let end = b[2] as usize;
            for u in prog.updates[2 * update_start..2 * end].chunks_exact(2) {
                let src = work[u[1] as usize];
                work[u[0] as usize] -= f * src;
            }
            update_start = end;
        }
        below_start = below_end;
    }
    true
}

/// The program of the numeric zeros of `sys` (valid for these matrices only).
pub fn numeric_program(sys: &DynSystem) -> Program {
    let nz = |a: &DMatrix<f64>, i: usize, j: usize| a[(i, j)] != 0.0;
    let (n, ni, no) = sys.dims();
    Plan::new(&Pattern::from_fn(
        (n, ni, no),
        |i, j| [nz(&sys.k, i, j), nz(&sys.m, i, j), nz(&sys.c, i, j)],
        |i, r| [nz(&sys.ku, i, r), nz(&sys.cu, i, r), nz(&sys.mu, i, r)],
        |o, i| nz(&sys.out, o, i),
    ))
    .program()
}

/// Output receptances of `sys` at the complex frequency `s` by `prog` (planned for its
/// pattern), or by the dense solve where a static pivot fails; false when singular.
pub fn output_receptance_at_or_dense(
    prog: &Program,
    sys: &DynSystem,
    s: Complex64,
    out: &mut [Complex64],
) -> bool {
    if output_receptance_at(prog, &Matrices::of(sys), s, out) {
        return true;
    }
    let Some(h) = sys.receptance_at(s) else {
        return false;
    };
    let y = sys.out.map(|x| Complex64::new(x, 0.0)) * h;
    let ni = y.ncols();
    for (r, row) in out.chunks_exact_mut(ni.max(1)).take(y.nrows()).enumerate() {
        for (j, slot) in row.iter_mut().enumerate() {
            *slot = y[(r, j)];
        }
    }
    true
}

/// Dynamic-size matrices with the output solve planned once for their file's symbolic
/// sparsity (files loaded at run time); everything else as [`DynSystem`].
#[derive(Debug, Clone)]
pub struct SparseSystem {
    /// The matrices.
    pub system: DynSystem,
    /// The planned solve, shared by every parameter set of the model.
    pub program: Arc<Program>,
}

impl LinearSystem for SparseSystem {
    fn dims(&self) -> (usize, usize, usize) {
        self.system.dims()
    }

    fn input_positions(&self) -> &[f64] {
        self.system.input_positions()
    }

    fn dof_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        self.system.dof_receptance(w, out)
    }

    fn output_receptance(&self, w: f64, out: &mut [Complex64]) -> bool {
        output_receptance(&self.program, &Matrices::of(&self.system), w, out)
            || self.system.output_receptance(w, out)
    }

    fn to_dyn(&self) -> DynSystem {
        self.system.clone()
    }
}
