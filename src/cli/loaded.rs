//! The model of a command, loaded and checked once, and writing a command's text.

use model_runtime::{LinearSystem, Model, Prepared};

use super::args::ModelArgs;
use super::error::CliError;
use super::spec::{self, ModelRef};
use railvib::output::emit;

/// The model and its overrides, parsed; the model is built by what a command does with it,
/// once.
pub(crate) struct Loaded {
    model: ModelRef,
    set: Vec<(String, f64)>,
}

impl Loaded {
    /// `--model` loaded (its warnings reported) and `--set` parsed; nothing built yet: the
    /// first build ([`Loaded::system`], [`Loaded::prepared`]) rejects unknown or derived
    /// names.
    pub(crate) fn new(args: &ModelArgs) -> Result<Self, CliError> {
        let model = args.load()?;
        let set = args
            .set
            .iter()
            .map(|s| spec::assignment(s, model.get()))
            .collect::<Result<_, _>>()?;
        Ok(Loaded { model, set })
    }

    /// [`Loaded::new`] with the overrides checked by a build, for a command that checks
    /// more of its arguments before its work builds the model (at each point of a sweep or
    /// an optimisation, or not at all: symbolic matrices).
    pub(crate) fn checked(args: &ModelArgs) -> Result<Self, CliError> {
        let loaded = Loaded::new(args)?;
        loaded.system()?;
        Ok(loaded)
    }

    pub(crate) fn overrides(&self) -> Vec<(&str, f64)> {
        self.set.iter().map(|(n, v)| (n.as_str(), *v)).collect()
    }

    pub(crate) fn get(&self) -> &dyn Model {
        self.model.get()
    }

    /// The system matrices at the overrides.
    pub(crate) fn system(&self) -> Result<Box<dyn LinearSystem>, CliError> {
        Ok(self.get().build(&self.overrides())?)
    }

    /// The model built at the overrides, checked and decomposed.
    pub(crate) fn prepared(&self) -> Result<Prepared<'_>, CliError> {
        Ok(Prepared::new(self.get(), &self.overrides())?)
    }
}

/// Writes `content` to standard output.
pub(crate) fn print(content: &str) -> Result<(), CliError> {
    Ok(emit(None, content)?)
}
