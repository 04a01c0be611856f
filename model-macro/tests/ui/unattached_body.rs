model_macro::vehicle!(pub Quarter = "tests/ui/unattached_body.rv");

fn main() {
    // The type exists beside the errors, so this line adds none.
    let _ = Quarter;
}
