//! Which nodes give a point of a modal body its shape: an exact node, the nearest node within
//! a tolerance, or a local linear fit over the nearest nodes.
//!
//! The fit: `u(p) = c + G (p - m)` by least squares over the `k` nearest nodes (`m` their
//! mean), evaluated at the point; the value and the gradient `G` (the slope a longitudinal
//! element at a height needs when the file has no rotations) are fixed combinations of the
//! nodes' values, which is all [`Picked`] keeps. Directions the nodes do not span (a beam's nodes
//! on a line) are left out of the fit (a pseudo-inverse), so the value is the interpolation
//! along them and the gradient across them is zero. A linear field is reproduced exactly.

use super::Node;

/// How a point takes its shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pick {
    /// The node with this label.
    Node(i64),
    /// The nearest node, within this distance (m).
    Nearest(f64),
    /// A linear fit over this many nearest nodes (at least 2).
    Fit(usize),
}

/// The nodes a point takes its shape from: `value = sum w_i u_i`, `gradient = sum g_i u_i`.
#[derive(Debug, Clone, PartialEq)]
pub struct Picked {
    /// Index (in the node list) and weight of each node.
    pub weights: Vec<(usize, f64)>,
    /// Index and gradient weights (per m, along x, y, z) of each node.
    pub gradient: Vec<(usize, [f64; 3])>,
    /// The distance from the point to the nearest node used (m).
    pub distance: f64,
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The nodes that give the point `at` its shape (positions in the vehicle's frame).
pub fn pick(nodes: &[Node], at: [f64; 3], how: Pick) -> Result<Picked, String> {
    let nearest = |n: usize| -> Vec<(usize, f64)> {
        let mut d: Vec<(usize, f64)> = nodes
            .iter()
            .enumerate()
            .map(|(i, node)| (i, distance(node.position, at)))
            .collect();
        // The n nearest in linear time, then in order (a file may have 100 000 nodes).
        if n < d.len() {
            d.select_nth_unstable_by(n, |a, b| a.1.total_cmp(&b.1));
            d.truncate(n);
        }
        d.sort_by(|a, b| a.1.total_cmp(&b.1));
        d
    };
    let single = |i: usize, d: f64| Picked {
        weights: vec![(i, 1.0)],
        gradient: Vec::new(),
        distance: d,
    };
    match how {
        Pick::Node(label) => {
            let i = nodes
                .iter()
                .position(|n| n.label == label)
                .ok_or_else(|| format!("node {label} is not in the file"))?;
            Ok(single(i, distance(nodes[i].position, at)))
        }
        Pick::Nearest(tolerance) => {
            let (i, d) = nearest(1).first().copied().ok_or("the file has no nodes")?;
            if d > tolerance {
                return Err(format!(
                    "the nearest node, {}, is {d:.4} m away, beyond the tolerance {tolerance} m",
                    nodes[i].label
                ));
            }
            Ok(single(i, d))
        }
        Pick::Fit(k) => {
            if k < 2 {
                return Err(format!("a fit over {k} nodes: at least 2"));
            }
            let near = nearest(k);
            if near.len() < 2 {
                return Err("a fit needs at least 2 nodes in the file".into());
            }
            Ok(fit(nodes, at, &near))
        }
    }
}

/// The least-squares linear fit's weights over `near` (index, distance) at `at`.
fn fit(nodes: &[Node], at: [f64; 3], near: &[(usize, f64)]) -> Picked {
    // Offsets from the nodes' mean (so that the constant is apart from the directions they
    // span), scaled by the neighbourhood's radius (so that the columns are alike).
    let count = near.len() as f64;
    let mean =
        [0, 1, 2].map(|k| near.iter().map(|&(i, _)| nodes[i].position[k]).sum::<f64>() / count);
    let radius = near
        .iter()
        .map(|&(i, _)| distance(nodes[i].position, mean))
        .fold(0.0, f64::max)
        .max(1e-12);
    let rows: Vec<[f64; 4]> = near
        .iter()
        .map(|&(i, _)| {
            let p = nodes[i].position;
            [
                1.0,
                (p[0] - mean[0]) / radius,
                (p[1] - mean[1]) / radius,
                (p[2] - mean[2]) / radius,
            ]
        })
        .collect();
    let here = [0, 1, 2].map(|k| (at[k] - mean[k]) / radius);
    let mut ata = [[0.0; 4]; 4];
    for r in &rows {
        for a in 0..4 {
            for b in 0..4 {
                ata[a][b] += r[a] * r[b];
            }
        }
    }
    let pinv = pseudo_inverse(ata);
    // Coefficients = pinv A^T u: node j's weight on coefficient c is (pinv r_j)[c].
    let mut weights = Vec::with_capacity(rows.len());
    let mut gradient = Vec::with_capacity(rows.len());
    for (r, &(i, _)) in rows.iter().zip(near) {
        let c: [f64; 4] = [0, 1, 2, 3].map(|a| (0..4).map(|b| pinv[a][b] * r[b]).sum());
        weights.push((i, c[0] + c[1] * here[0] + c[2] * here[1] + c[3] * here[2]));
        gradient.push((i, [c[1] / radius, c[2] / radius, c[3] / radius]));
    }
    Picked {
        weights,
        gradient,
        distance: near[0].1,
    }
}

/// The pseudo-inverse of a symmetric positive semi-definite 4x4 matrix (Jacobi rotations;
/// eigenvalues below 1e-10 of the largest are dropped).
fn pseudo_inverse(mut a: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut v = [[0.0; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _ in 0..64 {
        let off: f64 = (0..4)
            .flat_map(|i| (0..4).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum();
        if off < 1e-30 {
            break;
        }
        for p in 0..4 {
            for q in p + 1..4 {
                if a[p][q].abs() < 1e-300 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let (c, s) = (1.0 / (t * t + 1.0).sqrt(), t / (t * t + 1.0).sqrt());
                for row in a.iter_mut() {
                    let (akp, akq) = (row[p], row[q]);
                    row[p] = c * akp - s * akq;
                    row[q] = s * akp + c * akq;
                }
                let (rp, rq) = (a[p], a[q]);
                for k in 0..4 {
                    a[p][k] = c * rp[k] - s * rq[k];
                    a[q][k] = s * rp[k] + c * rq[k];
                }
                for row in v.iter_mut() {
                    let (vkp, vkq) = (row[p], row[q]);
                    row[p] = c * vkp - s * vkq;
                    row[q] = s * vkp + c * vkq;
                }
            }
        }
    }
    let largest = (0..4).map(|i| a[i][i].abs()).fold(0.0, f64::max);
    let mut out = [[0.0; 4]; 4];
    for k in 0..4 {
        let l = a[k][k];
        if l <= 1e-10 * largest {
            continue;
        }
        for i in 0..4 {
            for j in 0..4 {
                out[i][j] += v[i][k] * v[j][k] / l;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn node(label: i64, position: [f64; 3]) -> Node {
        Node { label, position }
    }

    /// `field` at the point through the picked weights.
    fn value(p: &Picked, nodes: &[Node], field: impl Fn([f64; 3]) -> f64) -> (f64, [f64; 3]) {
        let v = p
            .weights
            .iter()
            .map(|&(i, w)| w * field(nodes[i].position))
            .sum();
        let mut g = [0.0; 3];
        for &(i, w) in &p.gradient {
            for k in 0..3 {
                g[k] += w[k] * field(nodes[i].position);
            }
        }
        (v, g)
    }

    #[test]
    fn exact_nearest_and_fitted_by_hand() {
        // A beam's nodes on the x axis, 1 m apart.
        let beam: Vec<Node> = (0..5).map(|i| node(10 + i, [i as f64, 0.0, 0.0])).collect();
        let p = pick(&beam, [2.2, 0.0, 0.0], Pick::Node(12)).unwrap();
        assert_eq!(p.weights, vec![(2, 1.0)]);
        assert!((p.distance - 0.2).abs() < 1e-12);
        assert_eq!(
            pick(&beam, [2.2, 0.0, 0.0], Pick::Nearest(0.25))
                .unwrap()
                .weights,
            vec![(2, 1.0)]
        );
        let e = pick(&beam, [2.5, 0.0, 1.0], Pick::Nearest(0.25)).unwrap_err();
        assert!(e.contains("beyond the tolerance"), "{e}");
        assert!(pick(&beam, [0.0; 3], Pick::Node(99))
            .unwrap_err()
            .contains("node 99"));
        // Two nearest nodes of a point between them: linear interpolation, 0.8 and 0.2, and
        // the slope between them; 1.2 m above the line, the same (nothing to fit across).
        for z in [0.0, 1.2] {
            let p = pick(&beam, [2.2, 0.0, z], Pick::Fit(2)).unwrap();
            let (v, g) = value(&p, &beam, |x| x[0] * x[0]);
            assert!((v - (0.8 * 4.0 + 0.2 * 9.0)).abs() < 1e-12, "{v}");
            assert!((g[0] - 5.0).abs() < 1e-12 && g[1].abs() < 1e-12 && g[2].abs() < 1e-12);
        }
    }

    #[test]
    fn a_linear_field_is_reproduced_over_a_scattered_mesh() {
        let mut mesh = Vec::new();
        let mut x = 0.3f64;
        for i in 0..40 {
            // Deterministic scatter.
            x = (x * 3.7 + 0.11).fract();
            let y = ((i as f64) * 0.618).fract();
            let z = ((i as f64) * 0.414).fract();
            mesh.push(node(i, [10.0 * x, 2.0 * y - 1.0, 3.0 * z]));
        }
        let field = |p: [f64; 3]| 0.5 + 2.0 * p[0] - 3.0 * p[1] + 0.25 * p[2];
        let p = pick(&mesh, [4.0, 0.1, 1.5], Pick::Fit(8)).unwrap();
        let (v, g) = value(&p, &mesh, field);
        assert!((v - field([4.0, 0.1, 1.5])).abs() < 1e-10, "{v}");
        for (got, want) in g.iter().zip([2.0, -3.0, 0.25]) {
            assert!((got - want).abs() < 1e-9, "{g:?}");
        }
        assert!(pick(&mesh, [0.0; 3], Pick::Fit(1)).is_err());
    }
}
