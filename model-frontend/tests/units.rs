//! Units and dimensions end to end: values converted to SI give the same matrices as the SI
//! file, parameters without units take their uses' dimensions, and wrong dimensions are
//! refused with the uses that disagree labelled.

use model_frontend::{check, Code};

/// A two-mass vehicle whose parameters are written with `units` (mass, stiffness, damping,
/// inertia, length), each a `(value, unit)` pair.
fn vehicle(units: [(&str, &str); 5]) -> String {
    let [(m, mu), (k, ku), (c, cu), (j, ju), (l, lu)] = units;
    format!(
        "vehicle v \"two bodies\"\n\
         param m = {m} [{mu}] \"carbody mass\"\n\
         param k = {k} [{ku}] \"suspension stiffness\"\n\
         param c = {c} [{cu}] \"suspension damping\"\n\
         param j = {j} [{ju}] \"pitch inertia\"\n\
         param l = {l} [{lu}] \"half the bogie spacing\"\n\
         body car: rigid {{ mass = m inertia = j bounce z pitch th }}\n\
         input w1 at l\ninput w2 at -l\n\
         vertical s1 {{ between car and w1 at = l stiffness = k damping = c }}\n\
         vertical s2 {{ between car and w2 at = -l stiffness = k damping = c }}\n\
         output front on car at l\n"
    )
}

#[test]
fn values_in_other_units_give_the_si_matrices() {
    let si = check(
        "si.rv",
        &vehicle([
            ("36000", "kg"),
            ("3.5e6", "N/m"),
            ("2e4", "N s/m"),
            ("1.8e6", "kg m^2"),
            ("9.5", "m"),
        ]),
    )
    .unwrap();
    let other = check(
        "other.rv",
        &vehicle([
            ("36", "t"),
            ("3.5e3", "kN/m"),
            ("20", "kN s/m"),
            ("1800", "t m^2"),
            ("9500", "mm"),
        ]),
    )
    .unwrap();
    assert_eq!(
        si.numeric_text(&si.defaults()),
        other.numeric_text(&other.defaults())
    );
    let k = other.vehicle.param("k").unwrap();
    assert_eq!(k.written, Some((3500.0, "kN/m".to_string())));
    assert_eq!(k.unit, "N/m");
    let k_si = si.vehicle.param("k").unwrap();
    assert_eq!((k_si.written.clone(), k_si.unit.as_str()), (None, "N/m"));
}

#[test]
fn a_parameter_without_a_unit_takes_the_dimension_of_its_uses() {
    let text = "vehicle q \"q\"\nparam m = 1000 \"mass\"\nparam f = 1.2 \"frequency\"\n\
                param zeta = 0.2 \"ratio\"\nlet k = m * (2 * pi * f)^2\n\
                let c = 2 * zeta * sqrt(k * m)\nbody car: rigid { mass = m bounce z }\n\
                input w at 0\nvertical s { between car and w at = 0 stiffness = k damping = c }\n\
                output top on car at 0\n";
    let model = check("q.rv", text).unwrap();
    let unit = |n: &str| model.vehicle.param(n).unwrap().unit.clone();
    assert_eq!(
        (unit("m"), unit("k"), unit("c"), unit("f"), unit("zeta")),
        (
            "kg".into(),
            "N/m".into(),
            "N s/m".into(),
            "Hz".into(),
            String::new()
        )
    );
}

#[test]
fn the_issue_examples_are_refused_or_converted() {
    // A stiffness in kN/m is 1000 N/m per unit, not 1.
    let k = check(
        "kn.rv",
        "vehicle q \"q\"\nparam m = 1000 [kg] \"m\"\nparam kz = 3.5e3 [kN/m] \"k\"\n\
         body car: rigid { mass = m bounce z }\ninput w at 0\n\
         vertical s { between car and w at = 0 stiffness = kz }\noutput top on car at 0\n",
    )
    .unwrap();
    assert_eq!(k.symbolic.k.get(0, 0).eval(&k.defaults()), 3.5e6);
    // A mass given in N/m.
    let d = check(
        "mc.rv",
        "vehicle q \"q\"\nparam mc = 36000 [N/m] \"m\"\nparam k = 4e4 [N/m] \"k\"\n\
         body car: rigid { mass = mc bounce z }\ninput w at 0\n\
         vertical s { between car and w at = 0 stiffness = k }\noutput top on car at 0\n",
    )
    .unwrap_err();
    assert_eq!(d.errors.len(), 1, "{d}");
    assert_eq!(d.errors[0].code, Code::Dimension);
    let text = d.to_string();
    assert!(
        text.contains("the `mass` of `car` must be in kg, found N/m")
            && text.contains("mc.rv:4:26")
            && text.contains("`mc` is declared in N/m here"),
        "{text}"
    );
}

#[test]
fn a_let_of_a_constant_converts_and_a_rotational_element_takes_n_m() {
    let text = "vehicle q \"q\"\nparam m = 1000 [kg] \"m\"\nparam j = 500 [kg m^2] \"j\"\n\
                param k = 4e4 [N/m] \"k\"\nparam d = 1.5 [m] \"d\"\nlet kt = 2 [kN m/rad] \"torsion\"\n\
                body a: rigid { mass = m inertia = j bounce za pitch ta }\n\
                body b: rigid { mass = m inertia = j at = 5 bounce zb pitch tb }\n\
                input w1 at 1\ninput w2 at -1\ninput w3 at 6\ninput w4 at 4\n\
                vertical s1 { between a and w1 at = 1 stiffness = k }\n\
                vertical s2 { between a and w2 at = -1 stiffness = k }\n\
                vertical s3 { between b and w3 at = 6 stiffness = k }\n\
                vertical s4 { between b and w4 at = 4 stiffness = k }\n\
                rotational r1 { between a and b at = 2.5 stiffness = kt + 2 * k * d^2 }\n\
                output top on a at 0\n";
    let model = check("r.rv", text).unwrap();
    let kt = model.vehicle.param("kt").unwrap();
    let model_frontend::ir::ParamValue::Derived(p) = &kt.value else {
        panic!("{kt:?}")
    };
    assert_eq!(p.as_constant(), Some(2000.0));
}
