//! Numeric parameter values of a vehicle: defaults, overrides, and derived values recomputed.

use std::collections::HashMap;
use std::fmt;

use crate::ir::{ParamValue, Vehicle, SPEED};
use crate::poly::{Env, Poly};

/// Values of every parameter (primary and derived) of one vehicle.
#[derive(Debug, Clone)]
pub struct Values<'v> {
    vehicle: &'v Vehicle,
    index: HashMap<&'v str, usize>,
    values: Vec<f64>,
}

/// A parameter could not be set.
#[derive(Debug, Clone, PartialEq)]
pub enum ValueError {
    /// No parameter of that name.
    Unknown {
        /// The name asked for.
        name: String,
        /// Names of the primary parameters.
        valid: Vec<String>,
    },
    /// The parameter is derived from others.
    Derived {
        /// Its name.
        name: String,
        /// The parameters it is computed from.
        from: Vec<String>,
    },
    /// The value (given or derived) is not a finite number.
    NotFinite {
        /// The parameter.
        name: String,
        /// Its value.
        value: f64,
    },
    /// A mass, length, stiffness, damping or frequency has the wrong sign.
    Constraint {
        /// What it is, e.g. "mass of `carbody`".
        what: String,
        /// Its value.
        value: f64,
        /// Its unit.
        unit: String,
        /// Zero allowed.
        allow_zero: bool,
        /// The parameters it is computed from.
        params: Vec<String>,
    },
    /// The model's expressions use the running speed ([`SPEED`]), and it was not given.
    SpeedRequired,
    /// The parameter places a point of a modal body, whose nodes were picked at its default.
    Pinned {
        /// Its name.
        name: String,
        /// The point, e.g. "`secondary`'s first end on `carbody`".
        point: String,
    },
}

