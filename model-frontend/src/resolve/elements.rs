//! Elements: their ends, deflection rows and coefficients.

use super::*;

/// What an element can attach to, resolved before the elements.
pub(super) struct Scene<'a> {
    /// Bodies and inputs by name.
    pub nodes: &'a HashMap<String, Node>,
    /// The bodies.
    pub bodies: &'a [Body],
    /// The bending modes.
    pub modes: &'a [BendingMode],
    /// The inputs.
    pub inputs: &'a [Input],
    /// Number of coordinates.
    pub n: usize,
}

impl Resolver<'_> {
    /// The elements, and every body attached to one.
    pub(super) fn elements(&mut self, items: &Items, scene: &Scene) -> Vec<Element> {
        let mut attached = vec![false; scene.bodies.len()];
        let mut elements = Vec::new();
        for e in &items.elements {
            if let Some(el) = self.element(e, scene, &mut attached) {
                elements.push(el);
            }
        }
        for (i, b) in items.bodies.iter().enumerate() {
            if !attached[i] {
                self.err(
                    b.name.span,
                    format!("body `{}` is attached to no element", b.name.text),
                    "its stiffness matrix would be singular: connect it with a vertical, longitudinal or rotational element",
                );
            }
        }
        elements
    }

    /// One element: its position and coefficients, its ends, its deflection rows.
    fn element(
        &mut self,
        e: &ast::ElementDecl,
        scene: &Scene,
        attached: &mut [bool],
    ) -> Option<Element> {
        let (at, k, c) = self.element_coefficients(e);
        let ends = self.element_ends(e, scene, attached)?;
        let Some(between) = &e.between else {
            return None;
        };
        let (ea, eb) = &between.value;
        let heights: Vec<Option<Poly>> = [ea, eb]
            .iter()
            .map(|end| end.height.as_ref().and_then(|h| self.poly(h)))
            .collect();
        let (at, k, c) = (at?, k?, c?);
        let (a, b) = self.element_rows(e, scene, &ends, &heights, &at)?;
        Some(Element {
            name: e.name.text.clone(),
            kind: e.kind,
            a,
            b,
            stiffness: k,
            damping: c,
        })
    }

    /// Position, stiffness and damping, with their sign checks.
    fn element_coefficients(
        &mut self,
        e: &ast::ElementDecl,
    ) -> (Option<Poly>, Option<Poly>, Option<Poly>) {
        let (k_unit, c_unit) = match e.kind {
            ElementKind::Rotational => ("N m/rad", "N m s/rad"),
            _ => ("N/m", "N s/m"),
        };
        let at = self.required(
            &e.at,
            &e.name,
            "at",
            "write `at = EXPR`: the element's longitudinal position (m)",
        );
        let k = self.required(
            &e.stiffness,
            &e.name,
            "stiffness",
            "write `stiffness = EXPR`",
        );
        if let (Some(kp), Some(key)) = (&k, &e.stiffness) {
            self.checks.push(Check {
                poly: kp.clone(),
                span: key.value.span,
                what: format!("stiffness of `{}`", e.name.text),
                unit: k_unit,
                allow_zero: true,
            });
        }
        let c = match &e.damping {
            Some(d) => {
                let c = self.poly(&d.value);
                if let Some(cp) = &c {
                    self.checks.push(Check {
                        poly: cp.clone(),
                        span: d.value.span,
                        what: format!("damping of `{}`", e.name.text),
                        unit: c_unit,
                        allow_zero: true,
                    });
                }
                c
            }
            None => Some(Poly::zero()),
        };
        (at, k, c)
    }

    /// The two ends: each a body or (for a vertical element) an input, never the same twice,
    /// never two inputs. Marks the bodies named as attached.
    fn element_ends(
        &mut self,
        e: &ast::ElementDecl,
        scene: &Scene,
        attached: &mut [bool],
    ) -> Option<Vec<Option<Node>>> {
        let kind_name = match e.kind {
            ElementKind::Vertical => "vertical",
            ElementKind::Longitudinal => "longitudinal",
            ElementKind::Rotational => "rotational",
        };
        let Some(between) = &e.between else {
            self.err(
                e.name.span,
                format!("element `{}` has no `between`", e.name.text),
                "write `between BODY and BODY_OR_INPUT`",
            );
            return None;
        };
        let (ea, eb) = &between.value;
        let valid = || {
            let names: Vec<&String> = scene
                .bodies
                .iter()
                .map(|b| &b.name)
                .chain(scene.inputs.iter().map(|i| &i.name))
                .collect();
            format!("bodies and inputs are: {}", list(names))
        };
        for end in [ea, eb] {
            // A body named by an element is not reported as unattached, even if the element
            // is rejected: the element's own error is the one to fix.
            if let Some(Node::Body(i)) = scene.nodes.get(&end.name.text) {
                attached[*i] = true;
            }
        }
        let mut ends = Vec::new();
        for end in [ea, eb] {
            match scene.nodes.get(&end.name.text) {
                Some(Node::Body(i)) => ends.push(Some(Node::Body(*i))),
                Some(Node::Input(i)) => {
                    if e.kind != ElementKind::Vertical {
                        self.err(end.name.span, format!("a {kind_name} element cannot attach to input `{}`", end.name.text), "track inputs move vertically only: attach it to a body, or make it `vertical`");
                        ends.push(None);
                    } else {
                        ends.push(Some(Node::Input(*i)));
                    }
                }
                None => {
                    self.err(
                        end.name.span,
                        format!("unknown body or input `{}`", end.name.text),
                        valid(),
                    );
                    ends.push(None);
                }
            }
            if let Some(h) = &end.height {
                if e.kind != ElementKind::Longitudinal {
                    self.err(
                        h.span,
                        format!("`height` on a {kind_name} element"),
                        "elevations matter only for `longitudinal` elements: remove it",
                    );
                }
            }
        }
        if ea.name.text == eb.name.text {
            self.err(
                eb.name.span,
                format!(
                    "element `{}` joins `{}` to itself",
                    e.name.text, ea.name.text
                ),
                "an element connects two different bodies, or a body and an input",
            );
            return None;
        }
        if let (Some(Node::Input(_)), Some(Node::Input(_))) = (&ends[0], &ends[1]) {
            self.err(
                e.name.span,
                format!("element `{}` joins two inputs", e.name.text),
                "one end must be a body",
            );
            return None;
        }
        Some(ends)
    }

    /// The deflection rows: `a` over the coordinates, `b` over the inputs.
    fn element_rows(
        &mut self,
        e: &ast::ElementDecl,
        scene: &Scene,
        ends: &[Option<Node>],
        heights: &[Option<Poly>],
        at: &Poly,
    ) -> Option<(Vec<Poly>, Vec<Poly>)> {
        let mut a = vec![Poly::zero(); scene.n];
        let mut b = vec![Poly::zero(); scene.inputs.len()];
        for (side, node) in ends.iter().enumerate() {
            let sign = if side == 0 { 1.0 } else { -1.0 };
            match node {
                Some(Node::Body(bi)) => {
                    let body = &scene.bodies[*bi];
                    let local = at.sub(&body.at);
                    if body.length.is_some() {
                        let span = e.at.as_ref().map_or(e.name.span, |k| k.value.span);
                        self.beam_points.push((*bi, local.clone(), span));
                    }
                    match e.kind {
                        ElementKind::Vertical => {
                            add_vertical(&mut a, body, scene.modes, &local, sign)
                        }
                        ElementKind::Longitudinal => {
                            let h = heights[side].clone().unwrap_or_default();
                            add_slope(&mut a, body, scene.modes, &local, &h.scale(-sign));
                        }
                        ElementKind::Rotational => {
                            add_slope(&mut a, body, scene.modes, &local, &Poly::constant(sign))
                        }
                    }
                }
                Some(Node::Input(ii)) => b[*ii] = b[*ii].add(&Poly::constant(sign)),
                None => return None,
            }
        }
        Some((a, b))
    }
}
