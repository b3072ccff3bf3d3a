//! The rows of a run kept in one flat array (time, then every column, row after row), handed
//! to numpy without a copy; between rows it calls the progress callback and looks for Ctrl-C.

use std::time::{Duration, Instant};

use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use quadfmi_fmi_import::{Error, ErrorKind};
use quadfmi_master::Observer;

/// How often a run takes the GIL to look for Ctrl-C.
const SIGNAL_CHECK: Duration = Duration::from_millis(50);

/// Rows in memory, with the run's link to Python.
pub struct Rows {
    pub columns: Vec<String>,
    values: Vec<f64>,
    progress: Option<Py<PyAny>>,
    last_check: Instant,
    /// Set when Ctrl-C (or the progress callback) stopped the run.
    pub stopped_by: Option<PyErr>,
}

impl Rows {
    pub fn new(progress: Option<Py<PyAny>>) -> Self {
        Rows { columns: Vec::new(), values: Vec::new(), progress, last_check: Instant::now(), stopped_by: None }
    }

    /// The rows as `(columns, array of shape (rows, 1 + columns))`; leaves this empty.
    pub fn take(&mut self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let width = self.columns.len() + 1;
        let n = self.values.len() / width;
        let array = PyArray1::from_vec(py, std::mem::take(&mut self.values)).reshape([n, width])?;
        Ok((self.columns.clone(), array).into_pyobject(py)?.into_any().unbind())
    }

    /// A copy of the rows so far, as [`Rows::take`] gives them.
    pub fn snapshot(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let width = self.columns.len() + 1;
        let n = self.values.len() / width;
        let array = PyArray1::from_slice(py, &self.values[..n * width]).reshape([n, width])?;
        Ok((self.columns.clone(), array).into_pyobject(py)?.into_any().unbind())
    }

    /// Keeps the first `n` rows only (a run gone back to a saved state records the rest again).
    pub fn truncate(&mut self, n: u64) {
        let width = self.columns.len() + 1;
        self.values.truncate(usize::try_from(n).unwrap_or(usize::MAX).saturating_mul(width));
    }

    fn check_signals(&mut self) -> quadfmi_fmi_import::Result<()> {
        if self.last_check.elapsed() < SIGNAL_CHECK {
            return Ok(());
        }
        self.last_check = Instant::now();
        Python::attach(|py| py.check_signals()).map_err(|e| self.stop(e))
    }

    fn stop(&mut self, e: PyErr) -> Error {
        let message = Python::attach(|py| e.value(py).to_string());
        self.stopped_by = Some(e);
        Error::new(ErrorKind::Usage, format!("stopped from Python: {message}"))
    }
}

impl Observer for Rows {
    fn start(&mut self, columns: &quadfmi_master::ColumnNames) -> quadfmi_fmi_import::Result<()> {
        self.columns = columns.to_vec();
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> quadfmi_fmi_import::Result<()> {
        if self.stopped_by.is_some() {
            return Err(Error::new(ErrorKind::Usage, "stopped from Python"));
        }
        self.values.push(time);
        self.values.extend_from_slice(values);
        self.check_signals()
    }

    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }

    fn progress(&mut self, tick: u64, total: u64) {
        if self.stopped_by.is_some() {
            return;
        }
        if let Some(callback) = &self.progress {
            let result = Python::attach(|py| callback.call1(py, (tick as f64 / total.max(1) as f64,)).map(drop));
            if let Err(e) = result {
                self.stop(e);
            }
        }
    }
}
