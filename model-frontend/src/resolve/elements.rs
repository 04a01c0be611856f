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
        let before = self.errors.len();
        for e in &items.elements {
            if let Some(el) = self.element(e, scene, &mut attached) {
                elements.push(el);
            }
        }
        // An element without `between`, or with an end that names no body, attaches to
        // bodies unknown: saying that a body is attached to none would only repeat that error.
        let ends_known = items.elements.iter().all(|e| e.between.is_some())
            && !self.errors[before..]
                .iter()
                .any(|d| d.code == Code::UnknownBody);
        for (i, b) in items.bodies.iter().enumerate() {
            // A wheelset is held by its contact with the rails.
            if ends_known && !attached[i] && b.kind != BodyKind::Wheelset {
                self.err(
                    Code::Unattached,
                    b.name.span,
                    format!("body `{}` is attached to no element", b.name.text),
                    format!(
                        "its stiffness matrix would be singular: connect it with a {} element",
                        either(ElementKind::ALL.map(ElementKind::keyword), false)
                    ),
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
        let (k, c) = self.element_coefficients(e);
        let series = self.series_stiffness(e);
        let inertance = self.inertance(e);
        let ends = self.element_ends(e, scene, attached)?;
        let Some(between) = &e.between else {
            return None;
        };
        let (ea, eb) = &between.value;
        let heights: Vec<Option<Poly>> = [ea, eb]
            .iter()
            .map(|end| end.height.as_ref().and_then(|h| self.poly(h)))
            .collect();
        let sides: Vec<Option<Poly>> = [ea, eb]
            .iter()
            .map(|end| end.side.as_ref().and_then(|s| self.poly(s)))
            .collect();
        let about = self.element_axis(e);
        let positions = self.end_positions(e, &ends, scene.bodies);
        let (positions, k, c, series, inertance) = (positions?, k?, c?, series?, inertance?);
        let placed = Placed {
            positions: &positions,
            sides: &sides,
            heights: &heights,
            about,
        };
        let (a, b) = self.element_rows(e, scene, &ends, &placed)?;
        if let [Some(Node::Body(x)), Some(Node::Body(y))] = ends.as_slice() {
            let body = &scene.bodies[*x];
            let rigid = [body.bounce, body.pitch, body.lateral, body.roll, body.yaw];
            if x == y && rigid.iter().flatten().any(|&i| !a[i].is_zero()) {
                self.err(
                    Code::ElementEnds,
                    e.name.span,
                    format!(
                        "element `{}` resists the rigid motion of `{}`: its two ends on the \
                         one body move apart when the body bounces or pitches as a whole",
                        e.name.text, ea.name.text
                    ),
                    "an element on one beam may only see its bending: a `longitudinal` \
                     element at one height (an anti-bending bar) or a `rotational` one",
                );
                return None;
            }
        }
        if a.iter().all(Poly::is_zero) && b.iter().all(Poly::is_zero) {
            self.err(
                Code::ElementEnds,
                e.name.span,
                format!("element `{}` sees no deflection", e.name.text),
                "its two ends move together (the same point of one body): give them different `at`",
            );
            return None;
        }
        Some(Element {
            name: e.name.text.clone(),
            kind: e.kind,
            about,
            a,
            b,
            stiffness: k,
            damping: c,
            series: series.map(|ks| (ks, usize::MAX)),
            inertance,
        })
    }

    /// A rotational element's axis (pitch by default); `about` on another kind is refused.
    fn element_axis(&mut self, e: &ast::ElementDecl) -> Axis {
        match (&e.about, e.kind) {
            (Some(k), ElementKind::Rotational) => k.value.0,
            (Some(k), kind) => {
                self.err(
                    Code::ConflictingProperties,
                    k.key,
                    format!("`about` on a {} element", kind.keyword()),
                    "only a `rotational` element turns about an axis: remove it",
                );
                Axis::default()
            }
            (None, _) => Axis::default(),
        }
    }

    /// `inertance`, not negative; zero without one.
    fn inertance(&mut self, e: &ast::ElementDecl) -> Option<Poly> {
        let unit = match e.kind.deflection() {
            Deflection::Translation => "kg",
            Deflection::Rotation => "kg m^2",
        };
        self.coefficient(&e.inertance, What::of("inertance", &e.name.text), unit)
    }

    /// `series_stiffness`, positive, with a positive damping to be in series with; `Some(None)`
    /// without one.
    fn series_stiffness(&mut self, e: &ast::ElementDecl) -> Option<Option<Poly>> {
        let Some(key) = &e.series_stiffness else {
            return Some(None);
        };
        let unit = match e.kind.deflection() {
            Deflection::Translation => "N/m",
            Deflection::Rotation => "N m/rad",
        };
        let ks = self.poly(&key.value)?;
        self.positive(
            &ks,
            key.value.span,
            What::of("series stiffness", &e.name.text),
            unit,
        );
        match &e.damping {
            Some(d) => {
                let c = self.poly(&d.value)?;
                let unit = match e.kind.deflection() {
                    Deflection::Translation => "N s/m",
                    Deflection::Rotation => "N m s/rad",
                };
                self.positive(&c, d.value.span, What::of("damping", &e.name.text), unit);
            }
            None => {
                self.err(
                    Code::ConflictingProperties,
                    key.key,
                    format!(
                        "`{}` has a `series_stiffness` but no `damping`",
                        e.name.text
                    ),
                    "the series stiffness is in series with the damper: write `damping = EXPR`",
                );
                return None;
            }
        }
        Some(Some(ks))
    }

    /// The longitudinal position of each end (m): a body end's own `at`, else the element's;
    /// an input end sits at its input (its row does not depend on a position), a wheelset
    /// end at its wheelset.
    fn end_positions(
        &mut self,
        e: &ast::ElementDecl,
        ends: &[Option<Node>],
        bodies: &[Body],
    ) -> Option<Vec<Poly>> {
        let between = e.between.as_ref()?;
        let (ea, eb) = &between.value;
        let default = e.at.as_ref().map(|k| self.poly(&k.value));
        let mut positions = Vec::new();
        let mut missing = false;
        for (end, node) in [ea, eb].into_iter().zip(ends) {
            let position = match (node, &end.at) {
                (Some(Node::Input(_)), Some(x)) => {
                    self.err(
                        Code::ElementEnds,
                        x.span,
                        format!("input `{}` sits at its own position", end.name.text),
                        "remove this `at`: an input end takes the input's position",
                    );
                    None
                }
                (Some(Node::Input(_)), None) => Some(Poly::zero()),
                (Some(Node::Body(bi)), Some(x)) if bodies[*bi].on.is_some() => {
                    self.err(
                        Code::ElementEnds,
                        x.span,
                        format!("wheelset `{}` sits at its input", end.name.text),
                        "remove this `at`: a wheelset end takes its wheelset's position",
                    );
                    None
                }
                (Some(Node::Body(bi)), None) if bodies[*bi].on.is_some() => {
                    Some(bodies[*bi].at.clone())
                }
                (_, Some(x)) => self.poly(x),
                (_, None) => match &default {
                    Some(p) => p.clone(),
                    None => {
                        missing = true;
                        None
                    }
                },
            };
            positions.push(position);
        }
        if missing {
            self.err(
                Code::MissingProperty,
                e.name.span,
                format!("`{}` has no `at`", e.name.text),
                "write `at = EXPR` (m), or give each body end its own: `between A at EXPR and B at EXPR`",
            );
        }
        positions.into_iter().collect()
    }

    /// Stiffness and damping, with their sign checks; each zero when absent.
    fn element_coefficients(&mut self, e: &ast::ElementDecl) -> (Option<Poly>, Option<Poly>) {
        let (k_unit, c_unit) = match e.kind.deflection() {
            Deflection::Translation => ("N/m", "N s/m"),
            Deflection::Rotation => ("N m/rad", "N m s/rad"),
        };
        let k = self.coefficient(&e.stiffness, What::of("stiffness", &e.name.text), k_unit);
        let c = self.coefficient(&e.damping, What::of("damping", &e.name.text), c_unit);
        (k, c)
    }

    /// A coefficient that must not be negative; zero when absent.
    fn coefficient(
        &mut self,
        key: &Option<ast::Keyed<Expr>>,
        what: What,
        unit: &'static str,
    ) -> Option<Poly> {
        let Some(key) = key else {
            return Some(Poly::zero());
        };
        let poly = self.poly(&key.value)?;
        self.checks.push(Check {
            poly: poly.clone(),
            span: key.value.span,
            what,
            unit,
            allow_zero: true,
        });
        Some(poly)
    }

    /// The two ends: each a body or (for a vertical element) an input; one body twice only
    /// if it bends; never two inputs. Marks the bodies named as attached.
    fn element_ends(
        &mut self,
        e: &ast::ElementDecl,
        scene: &Scene,
        attached: &mut [bool],
    ) -> Option<Vec<Option<Node>>> {
        let kind_name = e.kind.keyword();
        let Some(between) = &e.between else {
            self.err(
                Code::MissingProperty,
                e.name.span,
                format!("element `{}` has no `between`", e.name.text),
                "write `between BODY and BODY_OR_INPUT`",
            );
            return None;
        };
        let (ea, eb) = &between.value;
        let names: Vec<&str> = scene
            .bodies
            .iter()
            .map(|b| b.name.as_str())
            .chain(scene.inputs.iter().map(|i| i.name.as_str()))
            .collect();
        let valid = || format!("bodies and inputs are: {}", list(&names));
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
                Some(Node::Input(i)) => ends.push(Some(Node::Input(*i))),
                None => {
                    self.errors.push(
                        Diagnostic::error(
                            Code::UnknownBody,
                            end.name.span,
                            format!("unknown body or input `{}`", end.name.text),
                        )
                        .suggesting(&end.name.text, &names, valid()),
                    );
                    ends.push(None);
                }
            }
            if let Some(h) = &end.height {
                if let Some(Node::Input(_)) = scene.nodes.get(&end.name.text) {
                    self.err(
                        Code::ElementEnds,
                        h.span,
                        format!("`height` on input `{}`", end.name.text),
                        "a track input is a point of the track's centre line at rail level: remove this `height`",
                    );
                } else if !e.kind.uses_heights() && !self.is_modal(scene, &end.name.text) {
                    self.err(
                        Code::ConflictingProperties,
                        h.span,
                        format!("`height` on a {kind_name} element"),
                        "elevations matter only for `lateral` and `longitudinal` elements (and for \
                         the node a modal body's point takes): remove it",
                    );
                }
            }
            if let Some(side) = &end.side {
                if !e.kind.uses_sides() {
                    self.err(
                        Code::ConflictingProperties,
                        side.span,
                        format!("`side` on a {kind_name} element"),
                        "lateral offsets matter only for `vertical` and `longitudinal` elements: remove it",
                    );
                }
            }
        }
        if let (Some(Node::Body(i)), Some(Node::Body(j))) = (&ends[0], &ends[1]) {
            if i == j && scene.bodies[*i].modes.is_empty() {
                self.errors.push(
                    Diagnostic::error(
                        Code::ElementEnds,
                        eb.name.span,
                        format!(
                            "element `{}` joins rigid body `{}` to itself",
                            e.name.text, ea.name.text
                        ),
                    )
                    .with_label(ea.name.span, "its other end is the same body")
                    .with_label(self.body_names[*i], format!("`{}` is a rigid body", ea.name.text))
                    .with_help("a rigid body does not deform: connect two different bodies, a body and an input, or two points of a beam"),
                );
                return None;
            }
        }
        if let (Some(Node::Input(_)), Some(Node::Input(_))) = (&ends[0], &ends[1]) {
            self.err(
                Code::ElementEnds,
                e.name.span,
                format!("element `{}` joins two inputs", e.name.text),
                "one end must be a body",
            );
            return None;
        }
        Some(ends)
    }

    /// The deflection rows: `a` over the coordinates, `b` over every channel of every input
    /// (input-major, [`Channel::ALL`] order; [`columns`] keeps those used). An input end of a
    /// vertical element at side `s` moves `z_v + s phi_c`, of a lateral one `y_t`, of a
    /// rotational one about roll `phi_c`; the track neither pitches, yaws nor moves along
    /// (a longitudinal element to an input holds its body to the ground).
    fn element_rows(
        &mut self,
        e: &ast::ElementDecl,
        scene: &Scene,
        ends: &[Option<Node>],
        placed: &Placed,
    ) -> Option<(Vec<Poly>, Vec<Poly>)> {
        let (ea, eb) = &e.between.as_ref()?.value;
        let at_spans = [ea, eb].map(|end| {
            end.at
                .as_ref()
                .map(|x| x.span)
                .or(e.at.as_ref().map(|k| k.value.span))
                .unwrap_or(e.name.span)
        });
        let mut a = vec![Poly::zero(); scene.n];
        let mut b = vec![Poly::zero(); Channel::ALL.len() * scene.inputs.len()];
        for (end, node) in ends.iter().enumerate() {
            let sign = if end == 0 { 1.0 } else { -1.0 };
            match node {
                Some(Node::Body(bi)) => {
                    let body = &scene.bodies[*bi];
                    let local = placed.positions[end].sub(&body.at);
                    if body.length.is_some() {
                        self.beam_points.push((*bi, local.clone(), at_spans[end]));
                    }
                    let mut point = Point {
                        xi: &local,
                        side: placed.sides[end].as_ref(),
                        height: placed.heights[end].as_ref(),
                        modal: &[],
                    };
                    let which = if end == 0 { "first" } else { "second" };
                    let what = format!("`{}`'s {which} end", e.name.text);
                    let node = [ea, eb][end].node;
                    let modal = self.modal_shapes(*bi, &point, at_spans[end], node, what);
                    point.modal = &modal;
                    match e.kind.direction() {
                        Some(d) => add_displacement(&mut a, body, scene.modes, &point, d, sign),
                        None => add_rotation(&mut a, body, scene.modes, &point, placed.about, sign),
                    }
                    if let Some(ii) = body.on {
                        rails(&mut b, ii, e.kind, &placed.about, &point, sign);
                    }
                }
                Some(Node::Input(ii)) => {
                    if let Some((_, at)) = [ea, eb][end].node {
                        self.err(
                            Code::ConflictingProperties,
                            at,
                            format!("`{}`'s end on an input names a node", e.name.text),
                            "`node N` picks a node of a modal body's file: remove it",
                        );
                    }
                    let mut add = |channel: Channel, p: Poly| {
                        let j = Channel::ALL.len() * ii + channel.index();
                        b[j] = b[j].add(&p.scale(sign));
                    };
                    match e.kind {
                        ElementKind::Vertical => {
                            add(Channel::Vertical, Poly::constant(1.0));
                            if let Some(s) = &placed.sides[end] {
                                add(Channel::CrossLevel, s.clone());
                            }
                        }
                        ElementKind::Lateral => add(Channel::Alignment, Poly::constant(1.0)),
                        ElementKind::Rotational if placed.about == Axis::Roll => {
                            add(Channel::CrossLevel, Poly::constant(1.0))
                        }
                        ElementKind::Rotational | ElementKind::Longitudinal => {}
                    }
                }
                None => return None,
            }
        }
        Some((a, b))
    }
}

