//! `railvib explain`: what an error code of the DSL means, with an erroneous example and its
//! correction (as `rustc --explain`), or the list of codes.

use std::fmt::Write as _;

use clap::Args;
use model_frontend::Code;

use super::error::CliError;
use super::loaded::print;

/// Explain an error code of the vehicle DSL (`E0015`), or list every code.
#[derive(Debug, Args)]
pub struct ExplainArgs {
    /// The code, as printed in `error[E0015]` (the `E` and leading zeros may be left out);
    /// without it, every code with its title.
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
        let code = Code::parse(asked).ok_or_else(|| {
            CliError::usage(format!(
                "no error code `{asked}`: codes are {} to {} (`railvib explain` lists them)",
                Code::ALL[0],
                Code::ALL[Code::ALL.len() - 1]
            ))
        })?;
        print(code.explanation())
    }
}
