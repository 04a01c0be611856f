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
            .required(&b.mass, &b.name, BodyKey::Mass, "write `mass = EXPR` (kg)")
            .unwrap_or_default();
        if let Some(k) = &b.mass {
            self.positive(&mass, k.value.span, What::of("mass", name), "kg");
        }
        let at = match &b.at {
            Some(k) => self.poly(&k.value).unwrap_or_default(),
            None => Poly::zero(),
        };
        let inertia = self.body_inertia(b, &b.inertia, &b.pitch, Axis::Pitch);
        let roll_inertia = self.body_inertia(b, &b.roll_inertia, &b.roll, Axis::Roll);
        let yaw_inertia = self.body_inertia(b, &b.yaw_inertia, &b.yaw, Axis::Yaw);
        let length = self.body_length(b);
        self.modal_keys_only_on_modal_bodies(b);
        let mut body = Body {
            name: name.clone(),
            kind: b.kind,
            mass: mass.clone(),
            inertia,
            at,
            length: length.clone(),
            bounce: None,
            pitch: None,
            lateral: None,
            roll: None,
            yaw: None,
            roll_inertia,
            yaw_inertia,
            modes: Vec::new(),
            on: None,
        };
        // Coordinates in a fixed order: bounce, pitch, then lateral, roll, yaw, then modes
        // (a vertical-only body's order is unchanged).
        let rigid = [
            (&b.bounce, &mut body.bounce, DofKind::Bounce),
            (&b.pitch, &mut body.pitch, DofKind::Pitch),
            (&b.lateral, &mut body.lateral, DofKind::Lateral),
            (&b.roll, &mut body.roll, DofKind::Roll),
            (&b.yaw, &mut body.yaw, DofKind::Yaw),
        ];
        for (declared, index, kind) in rigid {
            if let Some(n) = declared {
                *index = Some(dofs.len());
                dofs.push(Dof {
                    name: n.text.clone(),
                    body: bi,
                    kind,
                });
            }
        }
        self.body_modes(bi, b, &mut body, dofs, modes, params);
        let rigid = [body.bounce, body.pitch, body.lateral, body.roll, body.yaw];
        if rigid.iter().all(Option::is_none) && body.modes.is_empty() {
            self.err(
                Code::NoCoordinate,
                b.name.span,
                format!("body `{name}` has no coordinate"),
                "give it `bounce NAME` and/or `pitch NAME`",
            );
        }
        body
    }

    /// A rigid body, beam or wheelset with a modal body's key: an error at the key.
    fn modal_keys_only_on_modal_bodies(&mut self, b: &ast::BodyDecl) {
        if b.kind == BodyKind::Modal {
            return;
        }
        let m = &b.modal;
        let keys = [
            (BodyKey::File, m.file.as_ref().map(|k| k.key)),
            (BodyKey::Modes, m.modes.as_ref().map(|k| k.key)),
            (BodyKey::Zeta, m.zeta.as_ref().map(|k| k.key)),
            (BodyKey::Frame, m.frame.as_ref().map(|k| k.key)),
            (BodyKey::Pick, m.pick.as_ref().map(|k| k.key)),
        ];
        for (key, span) in keys {
            if let Some(span) = span {
                self.err(
                    Code::ConflictingProperties,
                    span,
                    format!(
                        "`{}` is a {} body: `{}` is a modal body's key",
                        b.name.text,
                        b.kind.keyword(),
                        key.keyword()
                    ),
                    format!(
                        "write `body {}: modal {{ .. }}` to read its modes from a file",
                        b.name.text
                    ),
                );
            }
        }
    }

    /// The inertia about `axis` (`inertia` for pitch, `roll_inertia`, `yaw_inertia`):
    /// required with that axis' coordinate, refused without one.
    fn body_inertia(
        &mut self,
        b: &ast::BodyDecl,
        inertia: &Option<ast::Keyed<Expr>>,
        coordinate: &Option<Name>,
        axis: Axis,
    ) -> Option<Poly> {
        let name = &b.name.text;
        let (key, quantity, word) = match axis {
            Axis::Pitch => (BodyKey::Inertia, "pitch inertia", "pitch"),
            Axis::Roll => (BodyKey::RollInertia, "roll inertia", "roll"),
            Axis::Yaw => (BodyKey::YawInertia, "yaw inertia", "yaw"),
        };
        let key = key.keyword();
        match (inertia, coordinate) {
            (Some(k), Some(_)) => {
                let p = self.poly(&k.value).unwrap_or_default();
                self.positive(&p, k.value.span, What::of(quantity, name), "kg m^2");
                Some(p)
            }
            (None, Some(c)) => {
                self.err(
                    Code::MissingProperty,
                    c.span,
                    format!("`{name}` has a {word} coordinate but no `{key}`"),
                    format!("write `{key} = EXPR` (kg m^2)"),
                );
                None
            }
            (Some(k), None) => {
                self.err(
                    Code::ConflictingProperties,
                    k.key,
                    format!("`{name}` has an `{key}` but no {word} coordinate"),
                    format!("add `{word} NAME`, or remove the {}", key.replace('_', " ")),
                );
                None
            }
            (None, None) => None,
        }
    }

    /// The length: required for a beam, optional for a rigid body (where it can be observed).
    fn body_length(&mut self, b: &ast::BodyDecl) -> Option<Poly> {
        let name = &b.name.text;
        match (b.kind, &b.length) {
            (BodyKind::Beam, _) => {
                let l = self.required(
                    &b.length,
                    &b.name,
                    BodyKey::Length,
                    "a beam needs `length = EXPR` (m)",
                );
                if let (Some(l), Some(k)) = (&l, &b.length) {
                    self.positive(l, k.value.span, What::of("length", name), "m");
                }
                l
            }
            // Optional for a rigid body: where it can be observed (points must lie on it).
            (BodyKind::Rigid | BodyKind::Wheelset | BodyKind::Modal, Some(k)) => {
                let l = self.poly(&k.value);
                if let Some(l) = &l {
                    self.positive(l, k.value.span, What::of("length", name), "m");
                }
                l
            }
            (BodyKind::Rigid | BodyKind::Wheelset | BodyKind::Modal, None) => None,
        }
    }
}
