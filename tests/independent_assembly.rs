//! Independent check: the generated M, C, K, Ku, Cu, Mu, O of the paper's models, and of the
//! element library's variants of the secondary suspension (dampers in series with end mounts,
//! inerters), equal a per-element assembly written here directly from docs/model.md section 3,
//! and the beam values equal those of section 4.

use nalgebra::{DMatrix, DVector};
use railvib::model_runtime::{DynSystem, Model, ParamSet};
use railvib::{Flexible, FlexibleParams, Rigid, RigidParams};

/// Free-free mode 1, written out as docs/model.md section 4 states it (plain form, no rewriting).
fn x_shape(x: f64, l: f64) -> f64 {
    let bl: f64 = 4.730_040_744_862_704;
    let b = bl / l;
    let g = (bl.sin() - bl.sinh()) / (bl.cos() - bl.cosh());
    (b * x).sin() + (b * x).sinh() - g * ((b * x).cos() + (b * x).cosh())
}

fn x_slope(x: f64, l: f64) -> f64 {
    let bl: f64 = 4.730_040_744_862_704;
    let b = bl / l;
    let g = (bl.sin() - bl.sinh()) / (bl.cos() - bl.cosh());
    b * ((b * x).cos() + (b * x).cosh() - g * (-(b * x).sin() + (b * x).sinh()))
}

/// Simpson's rule, for the modal mass.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

struct Reference {
    m: DMatrix<f64>,
    c: DMatrix<f64>,
    k: DMatrix<f64>,
    ku: DMatrix<f64>,
    cu: DMatrix<f64>,
    out: DMatrix<f64>,
}

/// The secondary vertical element of each bogie: its damper in series with `series` (per
/// bogie), an inerter of `inertance` beside it.
#[derive(Clone, Copy, Default)]
struct Secondary {
    series: Option<f64>,
    inertance: f64,
}

