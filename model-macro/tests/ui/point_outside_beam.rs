model_macro::vehicle!(pub Quarter = "tests/ui/point_outside_beam.rv");

fn main() {
    // The type exists beside the errors, so this line adds none.
    let _ = Quarter;
}
