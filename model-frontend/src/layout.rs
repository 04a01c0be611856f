//! A vehicle's geometry at one parameter set, as numbers: where each body is, what its
//! coordinates mean at any point along it, and each element's stiffness. What the analyses
//! along a body and the diagnosis of a singular stiffness matrix need, without the model file:
//! compiled models emit it as generated code, files evaluate it from the IR
//! ([`Vehicle::layout`]).

use crate::ast::Direction;
use crate::ir::{ModeShape, Vehicle};
use crate::values::Values;

/// The geometry of a vehicle at one parameter set.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Number of coordinates.
    pub dofs: usize,
    /// The bodies, in file order.
    pub bodies: Vec<BodyLayout>,
    /// The outputs, in row order of O.
    pub outputs: Vec<OutputLayout>,
    /// The spring-damper elements, in file order.
    pub elements: Vec<ElementLayout>,
}

/// One output point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutputLayout {
    /// Index of the body it is on.
    pub body: usize,
    /// Its longitudinal position (m, global).
    pub at: f64,
    /// The direction it observes.
    pub direction: Direction,
    /// Its distance to the left of the body's centre line (m; 0 when not given).
    pub side: f64,
    /// Its height above the body's reference line (m; 0 when not given).
    pub height: f64,
}

/// One body: its centre, length and coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyLayout {
    /// Name, as in the file.
    pub name: String,
    /// Longitudinal position of its centre (m, positive to the front).
    pub centre: f64,
    /// Its length (m): a beam's, or a rigid body's optional one.
    pub length: Option<f64>,
    /// Index of its bounce coordinate.
    pub bounce: Option<usize>,
    /// Index of its pitch coordinate (rad, nose up positive).
    pub pitch: Option<usize>,
    /// Index of its lateral coordinate (m, to the left).
    pub lateral: Option<usize>,
    /// Index of its roll coordinate (rad, left side up).
    pub roll: Option<usize>,
    /// Index of its yaw coordinate (rad, nose left).
    pub yaw: Option<usize>,
    /// Its bending modes.
    pub modes: Vec<ModeLayout>,
}

/// One bending mode of a beam body.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeLayout {
    /// Index of its modal coordinate.
    pub coordinate: usize,
    /// Its shape: a beam's eigenfunction, or a file's along the centre line.
    pub shape: ModeShape,
    /// The direction it bends in.
    pub direction: Direction,
    /// The beam length it is normalised on (m).
    pub length: f64,
}

/// One element: its stiffness and inertance.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementLayout {
    /// Name, as in the file.
    pub name: String,
    /// Its stiffness at the parameter set (N/m; N m/rad on a rotational element).
    pub stiffness: f64,
    /// Its inertance (kg; kg m^2 on a rotational element).
    pub inertance: f64,
    /// Whether an end is a track input.
    pub to_track: bool,
}

/// Where a body can be observed: its centre and the ends of its observable extent (global
/// longitudinal positions, m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extent {
    /// Centre of the body.
    pub centre: f64,
    /// Rear end.
    pub rear: f64,
    /// Front end.
    pub front: f64,
}

impl Layout {
    /// Index of the body called `name`.
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// Row `r` with `z(x) = r . q`: the vertical displacement of body `body` at global position
    /// `x` (m).
    pub fn point_row(&self, body: usize, x: f64) -> Vec<f64> {
        self.row_in(body, x, Direction::Vertical, 0.0)
    }

    /// Row `r` with `u(x) = r . q`: the displacement in `direction` of body `body` at global
    /// position `x` (m), on its centre line at `height` (m) above its reference line:
    /// `z + xi th + sum X T`, `y + xi psi - h phi + sum X L`, `-h (th + sum X' T)` (vertical
    /// modes T, lateral modes L), as the outputs' rows.
    pub fn row_in(&self, body: usize, x: f64, direction: Direction, height: f64) -> Vec<f64> {
        let b = &self.bodies[body];
        let mut row = vec![0.0; self.dofs];
        let xi = x - b.centre;
        let mut add = |i: Option<usize>, value: f64| {
            if let Some(i) = i {
                row[i] += value;
            }
        };
        let bending = |d: Direction| {
            b.modes.iter().filter_map(move |m| match &m.shape {
                ModeShape::Beam(beam) if m.direction == d => Some((m, beam)),
                _ => None,
            })
        };
        match direction {
            Direction::Vertical => {
                add(b.bounce, 1.0);
                add(b.pitch, xi);
                for (m, beam) in bending(Direction::Vertical) {
                    add(Some(m.coordinate), beam.shape(xi, m.length));
                }
            }
            Direction::Lateral => {
                add(b.lateral, 1.0);
                add(b.yaw, xi);
                add(b.roll, -height);
                for (m, beam) in bending(Direction::Lateral) {
                    add(Some(m.coordinate), beam.shape(xi, m.length));
                }
            }
            Direction::Longitudinal => {
                add(b.pitch, -height);
                for (m, beam) in bending(Direction::Vertical) {
                    add(
                        Some(m.coordinate),
                        -height * beam.derivative(1, xi, m.length),
                    );
                }
            }
        }
        // A file's mode at the height: u + r x (0, 0, h).
        for m in &b.modes {
            if let ModeShape::File(f) = &m.shape {
                let u = f.at(xi);
                let value = match direction {
                    Direction::Vertical => u[2],
                    Direction::Lateral => u[1] - height * u[3],
                    Direction::Longitudinal => u[0] + height * u[4],
                };
                add(Some(m.coordinate), value);
            }
        }
        row
    }

