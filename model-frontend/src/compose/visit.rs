//! A walk over a declaration's spans and names by role: the names it declares, the bodies
//! and inputs it names, its expressions. Moving an assembly's copy into its instance's
//! region, renaming it, and listing what an item refers to are three visitors of one walk.

use crate::ast::*;
use crate::diagnostic::Span;

/// What a walk calls; each default does nothing but go on walking.
pub(crate) trait VisitMut {
    /// Every span, names' and expressions' included.
    fn span(&mut self, _span: &mut Span) {}
    /// A name the item declares (its own, its coordinates', its modal parameters').
    fn declared(&mut self, _name: &mut Name) {}
    /// A body or input named by an element's end or an output.
    fn body_ref(&mut self, _name: &mut Name) {}
    /// A coordinate named by a coupling's entry.
    fn coordinate_ref(&mut self, _name: &mut Name) {}
    /// An expression; the default walks into it.
    fn expr(&mut self, e: &mut Expr) {
        walk_expr(self, e);
    }
}

/// Walks an expression's spans and sub-expressions.
pub(crate) fn walk_expr<V: VisitMut + ?Sized>(v: &mut V, e: &mut Expr) {
    v.span(&mut e.span);
    match &mut e.kind {
        ExprKind::Num(_) | ExprKind::Name(_) => {}
        ExprKind::Neg(a) => v.expr(a),
        ExprKind::Bin(_, a, b) => {
            v.expr(a);
            v.expr(b);
        }
        ExprKind::Call(f, args) => {
            v.span(&mut f.span);
            for a in args {
                v.expr(a);
            }
        }
    }
}

fn declared<V: VisitMut + ?Sized>(v: &mut V, n: &mut Name) {
    v.declared(n);
    v.span(&mut n.span);
}

fn keyed<V: VisitMut + ?Sized>(v: &mut V, k: &mut Option<Keyed<Expr>>) {
    if let Some(k) = k {
        v.span(&mut k.key);
        v.expr(&mut k.value);
    }
}

/// Walks one declaration.
pub(crate) fn walk_item<V: VisitMut + ?Sized>(v: &mut V, item: &mut Item) {
    match item {
        Item::Param(p) => {
            declared(v, &mut p.name);
            v.expr(&mut p.value);
        }
        Item::Body(b) => walk_body(v, b),
        Item::Input(i) => {
            declared(v, &mut i.name);
            v.expr(&mut i.at);
        }
        Item::Output(o) => {
            declared(v, &mut o.name);
            if let Some((_, span)) = &mut o.direction {
                v.span(span);
            }
            v.body_ref(&mut o.body);
            v.span(&mut o.body.span);
            v.expr(&mut o.at);
            for x in [&mut o.side, &mut o.height].into_iter().flatten() {
                v.expr(x);
            }
            if let Some((_, span)) = &mut o.node {
                v.span(span);
            }
        }
        Item::Element(e) => walk_element(v, e),
        Item::Coupling(c) => {
            declared(v, &mut c.name);
            for entry in &mut c.entries {
                v.span(&mut entry.matrix.key);
                for n in [&mut entry.row, &mut entry.col] {
                    v.coordinate_ref(n);
                    v.span(&mut n.span);
                }
                v.expr(&mut entry.value);
            }
        }
        Item::Extends(x) => v.span(&mut x.span),
        Item::Without(names) => {
            for n in names {
                v.span(&mut n.span);
            }
        }
        Item::Assembly(a) => {
            v.span(&mut a.name.span);
            v.span(&mut a.span);
            for (n, default) in &mut a.args {
                v.span(&mut n.span);
                if let Some(d) = default {
                    v.expr(d);
                }
            }
            for i in &mut a.items {
                walk_item(v, i);
            }
        }
        Item::Use(u) => {
            v.span(&mut u.assembly.span);
            v.span(&mut u.instance.span);
            v.span(&mut u.span);
            for (n, e) in &mut u.args {
                if let Some(n) = n {
                    v.span(&mut n.span);
                }
                v.expr(e);
            }
        }
    }
}

fn walk_body<V: VisitMut + ?Sized>(v: &mut V, b: &mut BodyDecl) {
    declared(v, &mut b.name);
    for k in [
        &mut b.mass,
        &mut b.inertia,
        &mut b.roll_inertia,
        &mut b.yaw_inertia,
        &mut b.at,
        &mut b.length,
    ] {
        keyed(v, k);
    }
    for (_, k) in b.contact.slots_mut() {
        keyed(v, k);
    }
    if let Some(on) = &mut b.on {
        v.body_ref(on);
    }
    let coordinates = [
        &mut b.bounce,
        &mut b.pitch,
        &mut b.lateral,
        &mut b.roll,
        &mut b.yaw,
    ];
    for n in coordinates.into_iter().flatten() {
        declared(v, n);
    }
    walk_modal(v, &mut b.modal);
    for m in &mut b.modes {
        declared(v, &mut m.dof);
        if let Some(d) = &mut m.direction {
            v.span(&mut d.key);
            v.span(&mut d.value.1);
        }
        if let Some(o) = &mut m.order {
            v.span(&mut o.key);
            v.span(&mut o.value.1);
        }
        for k in [&mut m.frequency, &mut m.ei, &mut m.damping, &mut m.zeta] {
            keyed(v, k);
        }
        for n in [&mut m.modal_mass, &mut m.modal_stiffness]
            .into_iter()
            .flatten()
        {
            declared(v, n);
        }
    }
}

