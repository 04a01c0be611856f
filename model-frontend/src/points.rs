//! Vertical displacement at any point of a body as a row over the coordinates, numerically.

use crate::ir::{Body, Vehicle};
use crate::values::Values;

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

impl Vehicle {
    /// Index of the body called `name`.
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// Row `r` with `z(x) = r . q`: the vertical displacement of body `body` at global position
    /// `x` (m), at `values`.
    pub fn point_row(&self, body: usize, x: f64, values: &Values) -> Vec<f64> {
        let b: &Body = &self.bodies[body];
        let mut row = vec![0.0; self.dofs.len()];
        let xi = x - b.at.eval(values);
        if let Some(i) = b.bounce {
            row[i] += 1.0;
        }
        if let Some(i) = b.pitch {
            row[i] += xi;
        }
        for &mi in &b.modes {
            let mode = &self.modes[mi];
            row[mode.coordinate] += mode.shape.shape(xi, mode.length.eval(values));
        }
        row
    }

    /// The observable extent of body `body` at `values`: its length (a beam's, or a rigid
    /// body's optional one), otherwise the span of its outputs; `None` for a rigid body without
    /// a length observed at a single point only.
    pub fn extent(&self, body: usize, values: &Values) -> Option<Extent> {
        let b = &self.bodies[body];
        let centre = b.at.eval(values);
        if let Some(length) = &b.length {
            let half = 0.5 * length.eval(values);
            return Some(Extent {
                centre,
                rear: centre - half,
                front: centre + half,
            });
        }
        let at: Vec<f64> = self
            .outputs
            .iter()
            .filter(|o| o.body == body)
            .map(|o| o.at.eval(values))
            .collect();
        let rear = at.iter().copied().fold(f64::INFINITY, f64::min);
        let front = at.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (front > rear).then_some(Extent {
            centre,
            rear,
            front,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::poly::Env;

    const SRC: &str = include_str!("../../models/flexible.rv");

    #[test]
    fn point_rows_equal_the_output_rows_at_the_outputs() {
        let model = crate::compile("flexible.rv", SRC).unwrap();
        let values = model.defaults();
        let v = &model.vehicle;
        for o in &v.outputs {
            let row = v.point_row(o.body, o.at.eval(&values), &values);
            for (r, p) in row.iter().zip(&o.row) {
                assert!(
                    (r - p.eval(&values as &dyn Env)).abs() < 1e-12,
                    "{}",
                    o.name
                );
            }
        }
    }

    #[test]
    fn a_beam_extends_over_its_length() {
        let model = crate::compile("flexible.rv", SRC).unwrap();
        let values = model.defaults();
        let e = model.vehicle.extent(0, &values).unwrap();
        assert_eq!((e.rear, e.centre, e.front), (-13.2, 0.0, 13.2));
    }
}
