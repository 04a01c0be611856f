//! Modal bodies: the file's modes chosen by `modes`, mapped by `frame`, become coordinates
//! with their modal masses and frequencies as parameters; rigid-body modes are skipped.

use super::*;
use crate::modal::frame::{parse_axes, Frame};
use crate::modal::pick::Pick;
use crate::modal::{files, Modes, RIGID_BELOW_HZ};

/// What the points of a modal body need of its file.
pub(super) struct ModalBody {
    /// The file's nodes and modes, in the vehicle's frame and SI units.
    pub modes: Modes,
    /// Each chosen mode: its index in `modes.modes` and its coordinate.
    pub chosen: Vec<(usize, usize)>,
    /// How points take their shapes.
    pub pick: Pick,
    /// The body's name.
    pub name: String,
    /// Whether the file's nodes lie on one line (a stick model).
    pub on_a_line: bool,
}

/// The default tolerance of `pick = nearest` (m).
pub(super) const DEFAULT_TOLERANCE: f64 = 0.01;

impl Resolver<'_> {
    /// The coordinates of a modal body's chosen modes, with their parameters.
    pub(super) fn modal_modes(
        &mut self,
        bi: usize,
        b: &ast::BodyDecl,
        body: &mut Body,
        dofs: &mut Vec<Dof>,
        modes: &mut Vec<BendingMode>,
        params: &mut Vec<Param>,
    ) {
        let name = &b.name.text;
        let m = &b.modal;
        let Some(file) = &m.file else {
            self.err(
                Code::MissingProperty,
                b.name.span,
                format!("modal body `{name}` has no `file`"),
                "write `file = \"carbody.unv\"` (a Universal File) or `file = \"modes.csv\"` (a table)",
            );
            return;
        };
        let (path, path_span) = &file.value;
        let joined = files::name_of(self.sources, path_span.start, path);
        let read = match self.modal_files.get(&joined) {
            Some(Ok(read)) => read,
            Some(Err(why)) => {
                self.err(
                    Code::ModalFile,
                    *path_span,
                    format!("cannot read modal file `{joined}`: {why}"),
                    "a modal file is a Universal File (data sets 15 or 2411 and 55) or a table, CSV or JSON \
                     (`railvib explain E0041`)",
                );
                return;
            }
            None => return,
        };
        let Some(frame) = self.modal_frame(m) else {
            return;
        };
        let chosen = self.chosen_modes(b, read, &joined);
        let zetas = self.modal_zetas(b, read, &chosen, *path_span);
        let indices: Vec<usize> = chosen.iter().map(|&(i, _)| i).collect();
        let mapped = frame.apply_to(read, &indices);
        let mut taken = Vec::new();
        for (k, &(mi, as_name)) in chosen.iter().enumerate() {
            let mode = &mapped.modes[k];
            let dof = as_name.map_or_else(
                || format!("{name}_{}", mode.number),
                |n: &Name| n.text.clone(),
            );
            let span = as_name.map_or(*path_span, |n| n.span);
            let mm_name = modal_name("m_", &dof);
            let f_name = modal_name("f_", &dof);
            let km_name = modal_name("k_", &dof);
            let mass = mode.modal_mass.unwrap_or(1.0);
            let source = if read.modes[mi].modal_mass.is_some() {
                "from the file"
            } else {
                "of the file's mass-normalised shape"
            };
            let param = |name: &str, unit: &str, dim, doc: String, value| Param {
                name: name.to_string(),
                unit: unit.into(),
                dim: Some(dim),
                written: None,
                doc,
                value,
                span,
            };
            let number = mode.number;
            let km = Poly::param(&f_name)
                .powi(2)
                .mul(&Poly::param(&mm_name))
                .scale((2.0 * std::f64::consts::PI).powi(2));
            params.extend([
                param(
                    &mm_name,
                    "kg",
                    crate::units::Dim::MASS,
                    format!("modal mass of `{dof}`, mode {number} of `{path}` ({source})"),
                    ParamValue::Primary(mass),
                ),
                param(
                    &f_name,
                    "Hz",
                    crate::units::Dim::FREQUENCY,
                    format!("natural frequency of `{dof}`, mode {number} of `{path}`"),
                    ParamValue::Primary(mode.frequency_hz),
                ),
                param(
                    &km_name,
                    "N/m",
                    crate::units::Dim::STIFFNESS,
                    format!("modal stiffness of `{dof}`: (2 pi f)^2 m"),
                    ParamValue::Derived(km),
                ),
            ]);
            self.positive(
                &Poly::param(&mm_name),
                span,
                What::of_mode("modal mass", &dof),
                "kg",
            );
            self.positive(
                &Poly::param(&f_name),
                span,
                What::of_mode("frequency", &dof),
                "Hz",
            );
            let damping = zetas.get(k).or(zetas.first()).map(|z| {
                let root = Poly::func(
                    Func::Sqrt,
                    &Poly::param(&km_name).mul(&Poly::param(&mm_name)),
                );
                z.mul(&root).scale(2.0)
            });
            let coordinate = dofs.len();
            body.modes.push(modes.len());
            dofs.push(Dof {
                name: dof.clone(),
                body: bi,
                kind: DofKind::Mode(modes.len()),
            });
            modes.push(BendingMode {
                dof,
                coordinate,
                body: bi,
                shape: ModeShape::File(FileMode {
                    file: joined.clone(),
                    number,
                    line: Vec::new(),
                }),
                direction: Direction::Vertical,
                length: body.length.clone().unwrap_or_default(),
                modal_mass: mm_name,
                modal_stiffness: km_name,
                damping: damping.unwrap_or_default(),
            });
            taken.push((k, coordinate));
        }
        let pick = match m.pick.as_ref().map(|k| k.value.0) {
            Some(ast::PickDecl::Nearest(d)) => Pick::Nearest(d),
            Some(ast::PickDecl::Fit(k)) => Pick::Fit(k),
            None => Pick::Nearest(DEFAULT_TOLERANCE),
        };
        let modal = ModalBody {
            on_a_line: crate::modal::on_a_line(&mapped.nodes),
            modes: mapped,
            chosen: taken,
            pick,
            name: name.clone(),
        };
        self.centre_lines(&modal, modes);
        self.modal_bodies.insert(bi, modal);
    }

    /// The `frame`: the file's frame is the vehicle's, in metres, where it is not given.
    fn modal_frame(&mut self, m: &ast::ModalDecl) -> Option<Frame> {
        let mut frame = Frame::default();
        let Some(f) = &m.frame else {
            return Some(frame);
        };
        if let Some(o) = &f.value.origin {
            frame.origin = o.value;
        }
        if let Some(s) = &f.value.scale {
            frame.scale = s.value.0;
        }
        if let Some(a) = &f.value.axes {
            match parse_axes(&a.value.0) {
                Ok(axes) => frame.axes = axes,
                Err(why) => {
                    self.err(
                        Code::ModalFile,
                        a.value.1,
                        why,
                        "name the file's axis along the vehicle's x (forward), y (left) and z (up)",
                    );
                    return None;
                }
            }
        }
        Some(frame)
    }

    /// The chosen modes (index in [`Modes::modes`], `as` name), by number or below a
    /// frequency ([`Modes::every`]: the file's modes, read or not).
    fn chosen_modes<'b>(
        &mut self,
        b: &'b ast::BodyDecl,
        modes: &Modes,
        file: &str,
    ) -> Vec<(usize, Option<&'b Name>)> {
        let elastic: Vec<(i64, f64)> = modes
            .every
            .iter()
            .copied()
            .filter(|&(_, hz)| hz >= RIGID_BELOW_HZ)
            .collect();
        let listing = || {
            let shown: Vec<String> = elastic
                .iter()
                .take(12)
                .map(|(n, hz)| format!("{n} ({hz:.3} Hz)"))
                .collect();
            let more = if elastic.len() > 12 { ", .." } else { "" };
            format!("the file's elastic modes: {}{more}", shown.join(", "))
        };
        let read = |number: i64| modes.modes.iter().position(|m| m.number == number);
        let Some(selection) = &b.modal.modes else {
            self.err(
                Code::MissingProperty,
                b.name.span,
                format!("modal body `{}` has no `modes`", b.name.text),
                format!(
                    "write `modes = N, ..` (the file's numbers) or `modes = frequency < F Hz`; {}",
                    listing()
                ),
            );
            return Vec::new();
        };
        match &selection.value {
            ast::ModeSelection::Listed(list) => {
                let mut out: Vec<(usize, Option<&Name>)> = Vec::new();
                for c in list {
                    let Some(&(_, hz)) = modes.every.iter().find(|(n, _)| *n == c.number) else {
                        self.err(
                            Code::ModalFile,
                            c.span,
                            format!("`{file}` has no mode {}", c.number),
                            listing(),
                        );
                        continue;
                    };
                    if hz < RIGID_BELOW_HZ {
                        self.err(
                            Code::ModalFile,
                            c.span,
                            format!(
                                "mode {} of `{file}` is a rigid-body mode ({hz:.2e} Hz)",
                                c.number
                            ),
                            format!(
                                "the body's own coordinates carry its rigid motion; {}",
                                listing()
                            ),
                        );
                        continue;
                    }
                    let Some(i) = read(c.number) else { continue };
                    if out.iter().any(|&(j, _)| j == i) {
                        self.err(
                            Code::ModalFile,
                            c.span,
                            format!("mode {} chosen twice", c.number),
                            "name each mode once",
                        );
                        continue;
                    }
                    out.push((i, c.name.as_ref()));
                }
                out
            }
            ast::ModeSelection::Below(hz, span) => {
                let out: Vec<_> = elastic
                    .iter()
                    .filter(|&&(_, f)| f < *hz)
                    .filter_map(|&(n, _)| read(n))
                    .map(|i| (i, None))
                    .collect();
                if out.is_empty() {
                    self.err(
                        Code::ModalFile,
                        *span,
                        format!("`{file}` has no elastic mode below {hz} Hz"),
                        listing(),
                    );
                }
                out
            }
        }
    }

    /// The damping ratio of each chosen mode: `zeta` (one for all, or one each), else the
    /// file's.
    fn modal_zetas(
        &mut self,
        b: &ast::BodyDecl,
        modes: &Modes,
        chosen: &[(usize, Option<&Name>)],
        file_span: Span,
    ) -> Vec<Poly> {
        let Some(z) = &b.modal.zeta else {
            let from_file: Vec<f64> = chosen
                .iter()
                .map(|&(i, _)| modes.modes[i].damping_ratio)
                .collect();
            if !from_file.iter().all(|&z| z > 0.0) || chosen.is_empty() {
                if !chosen.is_empty() {
                    self.err(
                        Code::MissingProperty,
                        file_span,
                        format!("modal body `{}` has no `zeta`, nor does its file", b.name.text),
                        "write `zeta = 0.02` (every mode) or `zeta = 0.02, 0.03, ..` (one per mode)",
                    );
                }
                return Vec::new();
            }
            return from_file.into_iter().map(Poly::constant).collect();
        };
        if z.value.len() != 1 && z.value.len() != chosen.len() {
            self.err(
                Code::ConflictingProperties,
                z.key,
                format!(
                    "{} damping ratios for {} modes",
                    z.value.len(),
                    chosen.len()
                ),
                "give one ratio for every mode, or one per mode in the order of `modes`",
            );
            return Vec::new();
        }
        let mut out = Vec::new();
        for e in &z.value {
            let Some(p) = self.poly(e) else { continue };
            self.non_negative(&p, e.span, What::of("damping ratio", &b.name.text), "");
            out.push(p);
        }
        out
    }
}
