//! Sweeps: a two-dimensional grid (parameter x speed) equals point-by-point RMS, in order;
//! the critical point and the optimiser agree with direct evaluation.

use railvib::model_runtime::error::SweepProblem;
use railvib::model_runtime::optimize::minimise;
use railvib::model_runtime::sweep::{critical_point, sweep, Axis};
use railvib::model_runtime::{kmh, AnalysisError, OreB176, Prepared, RmsOptions};

#[test]
fn two_dimensional_grid_equals_pointwise_rms() {
    let model = railvib::models::find("flexible").unwrap();
    let fvbs = vec![6.0, 9.0, 12.0];
    let speeds: Vec<f64> = [60.0, 140.0, 220.0].map(kmh).to_vec();
    let axes = [
        Axis::Param("fvb".into(), fvbs.clone()),
        Axis::Speed(speeds.clone()),
    ];
    let track = OreB176::default();
    let opts = RmsOptions::default();
    let points = sweep(model, &[("zeta_c", 0.2)], &axes, None, &track, &opts).unwrap();
    assert_eq!(points.len(), 9);
    for (k, p) in points.iter().enumerate() {
        let (f, v) = (fvbs[k / 3], speeds[k % 3]);
        assert_eq!(p.coords, vec![f, v]);
        let direct = Prepared::new(model, &[("zeta_c", 0.2), ("fvb", f)])
            .unwrap()
            .rms(&track, v, &opts)
            .unwrap();
        assert_eq!(p.result.rms, direct.rms);
        assert_eq!(critical_point(&p.result.rms), critical_point(&direct.rms));
    }
}

#[test]
fn optimum_is_below_its_neighbours() {
    let model = railvib::models::find("rigid").unwrap();
    let track = OreB176::default();
    let opts = RmsOptions::default();
    let o = minimise(
        model,
        &[],
        "zeta_c",
        (0.02, 0.8),
        "front",
        kmh(200.0),
        &track,
        &opts,
    )
    .unwrap();
    let at = |z: f64| {
        Prepared::new(model, &[("zeta_c", z)])
            .unwrap()
            .rms(&track, kmh(200.0), &opts)
            .unwrap()
            .rms[1]
    };
    assert!((at(o.value) - o.rms).abs() < 1e-15);
    for dz in [-0.01, -0.001, 0.001, 0.01] {
        assert!(
            at(o.value + dz) > o.rms,
            "not a minimum at {} + {dz}",
            o.value
        );
    }
}

#[test]
fn sweep_argument_errors() {
    let model = railvib::models::find("rigid").unwrap();
    let track = OreB176::default();
    let opts = RmsOptions::default();
    let e = sweep(
        model,
        &[],
        &[Axis::Param("zeta_c".into(), vec![0.1])],
        None,
        &track,
        &opts,
    )
    .unwrap_err();
    assert_eq!(e, AnalysisError::BadSweep(SweepProblem::NoSpeed));
    let e = sweep(
        model,
        &[],
        &[Axis::Speed(vec![10.0, -1.0])],
        None,
        &track,
        &opts,
    )
    .unwrap_err();
    assert_eq!(e, AnalysisError::BadSpeed(-1.0));
    let e = sweep(
        model,
        &[],
        &[Axis::Speed(vec![]), Axis::Speed(vec![1.0])],
        None,
        &track,
        &opts,
    )
    .unwrap_err();
    assert_eq!(e, AnalysisError::BadSweep(SweepProblem::TwoSpeedAxes));
}
