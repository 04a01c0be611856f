use model_runtime::{Model, ParamSet};

model_macro::vehicle!(pub Half = "tests/pass/half.rv");

fn main() {
    let mut p = HalfParams::default();
    p.set("ks", 3e4).unwrap();
    let sys = Half::assemble(&p);
    assert_eq!(sys.k[(0, 0)], 3e4);
    assert_eq!(sys.m[(0, 0)], 500.0);
    assert_eq!(Half.info().dofs, &["front.zs", "front.zu", "rear.zs", "rear.zu"]);
    assert_eq!(Half.info().outputs, &["front.seat", "rear.seat"]);
}
