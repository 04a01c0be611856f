//! Deflection rows: a body's displacement at a point in a direction, and its rotation about
//! an axis, over the coordinates. A point at `xi` along the body from its centre, `s` to the
//! left of its centre line and `h` above its reference line moves (small rotations)
//! `u_z = z + xi th + s phi + sum X(xi) T` (vertical modes),
//! `u_y = y + xi psi - h phi + sum X(xi) L` (lateral modes) and
//! `u_x = -h (th + sum X'(xi) T) - s (psi + sum X'(xi) L)`; a modal body's modes add their
//! translations at the point, and their rotations about the axes (pitch is `-r_y`).

use super::*;

/// Where on a body a point is: along it from its centre, to the left, above.
pub(super) struct Point<'p> {
    pub xi: &'p Poly,
    pub side: Option<&'p Poly>,
    pub height: Option<&'p Poly>,
    /// A modal body's modes at the point: coordinate, translations (m) and rotations (rad).
    pub modal: &'p [(usize, [f64; 6])],
}

/// Adds `factor` times component `k` of every modal shape at the point to `row`.
fn add_modal(row: &mut [Poly], modal: &[(usize, [f64; 6])], k: usize, factor: &Poly) {
    for &(dof, u) in modal {
        row[dof] = row[dof].add(&factor.scale(u[k]));
    }
}

/// Whether mode `m` is a beam's bending mode in `direction`.
fn bends(m: &BendingMode, direction: Direction) -> bool {
    m.shape.beam().is_some() && m.direction == direction
}

/// Adds the displacement of `body` at `p` in `direction`, times `sign`, to `row`.
pub(super) fn add_displacement(
    row: &mut [Poly],
    body: &Body,
    modes: &[BendingMode],
    p: &Point,
    direction: Direction,
    sign: f64,
) {
    let add = |row: &mut [Poly], i: Option<usize>, term: &Poly| {
        if let Some(i) = i {
            row[i] = row[i].add(term);
        }
    };
    let k = match direction {
        Direction::Longitudinal => 0,
        Direction::Lateral => 1,
        Direction::Vertical => 2,
    };
    add_modal(row, p.modal, k, &Poly::constant(sign));
    match direction {
        Direction::Vertical => {
            add_vertical(row, body, modes, p.xi, sign);
            if let Some(s) = p.side {
                add(row, body.roll, &s.scale(sign));
            }
        }
        Direction::Lateral => {
            add(row, body.lateral, &Poly::constant(sign));
            add(row, body.yaw, &p.xi.scale(sign));
            if let Some(h) = p.height {
                add(row, body.roll, &h.scale(-sign));
            }
            for &mi in &body.modes {
                if bends(&modes[mi], Direction::Lateral) {
                    let dof = modes[mi].coordinate;
                    row[dof] = row[dof].add(&shape(&modes[mi], 0, p.xi).scale(sign));
                }
            }
        }
        Direction::Longitudinal => {
            let h = p.height.cloned().unwrap_or_default();
            add_slope(row, body, modes, p.xi, &h.scale(-sign));
            if let Some(s) = p.side {
                add_yaw(row, body, modes, p.xi, &s.scale(-sign));
            }
        }
    }
}

/// Adds the rotation of `body` at `xi` about `axis`, times `sign`, to `row` (the beam's
/// slope included about pitch and yaw).
pub(super) fn add_rotation(
    row: &mut [Poly],
    body: &Body,
    modes: &[BendingMode],
    p: &Point,
    axis: Axis,
    sign: f64,
) {
    let factor = Poly::constant(sign);
    let xi = p.xi;
    match axis {
        Axis::Pitch => add_modal(row, p.modal, 4, &factor.scale(-1.0)),
        Axis::Roll => add_modal(row, p.modal, 3, &factor),
        Axis::Yaw => add_modal(row, p.modal, 5, &factor),
    }
    match axis {
        Axis::Pitch => add_slope(row, body, modes, xi, &factor),
        Axis::Roll => {
            if let Some(i) = body.roll {
                row[i] = row[i].add(&factor);
            }
        }
        Axis::Yaw => add_yaw(row, body, modes, xi, &factor),
    }
}

/// Adds the yaw of `body` at `xi` (its yaw and its lateral modes' slope), times `factor`.
fn add_yaw(row: &mut [Poly], body: &Body, modes: &[BendingMode], xi: &Poly, factor: &Poly) {
    if let Some(i) = body.yaw {
        row[i] = row[i].add(factor);
    }
    for &mi in &body.modes {
        if bends(&modes[mi], Direction::Lateral) {
            let dof = modes[mi].coordinate;
            row[dof] = row[dof].add(&shape(&modes[mi], 1, xi).mul(factor));
        }
    }
}

/// Adds the vertical displacement of `body` at local position `xi`, times `sign`, to `row`.
fn add_vertical(row: &mut [Poly], body: &Body, modes: &[BendingMode], xi: &Poly, sign: f64) {
    if let Some(i) = body.bounce {
        row[i] = row[i].add(&Poly::constant(sign));
    }
    if let Some(i) = body.pitch {
        row[i] = row[i].add(&xi.scale(sign));
    }
    for &mi in &body.modes {
        if bends(&modes[mi], Direction::Vertical) {
            let dof = modes[mi].coordinate;
            row[dof] = row[dof].add(&shape(&modes[mi], 0, xi).scale(sign));
        }
    }
}

/// Adds the pitch slope of `body` at `xi` (its pitch and its vertical modes' slope), times
/// `factor`, to `row`.
fn add_slope(row: &mut [Poly], body: &Body, modes: &[BendingMode], xi: &Poly, factor: &Poly) {
    if let Some(i) = body.pitch {
        row[i] = row[i].add(factor);
    }
    for &mi in &body.modes {
        if bends(&modes[mi], Direction::Vertical) {
            let dof = modes[mi].coordinate;
            row[dof] = row[dof].add(&shape(&modes[mi], 1, xi).mul(factor));
        }
    }
}

/// `X` (deriv 0) or `X'` (deriv 1) of a mode at `xi`, with the argument's sign made canonical
/// by the mode's parity, and folded to a number at the centre where it does not depend on L.
fn shape(mode: &BendingMode, deriv: u8, xi: &Poly) -> Poly {
    let Some(beam) = mode.shape.beam() else {
        return Poly::zero();
    };
    let parity = beam.parity;
    let odd = if deriv == 0 {
        parity < 0.0
    } else {
        parity > 0.0
    };
    if xi.is_zero() {
        return if odd {
            Poly::zero()
        } else if deriv == 0 {
            Poly::constant(beam.shape(0.0, 1.0))
        } else {
            Poly::atom(Atom::Shape {
                mode: mode.dof.clone(),
                deriv,
                xi: Box::new(Poly::zero()),
            })
        };
    }
    let (arg, factor) = if xi.leading_sign() < 0.0 {
        (xi.scale(-1.0), if odd { -1.0 } else { 1.0 })
    } else {
        (xi.clone(), 1.0)
    };
    Poly::atom(Atom::Shape {
        mode: mode.dof.clone(),
        deriv,
        xi: Box::new(arg),
    })
    .scale(factor)
}
