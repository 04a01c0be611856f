//! Modal bodies in the language: the rows their points get from a file's nodes (hand values),
//! the parameters they add, and every mistake a located error.

use model_frontend::{check_with, Code, MemoryLoader, ValueError};

/// Three nodes on the x axis 2 m apart; mode 1 is rigid (0 Hz), mode 5 bends (uz 1, -1, 1,
/// rotations about y -0.5, 0, 0.5), mode 6 sways (uy 0, 1, 0).
const TABLE: &str = "\
mode, frequency_hz, modal_mass, node, x, y, z, ux, uy, uz, rx, ry, rz
1, 0.0, 0, 11, -2, 0, 0, 0, 0, 1, 0, 0, 0
1, 0.0, 0, 12, 0, 0, 0, 0, 0, 1, 0, 0, 0
1, 0.0, 0, 13, 2, 0, 0, 0, 0, 1, 0, 0, 0
5, 9.0, 250, 11, -2, 0, 0, 0, 0, 1, 0, -0.5, 0
5, 9.0, 250, 12, 0, 0, 0, 0, 0, -1, 0, 0, 0
5, 9.0, 250, 13, 2, 0, 0, 0, 0, 1, 0, 0.5, 0
6, 14.0, 0, 11, -2, 0, 0, 0, 0, 0, 0, 0, 0
6, 14.0, 0, 12, 0, 0, 0, 0, 1, 0, 0, 0, 0
6, 14.0, 0, 13, 2, 0, 0, 0, 0, 0, 0, 0, 0
";

fn model(body: &str, rest: &str) -> String {
    format!(
        "vehicle v \"modal\"\nparam m = 1000 [kg] \"mass\"\nparam k = 4e4 [N/m] \"stiffness\"\n\
         param a = 2 [m] \"half wheelbase\"\n\
         body car: modal {{ file = \"car.csv\" mass = m inertia = 500 length = 4 bounce z pitch th {body} }}\n\
         input w1 at a\ninput w2 at -a\n\
         vertical front {{ between car and w1 at = a stiffness = k }}\n\
         vertical rear {{ between car and w2 at = -a stiffness = k }}\n{rest}"
    )
}

fn checked(text: &str) -> Result<model_frontend::CheckedModel, model_frontend::Diagnostics> {
    let mut loader = MemoryLoader::new([("car.csv", TABLE)]);
    check_with("v.rv", text, &mut loader)
}

/// The codes and messages of a model's errors.
fn errors(text: &str) -> Vec<(Code, String)> {
    match checked(text) {
        Ok(_) => Vec::new(),
        Err(d) => d
            .errors
            .iter()
            .map(|e| (e.code, e.message.clone()))
            .collect(),
    }
}

fn row(m: &model_frontend::CheckedModel, output: &str) -> Vec<f64> {
    let v = &m.vehicle;
    let values = m.defaults();
    let o = v.outputs.iter().find(|o| o.name == output).unwrap();
    o.row.iter().map(|p| p.eval(&values)).collect()
}

