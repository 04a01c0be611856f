//! Independent mode shapes for the members of a cluster.
//!
//! A semisimple cluster's eigenspace has no preferred basis. The one given here is the most
//! readable: coordinates are picked one by one by the largest remaining share of the basis
//! (rows weighted by `sqrt(M_ii)`, pivoted Gram-Schmidt), each shape is 1 at its own picked
//! coordinate and 0 at the others' (an interpolative basis), then the shapes are made
//! M-orthogonal in the order picked. Two identical decoupled subsystems thus get one shape
//! each, dominated by its own coordinate. A defective cluster gets the eigenvectors of its
//! block, all with the cluster's centre as eigenvalue.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::eigen::cluster::Block;
use crate::eigen::nullvec::normalised;

type C = Complex64;

/// `(eigenvalue, shape)` of each member of `block`, shapes scaled to a largest component 1.
pub fn block_shapes(block: &Block, m: &DMatrix<f64>) -> Vec<(C, Vec<C>)> {
    let shapes = if block.defective {
        None
    } else {
        interpolative(block, m)
    };
    shapes.unwrap_or_else(|| eigenvectors(block))
}

fn interpolative(block: &Block, mass: &DMatrix<f64>) -> Option<Vec<(C, Vec<C>)>> {
    let (n, k) = block.x.shape();
    let weight: Vec<f64> = (0..n).map(|i| mass[(i, i)].max(0.0).sqrt()).collect();
    let mut rows = DMatrix::from_fn(n, k, |i, j| block.x[(i, j)] * weight[i]);
    let first = (0..n).map(|i| rows.row(i).norm()).fold(0.0, f64::max);
    let mut picked = Vec::with_capacity(k);
    for _ in 0..k {
        let (i, size) = (0..n)
            .filter(|i| !picked.contains(i))
            .map(|i| (i, rows.row(i).norm()))
            .max_by(|a, b| a.1.total_cmp(&b.1))?;
        if size <= 1e-8 * first {
            return None;
        }
        picked.push(i);
        let q: Vec<C> = rows.row(i).iter().map(|z| z / size).collect();
        for r in 0..n {
            let dot: C = (0..k).map(|j| rows[(r, j)] * q[j].conj()).sum();
            for j in 0..k {
                rows[(r, j)] -= dot * q[j];
            }
        }
    }
    let at_picked = DMatrix::from_fn(k, k, |a, j| block.x[(picked[a], j)]);
    let mut coeffs = at_picked.try_inverse()?;
    let mut shapes = &block.x * &coeffs;
    let m_c = mass.map(|x| C::new(x, 0.0));
    for j in 0..k {
        for p in 0..j {
            let (sp, sj) = (shapes.column(p), shapes.column(j));
            let mp = &m_c * sp;
            let num: C = mp.iter().zip(sj.iter()).map(|(a, b)| a.conj() * b).sum();
            let den: C = mp.iter().zip(sp.iter()).map(|(a, b)| a.conj() * b).sum();
            let f = num / den;
            let (cp, sp) = (coeffs.column(p).into_owned(), sp.into_owned());
            let mut cj = coeffs.column_mut(j);
            cj -= cp * f;
            let mut sj = shapes.column_mut(j);
            sj -= sp * f;
        }
    }
    Some(
        (0..k)
            .map(|j| {
                let v = coeffs.column(j);
                let num: C = v
                    .iter()
                    .zip((&block.t * v).iter())
                    .map(|(a, b)| a.conj() * b)
                    .sum();
                let den: f64 = v.norm_squared();
                (
                    num / den,
                    normalised(shapes.column(j).iter().copied().collect()),
                )
            })
            .collect(),
    )
}

fn eigenvectors(block: &Block) -> Vec<(C, Vec<C>)> {
    let k = block.size();
    block
        .values
        .iter()
        .map(|&l| {
            let shifted = &block.t - DMatrix::<C>::identity(k, k) * l;
            let svd = shifted.svd(false, true);
            let v_t = svd.v_t.expect("requested");
            let smallest = (0..k)
                .min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]))
                .unwrap_or(0);
            let v: DVector<C> = v_t.row(smallest).adjoint();
            let s = if block.defective { block.centre } else { l };
            (s, normalised((&block.x * v).iter().copied().collect()))
        })
        .collect()
}
