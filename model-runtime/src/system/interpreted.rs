//! The interpreted model: a DSL file loaded at run time, matrices evaluated from the symbolic
//! form (dynamic sizes), with the same results as the compiled model; the output solve is
//! the sparse one the macro would generate, planned once when the file is loaded.

use std::path::Path;
use std::sync::{Arc, OnceLock};

use model_frontend::derivative::WrtParam;
use model_frontend::tape::Tape;
use model_frontend::{CheckedModel, Diagnostics, Layout, SymbolicSystem, Values};

use super::linear::LinearSystem;
use super::matrices::DynSystem;
use crate::system::model::{Model, ModelInfo, ParamSpec};
use crate::system::sparse::{Pattern, Plan, Program, SparseSystem};
use model_frontend::ValueError as ParamError;

/// A vehicle file loaded at run time.
#[derive(Debug, Clone)]
pub struct Interpreted {
    model: CheckedModel,
    info: ModelInfo,
    /// The sparse output solve, planned once on the file's symbolic sparsity.
    program: Arc<Program>,
    /// The symbolic derivatives with respect to each primary parameter, each found on its
    /// first use (`None`: the parameter has none).
    derivatives: Arc<Vec<(String, OnceLock<Option<SymbolicSystem>>)>>,
    /// The matrices' non-zero entries as a tape (parameters by index), made on first use:
    /// evaluated as `Poly::eval` would, bit for bit, without looking names up.
    tape: Arc<OnceLock<Tape>>,
}

/// Why a file could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read: missing, not a regular file, or an I/O error.
    #[error("cannot read model file `{path}`: {source}")]
    Io {
        /// The file, as given.
        path: String,
        /// The cause.
        source: model_frontend::ReadError,
    },
    /// The file has errors (each with file, line and column).
    #[error("{0}")]
    Invalid(#[from] Diagnostics),
}

impl Interpreted {
    /// Checks `text` (named `file_name` in messages; the files it extends are read relative
    /// to `file_name`) and prepares it for evaluation.
    pub fn from_source(file_name: &str, text: &str) -> Result<Self, Diagnostics> {
        let model = model_frontend::check(file_name, text)?;
        let v = &model.vehicle;
        let defaults = model.defaults();
        let params = v
            .params
            .iter()
            .map(|p| ParamSpec {
                name: p.name.clone(),
                unit: p.unit.clone(),
                doc: p.doc.clone(),
                default: defaults.get(&p.name).unwrap_or(f64::NAN),
                definition: match &p.value {
                    model_frontend::ir::ParamValue::Derived(e) => Some(e.to_string()),
                    model_frontend::ir::ParamValue::Primary(_) => None,
                },
                written: p.written.clone(),
            })
            .collect();
        let info = ModelInfo {
            name: v.name.clone(),
            doc: v.doc.clone(),
            dofs: v.dofs.iter().map(|d| d.name.clone()).collect(),
            inputs: v.columns.iter().map(|c| c.name.clone()).collect(),
            channels: v.columns.iter().map(|c| c.channel).collect(),
            outputs: v.outputs.iter().map(|d| d.name.clone()).collect(),
            directions: v.outputs.iter().map(|o| o.direction).collect(),
            wheelsets: v
                .wheelsets
                .iter()
                .map(|w| v.bodies[w.body].name.clone())
                .collect(),
            params,
            symbolic: model.symbolic_text(),
            source: text.to_string(),
        };
        let program = Arc::new(Plan::new(&Pattern::symbolic(&model.symbolic)).program());
        let derivatives = Arc::new(
            model_frontend::derivative::primaries(&model.vehicle)
                .into_iter()
                .map(|p| (p, OnceLock::new()))
                .collect(),
        );
        Ok(Interpreted {
            model,
            info,
            program,
            derivatives,
            tape: Arc::default(),
        })
    }

    /// Reads and checks a file; a file that is not UTF-8 or is over the size limit is invalid
    /// (a diagnostic), one that cannot be read (missing, a directory, a FIFO, a device) is an
    /// I/O error.
    pub fn from_file(path: &Path) -> Result<Self, LoadError> {
        let shown = path.display().to_string();
        let bytes =
            model_frontend::read_file(path).map_err(|source| match source.diagnostics(&shown) {
                Some(d) => LoadError::Invalid(d),
                None => LoadError::Io {
                    path: shown.clone(),
                    source,
                },
            })?;
        let text = model_frontend::decode(&shown, &bytes)?;
        Ok(Self::from_source(&shown, text)?)
    }

    /// The checked model (the front end's IR) and its symbolic matrices.
    pub fn checked(&self) -> &CheckedModel {
        &self.model
    }

    /// The planned sparse output solve (the front end's tables).
    pub fn program(&self) -> &Program {
        &self.program
    }

