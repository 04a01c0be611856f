//! The `railvib` binary: parses the command line, runs it, maps errors to exit statuses.

use clap::Parser;

fn main() {
    let cli = match railvib::cli::Cli::try_parse() {
        Ok(cli) => cli,
        // Usage errors exit 2 (help and version 0), with clap's message naming what is allowed.
        Err(e) => e.exit(),
    };
    railvib::output::install_interrupt_handler();
    if let Err(e) = railvib::cli::run(cli) {
        if e.rendered() {
            eprintln!("{e}");
        } else {
            eprintln!("error: {e}");
        }
        std::process::exit(e.code());
    }
}
