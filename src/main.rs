//! The `railvib` binary: parses the command line, runs it, maps errors to exit statuses.

mod cli;

use clap::Parser;

fn main() {
    let json = wants_json(std::env::args().skip(1));
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        // Usage errors exit 2 (help and version 0), with clap's message naming what is allowed;
        // asked for JSON, also as JSON on standard output.
        Err(e) => {
            if json && e.use_stderr() {
                let message = e.render().to_string();
                let doc = serde_json::json!({"error": {"message": message.trim_end(),
                    "exit_status": 2, "kind": "usage"}});
                println!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
            }
            e.exit()
        }
    };
    railvib::output::install_interrupt_handler();
    let result = cli::run(cli);
    if result.is_ok() {
        for note in cli::spec::take_notes() {
            eprintln!("note: {note}");
        }
    }
    if let Err(e) = result {
        use std::io::IsTerminal;
        match (&e, e.diagnostics()) {
            (cli::error::CliError::Reported, _) => {}
            (_, Some(d)) => {
                let style = model_frontend::Style::for_terminal(std::io::stderr().is_terminal());
                eprintln!("{}", d.render_all(style));
            }
            _ => eprintln!("error: {e}"),
        }
        // Asked for JSON: the error as JSON on standard output too, for the program reading it.
        if json && !matches!(e, cli::error::CliError::Reported) {
            let mut doc = serde_json::json!({"error": {"message": e.to_string(),
                "exit_status": e.code(), "kind": if e.code() == 2 { "usage" } else { "failure" }}});
            if let Some(d) = e.diagnostics() {
                doc["error"]["diagnostics"] = railvib::json::diagnostics(d);
            }
            println!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
        }
        std::process::exit(e.code());
    }
}

/// Whether the command line asks for `--format json`.
fn wants_json(args: impl Iterator<Item = String>) -> bool {
    let args: Vec<String> = args.collect();
    args.iter().any(|a| a == "--format=json")
        || args
            .windows(2)
            .any(|w| w[0] == "--format" && w[1] == "json")
}
