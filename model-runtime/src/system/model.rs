//! The one interface of a vehicle model, [`Model`]: compiled by `vehicle!` or loaded from a
//! file ([`crate::Interpreted`]), reached alike as `&dyn Model`.

use model_frontend::Layout;

use super::linear::LinearSystem;
use crate::ground::error::{check_speed, AnalysisError};
use model_frontend::ValueError as ParamError;

/// One parameter as declared in the model file.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamSpec {
    /// Name, as in the file.
    pub name: String,
    /// Unit (empty for dimensionless).
    pub unit: String,
    /// One-line doc.
    pub doc: String,
    /// Default value (for a derived parameter: its value at the defaults).
    pub default: f64,
    /// For a derived parameter, its definition.
    pub definition: Option<String>,
    /// The default as written in the file when its unit is not SI (`(36.0, "t")`).
    pub written: Option<(f64, String)>,
}

impl ParamSpec {
    /// True when computed from other parameters.
    pub fn is_derived(&self) -> bool {
        self.definition.is_some()
    }
}

/// Description of a vehicle: names, parameters, symbolic form and source.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    /// Name from the file's `vehicle` line.
    pub name: String,
    /// Description from the `vehicle` line.
    pub doc: String,
    /// Coordinate names, in matrix order.
    pub dofs: Vec<String>,
    /// Labels of the input columns, in column order of Ku and Cu: an input's name for its
    /// vertical level, `w1/cross-level` and `w1/alignment` for its other channels.
    pub inputs: Vec<String>,
    /// The track channel of each input column.
    pub channels: Vec<model_frontend::Channel>,
    /// Output names, in row order of O.
    pub outputs: Vec<String>,
    /// The direction each output observes.
    pub directions: Vec<model_frontend::ast::Direction>,
    /// The wheelset bodies, by name: a model without any has no running stability question.
    pub wheelsets: Vec<String>,
    /// Parameters, ordered so that each follows its dependencies.
    pub params: Vec<ParamSpec>,
    /// The symbolic matrices as text.
    pub symbolic: String,
    /// The model file's text.
    pub source: String,
}

impl ModelInfo {
    /// The default of the parameter `name`, primary or derived; `None` for no such parameter.
    pub fn default_of(&self, name: &str) -> Option<f64> {
        self.params
            .iter()
            .find(|p| p.name == name)
            .map(|p| p.default)
    }

    /// Whether the model's expressions use the running speed: it is then the primary
    /// parameter [`model_frontend::ir::SPEED`] (m/s, default NaN), which every build must be
    /// given (else [`ParamError::SpeedRequired`]).
    pub fn depends_on_speed(&self) -> bool {
        self.params
            .iter()
            .any(|p| p.name == model_frontend::ir::SPEED && !p.is_derived())
    }