fn walk_modal<V: VisitMut + ?Sized>(v: &mut V, m: &mut ModalDecl) {
    if let Some(f) = &mut m.file {
        v.span(&mut f.key);
        v.span(&mut f.value.1);
    }
    if let Some(s) = &mut m.modes {
        v.span(&mut s.key);
        match &mut s.value {
            ModeSelection::Listed(list) => {
                for c in list {
                    v.span(&mut c.span);
                    if let Some(n) = &mut c.name {
                        declared(v, n);
                    }
                }
            }
            ModeSelection::Below(_, span) => v.span(span),
        }
    }
    if let Some(z) = &mut m.zeta {
        v.span(&mut z.key);
        for e in &mut z.value {
            v.expr(e);
        }
    }
    if let Some(f) = &mut m.frame {
        v.span(&mut f.key);
        if let Some(o) = &mut f.value.origin {
            v.span(&mut o.key);
        }
        if let Some(a) = &mut f.value.axes {
            v.span(&mut a.key);
            v.span(&mut a.value.1);
        }
        if let Some(s) = &mut f.value.scale {
            v.span(&mut s.key);
            v.span(&mut s.value.1);
        }
    }
    if let Some(p) = &mut m.pick {
        v.span(&mut p.key);
        v.span(&mut p.value.1);
    }
}

fn walk_element<V: VisitMut + ?Sized>(v: &mut V, e: &mut ElementDecl) {
    declared(v, &mut e.name);
    if let Some(between) = &mut e.between {
        v.span(&mut between.key);
        let (a, b) = &mut between.value;
        for end in [a, b] {
            v.body_ref(&mut end.name);
            v.span(&mut end.name.span);
            for x in [&mut end.at, &mut end.side, &mut end.height]
                .into_iter()
                .flatten()
            {
                v.expr(x);
            }
            if let Some((_, span)) = &mut end.node {
                v.span(span);
            }
        }
    }
    for k in [
        &mut e.at,
        &mut e.stiffness,
        &mut e.damping,
        &mut e.series_stiffness,
        &mut e.inertance,
        &mut e.sides,
    ] {
        keyed(v, k);
    }
    if let Some(about) = &mut e.about {
        v.span(&mut about.key);
        v.span(&mut about.value.1);
    }
}

/// Adds `shift` to every span.
pub(crate) struct Shift(pub usize);

impl VisitMut for Shift {
    fn span(&mut self, span: &mut Span) {
        *span = Span::new(span.start + self.0, span.end + self.0);
    }
}

/// Collects the names an item declares, in order. A mode's modal mass and stiffness are
/// declared under their default names (`m_T`, `k_T`) when not named.
#[derive(Default)]
pub(crate) struct Declared(pub Vec<String>);

impl VisitMut for Declared {
    fn declared(&mut self, name: &mut Name) {
        self.0.push(name.text.clone());
    }
}

/// The names an item declares.
pub(crate) fn declared_names(item: &Item) -> Vec<String> {
    let mut d = Declared::default();
    let mut copy = item.clone();
    walk_item(&mut d, &mut copy);
    if let Item::Body(b) = item {
        for m in &b.modes {
            for (slot, prefix) in [(&m.modal_mass, "m_"), (&m.modal_stiffness, "k_")] {
                if slot.is_none() {
                    d.0.push(crate::resolve::modal_name(prefix, &m.dof.text));
                }
            }
        }
    }
    d.0
}

/// The names an item refers to (bodies, inputs, parameters), with where.
pub(crate) fn references(item: &Item) -> Vec<(String, Span)> {
    struct Refs(Vec<(String, Span)>);
    impl VisitMut for Refs {
        fn body_ref(&mut self, name: &mut Name) {
            self.0.push((name.text.clone(), name.span));
        }
        fn expr(&mut self, e: &mut Expr) {
            if let ExprKind::Name(n) = &e.kind {
                self.0.push((n.clone(), e.span));
            }
            walk_expr(self, e);
        }
    }
    let mut r = Refs(Vec::new());
    walk_item(&mut r, &mut item.clone());
    r.0
}
