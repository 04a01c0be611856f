//! The model of a request: a compiled vehicle of the registry by name, or a vehicle file.

use std::path::Path;

use model_runtime::{Interpreted, Model};

use super::Error;

/// A model given by compiled name or by file path.
pub enum ModelRef {
    /// A compiled model from the registry.
    Compiled(&'static dyn Model),
    /// A DSL file loaded at run time.
    Loaded(Box<Interpreted>),
}

impl ModelRef {
    /// The model behind one vtable.
    pub fn get(&self) -> &dyn Model {
        match self {
            ModelRef::Compiled(m) => *m,
            ModelRef::Loaded(m) => m.as_ref(),
        }
    }
}

/// A compiled name (`rigid`, `flexible`) or a path to a `.rv` file (anything at that path, or
/// a name with a directory or an extension: a missing file is then said so).
pub fn model(spec: &str) -> Result<ModelRef, Error> {
    if let Some(m) = crate::models::find(spec) {
        return Ok(ModelRef::Compiled(m));
    }
    let path = Path::new(spec);
    if path.symlink_metadata().is_ok() || path.extension().is_some() || spec.contains('/') {
        return match Interpreted::from_file(path) {
            Ok(m) => Ok(ModelRef::Loaded(Box::new(m))),
            Err(e) => Err(e.into()),
        };
    }
    let names = crate::models::names();
    let hint = super::did_you_mean(spec, &names)
        .map_or(String::new(), |n| format!(" (did you mean `{n}`?)"));
    Err(Error::usage(format!(
        "unknown model `{spec}`{hint}: give a compiled model ({}) or the path of a vehicle file",
        names.join(", ")
    )))
}
