model_macro::vehicle!(Quarter = "tests/ui/no_such_file.rv");

fn main() {}
