//! The model of a command, loaded and checked once, and writing a command's text.

use model_frontend::ir::SPEED;
use model_runtime::{LinearSystem, Model, Prepared};

use super::args::ModelArgs;
use super::error::CliError;
use super::spec::{self, ModelRef};
use crate::output::emit;

/// The model and its overrides, parsed; the model is built by what a command does with it,
/// once.
pub(crate) struct Loaded {
    model: ModelRef,
    set: Vec<(String, f64)>,
}

/// The speed (m/s) at which `checked` builds a model whose matrices depend on the speed: the
/// check is of the overrides' names and values; each analysis builds at its own speed.
const NOMINAL_SPEED: f64 = 30.0;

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
        let mut set = loaded.overrides();
        if loaded.get().info().depends_on_speed() && !loaded.sets_speed() {
            set.push((SPEED, NOMINAL_SPEED));
        }
        loaded.get().build(&set)?;
        Ok(loaded)
    }

    /// The same at the running speed `kmh` (km/h), when given, for a model whose matrices
    /// depend on the speed: its parameter `speed` (m/s), which `--set speed=..` may give
    /// instead; both, disagreeing, are a usage error.
    pub(crate) fn at_speed(mut self, kmh: Option<f64>) -> Result<Self, CliError> {
        let Some(v) = kmh else {
            return Ok(self);
        };
        let set = self
            .get()
            .info()
            .with_speed(&self.overrides(), model_runtime::kmh(v))
            .map_err(|e| match e {
                model_runtime::AnalysisError::SpeedMismatch { built, .. } => CliError::usage(
                    format!("--set speed={built} (m/s) and --speed {v} (km/h) disagree: give one"),
                ),
                e => e.into(),
            })?;
        self.set = set.into_iter().map(|(n, x)| (n.to_string(), x)).collect();
        Ok(self)
    }

    fn sets_speed(&self) -> bool {
        self.set.iter().any(|(n, _)| n == SPEED)
    }

    /// A build's error, a missing speed said in the CLI's terms.
    fn speed_said(&self, e: model_runtime::ParamError) -> CliError {
        match e {
            model_runtime::ParamError::SpeedRequired => CliError::usage(format!(
                "the model `{}` depends on the running speed: give --speed KMH",
                self.get().info().name
            )),
            e => e.into(),
        }
    }

    pub(crate) fn overrides(&self) -> Vec<(&str, f64)> {
        self.set.iter().map(|(n, v)| (n.as_str(), *v)).collect()
    }

    pub(crate) fn get(&self) -> &dyn Model {
        self.model.get()
    }

    /// The system matrices at the overrides.
    pub(crate) fn system(&self) -> Result<Box<dyn LinearSystem>, CliError> {
        self.get()
            .build(&self.overrides())
            .map_err(|e| self.speed_said(e))
    }

    /// The model built at the overrides, checked and decomposed.
    pub(crate) fn prepared(&self) -> Result<Prepared<'_>, CliError> {
        Prepared::new(self.get(), &self.overrides()).map_err(|e| match e {
            model_runtime::AnalysisError::Param(p) => self.speed_said(p),
            e => e.into(),
        })
    }
}

/// Writes `content` to standard output.
pub(crate) fn print(content: &str) -> Result<(), CliError> {
    Ok(emit(None, content)?)
}

/// Writes a command's result to `--out` (atomically) or standard output; written to a file,
/// says so on standard error: `wrote N rows to FILE` for a table, `wrote FILE` otherwise.
pub(crate) fn write_out(path: Option<&std::path::Path>, content: &str) -> Result<(), CliError> {
    emit(path, content)?;
    if let Some(p) = path {
        // The rows under the header, comments not counted.
        let rows = content
            .lines()
            .filter(|l| !l.starts_with('#'))
            .count()
            .saturating_sub(1);
        match content.trim_start().starts_with('{') {
            true => eprintln!("wrote {}", p.display()),
            false => eprintln!("wrote {rows} rows to {}", p.display()),
        }
    }
    Ok(())
}
