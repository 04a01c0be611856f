//! Derivatives of a vehicle's symbolic matrices with respect to one primary parameter, by the
//! chain rule through the derived parameters (each derived parameter's derivative is the
//! derivative of its definition), the functions, the powers and the bending modes' shapes
//! (their positions and beam lengths); simplified as they are built.

use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt::Write as _;

use crate::assemble::SymbolicSystem;
use crate::ir::{ParamValue, Vehicle};
use crate::poly::{Poly, Wrt};
use crate::values::ValueError;

/// Differentiation with respect to the primary parameter `param` of `vehicle`.
pub struct WrtParam<'v> {
    vehicle: &'v Vehicle,
    param: &'v str,
    /// The derived parameters' derivatives, as found.
    derived: RefCell<HashMap<String, Poly>>,
}

impl<'v> WrtParam<'v> {
    /// With respect to `param`, which must be a primary parameter of `vehicle`.
    pub fn new(vehicle: &'v Vehicle, param: &'v str) -> Result<Self, ValueError> {
        if let Some(p) = vehicle.pinned(param) {
            return Err(ValueError::Pinned {
                name: param.to_string(),
                point: p.point.clone(),
            });
        }
        match vehicle.param(param).map(|p| &p.value) {
            Some(ParamValue::Primary(_)) => Ok(WrtParam {
                vehicle,
                param,
                derived: RefCell::new(HashMap::new()),
            }),
            Some(ParamValue::Derived(e)) => Err(ValueError::Derived {
                name: param.to_string(),
                from: e.params(),
            }),
            None => Err(ValueError::Unknown {
                name: param.to_string(),
                valid: primaries(vehicle),
            }),
        }
    }
}

/// The names of `vehicle`'s primary parameters, in declaration order.
pub fn primaries(vehicle: &Vehicle) -> Vec<String> {
    vehicle
        .params
        .iter()
        .filter(|p| !p.is_derived())
        .map(|p| p.name.clone())
        .collect()
}

impl Wrt for WrtParam<'_> {
    fn param(&self, name: &str) -> Poly {
        if name == self.param {
            return Poly::constant(1.0);
        }
        let Some(ParamValue::Derived(e)) = self.vehicle.param(name).map(|p| &p.value) else {
            return Poly::zero();
        };
        if let Some(d) = self.derived.borrow().get(name) {
            return d.clone();
        }
        // Derived parameters are acyclic (resolution checks it), so this recursion ends.
        let d = e.derivative(self);
        self.derived
            .borrow_mut()
            .insert(name.to_string(), d.clone());
        d
    }

    fn mode_length(&self, mode: &str) -> Poly {
        self.vehicle
            .mode(mode)
            .map_or_else(Poly::zero, |m| m.length.clone())
    }
}

impl SymbolicSystem {
    /// Every matrix and input position differentiated with respect to the primary parameter
    /// `param` of `vehicle`.
    pub fn derivative(&self, vehicle: &Vehicle, param: &str) -> Result<SymbolicSystem, ValueError> {
        let wrt = WrtParam::new(vehicle, param)?;
        Ok(self.map(|p| p.derivative(&wrt)))
    }
}

/// The derivative `d` of the symbolic matrices with respect to `param` as readable text: the
/// non-zero entries of each matrix (upper triangles of M, C, K when symmetric) and input
/// position.
pub fn derivative_text(vehicle: &Vehicle, param: &str, d: &SymbolicSystem) -> String {
    let mut t = String::new();
    let dofs: Vec<&str> = vehicle.dofs.iter().map(|x| x.name.as_str()).collect();
    let inputs: Vec<&str> = vehicle.columns.iter().map(|x| x.name.as_str()).collect();
    let outputs: Vec<&str> = vehicle.outputs.iter().map(|x| x.name.as_str()).collect();
    let _ = writeln!(
        t,
        "vehicle {}: derivatives with respect to {param}",
        vehicle.name
    );
    for (inp, p) in vehicle.columns.iter().zip(&d.input_positions) {
        if !p.is_zero() && inp.channel == crate::ir::Channel::Vertical {
            let _ = writeln!(t, "d(position of {})/d{param} = {p}", inp.name);
        }
    }
    for (name, mat) in d.named() {
        let symmetric = name.is_symmetric() && mat.is_symmetric();
        let (rows, cols) = name.labels(&dofs, &inputs, &outputs);
        let _ = writeln!(t, "\nd{name}/d{param}:");
        let mut any = false;
        for (i, row) in rows.iter().enumerate() {
            for (j, col) in cols.iter().enumerate() {
                let e = mat.get(i, j);
                if (symmetric && j < i) || e.is_zero() {
                    continue;
                }
                any = true;
                let _ = writeln!(t, "  d{name}[{row}, {col}] = {e}");
            }
        }
        if !any {
            let _ = writeln!(t, "  (all zero)");
        }
    }
    t
}
