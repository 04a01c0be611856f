//! Bodies: coordinates, masses, lengths and bending modes.

use super::*;

impl Resolver<'_> {
    pub(super) fn body(
        &mut self,
        bi: usize,
        b: &ast::BodyDecl,
        dofs: &mut Vec<Dof>,
        modes: &mut Vec<BendingMode>,
        params: &mut Vec<Param>,
    ) -> Body {
        let name = &b.name.text;
        let mass = self
            .required(&b.mass, &b.name, "mass", "write `mass = EXPR` (kg)")
            .unwrap_or_default();
        if let Some(k) = &b.mass {
            self.positive(&mass, k.value.span, format!("mass of `{name}`"), "kg");
        }
        let at = match &b.at {
            Some(k) => self.poly(&k.value).unwrap_or_default(),
            None => Poly::zero(),
        };
        let inertia = match (&b.inertia, &b.pitch) {
            (Some(k), Some(_)) => {
                let p = self.poly(&k.value).unwrap_or_default();
                self.positive(
                    &p,
                    k.value.span,
                    format!("pitch inertia of `{name}`"),
                    "kg m^2",
                );
                Some(p)
            }
            (None, Some(pitch)) => {
                self.err(
                    pitch.span,
                    format!("`{name}` has a pitch coordinate but no `inertia`"),
                    "write `inertia = EXPR` (kg m^2)",
                );
                None
            }
            (Some(k), None) => {
                self.err(
                    k.key,
                    format!("`{name}` has an `inertia` but no pitch coordinate"),
                    "add `pitch NAME`, or remove the inertia",
                );
                None
            }
            (None, None) => None,
        };
        let length = match (b.kind, &b.length) {
            (BodyKind::Beam, _) => {
                let l = self.required(
                    &b.length,
                    &b.name,
                    "length",
                    "a beam needs `length = EXPR` (m)",
                );
                if let (Some(l), Some(k)) = (&l, &b.length) {
                    self.positive(l, k.value.span, format!("length of `{name}`"), "m");
                }
                l
            }
            // Optional for a rigid body: where it can be observed (points must lie on it).
            (BodyKind::Rigid, Some(k)) => {
                let l = self.poly(&k.value);
                if let Some(l) = &l {
                    self.positive(l, k.value.span, format!("length of `{name}`"), "m");
                }
                l
            }
            (BodyKind::Rigid, None) => None,
        };
        let mut body = Body {
            name: name.clone(),
            kind: b.kind,
            mass: mass.clone(),
            inertia,
            at,
            length: length.clone(),
            bounce: None,
            pitch: None,
            modes: Vec::new(),
        };
        if let Some(n) = &b.bounce {
            body.bounce = Some(dofs.len());
            dofs.push(Dof {
                name: n.text.clone(),
                body: bi,
                kind: DofKind::Bounce,
            });
        }
        if let Some(n) = &b.pitch {
            body.pitch = Some(dofs.len());
            dofs.push(Dof {
                name: n.text.clone(),
                body: bi,
                kind: DofKind::Pitch,
            });
        }
        if b.kind == BodyKind::Rigid && !b.modes.is_empty() {
            let m = &b.modes[0];
            self.err(
                m.dof.span,
                format!("rigid body `{name}` has a bending mode"),
                format!("only beams bend: write `body {name}: beam {{ .. }}`"),
            );
        }
        if b.kind == BodyKind::Beam && b.modes.is_empty() {
            self.err(
                b.name.span,
                format!("beam `{name}` has no bending mode"),
                "add `mode NAME { order = 1 frequency = EXPR damping = EXPR }`, or make it `rigid`",
            );
        }
        let mut orders_seen: HashMap<u32, Span> = HashMap::new();
        for (k, m) in b.modes.iter().enumerate() {
            if b.kind != BodyKind::Beam {
                break;
            }
            let (order, order_span) = m
                .order
                .as_ref()
                .map_or((k as u32 + 1, m.dof.span), |o| o.value);
            if let Some(&first) = orders_seen.get(&order) {
                let line = self.line_of(first);
                self.err(
                    order_span,
                    format!("mode order {order} of `{name}` given twice"),
                    format!("already used on line {line}; each mode of a beam has its own order"),
                );
            }
            orders_seen.insert(order, order_span);
            let Some(shape) = FreeFreeMode::new(order) else {
                self.err(
                    order_span,
                    format!("mode order {order} is not supported"),
                    "orders 1 to 30 are supported",
                );
                continue;
            };
            let l = length.clone().unwrap_or_default();
            let mm_name = m
                .modal_mass
                .as_ref()
                .map_or(format!("m_{}", m.dof.text), |n| n.text.clone());
            let km_name = m
                .modal_stiffness
                .as_ref()
                .map_or(format!("k_{}", m.dof.text), |n| n.text.clone());
            let mm = mass.scale(shape.mass_ratio);
            let km = match (&m.frequency, &m.ei) {
                (Some(f), None) => {
                    let f = self.poly(&f.value);
                    if let (Some(fp), Some(k)) = (&f, &m.frequency) {
                        self.positive(
                            fp,
                            k.value.span,
                            format!("frequency of mode `{}`", m.dof.text),
                            "Hz",
                        );
                    }
                    f.map(|f| {
                        f.powi(2)
                            .mul(&Poly::param(&mm_name))
                            .scale((2.0 * std::f64::consts::PI).powi(2))
                    })
                }
                (None, Some(ei)) => {
                    let e = self.poly(&ei.value);
                    if let Some(e) = &e {
                        self.positive(
                            e,
                            ei.value.span,
                            format!("EI of mode `{}`", m.dof.text),
                            "N m^2",
                        );
                    }
                    e.map(|e| {
                        e.mul(&l.powi(-3))
                            .scale(shape.lambda.powi(4) * shape.mass_ratio)
                    })
                }
                (Some(_), Some(ei)) => {
                    self.err(ei.key, format!("mode `{}` has both `frequency` and `ei`", m.dof.text), "give one: the free beam's bending frequency (Hz) or its bending stiffness EI (N m^2)");
                    None
                }
                (None, None) => {
                    self.err(
                        m.dof.span,
                        format!("mode `{}` has no `frequency` or `ei`", m.dof.text),
                        "write `frequency = EXPR` (Hz) or `ei = EXPR` (N m^2)",
                    );
                    None
                }
            };
            let damping = match (&m.damping, &m.zeta) {
                (Some(c), None) => {
                    let c = self.poly(&c.value);
                    if let (Some(cp), Some(k)) = (&c, &m.damping) {
                        self.checks.push(Check {
                            poly: cp.clone(),
                            span: k.value.span,
                            what: format!("damping of mode `{}`", m.dof.text),
                            unit: "N s/m",
                            allow_zero: true,
                        });
                    }
                    c
                }
                (None, Some(z)) => self.poly(&z.value).map(|z| {
                    let root = Poly::func(
                        Func::Sqrt,
                        &Poly::param(&km_name).mul(&Poly::param(&mm_name)),
                    );
                    z.mul(&root).scale(2.0)
                }),
                (Some(_), Some(z)) => {
                    self.err(
                        z.key,
                        format!("mode `{}` has both `damping` and `zeta`", m.dof.text),
                        "give one: the modal damping (N s/m) or the modal damping ratio",
                    );
                    None
                }
                (None, None) => {
                    self.err(
                        m.dof.span,
                        format!("mode `{}` has no `damping` or `zeta`", m.dof.text),
                        "write `damping = EXPR` (N s/m) or `zeta = EXPR`",
                    );
                    None
                }
            };
            let doc_dof = &m.dof.text;
            params.push(Param {
                name: mm_name.clone(),
                unit: "kg".into(),
                doc: format!("modal mass of `{doc_dof}` (rho int X^2 dx)"),
                value: ParamValue::Derived(mm),
                span: m.modal_mass.as_ref().map_or(m.dof.span, |n| n.span),
            });
            params.push(Param {
                name: km_name.clone(),
                unit: "N/m".into(),
                doc: format!("modal stiffness of `{doc_dof}`"),
                value: ParamValue::Derived(km.unwrap_or_default()),
                span: m.modal_stiffness.as_ref().map_or(m.dof.span, |n| n.span),
            });
            let mi = modes.len();
            body.modes.push(mi);
            let coordinate = dofs.len();
            dofs.push(Dof {
                name: m.dof.text.clone(),
                body: bi,
                kind: DofKind::Mode(mi),
            });
            modes.push(BendingMode {
                dof: m.dof.text.clone(),
                coordinate,
                body: bi,
                shape,
                length: l,
                modal_mass: mm_name,
                modal_stiffness: km_name,
                damping: damping.unwrap_or_default(),
            });
        }
        if body.bounce.is_none() && body.pitch.is_none() && body.modes.is_empty() {
            self.err(
                b.name.span,
                format!("body `{name}` has no coordinate"),
                "give it `bounce NAME` and/or `pitch NAME`",
            );
        }
        body
    }
}
