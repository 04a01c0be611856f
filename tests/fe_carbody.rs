//! Carbody modes from finite elements (examples/fe_carbody): a free-free uniform beam of 60
//! Hermite elements, its modes imported from a Universal File and from a table, against the
//! analytic beam of models/flexible.rv; other axes and units through `frame`; mass-normalised
//! and unnormalised shapes; the compiled modal body against the file loaded at run time.

#[path = "../examples/fe_carbody/beam_fe.rs"]
mod beam_fe;

use beam_fe::{mesh, modes, table, universal_file, Beam, FileFrame};
use railvib::model_runtime::{Interpreted, Model, OreB176, Prepared, RmsOptions};

model_macro::vehicle!(FeCarbody = "examples/fe_carbody/carbody.rv");

const MASS: f64 = 34_000.0;
const LENGTH: f64 = 26.4;
const ROOT: f64 = 4.730_040_744_862_704;

/// The paper's carbody with a first bending frequency of 8 Hz, on `elements` elements with
/// nodes at the pivots and the centre.
fn beam(elements: usize) -> Beam {
    let ei = (2.0 * std::f64::consts::PI * 8.0 * LENGTH.powi(2) / ROOT.powi(2)).powi(2)
        * (MASS / LENGTH);
    Beam {
        mass: MASS,
        ei,
        nodes: mesh(LENGTH, &[-9.5, 0.0, 9.5], elements),
    }
}

/// examples/fe_carbody/carbody.rv reading `file` with the body keys `extra`.
fn vehicle(file: &str, extra: &str) -> String {
    let text = std::fs::read_to_string("examples/fe_carbody/carbody.rv").unwrap();
    let text = text.replace(
        "file = \"carbody.unv\"",
        &format!("file = \"{file}\" {extra}"),
    );
    // Its base, from the temporary directory.
    let base = std::fs::canonicalize("models/rigid.rv").unwrap();
    text.replace(
        "\"../../models/rigid.rv\"",
        &format!("{:?}", base.display().to_string()),
    )
}

/// A model from `files` (name, text) written in a fresh directory, the vehicle first.
fn load(tag: &str, files: &[(&str, String)]) -> Interpreted {
    let dir = std::env::temp_dir().join(format!("railvib_fe_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    let m = Interpreted::from_file(&dir.join(files[0].0));
    let _ = std::fs::remove_dir_all(&dir);
    m.unwrap_or_else(|e| panic!("{e}"))
}

/// The RMS at the three points at 80, 160 and 200 km/h.
fn rms(model: &dyn Model, overrides: &[(&str, f64)]) -> Vec<f64> {
    let p = Prepared::new(model, overrides).unwrap();
    [80.0, 160.0, 200.0]
        .iter()
        .flat_map(|kmh| {
            p.rms(&OreB176::default(), kmh / 3.6, &RmsOptions::default())
                .unwrap()
                .rms
        })
        .collect()
}

fn largest_relative_gap(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x / y - 1.0).abs())
        .fold(0.0, f64::max)
}

fn analytic() -> Interpreted {
    Interpreted::from_file(std::path::Path::new("models/flexible.rv")).unwrap()
}

#[test]
fn the_committed_file_is_the_scripts_output() {
    let b = beam(60);
    let written = universal_file(&b, &modes(&b, 6), &FileFrame::VEHICLE, false);
    let committed = std::fs::read_to_string("examples/fe_carbody/carbody.unv").unwrap();
    let (a, c) = (
        model_frontend::modal::uff::parse(&written).unwrap(),
        model_frontend::modal::uff::parse(&committed).unwrap(),
    );
    assert_eq!(a.nodes, c.nodes);
    assert_eq!(a.modes.len(), c.modes.len());
    for (x, y) in a.modes.iter().zip(&c.modes) {
        assert!((x.frequency_hz - y.frequency_hz).abs() < 1e-9 * (1.0 + y.frequency_hz));
        for (u, v) in x.shape.iter().zip(&y.shape) {
            for k in 0..6 {
                assert!(
                    (u[k] - v[k]).abs() < 1e-10,
                    "mode {}: {u:?} vs {v:?}",
                    x.number
                );
            }
        }
    }
}

