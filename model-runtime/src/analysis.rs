//! One vehicle at one parameter set, checked, with its modes and pole-residue form: the entry
//! point of the analyses (RMS, PSD, modes) for compiled and interpreted models alike.

use crate::error::{check_result, AnalysisError};
use crate::modal::ModalForm;
use crate::model::{DynModel, ModelInfo};
use crate::modes::{check, eigen, modes, Eigen, Mode};
use crate::response::{psd, Quantity};
use crate::rms::{exact_result, exact_rms, rms, RmsMethod, RmsOptions, RmsResult};
use crate::system::LinearSystem;
use crate::track::TrackSpectrum;

/// The elements of `info`'s file whose stiffness is zero at `overrides`: the diagnosis of a
/// singular K (only computed on that error path).
fn zero_stiffness(info: &ModelInfo, overrides: &[(&str, f64)]) -> Vec<String> {
    let Ok(model) = model_compiler::compile(&info.name, &info.source) else {
        return Vec::new();
    };
    let mut values = model.defaults();
    for (n, x) in overrides {
        if values.set(n, *x).is_err() {
            return Vec::new();
        }
    }
    model
        .vehicle
        .elements
        .iter()
        .filter(|e| e.stiffness.eval(&values) == 0.0)
        .map(|e| e.name.clone())
        .collect()
}

/// A checked system with its modes and its receptances in pole-residue form, computed once
/// per parameter set and shared by every speed.
pub struct Prepared<'m> {
    info: std::borrow::Cow<'m, ModelInfo>,
    system: Box<dyn LinearSystem>,
    overrides: Vec<(String, f64)>,
    eig: Eigen,
    modes: Vec<Mode>,
    modal: ModalForm,
}

impl<'m> Prepared<'m> {
    /// Builds `model` at the defaults with `overrides`, checks it and decomposes it.
    pub fn new<M: DynModel + ?Sized>(
        model: &'m M,
        overrides: &[(&str, f64)],
    ) -> Result<Self, AnalysisError> {
        let info = model.info();
        let system = model.build_dyn(overrides)?;
        let dense = system.to_dyn();
        check(&dense, &info.dofs, &info.inputs, &info.outputs).map_err(|e| match e {
            AnalysisError::Singular { matrix, dof, .. } if matrix == "K" => {
                AnalysisError::Singular {
                    matrix,
                    dof,
                    zero_stiffness: zero_stiffness(info, overrides),
                }
            }
            e => e,
        })?;
        let eig = eigen(&dense, &info.dofs)?;
        let modes = modes(&dense, &eig, &info.dofs)?;
        let modal = ModalForm::new(&dense, &eig);
        Ok(Prepared {
            info: std::borrow::Cow::Borrowed(info),
            system,
            overrides: overrides.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
            eig,
            modes,
            modal,
        })
    }

    /// The same vehicle observed at other outputs: `rows` (one per name, over the coordinates)
    /// replace the output matrix; the decomposition is reused.
    pub fn with_outputs(
        &self,
        names: Vec<String>,
        rows: nalgebra::DMatrix<f64>,
    ) -> Result<Prepared<'m>, AnalysisError> {
        let mut dense = self.system.to_dyn();
        if rows.ncols() != dense.m.ncols() || rows.nrows() != names.len() {
            return Err(AnalysisError::BadArgument(format!(
                "output rows are {}x{}, need {}x{}",
                rows.nrows(),
                rows.ncols(),
                names.len(),
                dense.m.ncols()
            )));
        }
        if rows.iter().any(|x| !x.is_finite()) {
            return Err(AnalysisError::BadArgument(
                "an output row is not finite".into(),
            ));
        }
        dense.out = rows;
        let mut info = self.info.clone().into_owned();
        info.outputs = names;
        let modal = ModalForm::new(&dense, &self.eig);
        Ok(Prepared {
            info: std::borrow::Cow::Owned(info),
            system: Box::new(dense),
            overrides: self.overrides.clone(),
            eig: self.eig.clone(),
            modes: self.modes.clone(),
            modal,
        })
    }

    /// The parameter overrides it was built with.
    pub fn overrides(&self) -> &[(String, f64)] {
        &self.overrides
    }

    /// Names and parameters.
    pub fn info(&self) -> &ModelInfo {
        &self.info
    }

    /// The matrices.
    pub fn system(&self) -> &dyn LinearSystem {
        self.system.as_ref()
    }

    /// The modes, by natural frequency.
    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }

    /// The receptances in pole-residue form.
    pub fn modal(&self) -> &ModalForm {
        &self.modal
    }

    /// RMS of every output at speed `v` (m/s), by the method of `opts`.
    pub fn rms(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        opts: &RmsOptions,
    ) -> Result<RmsResult, AnalysisError> {
        opts.validate()?;
        let ore = track.as_ore_b176();
        let whole_axis = opts.band().is_none();
        let result = match (opts.method, ore, opts.weighting) {
            (RmsMethod::Exact, None, _) => Err(AnalysisError::BadArgument(
                "the exact RMS needs an ORE B176 (rational) track spectrum; use the quadrature"
                    .into(),
            )),
            (RmsMethod::Exact, Some(_), _) if !whole_axis => Err(AnalysisError::BadArgument(
                "the exact RMS integrates the whole axis; use the quadrature for a band".into(),
            )),
            (RmsMethod::Exact | RmsMethod::Auto, Some(ore), None) if whole_axis => {
                exact_rms(&self.modal, &ore, v, opts.quantity)
            }
            (RmsMethod::Exact | RmsMethod::Auto, Some(ore), Some(w))
                if whole_axis && opts.quantity == Quantity::Acceleration =>
            {
                match self.modal.exact_weighted_variance(&ore, v, w) {
                    Some((var, err)) => Ok(exact_result(&var, &err)),
                    None if opts.method == RmsMethod::Auto => {
                        rms(self.system.as_ref(), &self.modes, track, v, opts)
                    }
                    None => Err(AnalysisError::BadArgument(format!(
                        "the exact RMS needs a rational weighting, not `{w}`; use the quadrature"
                    ))),
                }
            }
            (RmsMethod::Exact, Some(_), Some(_)) => Err(AnalysisError::BadArgument(
                "the exact weighted RMS is of acceleration; use the quadrature".into(),
            )),
            (RmsMethod::Modal, _, _) => rms(&self.modal, &self.modes, track, v, opts),
            _ => rms(self.system.as_ref(), &self.modes, track, v, opts),
        }?;
        check_result("RMS", &result.rms)?;
        check_result("RMS error estimate", &result.error)?;
        Ok(result)
    }

    /// One-sided PSD per Hz of every output at speed `v` (m/s) on `freqs_hz`.
    pub fn psd(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        freqs_hz: &[f64],
        quantity: Quantity,
    ) -> Result<Vec<Vec<f64>>, AnalysisError> {
        let q = psd(self.system.as_ref(), track, v, freqs_hz, quantity)?;
        check_result("PSD", &q.concat())?;
        Ok(q)
    }
}
