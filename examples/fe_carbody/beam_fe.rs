//! A free-free uniform Euler-Bernoulli beam by finite elements: two-node Hermite elements
//! (deflection and slope at each node, cubic shape functions), consistent mass, its normal
//! modes by `K phi = w^2 M phi`, and the Universal File that carries them.

use std::fmt::Write as _;

use nalgebra::DMatrix;

/// A uniform beam on nodes along its axis.
pub struct Beam {
    /// Total mass (kg).
    pub mass: f64,
    /// Bending stiffness EI (N m^2).
    pub ei: f64,
    /// The nodes' positions from the beam's centre (m), increasing, ends included.
    pub nodes: Vec<f64>,
}

/// One normal mode, mass-normalised (`phi^T M phi = 1` kg).
pub struct FeMode {
    /// Natural frequency (Hz; 0 for the rigid-body modes).
    pub frequency_hz: f64,
    /// Deflection at each node (m per unit modal coordinate).
    pub deflection: Vec<f64>,
    /// Slope dw/dx at each node (rad).
    pub slope: Vec<f64>,
}

/// Nodes from `-length/2` to `length/2` with `elements` elements, every point of `through`
/// a node: the segments between them share the elements in proportion to their lengths
/// (largest remainders).
pub fn mesh(length: f64, through: &[f64], elements: usize) -> Vec<f64> {
    let mut breaks = vec![-0.5 * length];
    let mut inner: Vec<f64> = through.to_vec();
    inner.sort_by(f64::total_cmp);
    breaks.extend(inner);
    breaks.push(0.5 * length);
    let parts: Vec<f64> = breaks.windows(2).map(|w| w[1] - w[0]).collect();
    let ideal: Vec<f64> = parts.iter().map(|p| p / length * elements as f64).collect();
    let mut counts: Vec<usize> = ideal.iter().map(|x| (x.floor() as usize).max(1)).collect();
    while counts.iter().sum::<usize>() < elements {
        let k = (0..counts.len())
            .max_by(|&a, &b| {
                (ideal[a] - counts[a] as f64).total_cmp(&(ideal[b] - counts[b] as f64))
            })
            .expect("a segment");
        counts[k] += 1;
    }
    let mut nodes = vec![breaks[0]];
    for (k, &n) in counts.iter().enumerate() {
        for i in 1..=n {
            nodes.push(breaks[k] + parts[k] * i as f64 / n as f64);
        }
    }
    nodes
}

/// The lowest `count` modes (rigid-body modes first, at zero frequency).
pub fn modes(beam: &Beam, count: usize) -> Vec<FeMode> {
    let nodes = &beam.nodes;
    let length = nodes[nodes.len() - 1] - nodes[0];
    let rho = beam.mass / length;
    let n = 2 * nodes.len();
    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut m = DMatrix::<f64>::zeros(n, n);
    for e in 0..nodes.len() - 1 {
        let h = nodes[e + 1] - nodes[e];
        let ke = [
            [12.0, 6.0 * h, -12.0, 6.0 * h],
            [6.0 * h, 4.0 * h * h, -6.0 * h, 2.0 * h * h],
            [-12.0, -6.0 * h, 12.0, -6.0 * h],
            [6.0 * h, 2.0 * h * h, -6.0 * h, 4.0 * h * h],
        ];
        let me = [
            [156.0, 22.0 * h, 54.0, -13.0 * h],
            [22.0 * h, 4.0 * h * h, 13.0 * h, -3.0 * h * h],
            [54.0, 13.0 * h, 156.0, -22.0 * h],
            [-13.0 * h, -3.0 * h * h, -22.0 * h, 4.0 * h * h],
        ];
        for a in 0..4 {
            for b in 0..4 {
                k[(2 * e + a, 2 * e + b)] += beam.ei / h.powi(3) * ke[a][b];
                m[(2 * e + a, 2 * e + b)] += rho * h / 420.0 * me[a][b];
            }
        }
    }
    // K phi = w^2 M phi with M = L L^T: (L^-1 K L^-T) y = w^2 y, phi = L^-T y.
    let l = m
        .cholesky()
        .expect("the consistent mass matrix is positive definite")
        .l();
    let l_inv = l.clone().try_inverse().expect("L is invertible");
    let a = &l_inv * &k * l_inv.transpose();
    let a = 0.5 * (&a + a.transpose());
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    order
        .into_iter()
        .take(count)
        .map(|i| {
            let phi = l_inv.transpose() * eig.eigenvectors.column(i);
            // A sign fixed by the first node's deflection (or slope), for reproducible files.
            let sign = if phi[0].abs() > 1e-12 {
                phi[0].signum()
            } else {
                phi[1].signum()
            };
            FeMode {
                frequency_hz: eig.eigenvalues[i].max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
                deflection: (0..nodes.len()).map(|j| sign * phi[2 * j]).collect(),
                slope: (0..nodes.len()).map(|j| sign * phi[2 * j + 1]).collect(),
            }
        })
        .collect()
}

