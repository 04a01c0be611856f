//! The corpus of bad vehicle files (`tests/bad_models/`): each fails to compile with the
//! diagnostic its first line expects (`# expect: TEXT`), rendered with file, line, column and
//! caret, and with as many errors as it has mistakes (`# errors: N` on its second line when
//! more than one); the renderings are snapshots. The corpus covers every diagnostic of the
//! compiler and every error code. Its `warnings/` are valid files, each with the one warning
//! its first line expects, and cover every warning.

use std::path::Path;

fn corpus_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_models")
}

fn corpus() -> Vec<(String, String)> {
    corpus_in(&corpus_dir())
}

/// The `.rv` files of `dir` (not of its subdirectories), by name.
fn corpus_in(dir: &Path) -> Vec<(String, String)> {
    let mut files: Vec<(String, String)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "rv"))
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    files.sort();
    files
}

/// What a corpus file's first line, `# expect: TEXT`, says its diagnostic is.
fn expected<'t>(name: &str, text: &'t str) -> &'t str {
    text.lines()
        .next()
        .and_then(|l| l.strip_prefix("# expect: "))
        .unwrap_or_else(|| panic!("{name}: first line must be `# expect: TEXT`"))
}

#[test]
fn every_bad_file_fails_with_its_diagnostic() {
    let mut problems = Vec::new();
    let mut raised = std::collections::BTreeSet::new();
    for (name, text) in corpus() {
        let expect = expected(&name, &text);
        let file = format!("{name}.rv");
        // Base files are read relative to the corpus (`bases/`).
        let mut loader = model_frontend::FsLoader::new(corpus_dir());
        let diagnostics = match model_frontend::check_with(&file, &text, &mut loader) {
            Ok(_) => {
                problems.push(format!("{name} compiled"));
                continue;
            }
            Err(d) => d,
        };
        let rendered = diagnostics.to_string();
        raised.extend(diagnostics.errors.iter().map(|e| e.code));
        // As many errors as the file has mistakes (its second line `# errors: N`, else one):
        // recovery must not cascade.
        let mistakes: usize = text
            .lines()
            .nth(1)
            .and_then(|l| l.strip_prefix("# errors: "))
            .map_or(1, |n| n.trim().parse().expect("a count"));
        if diagnostics.errors.len() != mistakes {
            problems.push(format!(
                "{name}: {} errors for {mistakes} mistakes:\n{rendered}",
                diagnostics.errors.len()
            ));
        }
        // The expected text, the file, line and column, and a caret under the offending text.
        if !(rendered.contains(expect)
            && rendered.contains(&format!("--> {file}:"))
            && rendered.contains('^'))
        {
            problems.push(format!(
                "{name}: expected `{expect}` with a location in\n{rendered}"
            ));
        }
        insta::assert_snapshot!(format!("bad_{name}"), rendered);
    }
    // Every error code is raised by some file, except invalid UTF-8 (the corpus is text; its
    // test is in `tests/cli.rs`).
    for code in &model_frontend::Code::of(model_frontend::Severity::Error).collect::<Vec<_>>() {
        if !raised.contains(code) && *code != model_frontend::Code::InvalidUtf8 {
            problems.push(format!("no corpus file raises {code} ({})", code.title()));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn every_warned_file_checks_with_its_one_warning() {
    use model_frontend::Severity;
    let mut problems = Vec::new();
    let mut raised = std::collections::BTreeSet::new();
    let files = corpus_in(&corpus_dir().join("warnings"));
    for (name, text) in &files {
        let expect = expected(name, text);
        let file = format!("{name}.rv");
        let mut loader = model_frontend::FsLoader::new(corpus_dir().join("warnings"));
        let warnings = match model_frontend::check_with(&file, text, &mut loader) {
            Ok(m) => m.warnings,
            Err(d) => {
                problems.push(format!("{name} does not check:\n{d}"));
                continue;
            }
        };
        let rendered = warnings.to_string();
        raised.extend(warnings.errors.iter().map(|w| w.code));
        let severities: Vec<Severity> = warnings.errors.iter().map(|w| w.severity).collect();
        if severities != [Severity::Warning] {
            problems.push(format!(
                "{name}: {severities:?} for one warning:\n{rendered}"
            ));
        }
        // Each warning is located and says the fix.
        if !(rendered.contains(expect)
            && rendered.contains(&format!("--> {file}:"))
            && rendered.contains('^')
            && rendered.contains("= help: "))
        {
            problems.push(format!(
                "{name}: expected `{expect}`, a location and a help in\n{rendered}"
            ));
        }
        insta::assert_snapshot!(format!("warn_{name}"), rendered);
    }
    for code in model_frontend::Code::of(Severity::Warning) {
        if !raised.contains(&code) {
            problems.push(format!("no corpus file warns {code} ({})", code.title()));
        }
    }
    // A file for every place a warning is raised.
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("model-frontend/src/warnings");
    let mut sites = 0;
    for e in std::fs::read_dir(src).unwrap() {
        let text = std::fs::read_to_string(e.unwrap().path()).unwrap();
        sites += text.matches("Diagnostic::warning(").count();
    }
    assert!(sites >= 6, "{sites}");
    if files.len() < sites {
        problems.push(format!(
            "{} warned files for {sites} warning sites",
            files.len()
        ));
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_corpus_covers_every_diagnostic_of_the_compiler() {
    // Every place the compiler raises an error has a file here: count the raising sites in
    // the compiler's source (the file-size limit, tested below, needs no file).
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("model-frontend/src");
    let mut files: Vec<std::path::PathBuf> = vec![src.join("lexer.rs")];
    for dir in ["parser", "resolve", "compose"] {
        for e in std::fs::read_dir(src.join(dir)).unwrap() {
            files.push(e.unwrap().path());
        }
    }
    let mut sites = 0;
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        sites += text.matches("self.err(").count() + text.matches("Diagnostic::error(").count();
    }
    assert!(files.len() > 8, "{files:?}");
    // `fail` is one site for every "expected X, found Y"; `err` and `declare` are helpers;
    // the depth limit of `extends` needs 33 base files and is tested in
    // `model-frontend/tests/composition.rs` instead.
    let helpers = 3;
    let corpus = corpus().len();
    assert!(
        corpus >= sites - helpers,
        "{corpus} corpus files for {sites} diagnostic sites: add a file for the new one"
    );
}

#[test]
fn huge_files_are_refused_before_parsing() {
    let text = "# padding\n".repeat(200_000);
    let e = model_frontend::check("huge.rv", &text)
        .unwrap_err()
        .to_string();
    assert!(e.contains("at most 1048576"), "{e}");
}

#[test]
fn pathological_expressions_stay_bounded() {
    // Expanding these symbolically would take 1e8 terms (a multinomial power) or 2^200 (a
    // product of binomials); the algebra keeps large products unexpanded instead.
    let power = "(a + b + c + d + e + f)^60".to_string();
    let product = (0..200).map(|_| "(a + b)").collect::<Vec<_>>().join(" * ");
    for mass in [power, product] {
        let text = format!(
            "vehicle p \"pathological\"\nparam a = 1 [] \"a\"\nparam b = 2 [] \"b\"\n\
             param c = 1 [] \"c\"\nparam d = 1 [] \"d\"\nparam e = 1 [] \"e\"\n\
             param f = 1 [] \"f\"\nparam k = 1e4 [N/m] \"k\"\nparam u = 1 [kg] \"unit mass\"\n\
             body car: rigid {{ mass = 1e-40 * u * {mass} bounce z }}\ninput w at 0\n\
             vertical s {{ between car and w at = 0 stiffness = k }}\noutput top on car at 0\n"
        );
        // A hang here would be the regression (the expansion used to be unbounded).
        let model = model_frontend::check("p.rv", &text).expect("compiles");
        let m = model.symbolic.m.get(0, 0).eval(&model.defaults());
        assert!(m.is_finite() && m > 0.0, "{m}");
    }
}
