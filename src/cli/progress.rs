//! A one-line progress bar on a terminal's standard error; silent when it is not a terminal.

use std::io::{IsTerminal, Write};
use std::sync::Mutex;

/// The bar; `show` may be called from several threads.
pub struct Progress {
    enabled: bool,
    /// The last width drawn, so that the bar only moves forwards.
    drawn: Mutex<usize>,
}

/// Characters of the bar.
const WIDTH: usize = 30;

impl Progress {
    /// A bar on standard error when it is a terminal.
    pub fn on_terminal() -> Progress {
        Progress {
            enabled: std::io::stderr().is_terminal(),
            drawn: Mutex::new(0),
        }
    }

    /// Draws `fraction` (0..1) done with a label; the line ends at 1.
    pub fn show(&self, fraction: f64, label: &str) {
        if !self.enabled {
            return;
        }
        let filled = ((fraction.clamp(0.0, 1.0) * WIDTH as f64) as usize).min(WIDTH);
        let Ok(mut drawn) = self.drawn.lock() else {
            return;
        };
        if filled < *drawn {
            return;
        }
        *drawn = filled;
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r[{}{}] {:>3.0}% {label:<32}",
            "#".repeat(filled),
            " ".repeat(WIDTH - filled),
            100.0 * fraction.clamp(0.0, 1.0)
        );
        if filled == WIDTH {
            let _ = writeln!(err);
        }
        let _ = err.flush();
    }
}
