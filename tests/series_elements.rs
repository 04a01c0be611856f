//! Dampers in series with springs: the massless internal coordinate, against closed forms
//! (the three-element mount), compiled against interpreted, and the exact RMS, the modes and
//! the time domain on it.

use num_complex::Complex64;
use railvib::model_runtime::{
    kmh, Interpreted, LinearSystem, Model, OreB176, Prepared, RmsMethod, RmsOptions,
};

model_macro::vehicle!(ThreeElement = "tests/models/three_element.rv");

const SRC: &str = include_str!("models/three_element.rv");

fn file() -> Interpreted {
    Interpreted::from_source("three_element.rv", SRC).unwrap_or_else(|d| panic!("{d}"))
}

/// `z/u = Z / (Z - m w^2)`, `Z = k1 + i w c k2 / (k2 + i w c)`.
fn closed_form(w: f64) -> Complex64 {
    let (m, k1, c, k2) = (1000.0, 4e4, 2e3, 1e5);
    let iwc = Complex64::new(0.0, w * c);
    let z = k1 + iwc * k2 / (k2 + iwc);
    z / (z - m * w * w)
}

fn frequencies() -> impl Iterator<Item = f64> {
    (0..300).map(|k| 0.01 * 1.03f64.powi(k))
}

#[test]
fn the_internal_coordinate_is_named_after_its_element() {
    assert_eq!(file().info().dofs, ["z", "mount"]);
    assert_eq!(ThreeElement.info().dofs, ["z", "mount"]);
}

#[test]
fn the_receptance_is_the_three_element_closed_form() {
    for model in [&file() as &dyn Model, &ThreeElement] {
        let sys = model.build(&[]).unwrap();
        let mut y = [Complex64::new(0.0, 0.0)];
        for w in frequencies() {
            assert!(sys.output_receptance(w, &mut y));
            let exact = closed_form(w);
            assert!(
                (y[0] - exact).norm() <= 1e-12 * exact.norm(),
                "{}: at {w} rad/s {} vs {exact}",
                model.info().name,
                y[0]
            );
        }
    }
}

#[test]
fn the_pole_residue_form_equals_the_closed_form() {
    let file = file();
    let p = Prepared::new(&file, &[]).unwrap();
    let modal = p.modal().expect("the self-check passes");
    let mut y = [Complex64::new(0.0, 0.0)];
    for w in frequencies() {
        assert!(modal.output_receptance(w, &mut y));
        let exact = closed_form(w);
        assert!(
            (y[0] - exact).norm() <= 1e-10 * exact.norm(),
            "at {w}: {} vs {exact}",
            y[0]
        );
    }
}

#[test]
fn the_modes_are_an_underdamped_pair_and_the_damper_relaxation() {
    let file = file();
    let p = Prepared::new(&file, &[]).unwrap();
    // The characteristic polynomial of (m s^2 + k1 + k2) (c s + k2) - k2^2 = 0 over s:
    // m c s^3 + m k2 s^2 + (k1 + k2) c s + k1 k2.
    let (m, k1, c, k2) = (1000.0f64, 4e4f64, 2e3f64, 1e5f64);
    let poly = |s: Complex64| m * c * s * s * s + m * k2 * s * s + (k1 + k2) * c * s + k1 * k2;
    let modes = p.modes();
    assert_eq!(modes.len(), 2, "{modes:?}");
    for mode in modes {
        let s = mode.eigenvalue;
        assert!(poly(s).norm() <= 1e-9 * (m * c * s.norm().powi(3)), "{s}");
    }
    let real = modes.iter().filter(|m| m.damped_hz == 0.0).count();
    assert_eq!(real, 1);
    let relaxation = modes.iter().find(|m| m.damped_hz == 0.0).unwrap();
    assert_eq!(file.info().dofs[relaxation.dominant], "mount");
}

#[test]
fn the_exact_rms_equals_the_quadrature() {
    let file = file();
    let p = Prepared::new(&file, &[]).unwrap();
    for v in [50.0, 120.0, 200.0] {
        let exact = p
            .rms(
                &OreB176::default(),
                kmh(v),
                &RmsOptions {
                    method: RmsMethod::Exact,
                    ..Default::default()
                },
            )
            .unwrap();
        let quad = p
            .rms(
                &OreB176::default(),
                kmh(v),
                &RmsOptions {
                    method: RmsMethod::Quadrature,
                    rel_tol: 1e-10,
                    ..Default::default()
                },
            )
            .unwrap();
        let tol = 1e-8 * quad.rms[0] + quad.error[0];
        assert!(
            (exact.rms[0] - quad.rms[0]).abs() <= tol,
            "{v} km/h: {exact:?} vs {quad:?}"
        );
    }
}

#[test]
fn compiled_and_interpreted_give_the_same_rms() {
    let file = file();
    let a = Prepared::new(&ThreeElement, &[("k2", 3e5)]).unwrap();
    let b = Prepared::new(&file, &[("k2", 3e5)]).unwrap();
    let opts = RmsOptions::default();
    let ra = a.rms(&OreB176::default(), kmh(160.0), &opts).unwrap();
    let rb = b.rms(&OreB176::default(), kmh(160.0), &opts).unwrap();
    assert!((ra.rms[0] / rb.rms[0] - 1.0).abs() < 1e-12);
}

#[test]
fn the_time_domain_agrees_with_the_frequency_domain() {
    // As tests/time_domain.rs: 8 seeds of 10 km at 120 km/h against the frequency-domain RMS
    // on the realised band, within 4.5 standard errors of the mean (estimated from the seeds'
    // spread) and 3 %. The internal coordinate has no mass: its rows are first order.
    use railvib::model_runtime::timedomain::{rms, simulate, BandLimited, SimulationOptions};
    let v = kmh(120.0);
    let sys = ThreeElement::assemble(&Default::default());
    let runs: Vec<f64> = (1..=8)
        .map(|seed| {
            let mut opts = SimulationOptions::default();
            opts.profile.seed = seed;
            let sim = simulate(&sys, &OreB176::default(), v, 10_000.0, &opts).unwrap();
            rms(&sim.acceleration[0])
        })
        .collect();
    let n = runs.len() as f64;
    let mean = runs.iter().sum::<f64>() / n;
    let se = (runs.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1.0) / n).sqrt();
    let opts = SimulationOptions::default();
    let band = BandLimited {
        inner: &OreB176::default(),
        lambda_min: opts.profile.lambda_min,
        lambda_max: opts.profile.lambda_max,
    };
    let file = file();
    let quadrature = RmsOptions {
        method: RmsMethod::Quadrature,
        ..Default::default()
    };
    let fd = Prepared::new(&file, &[])
        .unwrap()
        .rms(&band, v, &quadrature)
        .unwrap()
        .rms[0];
    let gap = (mean - fd).abs();
    assert!(
        gap <= 4.5 * se && gap <= 0.03 * fd,
        "{mean} +- {se} vs {fd}"
    );
}
