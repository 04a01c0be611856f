//! A crate of one's own that compiles a railvib vehicle, as README.md's "Compiling a vehicle
//! into your own crate" shows: two dependencies (`model-macro`, `model-runtime`), one
//! `vehicle!` line and the file it reads, `vehicles/first.rv` (a copy of `examples/first.rv`).

use model_runtime::{Model, ParamSet};

// Path relative to the crate's Cargo.toml; cargo rebuilds when the file changes.
model_macro::vehicle!(pub First = "vehicles/first.rv");

/// What [`ride`] computes for `First` with `zeta = 0.25`.
pub struct Ride {
    /// The parameters: the file's values, `zeta` set, derived values following.
    pub params: FirstParams,
    /// The matrices, sized at compile time.
    pub system: model_runtime::FixedSystem<2, 2, 2>,
    /// The outputs' names, in the order of `rms.rms`.
    pub outputs: Vec<String>,
    /// RMS acceleration of each output at 120 km/h on ORE B176 (high disturbance).
    pub rms: model_runtime::RmsResult,
}

/// The README's lines, in a function that returns their errors.
pub fn ride() -> Result<Ride, Box<dyn std::error::Error>> {
    let mut p = FirstParams::default(); // the file's values
    p.set("zeta", 0.25)?; // derived values follow
    let sys = First::assemble(&p); // FixedSystem<2, 2, 2>: SMatrix M, C, K, Ku, Cu, O
    let rms = model_runtime::Prepared::new(&First, &[("zeta", 0.25)])?.rms(
        &model_runtime::OreB176::default(),
        model_runtime::kmh(120.0),
        &Default::default(),
    )?;
    Ok(Ride {
        params: p,
        system: sys,
        outputs: First.info().outputs.clone(),
        rms,
    })
}
