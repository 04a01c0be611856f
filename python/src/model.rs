//! The model: a compiled vehicle or a vehicle file loaded at run time ([`NativeModel`]),
//! what it is (coordinates, inputs, outputs, parameters, a file's warnings), its matrices and
//! its modes. Its analyses are in `ride`, `comfort`, `stability` and `plot`.

use model_runtime::{kmh, MatrixKind, Model, Prepared};
use pyo3::prelude::*;
use railvib::request::ModelRef;

use crate::args::{overrides, speed, Matrix, Set};
use crate::errors::analysis_err;

/// A compiled model or a vehicle file loaded at run time.
#[pyclass(frozen, module = "railvib._native")]
pub struct NativeModel {
    pub inner: ModelRef,
}

impl NativeModel {
    pub fn model(&self) -> &dyn Model {
        self.inner.get()
    }

    /// The model prepared at `set` (an unknown or derived name, or values that do not build,
    /// refused with the runtime's message).
    pub fn prepared(&self, set: &Set) -> PyResult<Prepared<'_>> {
        Prepared::new(self.model(), &overrides(set)).map_err(analysis_err)
    }

    /// The same at the running speed `speed_kmh` (a model whose matrices depend on it is
    /// built there).
    pub fn prepared_at(&self, set: &Set, speed_kmh: f64) -> PyResult<Prepared<'_>> {
        Prepared::at_speed(self.model(), &overrides(set), kmh(speed(speed_kmh)?))
            .map_err(analysis_err)
    }

    /// [`NativeModel::prepared_at`] at `speed_kmh` when given, else [`NativeModel::prepared`].
    pub fn prepared_maybe_at(&self, set: &Set, speed_kmh: Option<f64>) -> PyResult<Prepared<'_>> {
        match speed_kmh {
            Some(v) => self.prepared_at(set, v),
            None => self.prepared(set),
        }
    }
}

#[pymethods]
impl NativeModel {
    #[getter]
    fn name(&self) -> String {
        self.model().info().name.clone()
    }

    #[getter]
    fn dofs(&self) -> Vec<String> {
        self.model().info().dofs.clone()
    }

    #[getter]
    fn inputs(&self) -> Vec<String> {
        self.model().info().inputs.clone()
    }

    #[getter]
    fn outputs(&self) -> Vec<String> {
        self.model().info().outputs.clone()
    }

    /// The direction each output observes (`vertical`, `lateral`, `longitudinal`).
    #[getter]
    fn directions(&self) -> Vec<&'static str> {
        let info = self.model().info();
        info.directions.iter().map(|d| d.keyword()).collect()
    }

    /// The track channel of each input column (`vertical`, `cross-level`, `alignment`).
    #[getter]
    fn channels(&self) -> Vec<&'static str> {
        let info = self.model().info();
        info.channels.iter().map(|c| c.name()).collect()
    }

    /// A vehicle file's warnings as the JSON list of `check --format json` (none for a
    /// compiled model: its file's were the macro's, which drops them).
    #[getter]
    fn warnings_json(&self) -> String {
        match &self.inner {
            ModelRef::Loaded(m) => railvib::json::diagnostics(&m.checked().warnings),
            ModelRef::Compiled(_) => serde_json::json!([]),
        }
        .to_string()
    }

    /// `(name, value at the defaults, unit, derived)` of every parameter.
    #[getter]
    fn params(&self) -> Vec<(String, f64, String, bool)> {
        self.model()
            .info()
            .params
            .iter()
            .map(|p| (p.name.clone(), p.default, p.unit.clone(), p.is_derived()))
            .collect()
    }

    /// The system matrices at `set` as `(name, matrix)` in the command line's order.
    fn matrices(&self, set: Set) -> PyResult<Vec<(String, Matrix)>> {
        let sys = self
            .model()
            .build(&overrides(&set))
            .map_err(analysis_err)?
            .to_dyn();
        Ok(sys
            .named()
            .into_iter()
            .map(|(kind, m): (MatrixKind, _)| {
                let values = (0..m.nrows())
                    .flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)]))
                    .collect();
                (kind.to_string(), (m.nrows(), m.ncols(), values))
            })
            .collect())
    }

    /// Every mode: `(frequency_hz, damped_hz, damping_ratio, dominant, multiplicity,
    /// defective, shape as (re, im) pairs)`.
    #[allow(clippy::type_complexity)]
    fn modes(
        &self,
        set: Set,
    ) -> PyResult<Vec<(f64, f64, f64, String, usize, bool, Vec<(f64, f64)>)>> {
        let p = self.prepared(&set)?;
        let dofs = &self.model().info().dofs;
        Ok(p.modes()
            .iter()
            .map(|m| {
                (
                    m.frequency_hz,
                    m.damped_hz,
                    m.damping_ratio,
                    dofs[m.dominant].clone(),
                    m.multiplicity,
                    m.defective,
                    m.shape.iter().map(|z| (z.re, z.im)).collect(),
                )
            })
            .collect())
    }
}
