//! `railvib completions SHELL` and `railvib man`: the shell's completion script and the
//! manual page (roff), both generated from the command line's own definition.

use clap::{Args, CommandFactory};

use super::error::CliError;
use super::loaded::print;
use super::Cli;

/// `railvib completions SHELL`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell.
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

impl CompletionsArgs {
    /// Prints the completion script (e.g. `railvib completions bash > /etc/bash_completion.d/railvib`).
    pub fn run(&self) -> Result<(), CliError> {
        let mut out = Vec::new();
        clap_complete::generate(self.shell, &mut Cli::command(), "railvib", &mut out);
        print(&String::from_utf8_lossy(&out))
    }
}

/// Prints the manual page in roff (`railvib man > railvib.1; man ./railvib.1`).
pub fn man() -> Result<(), CliError> {
    let mut out = Vec::new();
    clap_mangen::Man::new(Cli::command())
        .render(&mut out)
        .map_err(|e| CliError::failure(format!("the manual page: {e}")))?;
    print(&String::from_utf8_lossy(&out))
}
