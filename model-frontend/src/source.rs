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

/// A range of the offset space: a file's text or an instance's copy of a definition. An
/// instance's region holds its own frame and the region of its `use` (so that the chain of
/// instances is a walk up, and making a region costs no more than its frame).
#[derive(Debug, Clone)]
struct Region {
    start: usize,
    len: usize,
    file: usize,
    offset: usize,
    /// The instance this region is (none for a file).
    frame: Option<Frame>,
    /// The region of the `use` that made this instance.
    parent: Option<usize>,
}

/// Where an offset is: a file, the offset within it, and the instances it was reached by.
#[derive(Debug, Clone)]
pub struct Location<'m> {
    /// The file.
    pub file: &'m SourceFile,
    /// Byte offset within the file's text.
    pub offset: usize,
    /// The chain of instances, outermost first (empty outside assemblies).
    pub chain: Vec<&'m Frame>,
}

/// The files of one model and the regions of the offset space they and their instances own.
#[derive(Debug, Clone, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
    /// The offset of each file's own region.
    file_starts: Vec<usize>,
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
        let start = self.region(text.len(), file, 0, None, None);
        self.file_starts.push(start);
        start
    }

    /// A new region holding a copy of `definition` for an instance (`frame`); returns the
    /// amount to add to a span of the definition to place it in the copy.
    pub fn instantiate(&mut self, definition: Span, frame: Frame) -> usize {
        let (file, offset) = match self.find(definition.start) {
            Some(r) => (r.file, r.offset + (definition.start - r.start)),
            None => (0, 0),
        };
        let parent = self
            .index(frame.at.start)
            .filter(|&i| self.regions[i].frame.is_some());
        let len = definition.end - definition.start;
        let start = self.region(len, file, offset, Some(frame), parent);
        start - definition.start
    }

    fn region(
        &mut self,
        len: usize,
        file: usize,
        offset: usize,
        frame: Option<Frame>,
        parent: Option<usize>,
    ) -> usize {
        let start = self.next;
        self.regions.push(Region {
            start,
            len,
            file,
            offset,
            frame,
            parent,
        });
        // One past the end stays inside, for spans at the end of a file.
        self.next = start + len + 1;
        start
    }

    fn index(&self, at: usize) -> Option<usize> {
        let i = self.regions.partition_point(|r| r.start <= at);
        i.checked_sub(1)
            .filter(|&i| at <= self.regions[i].start + self.regions[i].len)
    }

    fn find(&self, at: usize) -> Option<&Region> {
        self.index(at).map(|i| &self.regions[i])
    }

    /// The frames of the instances a region was reached by, outermost first.
    fn chain(&self, region: Option<usize>) -> Vec<&Frame> {
        let mut chain = Vec::new();
        let mut at = region;
        while let Some(r) = at.map(|i| &self.regions[i]) {
            chain.extend(&r.frame);
            at = r.parent;
        }
        chain.reverse();
        chain
    }

    /// Where `at` is; an offset outside every region is the start of the first file.
    pub fn locate(&self, at: usize) -> Option<Location<'_>> {
        let i = self.index(at).or((!self.regions.is_empty()).then_some(0))?;
        let r = &self.regions[i];
        Some(Location {
            file: &self.files[r.file],
            offset: (r.offset + at.saturating_sub(r.start)).min(self.files[r.file].text.len()),
            chain: self.chain(Some(i)),
        })
    }

    /// The offset of the text at `at` in its file's own region: in an instance's copy of a
    /// definition, the definition's.
    pub fn unshifted(&self, at: usize) -> usize {
        match self.find(at) {
            Some(r) if r.frame.is_some() => self.file_starts[r.file] + r.offset + (at - r.start),
            _ => at,
        }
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
        match (self.index(a), self.index(b)) {
            (Some(x), Some(y)) => {
                self.regions[x].file == self.regions[y].file
                    && self.chain(Some(x)) == self.chain(Some(y))
            }
            _ => false,
        }
    }

    /// The index in [`SourceMap::files`] of the file an offset is in. A file's base (the file
    /// it `extends`) is read after it, so has a greater index.
    pub fn file_index(&self, at: usize) -> Option<usize> {
        self.find(at).map(|r| r.file)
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
        assert_eq!(l.chain, vec![&frame]);
        assert_eq!(
            (map.file_index(5), map.file_index(b + 4), map.file_index(at)),
            (Some(0), Some(1), Some(1))
        );
        assert!(!map.same_place(b + 17, at));
        assert_eq!(map.unshifted(at), b + 17);
        assert_eq!(map.unshifted(5), 5);
    }
}
