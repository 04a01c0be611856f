//! End-to-end tests of measured profiles: `simulate --track-profile` against the library,
//! `psd --from-profile` read back by `--track-file`, and hostile profile files.

mod common;
use common::cli::{fails, json, ok, temp_dir};

use std::fmt::Write as _;

use railvib::model_runtime::kmh;
use railvib::model_runtime::timedomain::MeasuredProfile;

/// A deterministic rough profile: rails and alignment in mm, 5 cm apart over `length` m.
fn profile_text(length: f64) -> String {
    let mut t: String =
        "# a test profile\ndistance [m], left [mm], right [mm], alignment [mm]\n".into();
    let rows = (length / 0.05) as usize;
    for i in 0..=rows {
        let x = i as f64 * 0.05;
        let wave = |l: f64, phase: f64| (2.0 * std::f64::consts::PI * x / l + phase).sin();
        let level = 2.0 * wave(37.0, 0.0) + 0.7 * wave(7.3, 1.0) + 0.2 * wave(2.1, 2.0);
        let cross = 0.8 * wave(23.0, 0.5) + 0.3 * wave(4.4, 0.1);
        let _ = writeln!(
            t,
            "{x:.2}, {:.6}, {:.6}, {:.6}",
            level + cross,
            level - cross,
            1.5 * wave(51.0, 0.3) + 0.4 * wave(9.1, 0.7)
        );
    }
    t
}

#[test]
fn simulate_on_a_profile_is_the_librarys_run() {
    let dir = temp_dir("profile-sim");
    let path = dir.join("line.csv");
    let text = profile_text(600.0);
    std::fs::write(&path, &text).unwrap();
    let p = path.to_str().unwrap();
    for model in ["rigid", "rigid3d"] {
        let doc = json(&[
            "simulate",
            "--model",
            model,
            "--speed",
            "120",
            "--track-profile",
            p,
            "--format",
            "json",
        ]);
        assert_eq!(doc["seed"], serde_json::Value::Null);
        assert_eq!(doc["length_m"], 600.0);
        assert!(
            doc["track"].as_str().unwrap().contains("12001 rows"),
            "{doc}"
        );
        let m = railvib::models::find(model).unwrap();
        let profile = MeasuredProfile::parse(p, &text).unwrap();
        let v = kmh(120.0);
        let set = m.info().with_speed(&[], v).unwrap();
        let sim = m.simulate_measured(&set, &profile, v, None, 1e-3).unwrap();
        for (o, a) in m.info().outputs.iter().zip(&sim.acceleration) {
            let rms = railvib::model_runtime::timedomain::rms(a);
            assert_eq!(doc["rms"][o].as_f64().unwrap(), rms, "{model} {o}");
            assert!(rms > 0.0);
        }
    }
    // A shorter length, and the time histories.
    let out = dir.join("h.csv");
    let o = out.to_str().unwrap();
    let args = [
        "simulate",
        "--model",
        "rigid",
        "--speed",
        "120",
        "--track-profile",
        p,
    ];
    let doc = json(
        &[
            &args[..],
            &["--length", "300", "--format", "json", "--out", o],
        ]
        .concat(),
    );
    assert_eq!(doc["length_m"], 300.0);
    let csv = std::fs::read_to_string(&out).unwrap();
    assert!(csv.starts_with("time_s,"), "{csv:.80}");
    // 300 m at 120 km/h, 200 samples a second: 1800 rows and the header.
    assert_eq!(csv.lines().count(), 1801);
}

#[test]
fn a_profiles_spectrum_reads_back_as_a_track_file() {
    let dir = temp_dir("profile-psd");
    let path = dir.join("line.csv");
    std::fs::write(&path, profile_text(1000.0)).unwrap();
    let p = path.to_str().unwrap();
    let table = dir.join("level.psd");
    let t = table.to_str().unwrap();
    ok(&["psd", "--from-profile", p, "--segment", "100", "--out", t]);
    let text = std::fs::read_to_string(&table).unwrap();
    assert!(
        text.contains("wavenumber [1/m], psd [m^2/(1/m)]"),
        "{text:.300}"
    );
    assert!(text.contains("2048 samples (102.4 m)"), "{text:.300}");
    let cross = ok(&["psd", "--from-profile", p, "--channel", "cross-level"]);
    assert!(cross.contains("psd [rad^2/(1/m)]"));
    // The 37 m wave (2 mm) carries the most variance: its bin is the table's largest.
    let rows: Vec<(f64, f64)> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('w'))
        .map(|l| {
            let (a, b) = l.split_once(", ").unwrap();
            (a.parse().unwrap(), b.parse().unwrap())
        })
        .collect();
    let peak = rows.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    assert!(
        (1.0 / peak.0 - 37.0).abs() < 37.0 * 0.1,
        "peak at {} m",
        1.0 / peak.0
    );
    let doc = json(&[
        "rms",
        "--model",
        "rigid",
        "--speed",
        "100",
        "--track-file",
        t,
        "--format",
        "json",
    ]);
    assert!(doc["rms"]["centre"].as_f64().unwrap() > 0.0);
}

#[test]
fn hostile_profiles_are_located_usage_errors() {
    let dir = temp_dir("profile-bad");
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path.to_str().unwrap().to_string()
    };
    let sim = |p: &str| {
        fails(
            &[
                "simulate",
                "--model",
                "rigid",
                "--speed",
                "100",
                "--track-profile",
                p,
            ],
            2,
        )
    };
    let bad = write("bad.csv", "distance [m], level [mm]\n0, 1\n1, x\n");
    let e = sim(&bad);
    assert!(
        e.contains("bad.csv") && e.contains("line 3, column 4"),
        "{e}"
    );
    let back = write("back.csv", "distance [m], level [mm]\n0, 1\n1, 2\n0.5, 3\n");
    assert!(sim(&back).contains("increase"));
    let e = sim(dir.to_str().unwrap());
    assert!(e.contains("cannot read"), "{e}");
    let e = sim(dir.join("missing.csv").to_str().unwrap());
    assert!(e.contains("no such file"), "{e}");
    let binary = write("bin.csv", "\u{0}\u{1}\u{2}");
    assert!(sim(&binary).contains("bin.csv"));
    // A vehicle with lateral inputs on a level-only profile names what is missing.
    let level = write("level.csv", "distance [m], level [mm]\n0 0\n100 1\n");
    let e = fails(
        &[
            "simulate",
            "--model",
            "rigid3d",
            "--speed",
            "100",
            "--track-profile",
            &level,
        ],
        2,
    );
    assert!(e.contains("cross-level") && e.contains("level.csv"), "{e}");
    let e = fails(
        &[
            "simulate",
            "--model",
            "rigid",
            "--speed",
            "100",
            "--track-profile",
            &level,
            "--length",
            "200",
        ],
        2,
    );
    assert!(e.contains("at most the profile's 100 m"), "{e}");
    // A profile with a random track's options, and psd's profile with a model.
    fails(
        &[
            "simulate",
            "--model",
            "rigid",
            "--speed",
            "100",
            "--track-profile",
            &level,
            "--seed",
            "2",
        ],
        2,
    );
    fails(&["psd", "--from-profile", &level, "--model", "rigid"], 2);
    let e = fails(&["psd", "--from-profile", &level, "--segment", "1"], 2);
    assert!(e.contains("segment"), "{e}");
}
