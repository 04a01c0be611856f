//! End-to-end tests of the `railvib` binary's analyses: every command, JSON against the
//! library, a DSL path against the compiled model, usage errors' statuses and messages,
//! atomic outputs. `check`, `expand` and `explain` are in `cli_check.rs`.

use railvib::model_runtime::{kmh, OreB176, Prepared, Quantity, RmsOptions};

mod common;
use common::cli::{fails, json, ok, railvib, temp_dir};

fn library_rms(model: &str, set: &[(&str, f64)], v_kmh: f64) -> Vec<f64> {
    let m = railvib::models::find(model).unwrap();
    Prepared::new(m, set)
        .unwrap()
        .rms(&OreB176::default(), kmh(v_kmh), &RmsOptions::default())
        .unwrap()
        .rms
}

#[test]
fn models_lists_vehicles_and_parameters() {
    // One line per vehicle; one vehicle's parameters by name.
    let t = ok(&["models"]);
    assert_eq!(
        t.lines().filter(|l| l.starts_with("rigid ")).count(),
        1,
        "{t}"
    );
    assert!(t.lines().count() < 15, "{t}");
    assert!(
        t.contains("(6 coordinates, 3 outputs, 19 parameters)"),
        "{t}"
    );
    let rigid = ok(&["models", "rigid"]);
    assert!(rigid.starts_with("rigid: "), "{rigid}");
    assert!(rigid.contains("zeta_c") && rigid.contains("derived = 0.5*zeta_c*sqrt(4*kzc*mc)"));
    assert!(ok(&["models", "flexible"]).contains("kmc"));
    let e = fails(&["models", "rigd"], 2);
    assert!(e.contains("did you mean `rigid`?"), "{e}");
}

#[test]
fn matrices_numeric_and_symbolic() {
    let t = ok(&["matrices", "--model", "flexible"]);
    assert!(t.contains("K:") && t.contains("Ku:") && t.contains("O:"));
    assert!(t.contains("2.400000e6"), "{t}");
    let s = ok(&["matrices", "--model", "rigid", "--symbolic"]);
    assert!(s.contains("K[zc, zc] = 4*kzc"), "{s}");
    let changed = ok(&["matrices", "--model", "rigid", "--set", "kzc=1e6"]);
    assert!(changed.contains("4.000000e6"), "{changed}");
    // JSON: labels and every value exactly as the library builds it.
    let v = json(&["matrices", "--model", "flexible", "--format", "json"]);
    let model = railvib::models::find("flexible").unwrap();
    let sys = model.build(&[]).unwrap().to_dyn();
    let info = model.info();
    for (name, m) in sys.named() {
        let j = &v["matrices"][name.name()];
        let rows = j["values"].as_array().unwrap();
        assert_eq!(rows.len(), m.nrows(), "{name}");
        for (i, row) in rows.iter().enumerate() {
            for (k, x) in row.as_array().unwrap().iter().enumerate() {
                assert_eq!(x.as_f64().unwrap().to_bits(), m[(i, k)].to_bits(), "{name}");
            }
        }
    }
    assert_eq!(v["matrices"]["Ku"]["columns"][0], info.inputs[0].as_str());
    assert_eq!(v["matrices"]["O"]["rows"][0], info.outputs[0].as_str());
    assert_eq!(v["matrices"]["K"]["rows"][1], info.dofs[1].as_str());
    fails(
        &[
            "matrices",
            "--model",
            "rigid",
            "--symbolic",
            "--format",
            "json",
        ],
        2,
    );
}

#[test]
fn modes_json_matches_the_library() {
    let v = json(&["modes", "--model", "flexible", "--format", "json"]);
    let modes = v["modes"].as_array().unwrap();
    let lib = Prepared::new(railvib::models::find("flexible").unwrap(), &[]).unwrap();
    assert_eq!(modes.len(), lib.modes().len());
    for (m, l) in modes.iter().zip(lib.modes()) {
        assert_eq!(m["frequency_hz"].as_f64().unwrap(), l.frequency_hz);
        assert_eq!(m["damped_hz"].as_f64().unwrap(), l.damped_hz);
        assert_eq!(m["damping_ratio"].as_f64().unwrap(), l.damping_ratio);
        assert_eq!(m["multiplicity"].as_u64().unwrap(), l.multiplicity as u64);
        assert_eq!(m["defective"].as_bool().unwrap(), l.defective);
    }
    let f: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(f.windows(2).all(|w| w[0] <= w[1]), "sorted by frequency");
    assert_eq!(modes[0]["dominant"], "zc");
    assert!(ok(&["modes", "--model", "rigid"]).contains("thc"));
    assert!(
        ok(&["modes", "--model", "rigid", "--format", "csv"]).starts_with(
            "frequency_hz,damped_hz,damping_ratio,dominant,multiplicity,defective,label\n"
        )
    );
}

