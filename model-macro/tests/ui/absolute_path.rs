model_macro::vehicle!(Quarter = "/etc/quarter.rv");

fn main() {}
