//! The warnings of a vehicle file on the command line: `check` prints them to standard error
//! and counts them, every command that loads the file prints them once, `--deny warnings`
//! makes them errors; and `check --format json`'s diagnostics: their severity, every note,
//! and a file that is not UTF-8.

mod common;
use common::cli::{railvib, temp_dir};
use serde_json::Value;

const UNUSED: &str = "tests/bad_models/warnings/unused_parameter.rv";

/// The exit status, standard output and standard error.
fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let out = railvib(args);
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    (out.status.code(), text(&out.stdout), text(&out.stderr))
}

#[test]
fn check_prints_warnings_to_stderr_and_counts_them() {
    let (status, out, err) = run(&["check", UNUSED]);
    assert_eq!(status, Some(0), "{err}");
    assert!(out.trim_end().ends_with("3 parameters; 1 warning"), "{out}");
    assert!(
        err.starts_with("warning[W0001]: parameter `spare` is never used\n --> "),
        "{err}"
    );
    assert!(err.contains("1 warning in "), "{err}");
    // Denied, the warning is an error: the same rendering under `error`, and exit 1.
    let (status, out, err) = run(&["check", UNUSED, "--deny", "warnings"]);
    assert_eq!(status, Some(1), "{err}");
    assert!(out.is_empty(), "{out}");
    assert!(err.starts_with("error[W0001]: parameter `spare`"), "{err}");
    assert!(
        err.contains("= note: `--deny warnings` makes every warning an error"),
        "{err}"
    );
    assert!(err.contains("1 error in "), "{err}");
    // A clean file says nothing more than it did.
    let (status, out, err) = run(&["check", "models/rigid.rv", "--deny", "warnings"]);
    assert_eq!((status, err.as_str()), (Some(0), ""));
    assert!(!out.contains("warning"), "{out}");
}

#[test]
fn every_command_that_loads_a_file_prints_its_warnings_once() {
    for args in [
        vec!["modes", "--model", UNUSED],
        vec!["rms", "--model", UNUSED, "--speed", "100"],
        vec!["matrices", "--model", UNUSED],
        vec!["expand", UNUSED],
    ] {
        let (status, out, err) = run(&args);
        assert_eq!(status, Some(0), "{args:?}: {err}");
        assert!(!out.is_empty());
        assert_eq!(err.matches("warning[W0001]").count(), 1, "{args:?}: {err}");
        let mut denied = args.clone();
        denied.extend(["--deny", "warnings"]);
        let (status, out, err) = run(&denied);
        assert_eq!(status, Some(1), "{denied:?}: {err}");
        assert!(out.is_empty(), "{denied:?}: {out}");
        assert!(err.starts_with("error[W0001]"), "{denied:?}: {err}");
    }
    // `--deny` names what it denies.
    let (status, _, err) = run(&["check", UNUSED, "--deny", "errors"]);
    assert_eq!(status, Some(2), "{err}");
}

#[test]
fn check_json_gives_each_diagnostic_its_severity() {
    let (status, out, err) = run(&["check", UNUSED, "--format", "json"]);
    assert_eq!((status, err.as_str()), (Some(0), ""));
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        (v["ok"].as_bool(), v["errors"].as_array().map(Vec::len)),
        (Some(true), Some(0))
    );
    let w = &v["warnings"][0];
    assert_eq!(
        (
            w["code"].as_str(),
            w["severity"].as_str(),
            w["primary"]["line"].as_u64()
        ),
        (Some("W0001"), Some("warning"), Some(7))
    );
    let (status, out, _) = run(&["check", UNUSED, "--format", "json", "--deny", "warnings"]);
    assert_eq!(status, Some(1));
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["ok"].as_bool(), Some(false));
    assert_eq!(v["errors"][0]["severity"].as_str(), Some("error"), "{v}");
    assert_eq!(v["errors"][0]["code"].as_str(), Some("W0001"), "{v}");
}

#[test]
fn check_json_keeps_the_notes_of_instances() {
    let dir = temp_dir("instances");
    let file = dir.join("wheels.rv");
    let text = "vehicle q \"two wheels\"\nbody car: rigid { mass = 1000 bounce z }\n\
        assembly wheel(x, on) {\n    input w at x\n    vertical s { between on and w at = x stiffness = kk }\n}\n\
        use wheel front(x = 1, on = car)\noutput top on car at 0\n";
    std::fs::write(&file, text).unwrap();
    let (status, out, err) = run(&["check", file.to_str().unwrap(), "--format", "json"]);
    assert_eq!((status, err.as_str()), (Some(1), ""));
    let v: Value = serde_json::from_str(&out).unwrap();
    let e = &v["errors"][0];
    assert_eq!(e["code"].as_str(), Some("E0015"), "{v}");
    let notes: Vec<&str> = e["notes"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(
        notes
            .iter()
            .any(|n| n.starts_with("in instance front of wheel, at ")
                && n.ends_with("wheels.rv:7:1")),
        "{notes:?}"
    );
    // The text rendering has the same note.
    let (_, _, err) = run(&["check", file.to_str().unwrap()]);
    assert!(
        err.contains("= note: in instance front of wheel, at "),
        "{err}"
    );
}

#[test]
fn check_json_reports_a_file_that_is_not_utf8() {
    let dir = temp_dir("latin1");
    let file = dir.join("latin1.rv");
    std::fs::write(&file, b"vehicle v \"a vehicle\"\n# Gew\xE4hr\n").unwrap();
    let (status, out, err) = run(&["check", file.to_str().unwrap(), "--format", "json"]);
    assert_eq!((status, err.as_str()), (Some(1), ""));
    let v: Value = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out}"));
    assert_eq!(v["ok"].as_bool(), Some(false));
    let e = &v["errors"][0];
    assert_eq!(
        (
            e["code"].as_str(),
            e["severity"].as_str(),
            e["message"].as_str()
        ),
        (
            Some("E0001"),
            Some("error"),
            Some("invalid UTF-8 (byte 0xE4)")
        )
    );
    assert_eq!(
        (
            e["primary"]["line"].as_u64(),
            e["primary"]["column"].as_u64()
        ),
        (Some(2), Some(6))
    );
    assert!(v["file"].as_str().unwrap().ends_with("latin1.rv"), "{v}");
}
