//! `railvib._native`: the runtime's analyses for Python. Each function checks its arguments
//! with the library's requests (`railvib::request`, which the command line uses too: the same
//! messages, values named as Python's arguments), calls the same runtime functions as the
//! matching command (same results, bit for bit), releases the GIL while it computes, and
//! returns plain Python values; the `railvib` package around it turns them into numpy arrays.
//!
//! One job a module: `errors` the exceptions and the checks of choices, `args` the shared
//! arguments (overrides, speeds, the track), `model` the model and what it is, `ride` RMS,
//! PSD, sweeps, frequency responses and the time-domain run, `comfort` ride comfort,
//! `stability` running stability and the optimisation, `plot` the figures; here the module's
//! functions: loading, the models, the explanations of the DSL's codes and the command line.

mod args;
mod comfort;
mod errors;
mod model;
mod plot;
mod profile;
mod ride;
mod stability;

use pyo3::prelude::*;
use railvib::request;

use errors::{py_err, AnalysisError, ModelError};
use model::NativeModel;

/// A compiled model by name (`rigid`, `flexible`, every registered one) or a vehicle file.
#[pyfunction]
fn load(name_or_path: &str) -> PyResult<NativeModel> {
    request::model(name_or_path)
        .map(|inner| NativeModel { inner })
        .map_err(py_err)
}

/// The package's version (the crate's, as `railvib --version` prints it).
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// The names of the compiled models.
#[pyfunction]
fn models() -> Vec<&'static str> {
    railvib::models::names()
}

/// The text `railvib explain CODE` prints (every code with its title without one); a code
/// that is none raises `ValueError` with the command's message.
#[pyfunction]
#[pyo3(signature = (code=None))]
fn explain(code: Option<&str>) -> PyResult<String> {
    request::explain(code).map_err(py_err)
}

/// Runs the `railvib` command line with `argv` (the program's name first), as the binary
/// does, and returns its exit status.
#[pyfunction]
fn cli(py: Python<'_>, argv: Vec<String>) -> i32 {
    py.detach(|| railvib::cli::main(argv))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativeModel>()?;
    m.add_class::<args::NativeTrack>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add_function(wrap_pyfunction!(explain, m)?)?;
    m.add_function(wrap_pyfunction!(cli, m)?)?;
    m.add_function(wrap_pyfunction!(args::track, m)?)?;
    m.add_function(wrap_pyfunction!(profile::profile_spectrum, m)?)?;
    m.add("ModelError", m.py().get_type::<ModelError>())?;
    m.add("AnalysisError", m.py().get_type::<AnalysisError>())?;
    Ok(())
}
