//! The exact RMS gradient by residues against central differences of the exact RMS, for
//! every primary parameter of both paper models and of a file with series elements (massless
//! coordinates), at several speeds on the ORE B176 track.

use std::path::Path;

use railvib::model_runtime::{kmh, Interpreted, Model, OreB176, Prepared, RmsMethod, RmsOptions};

fn exact() -> RmsOptions {
    RmsOptions {
        method: RmsMethod::Exact,
        ..Default::default()
    }
}

fn check(model: &dyn Model, v_kmh: f64) {
    let info = model.info();
    let names = info.primary_names();
    let p = Prepared::new(model, &[]).unwrap();
    let track = OreB176::default();
    let g = p
        .rms_gradient(&track, kmh(v_kmh), &exact(), &names)
        .unwrap();
    let rms = |set: &[(&str, f64)]| {
        Prepared::new(model, set)
            .unwrap()
            .rms(&track, kmh(v_kmh), &exact())
            .unwrap()
            .rms
    };
    for (k, name) in names.iter().enumerate() {
        let x = info
            .params
            .iter()
            .find(|q| q.name == *name)
            .unwrap()
            .default;
        let h = 1e-5 * x.abs().max(1e-3);
        let (up, down) = (rms(&[(name, x + h)]), rms(&[(name, x - h)]));
        for o in 0..info.outputs.len() {
            let fd = (up[o] - down[o]) / (2.0 * h);
            let exact = g.gradient[k][o];
            // Relative to the output's sensitivity scale RMS / |x|.
            let scale = g.rms[o] / x.abs().max(1e-3);
            assert!(
                (exact - fd).abs() <= 1e-6 * exact.abs() + 1e-7 * scale,
                "{} at {v_kmh} km/h, d{}/d{name}: {exact} exact vs {fd} by differences",
                info.name,
                info.outputs[o]
            );
        }
    }
}

#[test]
fn paper_models_gradients_match_central_differences() {
    for name in ["rigid", "flexible"] {
        let model = railvib::models::find(name).unwrap();
        for v in [80.0, 200.0] {
            check(model, v);
        }
    }
}

#[test]
fn a_file_models_gradients_match_central_differences() {
    let file = Interpreted::from_file(Path::new("models/series_dampers.rv")).unwrap();
    check(&file, 160.0);
}
