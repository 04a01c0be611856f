//! Error codes: one per kind of mistake, shown as `error[E0015]` and explained at length by
//! `railvib explain E0015` (a paragraph, an erroneous example and its correction, each
//! example checked by the tests to raise the code, or to check cleanly).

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
}

impl Code {
    /// The code named `E0015` (any case; the `E` and leading zeros may be left out).
    pub fn parse(text: &str) -> Option<Code> {
        let digits = text
            .strip_prefix(['E', 'e'])
            .unwrap_or(text)
            .trim_start_matches('0');
        if !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        let n: usize = digits.parse().ok()?;
        Code::ALL.get(n.checked_sub(1)?).copied()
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
        for (i, c) in Code::ALL.iter().enumerate() {
            assert_eq!(c.id(), format!("E{:04}", i + 1));
            assert_eq!(Code::parse(c.id()), Some(*c));
        }
        assert_eq!(Code::parse("e15"), Some(Code::UnknownParameter));
        assert_eq!(Code::parse("15"), Some(Code::UnknownParameter));
        for bad in ["", "E", "E0", "E0999", "X0001", "E00-1", "E+1", "E1.0"] {
            assert_eq!(Code::parse(bad), None, "{bad}");
        }
    }
}
