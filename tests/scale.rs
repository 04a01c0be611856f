//! The benchmark trains (`benches/trains/`: uncoupled copies of the flexible vehicle, masses
//! perturbed): each car of the 20-vehicle file rides as the same car alone under each method
//! (exact, quadrature, quadrature of the pole-residue form), and the exact RMS agrees with the
//! quadrature on the trains.

use std::path::Path;

use railvib::model_runtime::{kmh, Interpreted, Model, OreB176, Prepared, RmsMethod, RmsOptions};

const DIR: &str = "benches/trains";

/// The RMS at every output, by name.
fn rms(model: &Interpreted, method: RmsMethod) -> Vec<(String, f64)> {
    let p = Prepared::new(model, &[]).unwrap_or_else(|e| panic!("{e}"));
    // The quadratures to 1e-11, so that two of them agree to 1e-9 where the exact values do.
    let opts = RmsOptions {
        method,
        rel_tol: if method == RmsMethod::Exact {
            1e-6
        } else {
            1e-11
        },
        ..Default::default()
    };
    let r = p.rms(&OreB176::default(), kmh(160.0), &opts).unwrap();
    model.info().outputs.iter().cloned().zip(r.rms).collect()
}

/// The 20-vehicle file with only car `k` kept: the same car, alone.
fn one_car(text: &str, k: usize) -> String {
    let keep = format!("use car car{k}(");
    text.lines()
        .filter(|l| !l.starts_with("use car ") || l.starts_with(&keep))
        .map(|l| format!("{l}\n"))
        .collect()
}

#[test]
fn each_car_of_twenty_rides_as_the_same_car_alone() {
    let path = format!("{DIR}/vehicles_20.rv");
    let text = std::fs::read_to_string(&path).unwrap();
    let train = Interpreted::from_file(Path::new(&path)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(train.info().dofs.len(), 140);
    for method in [RmsMethod::Exact, RmsMethod::Quadrature, RmsMethod::Modal] {
        let all = rms(&train, method);
        for k in 1..=20 {
            // Named as a file beside the train, so that its `extends` finds the same base.
            let name = format!("{DIR}/car{k}.rv");
            let alone = Interpreted::from_source(&name, &one_car(&text, k))
                .unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(alone.info().dofs.len(), 7);
            for (output, want) in rms(&alone, method) {
                let got = all.iter().find(|(n, _)| *n == output).unwrap().1;
                assert!(
                    (got - want).abs() <= 1e-9 * want,
                    "{method:?}, {output}: {got} in the train, {want} alone"
                );
            }
        }
    }
}

#[test]
fn exact_agrees_with_the_quadrature_on_a_train() {
    for (file, outputs) in [("vehicles_4.rv", 12), ("vehicles_20.rv", 60)] {
        let train = Interpreted::from_file(Path::new(&format!("{DIR}/{file}"))).unwrap();
        let exact = rms(&train, RmsMethod::Exact);
        let quadrature = rms(&train, RmsMethod::Quadrature);
        assert_eq!(exact.len(), outputs);
        for ((name, e), (_, q)) in exact.iter().zip(&quadrature) {
            assert!((e - q).abs() <= 1e-9 * e, "{file}, {name}: {e} vs {q}");
        }
    }
}
