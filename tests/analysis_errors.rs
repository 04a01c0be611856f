//! Clear errors, not panics: bad speed, parameters and output names, singular and unstable
//! models, each naming what is wrong.

use railvib::model_runtime::optimize::minimise;
use railvib::model_runtime::{
    AnalysisError, DynModel, Interpreted, OreB176, ParamError, Prepared, RmsOptions,
};

fn flexible() -> &'static dyn DynModel {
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
    for v in [0.0, -10.0, f64::NAN, f64::INFINITY] {
        let e = p
            .rms(&OreB176::default(), v, &RmsOptions::default())
            .unwrap_err();
        assert!(matches!(e, AnalysisError::BadSpeed(_)), "{e}");
        assert!(e.to_string().contains("must be positive"));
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
fn non_finite_derived_values_are_named() {
    // sqrt of a negative stiffness: czc is NaN, so C is not finite.
    let e = err(Prepared::new(flexible(), &[("kzc", -1.0)]));
    assert!(
        matches!(e, AnalysisError::NotFinite { matrix: "C", .. }),
        "{e}"
    );
    assert!(e.to_string().contains("C[zc, zc] is not finite"), "{e}");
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
    let e = err(Prepared::new(&model as &dyn DynModel, &[]));
    assert_eq!(
        e,
        AnalysisError::Singular {
            matrix: "K",
            dof: "th".into()
        }
    );
    assert!(e.to_string().contains("coordinate `th` is unrestrained"));
}

#[test]
fn unstable_mode_is_named() {
    // Negative modal damping of the carbody makes its bending mode grow.
    let e = err(Prepared::new(flexible(), &[("cmc", -2e5)]));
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
