//! A minimal progress bar on standard error, redrawn at most ten times a second.

use std::io::Write;
use std::time::{Duration, Instant};

use quadfmi_fmi_import::Result;

use quadfmi_master::Observer;

/// Draws `[#####.....]  45%` on stderr while a run goes; invisible when disabled.
pub struct ProgressBar {
    enabled: bool,
    last: Option<Instant>,
    drawn: bool,
    started: Instant,
}

impl ProgressBar {
    /// A bar that draws only when `enabled` (stderr is a terminal and not `--quiet`).
    pub fn new(enabled: bool) -> Self {
        ProgressBar { enabled, last: None, drawn: false, started: Instant::now() }
    }

    /// Draws `done` of `total` items (cases of a study) with the time left at the rate so far.
    pub fn count(&mut self, done: u64, total: u64, items: &str) {
        if !self.enabled || total == 0 || !self.due(done == total) {
            return;
        }
        let fraction = done as f64 / total as f64;
        let filled = (fraction * 30.0).round() as usize;
        let elapsed = self.started.elapsed().as_secs_f64();
        let left = if done == 0 { String::from("?") } else { clock(elapsed / done as f64 * (total - done) as f64) };
        eprint!(
            "\r[{}{}] {:3.0}% {done}/{total} {items}, {left} left   ",
            "#".repeat(filled),
            ".".repeat(30 - filled.min(30)),
            fraction * 100.0
        );
        let _ = std::io::stderr().flush();
        self.drawn = true;
    }

    /// Whether a redraw is due (at most ten a second, and always the last one).
    fn due(&mut self, last: bool) -> bool {
        let now = Instant::now();
        if self.last.is_some_and(|l| now - l < Duration::from_millis(100)) && !last {
            return false;
        }
        self.last = Some(now);
        true
    }

    /// Removes the bar from the terminal.
    pub fn clear(&mut self) {
        if self.drawn {
            eprint!("\r{:80}\r", "");
            self.drawn = false;
        }
    }
}

/// `1h02m`, `3m05s` or `12s`.
fn clock(seconds: f64) -> String {
    let s = seconds.round() as u64;
    match (s / 3600, s / 60 % 60, s % 60) {
        (0, 0, s) => format!("{s}s"),
        (0, m, s) => format!("{m}m{s:02}s"),
        (h, m, _) => format!("{h}h{m:02}m"),
    }
}

impl Observer for ProgressBar {
    fn start(&mut self, _columns: &quadfmi_master::ColumnNames) -> Result<()> {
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
        if !self.due(tick == total) {
            return;
        }
        let fraction = tick as f64 / total as f64;
        let filled = (fraction * 40.0).round() as usize;
        eprint!("\r[{}{}] {:3.0}%", "#".repeat(filled), ".".repeat(40 - filled.min(40)), fraction * 100.0);
        let _ = std::io::stderr().flush();
        self.drawn = true;
    }
}
