//! Warnings: what a checked model declares but does not use, or uses to no effect. They are
//! looked for only in a model without errors (on the composed declarations and the resolved
//! vehicle), and change no result.
//!
//! Each pass is one module: unused parameters (`unused`, W0001), inputs, bodies and outputs
//! that no input moves and elements with no coefficient (`reach`, W0002-W0004, W0006), and
//! overrides read in a unit they do not show (`units`, W0005).

use crate::ast::File;
use crate::compose::Override;
use crate::diagnostic::Diagnostic;
use crate::ir::Vehicle;
use crate::source::SourceMap;

mod reach;
mod units;
mod unused;

/// What the passes read: the composed declarations, the resolved vehicle, and the files.
pub(crate) struct Model<'m> {
    pub file: &'m File,
    pub vehicle: &'m Vehicle,
    pub sources: &'m SourceMap,
    pub overrides: &'m [Override],
}

/// Every warning of a checked model, in source order.
pub(crate) fn find(model: &Model) -> Vec<Diagnostic> {
    let mut found = unused::unused(model);
    found.extend(reach::unreached(model));
    found.extend(units::unit_overrides(model.overrides));
    found.sort_by_key(|d| d.span.start);
    found
}

#[cfg(test)]
mod tests {
    use crate::{check_with, Code, MemoryLoader};

    /// The codes and messages of the warnings of `text` (which extends `base.rv`, `base`).
    pub(super) fn warned(text: &str, base: &str) -> Vec<(Code, String, Option<String>)> {
        let mut loader = MemoryLoader::new([("base.rv", base)]);
        let m = check_with("v.rv", text, &mut loader).unwrap_or_else(|d| panic!("{d}"));
        m.warnings
            .errors
            .iter()
            .map(|d| (d.code, d.message.clone(), d.help.clone()))
            .collect()
    }

    pub(super) const QUARTER: &str = "vehicle q \"\"\nparam m = 1000 [kg]\nparam k = 4e4 [N/m]\n\
        body car: rigid { mass = m bounce z }\ninput w at 0\n\
        vertical s { between car and w at = 0 stiffness = k }\noutput top on car at 0\n";

    #[test]
    fn a_clean_model_has_no_warning() {
        assert_eq!(warned(QUARTER, ""), []);
    }
}
