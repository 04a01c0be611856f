//! Name resolution and checks: the syntax tree becomes a [`Vehicle`], or diagnostics.
//!
//! In passes, one module each: the namespaces (`names`), the parameters' expressions
//! (`exprs`), bodies and their coordinates (`bodies`, with their bending modes in `modes`),
//! inputs and outputs (`points`), elements (`elements`; the internal coordinates of dampers in
//! series with springs follow), couplings (`couplings`), the parameters' order (`order`) and the numeric checks at the
//! defaults (`checks`); `limits` bounds the numbers of coordinates and elements; `rows` builds the deflection rows they share.

use crate::codes::Code;
use std::collections::{HashMap, HashSet};

use crate::ast::{
    self, either, Axis, BinOp, BodyKey, BodyKind, Deflection, Direction, ElementKey, ElementKind,
    Expr, ExprKind, Item, Key, ModeKey, Name,
};
use crate::beam::FreeFreeMode;
use crate::diagnostic::{Diagnostic, Span};
use crate::ir::*;
use crate::poly::{Atom, Func, Poly};
use crate::source::SourceMap;
use crate::values::Values;

/// Names that a parameter may not take: they are constants, or the generated Rust uses them.
const RESERVED: &[&str] = &[
    "pi", "params", "sys", "Self", "self", "as", "break", "const", "continue", "crate", "else",
    "enum", "extern", "false", "fn", "for", "if", "impl", "in", "let", "loop", "match", "mod",
    "move", "mut", "pub", "ref", "return", "static", "struct", "super", "trait", "true", "type",
    "unsafe", "use", "where", "while", "async", "await", "dyn", "abstract", "become", "box", "do",
    "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "gen",
];

mod bodies;
mod checks;
mod couplings;
mod dims;
mod elements;
mod exprs;
mod limits;
mod modal;
mod modal_points;
mod modes;
mod names;
mod order;
mod points;
mod rows;
mod wheelsets;

use exprs::list;
use rows::{add_displacement, add_rotation, Point};

/// Checks a parsed file; all problems found are appended to `errors`.
pub fn resolve(
    sources: &SourceMap,
    file: &ast::File,
    modal_files: &crate::modal::files::Files,
    errors: &mut Vec<Diagnostic>,
) -> Option<Vehicle> {
    let mut r = Resolver {
        sources,
        errors,
        modal_files,
        modal_bodies: HashMap::new(),
        defaults: None,
        modal_points: Vec::new(),
        pinned: Vec::new(),
        param_names: HashMap::new(),
        refused_params: HashSet::new(),
        checks: Vec::new(),
        beam_points: Vec::new(),
        body_names: Vec::new(),
        units: dims::ParamUnits::default(),
        speed_used: false,
    };
    r.run(file)
}

/// A value that must be positive (or non-negative) at the defaults.
struct Check {
    poly: Poly,
    span: Span,
    what: What,
    unit: &'static str,
    allow_zero: bool,
}

/// What a [`Check`] is of: a quantity ("mass") and its owner ("`car`", "mode `T`").
struct What {
    quantity: &'static str,
    owner: String,
}

impl What {
    /// The `quantity` of the item `name`.
    fn of(quantity: &'static str, name: &str) -> What {
        What {
            quantity,
            owner: format!("`{name}`"),
        }
    }

    /// The `quantity` of the bending mode whose coordinate is `dof`.
    fn of_mode(quantity: &'static str, dof: &str) -> What {
        What {
            quantity,
            owner: format!("mode `{dof}`"),
        }
    }
}

impl std::fmt::Display for What {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} of {}", self.quantity, self.owner)
    }
}

