//! Independent parts of a system: the connected components of the graph whose edges are the
//! non-zero entries of M, C and K. Uncoupled vehicles in one file, or a train whose couplers
//! are switched off, are block-diagonal after a permutation; their eigenproblems are solved
//! part by part (`2 n_p` states each instead of `2 n`), and the eigenvectors are exactly zero
//! outside their part.

use nalgebra::DMatrix;

use crate::system::DynSystem;

/// The coordinates of each connected component, ascending, the components ordered by their
/// first coordinate.
pub fn components(sys: &DynSystem) -> Vec<Vec<usize>> {
    let n = sys.m.nrows();
    let coupled = |i: usize, j: usize| {
        [&sys.m, &sys.c, &sys.k]
            .iter()
            .any(|a| a[(i, j)] != 0.0 || a[(j, i)] != 0.0)
    };
    let mut part = vec![usize::MAX; n];
    let mut parts = Vec::new();
    for start in 0..n {
        if part[start] != usize::MAX {
            continue;
        }
        let id = parts.len();
        part[start] = id;
        let mut members = vec![start];
        let mut next = 0;
        while next < members.len() {
            let i = members[next];
            next += 1;
            for (j, p) in part.iter_mut().enumerate() {
                if *p == usize::MAX && coupled(i, j) {
                    *p = id;
                    members.push(j);
                }
            }
        }
        members.sort_unstable();
        parts.push(members);
    }
    parts
}

/// The part of `sys` on the coordinates `dofs` (ascending): its rows and columns of M, C, K,
/// its rows of Ku, Cu, Mu and its columns of O.
pub fn restrict(sys: &DynSystem, dofs: &[usize]) -> DynSystem {
    let square =
        |a: &DMatrix<f64>| DMatrix::from_fn(dofs.len(), dofs.len(), |i, j| a[(dofs[i], dofs[j])]);
    let rows = |a: &DMatrix<f64>| DMatrix::from_fn(dofs.len(), a.ncols(), |i, j| a[(dofs[i], j)]);
    DynSystem {
        m: square(&sys.m),
        c: square(&sys.c),
        k: square(&sys.k),
        ku: rows(&sys.ku),
        cu: rows(&sys.cu),
        mu: rows(&sys.mu),
        out: DMatrix::from_fn(sys.out.nrows(), dofs.len(), |o, i| sys.out[(o, dofs[i])]),
        input_positions: sys.input_positions.clone(),
    }
}
