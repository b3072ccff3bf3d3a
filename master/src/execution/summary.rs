//! What a run tells its caller when it is over.

use std::time::Duration;

/// What a summary says about a unit.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitSummary {
    /// Instance name.
    pub name: String,
    /// Period in seconds.
    pub period: f64,
    /// Number of `do_step` calls.
    pub steps: u64,
}

/// What happened in a run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Wall-clock duration of the run (initialisation included).
    pub wall_time: Duration,
    /// Simulated time reached.
    pub end_time: f64,
    /// Simulated seconds per wall-clock second.
    pub real_time_factor: f64,
    /// Per unit: steps taken.
    pub units: Vec<UnitSummary>,
    /// Rows recorded.
    pub rows: u64,
    /// The unit that asked to end the simulation early, and when.
    pub terminated_by: Option<(String, f64)>,
}

impl std::fmt::Display for RunSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "simulated {} s in {:.3} s wall time (real-time factor {:.1}), {} rows recorded",
            self.end_time,
            self.wall_time.as_secs_f64(),
            self.real_time_factor,
            self.rows
        )?;
        if let Some((name, t)) = &self.terminated_by {
            writeln!(f, "instance '{name}' ended the simulation at t = {t}")?;
        }
        for u in &self.units {
            writeln!(f, "  {:<20} period {:>10} s  {:>10} steps", u.name, u.period, u.steps)?;
        }
        Ok(())
    }
}
