//! Diagnostic codes: one per kind of mistake, shown as `error[E0015]` (or, for what is valid but
//! likely unintended, `warning[W0001]`) and explained at length by `railvib explain E0015` (a
//! paragraph, an erroneous example and its correction, each example checked by the tests to
//! raise the code, or to check cleanly). The errors are numbered `E0001..` and the warnings
//! `W0001..`, each list from one in declaration order.

use std::fmt;

macro_rules! codes {
    ($($id:ident $variant:ident $title:literal,)*) => {
        /// The kind of a [`crate::Diagnostic`]; its number is stable.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Code {
            $(
                #[doc = $title]
                $variant,
            )*
        }

        impl Code {
            /// Every code, in numeric order.
            pub const ALL: &'static [Code] = &[$(Code::$variant,)*];

            /// `E0015`.
            pub fn id(self) -> &'static str {
                match self {
                    $(Code::$variant => stringify!($id),)*
                }
            }

            /// A few words on what the code covers.
            pub fn title(self) -> &'static str {
                match self {
                    $(Code::$variant => $title,)*
                }
            }

            /// The explanation, as Markdown: a heading, a paragraph, then an erroneous
            /// example (a code block `rv error`) and its correction (`rv`; base files it
            /// extends as `rv file=NAME`).
            pub fn explanation(self) -> &'static str {
                match self {
                    $(Code::$variant => include_str!(concat!("../explanations/", stringify!($id), ".md")),)*
                }
            }
        }
    };
}

codes! {
    E0001 InvalidUtf8 "the file is not UTF-8 text",
    E0002 UnexpectedCharacter "a character that no token starts with",
    E0003 MalformedNumber "a number that does not parse",
    E0004 Unterminated "a doc string or unit not closed on its line",
    E0005 UnexpectedToken "a token where another was expected",
    E0006 UnclosedDelimiter "a `{` or `(` that is never closed",
    E0007 ExpectedDeclaration "a line that starts with no declaration keyword",
    E0008 UnknownProperty "a word that is no property of its block",
    E0009 PropertyTwice "a property given twice",
    E0010 FileHeader "a missing, repeated or misplaced `vehicle` or `extends` line",
    E0011 NotInAssembly "a declaration that an assembly cannot hold",
    E0012 LimitExceeded "a file, expression or expansion beyond railvib's limits",
    E0013 DuplicateName "a name declared twice",
    E0014 ReservedName "a keyword used as a name, or a parameter named like a constant or a function",
    E0015 UnknownParameter "an expression names no parameter",
    E0016 UnknownFunction "a call to no known function",
    E0017 FunctionArity "a function called with the wrong number of arguments",
    E0018 UnknownBody "an element or output names no body or input",
    E0019 MissingProperty "a required property left out",
    E0020 ConflictingProperties "properties that exclude or need one another",
    E0021 DefaultNotNumber "a `param` whose default is not a number",
    E0022 DerivedCycle "derived parameters that depend on one another",
    E0023 NotFinite "an expression not finite at the defaults",
    E0024 OutOfRange "a physical value out of its range at the defaults",
    E0025 PointOutside "a point outside its beam",
    E0026 NoCoordinate "a body with no coordinate",
    E0027 BendingMode "a bending mode on a rigid body, or a beam without one",
    E0028 ModeOrder "a mode order repeated or not supported",
    E0029 Unattached "a body attached to no element",
    E0030 ElementEnds "an element whose ends cannot deflect it",
    E0031 IncompleteVehicle "a vehicle without a body, input or output",
    E0032 OutputOnInput "an output on a track input",
    E0033 Extends "a base file that cannot be read, or a cycle of `extends`",
    E0034 Without "`without` naming nothing, or an item still used",
    E0035 UnknownAssembly "`use` of no declared assembly",
    E0036 AssemblyCycle "an assembly that uses itself",
    E0037 Arguments "an instance's arguments that do not match its assembly",
    E0038 Dimension "quantities whose dimensions do not agree",
    E0039 UnknownUnit "a unit that does not parse, or one a `let` cannot have",
    E0040 UnknownCoordinate "a coupling names no coordinate",
    E0041 ModalFile "a modal body's file that cannot be read, or modes it does not have",
    E0042 ModalPoint "a point of a modal body that no node of its file serves",
    W0001 Unused "a parameter or `let` that nothing uses",
    W0002 InputUnreached "an input that no element reaches",
    W0003 Unmoved "a body that no chain of elements connects to an input",
    W0004 OutputUnmoved "an output on a body that no input moves",
    W0005 UnitOverride "an override read in a unit it does not show, or of another quantity",
    W0006 ZeroElement "an element whose coefficients are all zero",
}

/// How serious a diagnostic is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Severity {
    /// The model is refused.
    Error,
    /// The model is valid but likely not what was meant (`--deny warnings` refuses it).
    Warning,
}

impl Severity {
    /// `error` or `warning`, as rendered and in JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        }
    }
}

impl Code {
    /// The severity of the code's diagnostics: a warning for the `W` codes.
    pub fn severity(self) -> Severity {
        if self.id().starts_with('W') {
            Severity::Warning
        } else {
            Severity::Error
        }
    }

    /// The codes of one severity, in numeric order.
    pub fn of(severity: Severity) -> impl Iterator<Item = Code> {
        Code::ALL
            .iter()
            .copied()
            .filter(move |c| c.severity() == severity)
    }

    /// The code named `E0015` or `W0001` (any case; leading zeros may be left out, and the
    /// `E` of an error).
    pub fn parse(text: &str) -> Option<Code> {
        let (severity, rest) = match text.strip_prefix(['W', 'w']) {
            Some(rest) => (Severity::Warning, rest),
            None => (
                Severity::Error,
                text.strip_prefix(['E', 'e']).unwrap_or(text),
            ),
        };
        let digits = rest.trim_start_matches('0');
        if !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        let n: usize = digits.parse().ok()?;
        Code::of(severity).nth(n.checked_sub(1)?)
    }
}

impl fmt::Display for Code {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_numbered_in_order_from_one() {
        for (severity, letter) in [(Severity::Error, 'E'), (Severity::Warning, 'W')] {
            for (i, c) in Code::of(severity).enumerate() {
                assert_eq!(c.id(), format!("{letter}{:04}", i + 1));
                assert_eq!(Code::parse(c.id()), Some(c));
            }
        }
        // The errors come first, the warnings after them.
        let first_warning = Code::ALL
            .iter()
            .position(|c| c.severity() == Severity::Warning);
        assert!(Code::ALL[first_warning.unwrap()..]
            .iter()
            .all(|c| c.severity() == Severity::Warning));
        assert_eq!(Code::parse("e15"), Some(Code::UnknownParameter));
        assert_eq!(Code::parse("15"), Some(Code::UnknownParameter));
        assert_eq!(Code::parse("w1"), Some(Code::Unused));
        for bad in [
            "", "E", "E0", "E0999", "X0001", "E00-1", "E+1", "E1.0", "W", "W0999", "WE1",
        ] {
            assert_eq!(Code::parse(bad), None, "{bad}");
        }
    }
}
