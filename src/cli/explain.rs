//! `railvib explain`: what an error or warning code of the DSL means, with an erroneous
//! example and its correction (as `rustc --explain`), or the list of codes.

use std::fmt::Write as _;

use clap::Args;
use model_frontend::{Code, Severity};

use super::error::CliError;
use super::loaded::print;

/// Explain an error or warning code of the vehicle DSL (`E0015`, `W0001`), or list every
/// code.
#[derive(Debug, Args)]
pub struct ExplainArgs {
    /// The code, as printed in `error[E0015]` or `warning[W0001]` (leading zeros, and an
    /// error's `E`, may be left out); without it, every code with its title.
    pub code: Option<String>,
}

impl ExplainArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        let Some(asked) = &self.code else {
            let mut list = String::new();
            for c in Code::ALL {
                let _ = writeln!(list, "{c}  {}", c.title());
            }
            return print(&list);
        };
        let range = |s: Severity| {
            let codes: Vec<Code> = Code::of(s).collect();
            format!("{} to {}", codes[0], codes[codes.len() - 1])
        };
        let code = Code::parse(asked).ok_or_else(|| {
            CliError::usage(format!(
                "no code `{asked}`: codes are {} and {} (`railvib explain` lists them)",
                range(Severity::Error),
                range(Severity::Warning)
            ))
        })?;
        print(code.explanation())
    }
}
