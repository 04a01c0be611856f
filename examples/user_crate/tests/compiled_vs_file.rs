//! The compiled vehicle against the same file loaded at run time (`Interpreted::from_file`):
//! the sizes the README gives, the same matrices and the same RMS.

use std::path::Path;

use model_runtime::{kmh, FixedSystem, Interpreted, LinearSystem, Model, OreB176, ParamSet};
use model_runtime::{Prepared, RmsMethod};

fn file() -> Interpreted {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("vehicles/first.rv");
    Interpreted::from_file(&path).expect("vehicles/first.rv loads")
}

#[test]
fn sizes_are_the_files() {
    let ride = user_crate::ride().unwrap();
    // The README's `FixedSystem<2, 2, 2>`, checked by the compiler ..
    let sys: &FixedSystem<2, 2, 2> = &ride.system;
    // .. and the file's coordinates, inputs and outputs, counted by the interpreter.
    let file = file();
    let info = file.info();
    let counts = (info.dofs.len(), info.inputs.len(), info.outputs.len());
    assert_eq!(sys.dims(), counts);
    assert_eq!((sys.m.nrows(), sys.ku.ncols(), sys.out.nrows()), counts);
    assert_eq!(ride.outputs, info.outputs);
    assert_eq!(user_crate::First.info().dofs, info.dofs);
}

#[test]
fn derived_values_follow_the_set() {
    let ride = user_crate::ride().unwrap();
    let p = &ride.params;
    assert_eq!(p.get("zeta").unwrap(), 0.25);
    let c = 0.25 * (2.0 * p.get("k").unwrap() * p.get("m").unwrap()).sqrt();
    let got = p.get("c").unwrap();
    assert!(
        (got - c).abs() <= 1e-12 * c,
        "c = {got}, zeta sqrt(2 k m) = {c}"
    );
    assert_ne!(got, user_crate::FirstParams::default().get("c").unwrap());
    // `assemble(&p)` is the file's matrices with the same override.
    let compiled = ride.system.to_dyn();
    let loaded = file().build(&[("zeta", 0.25)]).unwrap().to_dyn();
    for (name, a, b) in [
        ("M", &compiled.m, &loaded.m),
        ("C", &compiled.c, &loaded.c),
        ("K", &compiled.k, &loaded.k),
        ("Ku", &compiled.ku, &loaded.ku),
        ("Cu", &compiled.cu, &loaded.cu),
        ("O", &compiled.out, &loaded.out),
    ] {
        assert_eq!(a.shape(), b.shape(), "{name}");
        let scale = b.amax().max(f64::MIN_POSITIVE);
        assert!((a - b).amax() <= 1e-12 * scale, "{name}: {a} against {b}");
    }
}

#[test]
fn rms_at_120_kmh_is_the_files() {
    let ride = user_crate::ride().unwrap();
    let file = file();
    let loaded = Prepared::new(&file, &[("zeta", 0.25)])
        .unwrap()
        .rms(&OreB176::default(), kmh(120.0), &Default::default())
        .unwrap();
    assert_eq!(ride.rms.rms.len(), 2);
    assert_eq!(ride.rms.method, loaded.method);
    assert_ne!(ride.rms.method, RmsMethod::Auto);
    for (o, (a, b)) in ride.rms.rms.iter().zip(&loaded.rms).enumerate() {
        assert!(a.is_finite() && *a > 0.0, "output {o}: {a}");
        assert!(
            (a - b).abs() <= 1e-12 * b,
            "output {o}: compiled {a}, file {b}"
        );
    }
    // The override is used: the file's own zeta gives other values.
    let default = Prepared::new(&file, &[])
        .unwrap()
        .rms(&OreB176::default(), kmh(120.0), &Default::default())
        .unwrap();
    for (a, b) in ride.rms.rms.iter().zip(&default.rms) {
        assert!(
            (a - b).abs() > 1e-6 * b,
            "zeta = 0.25 gives {a}, the file's 0.15 {b}"
        );
    }
}
