//! Running the `railvib` binary from a test: its output, or its status and standard error.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

use serde_json::Value;

/// Runs the binary in the crate's directory.
pub fn railvib(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_railvib"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("binary runs")
}

/// Runs a command that must succeed, returning its standard output.
pub fn ok(args: &[&str]) -> String {
    let out = railvib(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{args:?} failed: {stderr}");
    assert!(!stderr.contains("panicked"));
    String::from_utf8(out.stdout).unwrap()
}

/// Runs a command that must fail with `code`, returning its standard error.
pub fn fails(args: &[&str], code: i32) -> String {
    let out = railvib(args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(code), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

/// Runs a command that must print JSON.
pub fn json(args: &[&str]) -> Value {
    serde_json::from_str(&ok(args)).expect("valid JSON")
}

/// An empty directory for this test process.
pub fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("railvib-cli-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
