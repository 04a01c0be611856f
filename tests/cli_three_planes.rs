//! Every command on the vehicles in three planes: the outputs' directions in the tables, CSV
//! and JSON, the channels of the track, a track that lacks one refused by name.

mod common;
use common::cli::{fails, json, ok, temp_dir};

#[test]
fn every_command_runs_on_the_three_plane_vehicles() {
    let listed = ok(&["models"]);
    for name in ["rigid3d", "flexible3d"] {
        assert!(listed.contains(&format!("{name} ")), "{name}");
        // On their wheelsets the vehicles depend on the speed.
        let e = fails(&["modes", "--model", name], 2);
        assert!(e.contains("give --speed KMH"), "{e}");
        let modes = json(&[
            "modes", "--model", name, "--speed", "160", "--format", "json",
        ]);
        assert!(modes["modes"].as_array().unwrap().len() >= 27);
        let scan = json(&[
            "stability",
            "--model",
            name,
            "--speed",
            "100:300:100",
            "--format",
            "json",
        ]);
        assert_eq!(scan["rows"].as_array().unwrap().len(), 3);
        let rms = json(&["rms", "--model", name, "--speed", "160", "--format", "json"]);
        assert_eq!(rms["method"], "exact", "{name}");
        assert_eq!(rms["direction"]["centre_lat"], "lateral");
        assert_eq!(rms["direction"]["centre"], "vertical");
        assert_eq!(rms["direction"]["front_lon"], "longitudinal");
    }
    let table = ok(&["rms", "--model", "rigid3d", "--speed", "160"]);
    assert!(table.contains("direction"), "{table}");
    assert!(table.contains("alignment: ORE B176 alignment"), "{table}");
    let csv = ok(&[
        "rms", "--model", "rigid3d", "--speed", "160", "--format", "csv",
    ]);
    assert!(
        csv.starts_with("output,rms_m_s2,error_m_s2,method,direction\n"),
        "{csv}"
    );
    assert!(csv.contains(",lateral\n"), "{csv}");
    let psd = ok(&[
        "psd", "--model", "rigid3d", "--speed", "120", "--fmax", "5", "--df", "1",
    ]);
    assert!(psd.lines().count() == 7, "{psd}");
    assert!(
        psd.starts_with(
            "frequency_hz,centre_m2_per_s4_hz,front_m2_per_s4_hz,rear_m2_per_s4_hz,\
             centre_lat:lateral_m2_per_s4_hz,"
        ),
        "{psd}"
    );
    let sweep = ok(&["sweep", "--model", "rigid3d", "--speed", "100:140:20"]);
    assert!(sweep.lines().count() >= 4, "{sweep}");
    let symbolic = ok(&["matrices", "--model", "rigid3d", "--symbolic"]);
    assert!(symbolic.contains("axle1/cross-level"), "{symbolic}");
    ok(&["check", "models/rigid3d.rv", "--deny", "warnings"]);
    let dir = temp_dir("three_planes");
    let out = dir.join("sim.csv");
    ok(&[
        "simulate",
        "--model",
        "rigid3d",
        "--speed",
        "120",
        "--length",
        "300",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .contains("centre_lat"));
}

#[test]
fn a_track_without_the_lateral_channels_is_refused_by_name() {
    let e = fails(
        &[
            "rms", "--model", "rigid3d", "--speed", "160", "--track", "fra-6",
        ],
        2,
    );
    assert!(e.contains("cross-level"), "{e}");
    assert!(e.contains("axle1/cross-level"), "{e}");
    // The vertical model on the same track is unchanged.
    ok(&[
        "rms", "--model", "rigid", "--speed", "160", "--track", "fra-6",
    ]);
}

#[test]
fn a_speed_dependent_model_takes_the_speed_of_each_command() {
    let file = "tests/models/roll_coupled.rv";
    let e = fails(&["modes", "--model", file], 2);
    assert!(
        e.contains("depends on the running speed: give --speed KMH"),
        "{e}"
    );
    let slow = json(&[
        "modes", "--model", file, "--speed", "60", "--format", "json",
    ]);
    let fast = json(&[
        "modes", "--model", file, "--speed", "240", "--format", "json",
    ]);
    assert_ne!(
        slow["modes"], fast["modes"],
        "the damping grows with the speed"
    );
    ok(&["matrices", "--model", file, "--speed", "100"]);
    let symbolic = ok(&["matrices", "--model", file, "--symbolic"]);
    assert!(symbolic.contains("speed"), "{symbolic}");
    let rms = json(&["rms", "--model", file, "--speed", "100", "--format", "json"]);
    assert_eq!(rms["method"], "exact");
    ok(&["sweep", "--model", file, "--speed", "80:120:20"]);
    let e = fails(
        &[
            "sweep",
            "--model",
            file,
            "--speed",
            "100",
            "--param",
            "speed=20:30:5",
        ],
        2,
    );
    assert!(e.contains("speed axis"), "{e}");
    // `--set speed` (m/s) may stand for `--speed`, but not disagree with it.
    let set = json(&[
        "rms", "--model", file, "--set", "speed=25", "--speed", "90", "--format", "json",
    ]);
    assert_eq!(
        set["rms"],
        json(&["rms", "--model", file, "--speed", "90", "--format", "json"])["rms"]
    );
    for command in ["rms", "simulate"] {
        let mut args = vec![
            command, "--model", file, "--set", "speed=10", "--speed", "90",
        ];
        if command == "simulate" {
            args.extend(["--length", "100"]);
        }
        let e = fails(&args, 2);
        assert!(e.contains("disagree"), "{command}: {e}");
    }
}

#[test]
fn tabulated_channels_come_one_file_each() {
    // ORE B176's three channels written as one-sided tables per rad/m (railvib's S over pi).
    let dir = temp_dir("three_channel_tables");
    let (oc, or, os, b) = (0.8246f64, 0.0206f64, 0.4380f64, 0.75f64);
    let level = |a: f64, o: f64| a * oc * oc / ((o * o + or * or) * (o * o + oc * oc));
    let table = |unit: &str, s: &dyn Fn(f64) -> f64| {
        let mut t = format!("wavelength [m], psd [{unit}^2/(rad/m)]\n");
        for k in 0..=200 {
            let lambda = 1.0 * 200f64.powf(k as f64 / 200.0);
            let o = 2.0 * std::f64::consts::PI / lambda;
            t += &format!("{lambda}, {}\n", s(o) / std::f64::consts::PI);
        }
        t
    };
    let files = [
        ("vertical", table("m", &|o| level(1.080e-6, o))),
        (
            "cross-level",
            table("rad", &|o| {
                level(1.080e-6, o) / (b * b) * o * o / (o * o + os * os)
            }),
        ),
        ("alignment", table("m", &|o| level(6.125e-7, o))),
    ];
    let mut args: Vec<String> = [
        "rms", "--model", "rigid3d", "--speed", "160", "--format", "json",
    ]
    .map(String::from)
    .to_vec();
    for (channel, text) in &files {
        let path = dir.join(format!("{channel}.csv"));
        std::fs::write(&path, text).unwrap();
        args.push("--track-file".into());
        args.push(format!("{channel}={}", path.display()));
    }
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let tabled = json(&refs);
    let preset = json(&[
        "rms", "--model", "rigid3d", "--speed", "160", "--format", "json",
    ]);
    // Within 5 % of the preset: the tables stop at 1-200 m and interpolate log-log.
    for name in ["centre", "centre_lat", "front_lat"] {
        let (a, b) = (
            tabled["rms"][name].as_f64().unwrap(),
            preset["rms"][name].as_f64().unwrap(),
        );
        assert!((a / b - 1.0).abs() < 0.05, "{name}: {a} vs {b}");
    }
    // An angle's table for a length's channel, a missing vertical level, a channel given
    // twice, an unknown channel's name and a file that is no table are refused, by name.
    let rms_fails = |files: &[String]| {
        let mut args = vec!["rms", "--model", "rigid3d", "--speed", "160"];
        for f in files {
            args.extend(["--track-file", f.as_str()]);
        }
        fails(&args, 2)
    };
    let path = |channel: &str| dir.join(format!("{channel}.csv")).display().to_string();
    let vertical = path("vertical");
    let e = rms_fails(&[
        vertical.clone(),
        format!("alignment={}", path("cross-level")),
    ]);
    assert!(e.contains("the alignment needs a length's"), "{e}");
    let e = rms_fails(&[format!("cross-level={}", path("cross-level"))]);
    assert!(e.contains("no table for the vertical level"), "{e}");
    let e = rms_fails(&[vertical.clone(), format!("vertical={vertical}")]);
    assert!(e.contains("the vertical channel is given twice"), "{e}");
    let e = rms_fails(&[
        vertical.clone(),
        format!("crosslevel={}", path("cross-level")),
    ]);
    assert!(e.contains("`crosslevel` is no channel"), "{e}");
    let e = rms_fails(&[vertical, format!("alignment={}", dir.display())]);
    assert!(e.contains("cannot read track file"), "{e}");
}
