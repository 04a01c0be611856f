//! The generated sparse solver (elimination planned at compile time) against the dense solve
//! with partial pivoting, including where a static pivot fails its check and the generated
//! code falls back to the dense solve.

use num_complex::Complex64;
use railvib::model_runtime::{CompiledSystem, LinearSystem, ParamSet};
use railvib::{Flexible, FlexibleParams, Rigid, RigidParams};

/// The generated solver of `compiled` against the dense solve of its matrices.
fn compare<const N: usize, const NI: usize, const NO: usize>(
    compiled: &CompiledSystem<N, NI, NO>,
    w: f64,
) {
    let mut a = vec![Complex64::new(0.0, 0.0); NI * NO];
    let mut b = vec![Complex64::new(0.0, 0.0); NI * NO];
    assert!(compiled.output_receptance(w, &mut a));
    assert!(compiled.system.output_receptance(w, &mut b));
    let scale = b.iter().map(|x| x.norm()).fold(0.0, f64::max);
    for (x, y) in a.iter().zip(&b) {
        assert!(x.re.is_finite() && x.im.is_finite());
        assert!((x - y).norm() <= 1e-12 * scale, "at {w} rad/s: {x} vs {y}");
    }
}

fn frequencies() -> impl Iterator<Item = f64> {
    (0..400).map(|k| 0.05 * 1.02f64.powi(k))
}

#[test]
fn generated_equals_dense_over_frequency_and_parameters() {
    for (k, fvb) in [6.0, 8.0, 12.0].into_iter().enumerate() {
        let mut p = FlexibleParams::default();
        p.set("fvb", fvb).unwrap();
        p.set("zeta_c", 0.05 + 0.2 * k as f64).unwrap();
        let sys = Flexible::system(&p);
        for w in frequencies() {
            compare(&sys, w);
        }
    }
    let sys = Rigid::system(&RigidParams::default());
    for w in frequencies() {
        compare(&sys, w);
    }
}

#[test]
fn near_singular_static_pivot_falls_back_to_the_dense_solve() {
    // Almost no damping on the bogie pitch: at its undamped frequency the static pivot of
    // bogie1.th is tiny beside its coupling to the carbody, so the planned elimination must
    // not be used.
    let mut p = FlexibleParams::default();
    for (name, value) in [("zeta_b", 1e-9), ("cxc", 0.0), ("cthc", 0.0)] {
        p.set(name, value).unwrap();
    }
    let sys = Flexible::system(&p);
    let w = (sys.system.k[(4, 4)] / sys.system.m[(4, 4)]).sqrt();
    compare(&sys, w);
    compare(&sys, w * (1.0 + 1e-9));
}