#[test]
fn points_take_the_nodes_shapes_and_rotations() {
    let text = model(
        "modes = 5 as T, 6 zeta = 0.02, 0.05 pick = fit 2",
        "output mid on car at 1\n\
         output low longitudinal on car at 2 height -1\n\
         output side lateral on car at 0 node 12\n",
    );
    let m = checked(&text).unwrap_or_else(|d| panic!("{d}"));
    let v = &m.vehicle;
    let dofs: Vec<&str> = v.dofs.iter().map(|d| d.name.as_str()).collect();
    assert_eq!(dofs, ["z", "th", "T", "car_6"]);
    // Halfway between nodes 12 and 13: the mean of their shapes, plus the mean rotation
    // (0.25 about y) carried over no offset.
    assert_eq!(row(&m, "mid"), [1.0, 1.0, 0.0, 0.0]);
    // At node 13, 1 m below it: u_x = r_y dz = 0.5 * -1 (the pitch's -h th is +1).
    let low = row(&m, "low");
    assert!(
        (low[1] - 1.0).abs() < 1e-12 && (low[2] + 0.5).abs() < 1e-12,
        "{low:?}"
    );
    // `node 12`, lateral: mode 6's sway.
    assert_eq!(row(&m, "side"), [0.0, 0.0, 0.0, 1.0]);
    // Modal masses from the file (mode 6 mass-normalised), frequencies as parameters.
    let values = m.defaults();
    assert_eq!(values.get("m_T"), Some(250.0));
    assert_eq!(values.get("m_car_6"), Some(1.0));
    let k = values.get("k_T").unwrap();
    assert!((k - (2.0 * std::f64::consts::PI * 9.0).powi(2) * 250.0).abs() < 1e-6);
    // The points' parameter `a` is pinned; the frequency is not.
    let mut values = m.defaults();
    assert!(values.set("f_T", 10.0).is_ok());
    assert!(values.set("a", 2.0).is_ok(), "its own default is accepted");
    match values.set("a", 2.5) {
        Err(ValueError::Pinned { name, point }) => {
            assert_eq!(name, "a");
            assert!(point.contains("`front`"), "{point}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn modes_below_a_frequency_skip_the_rigid_ones() {
    let text = model(
        "modes = frequency < 10 Hz zeta = 0.02 pick = fit 2",
        "output c on car at 0\n",
    );
    let m = checked(&text).unwrap_or_else(|d| panic!("{d}"));
    let dofs: Vec<&str> = m.vehicle.dofs.iter().map(|d| d.name.as_str()).collect();
    assert_eq!(dofs, ["z", "th", "car_5"]);
}

#[test]
fn every_mistake_is_a_located_error() {
    let out = "output c on car at 0\n";
    let cases: &[(&str, &str, Code, &str)] = &[
        (
            "modes = 7 zeta = 0.02",
            out,
            Code::ModalFile,
            "has no mode 7",
        ),
        (
            "modes = 1 zeta = 0.02",
            out,
            Code::ModalFile,
            "rigid-body mode",
        ),
        (
            "modes = 5, 5 zeta = 0.02",
            out,
            Code::ModalFile,
            "chosen twice",
        ),
        (
            "modes = frequency < 5 Hz zeta = 0.02",
            out,
            Code::ModalFile,
            "no elastic mode below 5 Hz",
        ),
        ("modes = 5", out, Code::MissingProperty, "no `zeta`"),
        ("zeta = 0.02", out, Code::MissingProperty, "no `modes`"),
        (
            "modes = 5, 6 zeta = 0.1, 0.2, 0.3",
            out,
            Code::ConflictingProperties,
            "3 damping ratios for 2 modes",
        ),
        (
            "modes = 5 zeta = 0.02 frame { axes = \"x x z\" }",
            out,
            Code::ModalFile,
            "an axis twice",
        ),
        (
            "modes = 5 zeta = 0.02",
            "output c on car at 1\n",
            Code::ModalPoint,
            "beyond the tolerance",
        ),
        (
            "modes = 5 zeta = 0.02",
            "output c on car at 0 node 99\n",
            Code::ModalPoint,
            "node 99 is not in the file",
        ),
    ];
    for (body, rest, code, words) in cases {
        let found = errors(&model(body, rest));
        assert!(
            found.iter().any(|(c, m)| c == code && m.contains(words)),
            "{body} / {rest}: {found:?}"
        );
    }
    // A missing file, and a malformed one, name the file and the line.
    let text = model("modes = 5 zeta = 0.02", out).replace("car.csv", "none.csv");
    let found = errors(&text);
    assert!(
        found
            .iter()
            .any(|(c, m)| *c == Code::ModalFile && m.contains("`none.csv`")),
        "{found:?}"
    );
    let mut loader = MemoryLoader::new([("car.csv", "mode, frequency_hz, modal_mass, node, x, y, z, ux, uy, uz\n5, 9, 0, 1, 0, 0, 0, 0, 0, oops\n")]);
    let d = check_with("v.rv", &model("modes = 5 zeta = 0.02", out), &mut loader)
        .err()
        .unwrap();
    let e = &d.errors[0];
    assert_eq!(e.code, Code::ModalFile);
    assert!(
        e.message.contains("line 2") && e.message.contains("oops"),
        "{}",
        e.message
    );
    // Modal keys on a rigid body, a node on a rigid body.
    let rigid = "vehicle v \"r\"\nbody car: rigid { mass = 10 length = 4 bounce z file = \"car.csv\" }\n\
                 input w at 0\nvertical s { between car node 3 and w at = 0 stiffness = 1 }\noutput c on car at 0\n";
    let found = errors(rigid);
    assert!(
        found
            .iter()
            .any(|(c, m)| *c == Code::ConflictingProperties && m.contains("modal body's key")),
        "{found:?}"
    );
    assert!(
        found
            .iter()
            .any(|(c, m)| *c == Code::ConflictingProperties && m.contains("not modal")),
        "{found:?}"
    );
}

/// A shell's nodes (a box section along x) whose one mode is a small rigid rotation `r`
/// about the origin plus a stretch along x, `u = r x p + (0.01 x, 0, 0)`, as a table
/// without rotations: a linear field, so the fit's gradient is exact.
fn shell_table(r: [f64; 3]) -> String {
    let mut t = "mode, frequency_hz, modal_mass, node, x, y, z, ux, uy, uz\n".to_string();
    let mut label = 0;
    for i in 0..21 {
        let x = -5.0 + 0.5 * i as f64;
        for (y, z) in [
            (-1.0, 0.0),
            (1.0, 0.0),
            (-1.0, 2.0),
            (1.0, 2.0),
            (0.0, 0.0),
            (0.0, 2.0),
        ] {
            label += 1;
            let p = [x, y, z];
            let u = [
                r[1] * p[2] - r[2] * p[1] + 0.01 * x,
                r[2] * p[0] - r[0] * p[2],
                r[0] * p[1] - r[1] * p[0],
            ];
            t += &format!(
                "4, 12.0, 100, {label}, {x}, {y}, {z}, {}, {}, {}\n",
                u[0], u[1], u[2]
            );
        }
    }
    t
}

#[test]
fn a_shell_without_rotations_takes_them_from_the_shape() {
    let r = [0.003, -0.02, 0.01];
    let table = shell_table(r);
    let text = "vehicle v \"shell\"\n\
        body car: modal { file = \"shell.csv\" modes = 4 as S zeta = 0.02 pick = fit 8 mass = 1000 \
        inertia = 500 roll_inertia = 100 yaw_inertia = 500 length = 10 bounce z pitch th lateral y roll phi yaw psi }\n\
        input w at 0\n\
        vertical s { between car and w at = 0 stiffness = 1e5 }\n\
        lateral l { between car height 1 and w at = 0 stiffness = 1e5 }\n\
        rotational p { between car and w at = 1.25 about = pitch stiffness = 1e5 }\n\
        rotational q { between car and w at = 1.25 about = yaw stiffness = 1e5 }\n\
        rotational x { between car and w at = 1.25 about = roll stiffness = 1e5 }\n\
        output low longitudinal on car at 1.25 height 0.5 side 0.3\n\
        output up on car at 2.25 side -0.5 height 1.5\n";
    let mut loader = MemoryLoader::new([("shell.csv", table.as_str())]);
    let m = check_with("v.rv", text, &mut loader).unwrap_or_else(|d| panic!("{d}"));
    let v = &m.vehicle;
    let values = m.defaults();
    let s = v.dofs.iter().position(|d| d.name == "S").unwrap();
    // Rotational elements read the rotation about each axis: pitch is -r_y.
    let about = |name: &str| v.elements.iter().find(|e| e.name == name).unwrap().a[s].eval(&values);
    for (name, want) in [("p", -r[1]), ("q", r[2]), ("x", r[0])] {
        assert!(
            (about(name) - want).abs() < 1e-12,
            "{name}: {} vs {want}",
            about(name)
        );
    }
    // Points off the nodes move as the field does there.
    let row = |o: &str| v.outputs.iter().find(|x| x.name == o).unwrap().row[s].eval(&values);
    let field = |p: [f64; 3]| {
        [
            r[1] * p[2] - r[2] * p[1] + 0.01 * p[0],
            r[2] * p[0] - r[0] * p[2],
            r[0] * p[1] - r[1] * p[0],
        ]
    };
    assert!(
        (row("low") - field([1.25, 0.3, 0.5])[0]).abs() < 1e-12,
        "{}",
        row("low")
    );
    assert!(
        (row("up") - field([2.25, -0.5, 1.5])[2]).abs() < 1e-12,
        "{}",
        row("up")
    );
}
