//! Where results go, never damaging what is there. A regular file (or a new one) is replaced
//! atomically: a temporary file beside it, then a rename; through a symbolic link the link's
//! final target is replaced and the link stays. A FIFO or a character device (`/dev/null`) is
//! written directly, neither truncated nor replaced; a directory, a block device or a socket
//! is refused. Every error names the path. An interrupted run leaves no temporary and says
//! what it wrote ([`install_interrupt_handler`]).

mod interrupt;
mod number;
mod set;

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

pub use interrupt::install_interrupt_handler;
pub use number::{sig, Sig, SIGNIFICANT};
pub use set::write_set;

/// How long a FIFO with no reader is waited for before giving up.
pub const FIFO_READER_WAIT: Duration = Duration::from_secs(5);

/// An output that could not be written, naming it.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// Reading, writing or renaming failed.
    #[error("cannot write `{}`: {source}", .path.display())]
    Io {
        /// The path, as given.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The path is a directory.
    #[error("cannot write `{}`: it is a directory", .path.display())]
    Directory {
        /// The path, as given.
        path: PathBuf,
    },
    /// The path is something that must not be replaced or written (a block device).
    #[error("refusing to write `{}`: it is a {kind}", .path.display())]
    Refused {
        /// The path, as given.
        path: PathBuf,
        /// What it is.
        kind: &'static str,
    },
    /// A FIFO had no reader within [`FIFO_READER_WAIT`].
    #[error("cannot write the FIFO `{}`: no process opened it for reading within {} s", .path.display(), FIFO_READER_WAIT.as_secs())]
    NoReader {
        /// The path, as given.
        path: PathBuf,
    },
    /// Standard output could not be written.
    #[error("cannot write to standard output: {0}")]
    Stdout(std::io::Error),
    /// A set of files was not committed; `outcome` says what is on disk.
    #[error("{cause}; {outcome}")]
    Set {
        /// Why.
        cause: Box<OutputError>,
        /// What is on disk.
        outcome: String,
    },
}

impl OutputError {
    fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
        move |source| OutputError::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}

/// Writes `content` to `path`, or to standard output when `path` is `None`. A closed pipe
/// on standard output (`| head`) is not an error.
pub fn emit(path: Option<&Path>, content: &str) -> Result<(), OutputError> {
    match path {
        Some(p) => write_file(p, content.as_bytes()),
        None => {
            let mut out = std::io::stdout().lock();
            match out.write_all(content.as_bytes()).and_then(|_| out.flush()) {
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
                r => r.map_err(OutputError::Stdout),
            }
        }
    }
}

/// Writes `content` to `path`: replaces a regular file (the final target of a link)
/// atomically, writes a FIFO or a character device directly, refuses anything else.
pub fn write_file(path: &Path, content: &[u8]) -> Result<(), OutputError> {
    // Following links: `/dev/stdout` and `/proc/self/fd/N` name a pipe or a terminal.
    let meta = match std::fs::metadata(path) {
        Ok(m) => Some(m),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => return Err(OutputError::io(path)(e)),
    };
    let kind = meta.as_ref().map(|m| m.file_type());
    match kind {
        None => replace(path, content),
        Some(t) if t.is_file() => replace(path, content),
        Some(t) if t.is_dir() => Err(OutputError::Directory { path: path.into() }),
        Some(t) if t.is_fifo() || t.is_char_device() => write_direct(path, content, t.is_fifo()),
        Some(t) => Err(OutputError::Refused {
            path: path.into(),
            kind: special_kind(t),
        }),
    }
}

/// The name of a file type that is not a regular file or a directory.
fn special_kind(t: std::fs::FileType) -> &'static str {
    if t.is_block_device() {
        "block device"
    } else if t.is_socket() {
        "socket"
    } else if t.is_fifo() {
        "FIFO"
    } else if t.is_char_device() {
        "character device"
    } else if t.is_symlink() {
        "symbolic link"
    } else {
        "special file"
    }
}

/// The path a chain of symbolic links ends at (`path` itself if it is not a link), whether
/// or not that exists; at most 40 links, as the kernel allows.
fn final_target(path: &Path) -> std::io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..=40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if to.is_relative() => dir.join(to),
                    _ => to,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// The directory holding `path` (`.` for a bare name).
fn parent_dir(path: &Path) -> &Path {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// Replaces the regular file at the end of `path`'s links (or creates it) through a temporary
/// beside it, with the permissions of the file replaced; refuses a file this process may not
/// write (read-only).
fn replace(path: &Path, content: &[u8]) -> Result<(), OutputError> {
    let io = |source| OutputError::io(path)(source);
    let target = final_target(path).map_err(io)?;
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| io(std::io::Error::other("not a file name")))?;
    let previous = match std::fs::metadata(&target) {
        Ok(m) => {
            // Opening for writing (no truncation) asks the kernel whether we may change it.
            OpenOptions::new().write(true).open(&target).map_err(io)?;
            Some(m.permissions())
        }
        Err(_) => None,
    };
    let (tmp, mut file) = interrupt::create_temporary(parent_dir(&target), &name).map_err(io)?;
    let written = (|| {
        file.write_all(content)?;
        if let Some(p) = previous {
            file.set_permissions(p)?;
        }
        file.sync_all()
    })();
    drop(file);
    if let Err(e) = written {
        interrupt::discard(&tmp);
        return Err(io(e));
    }
    interrupt::pause("before-commit");
    interrupt::commit(&tmp, &target, path).map_err(io)?;
    interrupt::pause("after-commit");
    Ok(())
}

