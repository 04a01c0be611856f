//! Correctness oracles: static limit, quadrature convergence, interpreted equals generated,
//! and a single-DOF system's RMS in closed form.

use num_complex::Complex64;
use railvib::model_runtime::response::{psd, Quantity};
use railvib::model_runtime::track::OreDisturbance;
use railvib::model_runtime::{
    kmh, Channel, Interpreted, Layout, Model, Prepared, RmsMethod, RmsOptions, TrackChannels,
    TrackSpectrum,
};

/// The generated geometry against the one evaluated from the file: the same bodies,
/// coordinates and mode shapes, numbers within 1e-12 (straight-line code and the polynomial
/// evaluator round differently).
fn same_layout(a: &Layout, b: &Layout, file: &str) {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(1.0);
    assert_eq!(a.dofs, b.dofs, "{file}");
    assert_eq!(a.bodies.len(), b.bodies.len(), "{file}");
    for (x, y) in a.bodies.iter().zip(&b.bodies) {
        assert_eq!(
            (&x.name, x.bounce, x.pitch),
            (&y.name, y.bounce, y.pitch),
            "{file}"
        );
        assert!(close(x.centre, y.centre), "{file} {}", x.name);
        assert_eq!(x.length.is_some(), y.length.is_some(), "{file} {}", x.name);
        if let (Some(lx), Some(ly)) = (x.length, y.length) {
            assert!(close(lx, ly), "{file} {}", x.name);
        }
        assert_eq!(x.modes.len(), y.modes.len(), "{file} {}", x.name);
        for (mx, my) in x.modes.iter().zip(&y.modes) {
            assert_eq!(
                (mx.coordinate, &mx.shape),
                (my.coordinate, &my.shape),
                "{file}"
            );
            assert!(close(mx.length, my.length), "{file} {}", x.name);
        }
    }
    assert_eq!(a.outputs.len(), b.outputs.len(), "{file}");
    for (x, y) in a.outputs.iter().zip(&b.outputs) {
        assert!(x.body == y.body && close(x.at, y.at), "{file}");
    }
    assert_eq!(a.elements.len(), b.elements.len(), "{file}");
    for (x, y) in a.elements.iter().zip(&b.elements) {
        assert!(
            x.name == y.name && close(x.stiffness, y.stiffness),
            "{file} {}",
            x.name
        );
    }
}

fn models() -> Vec<&'static dyn Model> {
    railvib::models::registry().to_vec()
}

#[test]
fn uniform_track_offset_moves_the_vehicle_rigidly() {
    // At w -> 0 a unit offset under every axle lifts every body by 1 without rotation or bending.
    for m in models() {
        let set = m.info().with_speed(&[], 30.0).unwrap();
        let sys = m.build(&set).unwrap();
        let (n, ni, _) = sys.dims();
        let mut h = vec![Complex64::new(0.0, 0.0); n * ni];
        assert!(sys.dof_receptance(1e-6, &mut h));
        let layout = m.layout(&set).unwrap();
        let bounce: Vec<usize> = layout.bodies.iter().filter_map(|b| b.bounce).collect();
        for (i, dof) in m.info().dofs.iter().enumerate() {
            // The vertical level's columns (the others are the cross-level and alignment).
            let vertical = |j: &usize| m.info().channels[*j] == Channel::Vertical;
            let total: Complex64 = (0..ni).filter(vertical).map(|j| h[i * ni + j]).sum();
            let expected = if bounce.contains(&i) { 1.0 } else { 0.0 };
            assert!(
                (total - expected).norm() < 1e-9,
                "{}: {dof} moves {total}",
                m.info().name
            );
        }
    }
}