struct Resolver<'a> {
    sources: &'a SourceMap,
    errors: &'a mut Vec<Diagnostic>,
    /// The modal files the model names, read and parsed.
    modal_files: &'a crate::modal::files::Files,
    /// The modal bodies by index, with what their points need of their files.
    modal_bodies: HashMap<usize, modal::ModalBody>,
    /// The parameters' defaults, once the bodies are resolved (when a body is modal).
    defaults: Option<modal_points::Defaults>,
    /// How each point of a modal body takes its shape.
    modal_points: Vec<ModalPoint>,
    /// The parameters that place points of modal bodies.
    pinned: Vec<Pinned>,
    param_names: HashMap<String, Span>,
    /// Parameters whose names were refused (reserved): their uses are not errors again.
    refused_params: HashSet<String>,
    checks: Vec<Check>,
    beam_points: Vec<(usize, Poly, Span)>,
    /// Where each body is declared (its name), by index: for labels.
    body_names: Vec<Span>,
    /// The parameters' units and dimensions.
    units: dims::ParamUnits,
    /// Whether an expression named [`SPEED`].
    speed_used: bool,
}

enum Node {
    Body(usize),
    Input(usize),
}

/// The file's items, by kind, in file order.
struct Items<'f> {
    params: Vec<&'f ast::ParamDecl>,
    bodies: Vec<&'f ast::BodyDecl>,
    inputs: Vec<&'f ast::InputDecl>,
    outputs: Vec<&'f ast::OutputDecl>,
    elements: Vec<&'f ast::ElementDecl>,
    couplings: Vec<&'f ast::CouplingDecl>,
}

impl<'f> Items<'f> {
    fn of(file: &'f ast::File) -> Self {
        let mut items = Items {
            params: Vec::new(),
            bodies: Vec::new(),
            inputs: Vec::new(),
            outputs: Vec::new(),
            elements: Vec::new(),
            couplings: Vec::new(),
        };
        for item in &file.items {
            match item {
                Item::Param(p) => items.params.push(p),
                Item::Body(b) => items.bodies.push(b),
                Item::Input(i) => items.inputs.push(i),
                Item::Output(o) => items.outputs.push(o),
                Item::Element(e) => items.elements.push(e),
                Item::Coupling(c) => items.couplings.push(c),
                // Composition has replaced these by the items they stand for.
                Item::Extends(_) | Item::Without(_) | Item::Assembly(_) | Item::Use(_) => {}
            }
        }
        items
    }
}

