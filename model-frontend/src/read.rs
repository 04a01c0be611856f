//! Reading a vehicle file from disk, bounded before the work: only a regular file is read (a
//! directory, FIFO, device or socket is refused, by what it is, before it is opened for
//! reading), and at most [`MAX_FILE_BYTES`] + 1 bytes of it.

use std::fmt;
use std::fs::{File, FileType, Metadata};
use std::io::Read;
use std::path::Path;

use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Diagnostics, Span};
use crate::MAX_FILE_BYTES;

/// Why a file cannot be read.
#[derive(Debug)]
pub enum ReadError {
    /// Nothing is at the path.
    NotFound,
    /// Something other than a regular file is: what (`a directory`, `a FIFO`, ..).
    NotAFile(&'static str),
    /// The file is larger than the limit ([`MAX_FILE_BYTES`] for vehicle files).
    TooLarge {
        /// Its size (at least the limit + 1).
        size: u64,
        /// The limit (bytes).
        limit: usize,
    },
    /// The file is not UTF-8: the first bad byte and its offset.
    InvalidUtf8 {
        /// The byte.
        byte: u8,
        /// Its offset in the file.
        offset: usize,
    },
    /// Another I/O error (permissions, ..).
    Io(std::io::Error),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::NotFound => write!(f, "no such file"),
            ReadError::NotAFile(kind) => write!(f, "it is {kind}, not a regular file"),
            ReadError::TooLarge { size, limit } => {
                write!(f, "the file is {size} bytes, over the limit of {limit}")
            }
            ReadError::InvalidUtf8 { byte, offset } => {
                write!(f, "invalid UTF-8 (byte 0x{byte:02X} at offset {offset})")
            }
            ReadError::Io(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ReadError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ReadError::Io(e) => Some(e),
            _ => None,
        }
    }
}

impl From<std::io::Error> for ReadError {
    fn from(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::NotFound {
            ReadError::NotFound
        } else {
            ReadError::Io(e)
        }
    }
}

impl ReadError {
    /// The error as a diagnostic of the file `name` when it is about the file's contents (too
    /// large: E0012 at its start); `None` when the file could not be read at all.
    pub fn diagnostics(&self, name: &str) -> Option<Diagnostics> {
        match self {
            ReadError::TooLarge { size, .. } => Some(Diagnostics::single(
                name,
                "",
                vec![too_large(Span::new(0, 0), *size)],
            )),
            _ => None,
        }
    }
}

/// The diagnostic of a vehicle file of `size` bytes, over the limit, at `span`.
pub(crate) fn too_large(span: Span, size: u64) -> Diagnostic {
    Diagnostic::error(
        Code::LimitExceeded,
        span,
        format!("the file is {size} bytes; vehicle files may be at most {MAX_FILE_BYTES}"),
    )
    .with_help("a vehicle file is a few kilobytes: is this the right file?")
}

/// The bytes of the regular file at `path`, at most [`MAX_FILE_BYTES`].
pub fn read_file(path: &Path) -> Result<Vec<u8>, ReadError> {
    read_file_at_most(path, MAX_FILE_BYTES)
}

/// The bytes of the regular file at `path`, at most `limit`; never more than `limit + 1`
/// are read.
pub fn read_file_at_most(path: &Path, limit: usize) -> Result<Vec<u8>, ReadError> {
    regular(&std::fs::metadata(path)?, limit)?;
    let file = open(path)?;
    // The file opened is the one checked (not one put in its place since).
    let size = regular(&file.metadata()?, limit)?;
    // Sized once (a large modal file is read without copies); a file that grew since is
    // still cut at the limit.
    let mut bytes = Vec::with_capacity(usize::try_from(size).map_or(limit, |s| s.min(limit)) + 1);
    file.take(limit as u64 + 1).read_to_end(&mut bytes)?;
    if bytes.len() > limit {
        let size = size.max(bytes.len() as u64);
        return Err(ReadError::TooLarge { size, limit });
    }
    Ok(bytes)
}

/// The text of the regular file at `path`: [`read_file`], decoded as UTF-8.
pub fn read_text(path: &Path) -> Result<String, ReadError> {
    read_text_at_most(path, MAX_FILE_BYTES)
}

/// The text of the regular file at `path`, at most `limit` bytes, decoded as UTF-8.
pub fn read_text_at_most(path: &Path, limit: usize) -> Result<String, ReadError> {
    String::from_utf8(read_file_at_most(path, limit)?).map_err(|e| {
        let offset = e.utf8_error().valid_up_to();
        ReadError::InvalidUtf8 {
            byte: e.as_bytes()[offset],
            offset,
        }
    })
}

/// Opens for reading without blocking (a FIFO put in place of the file would block).
fn open(path: &Path) -> std::io::Result<File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::custom_flags(&mut options, libc::O_NONBLOCK);
    options.open(path)
}

/// The size of a regular file within the limit, or why it is refused.
fn regular(meta: &Metadata, limit: usize) -> Result<u64, ReadError> {
    if !meta.is_file() {
        return Err(ReadError::NotAFile(kind(meta.file_type())));
    }
    if meta.len() > limit as u64 {
        let size = meta.len();
        return Err(ReadError::TooLarge { size, limit });
    }
    Ok(meta.len())
}

/// What a file that is not a regular file is.
fn kind(t: FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else {
        "a special file"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir() -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("railvib-read-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn only_regular_files_within_the_limit_are_read() {
        let d = dir();
        let at = d.join("limit.rv");
        std::fs::write(&at, vec![b'#'; MAX_FILE_BYTES]).unwrap();
        assert_eq!(read_file(&at).unwrap().len(), MAX_FILE_BYTES);
        let past = d.join("past.rv");
        std::fs::write(&past, vec![b'#'; MAX_FILE_BYTES + 1]).unwrap();
        let e = read_file(&past).unwrap_err();
        assert!(matches!(e, ReadError::TooLarge { size, .. } if size == MAX_FILE_BYTES as u64 + 1));
        assert!(e.diagnostics("past.rv").is_some());
        assert!(matches!(
            read_file(&d),
            Err(ReadError::NotAFile("a directory"))
        ));
        assert!(matches!(
            read_file(&d.join("missing.rv")),
            Err(ReadError::NotFound)
        ));
        #[cfg(unix)]
        assert!(matches!(
            read_file(Path::new("/dev/zero")),
            Err(ReadError::NotAFile("a character device"))
        ));
        std::fs::write(&at, b"ok \xE4").unwrap();
        let e = read_text(&at).unwrap_err();
        assert_eq!(e.to_string(), "invalid UTF-8 (byte 0xE4 at offset 3)");
        std::fs::remove_dir_all(&d).unwrap();
    }
}