impl fmt::Display for ValueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ValueError::Unknown { name, valid } => {
                let guess = crate::suggest::closest(name, valid.iter().map(String::as_str))
                    .map_or(String::new(), |g| format!("; did you mean `{g}`?"));
                write!(
                    f,
                    "unknown parameter `{name}`{guess}; valid parameters: {}",
                    valid.join(", ")
                )
            }
            ValueError::Derived { name, from } => write!(
                f,
                "parameter `{name}` is derived and cannot be set; set {} instead",
                from.iter()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            ValueError::Constraint {
                what,
                value,
                unit,
                allow_zero,
                params,
            } => {
                let need = if *allow_zero {
                    "must not be negative"
                } else {
                    "must be positive"
                };
                let value = format!("{value} {unit}");
                write!(
                    f,
                    "{what} is {}; it {need} (it depends on {})",
                    value.trim_end(),
                    params
                        .iter()
                        .map(|p| format!("`{p}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
            ValueError::Pinned { name, point } => write!(
                f,
                "parameter `{name}` places {point}, a modal body's point whose nodes were picked \
                 at its default; change it in the model file"
            ),
            ValueError::SpeedRequired => write!(
                f,
                "the model depends on the running speed: give it in m/s as the parameter `{SPEED}` \
                 (an override `{SPEED}`, e.g. `--set {SPEED}=50`)"
            ),
            ValueError::NotFinite { name, value } => {
                write!(
                    f,
                    "parameter `{name}` is {value}; parameters must be finite"
                )
            }
        }
    }
}

impl std::error::Error for ValueError {}

impl<'v> Values<'v> {
    /// The defaults of the file.
    pub fn defaults(vehicle: &'v Vehicle) -> Values<'v> {
        let index = vehicle
            .params
            .iter()
            .enumerate()
            .map(|(i, p)| (p.name.as_str(), i))
            .collect();
        let mut v = Values {
            vehicle,
            index,
            values: vec![0.0; vehicle.params.len()],
        };
        for (i, p) in vehicle.params.iter().enumerate() {
            if let ParamValue::Primary(x) = p.value {
                v.values[i] = x;
            }
        }
        v.recompute();
        v
    }

    /// Sets a primary parameter and recomputes the derived ones.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ValueError> {
        let Some(&i) = self.index.get(name) else {
            return Err(ValueError::Unknown {
                name: name.to_string(),
                valid: self
                    .vehicle
                    .params
                    .iter()
                    .filter(|p| !p.is_derived())
                    .map(|p| p.name.clone())
                    .collect(),
            });
        };
        if let ParamValue::Derived(expr) = &self.vehicle.params[i].value {
            return Err(ValueError::Derived {
                name: name.to_string(),
                from: expr.params(),
            });
        }
        if !value.is_finite() {
            return Err(ValueError::NotFinite {
                name: name.to_string(),
                value,
            });
        }
        if let Some(p) = self.vehicle.pinned(name) {
            if value != self.values[i] {
                return Err(ValueError::Pinned {
                    name: name.to_string(),
                    point: p.point.clone(),
                });
            }
        }
        self.values[i] = value;
        self.recompute();
        Ok(())
    }

    /// Checks every value (derived included) is finite, but those that wait for a speed not
    /// given yet ([`Self::waits_for_speed`]).
    pub fn check_finite(&self) -> Result<(), ValueError> {
        for (p, &v) in self.vehicle.params.iter().zip(&self.values) {
            if !v.is_finite() && !self.waits_for_speed(&Poly::param(&p.name)) {
                return Err(ValueError::NotFinite {
                    name: p.name.clone(),
                    value: v,
                });
            }
        }
        Ok(())
    }

    /// Checks every value is finite and every constraint of the vehicle holds: what the
    /// analyses need before they build matrices.
    pub fn check(&self) -> Result<(), ValueError> {
        if self.get(SPEED).is_some_and(f64::is_nan) {
            return Err(ValueError::SpeedRequired);
        }
        // A wrong sign is named before the non-finite values it causes (a negative mass
        // under a square root), then the rest.
        let failing = |finite: bool| {
            self.vehicle.constraints.iter().find_map(|c| {
                let x = c.poly.eval(self);
                (x.is_finite() == finite && !c.holds(x)).then_some((c, x))
            })
        };
        let found = match failing(true) {
            Some(f) => Some(f),
            None => {
                self.check_finite()?;
                failing(false)
            }
        };
        match found {
            Some((c, x)) => Err(ValueError::Constraint {
                what: c.what.clone(),
                value: x,
                unit: c.unit.clone(),
                allow_zero: c.allow_zero,
                params: self.primaries(&c.poly.params()),
            }),
            None => Ok(()),
        }
    }

    /// Whether `p` depends on the running speed and none is given (its value is then NaN).
    pub fn waits_for_speed(&self, p: &Poly) -> bool {
        self.get(SPEED).is_some_and(f64::is_nan)
            && self.primaries(&p.params()).iter().any(|n| n == SPEED)
    }

    /// The primary parameters that `names` are computed from (themselves when primary).
    pub fn primaries(&self, names: &[String]) -> Vec<String> {
        primaries_of(names, |n| self.vehicle.param(n).map(|p| &p.value))
    }

    fn recompute(&mut self) {
        for i in 0..self.values.len() {
            if let ParamValue::Derived(expr) = &self.vehicle.params[i].value {
                self.values[i] = expr.eval(self);
            }
        }
    }

    /// The value of a parameter.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.index.get(name).map(|&i| self.values[i])
    }

    /// All values, in [`Vehicle::params`] order.
    pub fn as_slice(&self) -> &[f64] {
        &self.values
    }

    /// The vehicle these values belong to.
    pub fn vehicle(&self) -> &'v Vehicle {
        self.vehicle
    }
}

impl Env for Values<'_> {
    fn param(&self, name: &str) -> f64 {
        self.get(name).unwrap_or(f64::NAN)
    }

    fn shape(&self, mode: &str, deriv: u8, xi: f64) -> f64 {
        let Some(m) = self.vehicle.mode(mode) else {
            return f64::NAN;
        };
        match m.shape.beam() {
            Some(beam) => beam.derivative(deriv, xi, m.length.eval(self)),
            None => f64::NAN,
        }
    }
}

/// The primary parameters that `names` are computed from (themselves when primary), each
/// parameter's value by `value` (names of no parameter are left out); sorted. Each name is
/// expanded once, so that a cycle of definitions (refused by resolution, which may still be
/// asking) ends.
pub(crate) fn primaries_of<'p>(
    names: &[String],
    value: impl Fn(&str) -> Option<&'p ParamValue>,
) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack: Vec<String> = names.to_vec();
    let mut seen = std::collections::HashSet::new();
    while let Some(n) = stack.pop() {
        if !seen.insert(n.clone()) {
            continue;
        }
        match value(&n) {
            Some(ParamValue::Derived(e)) => stack.extend(e.params()),
            Some(ParamValue::Primary(_)) => out.push(n),
            None => {}
        }
    }
    out.sort();
    out
}
