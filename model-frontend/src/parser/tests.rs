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

/// The messages of `text`'s errors, and their helps.
fn messages(text: &str) -> Vec<(String, String)> {
    errs(text)
        .into_iter()
        .map(|d| (d.message, d.help.unwrap_or_default()))
        .collect()
}

#[test]
fn a_keyword_as_any_name_is_one_error_and_stands_as_the_name() {
    for (text, noun) in [
        ("body body: rigid { mass = 1 bounce z }", "a body"),
        ("param use = 1", "a parameter"),
        ("input output at 0", "an input"),
        ("output vertical on car at 0", "an output"),
        ("body car: rigid { mass = 1 bounce body }", "a coordinate"),
        ("vertical let { between car and w at = 0 }", "an element"),
        ("assembly without(x) { }", "an assembly"),
        ("assembly q(x, body) { }", "an argument"),
        ("use q input(x = 1)", "an instance"),
        (
            "vertical s { between body and w at = 0 }",
            "a body or input",
        ),
    ] {
        let e = messages(&format!("{text}\nparam after = 1\n"));
        let kw = text
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| is_keyword(w))
            .nth(1)
            .unwrap();
        assert_eq!(e.len(), 1, "{text}: {e:?}");
        assert_eq!(
            e[0].0,
            format!("`{kw}` is a keyword and cannot name {noun}")
        );
        assert!(
            e[0].1.starts_with("choose another name, such as `"),
            "{e:?}"
        );
    }
    let e = errs("body body: beam { mass = 1 }");
    assert_eq!(e[0].code, Code::ReservedName);
    assert!(e[0].help.as_ref().unwrap().contains("`carbody`"));
    // At the start of a line a keyword starts the next declaration: the name is missing.
    let e = messages("output top on\nbody car: rigid { mass = 1 }");
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "expected a body name, found `body`");
}

#[test]
fn a_keyword_in_an_expression_says_it_is_one() {
    let e = errs("use bogie front(x = 2, car = body, lead = w1)\nparam p = 1\n");
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].code, Code::ReservedName);
    assert_eq!(
        e[0].message,
        "`body` is a keyword and cannot appear in an expression"
    );
    // Alone on its line it is the next declaration, as before.
    let e = messages("param a =\nbody x: rigid { mass = 1 }");
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(e[0].0.starts_with("expected an expression"), "{e:?}");
}

#[test]
fn an_exponent_after_a_space_is_one_error_showing_the_number() {
    for (text, exponent, fixed) in [
        ("param k = 3.5 e6 [N/m]", "e6", "3.5e6"),
        ("param k = 3.5 E+6", "E+6", "3.5E+6"),
        ("param k = 2 e - 3", "e-3", "2e-3"),
        ("body car: rigid { mass = 3.6 E4 bounce z }", "E4", "3.6E4"),
    ] {
        let e = messages(&format!("{text}\nparam after = 1\n"));
        assert_eq!(e.len(), 1, "{text}: {e:?}");
        assert!(
            e[0].0.contains(&format!("and its exponent `{exponent}`")),
            "{e:?}"
        );
        assert_eq!(
            e[0].1,
            format!("write the exponent without a space: `{fixed}`")
        );
    }
    // A name after an operator is no exponent.
    assert!(errs("let k = 3.5 * e6").is_empty());
}

#[test]
fn a_unit_without_brackets_is_one_error_showing_them() {
    for (text, unit, fixed) in [
        ("param k = 3.5e6 N/m \"stiffness\"", "N/m", "3.5e6 [N/m]"),
        ("param J = 2 * 1e3 kg m^2", "kg m^2", "2 * 1e3 [kg m^2]"),
        ("param c = 1e4 N s/m", "N s/m", "1e4 [N s/m]"),
        ("param f = 8 Hz", "Hz", "8 [Hz]"),
        (
            "body car: rigid { mass = 36000 kg bounce z }",
            "kg",
            "36000 [kg]",
        ),
        ("input w1 at 9.5 m", "m", "9.5 [m]"),
    ] {
        let e = messages(&format!("{text}\nparam after = 1\n"));
        assert_eq!(e.len(), 1, "{text}: {e:?}");
        assert_eq!(e[0].0, format!("a unit without brackets: `{unit}`"));
        assert_eq!(e[0].1, format!("write units in brackets: `{fixed}`"));
    }
}

#[test]
fn a_missing_equals_sign_shows_the_fixed_text() {
    for (text, key, fixed) in [
        ("param k 3", "k", "param k = 3"),
        ("let c 2 * k", "c", "let c = 2 * k"),
        (
            "body car: rigid { mass 36000 bounce z }",
            "mass",
            "mass = 36000",
        ),
        (
            "vertical s { between car and w at = 0 stiffness 1e6 damping = 2 }",
            "stiffness",
            "stiffness = 1e6",
        ),
    ] {
        let e = messages(&format!("{text}\nparam after = 1\n"));
        assert_eq!(e.len(), 1, "{text}: {e:?}");
        assert_eq!(e[0].0, format!("expected `=` after `{key}`"));
        assert_eq!(e[0].1, format!("write `{fixed}`"));
    }
    // Nothing like a value after the key: the plain error.
    let e = messages("body car: rigid { mass }");
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "expected `=` after `mass`, found `}`");
}

#[test]
fn arguments_have_defaults_and_go_by_position_or_name() {
    let f = ok("assembly b(x, car, kz = 2 * k, trail) { }\nuse b front(2.5, carbody, kz = 2e6)");
    let Item::Assembly(a) = &f.items[0] else {
        panic!()
    };
    let defaults: Vec<bool> = a.args.iter().map(|(_, d)| d.is_some()).collect();
    assert_eq!(defaults, [false, false, true, false]);
    let Item::Use(u) = &f.items[1] else { panic!() };
    let named: Vec<Option<&str>> = u
        .args
        .iter()
        .map(|(n, _)| n.as_ref().map(|n| n.text.as_str()))
        .collect();
    assert_eq!(named, [None, None, Some("kz")]);
    // Printed back, they parse to the same.
    let printed = crate::compose::print(&f, "");
    assert!(
        printed.contains("assembly b(x, car, kz = 2 * k, trail) {"),
        "{printed}"
    );
    assert!(
        printed.contains("use b front(2.5, carbody, kz = 2000000)"),
        "{printed}"
    );
    assert_eq!(crate::compose::print(&ok(&printed), ""), printed);
}
