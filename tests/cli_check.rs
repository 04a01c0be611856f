//! End-to-end tests of the commands on a vehicle file itself: `check` (text and JSON, every
//! span with its place), `expand` (a flat file computing like the original) and `explain`.

mod common;
use common::cli::{fails, ok, railvib, temp_dir};

#[test]
fn check_reports_ok_and_diagnostics() {
    let t = ok(&["check", "models/flexible.rv"]);
    assert!(
        t.contains("ok: vehicle `flexible` with 7 coordinates"),
        "{t}"
    );
    let dir = temp_dir("check");
    let bad = dir.join("bad.rv");
    let text = std::fs::read_to_string("models/rigid.rv")
        .unwrap()
        .replace("stiffness = 2 * kzc", "stiffness = 2 * kzcc")
        .replace(
            "between frame and car  at = x  stiffness = 2 * kthc",
            "between frame and frame  at = x  stiffness = 2 * kthc",
        );
    std::fs::write(&bad, text).unwrap();
    let e = fails(&["check", bad.to_str().unwrap()], 1);
    assert!(e.contains("unknown parameter `kzcc`"), "{e}");
    assert!(
        e.contains("joins rigid body `bogie2.frame` to itself"),
        "{e}"
    );
    // Inside the bogie assembly: the instance each error was reached by.
    assert!(
        e.contains("= note: in instance bogie1 of bogie, at "),
        "{e}"
    );
    assert!(e.contains("bad.rv:") && e.contains('^'), "{e}");
    assert!(e.contains("errors in"), "{e}");
    // Not UTF-8: an invalid file (exit 1), located at the first bad byte.
    let latin1 = dir.join("latin1.rv");
    let mut bytes = b"vehicle v \"a vehicle\"\n# Gew\xE4hr\n".to_vec();
    bytes.extend_from_slice(b"body b: rigid { mass = 1 bounce z }\n");
    std::fs::write(&latin1, &bytes).unwrap();
    for args in [
        vec!["check", latin1.to_str().unwrap()],
        vec!["modes", "--model", latin1.to_str().unwrap()],
    ] {
        let e = fails(&args, 1);
        assert!(e.contains("invalid UTF-8 (byte 0xE4)"), "{e}");
        assert!(e.contains("latin1.rv:2:6"), "{e}");
    }
}

#[test]
fn check_json_gives_every_span_with_its_place() {
    let dir = temp_dir("check-json");
    let bad = dir.join("unclosed.rv");
    let text = "vehicle q \"x\"\nparam m = 1000 [kg] \"mass\"\nbody car: rigid { mass = m bounce z\ninput road at 0\nvertical s { between car and road at = 0 stiffness = 1e5 damping = 1e3 }\noutput top on car at 0\n";
    std::fs::write(&bad, text).unwrap();
    let out = railvib(&["check", bad.to_str().unwrap(), "--format", "json"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["ok"], false);
    let errors = v["errors"].as_array().unwrap();
    assert_eq!(errors.len(), 1, "{v}");
    let e = &errors[0];
    assert_eq!(
        (e["severity"].as_str(), e["code"].as_str()),
        (Some("error"), Some("E0006"))
    );
    let (p, s) = (&e["primary"], &e["secondary"][0]);
    assert_eq!(
        (p["line"].as_u64(), p["column"].as_u64()),
        (Some(4), Some(1))
    );
    let bytes = |x: &serde_json::Value| {
        x["start"].as_u64().unwrap() as usize..x["end"].as_u64().unwrap() as usize
    };
    assert_eq!(&text[bytes(p)], "input");
    assert_eq!(&text[bytes(s)], "{");
    assert_eq!(s["message"], "this `{` is never closed");
    // A misspelling carries its suggestion.
    std::fs::write(
        &bad,
        text.replace("bounce z\n", "bounce z }\n")
            .replace("on car", "on cra"),
    )
    .unwrap();
    let out = railvib(&["check", bad.to_str().unwrap(), "--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["errors"][0]["suggestion"], "car", "{v}");
    let ok = railvib(&["check", "models/rigid.rv", "--format", "json"]);
    assert!(ok.status.success());
    let v: serde_json::Value = serde_json::from_slice(&ok.stdout).unwrap();
    assert_eq!(
        (v["ok"].as_bool(), v["vehicle"].as_str()),
        (Some(true), Some("rigid"))
    );
}

#[test]
fn expand_prints_a_flat_file_that_computes_like_the_original() {
    let flat = ok(&["expand", "models/flexible.rv"]);
    assert!(flat.contains("body bogie1.frame: rigid"), "{flat}");
    assert!(
        !flat.contains("\nextends") && !flat.contains("\nuse "),
        "{flat}"
    );
    let dir = temp_dir("expand");
    let file = dir.join("flat.rv");
    std::fs::write(&file, &flat).unwrap();
    let path = file.to_str().unwrap();
    for args in [
        vec!["matrices", "--format", "json"],
        vec!["rms", "--speed", "160", "--format", "json"],
    ] {
        let mut original = args.clone();
        original.extend(["--model", "models/flexible.rv"]);
        let mut flattened = args.clone();
        flattened.extend(["--model", path]);
        assert_eq!(ok(&flattened), ok(&original), "{args:?}");
    }
    // A file with errors: its diagnostics, exit 1; no file: a usage error.
    let bad = dir.join("bad.rv");
    std::fs::write(&bad, "vehicle v \"\"\nextends \"nowhere.rv\"\n").unwrap();
    let e = fails(&["expand", bad.to_str().unwrap()], 1);
    assert!(e.contains("cannot read base file"), "{e}");
    fails(&["expand", "no/such/file.rv"], 2);
}

#[test]
fn explain_prints_each_code_and_refuses_unknown_ones() {
    for code in model_frontend::Code::ALL {
        // As printed, and without its `E` and zeros.
        let short = code.id().trim_start_matches(['E', '0']);
        for asked in [code.id(), short] {
            let text = ok(&["explain", asked]);
            assert_eq!(text.trim_end(), code.explanation().trim_end(), "{asked}");
        }
    }
    let list = ok(&["explain"]);
    assert_eq!(list.lines().count(), model_frontend::Code::ALL.len());
    assert!(
        list.starts_with("E0001  the file is not UTF-8 text\n"),
        "{list}"
    );
    for bad in ["E0999", "E0000", "syntax"] {
        let out = railvib(&["explain", bad]);
        assert_eq!(out.status.code(), Some(2), "{bad}");
        let e = String::from_utf8_lossy(&out.stderr);
        assert!(e.contains("codes are E0001 to E0042"), "{e}");
    }
}

#[test]
fn a_diagnostic_names_the_code_that_explain_describes() {
    let dir = temp_dir("explain");
    let bad = dir.join("typo.rv");
    let text = "vehicle q \"x\"\nparam m = 1000 [kg] \"mass\"\nbody car: rigid { mass = mm bounce z }\ninput road at 0\nvertical s { between car and road at = 0 stiffness = 1e5 }\noutput top on car at 0\n";
    std::fs::write(&bad, text).unwrap();
    let out = railvib(&["check", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let shown = String::from_utf8_lossy(&out.stderr);
    assert!(
        shown.starts_with("error[E0015]: unknown parameter `mm`"),
        "{shown}"
    );
    assert!(
        shown
            .trim_end()
            .ends_with("For more on this error (E0015), try `railvib explain E0015`."),
        "{shown}"
    );
    let explained = ok(&["explain", "E0015"]);
    assert!(
        explained.starts_with("# E0015: an expression names no parameter"),
        "{explained}"
    );
}
