//! The third vehicle (examples/two_bending_modes.rv): bending modes given by EI, and the
//! symmetry of its antisymmetric second mode.

use railvib::model_runtime::ParamSet;

model_macro::vehicle!(TwoModes = "examples/two_bending_modes.rv");

fn freq(p: &TwoModesParams, m: &str, k: &str) -> f64 {
    (p.get(k).unwrap() / p.get(m).unwrap()).sqrt() / (2.0 * std::f64::consts::PI)
}

#[test]
fn frequencies_from_ei_follow_beam_theory() {
    let p = TwoModesParams::default();
    // docs/model.md section 4: EI = 3.158e9 N m^2 is the carbody bending at 8 Hz.
    assert!(
        (freq(&p, "m1", "k1") - 8.0).abs() < 2e-3,
        "{}",
        freq(&p, "m1", "k1")
    );
    // f_n ~ (bL_n)^2: the second free-free root is 7.853205.
    let ratio = (7.853_204_624_095_838f64 / 4.730_040_744_862_704).powi(2);
    assert!((freq(&p, "m2", "k2") / freq(&p, "m1", "k1") - ratio).abs() < 1e-9);
    // Doubling EI raises every bending frequency by sqrt(2).
    let mut q = p.clone();
    q.set("EI", 2.0 * p.EI).unwrap();
    assert!((freq(&q, "m1", "k1") / freq(&p, "m1", "k1") - 2f64.sqrt()).abs() < 1e-12);
}

#[test]
fn antisymmetric_mode_couples_to_pitch_not_bounce() {
    let sys = TwoModes::assemble(&TwoModesParams::default());
    let (zc, thc, t1, t2) = (0, 1, 2, 3);
    assert_eq!(sys.k[(zc, t2)], 0.0);
    assert_eq!(sys.k[(thc, t1)], 0.0);
    assert!(sys.k[(thc, t2)].abs() > 1e3);
    assert!(sys.k[(zc, t1)].abs() > 1e3);
    // X2 is odd: the carbody centre does not move in mode 2; the rear end moves opposite to X1.
    assert_eq!(sys.out[(0, t2)], 0.0);
    assert!(sys.out[(4, t2)].abs() > 1.0);
}

#[test]
fn modal_damping_ratio_gives_modal_damping() {
    let p = TwoModesParams::default();
    let sys = TwoModes::assemble(&p);
    let (m1, k1) = (p.get("m1").unwrap(), p.get("k1").unwrap());
    let czc = p.get("czc").unwrap();
    // X1 and X1' at the front support, read from O and from K[T1, thb1] = 2 (hb hc kxc - kthc) X1'.
    let x = sys.out[(1, 2)];
    let dx = sys.k[(2, 5)] / (2.0 * (p.hb * p.hc * p.kxc - p.kthc));
    let expected = 2.0 * p.zeta_1 * (k1 * m1).sqrt()
        + 4.0 * czc * x * x
        + 4.0 * (p.cthc + p.cxc * p.hc * p.hc) * dx * dx;
    assert!(
        (sys.c[(2, 2)] / expected - 1.0).abs() < 1e-12,
        "{} vs {expected}",
        sys.c[(2, 2)]
    );
}

#[test]
fn generated_solver_equals_dense_solve() {
    use num_complex::Complex64;
    use railvib::model_runtime::LinearSystem;
    let sys = TwoModes::assemble(&TwoModesParams::default());
    let (_, ni, no) = sys.dims();
    for k in 0..300 {
        let w = 0.05 * 1.025f64.powi(k);
        let mut a = vec![Complex64::new(0.0, 0.0); ni * no];
        let mut b = a.clone();
        assert!(TwoModes::output_receptance(&sys, w, &mut a));
        assert!(sys.output_receptance(w, &mut b));
        let scale = b.iter().map(|x| x.norm()).fold(0.0, f64::max);
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).norm() <= 1e-12 * scale, "at {w} rad/s: {x} vs {y}");
        }
    }
}