#[test]
fn rms_json_matches_the_library_and_the_dsl_file() {
    let v = json(&[
        "rms", "--model", "flexible", "--speed", "200", "--format", "json",
    ]);
    assert_eq!(v["model"], "flexible");
    assert_eq!(v["speed_kmh"].as_f64(), Some(200.0));
    let lib = library_rms("flexible", &[], 200.0);
    for (k, name) in ["centre", "front", "rear"].iter().enumerate() {
        assert_eq!(v["rms"][name].as_f64().unwrap(), lib[k], "{name}");
    }
    // The same vehicle loaded from its file at run time gives the same numbers.
    let f = json(&[
        "rms",
        "--model",
        "models/flexible.rv",
        "--speed",
        "200",
        "--format",
        "json",
    ]);
    for name in ["centre", "front", "rear"] {
        let (a, b) = (
            v["rms"][name].as_f64().unwrap(),
            f["rms"][name].as_f64().unwrap(),
        );
        assert!((a / b - 1.0).abs() < 1e-12, "{name}: {a} vs {b}");
    }
    // --set and --track change the result as the library says.
    let s = json(&[
        "rms",
        "--model",
        "rigid",
        "--speed",
        "120",
        "--set",
        "zeta_c=0.3",
        "--track",
        "ore-b176-low",
        "--format",
        "json",
    ]);
    let m = railvib::models::find("rigid").unwrap();
    let lib = Prepared::new(m, &[("zeta_c", 0.3)])
        .unwrap()
        .rms(
            &OreB176::preset("ore-b176-low").unwrap(),
            kmh(120.0),
            &RmsOptions::default(),
        )
        .unwrap();
    assert_eq!(s["rms"]["front"].as_f64().unwrap(), lib.rms[1]);
    assert!(ok(&["rms", "--model", "rigid", "--speed", "120"]).contains("RMS [m/s^2]"));
}

#[test]
fn rms_methods_agree() {
    let exact = json(&[
        "rms", "--model", "flexible", "--speed", "150", "--method", "exact", "--format", "json",
    ]);
    let quad = json(&[
        "rms",
        "--model",
        "flexible",
        "--speed",
        "150",
        "--method",
        "quadrature",
        "--format",
        "json",
    ]);
    for name in ["centre", "front", "rear"] {
        let (a, b) = (
            exact["rms"][name].as_f64().unwrap(),
            quad["rms"][name].as_f64().unwrap(),
        );
        assert!((a / b - 1.0).abs() < 1e-6, "{name}: {a} vs {b}");
    }
    let e = fails(
        &[
            "rms", "--model", "flexible", "--speed", "150", "--method", "guess",
        ],
        2,
    );
    assert!(e.contains("auto") && e.contains("quadrature"), "{e}");
}

/// The relative rounding of a computed value in CSV: 10 significant digits.
const CSV_ROUNDING: f64 = 5e-10;

