//! Name resolution and checks: the syntax tree becomes a [`Vehicle`], or diagnostics.

use std::collections::{HashMap, HashSet};

use crate::ast::{self, BinOp, BodyKind, ElementKind, Expr, ExprKind, Item, Name};
use crate::beam::FreeFreeMode;
use crate::diagnostic::{line_col, Diagnostic, Span};
use crate::ir::*;
use crate::poly::{Atom, Func, Poly};
use crate::values::Values;

/// Names that a parameter may not take: they are constants, or the generated Rust uses them.
const RESERVED: &[&str] = &[
    "pi", "params", "sys", "Self", "self", "as", "break", "const", "continue", "crate", "else",
    "enum", "extern", "false", "fn", "for", "if", "impl", "in", "let", "loop", "match", "mod",
    "move", "mut", "pub", "ref", "return", "static", "struct", "super", "trait", "true", "type",
    "unsafe", "use", "where", "while", "async", "await", "dyn", "abstract", "become", "box", "do",
    "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "gen",
];

/// Checks a parsed file; all problems found are appended to `errors`.
pub fn resolve(text: &str, file: &ast::File, errors: &mut Vec<Diagnostic>) -> Option<Vehicle> {
    let mut r = Resolver {
        text,
        errors,
        param_names: HashMap::new(),
        checks: Vec::new(),
        beam_points: Vec::new(),
    };
    r.run(file)
}

/// A value that must be positive (or non-negative) at the defaults.
struct Check {
    poly: Poly,
    span: Span,
    what: String,
    unit: &'static str,
    allow_zero: bool,
}

struct Resolver<'a> {
    text: &'a str,
    errors: &'a mut Vec<Diagnostic>,
    param_names: HashMap<String, Span>,
    checks: Vec<Check>,
    beam_points: Vec<(usize, Poly, Span)>,
}

enum Node {
    Body(usize),
    Input(usize),
}