    /// The matrices at the defaults with `overrides` applied, with dynamic sizes.
    pub fn system(&self, overrides: &[(&str, f64)]) -> Result<DynSystem, ParamError> {
        let values = self.values(overrides)?;
        values.check()?;
        let (v, s) = (&self.model.vehicle, &self.model.symbolic);
        let tape = self.tape.get_or_init(|| Tape::of(v, s));
        let orders: Vec<u32> = v
            .modes
            .iter()
            .map(|m| m.shape.beam().map_or(0, |b| b.order))
            .collect();
        let sizes = (s.m.rows, s.ku.cols, s.out.rows);
        Ok(super::tape::evaluate(
            tape,
            values.as_slice(),
            &orders,
            sizes,
        ))
    }

    /// The symbolic derivatives with respect to the primary parameter `param`.
    fn derivative_of(&self, param: &str) -> Result<&SymbolicSystem, ParamError> {
        let found = self
            .derivatives
            .iter()
            .find(|(p, _)| p == param)
            .and_then(|(p, d)| {
                d.get_or_init(|| self.model.symbolic.derivative(&self.model.vehicle, p).ok())
                    .as_ref()
            });
        match found {
            Some(d) => Ok(d),
            None => Err(WrtParam::new(&self.model.vehicle, param)
                .err()
                .unwrap_or_else(|| ParamError::Unknown {
                    name: param.to_string(),
                    valid: Vec::new(),
                })),
        }
    }

    /// Parameter values at the defaults with `overrides` applied.
    pub fn values(&self, overrides: &[(&str, f64)]) -> Result<Values<'_>, ParamError> {
        let mut values = self.model.defaults();
        for (name, value) in overrides {
            values.set(name, *value)?;
        }
        Ok(values)
    }
}

/// The matrices of `s` at `values`, with dynamic sizes.
fn evaluate(s: &SymbolicSystem, values: &Values) -> DynSystem {
    let mut sys = DynSystem::zeros(s.m.rows, s.ku.cols, s.out.rows);
    for (kind, m) in s.named() {
        let mut target = sys.view_mut(kind);
        for (e, x) in m.eval(values).into_iter().enumerate() {
            target[(e / m.cols, e % m.cols)] = x;
        }
    }
    for (x, p) in sys.input_positions.iter_mut().zip(&s.input_positions) {
        *x = p.eval(values);
    }
    sys
}

impl Model for Interpreted {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn build(&self, overrides: &[(&str, f64)]) -> Result<Box<dyn LinearSystem>, ParamError> {
        Ok(Box::new(SparseSystem {
            system: self.system(overrides)?,
            program: Arc::clone(&self.program),
        }))
    }

    fn derivative(&self, overrides: &[(&str, f64)], param: &str) -> Result<DynSystem, ParamError> {
        let d = self.derivative_of(param)?;
        let values = self.values(overrides)?;
        values.check()?;
        Ok(evaluate(d, &values))
    }

    fn symbolic_derivative(&self, param: &str) -> Result<String, ParamError> {
        let d = self.derivative_of(param)?;
        Ok(model_frontend::derivative::derivative_text(
            &self.model.vehicle,
            param,
            d,
        ))
    }

    fn layout(&self, overrides: &[(&str, f64)]) -> Result<Layout, ParamError> {
        let values = self.values(overrides)?;
        values.check()?;
        Ok(self.model.vehicle.layout(&values))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use model_frontend::MatrixKind;

    /// The tape gives every entry exactly what its expression gives, on every vehicle file
    /// of the workspace (beams, series elements, inerters, wheelsets, a train).
    #[test]
    fn the_tape_evaluates_as_the_expressions_bit_for_bit() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let mut files = 0;
        for dir in ["models", "examples"] {
            for entry in std::fs::read_dir(root.join(dir)).unwrap() {
                let path = entry.unwrap().path();
                if path.extension().is_none_or(|e| e != "rv") {
                    continue;
                }
                let m = Interpreted::from_file(&path).unwrap();
                let set: &[(&str, f64)] = if m.info().wheelsets.is_empty() {
                    &[]
                } else {
                    &[("speed", 41.7)]
                };
                let values = m.values(set).unwrap();
                let expected = evaluate(&m.model.symbolic, &values);
                let got = m.system(set).unwrap();
                for kind in MatrixKind::ALL {
                    let (a, b) = (got.view(kind), expected.view(kind));
                    assert!(a
                        .iter()
                        .zip(b.iter())
                        .all(|(x, y)| x.to_bits() == y.to_bits()));
                }
                assert_eq!(got.input_positions, expected.input_positions);
                files += 1;
            }
        }
        assert!(files >= 12, "{files} files");
    }
}
