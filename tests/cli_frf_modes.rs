//! `frf` against the closed form of base excitation and against `psd` (the whole track's
//! response squared times the track's spectrum is the PSD), `psd --weighting` and
//! `sweep --weighting` against `rms --weighting`, and `modes` naming every coordinate a mode
//! moves, with its shapes.

mod common;

use common::cli::{fails, json, ok};
use serde_json::Value;

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn the_frf_of_a_mass_on_a_spring_is_the_transmissibility_of_base_excitation() {
    let doc = json(&[
        "frf",
        "--model",
        "tests/models/sdof.rv",
        "--fmax",
        "5",
        "--df",
        "0.25",
        "--format",
        "json",
    ]);
    let (m, k, c) = (1000.0f64, 4e4f64, 2000.0f64);
    let freqs = numbers(&doc["frequency_hz"]);
    let r = &doc["outputs"]["top"]["track"];
    assert_eq!(r["unit"], "m/m");
    let (mag, phase) = (numbers(&r["magnitude"]), numbers(&r["phase_deg"]));
    for (k_, f) in freqs.iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * f;
        // T = (k + i w c) / (k - m w^2 + i w c).
        let (nr, ni, dr, di) = (k, w * c, k - m * w * w, w * c);
        let t = ((nr * nr + ni * ni) / (dr * dr + di * di)).sqrt();
        let arg = (ni.atan2(nr) - di.atan2(dr)).to_degrees();
        assert!(
            (mag[k_] - t).abs() < 1e-12 * t,
            "{f} Hz: {} vs {t}",
            mag[k_]
        );
        let d = (phase[k_] - arg + 540.0).rem_euclid(360.0) - 180.0;
        assert!(d.abs() < 1e-9, "{f} Hz: {} vs {arg}", phase[k_]);
    }
    // Acceleration per input is -w^2 times it.
    let acc = json(&[
        "frf",
        "--model",
        "tests/models/sdof.rv",
        "--fmax",
        "5",
        "--df",
        "0.25",
        "--format",
        "json",
        "--quantity",
        "acceleration",
    ]);
    let a = numbers(&acc["outputs"]["top"]["track"]["magnitude"]);
    for (i, f) in freqs.iter().enumerate() {
        let w2 = (2.0 * std::f64::consts::PI * f).powi(2);
        assert!((a[i] - w2 * mag[i]).abs() <= 1e-12 * a[i].max(1e-300));
    }
}

#[test]
fn the_whole_track_s_response_squared_gives_the_psd() {
    // PSD_o(f) = 2 G(w) w^4 |H_o(f)|^2: the ratio PSD / (w^4 |H|^2) is the track's alone, the
    // same at every output; the rigid carbody follows the track at 0 Hz (|H| = 1).
    let args = [
        "--model", "rigid", "--speed", "120", "--fmax", "10", "--df", "0.5",
    ];
    let frf = json(&[&["frf", "--format", "json"][..], &args[..]].concat());
    let psd = ok(&[&["psd"][..], &args[..]].concat());
    let lines: Vec<Vec<f64>> = psd
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let outputs = ["centre", "front", "rear"];
    for (i, o) in outputs.iter().enumerate() {
        let h = numbers(&frf["outputs"][o]["track"]["magnitude"]);
        assert!((h[0] - 1.0).abs() < 1e-12, "{o}: {}", h[0]);
        for (k, row) in lines.iter().enumerate().skip(1) {
            let w = 2.0 * std::f64::consts::PI * row[0];
            let track = row[1 + i] / (w.powi(4) * h[k] * h[k]);
            let first = lines[k][1]
                / (w.powi(4) * numbers(&frf["outputs"]["centre"]["track"]["magnitude"])[k].powi(2));
            assert!(
                (track - first).abs() <= 1e-9 * first,
                "{o} at {} Hz",
                row[0]
            );
        }
    }
    // Each input's response at 0 Hz: the centre takes a quarter of each axle's.
    for axle in ["axle1", "axle2", "axle3", "axle4"] {
        let h = numbers(&frf["outputs"]["centre"][axle]["magnitude"]);
        assert!((h[0] - 0.25).abs() < 1e-12, "{axle}: {}", h[0]);
    }
    // A grid whose responses would not fit in memory is refused before any is computed.
    let e = fails(
        &[
            "frf", "--model", "rigid3d", "--speed", "100", "--fmax", "1000", "--df", "0.001",
        ],
        2,
    );
    assert!(e.contains("at most 20000000"), "{e}");
    let e = fails(&["frf", "--model", "rigid", "--format", "table"], 2);
    assert!(e.contains("possible values: csv, json"), "{e}");
}

