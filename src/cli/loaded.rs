//! The model of a command, loaded and checked once, and writing a command's text.

use model_runtime::{Model, Prepared};

use super::args::ModelArgs;
use super::error::CliError;
use super::spec::{self, ModelRef};
use crate::output::emit;

/// The model and its overrides, parsed.
pub(crate) struct Loaded {
    model: ModelRef,
    set: Vec<(String, f64)>,
}

impl Loaded {
    pub(crate) fn new(args: &ModelArgs) -> Result<Self, CliError> {
        let model = args.load()?;
        let set = args
            .set
            .iter()
            .map(|s| spec::assignment(s, model.get()))
            .collect::<Result<_, _>>()?;
        let loaded = Loaded { model, set };
        // Reject unknown or derived names before any work.
        loaded.model.get().build(&loaded.overrides())?;
        Ok(loaded)
    }

    pub(crate) fn overrides(&self) -> Vec<(&str, f64)> {
        self.set.iter().map(|(n, v)| (n.as_str(), *v)).collect()
    }

    pub(crate) fn get(&self) -> &dyn Model {
        self.model.get()
    }

    pub(crate) fn prepared(&self) -> Result<Prepared<'_>, CliError> {
        Ok(Prepared::new(self.get(), &self.overrides())?)
    }
}

/// Writes `content` to standard output.
pub(crate) fn print(content: &str) -> Result<(), CliError> {
    Ok(emit(None, content)?)
}
