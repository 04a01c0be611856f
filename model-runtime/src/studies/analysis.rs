//! One vehicle at one parameter set, checked, with its modes and pole-residue form: the entry
//! point of the analyses (RMS, PSD, modes) for compiled and interpreted models alike.

use model_frontend::MatrixKind;

use crate::eigen::modes::{check, eigen, modes, Eigen, Mode};
use crate::frequency::bounded::check_bounded;
use crate::frequency::modal::{ModalCheck, ModalForm};
use crate::frequency::response::{psd, Quantity};
use crate::frequency::rms::{exact_result, exact_rms, rms, RmsMethod, RmsOptions, RmsResult};
use crate::ground::error::{check_result, check_speed, AnalysisError, ExactRequirement, Unbounded};
use crate::spectra::track::{Channel, Track, TrackSpectrum};
use crate::studies::channels;
use crate::system::model::{Model, ModelInfo};
use crate::system::{DynSystem, LinearSystem};
use std::sync::OnceLock;

/// A checked system with its modes and its receptances in pole-residue form, computed once
/// per parameter set and shared by every speed.
pub struct Prepared<'m> {
    model: &'m dyn Model,
    info: std::borrow::Cow<'m, ModelInfo>,
    system: Box<dyn LinearSystem>,
    overrides: Vec<(String, f64)>,
    /// The matrices with dynamic sizes, which the pole-residue form is built from.
    dense: DynSystem,
    eig: Eigen,
    modes: Vec<Mode>,
    /// The pole-residue form and its self-check, built on first use (the quadrature and the
    /// modes do not need them).
    form: OnceLock<Form>,
    /// The channel this is the view of ([`channels`]), `None` for the whole vehicle.
    channel: Option<Channel>,
    /// One view per channel when the inputs carry more than the vertical level, built on
    /// first use.
    views: OnceLock<Option<Vec<Prepared<'m>>>>,
}

/// The RMS of every output and its derivatives, [`Prepared::rms_gradient`].
#[derive(Debug, Clone, PartialEq)]
pub struct RmsGradient {
    /// The parameters differentiated by.
    pub params: Vec<String>,
    /// RMS of each output (exact).
    pub rms: Vec<f64>,
    /// `[parameter][output]`: dRMS/dp, in the output's unit per the parameter's unit.
    pub gradient: Vec<Vec<f64>>,
    /// How the gradient was obtained: [`RmsMethod::Exact`] (residues) or
    /// [`RmsMethod::Quadrature`].
    pub method: RmsMethod,
}

/// A pole-residue form with the result of its self-check.
struct Form {
    modal: ModalForm,
    check: ModalCheck,
}

impl std::fmt::Debug for Prepared<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Prepared")
            .field("model", &self.info.name)
            .field("overrides", &self.overrides)
            .field("outputs", &self.info.outputs)
            .field("modes", &self.modes.len())
            .finish_non_exhaustive()
    }
}

impl<'m> Prepared<'m> {
    /// Builds `model` at the defaults with `overrides`, checks it and decomposes it.
    pub fn new(model: &'m dyn Model, overrides: &[(&str, f64)]) -> Result<Self, AnalysisError> {
        let info = model.info();
        let system = model.build(overrides)?;
        let dense = system.to_dyn();
        check(&dense, &info.dofs, &info.inputs, &info.outputs).map_err(|e| match e {
            AnalysisError::Singular { matrix, dof, .. } if matrix == MatrixKind::K => {
                AnalysisError::Singular {
                    matrix,
                    dof,
                    zero_stiffness: model
                        .layout(overrides)
                        .map(|l| l.zero_stiffness())
                        .unwrap_or_default(),
                }
            }
            e => e,
        })?;
        let eig = eigen(&dense, &info.dofs)?;
        let modes = modes(&dense, &eig, &info.dofs)?;
        Ok(Prepared {
            model,
            info: std::borrow::Cow::Borrowed(info),
            system,
            overrides: overrides.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
            dense,
            eig,
            modes,
            form: OnceLock::new(),
            channel: None,
            views: OnceLock::new(),
        })
    }

