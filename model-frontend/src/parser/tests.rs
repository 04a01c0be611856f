//! The parser's tests.

use super::*;

fn ok(text: &str) -> File {
    let mut e = Vec::new();
    let f = parse(text, 0, &mut e);
    assert!(e.is_empty(), "{e:?}");
    f
}

fn errs(text: &str) -> Vec<Diagnostic> {
    let mut e = Vec::new();
    parse(text, 0, &mut e);
    e
}

#[test]
fn parses_precedence_and_power_right_assoc() {
    let f = ok("let x = -a + b*c^2^d / 2");
    let Item::Param(p) = &f.items[0] else {
        panic!()
    };
    let ExprKind::Bin(BinOp::Add, l, r) = &p.value.kind else {
        panic!("{:?}", p.value)
    };
    assert!(matches!(l.kind, ExprKind::Neg(_)));
    let ExprKind::Bin(BinOp::Div, m, _) = &r.kind else {
        panic!()
    };
    let ExprKind::Bin(BinOp::Mul, _, pw) = &m.kind else {
        panic!()
    };
    let ExprKind::Bin(BinOp::Pow, _, e) = &pw.kind else {
        panic!()
    };
    assert!(matches!(e.kind, ExprKind::Bin(BinOp::Pow, _, _)));
}

#[test]
fn parses_bodies_elements_inputs_outputs() {
    let f = ok(r#"
            vehicle v "doc"
            param m = 1 [kg] "mass"
            body car: beam { mass = m inertia = 2*m length = 20 at = 0 bounce z pitch th
                mode T { order = 1 frequency = 8 damping = 10 modal_mass as mm } }
            input w1 at 5
            output c on car at 0 "centre"
            longitudinal l1 { between car height -1.3 and w1 at = 5 stiffness = 1 damping = 2 }
        "#);
    assert_eq!(f.vehicle.as_ref().unwrap().0.text, "v");
    assert_eq!(f.items.len(), 5);
    let Item::Body(b) = &f.items[1] else { panic!() };
    assert_eq!(b.modes[0].modal_mass.as_ref().unwrap().text, "mm");
    let Item::Element(e) = &f.items[4] else {
        panic!()
    };
    assert!(e.between.as_ref().unwrap().value.0.height.is_some());
}

#[test]
fn reports_every_syntax_error_and_recovers() {
    let e = errs(
            "param a = \nparam b = 2\nbogus line\nbody x: rigid { mass = 1 colour = red at = 0 }\nbody y: squishy {}\n",
        );
    let msgs: Vec<_> = e.iter().map(|d| d.message.as_str()).collect();
    assert_eq!(e.len(), 4, "{msgs:?}");
    assert!(msgs[0].starts_with("expected an expression"));
    assert!(msgs[1].contains("expected a declaration, found `bogus`"));
    assert!(msgs[2].contains("unexpected `colour` in body"));
    assert!(e[2].help.as_ref().unwrap().contains("mass, inertia"));
    assert!(msgs[3].contains("body kind"));
}

#[test]
fn parses_composition_and_recovers_inside_an_assembly() {
    let f = ok(r#"
            vehicle v "doc"
            extends "base.rv"
            without a, b.c
            assembly bogie(x, car) { body frame: rigid { mass = 1 bounce z } use inner i(y = x) }
            use bogie front(x = 2 * a, car = carbody)
        "#);
    assert_eq!(f.items.len(), 4);
    let Item::Assembly(a) = &f.items[2] else {
        panic!()
    };
    assert_eq!((a.args.len(), a.items.len()), (2, 2));
    let Item::Use(u) = &f.items[3] else { panic!() };
    assert_eq!((u.instance.text.as_str(), u.args.len()), ("front", 2));
    // A mistake inside an assembly: one error, the assembly's other items and the next
    // declaration still read.
    let e = errs("assembly q(x) { body b: squishy {} input w at x }\nparam p = 1\n");
    assert_eq!(e.len(), 1, "{e:?}");
    let mut errors = Vec::new();
    let f = parse(
        "assembly q(x) { body b: squishy {} input w at x }\nparam p = 1\n",
        0,
        &mut errors,
    );
    let Item::Assembly(a) = &f.items[0] else {
        panic!()
    };
    assert_eq!((a.items.len(), f.items.len()), (1, 2));
}

#[test]
fn duplicate_keys_are_errors() {
    let e = errs("body x: rigid { mass = 1 mass = 2 }");
    assert_eq!(e.len(), 1);
    assert!(e[0].message.contains("`mass` given twice"));
}