/// Assembles element by element: `k a a^T`, `c a a^T`, `k a b^T`, `c a b^T`.
fn reference(get: &dyn Fn(&str) -> f64, flexible: bool, secondary: Secondary) -> Reference {
    let p = |n: &str| get(n);
    let bodies = if flexible { 7 } else { 6 };
    // Internal coordinates (the dampers' elongations) follow the bodies' coordinates.
    let n = bodies + if secondary.series.is_some() { 2 } else { 0 };
    // Coordinate indices: zc thc [Tc] bogie1.z bogie1.th bogie2.z bogie2.th.
    let (zc, thc) = (0, 1);
    let tc = if flexible { Some(2) } else { None };
    let off = if flexible { 3 } else { 2 };
    let zb = [off, off + 2];
    let thb = [off + 1, off + 3];
    let (lc, ac, ab, hc, hb) = (p("Lc"), p("ac"), p("ab"), p("hc"), p("hb"));
    let czc = p("zeta_c") * (4.0 * p("kzc") * p("mc")).sqrt() / 2.0;
    let czb = p("zeta_b") * (4.0 * p("kzb") * p("mb")).sqrt() / 2.0;
    let mut r = Reference {
        m: DMatrix::zeros(n, n),
        c: DMatrix::zeros(n, n),
        k: DMatrix::zeros(n, n),
        ku: DMatrix::zeros(n, 4),
        cu: DMatrix::zeros(n, 4),
        out: DMatrix::zeros(3, n),
    };
    fn add(r: &mut Reference, a: DVector<f64>, b: DVector<f64>, k: f64, c: f64) {
        r.k += k * &a * a.transpose();
        r.c += c * &a * a.transpose();
        r.ku += k * &a * b.transpose();
        r.cu += c * &a * b.transpose();
    }
    let beam_x = |xi: f64| x_shape(xi + lc / 2.0, lc);
    let beam_dx = |xi: f64| x_slope(xi + lc / 2.0, lc);
    for (i, xi_i) in [ac, -ac].into_iter().enumerate() {
        // Primary: zb_i + s thb_i - zw_j for the two axles of bogie i.
        for (s, j) in [(ab, 2 * i), (-ab, 2 * i + 1)] {
            let mut a = DVector::zeros(n);
            a[zb[i]] = 1.0;
            a[thb[i]] = s;
            let mut b = DVector::zeros(4);
            b[j] = -1.0;
            add(&mut r, a, b, 2.0 * p("kzb"), 2.0 * czb);
        }
        // Secondary vertical: zb_i - w(xi_i).
        let mut a = DVector::zeros(n);
        a[zb[i]] = 1.0;
        a[zc] = -1.0;
        a[thc] = -xi_i;
        if let Some(t) = tc {
            a[t] = -beam_x(xi_i);
        }
        match secondary.series {
            None => add(
                &mut r,
                a.clone(),
                DVector::zeros(4),
                2.0 * p("kzc"),
                2.0 * czc,
            ),
            Some(ks) => {
                // F = c e' = ks (d - e): the spring ks on [a; -1], the damper on e alone.
                add(&mut r, a.clone(), DVector::zeros(4), 2.0 * p("kzc"), 0.0);
                let mut ae = a.clone();
                ae[bodies + i] = -1.0;
                add(&mut r, ae, DVector::zeros(4), ks, 0.0);
                r.c[(bodies + i, bodies + i)] += 2.0 * czc;
            }
        }
        r.m += secondary.inertance * &a * a.transpose();
        // Longitudinal: hc phi(xi_i) + hb thb_i.
        let mut a = DVector::zeros(n);
        a[thc] = hc;
        if let Some(t) = tc {
            a[t] = hc * beam_dx(xi_i);
        }
        a[thb[i]] = hb;
        add(&mut r, a, DVector::zeros(4), 2.0 * p("kxc"), 2.0 * p("cxc"));
        // Rotational: thb_i - phi(xi_i).
        let mut a = DVector::zeros(n);
        a[thb[i]] = 1.0;
        a[thc] = -1.0;
        if let Some(t) = tc {
            a[t] = -beam_dx(xi_i);
        }
        add(
            &mut r,
            a,
            DVector::zeros(4),
            2.0 * p("kthc"),
            2.0 * p("cthc"),
        );
    }
    r.m[(zc, zc)] += p("mc");
    r.m[(thc, thc)] += p("Jc");
    for i in 0..2 {
        r.m[(zb[i], zb[i])] += p("mb");
        r.m[(thb[i], thb[i])] += p("Jb");
    }
    if let Some(t) = tc {
        let mmc = p("mc") / lc * simpson(|x| x_shape(x, lc).powi(2), 0.0, lc, 20_000);
        let kmc = (2.0 * std::f64::consts::PI * p("fvb")).powi(2) * mmc;
        r.m[(t, t)] += mmc;
        r.k[(t, t)] += kmc;
        r.c[(t, t)] += p("cmc");
    }
    for (row, xi) in [0.0, ac, -ac].into_iter().enumerate() {
        r.out[(row, zc)] = 1.0;
        r.out[(row, thc)] = xi;
        if let Some(t) = tc {
            r.out[(row, t)] = beam_x(xi);
        }
    }
    r
}

/// `|a - b| <= tol * max|b|`: relative to the matrix's scale, since entries that cancel
/// exactly in the symbolic form are rounding noise in the per-element sum.
fn assert_close(name: &str, a: &DMatrix<f64>, b: &DMatrix<f64>, tol: f64) {
    assert_eq!(a.shape(), b.shape(), "{name}");
    let scale = b.amax().max(f64::MIN_POSITIVE);
    let err = (a - b).amax();
    assert!(
        err <= tol * scale,
        "{name}: max error {err:e} vs scale {scale:e}\n{a}\n{b}"
    );
}

fn compare(sys: &DynSystem, r: &Reference) {
    // The reference modal mass uses Simpson's rule (error ~1e-14 at 20000 panels).
    assert_close("M", &sys.m, &r.m, 1e-12);
    assert_close("C", &sys.c, &r.c, 1e-12);
    assert_close("K", &sys.k, &r.k, 1e-12);
    assert_close("Ku", &sys.ku, &r.ku, 1e-12);
    assert_close("Cu", &sys.cu, &r.cu, 1e-12);
    assert_close("O", &sys.out, &r.out, 1e-12);
    assert!(sys.mu.iter().all(|&x| x == 0.0), "Mu");
}

#[test]
fn rigid_matches_per_element_assembly() {
    let p = RigidParams::default();
    let sys: DynSystem = Rigid::assemble(&p).into();
    compare(
        &sys,
        &reference(&|n| p.get(n).unwrap(), false, Secondary::default()),
    );
}

