//! Clear errors, not panics: bad speed, parameters and output names, singular and unstable
//! models, each naming what is wrong.

use railvib::model_runtime::optimize::minimise;
use railvib::model_runtime::{
    AnalysisError, Interpreted, MatrixKind, Model, OreB176, ParamError, Prepared, RmsOptions,
};

fn flexible() -> &'static dyn Model {
    railvib::models::find("flexible").unwrap()
}

fn err(r: Result<Prepared, AnalysisError>) -> AnalysisError {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => e,
    }
}

#[test]
fn speed_must_be_positive_and_finite() {
    let p = Prepared::new(flexible(), &[]).unwrap();
    for v in [0.0, -10.0, f64::NAN, f64::INFINITY, 1e-9, 1e9] {
        let e = p
            .rms(&OreB176::default(), v, &RmsOptions::default())
            .unwrap_err();
        assert!(matches!(e, AnalysisError::BadSpeed(_)), "{e}");
        assert!(
            e.to_string()
                .contains("railway speeds lie in 0.01..300 m/s"),
            "{e}"
        );
    }
}

#[test]
fn unknown_and_derived_parameters() {
    let e = err(Prepared::new(flexible(), &[("nosuch", 1.0)]));
    let text = e.to_string();
    assert!(
        text.contains("unknown parameter `nosuch`") && text.contains("mc, Jc, Lc"),
        "{text}"
    );
    let e = err(Prepared::new(flexible(), &[("czc", 1.0)]));
    assert!(
        matches!(e, AnalysisError::Param(ParamError::Derived { .. })),
        "{e}"
    );
    assert!(
        e.to_string().contains("set `kzc`, `mc`, `zeta_c` instead"),
        "{e}"
    );
    let e = err(Prepared::new(flexible(), &[("mc", f64::NAN)]));
    assert!(e.to_string().contains("`mc` is NaN"), "{e}");
}

#[test]
fn wrong_signs_are_named_before_what_they_break() {
    // A negative stiffness would make czc = sqrt(negative): the stiffness is named first.
    let e = err(Prepared::new(flexible(), &[("kzc", -1.0)]));
    assert!(
        matches!(e, AnalysisError::Param(ParamError::Constraint { .. })),
        "{e}"
    );
    let text = e.to_string();
    assert!(
        text.contains("stiffness of `secondary1` is -2 N/m; it must not be negative")
            && text.contains("`kzc`"),
        "{text}"
    );
    let e = err(Prepared::new(flexible(), &[("mc", -1.0)]));
    assert!(
        e.to_string()
            .contains("mass of `carbody` is -1 kg; it must be positive"),
        "{e}"
    );
    let e = err(Prepared::new(flexible(), &[("fvb", -8.0)]));
    assert!(
        e.to_string().contains("frequency of mode `Tc` is -8 Hz"),
        "{e}"
    );
    let e = err(Prepared::new(flexible(), &[("cmc", -2e5)]));
    assert!(e.to_string().contains("damping of mode `Tc`"), "{e}");
    // The interpreted file gives the same messages as the generated code.
    let file = railvib::model_runtime::Interpreted::from_source(
        "flexible.rv",
        include_str!("../models/flexible.rv"),
    )
    .unwrap();
    for set in [
        ("kzc", -1.0),
        ("mc", -1.0),
        ("fvb", -8.0),
        ("cmc", -2e5),
        ("Lc", 0.0),
    ] {
        let a = err(Prepared::new(flexible(), &[set])).to_string();
        let b = err(Prepared::new(&file, &[set])).to_string();
        assert_eq!(a, b);
    }
}