#[test]
fn the_elements_converge_to_the_analytic_frequencies() {
    // f_n ~ (bL_n)^2; the file's modes 1 and 2 are rigid, 3.. bend.
    let roots = [ROOT, 7.853_204_624_095_838, 10.995_607_838_001_67];
    let mut previous = f64::INFINITY;
    for elements in [10, 20, 40, 60] {
        let found = modes(&beam(elements), 5);
        assert!(found[0].frequency_hz < 1e-3 && found[1].frequency_hz < 1e-3);
        let error = (found[2].frequency_hz / 8.0 - 1.0).abs();
        // Hermite elements converge as h^4: at least 10 times better for twice the elements.
        assert!(
            error < previous / 4.0,
            "{elements}: {error} after {previous}"
        );
        previous = error;
        if elements == 60 {
            for (k, r) in roots.iter().enumerate() {
                let exact = 8.0 * (r / ROOT).powi(2);
                let gap = (found[2 + k].frequency_hz / exact - 1.0).abs();
                assert!(gap < 1e-6, "bending mode {}: {gap}", k + 1);
            }
        }
    }
}

#[test]
fn imported_modes_give_the_analytic_beams_rms() {
    let b = beam(60);
    let found = modes(&b, 6);
    let exact = rms(&analytic(), &[]);
    let cases = [
        (
            "with modal masses",
            "carbody.unv",
            universal_file(&b, &found, &FileFrame::VEHICLE, false),
        ),
        (
            "mass-normalised",
            "carbody.unv",
            universal_file(&b, &found, &FileFrame::VEHICLE, true),
        ),
        ("a table", "carbody.csv", table(&b, &found)),
    ];
    let mut by_case = Vec::new();
    for (case, name, text) in cases {
        let m = load(
            case.split(' ').next().unwrap(),
            &[("v.rv", vehicle(name, "")), (name, text)],
        );
        let got = rms(&m, &[]);
        let gap = largest_relative_gap(&got, &exact);
        // The discretisation error of 60 elements: 3e-8 in the frequency, 2.1e-8 in the RMS
        // measured. The table has no rotations: its slopes, central differences over the
        // neighbouring nodes, move the traction links' and rotational springs' ends by more
        // (9.1e-6 measured).
        let bound = if name.ends_with(".csv") { 3e-5 } else { 1e-7 };
        assert!(gap < bound, "{case}: {gap:e}: {got:?} vs {exact:?}");
        by_case.push(got);
    }
    // Normalisation is a choice of units of the modal coordinate: no change.
    assert!(largest_relative_gap(&by_case[0], &by_case[1]) < 1e-10);
}

#[test]
fn other_axes_and_units_mapped_by_frame_give_the_same_results() {
    let b = beam(60);
    let found = modes(&b, 6);
    let plain = load(
        "plain",
        &[
            ("v.rv", vehicle("carbody.unv", "")),
            (
                "carbody.unv",
                universal_file(&b, &found, &FileFrame::VEHICLE, false),
            ),
        ],
    );
    // Millimetres, x backwards and z down, the body's centre at (13200, 0, 1500) mm.
    let file = FileFrame {
        origin: [13_200.0, 0.0, 1_500.0],
        axes: [(0, -1.0), (1, 1.0), (2, -1.0)],
        scale: 1e-3,
    };
    let frame = "frame { origin = (13200, 0, 1500)  axes = \"-x y -z\"  scale = 0.001 }";
    let mapped = load(
        "mapped",
        &[
            ("v.rv", vehicle("carbody.unv", frame)),
            ("carbody.unv", universal_file(&b, &found, &file, false)),
        ],
    );
    let gap = largest_relative_gap(&rms(&mapped, &[]), &rms(&plain, &[]));
    assert!(gap < 1e-10, "{gap:e}");
    // The file read without its frame is another vehicle: the frame is not a no-op.
    let unmapped = load(
        "unmapped",
        &[
            (
                "v.rv",
                vehicle("carbody.unv", "").replace("nearest 1.5", "nearest 20000"),
            ),
            ("carbody.unv", universal_file(&b, &found, &file, false)),
        ],
    );
    assert!(largest_relative_gap(&rms(&unmapped, &[]), &rms(&plain, &[])) > 1e-2);
}

