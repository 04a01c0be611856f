//! Composition: `extends`, `without`, overrides, `assembly` and `use`, on files held in memory;
//! what they build and every diagnostic they raise.

use model_frontend::{check_with, expand, CheckedModel, Diagnostics, MemoryLoader};

/// A base vehicle: one carbody on two bogies of one assembly, four wheelsets.
const BASE: &str = r#"vehicle base "carbody on two bogies"
param mc = 30000 [kg] "carbody mass"
param Jc = 1.5e6 [kg m^2] "carbody pitch inertia"
param mb = 3000 [kg] "bogie mass"
param Jb = 2000 [kg m^2] "bogie pitch inertia"
param a = 9 [m] "half the bogie spacing"
param b = 1.25 [m] "half the wheelbase"
param kp = 1e6 [N/m] "primary stiffness"
param ks = 5e5 [N/m] "secondary stiffness"
let cs = 0.1 * sqrt(ks * mc) [N s/m] "secondary damping"
body carbody: rigid { mass = mc inertia = Jc length = 24 at = 0 bounce zc pitch thc }
assembly bogie(x, car) {
    body frame: rigid { mass = mb inertia = Jb at = x bounce z pitch th }
    input lead at x + b
    input trail at x - b
    vertical primary_lead { between frame and lead at = x + b stiffness = kp damping = 2e3 }
    vertical primary_trail { between frame and trail at = x - b stiffness = kp damping = 2e3 }
    vertical secondary { between frame and car at = x stiffness = ks damping = cs }
}
use bogie front(x = a, car = carbody)
use bogie rear(x = -a, car = carbody)
output centre on carbody at 0 "carbody centre"
output over_front on carbody at a
"#;

fn loader(extra: &[(&str, &str)]) -> MemoryLoader {
    let mut files = vec![("base.rv", BASE)];
    files.extend_from_slice(extra);
    MemoryLoader::new(files)
}

fn ok(name: &str, text: &str, extra: &[(&str, &str)]) -> CheckedModel {
    check_with(name, text, &mut loader(extra)).unwrap_or_else(|d| panic!("{d}"))
}

fn errors(name: &str, text: &str, extra: &[(&str, &str)]) -> Diagnostics {
    match check_with(name, text, &mut loader(extra)) {
        Ok(_) => panic!("expected errors in:\n{text}"),
        Err(d) => d,
    }
}

/// The single error of a file, rendered, with its message checked.
fn single(text: &str, message: &str) -> String {
    let d = errors("variant.rv", text, &[]);
    assert_eq!(d.errors.len(), 1, "{d}");
    assert!(d.errors[0].message.contains(message), "{d}");
    d.render(&d.errors[0])
}

fn names(m: &CheckedModel) -> (Vec<String>, Vec<String>, Vec<String>) {
    let v = &m.vehicle;
    (
        v.dofs.iter().map(|d| d.name.clone()).collect(),
        v.inputs.iter().map(|d| d.name.clone()).collect(),
        v.elements.iter().map(|d| d.name.clone()).collect(),
    )
}

#[test]
fn instances_prefix_their_items_and_coordinates() {
    let m = ok("base.rv", BASE, &[]);
    let (dofs, inputs, elements) = names(&m);
    assert_eq!(
        dofs,
        ["zc", "thc", "front.z", "front.th", "rear.z", "rear.th"]
    );
    assert_eq!(
        inputs,
        ["front.lead", "front.trail", "rear.lead", "rear.trail"]
    );
    assert_eq!(elements[0], "front.primary_lead");
    assert_eq!(elements[5], "rear.secondary");
    // The argument's value replaces it: the rear bogie sits at -a, its trailing axle at -a - b.
    let values = m.defaults();
    let rear = &m.vehicle.bodies[2];
    assert_eq!(rear.name, "rear.frame");
    assert_eq!(rear.at.eval(&values), -9.0);
    assert_eq!(m.vehicle.inputs[3].at.eval(&values), -10.25);
}