    /// `overrides` for a build at the running speed `v` (m/s): with the parameter `speed` set
    /// to `v` for a model that depends on it (unchanged for one that does not). Overrides that
    /// already set `speed` to another value are [`AnalysisError::SpeedMismatch`]: the matrices
    /// and the track would be at different speeds.
    pub fn with_speed<'a>(
        &self,
        overrides: &[(&'a str, f64)],
        v: f64,
    ) -> Result<Vec<(&'a str, f64)>, AnalysisError> {
        let mut set = overrides.to_vec();
        if !self.depends_on_speed() {
            return Ok(set);
        }
        let v = check_speed(v)?;
        let speed = model_frontend::ir::SPEED;
        match set.iter().rev().find(|(n, _)| *n == speed) {
            Some(&(_, built)) if (built - v).abs() > 1e-12 * v.abs() => {
                Err(AnalysisError::SpeedMismatch { built, asked: v })
            }
            Some(_) => Ok(set),
            None => {
                set.push((speed, v));
                Ok(set)
            }
        }
    }

    /// Names of the parameters that can be set.
    pub fn primary_names(&self) -> Vec<&str> {
        self.params
            .iter()
            .filter(|p| !p.is_derived())
            .map(|p| p.name.as_str())
            .collect()
    }

    /// The primary parameters a result is differentiated by: all but the running speed, which
    /// moves the track's spectrum and delays as well as the matrices.
    pub fn design_names(&self) -> Vec<&str> {
        self.primary_names()
            .into_iter()
            .filter(|p| *p != model_frontend::ir::SPEED)
            .collect()
    }

    /// Output `o`'s label in a CSV header: its name, with its direction after a colon when
    /// it is not vertical (`centre_lat:lateral`), so a vertical model's headers stay as they
    /// were.
    pub fn output_label(&self, o: usize) -> String {
        match self.directions[o] {
            model_frontend::ast::Direction::Vertical => self.outputs[o].clone(),
            d => format!("{}:{}", self.outputs[o], d.keyword()),
        }
    }

    /// Index of an output by name, or an error listing the valid ones.
    pub fn output_index(&self, name: &str) -> Result<usize, crate::ground::error::AnalysisError> {
        self.outputs.iter().position(|o| o == name).ok_or_else(|| {
            crate::ground::error::AnalysisError::UnknownOutput {
                name: name.to_string(),
                valid: self.outputs.clone(),
            }
        })
    }
}

/// A parameter set: get and set by name; derived values follow the primary ones.
pub trait ParamSet: Clone + Default + Send + Sync + 'static {
    /// Value of a parameter, primary or derived.
    fn get(&self, name: &str) -> Result<f64, ParamError>;
    /// Sets a primary parameter; derived ones and non-finite values are refused.
    fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError>;
    /// Checks the whole set: every value (derived included) finite, every mass, length,
    /// stiffness, damping and frequency of the file of the right sign.
    fn check(&self) -> Result<(), ParamError> {
        Ok(())
    }

    /// The defaults with `overrides` applied in order, checked.
    fn from_overrides(overrides: &[(&str, f64)]) -> Result<Self, ParamError> {
        let mut p = Self::default();
        for (name, value) in overrides {
            p.set(name, *value)?;
        }
        p.check()?;
        Ok(p)
    }
}

/// A sign condition as the generated code states it: the quantity's value, what it is, its
/// unit, whether zero is allowed, and the primary parameters it depends on.
pub type Constraint = (
    f64,
    &'static str,
    &'static str,
    bool,
    &'static [&'static str],
);

/// Checks a generated parameter set, in the order of [`model_frontend::Values::check`]: wrong
/// signs of finite values, then non-finite parameters (`values`, by name), then quantities
/// made non-finite.
pub fn check_constraints(
    values: &[(&str, f64)],
    constraints: &[Constraint],
) -> Result<(), ParamError> {
    let speed = model_frontend::ir::SPEED;
    if values.iter().any(|(n, x)| *n == speed && x.is_nan()) {
        return Err(ParamError::SpeedRequired);
    }
    let failing = |finite: bool| {
        constraints.iter().find(|(x, _, _, allow_zero, _)| {
            let holds = x.is_finite() && if *allow_zero { *x >= 0.0 } else { *x > 0.0 };
            x.is_finite() == finite && !holds
        })
    };
    let found = match failing(true) {
        Some(c) => Some(c),
        None => {
            if let Some((name, value)) = values.iter().find(|(_, x)| !x.is_finite()) {
                return Err(ParamError::NotFinite {
                    name: name.to_string(),
                    value: *value,
                });
            }
            failing(false)
        }
    };
    match found {
        Some(&(value, what, unit, allow_zero, params)) => Err(ParamError::Constraint {
            what: what.to_string(),
            value,
            unit: unit.to_string(),
            allow_zero,
            params: params.iter().map(|p| p.to_string()).collect(),
        }),
        None => Ok(()),
    }
}

/// A vehicle model. Compiled models (the unit types `vehicle!` generates) build their
/// generated fixed-size matrices with the solver planned for their sparsity; files
/// ([`crate::Interpreted`]) evaluate their symbolic matrices with dynamic sizes. Both give the
/// same numbers, and every analysis takes `&dyn Model`.
pub trait Model: Send + Sync {
    /// Names, parameters and symbolic form.
    fn info(&self) -> &ModelInfo;

