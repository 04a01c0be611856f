//! Clusters of equal or nearly equal eigenvalues, kept as blocks.
//!
//! Two eigenvalues of the first-order form are merged when they are within [`MERGE_REL`] of
//! each other (a repeated eigenvalue: separate null vectors would be one vector found twice),
//! or within [`NEAR_REL`] with nearly parallel state vectors (a defective or nearly defective
//! pair: separate residues would be huge and cancel). A cluster is then widened until its
//! nearest outside eigenvalue is [`GAP`] times farther than its spread, so that its invariant
//! subspace is well separated.
//!
//! For each cluster the right and left invariant subspaces of the state matrix `A` come from
//! inverse subspace iteration at the cluster's centre: `A X = X T`, `Y^H X = I`, with `T`
//! (m x m) the block. The block's part of the resolvent is `X (sI - T)^-1 Y^H`, right whether
//! the eigenvalue is semisimple or defective.

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::system::state::StateForm;

/// Eigenvalues closer than this (relative) are one cluster.
pub const MERGE_REL: f64 = 1e-6;
/// Eigenvalues this close (relative) with state vectors at an angle below [`PARALLEL_SIN`]
/// are one cluster.
pub const NEAR_REL: f64 = 1e-3;
/// Sine of the angle below which two state vectors count as parallel.
pub const PARALLEL_SIN: f64 = 1e-3;
/// A cluster's nearest outside eigenvalue must be this many spreads away.
pub const GAP: f64 = 100.0;
/// Departure from normality of a block, relative to its centre, above which the cluster is
/// reported as defective.
pub const DEFECTIVE_REL: f64 = 1e-6;

type C = Complex64;
const ZERO: C = C { re: 0.0, im: 0.0 };

/// One cluster as a block of the state-space resolvent.
#[derive(Debug, Clone)]
pub struct Block {
    /// Indices of its eigenvalues in [`crate::modes::Eigen::values`].
    pub members: Vec<usize>,
    /// The mean of its eigenvalues (rad/s).
    pub centre: C,
    /// `T` (m x m): `A X = X T`.
    pub t: DMatrix<C>,
    /// The eigenvalues of `T` (the cluster's, refined).
    pub values: Vec<C>,
    /// The coordinate rows of `X` (N x m): displacements of the basis.
    pub x: DMatrix<C>,
    /// The left basis applied to a force (m x N): `Y^H [0; M^-1 f / w0]` is `y_f f` for the
    /// state `[q; q' / w0]`, so the block's receptance is `-x (sI - T)^-1 (y_f Ku + T y_f Cu)`.
    pub y_f: DMatrix<C>,
    /// True when the block is not diagonalisable (departure from normality beyond
    /// [`DEFECTIVE_REL`]).
    pub defective: bool,
}

impl Block {
    /// The number of eigenvalues.
    pub fn size(&self) -> usize {
        self.members.len()
    }

    /// The block of one part of a larger system (coordinates `dofs` of `n`, its eigenvalues
    /// from `offset` on): `x` and `y_f` zero on the other coordinates.
    pub fn embedded(&self, offset: usize, dofs: &[usize], n: usize) -> Block {
        let m = self.t.nrows();
        let mut x = DMatrix::from_element(n, m, ZERO);
        let mut y_f = DMatrix::from_element(m, n, ZERO);
        for (k, &i) in dofs.iter().enumerate() {
            x.row_mut(i).copy_from(&self.x.row(k));
            y_f.column_mut(i).copy_from(&self.y_f.column(k));
        }
        Block {
            members: self.members.iter().map(|r| r + offset).collect(),
            centre: self.centre,
            t: self.t.clone(),
            values: self.values.clone(),
            x,
            y_f,
            defective: self.defective,
        }
    }

