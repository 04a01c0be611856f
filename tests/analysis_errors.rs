//! Clear errors, not panics: bad speed, parameters and output names, singular and unstable
//! models, each naming what is wrong. The tests match the errors' kinds and fields; the
//! messages themselves are one snapshot (`error_messages`).

use railvib::model_runtime::error::IllCondition;
use railvib::model_runtime::modes::MAX_RATE;
use railvib::model_runtime::optimize::minimise;
use railvib::model_runtime::{
    AnalysisError, ErrorKind, Interpreted, MatrixKind, Model, OreB176, ParamError, Prepared,
    RmsMethod, RmsOptions,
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
        assert!(
            matches!(e, AnalysisError::BadSpeed(x) if x.to_bits() == v.to_bits()),
            "{e}"
        );
        assert_eq!(e.kind(), ErrorKind::Usage);
    }
}

#[test]
fn unknown_and_derived_parameters() {
    let e = err(Prepared::new(flexible(), &[("nosuch", 1.0)]));
    match &e {
        AnalysisError::Param(ParamError::Unknown { name, valid }) => {
            assert_eq!(name, "nosuch");
            assert_eq!(valid[..3], ["mc", "Jc", "Lc"]);
        }
        _ => panic!("{e}"),
    }
    let e = err(Prepared::new(flexible(), &[("czc", 1.0)]));
    match &e {
        AnalysisError::Param(ParamError::Derived { name, from }) => {
            assert_eq!(name, "czc");
            assert_eq!(from, &["kzc", "mc", "zeta_c"]);
        }
        _ => panic!("{e}"),
    }
    // The parameter error is the source of the analysis error.
    let source = std::error::Error::source(&e).expect("a source");
    assert_eq!(source.to_string(), e.to_string());
    let e = err(Prepared::new(flexible(), &[("mc", f64::NAN)]));
    assert!(
        matches!(&e, AnalysisError::Param(ParamError::NotFinite { name, value })
            if name == "mc" && value.is_nan()),
        "{e}"
    );
}

#[test]
fn wrong_signs_are_named_before_what_they_break() {
    // A negative stiffness would make czc = sqrt(negative): the stiffness is named first.
    for (set, what, value, allow_zero, params) in [
        (
            ("kzc", -1.0),
            "stiffness of `bogie1.secondary`",
            -2.0,
            true,
            &["kzc"][..],
        ),
        (("mc", -1.0), "mass of `carbody`", -1.0, false, &["mc"][..]),
        (
            ("fvb", -8.0),
            "frequency of mode `Tc`",
            -8.0,
            false,
            &["fvb"][..],
        ),
    ] {
        let e = err(Prepared::new(flexible(), &[set]));
        let expected = ParamError::Constraint {
            what: what.into(),
            value,
            unit: e_unit(&e),
            allow_zero,
            params: params.iter().map(|p| p.to_string()).collect(),
        };
        assert_eq!(e, AnalysisError::Param(expected), "{e}");
    }
    let e = err(Prepared::new(flexible(), &[("cmc", -2e5)]));
    assert!(
        matches!(&e, AnalysisError::Param(ParamError::Constraint { what, .. })
            if what == "damping of mode `Tc`"),
        "{e}"
    );
    // The interpreted file gives the same messages as the generated code.
    let file =
        railvib::model_runtime::Interpreted::from_file(std::path::Path::new("models/flexible.rv"))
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

/// The unit a constraint error states (its what and value are the test's subject).
fn e_unit(e: &AnalysisError) -> String {
    match e {
        AnalysisError::Param(ParamError::Constraint { unit, .. }) => unit.clone(),
        _ => panic!("{e}"),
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
    assert!(matches!(&e, AnalysisError::NotFinite { at, .. } if at.0 == "thc" && at.1 == "thc"));
    assert_eq!(e.kind(), ErrorKind::Analysis);
}

#[test]
fn extreme_parameters_are_refused_by_coordinate() {
    for (set, dof) in [
        (("zeta_b", 1e200), "bogie1.z"),
        (("mb", 1e-300), "bogie1.z"),
        (("kzc", 1e300), "zc"),
    ] {
        let e = err(Prepared::new(flexible(), &[set]));
        assert!(
            matches!(&e, AnalysisError::IllConditioned(IllCondition::Rate { dof: d, rate, .. })
                if d == dof && *rate > MAX_RATE),
            "{e}"
        );
        assert_eq!(e.kind(), ErrorKind::Analysis);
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
        e,
        AnalysisError::UnknownOutput {
            name: "roof".into(),
            valid: vec!["centre".into(), "front".into(), "rear".into()],
        }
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
}

#[test]
fn a_zero_stiffness_is_named_with_the_singular_coordinate() {
    let e = err(Prepared::new(flexible(), &[("kzc", 0.0)]));
    assert_eq!(
        e,
        AnalysisError::Singular {
            matrix: MatrixKind::K,
            dof: "zc".into(),
            zero_stiffness: vec!["bogie1.secondary".into(), "bogie2.secondary".into()],
        }
    );
    // A file names the same elements from its own layout.
    let file = Interpreted::from_file(std::path::Path::new("models/flexible.rv")).unwrap();
    assert_eq!(err(Prepared::new(&file, &[("kzc", 0.0)])), e);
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
    assert!(
        matches!(&e, AnalysisError::OutOfRange { what: "range", value, .. } if value == "0.5:0.1"),
        "{e}"
    );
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
    assert!(
        matches!(
            &e,
            AnalysisError::OutOfRange {
                what: "relative tolerance",
                ..
            }
        ),
        "{e}"
    );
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
    assert!(
        matches!(
            &e,
            AnalysisError::OutOfRange {
                what: "band (Hz)",
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(e.kind(), ErrorKind::Usage);
}

/// Every message above, as printed: the text is reviewed here, not matched in the tests.
#[test]
fn error_messages() {
    let p = Prepared::new(flexible(), &[]).unwrap();
    let mut text = String::new();
    let mut add = |e: AnalysisError| {
        text.push_str(&format!("{:?}: {e}\n", e.kind()));
    };
    add(p
        .rms(&OreB176::default(), 0.0, &RmsOptions::default())
        .unwrap_err());
    for set in [
        ("nosuch", 1.0),
        ("czc", 1.0),
        ("mc", f64::NAN),
        ("kzc", -1.0),
        ("mc", -1.0),
        ("fvb", -8.0),
        ("cmc", -2e5),
        ("hc", 1e200),
        ("zeta_b", 1e200),
        ("mb", 1e-300),
        ("kzc", 0.0),
    ] {
        add(err(Prepared::new(flexible(), &[set])));
    }
    let options = [
        RmsOptions {
            rel_tol: 0.0,
            ..Default::default()
        },
        RmsOptions {
            band_hz: Some((5.0, 1.0)),
            ..Default::default()
        },
        RmsOptions {
            band_hz: Some((1.0, 5.0)),
            method: RmsMethod::Exact,
            ..Default::default()
        },
    ];
    for opts in options {
        add(p.rms(&OreB176::default(), 50.0, &opts).unwrap_err());
    }
    let optimum = |range, output| {
        minimise(
            flexible(),
            &[],
            "zeta_c",
            range,
            output,
            50.0,
            &OreB176::default(),
            &RmsOptions::default(),
        )
        .unwrap_err()
    };
    add(optimum((0.5, 0.1), "centre"));
    add(optimum((0.1, 0.5), "roof"));
    insta::assert_snapshot!(text);
}
