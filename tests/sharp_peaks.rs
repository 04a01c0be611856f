//! Never silently wrong: an undamped mode is an unbounded RMS under every method, a sharp
//! resonance is integrated whole by the quadrature with an error estimate that bounds its
//! true error, and inputs far apart do not alias.

use railvib::model_runtime::error::Unbounded;
use railvib::model_runtime::optimize::minimise;
use railvib::model_runtime::sweep::speed_sweep;
use railvib::model_runtime::{
    comfort, kmh, AnalysisError, ErrorKind, Interpreted, OreB176, Prepared, RmsMethod, RmsOptions,
    Weighting,
};

const SDOF: &str = include_str!("models/sdof.rv");

fn sdof() -> Interpreted {
    Interpreted::from_source("sdof.rv", SDOF).unwrap()
}

fn opts(method: RmsMethod) -> RmsOptions {
    RmsOptions {
        method,
        ..Default::default()
    }
}

fn rms(model: &Interpreted, c: f64, o: &RmsOptions) -> Result<(f64, f64), AnalysisError> {
    let p = Prepared::new(model, &[("c", c)])?;
    let r = p.rms(&OreB176::default(), kmh(100.0), o)?;
    Ok((r.rms[0], r.error[0]))
}

fn is_undamped_mode(e: &AnalysisError) -> bool {
    matches!(
        e,
        AnalysisError::Unbounded(Unbounded::UndampedMode { dof, output, .. })
            if dof == "z" && output == "top"
    )
}

