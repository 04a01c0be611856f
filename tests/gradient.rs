//! The exact RMS gradient by residues against central differences of the exact RMS, for
//! every primary parameter of both paper models and of a file with series elements (massless
//! coordinates), at several speeds on the ORE B176 track.

use std::path::Path;

use railvib::model_runtime::{
    kmh, Interpreted, Model, OreB176, Prepared, RmsMethod, RmsOptions, Weighting,
};

fn check(model: &dyn Model, v_kmh: f64) {
    check_weighted(model, v_kmh, None);
}

fn check_weighted(model: &dyn Model, v_kmh: f64, weighting: Option<Weighting>) {
    let exact = || RmsOptions {
        method: RmsMethod::Exact,
        weighting,
        ..Default::default()
    };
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
                "{} at {v_kmh} km/h ({weighting:?}), d{}/d{name}: {exact} exact vs {fd} by differences",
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
fn weighted_gradients_match_central_differences() {
    for name in ["rigid", "flexible"] {
        let model = railvib::models::find(name).unwrap();
        for w in [Weighting::WbEn12299, Weighting::Wk] {
            check_weighted(model, 200.0, Some(w));
        }
    }
}

#[test]
fn a_file_models_gradients_match_central_differences() {
    let file = Interpreted::from_file(Path::new("models/series_dampers.rv")).unwrap();
    check(&file, 160.0);
}

fn railvib(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_railvib"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn rms_gradient_in_the_cli() {
    let json = |args: &[&str]| -> serde_json::Value {
        let (code, out, err) = railvib(args);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str(&out).unwrap()
    };
    let base = [
        "rms", "--model", "flexible", "--speed", "200", "--format", "json",
    ];
    let plain = json(&base);
    let with = json(&[&base[..], &["--gradient"]].concat());
    // The RMS is the same number with or without the gradient, bit for bit.
    assert_eq!(plain["rms"], with["rms"]);
    let model = railvib::models::find("flexible").unwrap();
    let p = Prepared::new(model, &[]).unwrap();
    let names = model.info().primary_names();
    let g = p
        .rms_gradient(
            &OreB176::default(),
            kmh(200.0),
            &RmsOptions::default(),
            &names,
        )
        .unwrap();
    for (o, output) in model.info().outputs.iter().enumerate() {
        for (k, name) in names.iter().enumerate() {
            assert_eq!(
                with["gradient"][output][name], g.gradient[k][o],
                "{output} {name}"
            );
        }
    }
    // A table has the block; CSV refuses.
    let (code, table, _) = railvib(&["rms", "--model", "rigid", "--speed", "160", "--gradient"]);
    assert_eq!(code, 0);
    assert!(
        table.contains("gradient dRMS/dp (exact, by residues):"),
        "{table}"
    );
    assert!(table.contains("zeta_c"));
    let (code, _, err) = railvib(&[
        "rms",
        "--model",
        "rigid",
        "--speed",
        "160",
        "--gradient",
        "--format",
        "csv",
    ]);
    assert_eq!(code, 2, "{err}");
    // A weighted RMS is the comfort command's weighted RMS.
    let weighted = json(&[&base[..], &["--weighting", "wb-en12299"]].concat());
    assert_eq!(weighted["weighting"], "wb-en12299");
    let comfort = json(&[
        "comfort", "--model", "flexible", "--speed", "200", "--format", "json",
    ]);
    let centre = weighted["rms"]["centre"].as_f64().unwrap();
    let text = comfort.to_string();
    assert!(
        text.contains(&format!("{centre}")),
        "{centre} not in {text}"
    );
}

#[test]
fn band_limited_tracks_get_the_gradient_by_quadrature() {
    use railvib::model_runtime::track::preset;
    let model = railvib::models::find("flexible").unwrap();
    let info = model.info();
    let names = info.primary_names();
    let opts = RmsOptions {
        method: RmsMethod::Quadrature,
        rel_tol: 1e-10,
        ..Default::default()
    };
    for track in ["fra-4", "china-hsr"] {
        let track = preset(track).unwrap();
        let v = kmh(160.0);
        let g = Prepared::new(model, &[])
            .unwrap()
            .rms_gradient(track.as_ref(), v, &opts, &names)
            .unwrap();
        assert_eq!(g.method, RmsMethod::Quadrature);
        let rms = |set: &[(&str, f64)]| {
            Prepared::new(model, set)
                .unwrap()
                .rms(track.as_ref(), v, &opts)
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
            // The delays make the RMS oscillate with the axle positions: central differences
            // at h and h/2, extrapolated (Richardson, error of order h^4).
            let h = 2e-4 * x.abs().max(1e-3);
            let central = |h: f64| {
                let (up, down) = (rms(&[(name, x + h)]), rms(&[(name, x - h)]));
                up.iter()
                    .zip(&down)
                    .map(|(u, d)| (u - d) / (2.0 * h))
                    .collect::<Vec<_>>()
            };
            let (coarse, fine) = (central(h), central(0.5 * h));
            for o in 0..info.outputs.len() {
                let fd = (4.0 * fine[o] - coarse[o]) / 3.0;
                let scale = g.rms[o] / x.abs().max(1e-3);
                assert!(
                    (g.gradient[k][o] - fd).abs() <= 1e-6 * g.gradient[k][o].abs() + 1e-7 * scale,
                    "{}: d{}/d{name}: {} by quadrature vs {fd} by differences",
                    track.describe(),
                    info.outputs[o],
                    g.gradient[k][o]
                );
            }
        }
    }
}

#[test]
fn the_whole_axis_without_residues_has_no_gradient() {
    let (code, _, err) = railvib(&[
        "rms",
        "--model",
        "flexible",
        "--speed",
        "200",
        "--gradient",
        "--method",
        "quadrature",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("band-limited"), "{err}");
    let (code, out, err) = railvib(&[
        "rms",
        "--model",
        "flexible",
        "--speed",
        "200",
        "--gradient",
        "--track",
        "fra-4",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(doc["gradient_method"], "quadrature");
}
