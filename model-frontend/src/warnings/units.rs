//! W0005: a variant's parameter that overrides the base's under another unit: given without
//! a unit where the base's is not SI (the value is read in the base's unit, which a reader of
//! the variant cannot see), or in a unit of another dimension than the base's.

use crate::ast::ParamDecl;
use crate::codes::Code;
use crate::compose::Override;
use crate::diagnostic::Diagnostic;
use crate::units::{self, Unit};

/// A warning for each override read in a unit its text does not show, or whose unit has
/// another dimension than the base's.
pub(super) fn unit_overrides(overrides: &[Override]) -> Vec<Diagnostic> {
    overrides.iter().filter_map(override_warning).collect()
}

fn override_warning(o: &Override) -> Option<Diagnostic> {
    let base_name = o.base.unit.as_ref()?;
    let base = units::parse(&base_name.text).ok()?;
    let name = &o.variant.name.text;
    let label = format!("the base declares `{name}` in `[{}]`", base_name.text);
    match &o.variant.unit {
        None if base.factor != 1.0 => {
            let shown = written_value(&o.variant);
            let read = shown.as_ref().and_then(|v| v.parse::<f64>().ok()).map(|v| {
                format!(
                    "`{name}` is read as {v} {} = {:e} {}",
                    base_name.text,
                    v * base.factor,
                    base.dim.si()
                )
            });
            let value = shown.unwrap_or_else(|| "..".into());
            let mut d = Diagnostic::warning(
                Code::UnitOverride,
                o.variant.name.span,
                format!(
                    "parameter `{name}` is given without a unit and takes the base's `[{}]`",
                    base_name.text
                ),
            )
            .with_label(base_name.span, label)
            .with_help(format!(
                "write its unit: `param {name} = {value} [{}]`, or the value in `[{}]`",
                base_name.text,
                base.dim.si()
            ));
            d.notes.extend(read);
            Some(d)
        }
        Some(variant_name) => {
            let variant: Unit = units::parse(&variant_name.text).ok()?;
            if variant.dim.agrees(base.dim) {
                return None;
            }
            Some(
                Diagnostic::warning(
                    Code::UnitOverride,
                    variant_name.span,
                    format!(
                        "parameter `{name}` is given in `[{}]` ({}), but the base's `{name}` is in `[{}]` ({})",
                        variant_name.text,
                        variant.dim.si(),
                        base_name.text,
                        base.dim.si()
                    ),
                )
                .with_label(base_name.span, label)
                .with_help(format!(
                    "give `{name}` in a unit of {}, or name the new quantity otherwise",
                    base.dim.si()
                )),
            )
        }
        None => None,
    }
}

/// The override's value as written when it is a number (`34000`), for the help's fix.
fn written_value(p: &ParamDecl) -> Option<String> {
    match &p.value.kind {
        crate::ast::ExprKind::Num(v) => Some(format!("{v}")),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{warned, QUARTER};
    use crate::Code;

    fn variant(decl: &str) -> String {
        format!("vehicle v \"\"\nextends \"base.rv\"\n{decl}\n")
    }

    #[test]
    fn an_override_without_unit_of_a_base_not_in_si_is_warned() {
        let base = QUARTER.replace("param m = 1000 [kg]", "param m = 1 [t]");
        let w = warned(&variant("param m = 1200"), &base);
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].0, Code::UnitOverride);
        assert_eq!(
            w[0].1,
            "parameter `m` is given without a unit and takes the base's `[t]`"
        );
        assert_eq!(
            w[0].2.as_deref(),
            Some("write its unit: `param m = 1200 [t]`, or the value in `[kg]`")
        );
        for explicit in ["param m = 1.2 [t]", "param m = 1200 [kg]"] {
            assert_eq!(warned(&variant(explicit), &base), [], "{explicit}");
        }
    }

    #[test]
    fn an_override_in_another_dimension_is_warned_and_another_factor_is_not() {
        assert_eq!(warned(&variant("param k = 40 [kN/m]"), QUARTER), []);
        assert_eq!(warned(&variant("param k = 4e4"), QUARTER), []);
        // The dimension of `x` follows from `h`'s, so the uses agree with either unit.
        let base = QUARTER
            .replace("param k = 4e4 [N/m]", "param h = 1 [m]\nparam x = 4e4")
            .replace("stiffness = k", "stiffness = h * x");
        let w = warned(&variant("param h = 1 [s]"), &base);
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(
            w[0].1,
            "parameter `h` is given in `[s]` (s), but the base's `h` is in `[m]` (m)"
        );
    }
}
