//! Fuzz target: any bytes through the DSL compiler (lexer, parser, checks, assembly) and, for
//! files that compile, the parameter checks, the matrices at the defaults and the points of
//! every body. Nothing may panic, hang or grow without bound.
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
            let v = &model.vehicle;
            for b in 0..v.bodies.len() {
                if let Some(e) = v.extent(b, &values) {
                    let _ = v.point_row(b, e.front, &values);
                }
            }
        }
        Err(d) => {
            let _ = d.to_string();
        }
    }
});
