//! The modal files a model names, read (through the model's [`Loader`], so that the macro
//! tracks them) and parsed before its names are resolved.

use std::collections::HashMap;

use super::{table, uff, Modes};
use crate::ast::{self, BodyKind, Item};
use crate::compose::{joined, Loader};
use crate::source::SourceMap;

/// The largest modal file read (bytes): a Universal File of 100 000 nodes and 50 modes with
/// rotations is about 500 MB.
pub const MAX_MODAL_FILE_BYTES: usize = 512 << 20;

/// Each modal file by name (as joined from the model's directory): its modes, or why it
/// could not be read ("no such file", "line 12: expected ..").
pub type Files = HashMap<String, Result<Modes, String>>;

/// The name a modal body's `file = PATH` written at `at` names.
pub fn name_of(sources: &SourceMap, at: usize, path: &str) -> String {
    match sources.locate(at) {
        Some(l) => joined(&l.file.name, path),
        None => path.to_string(),
    }
}

/// Reads and parses every modal body's file, each once; of a Universal File, only the shapes
/// of the modes some body chooses.
pub fn load(file: &ast::File, sources: &SourceMap, loader: &mut dyn Loader) -> Files {
    let mut wanted: Vec<(String, Vec<&ast::ModeSelection>)> = Vec::new();
    for item in &file.items {
        let Item::Body(b) = item else { continue };
        let Some(f) = b.modal.file.as_ref().filter(|_| b.kind == BodyKind::Modal) else {
            continue;
        };
        let (path, span) = &f.value;
        let name = name_of(sources, span.start, path);
        let selection = b.modal.modes.as_ref().map(|m| &m.value);
        match wanted.iter_mut().find(|(n, _)| *n == name) {
            Some((_, s)) => s.extend(selection),
            None => wanted.push((name, selection.into_iter().collect())),
        }
    }
    let mut files = Files::new();
    for (name, selections) in wanted {
        let keep = |number: i64, hz: f64| {
            selections.iter().any(|s| match s {
                ast::ModeSelection::Listed(list) => list.iter().any(|c| c.number == number),
                ast::ModeSelection::Below(limit, _) => hz < *limit && hz >= super::RIGID_BELOW_HZ,
            })
        };
        let read = loader
            .load_data(&name, MAX_MODAL_FILE_BYTES)
            .map_err(|e| e.to_string())
            .and_then(|text| parse(&name, &text, &keep).map_err(|e| e.to_string()));
        files.insert(name, read);
    }
    files
}

/// The modes of a file's text: a table when its name ends in `.csv` (`.json`: the same
/// table as JSON), a Universal File otherwise (the shapes of the modes `keep(number, Hz)`
/// chooses).
pub fn parse(
    name: &str,
    text: &str,
    keep: &(dyn Fn(i64, f64) -> bool + Sync),
) -> Result<Modes, super::ModalError> {
    let lower = name.to_ascii_lowercase();
    if lower.ends_with(".csv") {
        table::parse(text)
    } else if lower.ends_with(".json") {
        super::json::parse(text)
    } else {
        uff::parse_chosen(text, keep)
    }
}

/// Rewrites every modal body's `file` of `file` (composed from `root` and its bases) to the
/// path from `root`'s directory, so that the flattened text (`railvib expand`), standing for
/// `root`, reads the same files.
pub fn from_root(file: &mut ast::File, sources: &SourceMap, root: &str) {
    let dir = std::path::Path::new(root)
        .parent()
        .unwrap_or(std::path::Path::new(""));
    for item in &mut file.items {
        let Item::Body(b) = item else { continue };
        if let Some(f) = &mut b.modal.file {
            let name = name_of(sources, f.value.1.start, &f.value.0);
            f.value.0 = relative(dir, std::path::Path::new(&name));
        }
    }
}

/// The path of `to` from the directory `from` (both as named from the working directory).
fn relative(from: &std::path::Path, to: &std::path::Path) -> String {
    use std::path::Component;
    if to.is_absolute() {
        return to.to_string_lossy().into_owned();
    }
    let f: Vec<Component> = from.components().collect();
    let t: Vec<Component> = to.components().collect();
    let common = f.iter().zip(&t).take_while(|(a, b)| a == b).count();
    if f[common..]
        .iter()
        .any(|c| !matches!(c, Component::Normal(_)))
    {
        // Up from the working directory: only an absolute path names the file from there.
        return std::env::current_dir()
            .map(|d| d.join(to))
            .unwrap_or_else(|_| to.to_path_buf())
            .to_string_lossy()
            .into_owned();
    }
    let mut out = std::path::PathBuf::new();
    for _ in common..f.len() {
        out.push("..");
    }
    for c in &t[common..] {
        out.push(c);
    }
    out.to_string_lossy().into_owned()
}

#[cfg(test)]
mod tests {
    use super::relative;
    use std::path::Path;

    #[test]
    fn paths_from_the_root_file() {
        let r = |from: &str, to: &str| relative(Path::new(from), Path::new(to));
        assert_eq!(r("examples/fe", "examples/fe/car.unv"), "car.unv");
        assert_eq!(r("examples/fe", "models/car.unv"), "../../models/car.unv");
        assert_eq!(r("", "models/car.unv"), "models/car.unv");
        assert_eq!(r("../x", "../x/car.unv"), "car.unv");
        assert!(Path::new(&r("../x", "car.unv")).is_absolute());
    }
}