#[test]
fn items_of_instances_are_named_by_their_dotted_names_outside() {
    let text = BASE.replace(
        "output over_front on carbody at a",
        "output over_front on carbody at a\noutput bogie_front on front.frame at a",
    );
    let m = ok("base.rv", &text, &[]);
    assert_eq!(m.vehicle.outputs[2].name, "bogie_front");
    let bounce = m
        .vehicle
        .dofs
        .iter()
        .position(|d| d.name == "front.z")
        .unwrap();
    assert!(!m.symbolic.out.get(2, bounce).is_zero() && m.symbolic.out.get(2, 0).is_zero());
}

#[test]
fn nested_instances_join_their_prefixes() {
    let train = r#"vehicle train "two cars"
extends "base.rv"
without carbody, front, rear, centre, over_front
assembly car(x) {
    body shell: rigid { mass = mc inertia = Jc length = 24 at = x bounce z pitch th }
    use bogie front(x = x + a, car = shell)
    use bogie rear(x = x - a, car = shell)
    output centre on shell at x
}
assembly pair(x) {
    use car car1(x = x)
    use car car2(x = x - 25)
}
use pair train(x = 0)
"#;
    let m = ok("train.rv", train, &[]);
    let (dofs, inputs, _) = names(&m);
    assert_eq!(dofs.len(), 12);
    assert!(dofs.contains(&"train.car2.front.z".to_string()), "{dofs:?}");
    assert_eq!(inputs[7], "train.car2.rear.trail");
    let outputs: Vec<&str> = m.vehicle.outputs.iter().map(|o| o.name.as_str()).collect();
    assert_eq!(outputs, ["train.car1.centre", "train.car2.centre"]);
    let values = m.defaults();
    assert_eq!(m.vehicle.inputs[7].at.eval(&values), -25.0 - 9.0 - 1.25);
}

#[test]
fn a_variant_overrides_parameters_in_place_and_keeps_unit_and_doc() {
    let variant = "vehicle variant \"soft secondary\"\nextends \"base.rv\"\nparam ks = 3e5\nparam extra = 2 [m] \"a new parameter\"\n";
    let m = ok("variant.rv", variant, &[]);
    let ks = m.vehicle.param("ks").unwrap();
    assert_eq!(
        (ks.unit.as_str(), ks.doc.as_str()),
        ("N/m", "secondary stiffness")
    );
    assert_eq!(m.defaults().get("ks"), Some(3e5));
    // The new parameter follows the base's primary parameters, not its outputs.
    let order: Vec<&str> = m.vehicle.params.iter().map(|p| p.name.as_str()).collect();
    let at = |n: &str| order.iter().position(|p| *p == n).unwrap();
    assert_eq!(at("extra"), at("ks") + 1, "{order:?}");
    assert_eq!(m.vehicle.name, "variant");
}

#[test]
fn a_replaced_item_takes_the_place_of_the_removed_one() {
    let variant = r#"vehicle variant "flexible carbody"
extends "base.rv"
without carbody
body carbody: beam { mass = mc inertia = Jc length = 24 at = 0 bounce zc pitch thc
    mode T { order = 1 frequency = 9 damping = 4e4 } }
"#;
    let m = ok("variant.rv", variant, &[]);
    let (dofs, ..) = names(&m);
    assert_eq!(&dofs[..4], ["zc", "thc", "T", "front.z"]);
}

#[test]
fn inside_an_assembly_a_coordinate_does_not_hide_a_parameter_of_its_name() {
    // `b` is a vehicle parameter (the half wheelbase) and, in this bogie, a pitch coordinate.
    let text = BASE.replace("bounce z pitch th }", "bounce z pitch b }");
    let m = ok("base.rv", &text, &[]);
    assert_eq!(m.vehicle.dofs[3].name, "front.b");
    assert_eq!(m.vehicle.inputs[0].at.eval(&m.defaults()), 9.0 + 1.25);
}