#[test]
fn non_finite_matrices_are_named() {
    // Finite parameters whose products overflow: C is not finite.
    let e = err(Prepared::new(flexible(), &[("hc", 1e200)]));
    assert!(
        matches!(
            e,
            AnalysisError::NotFinite {
                matrix: MatrixKind::C,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("C[thc, thc] is not finite"), "{e}");
}

#[test]
fn extreme_parameters_are_refused_by_coordinate() {
    for (set, dof) in [
        (("zeta_b", 1e200), "zb1"),
        (("mb", 1e-300), "zb1"),
        (("kzc", 1e300), "zc"),
    ] {
        let e = err(Prepared::new(flexible(), &[set]));
        let text = e.to_string();
        assert!(
            text.contains(&format!("coordinate `{dof}`")) && text.contains("100 kHz"),
            "{text}"
        );
    }
}

#[test]
fn unknown_output_lists_the_valid_ones() {
    let e = minimise(
        flexible(),
        &[],
        "zeta_c",
        (0.1, 0.5),
        "roof",
        50.0,
        &OreB176::default(),
        &RmsOptions::default(),
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "unknown output `roof`; valid outputs: centre, front, rear"
    );
}

#[test]
fn unrestrained_coordinate_is_named() {
    // The body's pitch is held by nothing: K is singular in `th`.
    let src = r#"
        vehicle loose "a body on one central spring"
        param m = 1000 [kg] "mass"
        body car: rigid { mass = m inertia = 500 bounce z pitch th }
        input w at 0
        vertical spring { between car and w at = 0 stiffness = 1e5 damping = 1e3 }
        output top on car at 0
    "#;
    let model = Interpreted::from_source("loose.rv", src).unwrap();
    let e = err(Prepared::new(&model as &dyn Model, &[]));
    assert_eq!(
        e,
        AnalysisError::Singular {
            matrix: MatrixKind::K,
            dof: "th".into(),
            zero_stiffness: vec![],
        }
    );
    assert!(e.to_string().contains("coordinate `th` is unrestrained"));
}

#[test]
fn a_zero_stiffness_is_named_with_the_singular_coordinate() {
    let e = err(Prepared::new(flexible(), &[("kzc", 0.0)]));
    let text = e.to_string();
    assert!(
        text.contains("K is singular: coordinate `zc`")
            && text.contains(
                "elements with zero stiffness at these parameters: secondary1, secondary2"
            ),
        "{text}"
    );
}

#[test]
fn unstable_mode_is_named() {
    // Negative modal damping of the carbody makes its bending mode grow. The DSL refuses a
    // negative damping, so the matrices are edited directly: the check guards any system.
    use railvib::model_runtime::modes::{eigen, modes};
    let mut sys = flexible().build(&[]).unwrap().to_dyn();
    let dofs = &flexible().info().dofs;
    let tc = dofs.iter().position(|d| d == "Tc").unwrap();
    sys.c[(tc, tc)] = -2e5;
    let e = eigen(&sys, dofs)
        .and_then(|eig| modes(&sys, &eig, dofs))
        .unwrap_err();
    match &e {
        AnalysisError::Unstable { frequency_hz, dof } => {
            assert!((7.5..8.5).contains(frequency_hz), "{e}");
            assert_eq!(dof, "Tc");
        }
        _ => panic!("{e}"),
    }
}

#[test]
fn bad_ranges_and_tolerances() {
    let e = minimise(
        flexible(),
        &[],
        "zeta_c",
        (0.5, 0.1),
        "centre",
        50.0,
        &OreB176::default(),
        &RmsOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("need finite low < high"), "{e}");
    let p = Prepared::new(flexible(), &[]).unwrap();
    let e = p
        .rms(
            &OreB176::default(),
            50.0,
            &RmsOptions {
                rel_tol: 0.0,
                ..Default::default()
            },
        )
        .unwrap_err();
    assert!(e.to_string().contains("tolerance"), "{e}");
    let e = p
        .rms(
            &OreB176::default(),
            50.0,
            &RmsOptions {
                band_hz: Some((5.0, 1.0)),
                ..Default::default()
            },
        )
        .unwrap_err();
    assert!(e.to_string().contains("band"), "{e}");
}