impl Resolver<'_> {
    fn err(&mut self, code: Code, span: Span, msg: impl Into<String>, help: impl Into<String>) {
        self.errors
            .push(Diagnostic::error(code, span, msg).with_help(help));
    }

    /// Where an earlier declaration is, seen from `from`: `line N` in the same file,
    /// `FILE:LINE:COL` in another file or another instance.
    fn place_of(&self, first: Span, from: Span) -> String {
        if self.sources.same_place(first.start, from.start) {
            format!("line {}", self.sources.line(first.start))
        } else {
            self.sources.position(first.start)
        }
    }

    /// The passes, in order; `None` when any reported an error.
    fn run(&mut self, file: &ast::File) -> Option<Vehicle> {
        let start_errors = self.errors.len();
        let (vname, vdoc) = self.vehicle_line(file);
        let items = Items::of(file);
        self.body_names = items.bodies.iter().map(|b| b.name.span).collect();
        let nodes = self.namespaces(&items);
        self.units = self.dimensions(&items);
        let mut params = self.params(&items);
        let mut bodies = Vec::new();
        let mut dofs = Vec::new();
        let mut modes = Vec::new();
        for (bi, b) in items.bodies.iter().enumerate() {
            let body = self.body(bi, b, &mut dofs, &mut modes, &mut params);
            bodies.push(body);
        }
        if !self.modal_bodies.is_empty() {
            self.defaults = Some(modal_points::Defaults::of(&params));
        }
        if !(self.within_coordinate_limit(&items, &dofs) && self.within_element_limit(&items)) {
            return None;
        }
        let inputs = self.inputs(&items);
        let wheelsets = self.wheelsets(&items, &nodes, &mut bodies, &inputs);
        let outputs = self.outputs(&items, &nodes, &bodies, &modes, dofs.len());
        let scene = elements::Scene {
            nodes: &nodes,
            bodies: &bodies,
            modes: &modes,
            inputs: &inputs,
            n: dofs.len(),
        };
        let mut elements = self.elements(&items, &scene);
        let rails: Vec<usize> = wheelsets.iter().map(|w| w.input).collect();
        let columns = elements::columns(&inputs, &mut elements, &rails);
        internal_coordinates(&mut elements, &mut dofs);
        let mut couplings = self.couplings(&items, &dofs);
        for w in &wheelsets {
            let alignment = columns
                .iter()
                .position(|c| c.input == w.input && c.channel == Channel::Alignment)
                .expect("a wheelset's input keeps its alignment column");
            let body = &bodies[w.body];
            couplings.extend(wheelsets::creep(w, body, &body.name, alignment));
        }
        if self.speed_used {
            params.push(speed_param());
        }
        let mut outputs = outputs;
        for o in &mut outputs {
            o.row.resize(dofs.len(), Poly::zero());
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
            columns,
            outputs,
            elements,
            couplings,
            wheelsets,
            constraints: self
                .checks
                .iter()
                .map(|c| Constraint {
                    poly: c.poly.clone(),
                    what: c.what.to_string(),
                    unit: c.unit.to_string(),
                    allow_zero: c.allow_zero,
                })
                .collect(),
            modal_points: std::mem::take(&mut self.modal_points),
            pinned: std::mem::take(&mut self.pinned),
        };
        self.numeric_checks(&vehicle);
        (self.errors.len() == start_errors).then_some(vehicle)
    }

    /// The `vehicle` line's name and description.
    fn vehicle_line(&mut self, file: &ast::File) -> (String, String) {
        match &file.vehicle {
            Some((n, d)) => (n.text.clone(), d.clone().unwrap_or_default()),
            None => {
                self.err(
                    Code::FileHeader,
                    Span::new(0, 0),
                    "missing `vehicle` line",
                    "start the file with `vehicle NAME \"description\"`",
                );
                (String::new(), String::new())
            }
        }
    }
}

/// The running speed as the implicit primary parameter [`SPEED`]: in m/s, without a default
/// (NaN until a build gives it, see [`crate::values::ValueError::SpeedRequired`]).
fn speed_param() -> Param {
    Param {
        name: SPEED.to_string(),
        unit: "m/s".to_string(),
        dim: Some(crate::units::Dim::LENGTH / crate::units::Dim::TIME),
        written: None,
        doc: "the vehicle's running speed".to_string(),
        value: ParamValue::Primary(f64::NAN),
        span: Span::new(0, 0),
    }
}

/// The default name of a mode's modal mass (`m_`) or stiffness (`k_`): the prefix before
/// the coordinate's own name, after any instance's (`front.m_T` for `front.T`).
pub(crate) fn modal_name(prefix: &str, dof: &str) -> String {
    match dof.rsplit_once('.') {
        Some((instance, own)) => format!("{instance}.{prefix}{own}"),
        None => format!("{prefix}{dof}"),
    }
}

/// Appends the internal coordinate of every element with a series stiffness (the damper's
/// elongation, named after the element) after the bodies' coordinates, and widens every
/// element row to the new number of coordinates.
fn internal_coordinates(elements: &mut [Element], dofs: &mut Vec<Dof>) {
    for (ei, e) in elements.iter_mut().enumerate() {
        if let Some((_, coordinate)) = &mut e.series {
            *coordinate = dofs.len();
            let body = (0..e.a.len())
                .find(|&i| !e.a[i].is_zero())
                .map_or(0, |i| dofs[i].body);
            dofs.push(Dof {
                name: e.name.clone(),
                body,
                kind: DofKind::Internal(ei),
            });
        }
    }
    for e in elements.iter_mut() {
        e.a.resize(dofs.len(), Poly::zero());
    }
}
