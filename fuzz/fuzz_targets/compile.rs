//! Fuzz target: any bytes through the DSL compiler (lexer, parser, composition, checks,
//! assembly) and, for files that compile, the parameter checks, the matrices at the defaults,
//! the geometry (the points of every body, the element stiffnesses and inertances) and the
//! flattened file (`railvib expand`), which must check to the same matrices; the sparse
//! solve's plan and every primary parameter's derivatives of the matrices. The input may
//! extend `rigid.rv` (the paper's vehicle, with its bogie assembly) or itself. Nothing may
//! panic, hang or grow without bound.
#![no_main]

use libfuzzer_sys::fuzz_target;
use model_frontend::elimination::{Pattern, Plan};
use model_frontend::MemoryLoader;

const RIGID: &str = include_str!("../../models/rigid.rv");

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let files = || MemoryLoader::new([("rigid.rv", RIGID), ("fuzz.rv", text)]);
    match model_frontend::check_with("fuzz.rv", text, &mut files()) {
        Ok(model) => {
            let values = model.defaults();
            let _ = values.check();
            let _ = model.numeric_text(&values);
            let symbolic = model.symbolic_text();
            let layout = model.vehicle.layout(&values);
            for b in 0..layout.bodies.len() {
                if let Some(e) = layout.extent(b) {
                    let _ = layout.point_row(b, e.front);
                }
            }
            let _ = layout.zero_stiffness();
            let _ = layout.inerters_to_track();
            // The sparse plan made at load time, and every primary parameter's derivatives:
            // symbolic, as text, as a tape, evaluated.
            let _ = Plan::new(&Pattern::symbolic(&model.symbolic)).program();
            for p in model_frontend::derivative::primaries(&model.vehicle) {
                let d = model
                    .symbolic
                    .derivative(&model.vehicle, &p)
                    .expect("a primary parameter differentiates");
                let _ = model_frontend::derivative::derivative_text(&model.vehicle, &p, &d);
                let _ = model_frontend::tape::Tape::of(&model.vehicle, &d);
                for (_, m) in d.named() {
                    let _ = m.eval(&values);
                }
            }
            let flat = model_frontend::expand("fuzz.rv", text, &mut files())
                .expect("a model that checks expands");
            let again = model_frontend::check("flat.rv", &flat).expect("its expansion checks");
            assert_eq!(again.symbolic_text(), symbolic);
        }
        Err(d) => {
            let _ = d.to_string();
        }
    }
});
