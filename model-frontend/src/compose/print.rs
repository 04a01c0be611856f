//! A composed file printed back as DSL text (`railvib expand`): plain declarations that
//! parse to the same declarations, expressions parenthesised only where the grammar needs.

use std::fmt::Write as _;

use crate::ast::*;

/// The file as text; `header` becomes its first comment lines.
pub fn print(file: &File, header: &str) -> String {
    let mut out = String::new();
    for line in header.lines() {
        let _ = writeln!(out, "# {line}");
    }
    if let Some((name, doc)) = &file.vehicle {
        let _ = writeln!(out, "vehicle {}{}", name.text, doc_text(doc));
    }
    let mut last = None;
    for item in &file.items {
        let decl = item.decl();
        if !last.is_some_and(|l| same_group(l, decl)) || matches!(item, Item::Body(_)) {
            out.push('\n');
        }
        last = Some(decl);
        item_text(&mut out, item);
    }
    out
}

/// Declarations printed together, without a blank line: parameters (`param` and `let`),
/// elements of any kind, or declarations of one keyword.
fn same_group(a: Decl, b: Decl) -> bool {
    a.like(b) || matches!((a, b), (Decl::Param | Decl::Let, Decl::Param | Decl::Let))
}

fn doc_text(doc: &Option<String>) -> String {
    doc.as_ref().map_or(String::new(), |d| format!(" \"{d}\""))
}

fn item_text(out: &mut String, item: &Item) {
    let kw = item.keyword();
    match item {
        Item::Param(p) => {
            let unit = p
                .unit
                .as_ref()
                .map_or(String::new(), |u| format!(" [{}]", u.text));
            let _ = writeln!(
                out,
                "{kw} {} = {}{unit}{}",
                p.name.text,
                expr(&p.value),
                doc_text(&p.doc)
            );
        }
        Item::Body(b) => body_text(out, b),
        Item::Input(i) => {
            let _ = writeln!(
                out,
                "input {} at {}{}",
                i.name.text,
                expr(&i.at),
                doc_text(&i.doc)
            );
        }
        Item::Output(o) => {
            let direction = o
                .direction
                .map_or(String::new(), |(d, _)| format!(" {}", d.keyword()));
            let mut place = format!("at {}", expr(&o.at));
            placement_text(&mut place, &o.side, &o.height);
            if let Some((n, _)) = o.node {
                let _ = write!(place, " node {n}");
            }
            let _ = writeln!(
                out,
                "output {}{direction} on {} {place}{}",
                o.name.text,
                o.body.text,
                doc_text(&o.doc)
            );
        }
        Item::Element(e) => element_text(out, kw, e),
        Item::Coupling(c) => {
            let _ = write!(out, "{kw} {} {{", c.name.text);
            for e in &c.entries {
                let (m, row, col) = (e.matrix.value, &e.row.text, &e.col.text);
                let _ = write!(out, " {m}[{row}, {col}] = {}", expr(&e.value));
            }
            out.push_str(" }\n");
        }
        // Composition leaves none of these; printed for completeness.
        Item::Extends(x) => {
            let _ = writeln!(out, "extends \"{}\"", x.path);
        }
        Item::Without(names) => {
            let names: Vec<&str> = names.iter().map(|n| n.text.as_str()).collect();
            let _ = writeln!(out, "without {}", names.join(", "));
        }
        Item::Assembly(a) => {
            let args: Vec<String> = a
                .args
                .iter()
                .map(|(n, default)| match default {
                    Some(d) => format!("{} = {}", n.text, expr(d)),
                    None => n.text.clone(),
                })
                .collect();
            let _ = writeln!(out, "assembly {}({}) {{", a.name.text, args.join(", "));
            for i in &a.items {
                item_text(out, i);
            }
            out.push_str("}\n");
        }
        Item::Use(u) => {
            let args: Vec<String> = u
                .args
                .iter()
                .map(|(n, e)| match n {
                    Some(n) => format!("{} = {}", n.text, expr(e)),
                    None => expr(e),
                })
                .collect();
            let _ = writeln!(
                out,
                "use {} {}({})",
                u.assembly.text,
                u.instance.text,
                args.join(", ")
            );
        }
    }
}

fn keyed(out: &mut String, key: impl Key, k: &Option<Keyed<Expr>>) {
    if let Some(k) = k {
        let _ = write!(out, " {} = {}", key.keyword(), expr(&k.value));
    }
}