#[test]
fn an_assembly_declared_before_extends_is_kept() {
    let variant = r#"vehicle v "a third bogie"
assembly pad(x, car) {
    vertical pad { between car at x and front.frame at 9 stiffness = 1e3 }
}
extends "base.rv"
use pad p(x = 5, car = carbody)
"#;
    let m = ok("v.rv", variant, &[]);
    assert_eq!(m.vehicle.elements.last().unwrap().name, "p.pad");
}

#[test]
fn a_study_without_an_output_is_three_lines() {
    let study = "vehicle study \"stiffer primary, no front output\"\nextends \"base.rv\"\nparam kp = 2e6\nwithout over_front\n";
    let m = ok("study.rv", study, &[]);
    assert_eq!(m.vehicle.outputs.len(), 1);
}

#[test]
fn removing_an_instance_removes_all_its_items() {
    let variant = r#"vehicle v "one bogie replaced"
extends "base.rv"
without rear
use bogie rear(x = -8, car = carbody)
"#;
    let m = ok("v.rv", variant, &[]);
    let (dofs, ..) = names(&m);
    // In place: the replacement's coordinates are where the removed ones were.
    assert_eq!(dofs[4..], ["rear.z", "rear.th"]);
    assert_eq!(m.vehicle.bodies[2].at.eval(&m.defaults()), -8.0);
}

#[test]
fn an_item_still_referring_to_a_removed_name_names_both() {
    let d = errors(
        "variant.rv",
        "vehicle v \"\"\nextends \"base.rv\"\nwithout carbody\n",
        &[],
    );
    let messages: Vec<&str> = d.errors.iter().map(|e| e.message.as_str()).collect();
    let removed = "which `without` removed (at variant.rv:3:9)";
    for who in ["front.secondary", "rear.secondary", "centre", "over_front"] {
        let m = format!("`{who}` refers to `carbody`, {removed}");
        assert!(messages.contains(&m.as_str()), "{m}:\n{d}");
    }
    assert_eq!(messages.len(), 4, "{d}");
    // An instance's reference is the argument's value, where `carbody` is written.
    let r = d.render(&d.errors[0]);
    assert!(r.contains("--> base.rv:20:30"), "{r}");
}

#[test]
fn removing_what_the_base_lacks_lists_what_it_has() {
    let r = single(
        "vehicle v \"\"\nextends \"base.rv\"\nwithout carbdy\n",
        "`without carbdy`: the base has no item `carbdy`",
    );
    assert!(r.contains("--> variant.rv:3:9"), "{r}");
    // A likely name is suggested; the base's 19 items are too many for a note.
    assert!(r.contains("= help: did you mean `carbody`?"), "{r}");
    assert!(!r.contains("items of the base"), "{r}");
    // A name close to none gets the list.
    let r = single(
        "vehicle v \"\"\nextends \"base.rv\"\nwithout roof\n",
        "`without roof`: the base has no item `roof`",
    );
    assert!(r.contains("items of the base: mc, Jc"), "{r}");
}

#[test]
fn declaring_a_base_item_again_asks_for_without() {
    let r = single(
        "vehicle v \"\"\nextends \"base.rv\"\noutput centre on carbody at 1\n",
        "the base already has an item `centre` (at base.rv:22:8)",
    );
    assert!(r.contains("write `without centre` to replace it"), "{r}");
    single(
        "vehicle v \"\"\nextends \"base.rv\"\nuse bogie front(x = 1, car = carbody)\n",
        "the base already has an instance `front`",
    );
}

#[test]
fn a_cycle_of_extends_is_named() {
    let a = "vehicle a \"\"\nextends \"b.rv\"\n";
    let b = "vehicle b \"\"\nextends \"a.rv\"\n";
    let d = errors("a.rv", a, &[("a.rv", a), ("b.rv", b)]);
    assert_eq!(d.errors.len(), 1, "{d}");
    assert!(
        d.errors[0]
            .message
            .contains("a cycle of `extends`: a.rv -> b.rv -> a.rv"),
        "{d}"
    );
    assert!(d.to_string().contains("--> b.rv:2:1"), "{d}");
}

