//! A minimal progress bar on standard error, redrawn at most ten times a second.

use std::io::Write;
use std::time::{Duration, Instant};

use orchestrator::{Observer, Result};

/// Draws `[#####.....]  45%` on stderr while a run goes; invisible when disabled.
pub struct ProgressBar {
    enabled: bool,
    last: Option<Instant>,
    drawn: bool,
}

impl ProgressBar {
    /// A bar that draws only when `enabled` (stderr is a terminal and not `--quiet`).
    pub fn new(enabled: bool) -> Self {
        ProgressBar { enabled, last: None, drawn: false }
    }

    /// Removes the bar from the terminal.
    pub fn clear(&mut self) {
        if self.drawn {
            eprint!("\r{:60}\r", "");
            self.drawn = false;
        }
    }
}

impl Observer for ProgressBar {
    fn start(&mut self, _columns: &[String]) -> Result<()> {
        Ok(())
    }

    fn record(&mut self, _time: f64, _values: &[f64]) -> Result<()> {
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }

    fn progress(&mut self, tick: u64, total: u64) {
        if !self.enabled || total == 0 {
            return;
        }
        let now = Instant::now();
        if self.last.is_some_and(|l| now - l < Duration::from_millis(100)) && tick != total {
            return;
        }
        self.last = Some(now);
        let fraction = tick as f64 / total as f64;
        let filled = (fraction * 40.0).round() as usize;
        eprint!("\r[{}{}] {:3.0}%", "#".repeat(filled), ".".repeat(40 - filled.min(40)), fraction * 100.0);
        let _ = std::io::stderr().flush();
        self.drawn = true;
    }
}
