//! README.md's "Compiling a vehicle into your own crate" against `examples/user_crate/`, the
//! crate that does it. It is a workspace member, so `cargo test --workspace` builds it and runs
//! its own test (the compiled vehicle against the same file loaded at run time); this one
//! checks that the README shows what the crate does:
//!
//! - the README's `[dependencies]` block is the crate's whole `[dependencies]` table, line for
//!   line, and the crate has no other dependency table. The README's paths are written for a
//!   crate beside a checkout named `railvib` (`../railvib/model-macro`); the example crate is
//!   two levels below the repository's root, so the rule is: the README's `../railvib/` is
//!   the crate's `../../`, and nothing else may differ. Each path then names a crate here.
//! - every line of code of the README's Rust block, comments dropped, is in the crate's
//!   `src/lib.rs`, compared without whitespace and trailing commas so that rustfmt's line
//!   breaks do not matter;
//! - the file the `vehicle!` line names is there, the same as `examples/first.rv`;
//! - the size the README's comment gives (`FixedSystem<2, 2, 2>`) is a type the crate's test
//!   annotates, so the compiler checks it.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn crate_dir() -> PathBuf {
    root().join("examples/user_crate")
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The README's prefix for this repository's crates, and the example crate's.
const README_PREFIX: &str = "\"../railvib/";
const CRATE_PREFIX: &str = "\"../../";

/// The body of the fenced block opened by `fence` in the README's section `heading`.
fn block(readme: &str, heading: &str, fence: &str) -> Vec<String> {
    let section = readme
        .split("\n## ")
        .find(|s| s.starts_with(heading))
        .unwrap_or_else(|| panic!("README has no section `{heading}`"));
    let mut lines = section.lines().skip_while(|l| l.trim() != fence).skip(1);
    let body: Vec<String> = lines
        .by_ref()
        .take_while(|l| !l.starts_with("```"))
        .map(str::to_string)
        .collect();
    assert!(!body.is_empty(), "no ```{fence} block in `{heading}`");
    body
}

const SECTION: &str = "Compiling a vehicle into your own crate";

/// The lines of `toml`'s table `[name]`, blank lines and comments left out.
fn table(toml: &str, name: &str) -> Vec<String> {
    let header = format!("[{name}]");
    toml.lines()
        .map(str::trim)
        .skip_while(|l| *l != header)
        .skip(1)
        .take_while(|l| !l.starts_with('['))
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(str::to_string)
        .collect()
}

/// `code` without its `//` comments, its whitespace and the trailing commas rustfmt adds
/// when it breaks a call's arguments over lines.
fn squeezed(code: &str) -> String {
    let bare: String = code
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .flat_map(str::chars)
        .filter(|c| !c.is_whitespace())
        .collect();
    bare.replace(",)", ")")
        .replace(",]", "]")
        .replace(",}", "}")
}

#[test]
fn the_readme_dependencies_are_the_crates() {
    let readme = read(&root().join("README.md"));
    let manifest = read(&crate_dir().join("Cargo.toml"));
    let shown = block(&readme, SECTION, "```toml");
    assert_eq!(shown.first().map(String::as_str), Some("[dependencies]"));
    let expected: Vec<String> = shown[1..]
        .iter()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            assert!(
                l.contains(README_PREFIX),
                "README line `{l}` has no `../railvib/` path"
            );
            l.trim().replace(README_PREFIX, CRATE_PREFIX)
        })
        .collect();
    assert_eq!(expected.len(), 2, "{expected:?}");
    assert_eq!(table(&manifest, "dependencies"), expected);
    for line in manifest.lines().map(str::trim) {
        let header = line.starts_with('[') && line.contains("dependencies");
        assert!(
            !header || line == "[dependencies]",
            "another dependency table: {line}"
        );
    }
    // Each path, from the crate's directory, is a crate of this repository.
    for line in &expected {
        let path = line.split('"').nth(1).unwrap();
        let manifest = crate_dir().join(path).join("Cargo.toml");
        let name = line.split_whitespace().next().unwrap();
        assert!(
            read(&manifest).contains(&format!("name = \"{name}\"")),
            "{} is not `{name}`",
            manifest.display()
        );
    }
}

#[test]
fn the_readme_code_is_the_crates() {
    let readme = read(&root().join("README.md"));
    let source = squeezed(&read(&crate_dir().join("src/lib.rs")));
    let shown = block(&readme, SECTION, "```rust,ignore");
    let mut checked = 0;
    for line in &shown {
        let code = squeezed(line);
        if code.is_empty() {
            continue;
        }
        assert!(
            source.contains(&code),
            "README's `{line}` is not in src/lib.rs"
        );
        checked += 1;
    }
    for needed in ["vehicle!(", "::assemble(&p)", "Prepared::new(", ".rms("] {
        assert!(
            shown.iter().any(|l| l.contains(needed)),
            "the README's block lost `{needed}`"
        );
    }
    assert!(checked >= 6, "{checked} lines");
    // The file the macro reads is the README's `examples/first.rv`.
    let call = shown.iter().find(|l| l.contains("vehicle!(")).unwrap();
    let file = call.split('"').nth(1).unwrap();
    assert_eq!(
        read(&crate_dir().join(file)),
        read(&root().join("examples/first.rv")),
        "examples/user_crate/{file} differs from examples/first.rv"
    );
    // The size in the README's comment is a type in the crate's test.
    let size = shown
        .iter()
        .find_map(|l| {
            let at = l.find("FixedSystem<")?;
            Some(l[at..=at + l[at..].find('>')?].to_string())
        })
        .expect("the README gives the generated system's size");
    let test = read(&crate_dir().join("tests/compiled_vs_file.rs"));
    assert!(
        test.contains(&format!(": &{size} =")),
        "the crate's test does not annotate `{size}`"
    );
}
