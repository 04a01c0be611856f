model_macro::vehicle!(pub Variant = "tests/ui/error_in_base.rv");

fn main() {
    let _ = Variant;
}
