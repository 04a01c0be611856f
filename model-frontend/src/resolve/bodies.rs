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
        let inertia = self.body_inertia(b);
        let length = self.body_length(b);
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
        self.body_modes(bi, b, &mut body, dofs, modes, params);
        if body.bounce.is_none() && body.pitch.is_none() && body.modes.is_empty() {
            self.err(
                Code::NoCoordinate,
                b.name.span,
                format!("body `{name}` has no coordinate"),
                "give it `bounce NAME` and/or `pitch NAME`",
            );
        }
        body
    }

    /// The pitch inertia: required with a pitch coordinate, refused without one.
    fn body_inertia(&mut self, b: &ast::BodyDecl) -> Option<Poly> {
        let name = &b.name.text;
        match (&b.inertia, &b.pitch) {
            (Some(k), Some(_)) => {
                let p = self.poly(&k.value).unwrap_or_default();
                self.positive(&p, k.value.span, What::of("pitch inertia", name), "kg m^2");
                Some(p)
            }
            (None, Some(pitch)) => {
                self.err(
                    Code::MissingProperty,
                    pitch.span,
                    format!("`{name}` has a pitch coordinate but no `inertia`"),
                    "write `inertia = EXPR` (kg m^2)",
                );
                None
            }
            (Some(k), None) => {
                self.err(
                    Code::ConflictingProperties,
                    k.key,
                    format!("`{name}` has an `inertia` but no pitch coordinate"),
                    "add `pitch NAME`, or remove the inertia",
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
            (BodyKind::Rigid, Some(k)) => {
                let l = self.poly(&k.value);
                if let Some(l) = &l {
                    self.positive(l, k.value.span, What::of("length", name), "m");
                }
                l
            }
            (BodyKind::Rigid, None) => None,
        }
    }
}