    /// The observable extent of body `body`: its length, otherwise the span of its outputs;
    /// `None` for a body without a length observed at a single point only.
    pub fn extent(&self, body: usize) -> Option<Extent> {
        let b = &self.bodies[body];
        let centre = b.centre;
        if let Some(length) = b.length {
            let half = 0.5 * length;
            return Some(Extent {
                centre,
                rear: centre - half,
                front: centre + half,
            });
        }
        let at = self.outputs.iter().filter(|o| o.body == body).map(|o| o.at);
        let rear = at.clone().fold(f64::INFINITY, f64::min);
        let front = at.fold(f64::NEG_INFINITY, f64::max);
        (front > rear).then_some(Extent {
            centre,
            rear,
            front,
        })
    }

    /// The inerters with a track end (they pass the track's acceleration on).
    pub fn inerters_to_track(&self) -> Vec<String> {
        self.elements
            .iter()
            .filter(|e| e.to_track && e.inertance != 0.0)
            .map(|e| e.name.clone())
            .collect()
    }

    /// The elements whose stiffness is zero.
    pub fn zero_stiffness(&self) -> Vec<String> {
        self.elements
            .iter()
            .filter(|e| e.stiffness == 0.0)
            .map(|e| e.name.clone())
            .collect()
    }
}

impl Vehicle {
    /// Index of the body called `name`.
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// The geometry at `values`.
    pub fn layout(&self, values: &Values) -> Layout {
        let bodies = self
            .bodies
            .iter()
            .map(|b| BodyLayout {
                name: b.name.clone(),
                centre: b.at.eval(values),
                length: b.length.as_ref().map(|l| l.eval(values)),
                bounce: b.bounce,
                pitch: b.pitch,
                lateral: b.lateral,
                roll: b.roll,
                yaw: b.yaw,
                modes: b
                    .modes
                    .iter()
                    .map(|&mi| {
                        let m = &self.modes[mi];
                        ModeLayout {
                            coordinate: m.coordinate,
                            shape: m.shape.clone(),
                            direction: m.direction,
                            length: m.length.eval(values),
                        }
                    })
                    .collect(),
            })
            .collect();
        let elements = self
            .elements
            .iter()
            .map(|e| ElementLayout {
                name: e.name.clone(),
                stiffness: e.stiffness.eval(values),
                inertance: e.inertance.eval(values),
                to_track: e.b.iter().any(|b| !b.is_zero()),
            })
            .collect();
        let outputs = self
            .outputs
            .iter()
            .map(|o| OutputLayout {
                body: o.body,
                at: o.at.eval(values),
                direction: o.direction,
                side: o.side.as_ref().map_or(0.0, |p| p.eval(values)),
                height: o.height.as_ref().map_or(0.0, |p| p.eval(values)),
            })
            .collect();
        Layout {
            dofs: self.dofs.len(),
            bodies,
            outputs,
            elements,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::ast::Direction;
    use crate::poly::Env;

    const SRC: &str = include_str!("../../models/flexible.rv");

    #[test]
    fn point_rows_equal_the_output_rows_at_the_outputs() {
        let three = std::fs::read_to_string("../models/flexible3d.rv").unwrap();
        let mut directions = Vec::new();
        for (file, text) in [
            ("../models/flexible.rv", SRC),
            ("../models/flexible3d.rv", &three),
        ] {
            let model = crate::check(file, text).unwrap();
            let values = model.defaults();
            let v = &model.vehicle;
            let layout = v.layout(&values);
            for (o, place) in v.outputs.iter().zip(&layout.outputs) {
                assert_eq!(place.side, 0.0, "{}", o.name);
                let row = layout.row_in(o.body, place.at, place.direction, place.height);
                for (r, p) in row.iter().zip(&o.row) {
                    let p = p.eval(&values as &dyn Env);
                    assert!((r - p).abs() < 1e-12, "{}: {r} vs {p}", o.name);
                }
                directions.push(place.direction);
            }
        }
        assert!(Direction::ALL.iter().all(|d| directions.contains(d)));
    }

    #[test]
    fn a_beam_extends_over_its_length() {
        let model = crate::check("../models/flexible.rv", SRC).unwrap();
        let layout = model.vehicle.layout(&model.defaults());
        let e = layout.extent(0).unwrap();
        assert_eq!((e.rear, e.centre, e.front), (-13.2, 0.0, 13.2));
    }

    #[test]
    fn a_rigid_body_without_length_extends_over_its_outputs() {
        let src = r#"
            vehicle v "two outputs"
            param m = 1000 [kg] "mass"
            param k = 4e4 [N/m] "stiffness"
            param j = 500 [kg m^2] "pitch inertia"
            body car: rigid { mass = m inertia = 2 * j at = 0.5 bounce z pitch th }
            input w1 at 2
            input w2 at -2
            vertical s1 { between car and w1 at = 2 stiffness = k }
            vertical s2 { between car and w2 at = -2 stiffness = k }
            output a on car at 3
            output b on car at -1
        "#;
        let model = crate::check("v.rv", src).unwrap();
        let layout = model.vehicle.layout(&model.defaults());
        let e = layout.extent(0).unwrap();
        assert_eq!((e.rear, e.centre, e.front), (-1.0, 0.5, 3.0));
        let row = layout.point_row(0, 3.0);
        assert_eq!(row, vec![1.0, 2.5]);
    }
}
