//! W0005: a variant's parameter that overrides the base's under another unit text. Units are
//! compared as written, with whitespace normalised; the value is still read as written.

use crate::codes::Code;
use crate::compose::Override;
use crate::diagnostic::Diagnostic;

/// A warning for each override whose unit differs from the base's (both given).
pub(super) fn unit_overrides(overrides: &[Override]) -> Vec<Diagnostic> {
    overrides
        .iter()
        .filter_map(|o| {
            let (Some(base), Some(variant)) = (&o.base.unit, &o.variant.unit) else {
                return None;
            };
            if normalised(base) == normalised(variant) {
                return None;
            }
            let name = &o.variant.name.text;
            Some(
                Diagnostic::warning(
                    Code::UnitOverride,
                    o.variant.name.span,
                    format!(
                        "parameter `{name}` is given in `[{variant}]`, but the base's `{name}` is in `[{base}]`"
                    ),
                )
                .with_label(o.base.name.span, format!("the base declares `{name}` in `[{base}]`"))
                .with_help(format!(
                    "write the value in `[{base}]`, or leave the unit out to keep the base's"
                )),
            )
        })
        .collect()
}

/// A unit's text with no space around an operator and single spaces elsewhere.
fn normalised(unit: &str) -> String {
    let words: Vec<&str> = unit.split_whitespace().collect();
    let mut out = String::new();
    for w in words {
        let joins = |c: Option<char>| c.is_some_and(|c| "/*^.·".contains(c));
        if !out.is_empty() && !joins(out.chars().last()) && !joins(w.chars().next()) {
            out.push(' ');
        }
        out.push_str(w);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::tests::{warned, QUARTER};
    use super::normalised;
    use crate::Code;

    #[test]
    fn units_compare_with_whitespace_normalised() {
        assert_eq!(normalised(" N  s / m "), "N s/m");
        assert_eq!(normalised("kg m ^ 2"), "kg m^2");
        assert_ne!(normalised("N/m"), normalised("kN/m"));
    }

    #[test]
    fn an_override_under_another_unit_is_warned() {
        let variant =
            |unit: &str| format!("vehicle v \"\"\nextends \"base.rv\"\nparam k = 40 {unit}\n");
        let w = warned(&variant("[kN/m]"), QUARTER);
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].0, Code::UnitOverride);
        assert_eq!(
            w[0].1,
            "parameter `k` is given in `[kN/m]`, but the base's `k` is in `[N/m]`"
        );
        for same in ["[N / m]", ""] {
            assert_eq!(warned(&variant(same), QUARTER), [], "{same}");
        }
    }
}