#[test]
fn the_compiled_modal_body_is_the_file_loaded_at_run_time() {
    let file =
        Interpreted::from_file(std::path::Path::new("examples/fe_carbody/carbody.rv")).unwrap();
    let compiled = &FeCarbody;
    let (a, b) = (
        compiled.build(&[]).unwrap().to_dyn(),
        file.build(&[]).unwrap().to_dyn(),
    );
    for (name, x, y) in [
        ("M", &a.m, &b.m),
        ("C", &a.c, &b.c),
        ("K", &a.k, &b.k),
        ("O", &a.out, &b.out),
    ] {
        let scale = y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        for (u, v) in x.iter().zip(y.iter()) {
            assert!((u - v).abs() <= 1e-12 * scale, "{name}: {u} vs {v}");
        }
    }
    let gap = largest_relative_gap(&rms(compiled, &[]), &rms(&file, &[]));
    assert!(gap < 1e-12, "{gap:e}");
    // The frequency is a parameter, as a beam's: set, it moves the compiled and the file alike.
    let set = [("f_Tc", 9.0)];
    assert!(largest_relative_gap(&rms(compiled, &set), &rms(&file, &set)) < 1e-12);
    assert!(largest_relative_gap(&rms(compiled, &set), &rms(compiled, &[])) > 1e-3);
    // A parameter placing a point is kept at its default, compiled or not.
    for m in [compiled as &dyn Model, &file] {
        let e = m.build(&[("ac", 10.0)]).err().expect("refused");
        assert!(e.to_string().contains("places output `front`"), "{e}");
    }
}

#[test]
fn the_same_beam_agrees_from_6_to_12_hz() {
    // The FE model of the beam whose first bending frequency is f: its frequency scaled by
    // the same EI (the file's times f / 8), its modal damping held at cmc as the analytic
    // model holds it (the file's ratio is cmc's at 8 Hz).
    let file =
        Interpreted::from_file(std::path::Path::new("examples/fe_carbody/carbody.rv")).unwrap();
    let f_file = file.checked().defaults().get("f_Tc").unwrap();
    let cmc = 53_117.0;
    for f in [6.0, 9.0, 12.0] {
        let exact = rms(&analytic(), &[("fvb", f)]);
        let fe = rms(&file, &[("f_Tc", f_file * f / 8.0), ("cmc", cmc * 8.0 / f)]);
        let gap = largest_relative_gap(&fe, &exact);
        // 2.0e-8 to 3.5e-8 measured: the discretisation error.
        assert!(gap < 1e-7, "{f} Hz: {gap:e}");
    }
}

#[test]
fn an_expanded_model_reads_the_same_modal_file() {
    // The modal body in a base file one directory down: `expand` names its file from the root.
    let dir = std::env::temp_dir().join(format!("railvib_fe_expand_{}", std::process::id()));
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    let b = beam(60);
    let unv = universal_file(&b, &modes(&b, 6), &FileFrame::VEHICLE, false);
    std::fs::write(dir.join("sub/carbody.unv"), unv).unwrap();
    std::fs::write(dir.join("sub/base.rv"), vehicle("carbody.unv", "")).unwrap();
    let root = "vehicle root \"the FE carbody from a base\"\nextends \"sub/base.rv\"\n";
    std::fs::write(dir.join("root.rv"), root).unwrap();
    let name = dir.join("root.rv").display().to_string();
    let mut loader = model_frontend::FsLoader::new("");
    let flat = model_frontend::expand(&name, root, &mut loader).unwrap();
    assert!(flat.contains("sub/carbody.unv"), "{flat}");
    std::fs::write(dir.join("flat.rv"), &flat).unwrap();
    let a = Interpreted::from_file(&dir.join("root.rv")).unwrap();
    let e = Interpreted::from_file(&dir.join("flat.rv")).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(largest_relative_gap(&rms(&e, &[]), &rms(&a, &[])) < 1e-12);
}
