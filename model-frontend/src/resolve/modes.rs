//! The bending modes of a beam: orders, modal mass and stiffness (from the free beam's
//! frequency or its EI), modal damping, and their coordinates.

use super::*;

impl Resolver<'_> {
    /// Checks that only beams bend and that a beam has a mode, then resolves each mode.
    pub(super) fn body_modes(
        &mut self,
        bi: usize,
        b: &ast::BodyDecl,
        body: &mut Body,
        dofs: &mut Vec<Dof>,
        modes: &mut Vec<BendingMode>,
        params: &mut Vec<Param>,
    ) {
        let name = &b.name.text;
        if b.kind == BodyKind::Modal && b.modes.is_empty() {
            self.modal_modes(bi, b, body, dofs, modes, params);
            return;
        }
        if !b.kind.bends() && !b.modes.is_empty() {
            let m = &b.modes[0];
            self.err(
                Code::BendingMode,
                m.dof.span,
                format!("rigid body `{name}` has a bending mode"),
                format!("only beams bend: write `body {name}: beam {{ .. }}`"),
            );
        }
        if b.kind.bends() && b.modes.is_empty() {
            self.err(
                Code::BendingMode,
                b.name.span,
                format!("beam `{name}` has no bending mode"),
                "add `mode NAME { order = 1 frequency = EXPR damping = EXPR }`, or make it `rigid`",
            );
        }
        // Orders are per direction: a vertical and a lateral first mode are two modes.
        let mut orders_seen: HashMap<(Direction, u32), Span> = HashMap::new();
        for (k, m) in b.modes.iter().enumerate() {
            if !b.kind.bends() {
                break;
            }
            let (order, order_span) = m
                .order
                .as_ref()
                .map_or((k as u32 + 1, m.dof.span), |o| o.value);
            let direction = m
                .direction
                .as_ref()
                .map_or(Direction::Vertical, |d| d.value.0);
            if let Some(&first) = orders_seen.get(&(direction, order)) {
                let place = self.place_of(first, order_span);
                self.err(
                    Code::ModeOrder,
                    order_span,
                    format!(
                        "{} mode order {order} of `{name}` given twice",
                        direction.keyword()
                    ),
                    format!(
                        "already used on {place}; each mode of a beam in a direction has its \
                         own order"
                    ),
                );
            }
            orders_seen.insert((direction, order), order_span);
            let Some(shape) = FreeFreeMode::new(order) else {
                self.err(
                    Code::ModeOrder,
                    order_span,
                    format!("mode order {order} is not supported"),
                    "orders 1 to 30 are supported",
                );
                continue;
            };
            let target = ModeTarget {
                body: bi,
                mass: &body.mass,
                length: body.length.clone().unwrap_or_default(),
            };
            let (mode, new_params) = self.mode(m, shape, &target, dofs.len());
            body.modes.push(modes.len());
            dofs.push(Dof {
                name: m.dof.text.clone(),
                body: bi,
                kind: DofKind::Mode(modes.len()),
            });
            modes.push(mode);
            params.extend(new_params);
        }
    }

    /// One mode: its modal mass and stiffness as derived parameters, its damping.
    fn mode(
        &mut self,
        m: &ast::ModeDecl,
        shape: FreeFreeMode,
        target: &ModeTarget,
        coordinate: usize,
    ) -> (BendingMode, [Param; 2]) {
        let l = target.length.clone();
        let mm_name = m
            .modal_mass
            .as_ref()
            .map_or_else(|| modal_name("m_", &m.dof.text), |n| n.text.clone());
        let km_name = m
            .modal_stiffness
            .as_ref()
            .map_or_else(|| modal_name("k_", &m.dof.text), |n| n.text.clone());
        let mm = target.mass.scale(shape.mass_ratio);
        let km = self.mode_stiffness(m, &shape, &l, &mm_name);
        let damping = self.mode_damping(m, &km_name, &mm_name);
        let doc_dof = &m.dof.text;
        let params = [
            Param {
                name: mm_name.clone(),
                unit: "kg".into(),
                dim: Some(crate::units::Dim::MASS),
                written: None,
                doc: format!("modal mass of `{doc_dof}` (rho int X^2 dx)"),
                value: ParamValue::Derived(mm),
                span: m.modal_mass.as_ref().map_or(m.dof.span, |n| n.span),
            },
            Param {
                name: km_name.clone(),
                unit: "N/m".into(),
                dim: Some(crate::units::Dim::STIFFNESS),
                written: None,
                doc: format!("modal stiffness of `{doc_dof}`"),
                value: ParamValue::Derived(km.unwrap_or_default()),
                span: m.modal_stiffness.as_ref().map_or(m.dof.span, |n| n.span),
            },
        ];
        let mode = BendingMode {
            dof: m.dof.text.clone(),
            coordinate,
            body: target.body,
            shape: ModeShape::Beam(shape),
            direction: m.direction.as_ref().map(|k| k.value.0).unwrap_or_default(),
            length: l,
            modal_mass: mm_name,
            modal_stiffness: km_name,
            damping: damping.unwrap_or_default(),
        };
        (mode, params)
    }

    /// The modal stiffness `(2 pi f)^2 m_r` from the free beam's frequency, or
    /// `lambda^4 EI / L^3` times the mass ratio from its bending stiffness.
    fn mode_stiffness(
        &mut self,
        m: &ast::ModeDecl,
        shape: &FreeFreeMode,
        l: &Poly,
        mm_name: &str,
    ) -> Option<Poly> {
        match (&m.frequency, &m.ei) {
            (Some(f), None) => {
                let f = self.poly(&f.value);
                if let (Some(fp), Some(k)) = (&f, &m.frequency) {
                    self.positive(
                        fp,
                        k.value.span,
                        What::of_mode("frequency", &m.dof.text),
                        "Hz",
                    );
                }
                f.map(|f| {
                    f.powi(2)
                        .mul(&Poly::param(mm_name))
                        .scale((2.0 * std::f64::consts::PI).powi(2))
                })
            }
            (None, Some(ei)) => {
                let e = self.poly(&ei.value);
                if let Some(e) = &e {
                    self.positive(e, ei.value.span, What::of_mode("EI", &m.dof.text), "N m^2");
                }
                e.map(|e| {
                    e.mul(&l.powi(-3))
                        .scale(shape.lambda.powi(4) * shape.mass_ratio)
                })
            }
            (Some(_), Some(ei)) => {
                self.err(Code::ConflictingProperties, ei.key, format!("mode `{}` has both `frequency` and `ei`", m.dof.text), "give one: the free beam's bending frequency (Hz) or its bending stiffness EI (N m^2)");
                None
            }
            (None, None) => {
                self.err(
                    Code::MissingProperty,
                    m.dof.span,
                    format!("mode `{}` has no `frequency` or `ei`", m.dof.text),
                    "write `frequency = EXPR` (Hz) or `ei = EXPR` (N m^2)",
                );
                None
            }
        }
    }

    /// The modal damping, given or from the ratio `2 zeta sqrt(k_r m_r)`.
    fn mode_damping(&mut self, m: &ast::ModeDecl, km_name: &str, mm_name: &str) -> Option<Poly> {
        match (&m.damping, &m.zeta) {
            (Some(c), None) => {
                let c = self.poly(&c.value);
                if let (Some(cp), Some(k)) = (&c, &m.damping) {
                    self.checks.push(Check {
                        poly: cp.clone(),
                        span: k.value.span,
                        what: What::of_mode("damping", &m.dof.text),
                        unit: "N s/m",
                        allow_zero: true,
                    });
                }
                c
            }
            (None, Some(key)) => {
                let z = self.poly(&key.value)?;
                self.checks.push(Check {
                    poly: z.clone(),
                    span: key.value.span,
                    what: What::of_mode("damping ratio", &m.dof.text),
                    unit: "",
                    allow_zero: true,
                });
                let root = Poly::func(Func::Sqrt, &Poly::param(km_name).mul(&Poly::param(mm_name)));
                Some(z.mul(&root).scale(2.0))
            }
            (Some(_), Some(z)) => {
                self.err(
                    Code::ConflictingProperties,
                    z.key,
                    format!("mode `{}` has both `damping` and `zeta`", m.dof.text),
                    "give one: the modal damping (N s/m) or the modal damping ratio",
                );
                None
            }
            (None, None) => {
                self.err(
                    Code::MissingProperty,
                    m.dof.span,
                    format!("mode `{}` has no `damping` or `zeta`", m.dof.text),
                    "write `damping = EXPR` (N s/m) or `zeta = EXPR`",
                );
                None
            }
        }
    }
}

/// The beam a mode belongs to.
struct ModeTarget<'a> {
    body: usize,
    mass: &'a Poly,
    length: Poly,
}
