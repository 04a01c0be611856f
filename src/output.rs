//! Where results go: standard output, or a file written atomically (temporary file, then
//! rename) so that a failed or interrupted run never leaves a half-written result.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Temporary files being written, removed by the interrupt handler.
static IN_FLIGHT: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// On SIGINT or SIGTERM: removes the temporary files being written, says so and exits with
/// status 128 + the signal (130 for SIGINT, 143 for SIGTERM). Finished files are complete
/// (they were renamed into place); earlier outputs that were not yet replaced are untouched.
pub fn install_interrupt_handler() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            let paths = IN_FLIGHT.lock().map(|g| g.clone()).unwrap_or_default();
            for p in paths {
                let _ = std::fs::remove_file(p);
            }
            let name = if signal == SIGTERM {
                "SIGTERM"
            } else {
                "SIGINT"
            };
            eprintln!("interrupted by {name}: no partial output left");
            std::process::exit(128 + signal);
        }
    });
}

fn track(tmp: &Path, add: bool) {
    if let Ok(mut g) = IN_FLIGHT.lock() {
        if add {
            g.push(tmp.to_path_buf());
        } else {
            g.retain(|p| p != tmp);
        }
    }
}

/// Writes `content` to `path` through a temporary file in the same directory, then renames.
pub fn write_atomic(path: &Path, content: &[u8]) -> std::io::Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    track(&tmp, true);
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(content)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    track(&tmp, false);
    result
}

/// Writes `content` to `path`, or to standard output when `path` is `None`. A closed pipe
/// on standard output (`| head`) is not an error.
pub fn emit(path: Option<&Path>, content: &str) -> std::io::Result<()> {
    match path {
        Some(p) => write_atomic(p, content.as_bytes()),
        None => {
            let mut out = std::io::stdout().lock();
            match out.write_all(content.as_bytes()).and_then(|_| out.flush()) {
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
                r => r,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("railvib-out-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("x.csv");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "two");
        let entries: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
        assert_eq!(entries.len(), 1);
        assert!(write_atomic(&dir.join("no/such/dir/x.csv"), b"x").is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
