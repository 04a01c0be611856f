//! Fuzz target: any bytes through the DSL compiler (lexer, parser, checks, assembly) and, for
//! files that compile, the parameter checks, the matrices at the defaults and the geometry
//! (the points of every body, the element stiffnesses and inertances). Nothing may panic,
//! hang or grow without bound.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match model_frontend::check("fuzz.rv", text) {
        Ok(model) => {
            let values = model.defaults();
            let _ = values.check();
            let _ = model.numeric_text(&values);
            let _ = model.symbolic_text();
            let layout = model.vehicle.layout(&values);
            for b in 0..layout.bodies.len() {
                if let Some(e) = layout.extent(b) {
                    let _ = layout.point_row(b, e.front);
                }
            }
            let _ = layout.zero_stiffness();
            let _ = layout.inerters_to_track();
        }
        Err(d) => {
            let _ = d.to_string();
        }
    }
});
