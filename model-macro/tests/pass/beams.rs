use model_runtime::{Model, ParamSet};

// Bending modes inside an assembly: dotted coordinates and modal parameters in generated code.
model_macro::vehicle!(pub Beams = "tests/pass/beams.rv");

fn main() {
    let p = BeamsParams::default();
    let sys = Beams::assemble(&p);
    let dofs = Beams.info().dofs.clone();
    assert_eq!(dofs[2..4], ["one.T", "one.U"]);
    assert_eq!(dofs.len(), 8);
    assert!(p.get("one.mm").unwrap() > 0.0 && p.get("two.m_U").unwrap() > 0.0);
    assert!(sys.k[(2, 2)] > 0.0);
}
