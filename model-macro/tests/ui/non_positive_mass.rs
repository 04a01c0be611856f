model_macro::vehicle!(pub Quarter = "tests/ui/non_positive_mass.rv");

fn main() {
    // The type exists beside the errors, so this line adds none.
    let _ = Quarter;
}
