//! How large the results of a run will be, known when it is built: rows × columns, and about
//! how many bytes of CSV that makes, so that a run asked for an enormous output can be warned
//! about (or refused) before it writes anything.

/// Bytes per recorded value in the CSV, on average: a shortest round-trip `f64` with its comma
/// is 1 to 25 characters, typically about 20 for a value that is not round.
pub const BYTES_PER_VALUE: u64 = 20;

/// Most rows a run may record (10^12: 20 TB for a single column); a run asking for more is
/// refused when it is built, since its results could not be written anyway.
pub const MAX_ROWS: u64 = 1_000_000_000_000;

/// The size of a run's results if it runs to its stop time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputSize {
    /// Recorded rows: one per record interval from start to stop, both included.
    pub rows: u64,
    /// Columns per row, the time included.
    pub columns: u64,
}

impl OutputSize {
    /// The rows of a run of `stop_tick` base steps recording every `record_factor` steps (and at
    /// the stop), with `recorded` columns besides the time.
    pub(super) fn of(stop_tick: u64, record_factor: u64, recorded: usize) -> OutputSize {
        let rows = stop_tick / record_factor + 1 + u64::from(stop_tick % record_factor != 0);
        OutputSize { rows, columns: recorded as u64 + 1 }
    }

    /// About how many bytes the CSV will take (saturating at `u64::MAX`).
    pub fn bytes(&self) -> u64 {
        self.rows.saturating_mul(self.columns).saturating_mul(BYTES_PER_VALUE)
    }
}

impl std::fmt::Display for OutputSize {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let gib = self.bytes() as f64 / (1u64 << 30) as f64;
        write!(f, "{} rows × {} columns × ~{BYTES_PER_VALUE} bytes ≈ {gib:.1} GiB", self.rows, self.columns)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_count_both_ends_and_a_last_partial_interval() {
        // 10 steps recorded every step: t = 0..10, 11 rows.
        assert_eq!(OutputSize::of(10, 1, 2), OutputSize { rows: 11, columns: 3 });
        // Every 3 steps: 0, 3, 6, 9 and the stop at 10.
        assert_eq!(OutputSize::of(10, 3, 0).rows, 5);
        assert_eq!(OutputSize::of(9, 3, 0).rows, 4);
        assert_eq!(OutputSize { rows: 1 << 20, columns: 2 }.bytes(), 40 << 20);
        assert_eq!(OutputSize { rows: u64::MAX, columns: 2 }.bytes(), u64::MAX);
    }
}