#[test]
fn a_missing_base_and_misplaced_extends_are_errors() {
    single(
        "vehicle v \"\"\nextends \"nowhere.rv\"\n",
        "cannot read base file `nowhere.rv`: no such file",
    );
    let d = errors("v.rv", "extends \"base.rv\"\nvehicle v \"\"\n", &[]);
    assert!(
        d.errors[0]
            .message
            .contains("`extends` before the `vehicle` line"),
        "{d}"
    );
    let d = errors(
        "v.rv",
        "vehicle v \"\"\nextends \"base.rv\"\nextends \"base.rv\"\n",
        &[],
    );
    assert!(d.to_string().contains("a second `extends`"), "{d}");
}

#[test]
fn base_files_are_found_relative_to_the_file_that_names_them() {
    let variant = "vehicle v \"\"\nextends \"../base.rv\"\n";
    let m = ok("studies/v.rv", variant, &[]);
    assert_eq!(m.vehicle.dofs.len(), 6);
}

/// `BASE` with `from` replaced by `to`, checked as `base.rv`.
fn base_with(from: &str, to: &str) -> Diagnostics {
    assert!(BASE.contains(from), "{from}");
    errors("base.rv", &BASE.replacen(from, to, 1), &[])
}

#[test]
fn instance_mistakes_are_named() {
    let cases = [
        (
            "use bogie front(x = a, car = carbody)",
            "use bogey front(x = a, car = carbody)",
            "unknown assembly `bogey`",
        ),
        (
            "use bogie front(x = a, car = carbody)",
            "use bogie front(x = a, car = carbody, y = 1)",
            "assembly `bogie` has no argument `y`",
        ),
        (
            "use bogie front(x = a, car = carbody)",
            "use bogie front(car = carbody)",
            "instance `front` of `bogie` is missing argument `x`",
        ),
        (
            "use bogie front(x = a, car = carbody)",
            "use bogie front(x = a, x = 1, car = carbody)",
            "argument `x` given twice",
        ),
        (
            "use bogie front(x = a, car = carbody)",
            "use bogie front(x = a, car = 2 * a)",
            "argument `car` of assembly `bogie` names a body or input, but is given an expression",
        ),
        (
            "use bogie rear(x = -a, car = carbody)",
            "use bogie front(x = -a, car = carbody)",
            "a second instance named `front`",
        ),
        (
            "    vertical secondary",
            "    use bogie inner(x = x, car = car)\n    vertical secondary",
            "assembly `bogie` uses itself: bogie -> bogie",
        ),
        (
            "    input lead at x + b",
            "    param p = 1\n    input lead at x + b",
            "`param` cannot appear in an assembly",
        ),
        (
            "assembly bogie(x, car)",
            "assembly bogie(x, car) {}\nassembly bogie(x, car)",
            "duplicate assembly `bogie`",
        ),
    ];
    for (from, to, message) in cases {
        let d = base_with(from, to);
        assert!(
            d.errors.iter().any(|e| e.message.contains(message)),
            "{message}:\n{d}"
        );
    }
}