#[test]
fn halving_the_tolerance_changes_rms_by_less_than_the_tolerance() {
    // Not the inerter vehicle: its inerters carry the bogies' acceleration into the carbody,
    // so its integrand decays as w^-2 (not w^-6) and the quadrature's own tail criterion for
    // the 1e-10 reference is not met below its 100 kHz limit (it says so: `converged` is
    // false, with an error estimate of 1e-11 relative).
    let track = TrackChannels::ore_b176(OreDisturbance::High);
    for m in models().into_iter().filter(|m| m.info().name != "inerter") {
        for v in [50.0, 120.0, 200.0] {
            let p = Prepared::at_speed(m, &[], kmh(v)).unwrap();
            let tol = 1e-6;
            let a = p
                .rms(
                    &track,
                    kmh(v),
                    &RmsOptions {
                        method: RmsMethod::Quadrature,
                        rel_tol: tol,
                        ..Default::default()
                    },
                )
                .unwrap();
            let b = p
                .rms(
                    &track,
                    kmh(v),
                    &RmsOptions {
                        method: RmsMethod::Quadrature,
                        rel_tol: tol / 2.0,
                        ..Default::default()
                    },
                )
                .unwrap();
            let reference = p
                .rms(
                    &track,
                    kmh(v),
                    &RmsOptions {
                        method: RmsMethod::Quadrature,
                        rel_tol: 1e-10,
                        ..Default::default()
                    },
                )
                .unwrap();
            assert!(a.converged && b.converged && reference.converged);
            for o in 0..a.rms.len() {
                assert!(
                    (a.rms[o] / b.rms[o] - 1.0).abs() < tol,
                    "{} at {v}: {} vs {}",
                    m.info().name,
                    a.rms[o],
                    b.rms[o]
                );
                // The error estimate bounds the actual error (the lateral floor of rigid3d
                // under the alignment at 120 km/h found it 3 % short, before the first
                // partition resolved the delays' oscillation above 100 Hz).
                assert!(
                    (a.rms[o] - reference.rms[o]).abs() <= a.error[o],
                    "{} at {v}: estimate, output {o}: {} vs {} (error {})",
                    m.info().name,
                    a.rms[o],
                    reference.rms[o],
                    a.error[o]
                );
                assert!(a.error[o] <= tol * a.rms[o]);
            }
        }
    }
}

#[test]
fn interpreted_equals_generated() {
    let track = TrackChannels::ore_b176(OreDisturbance::High);
    for (file, compiled) in [
        ("models/rigid.rv", railvib::models::find("rigid").unwrap()),
        (
            "models/flexible.rv",
            railvib::models::find("flexible").unwrap(),
        ),
    ] {
        let interp = Interpreted::from_file(std::path::Path::new(file)).unwrap();
        assert_eq!(interp.info().params, compiled.info().params);
        assert_eq!(interp.info().dofs, compiled.info().dofs);
        for set in [
            vec![],
            vec![("mc", 41_000.0), ("zeta_c", 0.3), ("Lc", 25.0)],
        ] {
            let a = compiled.build(&set).unwrap().to_dyn();
            let b = interp.system(&set).unwrap();
            for ((name, x), (_, y)) in a.named().into_iter().zip(b.named()) {
                let scale = x.amax().max(f64::MIN_POSITIVE);
                assert!((x - y).amax() <= 1e-12 * scale, "{file} {name}");
            }
            same_layout(
                &compiled.layout(&set).unwrap(),
                &interp.layout(&set).unwrap(),
                file,
            );
            let pa = Prepared::new(compiled, &set).unwrap();
            let pb = Prepared::new(&interp as &dyn Model, &set).unwrap();
            let ra = pa.rms(&track, kmh(160.0), &RmsOptions::default()).unwrap();
            let rb = pb.rms(&track, kmh(160.0), &RmsOptions::default()).unwrap();
            for o in 0..ra.rms.len() {
                assert!(
                    (ra.rms[o] / rb.rms[o] - 1.0).abs() < 1e-12,
                    "{file}: {} vs {}",
                    ra.rms[o],
                    rb.rms[o]
                );
            }
            let f: Vec<f64> = (0..200).map(|i| 0.1 * i as f64).collect();
            let qa = pa
                .psd(&track, kmh(160.0), &f, Quantity::Acceleration)
                .unwrap();
            let qb = pb
                .psd(&track, kmh(160.0), &f, Quantity::Acceleration)
                .unwrap();
            for (x, y) in qa.iter().flatten().zip(qb.iter().flatten()) {
                assert!((x - y).abs() <= 1e-12 * x.abs().max(1e-30), "{file} psd");
            }
        }
    }
}