    /// The mirror block of the conjugate cluster (the state matrix is real).
    fn conjugate(&self, members: Vec<usize>) -> Block {
        Block {
            members,
            centre: self.centre.conj(),
            t: self.t.map(|z| z.conj()),
            values: self.values.iter().map(|z| z.conj()).collect(),
            x: self.x.map(|z| z.conj()),
            y_f: self.y_f.map(|z| z.conj()),
            defective: self.defective,
        }
    }
}

/// Groups of indices of `values` that belong together (each of two or more), from the
/// eigenvalues and, for close pairs only, their state vectors `[phi; s phi / w0]`.
pub fn clusters(values: &[C], state: &dyn Fn(usize) -> Vec<C>) -> Vec<Vec<usize>> {
    let n = values.len();
    let close: Vec<(usize, usize, bool)> = (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .filter_map(|(i, j)| {
            let scale = values[i].norm().max(values[j].norm());
            let d = (values[i] - values[j]).norm();
            (d <= NEAR_REL * scale).then_some((i, j, d <= MERGE_REL * scale))
        })
        .collect();
    if close.is_empty() {
        return Vec::new();
    }
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let parallel = |i: usize, j: usize| {
        let (a, b) = (state(i), state(j));
        let dot: C = a.iter().zip(&b).map(|(x, y)| x.conj() * y).sum();
        let na: f64 = a.iter().map(|x| x.norm_sqr()).sum();
        let nb: f64 = b.iter().map(|x| x.norm_sqr()).sum();
        1.0 - dot.norm_sqr() / (na * nb) <= PARALLEL_SIN * PARALLEL_SIN
    };
    for (i, j, repeated) in close {
        if repeated || parallel(i, j) {
            let (a, b) = (root(&mut parent, i), root(&mut parent, j));
            parent[a] = b;
        }
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut slot = vec![usize::MAX; n];
    for i in 0..n {
        let r = root(&mut parent, i);
        if slot[r] == usize::MAX {
            slot[r] = groups.len();
            groups.push(Vec::new());
        }
        groups[slot[r]].push(i);
    }
    groups.retain(|g| g.len() > 1);
    for g in &mut groups {
        widen(values, g);
    }
    // Widening may make clusters overlap: merge those.
    let mut merged: Vec<Vec<usize>> = Vec::new();
    for g in groups {
        match merged.iter_mut().find(|m| m.iter().any(|i| g.contains(i))) {
            Some(m) => {
                m.extend(g);
                m.sort_unstable();
                m.dedup();
            }
            None => merged.push(g),
        }
    }
    merged
}

fn centre(values: &[C], members: &[usize]) -> C {
    members.iter().map(|&i| values[i]).sum::<C>() / members.len() as f64
}

/// Adds the nearest outside eigenvalue while it is closer than [`GAP`] spreads.
fn widen(values: &[C], members: &mut Vec<usize>) {
    loop {
        let mu = centre(values, members);
        let spread = members
            .iter()
            .map(|&i| (values[i] - mu).norm())
            .fold(0.0, f64::max)
            .max(1e-10 * mu.norm());
        let nearest = (0..values.len())
            .filter(|i| !members.contains(i))
            .min_by(|&a, &b| (values[a] - mu).norm().total_cmp(&(values[b] - mu).norm()));
        match nearest {
            Some(k) if (values[k] - mu).norm() <= GAP * spread => members.push(k),
            _ => return,
        }
    }
}

/// The blocks of `groups` (from [`clusters`]) for the state form `form` (its `output` maps the
/// right bases to coordinates, its `input` the coordinate forces to the left bases); `None`
/// when an invariant subspace does not converge.
pub fn blocks(form: &StateForm, values: &[C], groups: &[Vec<usize>]) -> Option<Vec<Block>> {
    let a = &form.a;
    let ac = a.map(|x| C::new(x, 0.0));
    let norm = a.norm().max(f64::MIN_POSITIVE);
    let centres: Vec<C> = groups.iter().map(|g| centre(values, g)).collect();
    // Upper half plane (and real clusters) first: a lower cluster is its mirror's conjugate.
    let mut order: Vec<usize> = (0..groups.len()).collect();
    order.sort_by(|&i, &j| centres[j].im.total_cmp(&centres[i].im));
    let mut out: Vec<Option<Block>> = vec![None; groups.len()];
    for g in order {
        let (mu, members) = (centres[g], &groups[g]);
        let spread = members
            .iter()
            .map(|&i| (values[i] - mu).norm())
            .fold(0.0, f64::max);
        let tol = spread + 1e-9 * mu.norm();
        let block = if mu.im < -tol {
            let mirror = out
                .iter()
                .flatten()
                .find(|b| (b.centre - mu.conj()).norm() <= tol)?;
            mirror.conjugate(members.clone())
        } else {
            block(&ac, form, norm, mu, members.clone(), g as u64)?
        };
        out[g] = Some(block);
    }
    out.into_iter().collect()
}

fn block(
    a: &DMatrix<C>,
    form: &StateForm,
    norm: f64,
    mu: C,
    members: Vec<usize>,
    seed: u64,
) -> Option<Block> {
    let m = members.len();
    let dim = a.nrows();
    // A shift just off the centre keeps A - sigma I invertible for an exact repeat.
    let sigma = mu + C::new(0.6, 0.8) * (1e-9 * mu.norm().max(norm * 1e-12));
    let mut shifted = a.clone();
    for i in 0..dim {
        shifted[(i, i)] -= sigma;
    }
    let lu = Lu::new(shifted)?;
    let x = iterate(a, &lu, m, seed, false, norm)?;
    let z = iterate(a, &lu, m, seed ^ 0x9e37_79b9, true, norm)?;
    let t = x.adjoint() * a * &x;
    let zx = z.adjoint() * &x;
    let y_h = zx.try_inverse()? * z.adjoint();
    let y_f = &y_h * form.input.map(|v| C::new(v, 0.0));
    // The strictly upper part of T's Schur form has Frobenius norm sqrt(||T||^2 - sum |l|^2);
    // with the centre removed this is the departure from normality.
    let values = eigenvalues_small(&t);
    let shifted_t = &t - DMatrix::<C>::identity(m, m) * mu;
    let eig_sq: f64 = values.iter().map(|l| (l - mu).norm_sqr()).sum();
    let departure = (shifted_t.norm_squared() - eig_sq).max(0.0).sqrt();
    Some(Block {
        members,
        centre: mu,
        x: form.output.map(|v| C::new(v, 0.0)) * &x,
        y_f,
        defective: departure > DEFECTIVE_REL * mu.norm().max(f64::MIN_POSITIVE),
        t,
        values,
    })
}

/// An orthonormal basis of the m-dimensional invariant subspace of `a` (or of `a^H`) nearest
/// the shift, by inverse subspace iteration with the factorised `a - sigma I`.
fn iterate(
    a: &DMatrix<C>,
    lu: &Lu,
    m: usize,
    seed: u64,
    adjoint: bool,
    norm: f64,
) -> Option<DMatrix<C>> {
    let dim = a.nrows();
    let mut state = seed.wrapping_add(0x2545_f491_4f6c_dd1d);
    let mut next = || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut x = DMatrix::<C>::from_fn(dim, m, |_, _| C::new(next(), next()));
    orthonormalise(&mut x)?;
    let op = |x: &DMatrix<C>| if adjoint { a.adjoint() * x } else { a * x };
    for _ in 0..40 {
        for j in 0..m {
            let mut col: Vec<C> = x.column(j).iter().copied().collect();
            if adjoint {
                lu.solve_adjoint(&mut col);
            } else {
                lu.solve(&mut col);
            }
            x.set_column(j, &nalgebra::DVector::from_vec(col));
        }
        orthonormalise(&mut x)?;
        let ax = op(&x);
        let t = x.adjoint() * &ax;
        let residual = (ax - &x * t).norm();
        if residual <= 1e-13 * norm {
            return Some(x);
        }
    }
    None
}

/// Modified Gram-Schmidt, twice; `None` when the columns are dependent.
fn orthonormalise(x: &mut DMatrix<C>) -> Option<()> {
    for _ in 0..2 {
        for j in 0..x.ncols() {
            for k in 0..j {
                let dot: C = x
                    .column(k)
                    .iter()
                    .zip(x.column(j).iter())
                    .map(|(a, b)| a.conj() * b)
                    .sum();
                let ck = x.column(k).into_owned();
                let mut cj = x.column_mut(j);
                cj -= ck * dot;
            }
            let norm = x.column(j).norm();
            if !(norm > 1e-300 && norm.is_finite()) {
                return None;
            }
            x.column_mut(j).unscale_mut(norm);
        }
    }
    Some(())
}

/// Eigenvalues of a small complex matrix (nalgebra's Schur on the real 2m x 2m embedding
/// would double them; the complex Schur is direct).
pub fn eigenvalues_small(t: &DMatrix<C>) -> Vec<C> {
    match t.nrows() {
        0 => Vec::new(),
        1 => vec![t[(0, 0)]],
        _ => t.clone().schur().eigenvalues().map_or_else(
            || t.diagonal().iter().copied().collect(),
            |v| v.iter().copied().collect(),
        ),
    }
}

/// Dense complex LU with partial pivoting: `P A = L U`.
struct Lu {
    lu: DMatrix<C>,
    perm: Vec<usize>,
}

impl Lu {
    fn new(mut a: DMatrix<C>) -> Option<Lu> {
        let n = a.nrows();
        let mut perm: Vec<usize> = (0..n).collect();
        for k in 0..n {
            let p =
                (k..n).max_by(|&i, &j| a[(i, k)].norm_sqr().total_cmp(&a[(j, k)].norm_sqr()))?;
            if a[(p, k)].norm_sqr() == 0.0 || !a[(p, k)].norm_sqr().is_finite() {
                return None;
            }
            a.swap_rows(k, p);
            perm.swap(k, p);
            let inv = a[(k, k)].inv();
            for i in k + 1..n {
                let f = a[(i, k)] * inv;
                a[(i, k)] = f;
                if f != ZERO {
                    for j in k + 1..n {
                        let v = a[(k, j)];
                        a[(i, j)] -= f * v;
                    }
                }
            }
        }
        Some(Lu { lu: a, perm })
    }

    /// `x <- A^-1 x`.
    fn solve(&self, x: &mut [C]) {
        let n = x.len();
        let b: Vec<C> = self.perm.iter().map(|&p| x[p]).collect();
        x.copy_from_slice(&b);
        for i in 0..n {
            let acc: C = (0..i).map(|j| self.lu[(i, j)] * x[j]).sum();
            x[i] -= acc;
        }
        for i in (0..n).rev() {
            let acc: C = (i + 1..n).map(|j| self.lu[(i, j)] * x[j]).sum();
            x[i] = (x[i] - acc) / self.lu[(i, i)];
        }
    }

    /// `x <- A^-H x`: `A^H = U^H L^H P`.
    fn solve_adjoint(&self, x: &mut [C]) {
        let n = x.len();
        for i in 0..n {
            let acc: C = (0..i).map(|j| self.lu[(j, i)].conj() * x[j]).sum();
            x[i] = (x[i] - acc) / self.lu[(i, i)].conj();
        }
        for i in (0..n).rev() {
            let acc: C = (i + 1..n).map(|j| self.lu[(j, i)].conj() * x[j]).sum();
            x[i] -= acc;
        }
        let mut out = vec![ZERO; n];
        for (k, &p) in self.perm.iter().enumerate() {
            out[p] = x[k];
        }
        x.copy_from_slice(&out);
    }
}
