//! Reading the files that `extends` names: from the file system (the CLI, the runtime, the
//! macro) or from memory (tests, the fuzz target).

use std::collections::HashMap;
use std::path::{Component, Path, PathBuf};

use crate::read::{read_text, read_text_at_most, ReadError};

/// Reads the base files of a model.
pub trait Loader {
    /// The text of the file shown as `name` (already joined with the including file's
    /// directory by [`joined`]), or why it cannot be read.
    fn load(&mut self, name: &str) -> Result<String, ReadError>;

    /// The text of a data file a model names (a modal body's), at most `limit` bytes.
    fn load_data(&mut self, name: &str, limit: usize) -> Result<String, ReadError> {
        let text = self.load(name)?;
        if text.len() > limit {
            return Err(ReadError::TooLarge {
                size: text.len() as u64,
                limit,
            });
        }
        Ok(text)
    }
}

/// The name of the file `path` (as written in `extends`) names from the file shown as `from`:
/// relative to `from`'s directory, `.` and `dir/..` removed.
pub fn joined(from: &str, path: &str) -> String {
    let dir = Path::new(from).parent().unwrap_or(Path::new(""));
    let mut out = PathBuf::new();
    for c in dir.join(path).components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir
                if matches!(out.components().next_back(), Some(Component::Normal(_))) =>
            {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out.to_string_lossy().into_owned()
}

/// Files read under a root directory, as [`read_text`] reads them (regular files within the
/// size limit); remembers every path read (for `include_str!`).
#[derive(Debug, Clone, Default)]
pub struct FsLoader {
    root: PathBuf,
    read: Vec<PathBuf>,
}

impl FsLoader {
    /// Names are relative to `root` (the empty path: the working directory).
    pub fn new(root: impl Into<PathBuf>) -> Self {
        FsLoader {
            root: root.into(),
            read: Vec::new(),
        }
    }

    /// Every file read so far, as opened (under the root).
    pub fn read(&self) -> &[PathBuf] {
        &self.read
    }
}

impl Loader for FsLoader {
    fn load(&mut self, name: &str) -> Result<String, ReadError> {
        let path = self.root.join(name);
        let text = read_text(&path)?;
        self.read.push(path);
        Ok(text)
    }

    fn load_data(&mut self, name: &str, limit: usize) -> Result<String, ReadError> {
        let path = self.root.join(name);
        let text = read_text_at_most(&path, limit)?;
        self.read.push(path);
        Ok(text)
    }
}

/// Files held in memory by name.
#[derive(Debug, Clone, Default)]
pub struct MemoryLoader {
    files: HashMap<String, String>,
}

impl MemoryLoader {
    /// The files `(name, text)`.
    pub fn new<'a>(files: impl IntoIterator<Item = (&'a str, &'a str)>) -> Self {
        MemoryLoader {
            files: files
                .into_iter()
                .map(|(n, t)| (n.to_string(), t.to_string()))
                .collect(),
        }
    }
}

impl Loader for MemoryLoader {
    fn load(&mut self, name: &str) -> Result<String, ReadError> {
        self.files.get(name).cloned().ok_or(ReadError::NotFound)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_join_from_the_including_file() {
        assert_eq!(joined("models/flexible.rv", "rigid.rv"), "models/rigid.rv");
        assert_eq!(joined("a/b/c.rv", "../d.rv"), "a/d.rv");
        assert_eq!(joined("c.rv", "./d.rv"), "d.rv");
        assert_eq!(joined("c.rv", "../d.rv"), "../d.rv");
    }
}
