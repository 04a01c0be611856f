//! The errors raised to Python: `ModelError` (a vehicle file that does not load, with its
//! diagnostics), `AnalysisError` (a model that cannot be analysed) and `ValueError` (a wrong
//! argument, named as Python's), and the checks of the arguments that name a choice.

use std::fmt::Display;

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use railvib::model_runtime::comfort::Percentile;
use railvib::request::{Choice, Error};

create_exception!(
    railvib,
    ModelError,
    PyValueError,
    "A vehicle file that does not load; the message is its rendered diagnostics, and \
     `diagnostics` the same as `railvib check --format json` gives (a list of dicts with \
     `code`, `message`, `primary`, ..)."
);
create_exception!(
    railvib,
    AnalysisError,
    PyValueError,
    "A model that cannot be analysed, or an analysis that failed (exit status 1 on the CLI)."
);

/// The runtime's advice in the command line's terms, and the same in Python's.
const PYTHON_TERMS: [(&str, &str); 6] = [
    (
        "`--track ore-b176-high` or `ore-b176-low`",
        "`track=\"ore-b176-high\"` or `\"ore-b176-low\"`",
    ),
    ("pass --allow-unconverged", "pass allow_unconverged=True"),
    ("`--percentile bandwidth`", "`percentile=\"bandwidth\"`"),
    (
        "`--method quadrature`, or `auto`",
        "`method=\"quadrature\"`, or `\"auto\"`",
    ),
    ("(--speed A:B:STEP)", "(speeds_kmh)"),
    ("`--set speed=50`", "`set={\"speed\": 50}`"),
];

/// `message` with the runtime's advice in Python's terms: no flags.
fn python_terms(message: String) -> String {
    PYTHON_TERMS
        .iter()
        .fold(message, |m, (cli, python)| m.replace(cli, python))
}

/// The library's error as the matching Python exception: a file's diagnostics or an
/// unreadable file `ModelError`, a wrong request `ValueError`, a failed analysis
/// `AnalysisError`; the runtime's advice in Python's terms.
pub fn py_err(e: Error) -> PyErr {
    match e {
        Error::Load(_) | Error::Invalid(_) => model_err(&e),
        _ if e.is_usage() => PyValueError::new_err(python_terms(e.to_string())),
        _ => AnalysisError::new_err(python_terms(e.to_string())),
    }
}

/// A `ModelError` whose `diagnostics` are those of `check --format json` (none for a file
/// that could not be read).
fn model_err(e: &Error) -> PyErr {
    let err = ModelError::new_err(e.to_string());
    let listed = e
        .diagnostics()
        .map_or(serde_json::json!([]), railvib::json::diagnostics);
    Python::attach(|py| {
        let diagnostics = py
            .import("json")
            .and_then(|json| json.call_method1("loads", (listed.to_string(),)));
        match diagnostics.and_then(|d| err.value(py).setattr("diagnostics", d)) {
            Ok(()) => err,
            Err(failed) => failed,
        }
    })
}

/// Any of the library's or the runtime's errors as the matching Python exception.
pub fn analysis_err(e: impl Into<Error>) -> PyErr {
    py_err(e.into())
}

/// A wrong argument: `ValueError` with `message`.
pub fn usage(message: impl Display) -> PyErr {
    PyValueError::new_err(message.to_string())
}

/// A method or weighting by name, or a message listing the allowed ones.
pub fn choice<T: Choice>(what: &str, text: &str) -> PyResult<T> {
    T::from_name(text).ok_or_else(|| {
        let allowed: Vec<&str> = T::ALL.iter().map(|c| c.name()).collect();
        usage(format!(
            "invalid value '{text}' for '{what}': possible values: {}",
            allowed.join(", ")
        ))
    })
}

/// `"exact"` or `"bandwidth"`.
pub fn percentile_choice(text: &str) -> PyResult<Percentile> {
    match text {
        "exact" => Ok(Percentile::Exact),
        "bandwidth" => Ok(Percentile::Bandwidth),
        other => Err(usage(format!(
            "percentile must be \"exact\" or \"bandwidth\", not {other:?}"
        ))),
    }
}