    /// [`Prepared::new`] at the running speed `v` (m/s): for a model whose matrices depend on
    /// the speed, `v` is its parameter `speed` ([`ModelInfo::with_speed`]); for the others,
    /// the same as `new`.
    pub fn at_speed(
        model: &'m dyn Model,
        overrides: &[(&str, f64)],
        v: f64,
    ) -> Result<Self, AnalysisError> {
        Self::new(model, &model.info().with_speed(overrides, v)?)
    }

    /// The running speed its matrices were built at, for a model that depends on it.
    fn built_speed(&self) -> Option<f64> {
        if !self.info.depends_on_speed() {
            return None;
        }
        let mut set = self.overrides.iter().rev();
        set.find(|(n, _)| n == model_frontend::ir::SPEED)
            .map(|(_, v)| *v)
    }

    /// Refuses an analysis at `v` of matrices built at another speed.
    fn check_built_speed(&self, v: f64) -> Result<(), AnalysisError> {
        match self.built_speed() {
            Some(built) if (built - v).abs() > 1e-12 * v.abs() => {
                Err(AnalysisError::SpeedMismatch { built, asked: v })
            }
            _ => Ok(()),
        }
    }

    /// The same vehicle observed at other outputs: `rows` (one per name, over the coordinates,
    /// each a vertical displacement) replace the output matrix; the decomposition is reused.
    pub fn with_outputs(
        &self,
        names: Vec<String>,
        rows: nalgebra::DMatrix<f64>,
    ) -> Result<Prepared<'m>, AnalysisError> {
        let mut dense = self.system.to_dyn();
        let finite = rows.iter().all(|x| x.is_finite());
        if rows.ncols() != dense.m.ncols() || rows.nrows() != names.len() || !finite {
            return Err(AnalysisError::BadOutputRows {
                rows: rows.nrows(),
                cols: rows.ncols(),
                finite,
                need_rows: names.len(),
                need_cols: dense.m.ncols(),
            });
        }
        dense.out = rows;
        let mut info = self.info.clone().into_owned();
        info.directions = vec![model_frontend::ast::Direction::Vertical; names.len()];
        info.outputs = names;
        Ok(self.on(std::borrow::Cow::Owned(info), dense, None))
    }

    /// The same vehicle observed at its outputs `which` only (indices, in that order), their
    /// names and directions kept; the decomposition is reused.
    pub fn select_outputs(&self, which: &[usize]) -> Result<Prepared<'m>, AnalysisError> {
        let no = self.info.outputs.len();
        if let Some(&bad) = which.iter().find(|&&o| o >= no) {
            return Err(AnalysisError::out_of_range(
                "output index",
                bad,
                "below the outputs' count",
            ));
        }
        let mut dense = self.dense.clone();
        dense.out = self.dense.out.select_rows(which);
        let mut info = self.info.clone().into_owned();
        info.outputs = which
            .iter()
            .map(|&o| self.info.outputs[o].clone())
            .collect();
        info.directions = which.iter().map(|&o| self.info.directions[o]).collect();
        Ok(self.on(std::borrow::Cow::Owned(info), dense, None))
    }

    /// This vehicle's decomposition on other matrices of the same M, C and K (other outputs,
    /// or the input columns of one channel), solved by a plan on their numeric sparsity.
    fn on(
        &self,
        info: std::borrow::Cow<'m, ModelInfo>,
        dense: DynSystem,
        channel: Option<Channel>,
    ) -> Prepared<'m> {
        Prepared {
            model: self.model,
            info,
            system: Box::new(crate::system::sparse::SparseSystem {
                program: std::sync::Arc::new(crate::system::sparse::numeric_program(&dense)),
                system: dense.clone(),
            }),
            overrides: self.overrides.clone(),
            dense,
            eig: self.eig.clone(),
            modes: self.modes.clone(),
            form: OnceLock::new(),
            channel,
            views: OnceLock::new(),
        }
    }

    /// The vehicle seen by one channel of the track at a time, when its inputs carry more
    /// than the vertical level ([`channels`]); `None` for a vertical-only vehicle or a view.
    fn views(&self) -> Option<&[Prepared<'m>]> {
        if self.channel.is_some() {
            return None;
        }
        self.views
            .get_or_init(|| {
                let columns = &self.info.channels;
                channels::split(columns).map(|split| {
                    split
                        .into_iter()
                        .map(|c| {
                            let dense = channels::masked(&self.dense, columns, c);
                            self.on(self.info.clone(), dense, Some(c))
                        })
                        .collect()
                })
            })
            .as_deref()
    }

    /// The track as this vehicle sees it: the vertical level's description for a
    /// vertical-only vehicle, else each channel it sees with its spectrum.
    pub fn describe_track<T: Track + ?Sized>(&self, track: &T) -> String {
        channels::describe(track, &self.info.channels)
    }

    /// Each part of the vehicle (itself, or its channels' views) with its channel's spectrum.
    pub(crate) fn parts<'s, T: Track + ?Sized>(
        &'s self,
        track: &'s T,
    ) -> Result<Vec<(&'s Prepared<'m>, &'s dyn TrackSpectrum)>, AnalysisError> {
        let columns = &self.info.channels;
        let spectrum = |c| channels::spectrum(track, c, &self.info.inputs, columns);
        match self.views() {
            None => Ok(vec![(self, spectrum(Channel::Vertical)?)]),
            Some(views) => views
                .iter()
                .map(|p| Ok((p, spectrum(p.channel.unwrap_or(Channel::Vertical))?)))
                .collect(),
        }
    }

    /// The parameter overrides it was built with.
    pub fn overrides(&self) -> &[(String, f64)] {
        &self.overrides
    }

    /// Names and parameters (the outputs those given to [`Prepared::with_outputs`]).
    pub fn info(&self) -> &ModelInfo {
        &self.info
    }

    /// The vehicle's geometry at these parameters.
    pub fn layout(&self) -> Result<model_frontend::Layout, AnalysisError> {
        let overrides: Vec<(&str, f64)> = self
            .overrides
            .iter()
            .map(|(n, v)| (n.as_str(), *v))
            .collect();
        Ok(self.model.layout(&overrides)?)
    }

    /// The matrices.
    pub fn system(&self) -> &dyn LinearSystem {
        self.system.as_ref()
    }

    /// The modes, by natural frequency.
    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }

    /// The receptances in pole-residue form, once they passed the self-check against the
    /// direct solve ([`ModalForm::check`]); otherwise the error naming the modes concerned.
    pub fn modal(&self) -> Result<&ModalForm, AnalysisError> {
        let form = self.form();
        if form.check.passed() {
            Ok(&form.modal)
        } else {
            Err(self.not_exact(None))
        }
    }

    /// The result of the pole-residue form's self-check.
    pub fn modal_check(&self) -> &ModalCheck {
        &self.form().check
    }

    /// The pole-residue form and its self-check against this system's own solve.
    fn form(&self) -> &Form {
        self.form.get_or_init(|| {
            let modal = ModalForm::new(&self.dense, &self.eig);
            let check = modal.check(self.system.as_ref());
            Form { modal, check }
        })
    }

    /// Why the exact method cannot answer: `reason`, or the self-check's failure.
    fn not_exact(&self, reason: Option<&str>) -> AnalysisError {
        let named = |m: &Mode| format!("{:.4} Hz ({})", m.frequency_hz, self.info.dofs[m.dominant]);
        let mut modes: Vec<String> = self
            .modes
            .iter()
            .filter(|m| m.multiplicity > 1)
            .map(named)
            .collect();
        let reason = match reason {
            Some(r) => r.to_string(),
            None if self.dense.has_track_inertance() => {
                "an inerter with a track end passes the track's acceleration on: the \
                 receptances have a direct term the poles do not carry"
                    .to_string()
            }
            None if !self.modal_check().complete => {
                "the invariant subspace of a cluster of poles did not converge".to_string()
            }
            None => format!(
                "its pole-residue form differs from the direct solve by {:.1e} (relative) at \
                 {:.4} Hz, beyond {:.0e}",
                self.modal_check().max_error,
                self.modal_check().at_hz,
                ModalCheck::TOLERANCE
            ),
        };
        if modes.is_empty() {
            let at = self.modal_check().at_hz;
            let distance = |m: &Mode| (m.damped_hz.max(0.0) - at).abs();
            if let Some(m) = self
                .modes
                .iter()
                .min_by(|a, b| distance(a).total_cmp(&distance(b)))
            {
                modes.push(named(m));
            }
        }
        AnalysisError::NotExact { reason, modes }
    }

    /// RMS of every output at speed `v` (m/s), by the method of `opts`; the result says which
    /// method produced it. `Auto` is exact where the spectrum and weighting are rational, the
    /// band is the whole axis, the pole-residue form passed its self-check and the rounding
    /// bound is within `rel_tol`; otherwise it is the quadrature.
    ///
    /// A vehicle whose inputs see several channels of the track sums the channels' variances
    /// ([`channels`]); each must be on `track`.
    pub fn rms<T: Track + ?Sized>(
        &self,
        track: &T,
        v: f64,
        opts: &RmsOptions,
    ) -> Result<RmsResult, AnalysisError> {
        let mut parts = self.parts(track)?;
        if parts.len() == 1 {
            let (p, spectrum) = parts.remove(0);
            return p.rms_channel(spectrum, v, opts);
        }
        let results = parts
            .into_iter()
            .map(|(p, spectrum)| p.rms_channel(spectrum, v, opts))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(channels::combine(results))
    }

    /// [`Prepared::rms`] on one spectrum: the vertical level of a vertical-only vehicle, or
    /// the channel of a view.
    fn rms_channel(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        opts: &RmsOptions,
    ) -> Result<RmsResult, AnalysisError> {
        opts.validate()?;
        self.check_built_speed(v)?;
        if opts.quantity == Quantity::Acceleration
            && opts.weighting.is_none()
            && opts.band().is_none()
            && self.dense.has_track_inertance()
        {
            return Err(AnalysisError::Unbounded(Unbounded::TrackInertance {
                elements: self.layout()?.inerters_to_track(),
            }));
        }
        check_bounded(
            &self.dense,
            &self.modes,
            &self.info.dofs,
            &self.info.outputs,
            track,
            v,
            opts,
        )?;
        if let Some(r) = track.rational(v) {
            let from_zero = opts.band().map_or(true, |(lo, _)| lo == 0.0);
            if opts.quantity.w_power() < r.zero_order && from_zero {
                return Err(AnalysisError::InfiniteAtZero(track.describe()));
            }
        }
        let result = match opts.method {
            RmsMethod::Quadrature => rms(self.system.as_ref(), &self.modes, track, v, opts)?,
            RmsMethod::Modal => {
                let modal = self.modal()?;
                RmsResult {
                    method: RmsMethod::Modal,
                    ..rms(modal, &self.modes, track, v, opts)?
                }
            }
            RmsMethod::Exact => {
                self.exact_applies(track, v, opts)?;
                self.modal()?;
                self.exact(track, v, opts)?.ok_or_else(|| {
                    self.not_exact(Some(
                        "the Taylor series of a cluster of poles does not converge at this speed",
                    ))
                })?
            }
            RmsMethod::Auto => {
                let exact = match self.exact_applies(track, v, opts) {
                    Ok(()) if self.modal_check().passed() => self.exact(track, v, opts)?,
                    _ => None,
                };
                let within = |r: &RmsResult| {
                    r.error
                        .iter()
                        .zip(&r.rms)
                        .all(|(e, x)| *e <= opts.rel_tol * x)
                };
                match exact {
                    Some(r) if within(&r) => r,
                    _ => rms(self.system.as_ref(), &self.modes, track, v, opts)?,
                }
            }
        };
        check_result("RMS", &result.rms)?;
        check_result("RMS error estimate", &result.error)?;
        if let Some(o) = result.output_converged.iter().position(|c| !c) {
            if !opts.allow_unconverged {
                return Err(AnalysisError::NotConverged {
                    output: self.info.outputs[o].clone(),
                    rms: result.rms[o],
                    error: result.error[o],
                    method: result.method,
                    tolerance: opts.rel_tol,
                });
            }
        }
        Ok(result)
    }

    /// Whether the exact method applies to this track and these options.
    fn exact_applies(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        opts: &RmsOptions,
    ) -> Result<(), AnalysisError> {
        if track.rational(v).is_none() {
            return Err(AnalysisError::ExactNeeds(ExactRequirement::RationalTrack));
        }
        if opts.band().is_some() {
            return Err(AnalysisError::ExactNeeds(ExactRequirement::WholeAxis));
        }
        match opts.weighting {
            Some(_) if opts.quantity != Quantity::Acceleration => Err(AnalysisError::ExactNeeds(
                ExactRequirement::WeightedAcceleration,
            )),
            Some(w) if w.sections().is_none() => Err(AnalysisError::ExactNeeds(
                ExactRequirement::RationalWeighting(w.to_string()),
            )),
            _ => Ok(()),
        }
    }

    /// The exact RMS (where [`Prepared::exact_applies`]); `None` when a cluster's series does
    /// not converge.
    fn exact(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        opts: &RmsOptions,
    ) -> Result<Option<RmsResult>, AnalysisError> {
        let Some(spectrum) = track.rational(v) else {
            return Ok(None);
        };
        match opts.weighting {
            None => exact_rms(&self.form().modal, &spectrum, v, opts.quantity),
            Some(w) => {
                check_speed(v)?;
                Ok(self
                    .form()
                    .modal
                    .exact_weighted_variance(&spectrum, v, w)
                    .map(|(var, err)| exact_result(&var, &err)))
            }
        }
    }

    /// The RMS of every output at speed `v` (m/s) (as [`Prepared::rms`] gives it) and its
    /// derivatives with respect to each of `params` (primary parameters), plain or weighted
    /// (`opts.weighting`), `dRMS/dp = d(variance)/dp / (2 RMS)`: exact by residues (in reverse mode,
    /// [`ModalForm::exact_variance_gradient`]) on a rational track over the whole axis for a
    /// form of simple poles that passed its self-check;
    /// otherwise by quadrature of the differentiated integrand over the band (`opts`'s, or a
    /// band-limited track's), each derivative to `opts.rel_tol` of `RMS / |x|`. The result
    /// says which.
    ///
    /// Several channels: the variances' derivatives add, as the variances do.
    pub fn rms_gradient<T: Track + ?Sized>(
        &self,
        track: &T,
        v: f64,
        opts: &RmsOptions,
        params: &[&str],
    ) -> Result<RmsGradient, AnalysisError> {
        if params.contains(&model_frontend::ir::SPEED) {
            return Err(AnalysisError::GradientBySpeed);
        }
        opts.validate()?;
        let derivatives = self.parameter_derivatives(params)?;
        let mut results = Vec::new();
        let mut dvar: Vec<Vec<f64>> = Vec::new();
        let mut method = RmsMethod::Exact;
        for (p, spectrum) in self.parts(track)? {
            let derivatives: Vec<DynSystem> = derivatives.iter().map(|d| p.seen(d)).collect();
            let (result, d, m) =
                p.variance_gradient_channel(spectrum, v, opts, params, &derivatives)?;
            results.push(result);
            channels::add_series(&mut dvar, d);
            if m != RmsMethod::Exact {
                method = m;
            }
        }
        let rms = channels::combine(results).rms;
        let gradient = dvar
            .iter()
            .map(|d| d.iter().zip(&rms).map(|(dv, r)| dv / (2.0 * r)).collect())
            .collect();
        Ok(RmsGradient {
            params: params.iter().map(|p| p.to_string()).collect(),
            rms,
            gradient,
            method,
        })
    }

    /// The matrices' derivatives by each of `params` (primary parameters) at this set.
    pub(crate) fn parameter_derivatives(
        &self,
        params: &[&str],
    ) -> Result<Vec<DynSystem>, AnalysisError> {
        let overrides: Vec<(&str, f64)> = self
            .overrides
            .iter()
            .map(|(n, x)| (n.as_str(), *x))
            .collect();
        let d = params.iter().map(|p| self.model.derivative(&overrides, p));
        Ok(d.collect::<Result<Vec<_>, _>>()?)
    }

    /// Matrices of the whole vehicle as this part sees them (its channel's inputs only), and
    /// this part's own matrices.
    pub(crate) fn seen(&self, d: &DynSystem) -> DynSystem {
        match self.channel {
            Some(c) => channels::masked(d, &self.info.channels, c),
            None => d.clone(),
        }
    }

    /// The matrices with dynamic sizes.
    pub(crate) fn dense(&self) -> &DynSystem {
        &self.dense
    }

    /// One spectrum's RMS, the derivatives of the variances by `params` (whose matrices'
    /// derivatives, as this part sees them, are `derivatives`), and the method of the latter.
    #[allow(clippy::type_complexity)]
    fn variance_gradient_channel(
        &self,
        track: &dyn TrackSpectrum,
        v: f64,
        opts: &RmsOptions,
        params: &[&str],
        derivatives: &[DynSystem],
    ) -> Result<(RmsResult, Vec<Vec<f64>>, RmsMethod), AnalysisError> {
        let v = check_speed(v)?;
        let result = self.rms_channel(track, v, opts)?;
        let exact = match (self.exact_applies(track, v, opts), track.rational(v)) {
            (Ok(()), Some(spectrum)) if result.method == RmsMethod::Exact => {
                self.modal()?.exact_variance_gradient(
                    &spectrum,
                    v,
                    opts.quantity.w_power(),
                    opts.weighting,
                    derivatives,
                )
            }
            _ => None,
        };
        let (dvar, method) = match exact {
            Some(d) => (d, RmsMethod::Exact),
            None => {
                let band = opts.band().or_else(|| {
                    let two_pi = 2.0 * std::f64::consts::PI;
                    track.band().map(|(a, b)| (a * v / two_pi, b * v / two_pi))
                });
                let Some(band) = band else {
                    let why = match self.exact_applies(track, v, opts) {
                        Err(e) => e.to_string(),
                        Ok(()) => "the residue form is not differentiated here (a cluster of \
                                   repeated eigenvalues, an inerter to the track, or a result \
                                   not exact)"
                            .to_string(),
                    };
                    return Err(AnalysisError::GradientNeedsBand(why));
                };
                let values: Vec<f64> = params
                    .iter()
                    .map(|p| {
                        let spec = self.info.params.iter().find(|q| q.name == *p);
                        let set = self.overrides.iter().rev().find(|(n, _)| n == p);
                        set.map(|(_, x)| *x)
                            .or(spec.map(|q| q.default))
                            .unwrap_or(1.0)
                    })
                    .collect();
                let variance: Vec<f64> = result.rms.iter().map(|r| r * r).collect();
                let d = crate::studies::sensitivity::variance_gradient(
                    &self.dense,
                    derivatives,
                    &values,
                    &variance,
                    &self.modes,
                    track,
                    v,
                    opts,
                    band,
                )?;
                (d, RmsMethod::Quadrature)
            }
        };
        check_result("RMS gradient", &dvar.concat())?;
        Ok((result, dvar, method))
    }

    /// One-sided PSD per Hz of every output at speed `v` (m/s) on `freqs_hz`.
    /// Several channels: the channels' spectra add.
    pub fn psd<T: Track + ?Sized>(
        &self,
        track: &T,
        v: f64,
        freqs_hz: &[f64],
        quantity: Quantity,
    ) -> Result<Vec<Vec<f64>>, AnalysisError> {
        self.check_built_speed(v)?;
        let mut total: Vec<Vec<f64>> = Vec::new();
        for (p, spectrum) in self.parts(track)? {
            channels::add_series(
                &mut total,
                psd(p.system.as_ref(), spectrum, v, freqs_hz, quantity)?,
            );
        }
        check_result("PSD", &total.concat())?;
        Ok(total)
    }
}
