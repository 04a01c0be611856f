//! Source files and the offsets that name them. Every file read, and every instance of an
//! assembly, owns a range of one offset space (as in rustc's source map), so that a [`Span`]
//! alone says which file it is in and through which chain of instances it was reached.

use crate::diagnostic::{line_col, Span};

/// A file read: its name as shown in messages and its text.
#[derive(Debug, Clone)]
pub struct SourceFile {
    /// The name used in messages (as the user gave it, joined with `extends` paths).
    pub name: String,
    /// The contents.
    pub text: String,
}

/// One step of a chain of instantiation: `use ASSEMBLY INSTANCE(..)` at `at`.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// The instance's full dotted name (`train.car3.front`).
    pub instance: String,
    /// The assembly instantiated.
    pub assembly: String,
    /// The `use` that made it.
    pub at: Span,
}

#[derive(Debug, Clone)]
struct Region {
    start: usize,
    len: usize,
    file: usize,
    offset: usize,
    /// Outermost first.
    chain: Vec<Frame>,
}

/// Where an offset is: a file, the offset within it, and the instances it was reached by.
#[derive(Debug, Clone, Copy)]
pub struct Location<'m> {
    /// The file.
    pub file: &'m SourceFile,
    /// Byte offset within the file's text.
    pub offset: usize,
    /// The chain of instances, outermost first (empty outside assemblies).
    pub chain: &'m [Frame],
}

/// The files of one model and the regions of the offset space they and their instances own.
#[derive(Debug, Clone, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
    regions: Vec<Region>,
    next: usize,
}

impl SourceMap {
    /// A map of one file, at offset 0.
    pub fn single(name: &str, text: &str) -> Self {
        let mut map = SourceMap::default();
        map.add_file(name, text);
        map
    }

    /// Adds a file; returns the offset of its first byte.
    pub fn add_file(&mut self, name: &str, text: &str) -> usize {
        let file = self.files.len();
        self.files.push(SourceFile {
            name: name.to_string(),
            text: text.to_string(),
        });
        self.region(text.len(), file, 0, Vec::new())
    }

    /// A new region holding a copy of `definition` for an instance (`frame`); returns the
    /// amount to add to a span of the definition to place it in the copy.
    pub fn instantiate(&mut self, definition: Span, frame: Frame) -> usize {
        let (file, offset) = match self.find(definition.start) {
            Some(r) => (r.file, r.offset + (definition.start - r.start)),
            None => (0, 0),
        };
        let mut chain = self
            .find(frame.at.start)
            .map_or_else(Vec::new, |r| r.chain.clone());
        chain.push(frame);
        let start = self.region(definition.end - definition.start, file, offset, chain);
        start - definition.start
    }

    fn region(&mut self, len: usize, file: usize, offset: usize, chain: Vec<Frame>) -> usize {
        let start = self.next;
        self.regions.push(Region {
            start,
            len,
            file,
            offset,
            chain,
        });
        // One past the end stays inside, for spans at the end of a file.
        self.next = start + len + 1;
        start
    }

    fn find(&self, at: usize) -> Option<&Region> {
        let i = self.regions.partition_point(|r| r.start <= at);
        self.regions[..i].last().filter(|r| at <= r.start + r.len)
    }

    /// Where `at` is; an offset outside every region is the start of the first file.
    pub fn locate(&self, at: usize) -> Option<Location<'_>> {
        let r = self.find(at).or_else(|| self.regions.first())?;
        Some(Location {
            file: &self.files[r.file],
            offset: (r.offset + at.saturating_sub(r.start)).min(self.files[r.file].text.len()),
            chain: &r.chain,
        })
    }

    /// `file:line:col` of an offset.
    pub fn position(&self, at: usize) -> String {
        match self.locate(at) {
            Some(l) => {
                let (line, col) = line_col(&l.file.text, l.offset);
                format!("{}:{line}:{col}", l.file.name)
            }
            None => "?".to_string(),
        }
    }

    /// Whether two offsets are in one file and reached by the same instances.
    pub fn same_place(&self, a: usize, b: usize) -> bool {
        match (self.find(a), self.find(b)) {
            (Some(x), Some(y)) => x.file == y.file && x.chain == y.chain,
            _ => false,
        }
    }

    /// 1-based line of an offset within its file.
    pub fn line(&self, at: usize) -> usize {
        self.locate(at)
            .map_or(1, |l| line_col(&l.file.text, l.offset).0)
    }

    /// The files, the first being the one checked.
    pub fn files(&self) -> &[SourceFile] {
        &self.files
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn files_and_instances_map_back_to_their_text() {
        let mut map = SourceMap::single("a.rv", "abc\ndef\n");
        let b = map.add_file("b.rv", "xyz\nassembly q { w }\n");
        assert_eq!(map.position(5), "a.rv:2:2");
        assert_eq!(map.position(b + 4), "b.rv:2:1");
        let def = Span::new(b + 4, b + 20);
        let frame = Frame {
            instance: "one".into(),
            assembly: "q".into(),
            at: Span::new(1, 2),
        };
        let shift = map.instantiate(def, frame.clone());
        let at = b + 17 + shift;
        let l = map.locate(at).unwrap();
        assert_eq!(l.file.name, "b.rv");
        assert_eq!(&l.file.text[l.offset..l.offset + 1], "w");
        assert_eq!(l.chain, &[frame]);
        assert!(!map.same_place(b + 17, at));
    }
}
