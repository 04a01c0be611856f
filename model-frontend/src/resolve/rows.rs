//! Deflection rows: a body's vertical displacement and slope at a point, over the
//! coordinates.

use super::*;

/// Adds the vertical displacement of `body` at local position `xi`, times `sign`, to `row`.
pub(crate) fn add_vertical(
    row: &mut [Poly],
    body: &Body,
    modes: &[BendingMode],
    xi: &Poly,
    sign: f64,
) {
    if let Some(i) = body.bounce {
        row[i] = row[i].add(&Poly::constant(sign));
    }
    if let Some(i) = body.pitch {
        row[i] = row[i].add(&xi.scale(sign));
    }
    for &mi in &body.modes {
        let dof = modes[mi].coordinate;
        row[dof] = row[dof].add(&shape(&modes[mi], 0, xi).scale(sign));
    }
}

/// Adds the slope of `body` at `xi`, times `factor`, to `row`.
pub(super) fn add_slope(
    row: &mut [Poly],
    body: &Body,
    modes: &[BendingMode],
    xi: &Poly,
    factor: &Poly,
) {
    if let Some(i) = body.pitch {
        row[i] = row[i].add(factor);
    }
    for &mi in &body.modes {
        let dof = modes[mi].coordinate;
        row[dof] = row[dof].add(&shape(&modes[mi], 1, xi).mul(factor));
    }
}

/// `X` (deriv 0) or `X'` (deriv 1) of a mode at `xi`, with the argument's sign made canonical
/// by the mode's parity, and folded to a number at the centre where it does not depend on L.
fn shape(mode: &BendingMode, deriv: u8, xi: &Poly) -> Poly {
    let parity = mode.shape.parity;
    let odd = if deriv == 0 {
        parity < 0.0
    } else {
        parity > 0.0
    };
    if xi.is_zero() {
        return if odd {
            Poly::zero()
        } else if deriv == 0 {
            Poly::constant(mode.shape.shape(0.0, 1.0))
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
