//! Checks that a model can be analysed, and its modes: complex eigenvalues of the first-order
//! form with frequency, damping, dominant coordinate and shape.

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::error::AnalysisError;
use crate::system::DynSystem;

/// One mode of vibration.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// The eigenvalue `s` of `(s^2 M + s C + K) phi = 0` (upper half plane).
    pub eigenvalue: Complex64,
    /// Undamped natural frequency `|s| / 2 pi` (Hz).
    pub frequency_hz: f64,
    /// Damped frequency `Im s / 2 pi` (Hz); 0 for an overdamped (real) root.
    pub damped_hz: f64,
    /// Damping ratio `-Re s / |s|`; 1 for an overdamped (real) root.
    pub damping_ratio: f64,
    /// Index of the coordinate with the largest share of kinetic energy.
    pub dominant: usize,
    /// Kinetic-energy share of each coordinate (sums to 1).
    pub energy: Vec<f64>,
    /// Mode shape, scaled so that its largest component is 1.
    pub shape: Vec<Complex64>,
}

/// Checks that every matrix is finite, M is positive definite and K is not singular.
pub fn check(
    sys: &DynSystem,
    dofs: &[String],
    inputs: &[String],
    outputs: &[String],
) -> Result<(), AnalysisError> {
    for (name, m) in sys.named() {
        let (rows, cols) = match name {
            "Ku" | "Cu" => (dofs, inputs),
            "O" => (outputs, dofs),
            _ => (dofs, dofs),
        };
        for i in 0..m.nrows() {
            for j in 0..m.ncols() {
                if !m[(i, j)].is_finite() {
                    return Err(AnalysisError::NotFinite {
                        matrix: name,
                        at: (label(rows, i), label(cols, j)),
                    });
                }
            }
        }
    }
    if sys.m.clone().cholesky().is_none() {
        let eig = sys.m.clone().symmetric_eigen();
        return Err(AnalysisError::Singular {
            matrix: "M",
            dof: label(
                dofs,
                dominant_of_smallest(&eig.eigenvalues, &eig.eigenvectors),
            ),
        });
    }
    let eig = sys.k.clone().symmetric_eigen();
    let scale = eig.eigenvalues.amax();
    let smallest = eig
        .eigenvalues
        .iter()
        .fold(f64::INFINITY, |a, &b| a.min(b.abs()));
    if scale == 0.0 || smallest <= 1e-11 * scale {
        return Err(AnalysisError::Singular {
            matrix: "K",
            dof: label(
                dofs,
                dominant_of_smallest(&eig.eigenvalues, &eig.eigenvectors),
            ),
        });
    }
    Ok(())
}

fn label(names: &[String], i: usize) -> String {
    names.get(i).cloned().unwrap_or_else(|| i.to_string())
}

fn dominant_of_smallest(values: &nalgebra::DVector<f64>, vectors: &DMatrix<f64>) -> usize {
    let k = (0..values.len())
        .min_by(|&a, &b| values[a].abs().total_cmp(&values[b].abs()))
        .unwrap_or(0);
    let v = vectors.column(k);
    (0..v.len())
        .max_by(|&a, &b| v[a].abs().total_cmp(&v[b].abs()))
        .unwrap_or(0)
}

/// The modes, sorted by natural frequency; fails for an unstable model.
pub fn modes(sys: &DynSystem, dofs: &[String]) -> Result<Vec<Mode>, AnalysisError> {
    let n = sys.m.nrows();
    let chol = sys.m.clone().cholesky().ok_or(AnalysisError::Singular {
        matrix: "M",
        dof: label(dofs, 0),
    })?;
    let mk = chol.solve(&sys.k);
    let mc = chol.solve(&sys.c);
    let mut a = DMatrix::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = -mk[(i, j)];
            a[(n + i, n + j)] = -mc[(i, j)];
        }
    }
    let eigenvalues = a.complex_eigenvalues();
    let mut out = Vec::new();
    for &s in eigenvalues.iter() {
        if s.im < 0.0 {
            continue;
        }
        let shape = null_vector(sys, s);
        let mphi: Vec<Complex64> = (0..n)
            .map(|i| (0..n).map(|j| shape[j] * sys.m[(i, j)]).sum())
            .collect();
        let raw: Vec<f64> = (0..n)
            .map(|i| (shape[i].conj() * mphi[i]).re.max(0.0))
            .collect();
        let total: f64 = raw.iter().sum();
        let energy: Vec<f64> = raw.iter().map(|e| e / total).collect();
        let dominant = (0..n)
            .max_by(|&i, &j| energy[i].total_cmp(&energy[j]))
            .unwrap_or(0);
        let abs = s.norm();
        let overdamped = s.im <= 1e-9 * abs;
        out.push(Mode {
            eigenvalue: s,
            frequency_hz: abs / (2.0 * std::f64::consts::PI),
            damped_hz: if overdamped {
                0.0
            } else {
                s.im / (2.0 * std::f64::consts::PI)
            },
            damping_ratio: if overdamped { 1.0 } else { -s.re / abs },
            dominant,
            energy,
            shape,
        });
    }
    // The fastest-growing mode, if any, names the instability.
    let growing = out
        .iter()
        .filter(|m| m.eigenvalue.re > 1e-9 * m.eigenvalue.norm())
        .max_by(|a, b| a.eigenvalue.re.total_cmp(&b.eigenvalue.re));
    if let Some(m) = growing {
        return Err(AnalysisError::Unstable {
            frequency_hz: m.frequency_hz,
            dof: label(dofs, m.dominant),
        });
    }
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(out)
}

/// The null vector of `s^2 M + s C + K`, by SVD, scaled so its largest component is 1.
fn null_vector(sys: &DynSystem, s: Complex64) -> Vec<Complex64> {
    let n = sys.m.nrows();
    let p = DMatrix::<Complex64>::from_fn(n, n, |i, j| {
        s * s * sys.m[(i, j)] + s * sys.c[(i, j)] + sys.k[(i, j)]
    });
    let svd = p.svd(false, true);
    let vt = svd.v_t.expect("requested");
    let k = (0..n)
        .min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]))
        .unwrap_or(0);
    let v: Vec<Complex64> = (0..n).map(|j| vt[(k, j)].conj()).collect();
    let big = v
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or(Complex64::new(1.0, 0.0));
    v.into_iter().map(|x| x / big).collect()
}