#[test]
fn an_error_inside_an_assembly_shows_the_chain_of_instances() {
    let d = base_with(
        "stiffness = ks damping = cs",
        "stiffness = kss damping = cs",
    );
    // One error for the one mistake, naming the instances it is in.
    assert_eq!(d.errors.len(), 1, "{d}");
    let r = d.render(&d.errors[0]);
    assert!(r.contains("unknown parameter `kss`"), "{r}");
    assert!(r.contains("--> base.rv:18:"), "{r}");
    assert!(
        r.contains("= note: in instances `front`, `rear` of `bogie`"),
        "{r}"
    );
    assert!(!r.contains("in instance "), "{r}");

    // Nested: the innermost instance first.
    let bad = BASE.replacen(
        "stiffness = ks damping = cs",
        "stiffness = kss damping = cs",
        1,
    );
    let nested = r#"vehicle n ""
extends "bad.rv"
without front, rear
assembly two(x) {
    use bogie one(x = x, car = carbody)
}
use two pair(x = 1)
"#;
    let d = errors("n.rv", nested, &[("bad.rv", &bad)]);
    assert_eq!(d.errors.len(), 1, "{d}");
    let r = d.render(&d.errors[0]);
    assert!(r.contains("--> bad.rv:18:"), "{r}");
    let inner = r
        .find("in instance pair.one of bogie, at n.rv:5:5")
        .unwrap();
    let outer = r.find("in instance pair of two, at n.rv:7:1").unwrap();
    assert!(inner < outer, "{r}");

    // A mistake in an argument's value is shown where the value is written.
    let typo = nested
        .replace("car = carbody", "car = carbodyy")
        .replace("bad.rv", "base.rv");
    let d = errors("n.rv", &typo, &[]);
    let typo = d
        .errors
        .iter()
        .find(|e| e.message.contains("carbodyy"))
        .unwrap();
    let r = d.render(typo);
    assert!(r.contains("unknown body or input `carbodyy`"), "{r}");
    assert!(r.contains("--> n.rv:5:32"), "{r}");
    assert!(r.contains("in instance pair of two, at n.rv:7:1"), "{r}");
}

#[test]
fn duplicates_across_files_say_where_the_first_is() {
    let variant = "vehicle v \"\"\nextends \"base.rv\"\nbody extra: rigid { mass = 1 at = 0 bounce front.z }\nvertical e { between extra and front.frame at = 0 stiffness = 1 }\n";
    let d = errors("v.rv", variant, &[]);
    let r = d.to_string();
    assert!(r.contains("::: base.rv:13:"), "{d}");
    assert!(r.contains("- `front.z` is first declared here"), "{d}");
}

#[test]
fn an_element_may_be_switched_off_by_zero_coefficients() {
    let text = BASE.replace(
        "output centre",
        "vertical off { between front.frame and rear.frame at = 0 stiffness = 0 damping = 0 }\noutput centre",
    );
    let m = ok("base.rv", &text, &[]);
    assert_eq!(m.vehicle.elements.len(), 7);
    let plain = ok("base.rv", BASE, &[]);
    assert_eq!(
        m.numeric_text(&m.defaults()),
        plain.numeric_text(&plain.defaults())
    );
}

#[test]
fn the_expanded_file_checks_and_computes_like_the_original() {
    let variant = r#"vehicle variant "flexible carbody, soft secondary"
extends "base.rv"
param ks = 4e5
without carbody, over_front
body carbody: beam { mass = mc inertia = Jc length = 24 at = 0 bounce zc pitch thc
    mode T { order = 1 frequency = 9 damping = 4e4 } }
assembly pair(x) {
    use bogie one(x = x + 0.5, car = carbody)
}
use pair extra(x = 2 * -a / 3)
"#;
    let original = ok("variant.rv", variant, &[]);
    let flat = expand("variant.rv", variant, &mut loader(&[])).unwrap();
    for word in ["extends", "assembly", "use ", "without"] {
        assert!(!flat.contains(&format!("\n{word}")), "{flat}");
    }
    let again = ok("flat.rv", &flat, &[]);
    assert_eq!(names(&again), names(&original));
    assert_eq!(again.symbolic_text(), original.symbolic_text());
    assert_eq!(
        again.numeric_text(&again.defaults()),
        original.numeric_text(&original.defaults())
    );
    // Expanding the expansion changes nothing but the header.
    let twice = expand("flat.rv", &flat, &mut loader(&[])).unwrap();
    let body = |t: &str| t.lines().skip(2).collect::<Vec<_>>().join("\n");
    assert_eq!(body(&twice), body(&flat));
}

#[test]
fn a_chain_of_extends_deeper_than_the_limit_is_refused() {
    let files: Vec<(String, String)> = (0..40)
        .map(|i| {
            (
                format!("f{i}.rv"),
                format!("vehicle f{i} \"\"\nextends \"f{}.rv\"\n", i + 1),
            )
        })
        .collect();
    let mut loader = MemoryLoader::new(files.iter().map(|(n, t)| (n.as_str(), t.as_str())));
    let d = check_with("f0.rv", &files[0].1, &mut loader).unwrap_err();
    assert_eq!(d.errors.len(), 1, "{d}");
    assert!(
        d.errors[0].message.contains(&format!(
            "more than {} files deep",
            model_frontend::compose::MAX_EXTENDS
        )),
        "{d}"
    );
}