/// Adds to `b` the rails' part of the motion of a wheelset end on input `ii`, times `sign`:
/// its bounce and roll are the rails' (`z_v + s phi_c` vertically, `-h phi_c` laterally, the
/// roll `phi_c`); its own lateral and yaw are in `a`.
fn rails(b: &mut [Poly], ii: usize, kind: ElementKind, about: &Axis, p: &Point, sign: f64) {
    let mut add = |channel: Channel, q: Poly| {
        let j = Channel::ALL.len() * ii + channel.index();
        b[j] = b[j].add(&q.scale(sign));
    };
    match kind {
        ElementKind::Vertical => {
            add(Channel::Vertical, Poly::constant(1.0));
            if let Some(s) = p.side {
                add(Channel::CrossLevel, s.clone());
            }
        }
        ElementKind::Lateral => {
            if let Some(h) = p.height {
                add(Channel::CrossLevel, h.scale(-1.0));
            }
        }
        ElementKind::Rotational if *about == Axis::Roll => {
            add(Channel::CrossLevel, Poly::constant(1.0))
        }
        ElementKind::Rotational | ElementKind::Longitudinal => {}
    }
}

/// Where an element's two ends are: along their bodies, to the side, above; and its axis.
struct Placed<'p> {
    positions: &'p [Poly],
    sides: &'p [Option<Poly>],
    heights: &'p [Option<Poly>],
    about: Axis,
}

/// The input columns: every input's vertical level, and its cross-level and alignment where
/// an element sees them, or a wheelset runs on its rails (the alignment of each input of
/// `rails`); narrows every element's `b` (over all channels, from
/// [`Resolver::element_rows`]) to them.
pub(super) fn columns(
    inputs: &[Input],
    elements: &mut [Element],
    rails: &[usize],
) -> Vec<InputColumn> {
    let nc = Channel::ALL.len();
    let on_rails = |j: usize| j % nc == Channel::Alignment.index() && rails.contains(&(j / nc));
    let used = |j: usize| on_rails(j) || elements.iter().any(|e| !e.b[j].is_zero());
    let keep: Vec<usize> = (0..inputs.len() * nc)
        .filter(|&j| j % nc == 0 || used(j))
        .collect();
    for e in elements.iter_mut() {
        e.b = keep.iter().map(|&j| e.b[j].clone()).collect();
    }
    keep.into_iter()
        .map(|j| {
            let channel = Channel::ALL[j % nc];
            InputColumn {
                input: j / nc,
                channel,
                name: channel.column_label(&inputs[j / nc].name),
            }
        })
        .collect()
}