#[test]
fn psd_csv_is_one_sided_per_hz() {
    let dir = temp_dir("psd");
    let path = dir.join("psd.csv");
    ok(&[
        "psd",
        "--model",
        "flexible",
        "--speed",
        "160",
        "--fmax",
        "30",
        "--df",
        "0.005",
        "--out",
        path.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("frequency_hz,centre_m2_per_s4_hz,front_m2_per_s4_hz,rear_m2_per_s4_hz")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 6001);
    // Pointwise the library's to CSV's 10 significant digits, and its integral over Hz is the RMS squared (band 0-30 Hz).
    let m = railvib::models::find("flexible").unwrap();
    let p = Prepared::new(m, &[]).unwrap();
    let lib = p
        .psd(
            &OreB176::default(),
            kmh(160.0),
            &[rows[1000][0]],
            Quantity::Acceleration,
        )
        .unwrap();
    assert!((rows[1000][1] / lib[0][0] - 1.0).abs() <= CSV_ROUNDING);
    let band = p
        .rms(
            &OreB176::default(),
            kmh(160.0),
            &RmsOptions {
                band_hz: Some((0.0, 30.0)),
                ..Default::default()
            },
        )
        .unwrap();
    for o in 0..3 {
        let integral: f64 = rows
            .windows(2)
            .map(|w| 0.5 * (w[0][o + 1] + w[1][o + 1]) * (w[1][0] - w[0][0]))
            .sum();
        assert!(
            (integral.sqrt() / band.rms[o] - 1.0).abs() < 1e-4,
            "output {o}"
        );
    }
    let leftovers: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(leftovers.len(), 1, "no temporary file left");
}

#[test]
fn sweeps_over_speed_and_parameter() {
    let t = ok(&["sweep", "--model", "rigid", "--speed", "100:140:20"]);
    let lines: Vec<&str> = t.lines().collect();
    assert_eq!(
        lines[0],
        "speed_kmh,centre_m_s2,front_m_s2,rear_m_s2,method"
    );
    assert_eq!(lines.len(), 4);
    let (values, method) = lines[2].rsplit_once(',').unwrap();
    assert_eq!(method, "exact");
    let row: Vec<f64> = values.split(',').map(|x| x.parse().unwrap()).collect();
    assert_eq!(row[0], 120.0);
    let lib = library_rms("rigid", &[], 120.0);
    for o in 0..3 {
        assert!((row[o + 1] / lib[o] - 1.0).abs() <= CSV_ROUNDING);
    }
    let t = ok(&[
        "sweep",
        "--model",
        "flexible",
        "--param",
        "zeta_c=0.1:0.3:0.1",
        "--speed",
        "200",
    ]);
    let lines: Vec<&str> = t.lines().collect();
    assert_eq!(lines[0], "zeta_c,centre_m_s2,front_m_s2,rear_m_s2,method");
    assert_eq!(lines.len(), 4);
    let (values, method) = lines[3].rsplit_once(',').unwrap();
    assert_eq!(method, "exact");
    let row: Vec<f64> = values.split(',').map(|x| x.parse().unwrap()).collect();
    assert!((row[0] - 0.3).abs() < 1e-12);
    let lib = library_rms("flexible", &[("zeta_c", 0.3)], 200.0);
    assert!((row[1] / lib[0] - 1.0).abs() <= CSV_ROUNDING);
}

#[test]
fn optimize_json() {
    let v = json(&[
        "optimize", "--model", "rigid", "--param", "zeta_c", "--range", "0.05:0.6", "--output",
        "centre", "--speed", "200", "--format", "json",
    ]);
    assert_eq!(v["param"], "zeta_c");
    let opt = v["optimum"].as_f64().unwrap();
    assert!((opt - 0.197).abs() < 0.005, "{opt}");
    let rms = v["rms"].as_f64().unwrap();
    assert!((rms / library_rms("rigid", &[("zeta_c", opt)], 200.0)[0] - 1.0).abs() < 1e-12);
}

#[test]
fn usage_errors_exit_2_and_say_what_is_allowed() {
    let e = fails(&["rms", "--model", "rigid", "--speed", "100", "--bogus"], 2);
    assert!(e.contains("--bogus"), "{e}");
    let e = fails(&["rms", "--model", "rigid", "--speed", "0"], 2);
    assert!(e.contains("speed must be positive"), "{e}");
    let e = fails(&["rms", "--model", "rigid", "--speed", "-5"], 2);
    assert!(e.contains("speed must be positive"), "{e}");
    let e = fails(
        &[
            "rms", "--model", "rigid", "--speed", "100", "--set", "nosuch=1",
        ],
        2,
    );
    assert!(
        e.contains("unknown parameter `nosuch`") && e.contains("zeta_c"),
        "{e}"
    );
    let e = fails(
        &[
            "rms", "--model", "rigid", "--speed", "100", "--set", "czc=1",
        ],
        2,
    );
    assert!(e.contains("derived"), "{e}");
    let e = fails(
        &["rms", "--model", "rigid", "--speed", "100", "--set", "mc"],
        2,
    );
    assert!(e.contains("NAME=VALUE"), "{e}");
    let e = fails(
        &[
            "optimize", "--model", "rigid", "--param", "zeta_c", "--range", "0.5:0.1", "--output",
            "centre", "--speed", "200",
        ],
        2,
    );
    assert!(e.contains("start must be below the end"), "{e}");
    let e = fails(
        &[
            "optimize", "--model", "rigid", "--param", "zeta_c", "--range", "0.1:0.5", "--output",
            "roof", "--speed", "200",
        ],
        2,
    );
    assert!(e.contains("valid outputs: centre, front, rear"), "{e}");
    let e = fails(&["sweep", "--model", "rigid", "--speed", "100:50:10"], 2);
    assert!(e.contains("start <= end"), "{e}");
    let e = fails(&["rms", "--model", "bogie", "--speed", "100"], 2);
    assert!(e.contains("rigid, flexible"), "{e}");
    let e = fails(
        &[
            "rms", "--model", "rigid", "--speed", "100", "--track", "bumpy",
        ],
        2,
    );
    assert!(e.contains("ore-b176-high, ore-b176-low"), "{e}");
    let e = fails(&["modes", "--model", "rigid", "--format", "xml"], 2);
    assert!(e.contains("table") && e.contains("json"), "{e}");
    fails(&["nosuchcommand"], 2);
}

#[test]
fn reproduce_writes_figures_csvs_and_report() {
    let dir = temp_dir("reproduce");
    let out = railvib(&["reproduce", "--out", dir.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Not a terminal: no progress output; one summary line on standard output.
    assert!(out.stderr.is_empty());
    let summary = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(summary.lines().count(), 1, "{summary}");
    let files = std::fs::read_dir(&dir).unwrap().count();
    let expected_start = format!(
        "wrote {files} files to {} (17 figures, report.md): ",
        dir.display()
    );
    assert!(summary.starts_with(&expected_start), "{summary}");
    assert!(
        summary.contains("17 of 21 claims agree; ") && summary.trim_end().ends_with(" s"),
        "{summary}"
    );
    let mut svgs = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "svg") {
            svgs += 1;
            let svg = std::fs::read_to_string(&p).unwrap();
            assert!(
                svg.starts_with("<svg") && svg.contains("</svg>") && svg.contains("<text"),
                "{p:?}"
            );
            let csv = std::fs::read_to_string(p.with_extension("csv")).unwrap();
            assert!(csv.lines().count() >= 5, "{p:?}");
        }
    }
    assert_eq!(svgs, 17);
    for n in 2..=18 {
        let prefix = format!("fig{n:02}_");
        assert!(
            std::fs::read_dir(&dir).unwrap().any(|e| e
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with(&prefix)),
            "{prefix}"
        );
    }
    // Figure 15: the critical speed at the defaults (the yaw stiffness sweep's factor 1) is the
    // one the report states.
    let csv = std::fs::read_to_string(dir.join("fig15_rigid3d_critical_speed.csv")).unwrap();
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let at_defaults: f64 = csv
        .lines()
        .nth(9)
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        report.contains(&format!("**{at_defaults:.2} km/h**")),
        "{at_defaults}"
    );
    // Figure 13: damping chosen together is never worse than one at a time (the joint search
    // starts from a grid and descends), and the one-at-a-time design no worse than defaults.
    let csv = std::fs::read_to_string(dir.join("fig13_joint_damping.csv")).unwrap();
    assert_eq!(csv.lines().count(), 8, "{csv}");
    for line in csv.lines().skip(1) {
        let x: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        for t in 0..2 {
            let c = &x[1 + 8 * t..1 + 8 * (t + 1)];
            let (one, joint, default) = (c[2], c[5], c[6]);
            assert!(joint <= one * (1.0 + 1e-12) && one <= default, "{line}");
            assert!((c[7] - 100.0 * (1.0 - joint / one)).abs() < 1e-9, "{line}");
        }
    }
    // The report's statuses are those the runtime tests establish (tests/paper_claims.rs).
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let expected = [
        ("bounce", "agrees"),
        ("pitch", "differs"),
        ("bending", "agrees"),
        ("increase-6hz", "differs"),
        ("increase-8hz", "differs"),
        ("increase-10hz", "agrees"),
        ("increase-12hz", "agrees"),
        ("bogies-unaffected", "agrees"),
        ("critical-rigid", "agrees"),
        ("critical-6hz", "agrees"),
        ("zeta-c-rigid-centre", "agrees"),
        ("zeta-c-rigid-front", "agrees"),
        ("zeta-c-rigid-rear", "agrees"),
        ("zeta-c-6hz-centre", "agrees"),
        ("zeta-c-6hz-front", "agrees"),
        ("zeta-c-6hz-rear", "agrees"),
        ("zeta-c-centre-rising", "agrees"),
        ("zeta-c-bogies-as-rigid", "agrees"),
        ("zeta-b-monotone", "agrees"),
        ("zeta-b-rigid-bogies-faster", "agrees"),
        ("zeta-b-flexible-centre-faster", "differs"),
    ];
    // The claims table comes before the first section.
    let rows: Vec<&str> = report
        .lines()
        .take_while(|l| !l.starts_with("## "))
        .filter(|l| l.starts_with("| ") && !l.starts_with("| id"))
        .collect();
    assert!(report.contains("## Comfort") && report.contains("| fvb = 6 Hz | "));
    assert_eq!(rows.len(), expected.len(), "{report}");
    for (row, (id, status)) in rows.iter().zip(expected) {
        let cells: Vec<&str> = row.split(" | ").collect();
        assert_eq!(cells[0].trim_start_matches("| "), id);
        assert!(cells.last().unwrap().starts_with(status), "{row}");
    }
    assert!(report.contains("+108.0 %") && report.contains("1.533 Hz"));
}

