//! The documentation against the program: every `railvib` command in a `sh` block of the
//! README and of `docs/` runs and succeeds, and `docs/cli-reference.md` is what the program's
//! own `--help` says (regenerate it with `RAILVIB_UPDATE_DOCS=1 cargo test --test docs`).

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The lines of the `sh` blocks of `text` that run `railvib`, without trailing comments.
fn commands(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        if line.starts_with("```") {
            inside = line.trim() == "```sh";
            continue;
        }
        if inside && line.starts_with("railvib ") {
            let command = line.split(" # ").next().unwrap_or(line).trim();
            out.push(command.to_string());
        }
    }
    out
}

/// `text` split into words, `"..."` kept together.
fn words(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let mut quoted = false;
    for c in text.chars() {
        match c {
            '"' => quoted = !quoted,
            ' ' if !quoted => {
                if !word.is_empty() {
                    out.push(std::mem::take(&mut word));
                }
            }
            c => word.push(c),
        }
    }
    if !word.is_empty() {
        out.push(word);
    }
    out
}

#[test]
fn every_documented_command_runs() {
    // In a scratch directory that sees the repository's examples and models, so the figures
    // the commands write land there.
    let dir = std::env::temp_dir().join(format!("railvib-docs-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for sub in ["examples", "models"] {
        std::os::unix::fs::symlink(root().join(sub), dir.join(sub)).unwrap();
    }
    let mut files = vec![root().join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    files.extend(docs);
    let mut ran = 0;
    for file in &files {
        for command in commands(&std::fs::read_to_string(file).unwrap()) {
            let args = words(&command);
            let out = std::process::Command::new(env!("CARGO_BIN_EXE_railvib"))
                .args(&args[1..])
                .current_dir(&dir)
                .output()
                .unwrap();
            assert!(
                out.status.success(),
                "{}: `{command}`: {}",
                file.display(),
                String::from_utf8_lossy(&out.stderr)
            );
            ran += 1;
        }
    }
    assert!(ran >= 10, "{ran} commands");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The reference: each command's `--help`, in the order `railvib --help` lists them.
fn reference() -> String {
    let help = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_railvib"))
            .args(args)
            .output()
            .unwrap();
        String::from_utf8(out.stdout).unwrap()
    };
    let top = help(&["--help"]);
    let mut t = String::from(
        "# The command line's reference\n\nGenerated from the program's own definition \
         (`RAILVIB_UPDATE_DOCS=1 cargo test --test docs` regenerates it; a test checks it is \
         current). [The command line](cli.md) explains the commands and their outputs.\n\n\
         ## railvib\n\n```text\n",
    );
    t.push_str(top.trim_end());
    t.push_str("\n```\n");
    let listed = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help");
    for command in listed {
        t.push_str(&format!("\n## railvib {command}\n\n```text\n"));
        t.push_str(help(&[command, "--help"]).trim_end());
        t.push_str("\n```\n");
    }
    t
}

#[test]
fn the_cli_reference_is_the_program_s_help() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/cli-reference.md");
    let want = reference();
    if std::env::var_os("RAILVIB_UPDATE_DOCS").is_some() {
        std::fs::write(&path, &want).unwrap();
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "docs/cli-reference.md is not the program's help: RAILVIB_UPDATE_DOCS=1 cargo test \
         --test docs"
    );
}
