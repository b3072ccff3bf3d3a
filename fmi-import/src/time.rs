//! Simulation time as integer nanoseconds, so that no step accumulates floating-point error: the
//! time of tick `k` is always computed afresh as `(start + k * base) / 1e9`.

use crate::error::{Error, ErrorKind, Result};

/// Nanoseconds per second.
const NS: f64 = 1e9;

/// Converts seconds to whole nanoseconds, refusing values that are not a whole number of
/// nanoseconds (to within floating-point noise) or out of range.
pub fn to_nanoseconds(seconds: f64, what: &str) -> Result<i64> {
    let ns = seconds * NS;
    if !ns.is_finite() || ns.abs() > 9.0e18 {
        return Err(Error::new(ErrorKind::Config, format!("{what} = {seconds:?} s is out of range")));
    }
    let rounded = ns.round();
    if (ns - rounded).abs() > 1e-6 * rounded.abs().max(1.0) {
        return Err(Error::new(
            ErrorKind::Config,
            format!("{what} = {seconds:?} s is not a whole number of nanoseconds"),
        ));
    }
    Ok(rounded as i64)
}

/// Converts nanoseconds to seconds the way libcosim does (one division), so both masters pass
/// the same doubles to FMUs.
pub fn to_seconds(ns: i64) -> f64 {
    ns as f64 / NS
}

/// The master's clock: a start time and a base step, both in nanoseconds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Clock {
    /// Start time in ns.
    pub start_ns: i64,
    /// Base step in ns (> 0).
    pub base_ns: i64,
}

impl Clock {
    /// The time of tick `k` in seconds.
    pub fn time(&self, tick: u64) -> f64 {
        to_seconds(self.start_ns + tick as i64 * self.base_ns)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_times_do_not_drift() {
        let clock = Clock { start_ns: 0, base_ns: to_nanoseconds(1e-3, "base").expect("ns") };
        assert_eq!(clock.time(1000), 1.0);
        assert_eq!(clock.time(3), 0.003);
        // Summing 0.001 a thousand times drifts; the clock does not.
        let summed: f64 = (0..1000).map(|_| 1e-3).sum();
        assert_ne!(summed, 1.0);
    }

    #[test]
    fn sub_nanosecond_values_are_refused() {
        assert!(to_nanoseconds(1e-10, "x").is_err());
        assert_eq!(to_nanoseconds(1e-4, "x").expect("ns"), 100_000);
        assert!(to_nanoseconds(f64::NAN, "x").is_err());
    }
}
