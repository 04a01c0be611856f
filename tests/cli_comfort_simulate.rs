//! End-to-end tests of `railvib comfort`, `railvib simulate` and the track options: the JSON
//! contracts against the library, tabulated tracks, time histories and usage errors.

mod common;
use common::cli::{json, railvib};

use railvib::model_runtime::comfort::comfort;
use railvib::model_runtime::track::FraClass;
use railvib::model_runtime::{kmh, Prepared, Weighting};

/// Runs a command that must be refused as a usage error (exit 2).
fn fails(args: &[&str]) -> String {
    common::cli::fails(args, 2)
}

#[test]
fn comfort_json_keeps_the_contract_and_matches_the_library() {
    let doc = json(&[
        "comfort",
        "--model",
        "flexible",
        "--speed",
        "160",
        "--weighting",
        "wb-iso8041",
        "--track",
        "fra-6",
        "--format",
        "json",
    ]);
    assert_eq!(doc["weighting"], "wb-iso8041");
    let p = Prepared::new(railvib::models::find("flexible").unwrap(), &[]).unwrap();
    let lib = comfort(
        &p,
        &FraClass::new(6).unwrap(),
        kmh(160.0),
        Weighting::WbIso8041,
    )
    .unwrap();
    for (name, c) in ["centre", "front", "rear"].iter().zip(&lib) {
        let pt = &doc["points"][name];
        for (key, value) in [
            ("rms", c.rms),
            ("weighted_rms", c.weighted_rms),
            ("n_mv", c.n_mv),
            ("wz", c.wz),
        ] {
            let got = pt[key].as_f64().unwrap_or(f64::NAN);
            assert!(
                (got - value).abs() <= 1e-12 * value,
                "{name}.{key}: {got} vs {value}"
            );
        }
    }
    let worst = &doc["worst"];
    let x = worst["position_m"].as_f64().unwrap();
    assert!(x.abs() <= 13.2 + 1e-9, "{x}");
    let w = worst["weighted_rms"].as_f64().unwrap();
    assert!(lib.iter().all(|c| c.weighted_rms <= w + 1e-12));
}

