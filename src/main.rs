//! The `railvib` binary: parses the command line, runs it, maps errors to exit statuses.

mod cli;

use clap::Parser;

fn main() {
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        // Usage errors exit 2 (help and version 0), with clap's message naming what is allowed.
        Err(e) => e.exit(),
    };
    railvib::output::install_interrupt_handler();
    if let Err(e) = cli::run(cli) {
        use std::io::IsTerminal;
        match (&e, e.diagnostics()) {
            (cli::error::CliError::Reported, _) => {}
            (_, Some(d)) => {
                let style = model_frontend::Style::for_terminal(std::io::stderr().is_terminal());
                eprintln!("{}", d.render_all(style));
            }
            _ => eprintln!("error: {e}"),
        }
        std::process::exit(e.code());
    }
}
