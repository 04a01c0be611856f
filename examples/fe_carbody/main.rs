//! Writes `examples/fe_carbody/carbody.unv` (and the same modes as a table, `carbody.csv`):
//! the modes of the paper's carbody as a free-free
//! uniform Euler-Bernoulli beam of 60 Hermite elements (mass 34 000 kg, length 26.4 m, EI
//! giving a first bending frequency of 8 Hz), nodes at the bogie pivots and the centre; and
//! prints the mesh convergence of its first three bending frequencies against the analytic
//! beam's.
//!
//! `cargo run --release --example fe_carbody`

#[path = "beam_fe.rs"]
mod beam_fe;

use beam_fe::{mesh, modes, table, universal_file, Beam, FileFrame};

/// The paper's carbody: mass (kg), length (m), half the distance between the pivots (m), first
/// bending frequency (Hz).
const MASS: f64 = 34_000.0;
const LENGTH: f64 = 26.4;
const PIVOT: f64 = 9.5;
const FREQUENCY: f64 = 8.0;
/// Roots of `cos bL cosh bL = 1`, the first three.
const ROOTS: [f64; 3] = [
    4.730_040_744_862_704,
    7.853_204_624_095_838,
    10.995_607_838_001_67,
];

fn main() -> std::io::Result<()> {
    // f = (bL)^2 / (2 pi L^2) sqrt(EI / rho): EI for 8 Hz.
    let rho = MASS / LENGTH;
    let ei =
        (2.0 * std::f64::consts::PI * FREQUENCY * LENGTH.powi(2) / ROOTS[0].powi(2)).powi(2) * rho;
    let analytic = ROOTS.map(|r| FREQUENCY * (r / ROOTS[0]).powi(2));
    println!("EI = {ei:.6e} N m^2; analytic bending frequencies {analytic:.6?} Hz");
    println!("elements  f1 (Hz)        error     f2 (Hz)        error     f3 (Hz)        error");
    for elements in [10, 20, 40, 60, 120] {
        let beam = Beam {
            mass: MASS,
            ei,
            nodes: mesh(LENGTH, &[-PIVOT, 0.0, PIVOT], elements),
        };
        let found = modes(&beam, 5);
        let mut line = format!("{elements:8}");
        for (k, f) in analytic.iter().enumerate() {
            let fe = found[2 + k].frequency_hz;
            line += &format!("  {fe:13.9}  {:9.2e}", fe / f - 1.0);
        }
        println!("{line}");
    }
    let beam = Beam {
        mass: MASS,
        ei,
        nodes: mesh(LENGTH, &[-PIVOT, 0.0, PIVOT], 60),
    };
    let found = modes(&beam, 6);
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/fe_carbody");
    for (name, text) in [
        (
            "carbody.unv",
            universal_file(&beam, &found, &FileFrame::VEHICLE, false),
        ),
        ("carbody.csv", table(&beam, &found)),
    ] {
        std::fs::write(dir.join(name), text)?;
        println!("wrote {}", dir.join(name).display());
    }
    Ok(())
}