/// White noise in w, for the closed-form check.
struct White(f64);

impl TrackSpectrum for White {
    fn wavenumber_psd(&self, _: f64) -> f64 {
        f64::NAN
    }
    fn angular_psd(&self, _: f64, _: f64) -> f64 {
        self.0
    }
    fn describe(&self) -> String {
        "white noise".into()
    }
}

#[test]
fn single_dof_rms_equals_closed_form() {
    // m z'' + c z' + k z = c u' + k u with white-noise u of level G0:
    // sigma^2 = (1/pi) int_0^inf G0 |H|^2 dw = G0 (c^2 + k m) / (2 c m)  (the I2 integral).
    let src = r#"
        vehicle sdof "one mass on a Kelvin-Voigt element"
        param m = 1200 [kg] "mass"
        param k = 3.5e5 [N/m] "stiffness"
        param c = 4.1e3 [N s/m] "damping"
        body mass: rigid { mass = m bounce z }
        input ground at 0
        vertical spring { between mass and ground at = 0 stiffness = k damping = c }
        output top on mass at 0
    "#;
    let model = Interpreted::from_source("sdof.rv", src).unwrap();
    let p = Prepared::new(&model as &dyn Model, &[]).unwrap();
    let g0 = 2.5e-7;
    let (m, k, c): (f64, f64, f64) = (1200.0, 3.5e5, 4.1e3);
    let exact = (g0 * (c * c + k * m) / (2.0 * c * m)).sqrt();
    let opts = RmsOptions {
        quantity: Quantity::Displacement,
        rel_tol: 1e-9,
        ..Default::default()
    };
    let r = p.rms(&White(g0), 10.0, &opts).unwrap();
    assert!(
        (r.rms[0] / exact - 1.0).abs() < 1e-8,
        "{} vs {exact}",
        r.rms[0]
    );
    // The PSD agrees with |H|^2 pointwise: one-sided per Hz is 2 G0 |H|^2.
    let f = 3.0;
    let w = 2.0 * std::f64::consts::PI * f;
    let h2 = (k * k + (c * w).powi(2)) / ((k - m * w * w).powi(2) + (c * w).powi(2));
    let q = psd(p.system(), &White(g0), 10.0, &[f], Quantity::Displacement).unwrap();
    assert!((q[0][0] / (2.0 * g0 * h2) - 1.0).abs() < 1e-12);
}

#[test]
fn psd_integrates_to_the_rms_squared() {
    // The one-sided PSD per Hz integrates over f to the variance of the quadrature RMS.
    let m = railvib::models::find("flexible").unwrap();
    let p = Prepared::new(m, &[]).unwrap();
    let track = TrackChannels::ore_b176(OreDisturbance::High);
    let v = kmh(140.0);
    let df = 0.001;
    let f: Vec<f64> = (0..=60_000).map(|i| i as f64 * df).collect();
    let q = p.psd(&track, v, &f, Quantity::Acceleration).unwrap();
    let r = p
        .rms(
            &track,
            v,
            &RmsOptions {
                band_hz: Some((0.0, 60.0)),
                ..Default::default()
            },
        )
        .unwrap();
    for (o, psd) in q.iter().enumerate() {
        let trapezoid: f64 = psd.windows(2).map(|w| 0.5 * (w[0] + w[1]) * df).sum();
        assert!(
            (trapezoid.sqrt() / r.rms[o] - 1.0).abs() < 1e-5,
            "output {o}: {} vs {}",
            trapezoid.sqrt(),
            r.rms[o]
        );
    }
}
