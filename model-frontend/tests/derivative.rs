//! The symbolic derivatives of the matrices against central differences of the matrices, for
//! every primary parameter of the library's vehicles (beam modes, series elements, inerters,
//! derived parameters through several levels).

use model_frontend::derivative::primaries;
use model_frontend::{FsLoader, SymbolicSystem, Values};

const FILES: [&str; 7] = [
    "rigid.rv",
    "flexible.rv",
    "anti_bending_bars.rv",
    "articulated.rv",
    "equipment.rv",
    "inerter.rv",
    "series_dampers.rv",
];

/// Every entry of the seven matrices and the input positions at `values`.
fn entries(s: &SymbolicSystem, values: &Values) -> Vec<f64> {
    let mut out: Vec<f64> = s.named().iter().flat_map(|(_, m)| m.eval(values)).collect();
    out.extend(s.input_positions.iter().map(|p| p.eval(values)));
    out
}

#[test]
fn derivatives_match_central_differences() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../models");
    for file in FILES {
        let text = std::fs::read_to_string(format!("{root}/{file}")).unwrap();
        let mut loader = FsLoader::new(root);
        let model =
            model_frontend::check_with(file, &text, &mut loader).unwrap_or_else(|e| panic!("{e}"));
        let v = &model.vehicle;
        let defaults = model.defaults();
        let scale: Vec<f64> = entries(&model.symbolic, &defaults)
            .iter()
            .map(|x| x.abs())
            .collect();
        for p in primaries(v) {
            let d = model.symbolic.derivative(v, &p).unwrap();
            let exact = entries(&d, &defaults);
            let x = defaults.get(&p).unwrap();
            let h = 1e-6 * x.abs().max(1e-3);
            let at = |x: f64| {
                let mut values = model.defaults();
                values.set(&p, x).unwrap();
                entries(&model.symbolic, &values)
            };
            let (plus, minus) = (at(x + h), at(x - h));
            for (e, ((a, (b, c)), s)) in exact
                .iter()
                .zip(plus.iter().zip(&minus))
                .zip(&scale)
                .enumerate()
            {
                let fd = (b - c) / (2.0 * h);
                // Central differences are good to about h^2 and eps |entry| / h.
                let tol = 1e-6 * (a.abs() + s / x.abs().max(1e-3)) + 1e-9 * s / h;
                assert!(
                    (a - fd).abs() <= tol,
                    "{file}, d/d{p}, entry {e}: {a} exact vs {fd} by differences"
                );
            }
        }
    }
}

#[test]
fn derived_and_unknown_parameters_are_refused() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../models");
    let text = std::fs::read_to_string(format!("{root}/flexible.rv")).unwrap();
    let model = model_frontend::check_with("flexible.rv", &text, &mut FsLoader::new(root)).unwrap();
    let v = &model.vehicle;
    let derived = v.params.iter().find(|p| p.is_derived()).unwrap();
    assert!(model.symbolic.derivative(v, &derived.name).is_err());
    assert!(model.symbolic.derivative(v, "no_such").is_err());
}
