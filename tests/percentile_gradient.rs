//! Exact gradients of the 5-s RMS percentiles and of N_MV against central differences of the
//! exact percentiles themselves (each evaluation converged to 1e-6 by its own Nystrom nodes),
//! on the vertical paper vehicle and on the three-plane one.

use model_runtime::comfort::{comfort_exact, Percentile};
use model_runtime::mean_comfort::{floor_points, mean_comfort};
use model_runtime::percentile_gradient::{mean_comfort_gradient, p95_gradient};
use model_runtime::track::{FraClass, OreB176, OreDisturbance, TrackChannels};
use model_runtime::{kmh, AnalysisError, Interpreted, Prepared, Weighting};

mod common;

fn load(path: &str) -> Interpreted {
    Interpreted::from_file(std::path::Path::new(path)).unwrap()
}

/// Central difference of `f` at relative step `h` of `x`, Richardson-extrapolated on h, h/2.
fn central(f: &dyn Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    let d = |h: f64| (f(x * (1.0 + h)) - f(x * (1.0 - h))) / (2.0 * h * x);
    (4.0 * d(0.5 * h) - d(h)) / 3.0
}

#[test]
fn a_p95_s_gradient_is_that_of_the_exact_percentile() {
    let m = load("models/flexible.rv");
    let track = OreB176::default();
    let v = kmh(160.0);
    let params = ["zeta_c", "kzc"];
    let p = Prepared::new(&m, &[]).unwrap();
    let centre = p.info().output_index("centre").unwrap();
    let g = p95_gradient(&p, &track, v, &[(centre, Weighting::WbEn12299)], &params).unwrap();
    let exact = comfort_exact(&p, &track, v, Weighting::WbEn12299).unwrap()[centre].a_p95;
    // The same percentile as `comfort` gives (its own spectrum, the same nodes).
    assert!((g[0].percentiles.p95 - exact).abs() <= 1e-9 * exact);
    for (k, name) in params.iter().enumerate() {
        let x = p
            .info()
            .params
            .iter()
            .find(|q| q.name == *name)
            .unwrap()
            .default;
        let at = |value: f64| {
            let p = Prepared::new(&m, &[(name, value)]).unwrap();
            comfort_exact(&p, &track, v, Weighting::WbEn12299).unwrap()[centre].a_p95
        };
        // Relative steps of 1e-3 (truncation O(h^4)). The differences see the same Nystrom
        // nodes as the derivative, so they agree far below the percentile's own 1e-6
        // (measured: 2e-12 and 3e-13).
        let d = central(&at, x, 1e-3);
        let rel = (g[0].gradient[k] - d).abs() / d.abs();
        assert!(
            rel < 1e-8,
            "{name}: {} vs {d} ({rel:.1e})",
            g[0].gradient[k]
        );
    }
}

#[test]
fn n_mv_s_gradient_in_three_directions_is_that_of_n_mv() {
    let m = load("models/rigid3d.rv");
    let v = kmh(160.0);
    let track = TrackChannels::ore_b176(OreDisturbance::High);
    let params = ["kyc", "zeta_c"];
    let p = Prepared::at_speed(&m, &[], v).unwrap();
    let points = floor_points(&p).unwrap();
    let g = mean_comfort_gradient(&p, &points, &track, v, Weighting::WbEn12299, &params).unwrap();
    let floor = mean_comfort(&p, &track, v, Weighting::WbEn12299, Percentile::Exact).unwrap();
    for (a, b) in g.iter().zip(&floor) {
        assert_eq!(a.point, b.point);
        assert!((a.n_mv - b.n_mv).abs() <= 1e-9 * b.n_mv, "{}", a.point.name);
    }
    let centre = 0;
    assert_eq!(points[centre].name, "centre");
    for (k, name) in params.iter().enumerate() {
        let x = p
            .info()
            .params
            .iter()
            .find(|q| q.name == *name)
            .unwrap()
            .default;
        let at = |value: f64| {
            let p = Prepared::at_speed(&m, &[(name, value)], v).unwrap();
            let f = mean_comfort(&p, &track, v, Weighting::WbEn12299, Percentile::Exact);
            f.unwrap()[centre].n_mv
        };
        // Measured: 2e-13 (kyc) and 7e-12 (zeta_c).
        let d = central(&at, x, 1e-3);
        let rel = (g[centre].gradient[k] - d).abs() / d.abs();
        assert!(
            rel < 1e-8,
            "{name}: {} vs {d} ({rel:.1e})",
            g[centre].gradient[k]
        );
    }
}

