//! Element ends at their own positions (`between A at X and B at Y`), elements between two
//! points of one beam, and the errors of ends that cannot be: the rows against their
//! definition, `d = w_A(x_A) - w_B(x_B)` (vertical), `phi_A(x_A) - phi_B(x_B)` (rotational),
//! `-h_A phi_A(x_A) + h_B phi_B(x_B)` (longitudinal), through the assembled stiffness
//! `K = k a a^T`.

use railvib::model_runtime::{FreeFreeMode, Interpreted, Model};

/// Two carbodies on their own springs, joined end to end by a vertical coupler, and a beam
/// carbody with an anti-bending bar below its neutral fibre and a rotational element between
/// two of its points.
const SRC: &str = r#"
vehicle pair "two carbodies joined at their ends"
param m = 30000 [kg] "carbody mass"
param J = 1.5e6 [kg m^2] "carbody pitch inertia"
param L = 20 [m] "carbody length"
param ks = 1e6 [N/m] "suspension stiffness"
param kc = 3e6 [N/m] "coupler stiffness"
param kb = 2e7 [N/m] "bar stiffness"
param hb = 0.9 [m] "bar depth below the neutral fibre"
param kr = 5e6 [N m/rad] "rotational stiffness"
body car1: rigid { mass = m inertia = J length = L at = 10.5 bounce z1 pitch th1 }
body car2: beam { mass = m inertia = J length = L at = -10.5 bounce z2 pitch th2
    mode T { order = 1 frequency = 8 damping = 4e4 } }
input w1 at 17
input w2 at 4
input w3 at -4
input w4 at -17
vertical s1 { between car1 and w1 at = 17 stiffness = ks }
vertical s2 { between car1 and w2 at = 4 stiffness = ks }
vertical s3 { between car2 and w3 at = -4 stiffness = ks }
vertical s4 { between car2 and w4 at = -17 stiffness = ks }
vertical coupler { between car1 at 0.5 and car2 at -0.5 stiffness = kc }
longitudinal bar { between car2 at -15 height -hb and car2 at -6 height -hb stiffness = kb }
rotational joint { between car2 at -14 and car2 at -7 stiffness = kr }
output front on car1 at 10.5
output rear on car2 at -10.5
"#;

fn model() -> Interpreted {
    Interpreted::from_source("pair.rv", SRC).unwrap_or_else(|d| panic!("{d}"))
}

/// `k a a^T` of one element, read off as the change of K when only its stiffness is set.
fn element_k(param: &str) -> nalgebra::DMatrix<f64> {
    let m = model();
    let with = m.system(&[]).unwrap().k;
    let without = m.system(&[(param, 0.0)]).unwrap().k;
    with - without
}

fn assert_rank_one(k_el: &nalgebra::DMatrix<f64>, stiffness: f64, a: &[f64], what: &str) {
    let n = a.len();
    for i in 0..n {
        for j in 0..n {
            let expected = stiffness * a[i] * a[j];
            let scale = stiffness * a.iter().map(|x| x * x).sum::<f64>();
            assert!(
                (k_el[(i, j)] - expected).abs() <= 1e-12 * scale,
                "{what} K[{i},{j}] = {} vs {expected}",
                k_el[(i, j)]
            );
        }
    }
}

#[test]
fn the_coordinates_are_the_two_bodies_and_the_mode() {
    assert_eq!(model().info().dofs, ["z1", "th1", "z2", "th2", "T"]);
}

#[test]
fn a_coupler_joins_two_bodies_at_their_own_points() {
    // d = w_1(0.5) - w_2(-0.5): car1's point is 10 m behind its centre, car2's 10 m ahead.
    let mode = FreeFreeMode::new(1).unwrap();
    let a = [
        1.0,
        0.5 - 10.5,
        -1.0,
        -(-0.5 + 10.5),
        -mode.shape(-0.5 + 10.5, 20.0),
    ];
    assert_rank_one(&element_k("kc"), 3e6, &a, "coupler");
}

#[test]
fn an_anti_bending_bar_sees_only_the_bending_slope() {
    // d = -h phi(x1) + h phi(x2) with h = -hb: the pitch cancels, the mode keeps
    // hb (X'(x1) - X'(x2)).
    let mode = FreeFreeMode::new(1).unwrap();
    let (x1, x2) = (-15.0 + 10.5, -6.0 + 10.5);
    let t = 0.9 * (mode.slope(x1, 20.0) - mode.slope(x2, 20.0));
    let a = [0.0, 0.0, 0.0, 0.0, t];
    assert_rank_one(&element_k("kb"), 2e7, &a, "bar");
    // The free carbody's bending frequency with the bar: (2 pi f)^2 = (k_m + kb hb^2 dX'^2) / m_m.
    let sys = model()
        .system(&[("ks", 0.0), ("kc", 0.0), ("kr", 0.0)])
        .unwrap();
    let m_m = sys.m[(4, 4)];
    let k_m = (2.0 * std::f64::consts::PI * 8.0).powi(2) * m_m;
    let expected = (k_m + 2e7 * t * t) / m_m;
    assert!((sys.k[(4, 4)] / m_m / expected - 1.0).abs() < 1e-12);
}

#[test]
fn a_rotational_element_between_two_points_of_a_beam() {
    let mode = FreeFreeMode::new(1).unwrap();
    let t = mode.slope(-14.0 + 10.5, 20.0) - mode.slope(-7.0 + 10.5, 20.0);
    assert_rank_one(&element_k("kr"), 5e6, &[0.0, 0.0, 0.0, 0.0, t], "joint");
}

#[test]
fn the_element_at_is_optional_when_every_body_end_has_its_own() {
    // The same coupler written with the element's `at` for one end: the same matrices.
    let alt = SRC.replace(
        "between car1 at 0.5 and car2 at -0.5 stiffness = kc",
        "between car1 at 0.5 and car2 at = -0.5 stiffness = kc",
    );
    let b = Interpreted::from_source("alt.rv", &alt).unwrap_or_else(|d| panic!("{d}"));
    assert_eq!(b.system(&[]).unwrap(), model().system(&[]).unwrap());
}

#[test]
fn a_point_off_its_body_is_refused() {
    // car2 spans -20.5..-0.5: an end at +0.5 of car2 lies outside it.
    let bad = SRC.replace("and car2 at -0.5", "and car2 at 0.5");
    let d = Interpreted::from_source("bad.rv", &bad).unwrap_err();
    assert_eq!(d.errors.len(), 1, "{d}");
}
