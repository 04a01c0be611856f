//! Units on the command line: `check` shows parameters converted to SI in both units, and
//! `--set` takes a value with a unit, converted and checked against the parameter's.

mod common;
use common::cli::railvib;

/// A quarter car written in t, kN/m and kN s/m.
fn quarter_in_kilo_units() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("railvib-cli-units-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("kilo.rv");
    std::fs::write(
        &path,
        "vehicle q \"a quarter car in kilo-units\"\nparam m = 36 [t] \"mass\"\n\
         param kz = 3500 [kN/m] \"stiffness\"\nparam c = 20 [kN s/m] \"damping\"\n\
         body car: rigid { mass = m bounce z }\ninput w at 0\n\
         vertical s { between car and w at = 0 stiffness = kz damping = c }\n\
         output top on car at 0\n",
    )
    .unwrap();
    path
}

fn rms(args: &[&str]) -> f64 {
    let out = railvib(&[&["rms", "--speed", "100", "--format", "json"], args].concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    v["rms"]["top"].as_f64().unwrap()
}

#[test]
fn check_shows_both_units_and_set_converts() {
    let path = quarter_in_kilo_units();
    let file = path.to_str().unwrap();
    let out = railvib(&["check", file]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(
        text.contains("  kz = 3500 kN/m = 3.5e6 N/m\n") && text.contains("  m = 36 t = 3.6e4 kg\n"),
        "{text}"
    );
    // The file's defaults, the same values set in SI, and set in other units agree.
    let base = rms(&["--model", file]);
    let si = rms(&["--model", file, "--set", "kz=3.5e6", "--set", "m=36000"]);
    let units = rms(&[
        "--model",
        file,
        "--set",
        "kz=3.5 MN/m",
        "--set",
        "m=36000000g",
    ]);
    assert_eq!((base, base), (si, units));
    let softer = rms(&["--model", file, "--set", "kz=3500"]);
    assert!(softer != base, "3500 N/m is not 3500 kN/m");
    // A unit of another dimension, or one that does not parse, is a usage error.
    for (set, says) in [
        ("kz=3.5 kg", "`kz` is in N/m, not kg"),
        ("kz=3.5 [KN/m]", "unknown unit `KN`"),
    ] {
        let out = railvib(&["rms", "--model", file, "--speed", "100", "--set", set]);
        let e = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{set}: {e}");
        assert!(e.contains(says), "{set}: {e}");
    }
}