#[test]
fn an_undamped_mode_is_unbounded_under_every_method_and_analysis() {
    let model = sdof();
    for method in [
        RmsMethod::Auto,
        RmsMethod::Exact,
        RmsMethod::Quadrature,
        RmsMethod::Modal,
    ] {
        let e = rms(&model, 0.0, &opts(method)).unwrap_err();
        assert!(is_undamped_mode(&e), "{method}: {e}");
        assert_eq!(e.kind(), ErrorKind::Analysis);
        let text = e.to_string();
        assert!(
            text.contains("1.0066 Hz") && text.contains("damp it"),
            "{text}"
        );
    }
    let p = Prepared::new(&model, &[("c", 0.0)]).unwrap();
    let e =
        comfort::comfort(&p, &OreB176::default(), kmh(100.0), Weighting::WbEn12299).unwrap_err();
    assert!(is_undamped_mode(&e), "{e}");
    let e = speed_sweep(
        &model,
        &[("c", 0.0)],
        &[kmh(80.0), kmh(100.0)],
        &OreB176::default(),
        &RmsOptions::default(),
    )
    .unwrap_err();
    assert!(is_undamped_mode(&e), "{e}");
    // The optimiser meets it at the bound c = 0 of its range.
    let e = minimise(
        &model,
        &[],
        "c",
        (0.0, 10.0),
        "top",
        kmh(100.0),
        &OreB176::default(),
        &RmsOptions::default(),
    )
    .unwrap_err();
    assert!(is_undamped_mode(&e), "{e}");
    // A displacement RMS diverges just the same.
    let e = rms(
        &model,
        0.0,
        &RmsOptions {
            quantity: railvib::model_runtime::Quantity::Displacement,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(is_undamped_mode(&e), "{e}");
    // The gradient gives the same reason.
    let e = p
        .rms_gradient(
            &OreB176::default(),
            kmh(100.0),
            &RmsOptions::default(),
            &["k"],
        )
        .unwrap_err();
    assert!(is_undamped_mode(&e), "{e}");
}

#[test]
fn a_band_or_output_that_misses_the_undamped_mode_is_bounded() {
    let model = sdof();
    // The mode is at 1.0066 Hz: a band above it excludes the divergence.
    let band = RmsOptions {
        band_hz: Some((2.0, 20.0)),
        ..Default::default()
    };
    let (x, e) = rms(&model, 0.0, &band).unwrap();
    assert!(x.is_finite() && x > 0.0 && e <= 1e-6 * x, "{x} +- {e}");
}

#[test]
fn a_lightly_damped_mass_follows_the_inverse_square_root_law() {
    let model = sdof();
    let exact = |c: f64| rms(&model, c, &opts(RmsMethod::Exact)).unwrap().0;
    // The reproducer: the quadrature gave 3325.6 (half the peak's variance lost).
    let (auto, _) = rms(&model, 1e-6, &RmsOptions::default()).unwrap();
    assert!((auto / 4703.064 - 1.0).abs() < 1e-5, "{auto}");
    // var(c) c = A + B c + O(c^2): from c = 1e-4 and 1e-5, c = 1e-6 is predicted to 1e-9.
    let (v4, v5, v6) = (
        exact(1e-4).powi(2),
        exact(1e-5).powi(2),
        exact(1e-6).powi(2),
    );
    let b = (v4 * 1e-4 - v5 * 1e-5) / (1e-4 - 1e-5);
    let a = v5 * 1e-5 - b * 1e-5;
    let predicted = ((a + b * 1e-6) / 1e-6).sqrt();
    assert!(
        (v6.sqrt() / predicted - 1.0).abs() < 1e-8,
        "{} vs {predicted}",
        v6.sqrt()
    );
}

#[test]
fn the_quadrature_error_estimate_bounds_its_true_error_down_to_tiny_damping() {
    let model = sdof();
    for c in [2e3, 1e1, 1e-1, 1e-2, 1e-4, 1e-6, 1e-7] {
        let (exact, _) = rms(&model, c, &opts(RmsMethod::Exact)).unwrap();
        let loose = RmsOptions {
            method: RmsMethod::Quadrature,
            allow_unconverged: true,
            ..Default::default()
        };
        let (quad, estimate) = rms(&model, c, &loose).unwrap();
        let error = (quad - exact).abs();
        assert!(
            error <= estimate,
            "c = {c}: quadrature {quad} +- {estimate}, exact {exact}"
        );
        // Never the half-peak of old: within its tolerance, or within the rounding bound.
        assert!(error <= 1e-5 * exact, "c = {c}: {quad} vs {exact}");
    }
}

#[test]
fn the_quadrature_refuses_what_double_precision_cannot_give_it() {
    // zeta = 7.9e-12: the direct solve loses 1 / zeta to rounding near the resonance, beyond
    // the default tolerance, so the quadrature says it did not converge.
    let model = sdof();
    let e = rms(&model, 1e-7, &opts(RmsMethod::Quadrature)).unwrap_err();
    assert!(
        matches!(e, AnalysisError::NotConverged { ref output, .. } if output == "top"),
        "{e}"
    );
    assert_eq!(e.kind(), ErrorKind::Analysis);
}

#[test]
fn inputs_far_apart_do_not_alias_in_the_quadrature() {
    // Two inputs 2e12 m apart: their cross term oscillates 1e12 times over the band and
    // integrates to nothing; the quadrature bounds it instead of sampling it.
    let text = "vehicle two \"two inputs far apart\"\n\
        param k = 1e6 [N/m]\n\
        body mass: rigid { mass = 1000 inertia = 2e27 at = 0 bounce z pitch th }\n\
        input a at 1e12\n\
        input b at -1e12\n\
        vertical s1 { between mass and a at = 1e12 stiffness = k damping = 2e4 }\n\
        vertical s2 { between mass and b at = -1e12 stiffness = k damping = 2e4 }\n\
        output top on mass at 0\n";
    let model = Interpreted::from_source("two.rv", text).unwrap();
    let p = Prepared::new(&model, &[]).unwrap();
    let at = |m| p.rms(&OreB176::default(), kmh(100.0), &opts(m)).unwrap();
    let (exact, quad) = (at(RmsMethod::Exact), at(RmsMethod::Quadrature));
    let error = (quad.rms[0] - exact.rms[0]).abs();
    assert!(
        error <= quad.error[0] && quad.error[0] <= 1e-6 * exact.rms[0],
        "{quad:?} vs {exact:?}"
    );
}
