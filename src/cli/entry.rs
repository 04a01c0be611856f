//! The whole program: parses a command line, runs it, reports errors and gives the exit
//! status.

use std::ffi::OsString;
use std::io::IsTerminal;

use clap::Parser;

use super::{error::CliError, run, spec, Cli};

/// Runs the command line `args` (the program's name first) and returns its exit status: 0,
/// 2 for a usage error, 1 for a failed analysis or an invalid model. Asked for
/// `--format json`, errors are also written as JSON on standard output.
pub fn main<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let args: Vec<OsString> = args.into_iter().map(Into::into).collect();
    let json = wants_json(args.iter().skip(1));
    let cli = match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        // Usage errors exit 2 (help and version 0), with clap's message naming what is allowed.
        Err(e) => {
            if json && e.use_stderr() {
                let message = e.render().to_string();
                let doc = serde_json::json!({"error": {"message": message.trim_end(),
                    "exit_status": 2, "kind": "usage"}});
                println!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
            }
            let _ = e.print();
            return e.exit_code();
        }
    };
    crate::output::install_interrupt_handler();
    match run(cli) {
        Ok(()) => {
            for note in spec::take_notes() {
                eprintln!("note: {note}");
            }
            0
        }
        Err(e) => {
            report(&e, json);
            e.code()
        }
    }
}

/// Writes a failed command's error on standard error (a model's diagnostics rendered) and,
/// asked for JSON, on standard output as JSON for the program reading it.
fn report(e: &CliError, json: bool) {
    if matches!(e, CliError::Reported) {
        return;
    }
    match e.diagnostics() {
        Some(d) => {
            let style = model_frontend::Style::for_terminal(std::io::stderr().is_terminal());
            eprintln!("{}", d.render_all(style));
        }
        None => eprintln!("error: {e}"),
    }
    if json {
        let mut doc = serde_json::json!({"error": {"message": e.to_string(),
            "exit_status": e.code(), "kind": if e.code() == 2 { "usage" } else { "failure" }}});
        if let Some(d) = e.diagnostics() {
            doc["error"]["diagnostics"] = crate::json::diagnostics(d);
        }
        println!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
    }
}

/// Whether the command line asks for `--format json`.
fn wants_json<'a>(args: impl Iterator<Item = &'a OsString>) -> bool {
    let args: Vec<&OsString> = args.collect();
    args.iter().any(|a| *a == "--format=json")
        || args
            .windows(2)
            .any(|w| w[0] == "--format" && w[1] == "json")
}