#[test]
fn a_track_file_drives_comfort_and_rms() {
    let dir = std::env::temp_dir().join(format!("railvib-track-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("track.csv");
    // FRA class 6 sampled as one-sided cm^2/(rad/m) against rad/m.
    let fra = FraClass::new(6).unwrap();
    let mut t = "# FRA class 6\nwavenumber [rad/m], psd [cm^2/(rad/m)]\n".to_string();
    for i in 0..=300 {
        let omega = 0.0207 * (4.12f64 / 0.0207).powf(i as f64 / 300.0);
        t.push_str(&format!("{omega:e},{:e}\n", fra.published_psd(omega)));
    }
    std::fs::write(&file, t).unwrap();
    let path = file.to_str().unwrap();
    let from_file = json(&[
        "rms",
        "--model",
        "rigid",
        "--speed",
        "120",
        "--track-file",
        path,
        "--format",
        "json",
        "--method",
        "quadrature",
    ]);
    let preset = json(&[
        "rms", "--model", "rigid", "--speed", "120", "--track", "fra-6", "--format", "json",
    ]);
    for o in ["centre", "front", "rear"] {
        let (a, b) = (
            from_file["rms"][o].as_f64().unwrap(),
            preset["rms"][o].as_f64().unwrap(),
        );
        // The table spans nearly the whole FRA band; log-log interpolation of a near power law.
        assert!((a / b - 1.0).abs() < 2e-3, "{o}: {a} vs {b}");
    }
    let c = json(&[
        "comfort",
        "--model",
        "rigid",
        "--speed",
        "120",
        "--track-file",
        path,
        "--format",
        "json",
    ]);
    // The table samples FRA class 6: its comfort is the preset's, to the interpolation's 2e-3.
    let c_preset = json(&[
        "comfort", "--model", "rigid", "--speed", "120", "--track", "fra-6", "--format", "json",
    ]);
    for o in ["centre", "front", "rear"] {
        let (a, b) = (
            c["points"][o]["n_mv"].as_f64().unwrap(),
            c_preset["points"][o]["n_mv"].as_f64().unwrap(),
        );
        assert!((a / b - 1.0).abs() < 2e-3, "{o}: {a} vs {b}");
    }
    assert_eq!(c["method"], "quadrature", "a table is not rational");
    std::fs::write(&file, "wavelength [ft], psd [m^2/(1/m)]\n1,2\n").unwrap();
    let e = fails(&[
        "comfort",
        "--model",
        "rigid",
        "--speed",
        "120",
        "--track-file",
        path,
    ]);
    assert!(e.contains("line 1") && e.contains("wavelength [m]"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn comfort_usage_errors_exit_2() {
    let e = fails(&[
        "comfort",
        "--model",
        "rigid",
        "--speed",
        "120",
        "--weighting",
        "wz",
    ]);
    assert!(e.contains("wb-en12299") && e.contains("wk"), "{e}");
    let e = fails(&[
        "comfort", "--model", "rigid", "--speed", "120", "--body", "roof",
    ]);
    assert!(e.contains("carbody"), "{e}");
    let e = fails(&[
        "comfort", "--model", "rigid", "--speed", "120", "--track", "fra-9",
    ]);
    assert!(e.contains("china-hsr"), "{e}");
    let e = fails(&["comfort", "--model", "rigid", "--speed", "-5"]);
    assert!(e.contains("positive"), "{e}");
    let e = fails(&[
        "comfort", "--model", "rigid", "--speed", "120", "--points", "2",
    ]);
    assert!(e.contains("between 3"), "{e}");
    // The complete method on a vehicle without a seat names the floor points it has.
    let e = fails(&[
        "comfort", "--model", "rigid3d", "--speed", "120", "--method", "complete",
    ]);
    assert!(
        e.contains("seat_floor") && e.contains("centre, front, rear"),
        "{e}"
    );
}

#[test]
fn simulate_json_and_time_histories() {
    let dir = std::env::temp_dir().join(format!("railvib-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("run.csv");
    let doc = json(&[
        "simulate",
        "--model",
        "rigid",
        "--speed",
        "160",
        "--length",
        "2000",
        "--seed",
        "7",
        "--format",
        "json",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(doc["seed"], 7);
    assert_eq!(doc["length_m"], 2000.0);
    // The run is seeded and deterministic: the CLI gives exactly the library's simulation
    // of the compiled model and its comfort from the histories (their statistics against
    // the frequency domain are tests/time_domain.rs's).
    let mut opts = railvib::model_runtime::timedomain::SimulationOptions::default();
    opts.profile.seed = 7;
    let sim = railvib::models::find("rigid")
        .unwrap()
        .simulate(
            &[],
            &railvib::model_runtime::OreB176::default(),
            160.0 / 3.6,
            2000.0,
            &opts,
        )
        .unwrap();
    let lib = railvib::model_runtime::timedomain::history_comfort(&sim.acceleration, sim.dt);
    for (o, c) in ["centre", "front", "rear"].into_iter().zip(&lib) {
        assert_eq!(
            doc["rms"][o].as_f64().unwrap().to_bits(),
            c.rms.to_bits(),
            "{o}"
        );
        let w = doc["weighted_rms"][o].as_f64().unwrap();
        assert_eq!(w.to_bits(), c.weighted_rms.to_bits(), "{o}");
        let n = doc["n_mv"][o].as_f64().unwrap();
        assert_eq!(n.to_bits(), c.n_mv.unwrap().to_bits(), "{o}");
        // Wb attenuates a carbody's acceleration; N_MV = 6 a_P95 lies above 6 sigma_w.
        assert!(w < c.rms && n > 6.0 * w, "{o}");
    }
    // Shorter than one 5-s window: no N_MV.
    let short = json(&[
        "simulate", "--model", "rigid", "--speed", "160", "--length", "100", "--format", "json",
    ]);
    assert!(short["n_mv"]["centre"].is_null());
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time_s,axle1_m,axle2_m,axle3_m,axle4_m,centre_m_s2,front_m_s2,rear_m_s2"
    );
    // 2000 m at 160 km/h is 45 s, written at 200 samples per second.
    let rows = lines.count();
    assert!((8990..=9001).contains(&rows), "{rows}");
    // The vehicle file gives the run of the compiled model, bit for bit.
    let file = json(&[
        "simulate",
        "--model",
        "models/rigid.rv",
        "--speed",
        "160",
        "--length",
        "2000",
        "--seed",
        "7",
        "--format",
        "json",
    ]);
    assert_eq!(file["rms"], doc["rms"]);
    // The same seed gives the same run; another seed another.
    let again = json(&[
        "simulate", "--model", "rigid", "--speed", "160", "--length", "2000", "--seed", "7",
        "--format", "json",
    ]);
    assert_eq!(again["rms"], doc["rms"]);
    let other = json(&[
        "simulate", "--model", "rigid", "--speed", "160", "--length", "2000", "--seed", "8",
        "--format", "json",
    ]);
    assert_ne!(other["rms"], doc["rms"]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn simulate_usage_errors_exit_2() {
    let e = fails(&[
        "simulate", "--model", "rigid", "--speed", "100", "--length", "-1",
    ]);
    assert!(e.contains("--length"), "{e}");
    let e = fails(&[
        "simulate",
        "--model",
        "models/rigid.rv",
        "--speed",
        "100",
        "--length",
        "10",
        "--set",
        "mc=-1",
    ]);
    assert!(e.contains("mass of `carbody` is -1 kg"), "{e}");
    let e = fails(&[
        "simulate", "--model", "rigid", "--speed", "100", "--length", "10", "--dt", "1",
    ]);
    assert!(e.contains("--dt"), "{e}");
    let e = fails(&[
        "simulate", "--model", "rigid", "--speed", "100", "--length", "10", "--set", "bogus=1",
    ]);
    assert!(e.contains("bogus"), "{e}");
}

/// Arguments that must fail, with their exit status.
const ADVERSARIAL: &[(&[&str], i32)] = &[
    (&["rms", "--model", "flexible", "--speed", "1e-300"], 2),
    (&["rms", "--model", "flexible", "--speed", "1e300"], 2),
    (&["rms", "--model", "flexible", "--speed", "nan"], 2),
    (
        &[
            "rms", "--model", "flexible", "--speed", "200", "--set", "mc=0",
        ],
        2,
    ),
    (
        &[
            "rms", "--model", "flexible", "--speed", "200", "--set", "mc=-1",
        ],
        2,
    ),
    (
        &[
            "rms", "--model", "flexible", "--speed", "200", "--set", "mc=inf",
        ],
        2,
    ),
    (
        &[
            "rms", "--model", "flexible", "--speed", "200", "--set", "kzc=-1e6",
        ],
        2,
    ),
    (
        &[
            "rms", "--model", "flexible", "--speed", "200", "--set", "kzb=0",
        ],
        1,
    ),
    (
        &[
            "rms", "--model", "flexible", "--speed", "200", "--set", "Lc=0",
        ],
        2,
    ),
    (
        &[
            "rms", "--model", "flexible", "--speed", "200", "--set", "fvb=-8",
        ],
        2,
    ),
    (
        &[
            "rms",
            "--model",
            "flexible",
            "--speed",
            "200",
            "--set",
            "zeta_c=-0.5",
        ],
        2,
    ),
    (
        &[
            "rms",
            "--model",
            "flexible",
            "--speed",
            "200",
            "--set",
            "zeta_b=1e200",
        ],
        1,
    ),
    (
        &[
            "rms",
            "--model",
            "flexible",
            "--speed",
            "200",
            "--set",
            "mb=1e-300",
        ],
        1,
    ),
    (
        &[
            "rms", "--model", "flexible", "--speed", "200", "--set", "hc=1e200",
        ],
        1,
    ),
    (
        &["modes", "--model", "flexible", "--set", "zeta_b=1e200"],
        1,
    ),
    (
        &[
            "psd", "--model", "flexible", "--speed", "200", "--fmax", "1e-300", "--df", "1e-301",
        ],
        2,
    ),
    (
        &[
            "psd", "--model", "flexible", "--speed", "200", "--fmax", "1e300", "--df", "1e299",
        ],
        2,
    ),
    (&["sweep", "--model", "rigid", "--speed", "100:1e9:1e8"], 2),
    (
        &[
            "comfort",
            "--model",
            "flexible",
            "--speed",
            "200",
            "--set",
            "zeta_b=1e200",
        ],
        1,
    ),
    (
        &[
            "simulate", "--model", "flexible", "--speed", "200", "--length", "1e300",
        ],
        2,
    ),
    (
        &[
            "simulate",
            "--model",
            "flexible",
            "--speed",
            "200",
            "--length",
            "100",
            "--set",
            "mb=1e-300",
        ],
        1,
    ),
    (
        &[
            "optimize", "--model", "rigid", "--param", "zeta_c", "--range", "-1:0.5", "--output",
            "centre", "--speed", "200",
        ],
        2,
    ),
];

#[test]
fn adversarial_numbers_are_errors_never_nan() {
    // Each must fail with a message and its status (2: a bad argument; 1: a model that cannot
    // be analysed, named), and nothing may print NaN or inf.
    let cases = ADVERSARIAL;
    for &(args, code) in cases {
        let out = railvib(args);
        let (stdout, stderr) = (
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr),
        );
        assert_eq!(
            out.status.code(),
            Some(code),
            "{args:?}: {:?}\n{stdout}{stderr}",
            out.status
        );
        assert!(
            stderr.starts_with("error: ") && !stderr.contains("panicked"),
            "{args:?}: {stderr}"
        );
        for bad in ["NaN", "inf"] {
            assert!(!stdout.contains(bad), "{args:?}: {stdout}");
        }
    }
}

#[test]
fn comfort_gives_n_mv_in_three_directions_at_the_floor_points() {
    let doc = json(&[
        "comfort", "--model", "rigid3d", "--speed", "160", "--format", "json",
    ]);
    assert_eq!(doc["floor_weightings"]["y"], "wd");
    assert_eq!(doc["floor_weightings"]["z"], "wb-en12299");
    let mut worst = ("", 0.0);
    for (name, lon, lat) in [
        ("centre", "centre_lon", "centre_lat"),
        ("front", "front_lon", "front_lat"),
        ("rear", "rear_lon", "rear_lat"),
    ] {
        let f = &doc["floor"][name];
        assert_eq!(f["outputs"]["x"], lon);
        assert_eq!(f["outputs"]["y"], lat);
        assert_eq!(f["outputs"]["z"], name);
        assert_eq!(f["missing"].as_array().unwrap().len(), 0);
        assert_eq!(f["percentile"], "exact");
        let a: Vec<f64> = ["a_xp95", "a_yp95", "a_zp95"]
            .iter()
            .map(|k| f[k].as_f64().unwrap())
            .collect();
        assert!(a.iter().all(|&x| x > 0.0));
        // z is the vertical output's exact a_P95 under Wb: the same as its row.
        let z = doc["points"][name]["a_p95"].as_f64().unwrap();
        assert!((a[2] - z).abs() <= 1e-12 * z);
        let n = f["n_mv"].as_f64().unwrap();
        let expected = 6.0 * a.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!(
            (n - expected).abs() <= 1e-12 * n,
            "{name}: {n} vs {expected}"
        );
        let class = railvib::model_runtime::mean_comfort::ComfortClass::of(n).name();
        assert_eq!(f["class"], class);
        if n > worst.1 {
            worst = (name, n);
        }
    }
    assert_eq!(doc["floor_worst"][0]["point"], worst.0);
    let table = common::cli::ok(&["comfort", "--model", "rigid3d", "--speed", "160"]);
    assert!(table.contains("Mean comfort N_MV"), "{table}");
    assert!(table.contains(&format!("worst floor point of `carbody`: {}", worst.0)));
    // A vertical-only vehicle: N_MV is N_MV,z, the horizontal directions said to be absent.
    let doc = json(&[
        "comfort", "--model", "flexible", "--speed", "160", "--format", "json",
    ]);
    let f = &doc["floor"]["front"];
    assert_eq!(f["missing"], serde_json::json!(["x", "y"]));
    assert_eq!(f["n_mv"], doc["points"]["front"]["n_mv"]);
}

#[test]
fn a_comfort_map_over_speed_is_the_comfort_at_each_speed() {
    let map = json(&[
        "comfort",
        "--model",
        "rigid3d",
        "--speed",
        "100:200:50",
        "--along",
        "carbody",
        "--percentile",
        "bandwidth",
        "--points",
        "21",
        "--format",
        "json",
    ]);
    assert_eq!(map["speeds_kmh"], serde_json::json!([100.0, 150.0, 200.0]));
    assert_eq!(map["body"], "carbody");
    let rows = map["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    for row in rows {
        let speed = row["speed_kmh"].as_f64().unwrap().to_string();
        let one = json(&[
            "comfort",
            "--model",
            "rigid3d",
            "--speed",
            &speed,
            "--body",
            "carbody",
            "--percentile",
            "bandwidth",
            "--points",
            "21",
            "--format",
            "json",
        ]);
        for point in ["centre", "front", "rear"] {
            for key in ["n_mv", "a_xp95", "a_yp95", "a_zp95"] {
                let (a, b) = (&row["floor"][point][key], &one["floor"][point][key]);
                let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
                assert!(
                    (a - b).abs() <= 1e-12 * b,
                    "{speed} {point} {key}: {a} vs {b}"
                );
            }
            assert_eq!(row["floor"][point]["class"], one["floor"][point]["class"]);
        }
        assert_eq!(row["n_mv_along"], one["floor_profile"]["n_mv"]);
        assert_eq!(row["worst"]["n_mv"], one["floor_profile"]["worst"]["n_mv"]);
    }
    let csv = common::cli::ok(&[
        "comfort",
        "--model",
        "rigid3d",
        "--speed",
        "100:200:50",
        "--percentile",
        "bandwidth",
        "--points",
        "21",
        "--format",
        "csv",
    ]);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "speed_kmh,position_m,n_mv,a_xp95_m_s2,a_yp95_m_s2,a_zp95_m_s2"
    );
    assert_eq!(lines.len(), 1 + 3 * 21);
    let e = fails(&["comfort", "--model", "rigid3d", "--speed", "200:100:10"]);
    assert!(e.contains("start <= end"), "{e}");
    let e = fails(&["comfort", "--model", "rigid3d", "--speed", "100:2000:500"]);
    assert!(e.contains("outside the railway speeds"), "{e}");
}