impl Resolver<'_> {
    fn err(&mut self, span: Span, msg: impl Into<String>, help: impl Into<String>) {
        self.errors
            .push(Diagnostic::error(span, msg).with_help(help));
    }

    fn line_of(&self, span: Span) -> usize {
        line_col(self.text, span.start).0
    }

    /// Registers `name` in a namespace, reporting a duplicate.
    fn declare(&mut self, names: &mut HashMap<String, Span>, name: &Name, what: &str) -> bool {
        if let Some(&first) = names.get(&name.text) {
            let line = self.line_of(first);
            self.err(
                name.span,
                format!("duplicate {what} `{}`", name.text),
                format!(
                    "`{}` is already declared on line {line}; choose another name",
                    name.text
                ),
            );
            false
        } else {
            names.insert(name.text.clone(), name.span);
            true
        }
    }

    fn run(&mut self, file: &ast::File) -> Option<Vehicle> {
        let start_errors = self.errors.len();
        let (vname, vdoc) = match &file.vehicle {
            Some((n, d)) => (n.text.clone(), d.clone().unwrap_or_default()),
            None => {
                self.err(
                    Span::new(0, 0),
                    "missing `vehicle` line",
                    "start the file with `vehicle NAME \"description\"`",
                );
                (String::new(), String::new())
            }
        };

        let mut params_ast = Vec::new();
        let mut bodies_ast = Vec::new();
        let mut inputs_ast = Vec::new();
        let mut outputs_ast = Vec::new();
        let mut elements_ast = Vec::new();
        for item in &file.items {
            match item {
                Item::Param(p) => params_ast.push(p),
                Item::Body(b) => bodies_ast.push(b),
                Item::Input(i) => inputs_ast.push(i),
                Item::Output(o) => outputs_ast.push(o),
                Item::Element(e) => elements_ast.push(e),
            }
        }

        // Namespaces.
        let mut param_names = HashMap::new();
        for p in &params_ast {
            self.declare_param(&mut param_names, &p.name);
        }
        for b in &bodies_ast {
            for m in &b.modes {
                for n in [&m.modal_mass, &m.modal_stiffness].into_iter().flatten() {
                    self.declare_param(&mut param_names, n);
                }
            }
        }
        // Default names for unnamed modal parameters.
        for b in &bodies_ast {
            for m in &b.modes {
                for (slot, prefix) in [(&m.modal_mass, "m_"), (&m.modal_stiffness, "k_")] {
                    if slot.is_none() {
                        let n = Name {
                            text: format!("{prefix}{}", m.dof.text),
                            span: m.dof.span,
                        };
                        self.declare_param(&mut param_names, &n);
                    }
                }
            }
        }
        self.param_names = param_names;

        let mut node_names = HashMap::new();
        let mut nodes: HashMap<String, Node> = HashMap::new();
        for (i, b) in bodies_ast.iter().enumerate() {
            if self.declare(&mut node_names, &b.name, "body or input") {
                nodes.insert(b.name.text.clone(), Node::Body(i));
            }
        }
        for (i, inp) in inputs_ast.iter().enumerate() {
            if self.declare(&mut node_names, &inp.name, "body or input") {
                nodes.insert(inp.name.text.clone(), Node::Input(i));
            }
        }
        let mut dof_names = HashMap::new();
        for b in &bodies_ast {
            for n in [&b.bounce, &b.pitch].into_iter().flatten() {
                self.declare(&mut dof_names, n, "coordinate");
            }
            for m in &b.modes {
                self.declare(&mut dof_names, &m.dof, "coordinate");
            }
        }
        let mut output_names = HashMap::new();
        for o in &outputs_ast {
            self.declare(&mut output_names, &o.name, "output");
        }
        let mut element_names = HashMap::new();
        for e in &elements_ast {
            self.declare(&mut element_names, &e.name, "element");
        }

        // Parameters.
        let mut params = Vec::new();
        for p in &params_ast {
            let Some(poly) = self.poly(&p.value) else {
                continue;
            };
            let value = if p.derived {
                ParamValue::Derived(poly)
            } else {
                match poly.as_constant() {
                    Some(c) => ParamValue::Primary(c),
                    None => {
                        self.err(
                            p.value.span,
                            format!("the default of `param {}` must be a number", p.name.text),
                            format!(
                                "write `let {} = ...` for a value derived from other parameters",
                                p.name.text
                            ),
                        );
                        continue;
                    }
                }
            };
            params.push(Param {
                name: p.name.text.clone(),
                unit: p.unit.clone().unwrap_or_default(),
                doc: p.doc.clone().unwrap_or_default(),
                value,
                span: p.name.span,
            });
        }

        // Bodies and coordinates.
        let mut bodies = Vec::new();
        let mut dofs = Vec::new();
        let mut modes = Vec::new();
        for (bi, b) in bodies_ast.iter().enumerate() {
            let body = self.body(bi, b, &mut dofs, &mut modes, &mut params);
            bodies.push(body);
        }
        let n = dofs.len();

        let mut inputs = Vec::new();
        for inp in &inputs_ast {
            let at = self.poly(&inp.at).unwrap_or_default();
            inputs.push(Input {
                name: inp.name.text.clone(),
                at,
                doc: inp.doc.clone().unwrap_or_default(),
            });
        }
        if inputs_ast.is_empty() {
            self.err(
                Span::new(0, 0),
                "the vehicle has no `input`",
                "declare the wheelset inputs, e.g. `input axle1 at ac + ab`",
            );
        }
        if outputs_ast.is_empty() {
            self.err(
                Span::new(0, 0),
                "the vehicle has no `output`",
                "declare an output point, e.g. `output centre on carbody at 0`",
            );
        }
        if bodies_ast.is_empty() {
            self.err(Span::new(0, 0), "the vehicle has no `body`", "declare a body, e.g. `body carbody: rigid { mass = mc inertia = Jc bounce zc pitch thc }`");
        }

        let mut outputs = Vec::new();
        for o in &outputs_ast {
            let at = self.poly(&o.at).unwrap_or_default();
            let body = match nodes.get(&o.body.text) {
                Some(Node::Body(i)) => *i,
                Some(Node::Input(_)) => {
                    self.err(
                        o.body.span,
                        format!("output `{}` is on input `{}`", o.name.text, o.body.text),
                        format!(
                            "outputs observe bodies: {}",
                            list(bodies_ast.iter().map(|b| &b.name.text))
                        ),
                    );
                    continue;
                }
                None => {
                    self.err(
                        o.body.span,
                        format!("unknown body `{}`", o.body.text),
                        format!(
                            "bodies are: {}",
                            list(bodies_ast.iter().map(|b| &b.name.text))
                        ),
                    );
                    continue;
                }
            };
            let local = at.sub(&bodies[body].at);
            if bodies[body].length.is_some() {
                self.beam_points.push((body, local.clone(), o.at.span));
            }
            let mut row = vec![Poly::zero(); n];
            add_vertical(&mut row, &bodies[body], &modes, &local, 1.0);
            outputs.push(Output {
                name: o.name.text.clone(),
                body,
                at,
                row,
                doc: o.doc.clone().unwrap_or_default(),
            });
        }

        let mut attached = vec![false; bodies.len()];
        let mut elements = Vec::new();
        for e in &elements_ast {
            if let Some(el) = self.element(e, &nodes, &bodies, &modes, &inputs, &mut attached, n) {
                elements.push(el);
            }
        }
        for (i, b) in bodies_ast.iter().enumerate() {
            if !attached[i] {
                self.err(
                    b.name.span,
                    format!("body `{}` is attached to no element", b.name.text),
                    "its stiffness matrix would be singular: connect it with a vertical, longitudinal or rotational element",
                );
            }
        }

        let order = self.order_params(&params);
        if self.errors.len() > start_errors {
            return None;
        }
        let params = order.into_iter().map(|i| params[i].clone()).collect();
        let vehicle = Vehicle {
            name: vname,
            doc: vdoc,
            params,
            bodies,
            dofs,
            modes,
            inputs,
            outputs,
            elements,
            constraints: self
                .checks
                .iter()
                .map(|c| Constraint {
                    poly: c.poly.clone(),
                    what: c.what.clone(),
                    unit: c.unit.to_string(),
                    allow_zero: c.allow_zero,
                })
                .collect(),
        };
        self.numeric_checks(&vehicle);
        (self.errors.len() == start_errors).then_some(vehicle)
    }

    fn declare_param(&mut self, names: &mut HashMap<String, Span>, name: &Name) {
        let keyword = crate::parser::ITEMS.contains(&name.text.as_str());
        if keyword || RESERVED.contains(&name.text.as_str()) || name.text.starts_with("__") {
            self.err(
                name.span,
                format!("`{}` is reserved and cannot name a parameter", name.text),
                format!(
                    "choose another name; reserved: {}",
                    RESERVED[..4].join(", ")
                ),
            );
            return;
        }
        if Func::from_name(&name.text).is_some() {
            self.err(
                name.span,
                format!("`{}` is a function and cannot name a parameter", name.text),
                "choose another name",
            );
            return;
        }
        self.declare(names, name, "parameter");
    }

    /// Converts an expression; unknown names are reported and give `None`.
    fn poly(&mut self, e: &Expr) -> Option<Poly> {
        match &e.kind {
            ExprKind::Num(v) => Some(Poly::constant(*v)),
            ExprKind::Name(n) if n == "pi" => Some(Poly::constant(std::f64::consts::PI)),
            ExprKind::Name(n) => {
                if self.param_names.contains_key(n) {
                    Some(Poly::param(n))
                } else {
                    let mut known: Vec<&String> = self.param_names.keys().collect();
                    known.sort();
                    let help = if known.is_empty() {
                        "no parameters are declared; declare it with `param NAME = VALUE [unit] \"doc\"`".to_string()
                    } else {
                        format!("known parameters: {}, and the constant pi", list(known))
                    };
                    self.err(e.span, format!("unknown parameter `{n}`"), help);
                    None
                }
            }
            ExprKind::Neg(x) => Some(self.poly(x)?.scale(-1.0)),
            ExprKind::Bin(op, a, b) => {
                let a = self.poly(a);
                let b = self.poly(b);
                let (a, b) = (a?, b?);
                Some(match op {
                    BinOp::Add => a.add(&b),
                    BinOp::Sub => a.sub(&b),
                    BinOp::Mul => a.mul(&b),
                    BinOp::Div => a.div(&b),
                    BinOp::Pow => a.pow(&b),
                })
            }
            ExprKind::Call(f, args) => {
                let Some(func) = Func::from_name(&f.text) else {
                    self.err(
                        f.span,
                        format!("unknown function `{}`", f.text),
                        "functions are: sqrt, sin, cos, exp",
                    );
                    return None;
                };
                if args.len() != 1 {
                    self.err(
                        e.span,
                        format!("`{}` takes one argument, found {}", f.text, args.len()),
                        format!("write `{}(x)`", f.text),
                    );
                    return None;
                }
                let arg = self.poly(&args[0])?;
                Some(Poly::func(func, &arg))
            }
        }
    }

    fn required(
        &mut self,
        e: &Option<ast::Keyed<Expr>>,
        owner: &Name,
        key: &str,
        help: &str,
    ) -> Option<Poly> {
        match e {
            Some(k) => self.poly(&k.value),
            None => {
                self.err(
                    owner.span,
                    format!("`{}` has no `{key}`", owner.text),
                    help.to_string(),
                );
                None
            }
        }
    }

    fn positive(&mut self, poly: &Poly, span: Span, what: String, unit: &'static str) {
        self.checks.push(Check {
            poly: poly.clone(),
            span,
            what,
            unit,
            allow_zero: false,
        });
    }

    fn body(
        &mut self,
        bi: usize,
        b: &ast::BodyDecl,
        dofs: &mut Vec<Dof>,
        modes: &mut Vec<Mode>,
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
            modes.push(Mode {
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

    #[allow(clippy::too_many_arguments)]
    fn element(
        &mut self,
        e: &ast::ElementDecl,
        nodes: &HashMap<String, Node>,
        bodies: &[Body],
        modes: &[Mode],
        inputs: &[Input],
        attached: &mut [bool],
        n: usize,
    ) -> Option<Element> {
        let kind_name = match e.kind {
            ElementKind::Vertical => "vertical",
            ElementKind::Longitudinal => "longitudinal",
            ElementKind::Rotational => "rotational",
        };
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
            let names: Vec<&String> = bodies
                .iter()
                .map(|b| &b.name)
                .chain(inputs.iter().map(|i| &i.name))
                .collect();
            format!("bodies and inputs are: {}", list(names))
        };
        for end in [ea, eb] {
            // A body named by an element is not reported as unattached, even if the element
            // is rejected: the element's own error is the one to fix.
            if let Some(Node::Body(i)) = nodes.get(&end.name.text) {
                attached[*i] = true;
            }
        }
        let mut ends = Vec::new();
        for end in [ea, eb] {
            match nodes.get(&end.name.text) {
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
        let heights: Vec<Option<Poly>> = [ea, eb]
            .iter()
            .map(|end| end.height.as_ref().and_then(|h| self.poly(h)))
            .collect();
        let (at, k, c) = (at?, k?, c?);
        let mut a = vec![Poly::zero(); n];
        let mut b = vec![Poly::zero(); inputs.len()];
        for (side, node) in ends.iter().enumerate() {
            let sign = if side == 0 { 1.0 } else { -1.0 };
            match node {
                Some(Node::Body(bi)) => {
                    let body = &bodies[*bi];
                    let local = at.sub(&body.at);
                    if body.length.is_some() {
                        let span = e.at.as_ref().map_or(e.name.span, |k| k.value.span);
                        self.beam_points.push((*bi, local.clone(), span));
                    }
                    match e.kind {
                        ElementKind::Vertical => add_vertical(&mut a, body, modes, &local, sign),
                        ElementKind::Longitudinal => {
                            let h = heights[side].clone().unwrap_or_default();
                            add_slope(&mut a, body, modes, &local, &h.scale(-sign));
                        }
                        ElementKind::Rotational => {
                            add_slope(&mut a, body, modes, &local, &Poly::constant(sign))
                        }
                    }
                }
                Some(Node::Input(ii)) => b[*ii] = b[*ii].add(&Poly::constant(sign)),
                None => return None,
            }
        }
        Some(Element {
            name: e.name.text.clone(),
            kind: e.kind,
            a,
            b,
            stiffness: k,
            damping: c,
        })
    }

    /// Orders parameters so that each follows its dependencies; reports cycles.
    fn order_params(&mut self, params: &[Param]) -> Vec<usize> {
        let index: HashMap<&str, usize> = params
            .iter()
            .enumerate()
            .map(|(i, p)| (p.name.as_str(), i))
            .collect();
        let deps: Vec<Vec<usize>> = params
            .iter()
            .map(|p| match &p.value {
                ParamValue::Derived(e) => e
                    .params()
                    .iter()
                    .filter_map(|n| index.get(n.as_str()).copied())
                    .collect(),
                ParamValue::Primary(_) => Vec::new(),
            })
            .collect();
        let mut state = vec![0u8; params.len()]; // 0 new, 1 on stack, 2 done
        let mut order: Vec<usize> = (0..params.len())
            .filter(|&i| !params[i].is_derived())
            .collect();
        for &i in &order {
            state[i] = 2;
        }
        let mut reported: HashSet<Vec<usize>> = HashSet::new();
        for start in 0..params.len() {
            let mut stack = Vec::new();
            self.visit(
                start,
                &deps,
                &mut state,
                &mut stack,
                &mut order,
                params,
                &mut reported,
            );
        }
        order
    }

    #[allow(clippy::too_many_arguments)]
    fn visit(
        &mut self,
        i: usize,
        deps: &[Vec<usize>],
        state: &mut [u8],
        stack: &mut Vec<usize>,
        order: &mut Vec<usize>,
        params: &[Param],
        reported: &mut HashSet<Vec<usize>>,
    ) {
        match state[i] {
            2 => return,
            1 => {
                let from = stack.iter().position(|&j| j == i).unwrap_or(0);
                let cycle: Vec<usize> = stack[from..].to_vec();
                let mut key = cycle.clone();
                key.sort();
                if reported.insert(key) {
                    let mut names: Vec<&str> =
                        cycle.iter().map(|&j| params[j].name.as_str()).collect();
                    names.push(&params[i].name);
                    self.err(
                        params[i].span,
                        format!("derived parameters form a cycle: {}", names.join(" -> ")),
                        "a derived parameter cannot depend on itself: make one of them a `param` with a value",
                    );
                }
                return;
            }
            _ => {}
        }
        state[i] = 1;
        stack.push(i);
        for &d in &deps[i] {
            self.visit(d, deps, state, stack, order, params, reported);
        }
        stack.pop();
        state[i] = 2;
        order.push(i);
    }

    fn numeric_checks(&mut self, v: &Vehicle) {
        let values = Values::defaults(v);
        if let Err(e) = values.check_finite() {
            let span = v
                .param(match &e {
                    crate::values::ValueError::NotFinite { name, .. } => name,
                    _ => "",
                })
                .map_or(Span::new(0, 0), |p| p.span);
            self.err(
                span,
                e.to_string(),
                "check the expression at the defaults (division by zero, sqrt of a negative)",
            );
            return;
        }
        for c in std::mem::take(&mut self.checks) {
            let x = c.poly.eval(&values);
            let bad = if c.allow_zero { x < 0.0 } else { x <= 0.0 };
            if bad || !x.is_finite() {
                let need = if c.allow_zero {
                    "must not be negative"
                } else {
                    "must be positive"
                };
                self.err(
                    c.span,
                    format!("{} is {x} {} at the defaults", c.what, c.unit).replace("  ", " "),
                    format!(
                        "a {} {need}",
                        c.what.split(" of ").next().unwrap_or("value")
                    ),
                );
            }
        }
        for (bi, local, span) in std::mem::take(&mut self.beam_points) {
            let body = &v.bodies[bi];
            let l = body.length.as_ref().map_or(0.0, |l| l.eval(&values));
            let xi = local.eval(&values);
            // A length that is not positive has its own error already.
            if l > 0.0 && xi.abs() > 0.5 * l * (1.0 + 1e-12) {
                let centre = body.at.eval(&values);
                self.err(
                    span,
                    format!(
                        "point {:.4} m from the centre of `{}` lies outside it (length {l} m)",
                        xi, body.name
                    ),
                    format!(
                        "points on `{}` must lie within {} +- {} m",
                        body.name,
                        centre,
                        l / 2.0
                    ),
                );
            }
        }
    }
}

/// Adds the vertical displacement of `body` at local position `xi`, times `sign`, to `row`.
pub(crate) fn add_vertical(row: &mut [Poly], body: &Body, modes: &[Mode], xi: &Poly, sign: f64) {
    if let Some(i) = body.bounce {
        row[i] = row[i].add(&Poly::constant(sign));
    }
    if let Some(i) = body.pitch {
        row[i] = row[i].add(&xi.scale(sign));
    }
    for &mi in &body.modes {
        let dof = modes[mi].coordinate;
        row[dof] = row[dof].add(&shape(&modes[mi], 0, xi).scale(sign));
    }
}

/// Adds the slope of `body` at `xi`, times `factor`, to `row`.
fn add_slope(row: &mut [Poly], body: &Body, modes: &[Mode], xi: &Poly, factor: &Poly) {
    if let Some(i) = body.pitch {
        row[i] = row[i].add(factor);
    }
    for &mi in &body.modes {
        let dof = modes[mi].coordinate;
        row[dof] = row[dof].add(&shape(&modes[mi], 1, xi).mul(factor));
    }
}

/// `X` (deriv 0) or `X'` (deriv 1) of a mode at `xi`, with the argument's sign made canonical
/// by the mode's parity, and folded to a number at the centre where it does not depend on L.
fn shape(mode: &Mode, deriv: u8, xi: &Poly) -> Poly {
    let parity = mode.shape.parity;
    let odd = if deriv == 0 {
        parity < 0.0
    } else {
        parity > 0.0
    };
    if xi.is_zero() {
        return if odd {
            Poly::zero()
        } else if deriv == 0 {
            Poly::constant(mode.shape.shape(0.0, 1.0))
        } else {
            Poly::atom(Atom::Shape {
                mode: mode.dof.clone(),
                deriv,
                xi: Box::new(Poly::zero()),
            })
        };
    }
    let (arg, factor) = if xi.leading_sign() < 0.0 {
        (xi.scale(-1.0), if odd { -1.0 } else { 1.0 })
    } else {
        (xi.clone(), 1.0)
    };
    Poly::atom(Atom::Shape {
        mode: mode.dof.clone(),
        deriv,
        xi: Box::new(arg),
    })
    .scale(factor)
}

fn list<S: AsRef<str>>(items: impl IntoIterator<Item = S>) -> String {
    let v: Vec<String> = items.into_iter().map(|s| s.as_ref().to_string()).collect();
    if v.is_empty() {
        "(none)".into()
    } else {
        v.join(", ")
    }
}