#[test]
fn repeated_eigenvalues_say_how_they_were_solved() {
    let dir = temp_dir("twin");
    let file = dir.join("twin.rv");
    std::fs::write(
        &file,
        "vehicle twin \"two identical quarter cars\"\n\
         body s1: rigid { mass = 400 at = 0 bounce z1 }\n\
         body s2: rigid { mass = 400 at = 0 bounce z2 }\n\
         input r at 0\n\
         vertical k1 { between s1 and r at = 0 stiffness = 2e4 damping = 1000 }\n\
         vertical k2 { between s2 and r at = 0 stiffness = 2e4 damping = 1000 }\n\
         output o1 on s1 at 0\n\
         output o2 on s2 at 0\n",
    )
    .unwrap();
    let path = file.to_str().unwrap();
    let v = json(&["rms", "--model", path, "--speed", "160", "--format", "json"]);
    assert_eq!(v["method"], "exact");
    let (o1, o2) = (
        v["rms"]["o1"].as_f64().unwrap(),
        v["rms"]["o2"].as_f64().unwrap(),
    );
    assert!((o1 / o2 - 1.0).abs() < 1e-12, "{o1} {o2}");
    let q = json(&[
        "rms",
        "--model",
        path,
        "--speed",
        "160",
        "--method",
        "quadrature",
        "--format",
        "json",
    ]);
    assert_eq!(q["method"], "quadrature");
    assert!((q["rms"]["o1"].as_f64().unwrap() / o1 - 1.0).abs() < 1e-7);
    let table = ok(&["rms", "--model", path, "--speed", "160"]);
    assert!(table.contains("method: exact"), "{table}");
    let modes = json(&["modes", "--model", path, "--format", "json"]);
    let dominant: Vec<&str> = modes["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["dominant"].as_str().unwrap())
        .collect();
    assert!(
        dominant.contains(&"z1") && dominant.contains(&"z2"),
        "{dominant:?}"
    );
    assert_eq!(modes["modes"][0]["multiplicity"], 2);
    let rows = json(&[
        "sweep",
        "--model",
        path,
        "--speed",
        "100:120:20",
        "--format",
        "json",
    ]);
    let rows = rows["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert!(rows.iter().all(|r| r["method"] == "exact"));
    assert_eq!(rows[1]["speed_kmh"], 120.0);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn an_inerter_to_the_track_is_an_unbounded_acceleration_rms_naming_it() {
    // Exit 1 (the model cannot give that number), the element named, no number printed.
    let model = "tests/models/inerter_to_track.rv";
    for args in [
        vec!["rms", "--model", model, "--speed", "100"],
        vec!["sweep", "--model", model, "--speed", "80:120:20"],
        vec!["comfort", "--model", model, "--speed", "100"],
    ] {
        let out = railvib(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.contains("unbounded") && stderr.contains("mount"),
            "{stderr}"
        );
        assert!(out.stdout.is_empty(), "{args:?} printed a number");
    }
    // Its PSD exists.
    let psd = ok(&[
        "psd", "--model", model, "--speed", "100", "--fmax", "5", "--df", "1",
    ]);
    assert_eq!(psd.lines().count(), 7);
}

#[test]
fn the_element_library_is_compiled_in() {
    let listed = ok(&["models"]);
    for name in [
        "series_dampers",
        "inerter",
        "anti_bending_bars",
        "equipment",
        "articulated",
    ] {
        assert!(listed.contains(&format!("{name} ")), "{name}");
        let rms = json(&["rms", "--model", name, "--speed", "160", "--format", "json"]);
        assert_eq!(rms["method"], "exact", "{name}");
    }
}
