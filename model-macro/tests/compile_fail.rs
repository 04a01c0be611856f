//! The macro's diagnostics as the user sees them (trybuild), and a crate using a compiled model.

#[test]
fn dsl_mistakes_become_compile_errors() {
    // trybuild builds the cases under target/, so tell the macro where the files are.
    std::env::set_var("RAILVIB_MANIFEST_DIR", env!("CARGO_MANIFEST_DIR"));
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
    t.pass("tests/pass/*.rs");
}