#[test]
fn weighted_psd_and_sweep_agree_with_the_weighted_rms() {
    let rms = |speed: &str| {
        let d = json(&[
            "rms",
            "--model",
            "rigid",
            "--speed",
            speed,
            "--weighting",
            "wb-en12299",
            "--format",
            "json",
        ]);
        d["rms"]["front"].as_f64().unwrap()
    };
    let sweep = json(&[
        "sweep",
        "--model",
        "rigid",
        "--speed",
        "100:200:100",
        "--weighting",
        "wb-en12299",
        "--format",
        "json",
    ]);
    assert_eq!(sweep["weighting"], "wb-en12299");
    for (row, speed) in sweep["rows"].as_array().unwrap().iter().zip(["100", "200"]) {
        assert_eq!(row["rms"]["front"].as_f64().unwrap(), rms(speed));
    }
    // The weighted PSD integrates (trapezoids over 0-100 Hz) to the weighted variance.
    let psd = ok(&[
        "psd",
        "--model",
        "rigid",
        "--speed",
        "100",
        "--weighting",
        "wb-en12299",
        "--fmax",
        "100",
        "--df",
        "0.005",
    ]);
    let rows: Vec<Vec<f64>> = psd
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let integral: f64 = rows
        .windows(2)
        .map(|w| 0.5 * (w[0][2] + w[1][2]) * (w[1][0] - w[0][0]))
        .sum();
    let want = rms("100").powi(2);
    assert!(
        (integral - want).abs() < 2e-3 * want,
        "{integral} vs {want}"
    );
}

#[test]
fn modes_name_every_coordinate_they_move() {
    let doc = json(&["modes", "--model", "rigid", "--format", "json", "--shapes"]);
    let modes = doc["modes"].as_array().unwrap();
    let labels: Vec<&str> = modes.iter().map(|m| m["label"].as_str().unwrap()).collect();
    assert_eq!(labels[0], "zc");
    // The bogies' symmetric pair: one mode each way, not both named after one bogie.
    assert_eq!(labels[2], "bogie1.z + bogie2.z, in phase");
    assert_eq!(labels[3], "bogie1.z − bogie2.z, in antiphase");
    for m in modes {
        let shape = m["shape"].as_array().unwrap();
        assert_eq!(shape.len(), 6);
        let top = shape
            .iter()
            .map(|c| c["magnitude"].as_f64().unwrap())
            .fold(0.0, f64::max);
        assert!((top - 1.0).abs() < 1e-12);
        let shares: f64 = m["shares"]
            .as_object()
            .unwrap()
            .values()
            .map(|s| s.as_f64().unwrap())
            .sum();
        assert!(shares > 0.2 && shares <= 1.0 + 1e-12);
    }
    let csv = ok(&["modes", "--model", "rigid", "--format", "csv", "--shapes"]);
    assert_eq!(csv.lines().count(), 1 + 6 * modes.len());
    let table = ok(&["modes", "--model", "rigid"]);
    assert!(
        table.contains("bogie1.z − bogie2.z, in antiphase (49 %, 49 %)"),
        "{table}"
    );
}

#[test]
fn one_cli_says_the_same_things_the_same_way() {
    // Asked for JSON, an error is JSON on standard output too (exit status unchanged).
    let out = common::cli::railvib(&["check", "--format", "json", "nosuch.rv"]);
    assert_eq!(out.status.code(), Some(2));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["error"]["kind"], "usage");
    assert!(doc["error"]["message"]
        .as_str()
        .unwrap()
        .contains("no such file"));
    let out = common::cli::railvib(&["rms", "--model", "rigid", "--format", "json", "--bogus"]);
    assert_eq!(out.status.code(), Some(2));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(doc["error"]["message"]
        .as_str()
        .unwrap()
        .contains("--bogus"));
    // Did you mean, on enumerated values and names.
    let e = fails(
        &[
            "rms", "--model", "rigid", "--speed", "100", "--track", "fra4",
        ],
        2,
    );
    assert!(e.contains("did you mean `fra-4`?"), "{e}");
    let e = fails(&["rms", "--model", "rigd", "--speed", "100"], 2);
    assert!(e.contains("did you mean `rigid`?"), "{e}");
    // A speed too high is said as such; the bounds as shown are allowed.
    let e = fails(&["rms", "--model", "rigid", "--speed", "2000"], 2);
    assert!(
        e.contains("outside the railway speeds") && e.contains("1080 km/h"),
        "{e}"
    );
    ok(&["rms", "--model", "rigid", "--speed", "0.036"]);
    ok(&["rms", "--model", "rigid", "--speed", "1080"]);
    // A range whose step does not reach its end says so.
    let out = common::cli::railvib(&["sweep", "--model", "rigid", "--speed", "100:200:30"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("ends at 190"), "{err}");
    // Counts agree with their nouns.
    let t = ok(&["check", "tests/models/sdof.rv"]);
    assert!(
        t.contains("1 coordinate, 1 input, 1 output, 3 parameters"),
        "{t}"
    );
    // A file written says so, with its rows.
    let dir = common::cli::temp_dir("wrote");
    let file = dir.join("psd.csv");
    let out = common::cli::railvib(&[
        "psd",
        "--model",
        "rigid",
        "--speed",
        "100",
        "--out",
        file.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(&format!("wrote 2001 rows to {}", file.display())),
        "{err}"
    );
    // Another weighting than Wb gives 6 a_P95, not N_MV.
    let t = ok(&[
        "comfort",
        "--model",
        "rigid",
        "--speed",
        "100",
        "--weighting",
        "wd",
    ]);
    assert!(t.contains("6 a_P95") && !t.contains("N_MV,z"), "{t}");
    // Completions and the manual page come from the same definition.
    assert!(ok(&["completions", "bash"]).contains("railvib"));
    assert!(ok(&["man"]).contains(".TH railvib 1"));
}
