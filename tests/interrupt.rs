//! Nothing lost: `sweep --out` and `reproduce` interrupted with SIGINT or SIGTERM leave the
//! previous outputs intact and no partial or temporary files, and exit with 130 or 143.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

fn start(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_railvib"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("binary starts")
}

/// Sends `signal` (`INT` or `TERM`) after `after`, then waits; the exit status (`None` when
/// killed by the signal itself, with no handler).
fn interrupt(mut child: Child, signal: &str, after: Duration) -> Option<i32> {
    std::thread::sleep(after);
    let _ = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status();
    child.wait().unwrap().code()
}

/// The report with the run time it states (`in 0.37 s`) taken out.
fn without_run_time(bytes: Vec<u8>) -> Vec<u8> {
    let text = String::from_utf8(bytes).expect("the report is UTF-8");
    let Some(at) = text.find(" RMS evaluations in ") else {
        panic!("the report states its run time");
    };
    let end = text[at..].find(" s").expect("the run time has a unit") + at;
    format!("{}{}", &text[..at], &text[end..]).into_bytes()
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("railvib-int-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn no_temporaries(dir: &Path) {
    for e in std::fs::read_dir(dir).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(!name.contains(".tmp-"), "left behind: {name}");
    }
}

#[test]
fn an_interrupted_sweep_keeps_the_previous_file() {
    let dir = temp_dir("sweep");
    let out = dir.join("sweep.csv");
    let path = out.to_str().unwrap();
    let first = start(&[
        "sweep",
        "--model",
        "rigid",
        "--speed",
        "100:120:10",
        "--out",
        path,
    ])
    .wait()
    .unwrap();
    assert!(first.success());
    let previous = std::fs::read(&out).unwrap();
    for (ms, signal, code) in [(100, "INT", 130), (400, "INT", 130), (250, "TERM", 143)] {
        // About 2000 quadrature RMS evaluations: seconds, interrupted long before the end.
        let child = start(&[
            "sweep",
            "--model",
            "flexible",
            "--speed",
            "20:220:0.1",
            "--method",
            "quadrature",
            "--out",
            path,
        ]);
        assert_eq!(
            interrupt(child, signal, Duration::from_millis(ms)),
            Some(code),
            "SIG{signal} at {ms} ms"
        );
        assert_eq!(std::fs::read(&out).unwrap(), previous, "changed at {ms} ms");
        no_temporaries(&dir);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_interrupted_reproduce_leaves_only_complete_files() {
    let dir = temp_dir("reproduce");
    let path = dir.to_str().unwrap();
    let began = std::time::Instant::now();
    assert!(start(&["reproduce", "--out", path])
        .wait()
        .unwrap()
        .success());
    let whole = began.elapsed();
    let snapshot = |d: &Path| {
        let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                let name = e.file_name().to_string_lossy().into_owned();
                let bytes = std::fs::read(e.path()).unwrap();
                let bytes = if name == "report.md" {
                    without_run_time(bytes)
                } else {
                    bytes
                };
                (name, bytes)
            })
            .collect();
        files.sort();
        files
    };
    let previous = snapshot(&dir);
    // The run is deterministic, so every file is byte-identical whether it is the old one or
    // a new one (but for the run time the report states); a partial file would differ.
    // Interrupt at several points of the run, as fractions of the first run's wall time.
    // A run that finished before the signal exits 0; otherwise the handler's status.
    for (fraction, signal, code) in [
        (0.15, "INT", 130),
        (0.4, "TERM", 143),
        (0.65, "INT", 130),
        (0.9, "TERM", 143),
    ] {
        let child = start(&["reproduce", "--out", path]);
        let after = whole.mul_f64(fraction);
        let ms = after.as_millis();
        let status = interrupt(child, signal, after);
        assert!(
            status == Some(code) || status == Some(0),
            "SIG{signal} at {ms} ms: {status:?}"
        );
        no_temporaries(&dir);
        assert_eq!(snapshot(&dir), previous, "SIG{signal} at {ms} ms");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
