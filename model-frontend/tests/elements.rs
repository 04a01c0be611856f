//! Element coefficients: `stiffness`, `damping` and `inertance` are each zero when absent.

use model_frontend::check;

/// A quarter car on a tyre, its suspension the element `SUSPENSION`.
fn quarter(suspension: &str) -> String {
    format!(
        r#"vehicle q "a body on a tyre and a damper"
param m = 1000 [kg] "mass"
param kt = 2e5 [N/m] "tyre stiffness"
param c = 3e3 [N s/m] "damping"
param ks = 5e6 [N/m] "end-mount stiffness"
body car: rigid {{ mass = m bounce z }}
input w at 0
vertical tyre {{ between car and w at = 0 stiffness = kt }}
vertical damper {{ between car and w at = 0 {suspension} }}
output top on car at 0
"#
    )
}

#[test]
fn a_damper_only_element_adds_nothing_to_the_stiffness() {
    let m = check("q.rv", &quarter("damping = c")).unwrap_or_else(|d| panic!("{d}"));
    let s = &m.symbolic;
    assert_eq!(s.k.get(0, 0).to_string(), "kt");
    assert_eq!(s.c.get(0, 0).to_string(), "c");
    assert_eq!(s.ku.get(0, 0).to_string(), "-kt");
}

#[test]
fn a_damper_in_series_without_stiffness_is_one_with_zero_stiffness() {
    let omitted = check("q.rv", &quarter("damping = c series_stiffness = ks"))
        .unwrap_or_else(|d| panic!("{d}"));
    let zero = check(
        "q.rv",
        &quarter("stiffness = 0 damping = c series_stiffness = ks"),
    )
    .unwrap_or_else(|d| panic!("{d}"));
    // The damper's internal coordinate follows the body's.
    assert_eq!(omitted.vehicle.dofs.len(), 2);
    assert_eq!(omitted.symbolic_text(), zero.symbolic_text());
    let d = omitted.defaults();
    assert_eq!(
        omitted.numeric_text(&d),
        zero.numeric_text(&zero.defaults())
    );
    // Only the tyre and the series spring stiffen the body: kt + ks, nothing else.
    let k = omitted.symbolic.k.get(0, 0);
    assert_eq!(k.eval(&d), 2e5 + 5e6);
    let mut params = k.params();
    params.sort();
    assert_eq!(params, ["ks", "kt"]);
}
