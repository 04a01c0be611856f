//! The exact RMS (residues) against adaptive quadrature, and the pole-residue receptances
//! against the direct solve, over seeded random parameter sets and speeds.

use num_complex::Complex64;
use railvib::model_runtime::error::ExactRequirement;
use railvib::model_runtime::{
    kmh, AnalysisError, LinearSystem, Model, OreB176, Prepared, Quantity, RmsMethod, RmsOptions,
};

mod common;
use common::Rng;

/// The paper's two vehicles, whose parameters [`random_set`] knows (the element library's
/// vehicles are checked in `tests/element_library.rs`).
fn paper_models() -> [&'static dyn Model; 2] {
    ["rigid", "flexible"].map(|n| railvib::models::find(n).unwrap())
}

/// A random parameter set: every primary parameter scaled by a factor in [0.6, 1.6), the
/// bending frequency in 5-13 Hz, the half wheelbase inside the carbody.
fn random_set(model: &dyn Model, rng: &mut Rng) -> Vec<(String, f64)> {
    model
        .info()
        .params
        .iter()
        .filter(|p| !p.is_derived())
        .map(|p| {
            let v = match p.name.as_str() {
                "fvb" => 5.0 + 8.0 * rng.next(),
                "ac" => 7.0 + 4.0 * rng.next(),
                "Lc" => 25.0 + 3.0 * rng.next(),
                _ => p.default * (0.6 + rng.next()),
            };
            (p.name.clone(), v)
        })
        .collect()
}

fn quadrature(rel_tol: f64) -> RmsOptions {
    RmsOptions {
        method: RmsMethod::Quadrature,
        rel_tol,
        ..Default::default()
    }
}

#[test]
fn exact_equals_quadrature_on_random_cases() {
    let mut rng = Rng(0x0e8ac7);
    let track = OreB176::default();
    let exact = RmsOptions {
        method: RmsMethod::Exact,
        ..Default::default()
    };
    let mut worst: f64 = 0.0;
    for model in &paper_models() {
        for case in 0..8 {
            let set = random_set(*model, &mut rng);
            let set: Vec<(&str, f64)> = set.iter().map(|(n, v)| (n.as_str(), *v)).collect();
            let p = Prepared::new(*model, &set).unwrap();
            for _ in 0..3 {
                let v = kmh(20.0 + 200.0 * rng.next());
                let e = p.rms(&track, v, &exact).unwrap();
                let q = p.rms(&track, v, &quadrature(1e-10)).unwrap();
                assert!(q.converged, "{} case {case}", model.info().name);
                for o in 0..e.rms.len() {
                    let rel = (e.rms[o] / q.rms[o] - 1.0).abs();
                    worst = worst.max(rel);
                    assert!(
                        rel < 1e-8,
                        "{} case {case} at {v} m/s output {o}: exact {} quadrature {} ({rel:e})",
                        model.info().name,
                        e.rms[o],
                        q.rms[o]
                    );
                    assert!(
                        e.error[o] < 1e-10 * e.rms[o],
                        "rounding bound {}",
                        e.error[o]
                    );
                }
            }
        }
    }
    eprintln!("largest relative difference exact vs quadrature: {worst:e}");
}

#[test]
fn exact_displacement_rms_equals_quadrature() {
    let track = OreB176::default();
    let p = Prepared::new(railvib::models::find("flexible").unwrap(), &[]).unwrap();
    let e = p
        .rms(
            &track,
            50.0,
            &RmsOptions {
                method: RmsMethod::Exact,
                quantity: Quantity::Displacement,
                ..Default::default()
            },
        )
        .unwrap();
    let q = p
        .rms(
            &track,
            50.0,
            &RmsOptions {
                quantity: Quantity::Displacement,
                ..quadrature(1e-11)
            },
        )
        .unwrap();
    for o in 0..3 {
        assert!((e.rms[o] / q.rms[o] - 1.0).abs() < 1e-8);
    }
}

/// Tolerance 1e-10 of the largest entry: at high frequency the residues cancel (the
/// receptance falls as 1/w while each term is larger), costing a few digits there.
#[test]
fn pole_residue_receptances_equal_the_direct_solve() {
    let mut rng = Rng(7);
    for model in &paper_models() {
        for _ in 0..10 {
            let set = random_set(*model, &mut rng);
            let set: Vec<(&str, f64)> = set.iter().map(|(n, v)| (n.as_str(), *v)).collect();
            let p = Prepared::new(*model, &set).unwrap();
            let (n, ni, no) = p.system().dims();
            for f in [0.01, 0.7, 1.2, 5.0, 8.0, 30.0, 300.0] {
                let w = 2.0 * std::f64::consts::PI * f;
                let (mut a, mut b) = (
                    vec![Complex64::new(0.0, 0.0); no * ni],
                    vec![Complex64::new(0.0, 0.0); no * ni],
                );
                p.system().output_receptance(w, &mut a);
                p.modal().unwrap().output_receptance(w, &mut b);
                let scale = a.iter().map(|x| x.norm()).fold(0.0, f64::max);
                for (x, y) in a.iter().zip(&b) {
                    assert!(
                        (x - y).norm() <= 1e-10 * scale,
                        "{} at {f} Hz: {x} vs {y}",
                        model.info().name
                    );
                }
                let (mut c, mut d) = (
                    vec![Complex64::new(0.0, 0.0); n * ni],
                    vec![Complex64::new(0.0, 0.0); n * ni],
                );
                p.system().dof_receptance(w, &mut c);
                p.modal().unwrap().dof_receptance(w, &mut d);
                let scale = c.iter().map(|x| x.norm()).fold(0.0, f64::max);
                for (x, y) in c.iter().zip(&d) {
                    assert!((x - y).norm() <= 1e-10 * scale);
                }
            }
        }
    }
}

#[test]
fn exact_needs_an_ore_spectrum_and_the_whole_axis() {
    let p = Prepared::new(railvib::models::find("rigid").unwrap(), &[]).unwrap();
    let band = RmsOptions {
        method: RmsMethod::Exact,
        band_hz: Some((0.0, 20.0)),
        ..Default::default()
    };
    assert_eq!(
        p.rms(&OreB176::default(), 30.0, &band).unwrap_err(),
        AnalysisError::ExactNeeds(ExactRequirement::WholeAxis)
    );
    let auto_band = RmsOptions {
        band_hz: Some((0.0, 20.0)),
        ..Default::default()
    };
    assert!(
        p.rms(&OreB176::default(), 30.0, &auto_band)
            .unwrap()
            .converged
    );
}