#[test]
fn a_band_limited_track_has_no_exact_percentile_gradient() {
    let m = load("models/flexible.rv");
    let p = Prepared::new(&m, &[]).unwrap();
    let track = FraClass::new(4).unwrap();
    let e = p95_gradient(
        &p,
        &track,
        kmh(160.0),
        &[(0, Weighting::WbEn12299)],
        &["zeta_c"],
    );
    assert!(matches!(
        e,
        Err(AnalysisError::PercentileGradientNeedsRationalTrack)
    ));
}

#[test]
fn optimize_minimises_n_mv_and_reports_what_comfort_gives_there() {
    use model_runtime::optimize::comfort_target::ComfortTarget;
    use model_runtime::optimize::design::{Aggregate, Design, Target};
    let m = load("models/flexible.rv");
    let track = OreB176::default();
    let design = Design {
        model: &m,
        base: Vec::new(),
        params: vec![("zeta_c".to_string(), 0.05, 0.4)],
        target: Target::MeanComfort(ComfortTarget {
            point: Some("centre".to_string()),
            body: None,
            vertical: Weighting::WbEn12299,
        }),
        speeds: vec![kmh(160.0)],
        aggregate: Aggregate::Max,
        track: &track,
        opts: Default::default(),
        margin: None,
    };
    let o = design.optimise(&|_| {}).unwrap();
    assert!(o.converged);
    let x = o.optimum[0].1;
    assert!(x > 0.05 && x < 0.4, "{x}");
    // A minimum: below its neighbours and every point of a grid (N_MV at centre, exactly).
    for u in (0..=14)
        .map(|i| 0.05 + 0.35 * i as f64 / 14.0)
        .chain([x - 1e-3, x + 1e-3])
    {
        let f = design.objective(&[u]).unwrap();
        assert!(
            o.objective <= f * (1.0 + 1e-6),
            "{u}: {f} < {}",
            o.objective
        );
    }
    // The command says the same, and `comfort` there gives its objective.
    let (code, out, err) = common::railvib(&[
        "optimize",
        "--model",
        "models/flexible.rv",
        "--param",
        "zeta_c=0.05:0.4",
        "--objective",
        "n_mv",
        "--output",
        "centre",
        "--speed",
        "160",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["objective_kind"], "n_mv");
    let cli = v["optimum"]["zeta_c"].as_f64().unwrap();
    assert!((cli - x).abs() < 1e-9, "{cli} vs {x}");
    let set = format!("zeta_c={cli}");
    let (code, out, err) = common::railvib(&[
        "comfort",
        "--model",
        "models/flexible.rv",
        "--set",
        &set,
        "--speed",
        "160",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let c: serde_json::Value = serde_json::from_str(&out).unwrap();
    let n = c["floor"]["centre"]["n_mv"].as_f64().unwrap();
    let objective = v["objective"].as_f64().unwrap();
    assert!((n - objective).abs() <= 1e-12 * n, "{n} vs {objective}");
}

#[test]
fn n_mv_objective_requests_are_checked() {
    let bad = |args: &[&str], needle: &str| {
        let (code, _, err) = common::railvib(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    };
    let base = [
        "optimize",
        "--model",
        "models/flexible.rv",
        "--param",
        "zeta_c=0.05:0.4",
        "--speed",
        "160",
        "--objective",
        "n_mv",
    ];
    bad(&base, "--output POINT");
    bad(
        &[&base[..], &["--output", "roof"]].concat(),
        "valid outputs: centre, front, rear",
    );
    bad(
        &[&base[..], &["--output", "max", "--along", "bogie9"]].concat(),
        "unknown body `bogie9`",
    );
    bad(
        &[&base[..], &["--output", "centre", "--along", "carbody"]].concat(),
        "--along BODY goes with",
    );
    bad(
        &[&base[..], &["--output", "centre", "--weighting", "wd"]].concat(),
        "weights z by Wb",
    );
}