/// How a file's axes and units relate to the vehicle's, as a modal body's `frame` states
/// them: `vehicle = scale A (file - origin)`, `A` mapping the file's axis `axes[k].0` (sign
/// `axes[k].1`) to the vehicle's axis `k`.
pub struct FileFrame {
    /// The body's centre in the file's coordinates.
    pub origin: [f64; 3],
    /// For each vehicle axis, the file's axis and its sign.
    pub axes: [(usize, f64); 3],
    /// Metres per unit of the file's lengths.
    pub scale: f64,
}

impl FileFrame {
    /// The vehicle's own frame, in metres.
    pub const VEHICLE: FileFrame = FileFrame {
        origin: [0.0; 3],
        axes: [(0, 1.0), (1, 1.0), (2, 1.0)],
        scale: 1.0,
    };

    fn det(&self) -> f64 {
        let mut a = [[0.0; 3]; 3];
        for (k, &(axis, sign)) in self.axes.iter().enumerate() {
            a[k][axis] = sign;
        }
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    }

    /// A vehicle vector (m) in the file's axes and unit.
    fn vector(&self, v: [f64; 3]) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (k, &(axis, sign)) in self.axes.iter().enumerate() {
            out[axis] = sign * v[k] / self.scale;
        }
        out
    }

    fn position(&self, p: [f64; 3]) -> [f64; 3] {
        let v = self.vector(p);
        [0, 1, 2].map(|k| self.origin[k] + v[k])
    }

    fn rotation(&self, r: [f64; 3]) -> [f64; 3] {
        let det = self.det();
        let mut out = [0.0; 3];
        for (k, &(axis, sign)) in self.axes.iter().enumerate() {
            out[axis] = det * sign * r[k];
        }
        out
    }
}

/// The beam's nodes (data set 2411) and modes (data set 55, six values a node, double
/// precision) as a Universal File in `frame`. `normalised`: modal masses written as 0
/// (mass-normalised shapes); otherwise each shape is scaled to a unit peak deflection and its
/// modal mass written.
pub fn universal_file(
    beam: &Beam,
    modes: &[FeMode],
    frame: &FileFrame,
    normalised: bool,
) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "    -1\n   151\nrailvib examples/fe_carbody\nfree-free Euler-Bernoulli beam, Hermite elements\n    -1");
    let _ = writeln!(t, "    -1\n  2411");
    for (j, &x) in beam.nodes.iter().enumerate() {
        let p = frame.position([x, 0.0, 0.0]);
        let _ = writeln!(t, "{:10}{:10}{:10}{:10}", j + 1, 1, 1, 11);
        let _ = writeln!(t, "{:25.16E}{:25.16E}{:25.16E}", p[0], p[1], p[2]);
    }
    let _ = writeln!(t, "    -1");
    for (i, mode) in modes.iter().enumerate() {
        let peak = mode.deflection.iter().fold(0.0f64, |a, w| a.max(w.abs()));
        let (factor, mass) = if normalised || peak == 0.0 {
            (1.0, 0.0)
        } else {
            (
                1.0 / peak,
                1.0 / (peak * peak) / (frame.scale * frame.scale),
            )
        };
        let _ = writeln!(t, "    -1\n    55");
        for id in [
            "normal mode of a free-free beam",
            "railvib examples/fe_carbody",
            "NONE",
            "NONE",
            "NONE",
        ] {
            let _ = writeln!(t, "{id:<80}");
        }
        let _ = writeln!(t, "{:10}{:10}{:10}{:10}{:10}{:10}", 1, 2, 2, 8, 4, 6);
        let _ = writeln!(t, "{:10}{:10}{:10}{:10}", 2, 4, 1, i + 1);
        let _ = writeln!(
            t,
            "{:20.12E}{:20.12E}{:20.12E}{:20.12E}",
            mode.frequency_hz, mass, 0.0, 0.0
        );
        for j in 0..beam.nodes.len() {
            let w = factor * mode.deflection[j];
            // Pitch (front up) is -r_y: the slope dw/dx.
            let u = frame.vector([0.0, 0.0, w]);
            let r = frame.rotation([0.0, -factor * mode.slope[j], 0.0]);
            let _ = writeln!(t, "{:10}", j + 1);
            let _ = writeln!(
                t,
                "{:20.12E}{:20.12E}{:20.12E}{:20.12E}{:20.12E}{:20.12E}",
                u[0], u[1], u[2], r[0], r[1], r[2]
            );
        }
        let _ = writeln!(t, "    -1");
    }
    t
}

/// The same modes as a table (CSV, one row per mode and node, translations only) in the
/// vehicle's frame: mass-normalised.
pub fn table(beam: &Beam, modes: &[FeMode]) -> String {
    let mut t = "mode, frequency_hz, modal_mass, node, x, y, z, ux, uy, uz\n".to_string();
    for (i, mode) in modes.iter().enumerate() {
        for (j, &x) in beam.nodes.iter().enumerate() {
            let _ = writeln!(
                t,
                "{}, {:.15e}, 0, {}, {:.15e}, 0, 0, 0, 0, {:.15e}",
                i + 1,
                mode.frequency_hz,
                j + 1,
                x,
                mode.deflection[j]
            );
        }
    }
    t
}
