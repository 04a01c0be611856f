//! W0001: a `param` or `let` that no expression of a used declaration names. The modal mass
//! and stiffness a mode declares (`modal_mass as NAME`) are outputs of the model, not
//! parameters to use, so never warned.

use std::collections::{HashMap, HashSet};

use super::Model;
use crate::ast::{Item, ParamDecl};
use crate::codes::Code;
use crate::compose::references;
use crate::diagnostic::Diagnostic;

/// The parameters nothing uses, each with a help: a similar parameter of a base file (a typo
/// for an override), `without` for one of a base, else removing it.
pub(super) fn unused(model: &Model) -> Vec<Diagnostic> {
    let params: HashMap<&str, &ParamDecl> = model
        .file
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Param(p) => Some((p.name.text.as_str(), p)),
            _ => None,
        })
        .collect();
    // Every name of a body, mode, input, output or element is used; so is every name of a
    // used parameter's expression.
    let mut used: HashSet<String> = HashSet::new();
    let mut todo: Vec<String> = model
        .file
        .items
        .iter()
        .filter(|i| !matches!(i, Item::Param(_)))
        .flat_map(references)
        .map(|(name, _)| name)
        .collect();
    while let Some(name) = todo.pop() {
        if let Some(p) = params.get(name.as_str()) {
            if used.insert(name) {
                todo.extend(
                    references(&Item::Param((*p).clone()))
                        .into_iter()
                        .map(|r| r.0),
                );
            }
        }
    }
    let file_of = |p: &ParamDecl| model.sources.file_index(p.name.span.start).unwrap_or(0);
    model
        .file
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Param(p) if !used.contains(&p.name.text) => Some(p),
            _ => None,
        })
        .map(|p| {
            let own = file_of(p);
            // A base is read after the file that extends it: a greater file index.
            let in_bases: Vec<&str> = params
                .values()
                .filter(|q| file_of(q) > own)
                .map(|q| q.name.text.as_str())
                .collect();
            let what = if p.derived {
                "derived parameter"
            } else {
                "parameter"
            };
            let name = &p.name.text;
            let d = Diagnostic::warning(
                Code::Unused,
                p.name.span,
                format!("{what} `{name}` is never used"),
            );
            match crate::suggest::closest(name, in_bases.iter().copied()) {
                Some(similar) => {
                    let mut d = d.with_help(format!(
                        "the base declares `{similar}`; did you mean to override it?"
                    ));
                    d.suggestion = Some(similar.to_string());
                    d
                }
                None if own > 0 => d.with_help(format!(
                    "this model no longer uses it: `without {name}` removes it"
                )),
                None => d.with_help(
                    "use it in an expression of a body, element, input or output, or remove it",
                ),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::tests::{warned, QUARTER};
    use crate::Code;

    #[test]
    fn unused_parameters_and_lets_are_warned_and_used_ones_are_not() {
        let text = QUARTER.replace(
            "param k = 4e4 [N/m]\n",
            "param k = 4e4 [N/m]\nparam spare = 1\nlet half = k / 2\nlet kk = half\nlet sk = sqrt(k)\n",
        )
        .replace("stiffness = k", "stiffness = sk * sk");
        let w = warned(&text, "");
        let messages: Vec<&str> = w.iter().map(|(_, m, _)| m.as_str()).collect();
        // `half` is used only by `kk`, which nothing uses: both are unused; `sk` is used.
        assert_eq!(
            messages,
            [
                "parameter `spare` is never used",
                "derived parameter `half` is never used",
                "derived parameter `kk` is never used",
            ]
        );
        assert!(w.iter().all(|(c, ..)| *c == Code::Unused));
    }

    #[test]
    fn a_typo_for_a_base_parameter_asks_whether_it_meant_to_override() {
        let variant = "vehicle v \"\"\nextends \"base.rv\"\nparam kk = 3e4\n";
        let w = warned(variant, QUARTER);
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].1, "parameter `kk` is never used");
        assert_eq!(
            w[0].2.as_deref(),
            Some("the base declares `k`; did you mean to override it?")
        );
        // A parameter of the base that the variant stops using: `without` removes it.
        let variant = "vehicle v \"\"\nextends \"base.rv\"\nwithout s\nvertical s { between car and w at = 0 stiffness = 5e4 }\n";
        let w = warned(variant, QUARTER);
        assert_eq!(w[0].1, "parameter `k` is never used");
        assert_eq!(
            w[0].2.as_deref(),
            Some("this model no longer uses it: `without k` removes it")
        );
    }

    #[test]
    fn the_warning_renders_like_rustcs() {
        let mut loader = crate::MemoryLoader::new([("base.rv", QUARTER)]);
        let variant = "vehicle v \"\"\nextends \"base.rv\"\nparam kk = 3e4\n";
        let m = crate::check_with("v.rv", variant, &mut loader).unwrap();
        assert_eq!(
            m.warnings.to_string(),
            "warning[W0001]: parameter `kk` is never used\n --> v.rv:3:7\n  |\n3 | param kk = 3e4\n  \
             |       ^^\n  = help: the base declares `k`; did you mean to override it?\n\n\
             1 warning in v.rv\nFor more on this warning (W0001), try `railvib explain W0001`."
        );
        let coloured = m.warnings.render_all(crate::Style::Colour);
        assert!(
            coloured.contains("\x1b[1;33mwarning[W0001]\x1b[0m"),
            "{coloured}"
        );
        let denied = m.warnings.denied();
        assert!(denied.to_string().starts_with("error[W0001]"), "{denied}");
        assert!(denied.to_string().contains("1 error in v.rv"), "{denied}");
    }

    #[test]
    fn modal_parameters_are_not_warned() {
        let beam = "vehicle b \"\"\nparam m = 1000 [kg]\n\
            body car: beam { mass = m length = 20 bounce z\n\
            mode T { order = 1 frequency = 9 damping = 4e4 modal_mass as mt } }\n\
            input w at 0\nvertical s { between car and w at = 0 stiffness = 1e5 }\noutput top on car at 0\n";
        assert_eq!(warned(beam, ""), []);
    }
}
