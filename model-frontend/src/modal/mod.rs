//! A carbody's modes from finite elements or a modal test: nodes and their mode shapes, read
//! from a Universal File ([`uff`]) or a table ([`table`], or [`json`]), for a modal body.
//!
//! The data are kept as the file gives them (its numbering, axes and units); a body maps
//! them to the vehicle's.

mod fields;
pub mod files;
pub mod frame;
pub mod json;
pub mod pick;
pub mod table;
pub mod uff;

/// Below this frequency (Hz) a file's mode is a rigid-body mode: a free-free model's six
/// come out at numerically zero frequency, and no carbody bends this slowly.
pub const RIGID_BELOW_HZ: f64 = 0.1;

/// A node: its label in the file and its position (the file's axes and length unit).
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// The file's node label.
    pub label: i64,
    /// Coordinates.
    pub position: [f64; 3],
}

/// One normal mode.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// The file's mode number.
    pub number: i64,
    /// Natural frequency (Hz).
    pub frequency_hz: f64,
    /// Modal mass in the file's units; `None` when the file gives none (0): its shapes are
    /// taken as mass-normalised.
    pub modal_mass: Option<f64>,
    /// Modal viscous damping ratio, as the file gives it (0 when none).
    pub damping_ratio: f64,
    /// The shape at each node, in [`Modes::nodes`] order: translations, then rotations when
    /// the file has them.
    pub shape: Vec<[f64; 6]>,
}

/// Nodes and modes read from a file.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// The nodes.
    pub nodes: Vec<Node>,
    /// The modes read, in the file's order.
    pub modes: Vec<Mode>,
    /// Every mode of the file (read or not): its number and frequency (Hz), in the file's
    /// order.
    pub every: Vec<(i64, f64)>,
    /// Whether the shapes carry rotations (six values a node).
    pub rotations: bool,
}

/// Whether the nodes lie on one straight line (a stick model).
pub fn on_a_line(nodes: &[Node]) -> bool {
    let Some(first) = nodes.first() else {
        return true;
    };
    let Some(far) = nodes.iter().max_by(|a, b| {
        distance(a.position, first.position).total_cmp(&distance(b.position, first.position))
    }) else {
        return true;
    };
    let d = [0, 1, 2].map(|k| far.position[k] - first.position[k]);
    let length = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    if length == 0.0 {
        return true;
    }
    nodes.iter().all(|n| {
        let p = [0, 1, 2].map(|k| n.position[k] - first.position[k]);
        let c = [
            p[1] * d[2] - p[2] * d[1],
            p[2] * d[0] - p[0] * d[2],
            p[0] * d[1] - p[1] * d[0],
        ];
        (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt() <= 1e-9 * length * length
    })
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Why a modal file could not be read: where and what.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModalError {
    /// Line, 1-based (0: the file as a whole).
    pub line: usize,
    /// What is wrong and what was expected.
    pub message: String,
}

impl std::fmt::Display for ModalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.line {
            0 => write!(f, "{}", self.message),
            l => write!(f, "line {l}: {}", self.message),
        }
    }
}

impl std::error::Error for ModalError {}
