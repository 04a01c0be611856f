//! A modal file's axes and length unit mapped to the vehicle's (x forward, y to the left, z
//! up, metres, about the body's reference point): `frame { origin = (x, y, z)  axes = "-x y
//! -z"  scale = 0.001 }`.
//!
//! `axes` names, for the vehicle's x, y and z in turn, the file's axis each is, with its
//! sign: `"-x y -z"` reads a file whose x points backwards and whose z points down. `origin`
//! is the body's reference point in the file's coordinates (its units), `scale` the file's
//! length unit in metres. A node at `p` in the file is at `scale A (p - origin)` on the
//! vehicle; a shape's translations map as `scale A u`, its rotations (axial vectors, in
//! radians) as `det(A) A r`; a modal mass (the file's mass unit times its length unit
//! squared) becomes `scale^2` times it, and shapes normalised to unit modal mass in the
//! file's units have modal mass `scale^2` in SI.

use super::{Mode, Modes, Node};

/// The map from a file's frame to the vehicle's.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// The body's reference point in the file's coordinates.
    pub origin: [f64; 3],
    /// For each vehicle axis, the file's axis (0, 1, 2) and the sign.
    pub axes: [(usize, f64); 3],
    /// The file's length unit in metres.
    pub scale: f64,
}

impl Default for Frame {
    /// The file's frame is the vehicle's, in metres.
    fn default() -> Self {
        Frame {
            origin: [0.0; 3],
            axes: [(0, 1.0), (1, 1.0), (2, 1.0)],
            scale: 1.0,
        }
    }
}

/// `"x y z"`, `"-x y -z"`, `"y -x z"`: each vehicle axis's file axis and sign; every file
/// axis once.
pub fn parse_axes(text: &str) -> Result<[(usize, f64); 3], String> {
    let words: Vec<&str> = text.split_whitespace().collect();
    let expected = "three of x, y, z, each once, each with an optional `-` (\"-x y -z\")";
    if words.len() != 3 {
        return Err(format!("axes `{text}`: expected {expected}"));
    }
    let mut out = [(0, 1.0); 3];
    for (slot, w) in out.iter_mut().zip(&words) {
        let (sign, name) = match w.strip_prefix('-') {
            Some(rest) => (-1.0, rest),
            None => (1.0, w.strip_prefix('+').unwrap_or(w)),
        };
        let axis = match name {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            _ => {
                return Err(format!(
                    "axes `{text}`: `{w}` is no axis; expected {expected}"
                ))
            }
        };
        *slot = (axis, sign);
    }
    let mut seen = [false; 3];
    for (a, _) in out {
        if std::mem::replace(&mut seen[a], true) {
            return Err(format!("axes `{text}`: an axis twice; expected {expected}"));
        }
    }
    Ok(out)
}

impl Frame {
    /// The determinant of the axes' map: -1 for a mirror.
    fn det(&self) -> f64 {
        let mut m = [[0.0; 3]; 3];
        for (row, &(a, s)) in self.axes.iter().enumerate() {
            m[row][a] = s;
        }
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    }

    fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        self.axes.map(|(a, s)| s * v[a])
    }

    /// `modes` in the vehicle's frame and SI units; every modal mass given (see the module).
    pub fn apply(&self, modes: &Modes) -> Modes {
        let all: Vec<usize> = (0..modes.modes.len()).collect();
        self.apply_to(modes, &all)
    }

    /// [`Frame::apply`] to the modes at `chosen` (indices in [`Modes::modes`]) only, in that
    /// order.
    pub fn apply_to(&self, modes: &Modes, chosen: &[usize]) -> Modes {
        let det = self.det();
        let nodes = modes
            .nodes
            .iter()
            .map(|n| {
                let d = [0, 1, 2].map(|k| n.position[k] - self.origin[k]);
                Node {
                    label: n.label,
                    position: self.rotate(d).map(|x| self.scale * x),
                }
            })
            .collect();
        let mapped = chosen
            .iter()
            .map(|&i| &modes.modes[i])
            .map(|m| Mode {
                number: m.number,
                frequency_hz: m.frequency_hz,
                modal_mass: Some(m.modal_mass.unwrap_or(1.0) * self.scale * self.scale),
                damping_ratio: m.damping_ratio,
                shape: m
                    .shape
                    .iter()
                    .map(|v| {
                        let t = self.rotate([v[0], v[1], v[2]]).map(|x| self.scale * x);
                        let r = self.rotate([v[3], v[4], v[5]]).map(|x| det * x);
                        [t[0], t[1], t[2], r[0], r[1], r[2]]
                    })
                    .collect(),
            })
            .collect();
        Modes {
            nodes,
            modes: mapped,
            every: modes.every.clone(),
            rotations: modes.rotations,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one_node() -> Modes {
        Modes {
            nodes: vec![Node {
                label: 5,
                position: [1000.0, 200.0, -1500.0],
            }],
            modes: vec![Mode {
                number: 7,
                frequency_hz: 8.0,
                modal_mass: None,
                damping_ratio: 0.0,
                shape: vec![[1.0, 2.0, 3.0, 0.1, 0.2, 0.3]],
            }],
            every: vec![(7, 8.0)],
            rotations: true,
        }
    }

    #[test]
    fn axes_origin_and_unit_by_hand() {
        // The file in mm, x backwards, z down, the reference point at (500, 0, -1000).
        let f = Frame {
            origin: [500.0, 0.0, -1000.0],
            axes: parse_axes("-x y -z").unwrap(),
            scale: 1e-3,
        };
        let m = f.apply(&one_node());
        assert_eq!(m.nodes[0].position, [-0.5, 0.2, 0.5]);
        let s = m.modes[0].shape[0];
        // Translations: -1, 2, -3 mm; a proper rotation (det +1) maps rotations alike.
        assert_eq!(s[..3], [-1e-3, 2e-3, -3e-3]);
        assert_eq!(s[3..], [-0.1, 0.2, -0.3]);
        assert_eq!(m.modes[0].modal_mass, Some(1e-6));
        // A mirror (det -1): rotations, axial vectors, change sign once more.
        let mirror = Frame {
            axes: parse_axes("-x y z").unwrap(),
            ..Frame::default()
        };
        assert_eq!(
            mirror.apply(&one_node()).modes[0].shape[0][3..],
            [0.1, -0.2, -0.3]
        );
        // A permutation.
        let turned = Frame {
            axes: parse_axes("y -x z").unwrap(),
            ..Frame::default()
        };
        assert_eq!(
            turned.apply(&one_node()).nodes[0].position,
            [200.0, -1000.0, -1500.0]
        );
    }

    #[test]
    fn axes_are_checked() {
        assert!(parse_axes("x y").unwrap_err().contains("three"));
        assert!(parse_axes("x x z").unwrap_err().contains("twice"));
        assert!(parse_axes("x y w").unwrap_err().contains("`w` is no axis"));
        assert_eq!(
            parse_axes("+x -y z").unwrap(),
            [(0, 1.0), (1, -1.0), (2, 1.0)]
        );
    }
}