#[test]
fn a_base_over_the_size_limit_is_refused_like_the_file_itself() {
    let huge = "# padding\n".repeat(model_frontend::MAX_FILE_BYTES / 10 + 1);
    let variant = "vehicle v \"\"\nextends \"huge.rv\"\n";
    let d = errors("v.rv", variant, &[("huge.rv", &huge)]);
    assert_eq!(d.errors.len(), 1, "{d}");
    let r = d.render(&d.errors[0]);
    assert!(r.contains("vehicle files may be at most 1048576"), "{r}");
    assert!(r.contains("--> huge.rv:1:1"), "{r}");
}

#[test]
fn a_byte_order_mark_at_the_start_of_any_file_is_skipped() {
    const BOM: &str = "\u{FEFF}";
    let variant = format!("{BOM}vehicle v \"a variant\"\nextends \"bom.rv\"\nparam ks = 6e5\n");
    let base = format!("{BOM}{BASE}");
    let m = ok("v.rv", &variant, &[("bom.rv", &base)]);
    assert_eq!(m.vehicle.name, "v");
    // Columns are counted from after the mark.
    let d = errors("v.rv", &format!("{BOM}vehicl v \"\"\n"), &[]);
    assert!(d.render(&d.errors[0]).contains("--> v.rv:1:1"), "{d}");
    let bases = [("bom.rv", base.as_str())];
    let d = errors(
        "v.rv",
        &variant.replace("param ks", "param ks = 1 kss"),
        &bases,
    );
    assert!(d.to_string().contains("--> v.rv:3:"), "{d}");
    // Anywhere else it is a character no token starts with.
    let d = errors(
        "v.rv",
        &variant.replace("param ks", &format!("{BOM}param ks")),
        &bases,
    );
    assert_eq!(d.errors.len(), 1, "{d}");
    assert!(d.errors[0].message.contains("unexpected character"), "{d}");
    assert!(d.to_string().contains("--> v.rv:3:1"), "{d}");
    // Read as bytes, the mark is skipped before decoding, and an invalid byte after it is
    // placed without it.
    let bytes = format!("{BOM}vehicle").into_bytes();
    assert_eq!(model_frontend::decode("v.rv", &bytes).unwrap(), "vehicle");
    let d = model_frontend::decode("v.rv", b"\xEF\xBB\xBFab\xE4").unwrap_err();
    assert!(d.to_string().contains("--> v.rv:1:3"), "{d}");
}

#[test]
fn a_mistake_reached_many_times_is_one_error_per_place() {
    // `x` is used four times in the assembly: one error at the argument's value.
    let d = base_with(
        "use bogie front(x = a, car = carbody)",
        "use bogie front(x = acc, car = carbody)",
    );
    assert_eq!(d.errors.len(), 1, "{d}");
    assert!(
        d.errors[0].message.contains("unknown parameter `acc`"),
        "{d}"
    );
    assert!(d.to_string().contains("--> base.rv:20:21"), "{d}");
    // A body argument misspelt in both uses: two places, two errors, in source order.
    let d = base_with(
        "car = carbody)\nuse bogie rear(x = -a, car = carbody)",
        "car = carbdy)\nuse bogie rear(x = -a, car = carbdy)",
    );
    let lines: Vec<String> = d.errors.iter().map(|e| d.location(e)).collect();
    assert_eq!(lines, ["base.rv:20:30", "base.rv:21:30"], "{d}");
    assert!(
        d.errors.iter().all(|e| e.message.contains("`carbdy`")),
        "{d}"
    );
    // Two mistakes in both instances: two errors, each once.
    let d2 = base_with(
        "at = x stiffness = ks damping = cs",
        "at = x stiffness = kq damping = cq",
    );
    assert_eq!(d2.errors.len(), 2, "{d2}");
    for e in &d2.errors {
        assert!(
            d2.render(e)
                .contains("in instances `front`, `rear` of `bogie`"),
            "{d2}"
        );
    }
}