    /// The matrices at the defaults with `overrides` applied in order, after checking every
    /// parameter ([`ParamSet::check`]).
    fn build(&self, overrides: &[(&str, f64)]) -> Result<Box<dyn LinearSystem>, ParamError>;

    /// The geometry at the same parameters: bodies, the meaning of their coordinates along
    /// them, element stiffnesses.
    fn layout(&self, overrides: &[(&str, f64)]) -> Result<Layout, ParamError>;

    /// The derivatives of the matrices and input positions (the fields of the result) with
    /// respect to the primary parameter `param`, at the defaults with `overrides` applied;
    /// symbolic, chained through the derived parameters, evaluated (no differences). An
    /// unknown or derived `param` is refused.
    fn derivative(
        &self,
        overrides: &[(&str, f64)],
        param: &str,
    ) -> Result<super::matrices::DynSystem, ParamError>;

    /// The same derivatives in symbolic form, as text (`railvib matrices --symbolic --wrt`).
    fn symbolic_derivative(&self, param: &str) -> Result<String, ParamError>;

    /// Builds and checks the matrices at `overrides`, then simulates `length` metres at `v`
    /// (m/s) on a realisation of `track` ([`crate::timedomain`]): compiled models on their
    /// generated fixed-size matrices, files on the same integrator with dynamic sizes. A
    /// vehicle whose inputs see several channels runs one simulation per channel, each on
    /// its own realisation (seeds `seed`, `seed + 1`, ..: the channels are uncorrelated),
    /// and sums their responses (the system is linear).
    fn simulate(
        &self,
        overrides: &[(&str, f64)],
        track: &dyn crate::spectra::track::Track,
        v: f64,
        length: f64,
        opts: &super::timedomain::SimulationOptions,
    ) -> Result<super::timedomain::Simulation, crate::ground::error::AnalysisError> {
        let sys = self.build(overrides)?;
        let info = self.info();
        let dense = sys.to_dyn();
        super::check::check(&dense, &info.dofs, &info.inputs, &info.outputs)?;
        let spectrum = |c| super::channels::spectrum(track, c, &info.inputs, &info.channels);
        let Some(split) = super::channels::split(&info.channels) else {
            return sys.simulate(
                spectrum(model_frontend::Channel::Vertical)?,
                v,
                length,
                opts,
            );
        };
        let mut total: Option<super::timedomain::Simulation> = None;
        for (k, &c) in split.iter().enumerate() {
            let part = super::channels::masked(&dense, &info.channels, c);
            let mut o = opts.clone();
            o.profile.seed = opts.profile.seed.wrapping_add(k as u64);
            let mut sim = super::timedomain::simulate(&part, spectrum(c)?, v, length, &o)?;
            match &mut total {
                None => total = Some(sim),
                Some(t) => {
                    for (j, &cj) in info.channels.iter().enumerate() {
                        if cj == c {
                            t.inputs[j] = std::mem::take(&mut sim.inputs[j]);
                        }
                    }
                    super::channels::add_series(&mut t.acceleration, sim.acceleration);
                }
            }
        }
        Ok(total.expect("a vehicle has a vertical column"))
    }

    /// Builds and checks the matrices at `overrides`, then simulates at `v` (m/s) on a
    /// measured profile ([`crate::timedomain::simulate_measured`]): every input column sees
    /// its channel of the profile with its delay, in one run (a channel the profile lacks is
    /// an error naming the columns).
    fn simulate_measured(
        &self,
        overrides: &[(&str, f64)],
        profile: &super::timedomain::MeasuredProfile,
        v: f64,
        length: Option<f64>,
        dt: f64,
    ) -> Result<super::timedomain::Simulation, crate::ground::error::AnalysisError> {
        let sys = self.build(overrides)?;
        let info = self.info();
        super::check::check(&sys.to_dyn(), &info.dofs, &info.inputs, &info.outputs)?;
        sys.simulate_measured(&super::linear::MeasuredRun {
            profile,
            channels: &info.channels,
            labels: &info.inputs,
            v,
            length,
            dt,
        })
    }
}
