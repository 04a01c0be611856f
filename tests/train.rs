//! The example train (`examples/train.rv`: eight flexible vehicles from nested assemblies):
//! uncoupled, each car rides exactly as the single vehicle; coupled, comfort along the train.

use std::path::Path;

use railvib::model_runtime::comfort::{comfort, profile};
use railvib::model_runtime::{
    kmh, Interpreted, Model, OreB176, Prepared, RmsMethod, RmsOptions, Weighting,
};

const CARS: usize = 8;
const OUTPUTS: [&str; 3] = ["centre", "front", "rear"];

fn train() -> Interpreted {
    Interpreted::from_file(Path::new("examples/train.rv")).unwrap_or_else(|e| panic!("{e}"))
}

fn single() -> Interpreted {
    Interpreted::from_file(Path::new("models/flexible.rv")).unwrap_or_else(|e| panic!("{e}"))
}

fn rms_by_name(p: &Prepared, model: &dyn Model, method: RmsMethod) -> Vec<(String, f64)> {
    let opts = RmsOptions {
        method,
        ..Default::default()
    };
    let r = p.rms(&OreB176::default(), kmh(160.0), &opts).unwrap();
    model.info().outputs.iter().cloned().zip(r.rms).collect()
}

#[test]
fn the_train_is_eight_vehicles() {
    let t = train();
    let info = t.info();
    assert_eq!(info.dofs.len(), CARS * 7);
    assert_eq!(info.inputs.len(), CARS * 4);
    assert_eq!(info.outputs.len(), CARS * 3);
    assert!(
        info.dofs.iter().any(|d| d == "car8.rear.th"),
        "{:?}",
        info.dofs
    );
    let lines = std::fs::read_to_string("examples/train.rv")
        .unwrap()
        .lines()
        .count();
    assert!(lines < 100, "{lines} lines");
}

#[test]
fn uncoupled_cars_each_ride_as_the_single_vehicle() {
    let t = train();
    let uncoupled = [("kcz", 0.0), ("ccz", 0.0)];
    let p = Prepared::new(&t, &uncoupled).unwrap();
    let s = single();
    let one = Prepared::new(&s, &[]).unwrap();
    for method in [RmsMethod::Exact, RmsMethod::Quadrature] {
        let train = rms_by_name(&p, &t, method);
        let alone = rms_by_name(&one, &s, method);
        assert_eq!(train.len(), CARS * OUTPUTS.len());
        for car in 1..=CARS {
            for (o, name) in OUTPUTS.iter().enumerate() {
                let key = format!("car{car}.{name}");
                let got = train.iter().find(|(n, _)| *n == key).unwrap().1;
                let want = alone[o].1;
                assert!(
                    (got - want).abs() <= 1e-9 * want,
                    "{method:?} {key}: {got} vs {want}"
                );
            }
        }
    }
}

#[test]
fn coupled_cars_give_comfort_along_the_train() {
    let t = train();
    let p = Prepared::new(&t, &[]).unwrap();
    let track = OreB176::default();
    let v = kmh(160.0);
    let w = Weighting::WbEn12299;
    let at_outputs = comfort(&p, &track, v, w).unwrap();
    let s = single();
    let alone = comfort(&Prepared::new(&s, &[]).unwrap(), &track, v, w).unwrap();
    // The couplers act: no car rides as the single vehicle any more.
    let centre = |car: usize| at_outputs[(car - 1) * OUTPUTS.len()].weighted_rms;
    let change: Vec<f64> = (1..=CARS)
        .map(|car| (centre(car) / alone[0].weighted_rms - 1.0).abs())
        .collect();
    assert!(change.iter().all(|c| *c > 1e-3), "{change:?}");
    // Exact and quadrature agree on the coupled train.
    let exact = rms_by_name(&p, &t, RmsMethod::Exact);
    let quadrature = rms_by_name(&p, &t, RmsMethod::Quadrature);
    for ((name, e), (_, q)) in exact.iter().zip(&quadrature) {
        assert!((e - q).abs() <= 1e-6 * e, "{name}: {e} vs {q}");
    }
    for o in &at_outputs {
        assert!(o.n_mv.is_finite() && o.n_mv > 0.0, "{o:?}");
    }
    // Along a carbody in the middle of the train: the profile passes through the centre's
    // indices, and its worst point is no better than any output of the car.
    let car = 4;
    let body = format!("car{car}.carbody");
    let along = profile(&p, Some(&body), 3, &track, v, w).unwrap();
    assert_eq!(along.body, body);
    let outputs = &at_outputs[(car - 1) * 3..car * 3];
    for o in outputs {
        assert!(
            along.worst.1.weighted_rms >= o.weighted_rms * (1.0 - 1e-9),
            "{body}"
        );
    }
    let mid = &along.indices[1];
    assert!(
        (mid.weighted_rms - outputs[0].weighted_rms).abs() <= 1e-9 * mid.weighted_rms,
        "{body}: centre {} vs {}",
        mid.weighted_rms,
        outputs[0].weighted_rms
    );
}
