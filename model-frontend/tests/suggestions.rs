//! "Did you mean": one test per kind of name a file can misspell, on a valid vehicle broken
//! one word at a time; the suggestion, the help line and, for short lists, the note.

use model_frontend::{check, Diagnostic};

const BASE: &str = r#"vehicle test "a body with an absorber on two wheelsets"
param m = 1000 [kg] "body mass"
param kzc = 1e5 [N/m] "stiffness"
let c = 0.1 * sqrt(kzc * m) [N s/m] "damping"
body s: rigid { mass = m at = 0 bounce z }
input r at 0
vertical spring { between s and r at = 0 stiffness = kzc damping = c }
output centre on s at 0
"#;

/// The only error of `BASE` with `from` replaced by `to`.
fn only(from: &str, to: &str) -> Diagnostic {
    assert!(BASE.contains(from), "{from}");
    let text = BASE.replacen(from, to, 1);
    let d = match check("test.rv", &text) {
        Ok(_) => panic!("expected an error in:\n{text}"),
        Err(d) => d,
    };
    assert_eq!(d.errors.len(), 1, "{d}");
    let e = d.errors[0].clone();
    let rendered = d.render(&e);
    if let Some(s) = &e.suggestion {
        assert!(
            rendered.contains(&format!("= help: did you mean `{s}`?")),
            "{rendered}"
        );
    }
    e
}

#[test]
fn a_misspelt_keyword() {
    let e = only("vertical spring", "verticle spring");
    assert_eq!(e.suggestion.as_deref(), Some("vertical"));
    assert!(
        e.notes[0].starts_with("a line starts with one of: "),
        "{:?}",
        e.notes
    );
}

#[test]
fn a_misspelt_property() {
    let e = only("stiffness = kzc", "stifness = kzc");
    assert_eq!(e.suggestion.as_deref(), Some("stiffness"));
    assert!(e.notes[0].contains("valid here: "), "{:?}", e.notes);
}

#[test]
fn a_misspelt_parameter() {
    let e = only("stiffness = kzc", "stiffness = 2 * kzcc");
    assert_eq!(e.message, "unknown parameter `kzcc`");
    assert_eq!(e.suggestion.as_deref(), Some("kzc"));
    assert_eq!(
        e.notes,
        ["known parameters: c, kzc, m, and the constant pi"]
    );
}

#[test]
fn a_misspelt_input_and_body() {
    let e = only("between s and r", "between s and rr");
    assert_eq!(e.suggestion.as_deref(), Some("r"));
    let e = only("output centre on s", "output centre on ss");
    assert_eq!(e.suggestion.as_deref(), Some("s"));
}

#[test]
fn a_misspelt_function() {
    let e = only("sqrt(kzc * m)", "sqr(kzc * m)");
    assert_eq!(e.suggestion.as_deref(), Some("sqrt"));
}

#[test]
fn a_name_far_from_every_candidate_gets_the_list() {
    let e = only("between s and r", "between s and track");
    assert_eq!(e.suggestion, None);
    assert!(e.notes.is_empty());
    assert_eq!(e.help.as_deref(), Some("bodies and inputs are: s, r"));
}

#[test]
fn assemblies_and_their_arguments() {
    let text = r#"vehicle t "an assembly"
param m = 100 [kg] "mass"
assembly wheel(x, on) {
    input w at x
    vertical tyre { between on and w at = x stiffness = 1e6 damping = 1e3 }
}
body car: rigid { mass = m at = 0 bounce z }
use WHAT one(ARGS)
output c on car at 0
"#;
    for (what, args, word, want) in [
        ("whel", "x = 0, on = car", "whel", "wheel"),
        ("wheel", "x = 0, onn = car", "onn", "on"),
    ] {
        let t = text.replace("WHAT", what).replace("ARGS", args);
        let Err(d) = check("t.rv", &t) else {
            panic!("expected an error in:\n{t}");
        };
        let e = d
            .errors
            .iter()
            .find(|e| e.message.contains(&format!("`{word}`")))
            .unwrap_or_else(|| panic!("{d}"));
        assert_eq!(e.suggestion.as_deref(), Some(want), "{d}");
    }
}
