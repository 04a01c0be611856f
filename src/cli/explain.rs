//! `railvib explain`: what an error or warning code of the DSL means, with an erroneous
//! example and its correction (as `rustc --explain`), or the list of codes; the text is the
//! library's ([`crate::request::explain`]), which Python's `railvib.explain` returns too.

use clap::Args;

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
        print(&crate::request::explain(self.code.as_deref())?)
    }
}
