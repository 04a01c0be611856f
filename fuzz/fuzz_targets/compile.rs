//! Fuzz target: any bytes through the DSL compiler (lexer, parser, checks, assembly) and, for
//! files that compile, evaluation of the matrices at the defaults. Nothing may panic or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match model_compiler::compile("fuzz.rv", text) {
        Ok(model) => {
            let values = model.defaults();
            let _ = model.numeric_text(&values);
            let _ = model.symbolic_text();
        }
        Err(d) => {
            let _ = d.to_string();
        }
    }
});
