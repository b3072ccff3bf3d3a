//! Observers receive the recorded rows of a run as it goes. Recording is a push model: the
//! execution calls [`Observer::record`] at every record instant with all recorded values.

use crate::column_names::ColumnNames;
use quadfmi_fmi_import::error::Result;

/// Receives recorded values and progress from an execution.
pub trait Observer {
    /// Called once before the first row with the column names (without the time column).
    fn start(&mut self, columns: &ColumnNames) -> Result<()>;

    /// One row: the time and one value per column (Booleans as 0/1).
    fn record(&mut self, time: f64, values: &[f64]) -> Result<()>;

    /// Called once at the end, also when the run failed, so that what was recorded is kept.
    fn finish(&mut self) -> Result<()>;

    /// Progress: `tick` of `total` base steps done. Called about every hundredth of the run,
    /// after its last step and after a step that ended it early; keep it cheap.
    fn progress(&mut self, _tick: u64, _total: u64) {}
}

/// Keeps every row in memory (for tests and small runs).
#[derive(Debug, Default, Clone)]
pub struct MemoryObserver {
    /// Column names.
    pub columns: Vec<String>,
    /// Times of the rows.
    pub times: Vec<f64>,
    /// Rows of values.
    pub rows: Vec<Vec<f64>>,
}

impl MemoryObserver {
    /// The column called `name`, as a series.
    pub fn series(&self, name: &str) -> Option<Vec<f64>> {
        let c = self.columns.iter().position(|n| n == name)?;
        Some(self.rows.iter().map(|r| r[c]).collect())
    }

    /// The last value of column `name`.
    pub fn last(&self, name: &str) -> Option<f64> {
        let c = self.columns.iter().position(|n| n == name)?;
        self.rows.last().map(|r| r[c])
    }
}

impl Observer for MemoryObserver {
    fn start(&mut self, columns: &ColumnNames) -> Result<()> {
        self.columns = columns.to_vec();
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.times.push(time);
        self.rows.push(values.to_vec());
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}