fn body_text(out: &mut String, b: &BodyDecl) {
    let kind = b.kind.keyword();
    let _ = write!(out, "body {}: {kind} {{", b.name.text);
    keyed(out, BodyKey::Mass, &b.mass);
    keyed(out, BodyKey::Inertia, &b.inertia);
    keyed(out, BodyKey::RollInertia, &b.roll_inertia);
    keyed(out, BodyKey::YawInertia, &b.yaw_inertia);
    keyed(out, BodyKey::Length, &b.length);
    keyed(out, BodyKey::At, &b.at);
    let coordinates = [
        (BodyKey::Bounce, &b.bounce),
        (BodyKey::Pitch, &b.pitch),
        (BodyKey::Lateral, &b.lateral),
        (BodyKey::Roll, &b.roll),
        (BodyKey::Yaw, &b.yaw),
    ];
    for (key, n) in coordinates {
        if let Some(n) = n {
            let _ = write!(out, " {} {}", key.keyword(), n.text);
        }
    }
    if let Some(on) = &b.on {
        let _ = write!(out, " on {}", on.text);
    }
    for (key, slot) in b.contact.slots() {
        keyed(out, key, slot);
    }
    modal_text(out, &b.modal);
    for m in &b.modes {
        let _ = write!(out, "\n    mode {} {{", m.dof.text);
        if let Some(d) = &m.direction {
            let _ = write!(out, " direction = {}", d.value.0.keyword());
        }
        if let Some(o) = &m.order {
            let _ = write!(out, " order = {}", o.value.0);
        }
        keyed(out, ModeKey::Frequency, &m.frequency);
        keyed(out, ModeKey::Ei, &m.ei);
        keyed(out, ModeKey::Damping, &m.damping);
        keyed(out, ModeKey::Zeta, &m.zeta);
        if let Some(n) = &m.modal_mass {
            let _ = write!(out, " modal_mass as {}", n.text);
        }
        if let Some(n) = &m.modal_stiffness {
            let _ = write!(out, " modal_stiffness as {}", n.text);
        }
        out.push_str(" }");
    }
    if b.modes.is_empty() {
        out.push_str(" }\n");
    } else {
        out.push_str("\n}\n");
    }
}

/// A modal body's keys, where given (its file's path as written).
fn modal_text(out: &mut String, m: &ModalDecl) {
    if let Some(f) = &m.file {
        let _ = write!(out, " file = {:?}", f.value.0);
    }
    if let Some(s) = &m.modes {
        let list = match &s.value {
            ModeSelection::Listed(list) => list
                .iter()
                .map(|c| match &c.name {
                    Some(n) => format!("{} as {}", c.number, n.text),
                    None => c.number.to_string(),
                })
                .collect::<Vec<_>>()
                .join(", "),
            ModeSelection::Below(hz, _) => format!("frequency < {hz} Hz"),
        };
        let _ = write!(out, " modes = {list}");
    }
    if let Some(z) = &m.zeta {
        let values: Vec<String> = z.value.iter().map(expr).collect();
        let _ = write!(out, " zeta = {}", values.join(", "));
    }
    if let Some(f) = &m.frame {
        out.push_str(" frame {");
        if let Some(o) = &f.value.origin {
            let [x, y, z] = o.value;
            let _ = write!(out, " origin = ({x:?}, {y:?}, {z:?})");
        }
        if let Some(a) = &f.value.axes {
            let _ = write!(out, " axes = {:?}", a.value.0);
        }
        if let Some(s) = &f.value.scale {
            let _ = write!(out, " scale = {:?}", s.value.0);
        }
        out.push_str(" }");
    }
    match m.pick.as_ref().map(|p| p.value.0) {
        Some(PickDecl::Nearest(d)) => _ = write!(out, " pick = nearest {d:?}"),
        Some(PickDecl::Fit(k)) => _ = write!(out, " pick = fit {k}"),
        None => {}
    }
}

fn element_text(out: &mut String, kw: &str, e: &ElementDecl) {
    let _ = write!(out, "{kw} {} {{", e.name.text);
    if let Some(between) = &e.between {
        let (a, b) = &between.value;
        let _ = write!(out, " between {} and {}", end_text(a), end_text(b));
    }
    keyed(out, ElementKey::At, &e.at);
    keyed(out, ElementKey::Stiffness, &e.stiffness);
    keyed(out, ElementKey::Damping, &e.damping);
    keyed(out, ElementKey::SeriesStiffness, &e.series_stiffness);
    keyed(out, ElementKey::Inertance, &e.inertance);
    if let Some(about) = &e.about {
        let _ = write!(out, " about = {}", about.value.0.keyword());
    }
    out.push_str(" }\n");
}