#[test]
fn flexible_matches_per_element_assembly() {
    let p = FlexibleParams::default();
    let sys: DynSystem = Flexible::assemble(&p).into();
    compare(
        &sys,
        &reference(&|n| p.get(n).unwrap(), true, Secondary::default()),
    );
}

#[test]
fn matches_after_changing_primary_parameters() {
    let mut p = FlexibleParams::default();
    for (name, value) in [
        ("mc", 40_000.0),
        ("fvb", 6.0),
        ("ac", 9.0),
        ("hc", 1.1),
        ("zeta_c", 0.3),
        ("Lc", 25.0),
    ] {
        p.set(name, value).unwrap();
    }
    let sys: DynSystem = Flexible::assemble(&p).into();
    compare(
        &sys,
        &reference(&|n| p.get(n).unwrap(), true, Secondary::default()),
    );
    // Derived values follow: czc from zeta_c, mmc from mc, kmc from fvb.
    assert!((p.get("czc").unwrap() - 0.3 * (4.0 * 0.6e6 * 40_000.0f64).sqrt() / 2.0).abs() < 1e-9);
    assert!((p.get("mmc").unwrap() / 40_000.0 - 1.035_936).abs() < 5e-7);
}

#[test]
fn beam_values_of_model_md_section_4() {
    let p = FlexibleParams::default();
    let mmc = p.get("mmc").unwrap();
    assert!(
        (mmc / p.mc - 1.035_936).abs() < 5e-7,
        "mmc/mc = {}",
        mmc / p.mc
    );
    assert!((mmc - 35_222.0).abs() < 0.5, "mmc = {mmc}");
    let sys = Flexible::assemble(&p);
    // O's Tc column holds X at the centre and at the supports.
    assert!((sys.out[(0, 2)] - 1.2373).abs() < 5e-5);
    assert!((sys.out[(1, 2)] - -0.7240).abs() < 5e-5);
    assert!((sys.out[(2, 2)] - -0.7240).abs() < 5e-5);
    // |X'(l)|: K[Tc, bogie1.th] = 2 (hb hc kxc - kthc) X'(ac).
    let dx = sys.k[(2, 4)] / (2.0 * (p.hb * p.hc * p.kxc - p.kthc));
    assert!((dx.abs() - 0.3435).abs() < 5e-5, "X'(l) = {dx}");
    // Both bogies see opposite slopes: X'(+ac) = -X'(-ac).
    assert!((sys.k[(2, 4)] + sys.k[(2, 6)]).abs() < 1e-9 * sys.k[(2, 4)].abs());
    let kmc = p.get("kmc").unwrap();
    assert!((kmc / 88.998e6 - 1.0).abs() < 1e-3, "kmc = {kmc}");
    let ei = (2.0 * std::f64::consts::PI * p.fvb).powi(2) * (p.mc / p.Lc)
        / (4.730_040_744_862_704f64 / p.Lc).powi(4);
    assert!((ei / 3.158e9 - 1.0).abs() < 1e-3, "EI = {ei}");
}

/// Every parameter's value by name.
type Lookup = Box<dyn Fn(&str) -> f64>;

/// The element library's variants of the flexible vehicle, from their files.
fn library(name: &str, set: &[(&str, f64)]) -> (DynSystem, Lookup) {
    let file = railvib::model_runtime::Interpreted::from_file(format!("models/{name}.rv").as_ref())
        .unwrap();
    let sys = file.system(set).unwrap();
    let values = file.values(set).unwrap();
    let all: Vec<(String, f64)> = file
        .info()
        .params
        .iter()
        .map(|p| (p.name.clone(), values.get(&p.name).unwrap()))
        .collect();
    (
        sys,
        Box::new(move |n: &str| all.iter().find(|(m, _)| m == n).unwrap().1),
    )
}

#[test]
fn series_dampers_match_per_element_assembly() {
    for ksd in [5e6, 3e7] {
        let (sys, get) = library("series_dampers", &[("ksd", ksd)]);
        let secondary = Secondary {
            series: Some(2.0 * ksd),
            inertance: 0.0,
        };
        compare(&sys, &reference(&*get, true, secondary));
    }
}

#[test]
fn an_inerter_matches_per_element_assembly() {
    for bc in [500.0, 2000.0] {
        let (sys, get) = library("inerter", &[("bc", bc)]);
        let secondary = Secondary {
            series: None,
            inertance: 2.0 * bc,
        };
        compare(&sys, &reference(&*get, true, secondary));
    }
}
