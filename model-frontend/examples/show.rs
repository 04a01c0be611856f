//! Prints the symbolic and numeric matrices of a vehicle file, or its diagnostics.
fn main() {
    let path = std::env::args().nth(1).expect("usage: show FILE");
    let text = std::fs::read_to_string(&path).expect("readable file");
    match model_frontend::check(&path, &text) {
        Ok(m) => {
            println!("{}", m.symbolic_text());
            println!("{}", m.numeric_text(&m.defaults()));
        }
        Err(d) => println!("{d}"),
    }
}