fn end_text(end: &End) -> String {
    let mut s = end.name.text.clone();
    if let Some(at) = &end.at {
        let _ = write!(s, " at {}", expr(at));
    }
    placement_text(&mut s, &end.side, &end.height);
    if let Some((n, _)) = end.node {
        let _ = write!(s, " node {n}");
    }
    s
}

/// A point's ` side EXPR` and ` height EXPR`, where given.
fn placement_text(s: &mut String, side: &Option<Expr>, height: &Option<Expr>) {
    if let Some(x) = side {
        let _ = write!(s, " side {}", expr(x));
    }
    if let Some(h) = height {
        let _ = write!(s, " height {}", expr(h));
    }
}

/// Binding strength, loosest first: sums, products, unary minus, powers' bases and atoms.
const SUM: u8 = 1;
const PRODUCT: u8 = 2;
const UNARY: u8 = 3;
const ATOM: u8 = 4;

/// An expression as text that parses back to the same tree.
pub fn expr(e: &Expr) -> String {
    at_least(e, SUM)
}

fn at_least(e: &Expr, min: u8) -> String {
    let (text, strength) = match &e.kind {
        ExprKind::Num(v) => (number(*v), if *v < 0.0 { UNARY } else { ATOM }),
        ExprKind::Name(n) => (n.clone(), ATOM),
        ExprKind::Call(f, args) => {
            let args: Vec<String> = args.iter().map(expr).collect();
            (format!("{}({})", f.text, args.join(", ")), ATOM)
        }
        ExprKind::Neg(a) => (format!("-{}", at_least(a, UNARY)), UNARY),
        ExprKind::Bin(op, a, b) => {
            let (sym, strength, left, right) = match op {
                BinOp::Add => ("+", SUM, SUM, PRODUCT),
                BinOp::Sub => ("-", SUM, SUM, PRODUCT),
                BinOp::Mul => ("*", PRODUCT, PRODUCT, UNARY),
                BinOp::Div => ("/", PRODUCT, PRODUCT, UNARY),
                // The base of a power is an atom; its exponent may carry a sign.
                BinOp::Pow => ("^", UNARY, ATOM, UNARY),
            };
            let text = if *op == BinOp::Pow {
                format!("{}^{}", at_least(a, left), at_least(b, right))
            } else {
                format!("{} {sym} {}", at_least(a, left), at_least(b, right))
            };
            (text, strength)
        }
    };
    if strength < min {
        format!("({text})")
    } else {
        text
    }
}

/// The shortest text that reads back as `v`.
fn number(v: f64) -> String {
    if v.is_infinite() {
        return if v > 0.0 { "1e999" } else { "-1e999" }.to_string();
    }
    let a = v.abs();
    if a != 0.0 && !(1e-5..1e15).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parser::parse;

    fn reparsed(text: &str) -> String {
        let mut e = Vec::new();
        let f = parse(&format!("let x = {text}"), 0, &mut e);
        assert!(e.is_empty(), "{e:?}");
        let Item::Param(p) = &f.items[0] else {
            panic!()
        };
        expr(&p.value)
    }

    #[test]
    fn expressions_print_with_the_parentheses_the_grammar_needs() {
        for (src, printed) in [
            ("a - (b + c)", "a - (b + c)"),
            ("(a - b) + c", "a - b + c"),
            ("2 * -x", "2 * -x"),
            ("(-a)^2", "(-a)^2"),
            ("-a^2", "-a^2"),
            ("a^-b^c", "a^-b^c"),
            ("(a*b)^(1/2)", "(a * b)^(1 / 2)"),
            ("a / (b * c)", "a / (b * c)"),
            ("sqrt(4 * kzc * mc) / 2", "sqrt(4 * kzc * mc) / 2"),
            ("1e-300 + 0.6e6 + 2e20", "1e-300 + 600000 + 2e20"),
        ] {
            let once = reparsed(src);
            assert_eq!(once, printed, "{src}");
            assert_eq!(reparsed(&once), once, "{src}");
        }
    }
}