/// Writes a FIFO or a character device directly: opened for writing, never created, truncated
/// or replaced.
fn write_direct(path: &Path, content: &[u8], fifo: bool) -> Result<(), OutputError> {
    let io = |source| OutputError::io(path)(source);
    let mut file = if fifo {
        open_fifo(path)?
    } else {
        OpenOptions::new().write(true).open(path).map_err(io)?
    };
    interrupt::direct(path, true, false);
    let result = file.write_all(content).and_then(|_| file.flush());
    interrupt::direct(path, false, result.is_ok());
    result.map_err(io)
}

/// Opens a FIFO for writing once a process has it open for reading, waiting at most
/// [`FIFO_READER_WAIT`] (a plain open would wait for ever).
fn open_fifo(path: &Path) -> Result<File, OutputError> {
    let start = Instant::now();
    loop {
        // Without blocking, the open fails (ENXIO) while nobody reads.
        match OpenOptions::new()
            .write(true)
            .custom_flags(libc::O_NONBLOCK)
            .open(path)
        {
            Ok(probe) => {
                // A reader is there, so a blocking open returns at once; the probe stays
                // open meanwhile so that the reader never sees the FIFO without a writer.
                let file = OpenOptions::new().write(true).open(path);
                drop(probe);
                return file.map_err(OutputError::io(path));
            }
            Err(e) if e.raw_os_error() == Some(libc::ENXIO) => {
                if start.elapsed() >= FIFO_READER_WAIT {
                    return Err(OutputError::NoReader { path: path.into() });
                }
                std::thread::sleep(Duration::from_millis(20));
            }
            Err(e) => return Err(OutputError::io(path)(e)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("railvib-out-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_file_is_replaced_and_no_temporary_is_left() {
        let dir = temp_dir("file");
        let p = dir.join("x.csv");
        write_file(&p, b"one").unwrap();
        write_file(&p, b"two").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "two");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        let e = write_file(&dir.join("no/such/dir/x.csv"), b"x").unwrap_err();
        assert!(e.to_string().contains("no/such/dir/x.csv"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_link_stays_and_its_target_is_replaced() {
        use std::os::unix::fs::symlink;
        let dir = temp_dir("link");
        std::fs::create_dir(dir.join("sub")).unwrap();
        std::fs::write(dir.join("sub/real.csv"), "old").unwrap();
        // A chain of two links, one relative to its own directory.
        symlink("sub/real.csv", dir.join("first")).unwrap();
        symlink(dir.join("first"), dir.join("second")).unwrap();
        write_file(&dir.join("second"), b"new").unwrap();
        assert!(std::fs::symlink_metadata(dir.join("second"))
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(
            std::fs::read_to_string(dir.join("sub/real.csv")).unwrap(),
            "new"
        );
        // A dangling link: its target is created.
        symlink("sub/made.csv", dir.join("dangling")).unwrap();
        write_file(&dir.join("dangling"), b"made").unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.join("sub/made.csv")).unwrap(),
            "made"
        );
        // A loop of links is an error naming the path, not a hang.
        symlink("loop_b", dir.join("loop_a")).unwrap();
        symlink("loop_a", dir.join("loop_b")).unwrap();
        let e = write_file(&dir.join("loop_a"), b"x").unwrap_err();
        assert!(e.to_string().contains("loop_a"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_directory_or_a_read_only_file_is_refused_and_kept() {
        use std::os::unix::fs::PermissionsExt;
        let dir = temp_dir("refuse");
        let e = write_file(&dir, b"x").unwrap_err();
        assert!(matches!(e, OutputError::Directory { .. }), "{e}");
        let ro = dir.join("ro.csv");
        std::fs::write(&ro, "kept").unwrap();
        std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o444)).unwrap();
        // Root may write anything; elsewhere the refusal is checked.
        if OpenOptions::new().write(true).open(&ro).is_err() {
            assert!(write_file(&ro, b"x").is_err());
            assert_eq!(std::fs::read_to_string(&ro).unwrap(), "kept");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_character_device_is_written_directly() {
        write_file(Path::new("/dev/null"), b"x").unwrap();
        let meta = std::fs::metadata("/dev/null").unwrap();
        assert!(meta.file_type().is_char_device());
        let e = write_file(Path::new("/dev/full"), b"x").unwrap_err();
        assert!(e.to_string().contains("/dev/full"), "{e}");
    }
}
