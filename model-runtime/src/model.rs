//! The interface of a vehicle model: parameters, names, and matrix assembly.

use std::marker::PhantomData;

use crate::system::DynSystem;
use crate::ParamError;

/// One parameter as declared in the model file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// Name, as in the file.
    pub name: &'static str,
    /// Unit (empty for dimensionless).
    pub unit: &'static str,
    /// One-line doc.
    pub doc: &'static str,
    /// Default value (for a derived parameter: its value at the defaults).
    pub default: f64,
    /// For a derived parameter, its definition.
    pub definition: Option<&'static str>,
}

impl ParamSpec {
    /// True when computed from other parameters.
    pub fn is_derived(&self) -> bool {
        self.definition.is_some()
    }
}

/// Static description of a compiled vehicle.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// Name from the file's `vehicle` line.
    pub name: &'static str,
    /// Description from the `vehicle` line.
    pub doc: &'static str,
    /// Coordinate names, in matrix order.
    pub dofs: &'static [&'static str],
    /// Input names, in column order of Ku and Cu.
    pub inputs: &'static [&'static str],
    /// Output names, in row order of O.
    pub outputs: &'static [&'static str],
    /// Parameters, ordered so that each follows its dependencies.
    pub params: &'static [ParamSpec],
    /// The symbolic matrices as text.
    pub symbolic: &'static str,
    /// The model file's text.
    pub source: &'static str,
}

impl ModelInfo {
    /// Names of the parameters that can be set.
    pub fn primary_names(&self) -> Vec<&'static str> {
        self.params
            .iter()
            .filter(|p| !p.is_derived())
            .map(|p| p.name)
            .collect()
    }
}

/// A parameter set: get and set by name; derived values follow the primary ones.
pub trait ParamSet: Clone + Default + Send + Sync + 'static {
    /// Value of a parameter, primary or derived.
    fn get(&self, name: &str) -> Result<f64, ParamError>;
    /// Sets a primary parameter; derived ones and non-finite values are refused.
    fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError>;
}

/// A vehicle compiled by `vehicle!`: fixed-size matrices assembled in straight-line code.
pub trait Model: Copy + Default + Send + Sync + 'static {
    /// Its primary parameters.
    type Params: ParamSet;
    /// Its fixed-size matrices (a [`crate::FixedSystem`]).
    type System: Clone + Into<DynSystem> + Send + Sync;
    /// Names, parameters and symbolic form.
    fn info() -> &'static ModelInfo;
    /// Assembles the matrices at `params`.
    fn assemble(params: &Self::Params) -> Self::System;
}

/// A model reached by name at run time (compiled or, later, interpreted).
pub trait DynModel: Send + Sync {
    /// Names, parameters and symbolic form.
    fn info(&self) -> &'static ModelInfo;
    /// Assembles the matrices at the defaults with `overrides` applied in order.
    fn assemble_with(&self, overrides: &[(&str, f64)]) -> Result<DynSystem, ParamError>;
}

/// Adapts a compiled [`Model`] to [`DynModel`].
pub struct Compiled<M>(PhantomData<M>);

impl<M> Compiled<M> {
    /// The adapter.
    pub const fn new() -> Self {
        Compiled(PhantomData)
    }
}

impl<M> Default for Compiled<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model> DynModel for Compiled<M> {
    fn info(&self) -> &'static ModelInfo {
        M::info()
    }

    fn assemble_with(&self, overrides: &[(&str, f64)]) -> Result<DynSystem, ParamError> {
        let mut p = M::Params::default();
        for (name, value) in overrides {
            p.set(name, *value)?;
        }
        Ok(M::assemble(&p).into())
    }
}
