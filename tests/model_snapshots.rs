//! Snapshots per model file: symbolic matrices, numeric matrices at the defaults (`{:.6e}`)
//! from the generated code, and the emitted code (prettyplease).

use model_codegen::{emit, EmitOptions};
use model_runtime::DynSystem;
use quote::{format_ident, quote};

model_macro::vehicle!(TwoModes = "examples/two_bending_modes.rv");

const FILES: [(&str, &str); 3] = [
    ("rigid", "models/rigid.rv"),
    ("flexible", "models/flexible.rv"),
    ("two_bending_modes", "examples/two_bending_modes.rv"),
];

fn compile(path: &str) -> model_frontend::CheckedModel {
    let text = std::fs::read_to_string(path).unwrap();
    model_frontend::check(path, &text).unwrap_or_else(|d| panic!("{d}"))
}

fn numeric(sys: &DynSystem) -> String {
    let mut t = String::new();
    for (name, m) in sys.named() {
        t.push_str(&format!("{name} ({}x{}):\n", m.nrows(), m.ncols()));
        for i in 0..m.nrows() {
            let row: Vec<String> = (0..m.ncols())
                .map(|j| format!("{:>13.6e}", m[(i, j)]))
                .collect();
            t.push_str(&format!("  {}\n", row.join(" ")));
        }
    }
    let pos: Vec<String> = sys
        .input_positions
        .iter()
        .map(|p| format!("{p:.6e}"))
        .collect();
    t.push_str(&format!("input positions: {}\n", pos.join(" ")));
    t
}

#[test]
fn symbolic_matrices() {
    for (name, path) in FILES {
        insta::assert_snapshot!(format!("{name}_symbolic"), compile(path).symbolic_text());
    }
}

/// The element library's parts in the symbolic form: internal coordinates (series dampers,
/// equipment mounts), inertances in M (and Mu to the track), per-end positions (couplers, bars).
#[test]
fn symbolic_matrices_of_the_element_library() {
    for name in [
        "series_dampers",
        "inerter",
        "anti_bending_bars",
        "equipment",
        "articulated",
    ] {
        let path = format!("models/{name}.rv");
        insta::assert_snapshot!(format!("{name}_symbolic"), compile(&path).symbolic_text());
    }
    let path = "tests/models/inerter_to_track.rv";
    insta::assert_snapshot!("inerter_to_track_symbolic", compile(path).symbolic_text());
}

#[test]
fn numeric_matrices_at_defaults() {
    let systems: [(&str, DynSystem); 3] = [
        (
            "rigid",
            railvib::Rigid::assemble(&Default::default()).into(),
        ),
        (
            "flexible",
            railvib::Flexible::assemble(&Default::default()).into(),
        ),
        (
            "two_bending_modes",
            TwoModes::assemble(&Default::default()).into(),
        ),
    ];
    for (name, sys) in &systems {
        insta::assert_snapshot!(format!("{name}_numeric"), numeric(sys));
    }
}

#[test]
fn emitted_code() {
    for (name, path) in FILES {
        let model = compile(path);
        let ty = format_ident!("{}", heck(name));
        let opts = EmitOptions {
            vis: quote! { pub },
            type_name: ty,
            source: quote! { include_str!(#path) },
        };
        let file: syn::File = syn::parse2(emit(&model, &opts)).expect("emitted code parses");
        insta::assert_snapshot!(format!("{name}_code"), prettyplease::unparse(&file));
    }
}

fn heck(name: &str) -> String {
    name.split('_')
        .map(|w| w[..1].to_uppercase() + &w[1..])
        .collect()
}

/// The composed files flattened (`railvib expand`): the flexible vehicle as a variant of the
/// rigid one, and the example train of nested assemblies.
#[test]
fn expanded_models() {
    for (name, path) in [
        ("flexible", "models/flexible.rv"),
        ("train", "examples/train.rv"),
    ] {
        let text = std::fs::read_to_string(path).unwrap();
        let flat = model_frontend::expand(path, &text, &mut model_frontend::FsLoader::new(""))
            .unwrap_or_else(|d| panic!("{d}"));
        insta::assert_snapshot!(format!("{name}_expanded"), flat);
    }
}
