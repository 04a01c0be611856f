use model_runtime::{Model, ParamSet};

model_macro::vehicle!(pub Quarter = "tests/pass/quarter.rv");

fn main() {
    let mut p = QuarterParams::default();
    p.set("ks", 3e4).unwrap();
    let sys = Quarter::assemble(&p);
    assert_eq!(sys.k[(0, 0)], 3e4);
    assert_eq!(Quarter.info().dofs, &["zs", "zu"]);
}
