//! A vehicle that is not in the paper, compiled from `examples/two_bending_modes.rv`: the
//! carbody has two bending modes given by its bending stiffness EI. Prints its coordinates,
//! derived parameters and the natural frequencies of its free carbody modes.
//!
//! `cargo run --example custom_vehicle`

use railvib::model_runtime::{Model, ParamSet};

model_macro::vehicle!(TwoModes = "examples/two_bending_modes.rv");

fn main() {
    let info = TwoModes.info();
    println!("{}: {}", info.name, info.doc);
    println!("coordinates: {}", info.dofs.join(", "));
    let p = TwoModesParams::default();
    for name in ["m1", "k1", "m2", "k2"] {
        let spec = info
            .params
            .iter()
            .find(|s| s.name == name)
            .expect("declared");
        println!(
            "{name} = {:.6e} {} ({})",
            p.get(name).expect("declared"),
            spec.unit,
            spec.doc
        );
    }
    for (m, k) in [("m1", "k1"), ("m2", "k2")] {
        let f = (p.get(k).unwrap() / p.get(m).unwrap()).sqrt() / (2.0 * std::f64::consts::PI);
        println!("free bending frequency from {k}/{m}: {f:.3} Hz");
    }
    let sys = TwoModes::assemble(&p);
    println!("K =\n{:.4e}", sys.k);
}