/// `BASE` with its bogie given a default secondary stiffness, and `front` and `rear` used as
/// `uses` say.
fn with_defaults(uses: &str) -> String {
    BASE.replace(
        "assembly bogie(x, car) {",
        "assembly bogie(x, car, kz = 2 * ks, cz = cs) {",
    )
    .replace("stiffness = ks damping = cs", "stiffness = kz damping = cz")
    .replace(
        "use bogie front(x = a, car = carbody)\nuse bogie rear(x = -a, car = carbody)\n",
        uses,
    )
}

#[test]
fn arguments_go_by_position_or_name_and_defaults_fill_the_rest() {
    let plain = ok("base.rv", BASE, &[]);
    // Defaults, in the vehicle's scope: `kz = 2 * ks` given as `ks` by one instance.
    let text = with_defaults(
        "use bogie front(a, carbody, kz = ks)\nuse bogie rear(car = carbody, x = -a, kz = ks)\n",
    );
    let m = ok("base.rv", &text, &[]);
    assert_eq!(names(&m), names(&plain));
    assert_eq!(m.symbolic_text(), plain.symbolic_text());
    let doubled = ok(
        "base.rv",
        &with_defaults("use bogie front(a, carbody)\nuse bogie rear(-a, carbody, ks, cs)\n"),
        &[],
    );
    let k = |m: &CheckedModel| m.symbolic.k.get(0, 0).eval(&m.defaults());
    // The carbody's bounce stiffness: two secondaries of ks each, or 2 ks and ks.
    assert_eq!(k(&plain), 2.0 * 5e5);
    assert_eq!(k(&doubled), 3.0 * 5e5);
    // `expand` substitutes the defaults and computes the same.
    let flat = expand("base.rv", &text, &mut loader(&[])).unwrap();
    let again = ok("flat.rv", &flat, &[]);
    assert_eq!(again.symbolic_text(), m.symbolic_text());
    let flat = expand(
        "base.rv",
        &with_defaults("use bogie front(a, carbody)\nuse bogie rear(-a, carbody, ks, cs)\n"),
        &mut loader(&[]),
    )
    .unwrap();
    assert!(flat.contains("stiffness = 2 * ks damping = cs"), "{flat}");
    assert_eq!(k(&ok("flat.rv", &flat, &[])), k(&doubled));
}

#[test]
fn misplaced_repeated_and_missing_arguments_are_errors() {
    for (uses, message, at) in [
        (
            "use bogie front(x = a, carbody)",
            "an argument by position after `x`, given by name",
            "base.rv:20:24",
        ),
        (
            "use bogie front(a, carbody, ks, cs, 1, 2)",
            "6 arguments by position for the 4 of `bogie`",
            "base.rv:20:37",
        ),
        (
            "use bogie front(a, carbody, x = 1)",
            "argument `x` given twice: by position and by name",
            "base.rv:20:29",
        ),
        (
            "use bogie front(a, kz = ks)",
            "instance `front` of `bogie` is missing argument `car`",
            "base.rv:20:11",
        ),
    ] {
        let text = with_defaults(&format!("{uses}\nuse bogie rear(-a, carbody)\n"));
        let d = errors("base.rv", &text, &[]);
        assert_eq!(d.errors.len(), 1, "{d}");
        assert_eq!(d.errors[0].message, message, "{d}");
        assert_eq!(d.location(&d.errors[0]), at, "{d}");
    }
    let d = errors(
        "base.rv",
        &with_defaults("use bogie front(a)\nuse bogie rear(-a, carbody)\n"),
        &[],
    );
    assert_eq!(
        d.errors[0].help.as_deref(),
        Some("write `use bogie front(x = .., car = ..)`"),
        "{d}"
    );
}
