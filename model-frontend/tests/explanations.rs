//! Every code's explanation (`railvib explain CODE`): its heading names the code and its
//! title, its erroneous example (`rv error`, or `rv warning` for a warning's code) raises
//! that code and no other, and its corrected example checks with no error and no warning;
//! the base files the examples extend are blocks of their own.

use model_frontend::{Code, MemoryLoader, Severity};

/// A fenced block of an explanation: its info string and its text.
struct Block {
    info: String,
    text: String,
}

fn blocks(markdown: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut open: Option<Block> = None;
    for line in markdown.lines() {
        match (open.take(), line.strip_prefix("```")) {
            (None, Some(info)) => {
                open = Some(Block {
                    info: info.trim().to_string(),
                    text: String::new(),
                })
            }
            (Some(b), Some(_)) => out.push(b),
            (Some(mut b), None) => {
                b.text.push_str(line);
                b.text.push('\n');
                open = Some(b);
            }
            (None, None) => {}
        }
    }
    assert!(open.is_none(), "an unclosed code block");
    out
}

/// The codes of the errors of `text`, or of its warnings when it checks, with the base files
/// `files`.
fn codes_of(code: Code, text: &str, files: &[(&str, &str)]) -> Vec<(Code, Severity)> {
    let mut loader = MemoryLoader::new(files.iter().copied());
    let file = format!("{}.rv", code.id());
    let found = match model_frontend::check_with(&file, text, &mut loader) {
        Ok(m) => m.warnings.errors,
        Err(d) => d.errors,
    };
    found.iter().map(|e| (e.code, e.severity)).collect()
}

#[test]
fn every_code_has_an_explanation_whose_examples_check() {
    // Neither an invalid byte nor a file beyond the limits can be shown in a short example.
    let without_erroneous_example = [Code::InvalidUtf8, Code::LimitExceeded];
    let mut problems = Vec::new();
    for &code in Code::ALL {
        let text = code.explanation();
        let heading = format!("# {}: {}", code.id(), code.title());
        if text.lines().next() != Some(heading.as_str()) {
            problems.push(format!("{code}: the first line is not `{heading}`"));
        }
        let blocks = blocks(text);
        let files: Vec<(&str, &str)> = blocks
            .iter()
            .filter_map(|b| Some((b.info.strip_prefix("rv file=")?, b.text.as_str())))
            .collect();
        let (mut erroneous, mut corrected) = (0, 0);
        for b in &blocks {
            let found = codes_of(code, &b.text, &files);
            let expected = match code.severity() {
                Severity::Error => "rv error",
                Severity::Warning => "rv warning",
            };
            match b.info.as_str() {
                info if info == expected => {
                    erroneous += 1;
                    if found.is_empty() || found.iter().any(|c| *c != (code, code.severity())) {
                        problems.push(format!("{code}: the erroneous example raises {found:?}"));
                    }
                }
                "rv" => {
                    corrected += 1;
                    if !found.is_empty() {
                        problems.push(format!("{code}: the corrected example raises {found:?}"));
                    }
                }
                info if info.starts_with("rv file=") || info == "text" => {}
                info => problems.push(format!("{code}: a block `{info}`")),
            }
        }
        if corrected == 0 {
            problems.push(format!("{code}: no corrected example"));
        }
        if erroneous == 0 && !without_erroneous_example.contains(&code) {
            problems.push(format!("{code}: no erroneous example"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
