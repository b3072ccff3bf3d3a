//! Parameter studies from Python: a study file loaded once per process, cases run in threads
//! or in worker processes (a crashing FMU then costs one row), rows as lines of the results
//! table so that they travel between machines as text, and the table written like
//! `quadfmi study` writes it. The package's `quadfmi.Study` runs chunks of cases as Dask tasks
//! with these.

use std::path::PathBuf;
use std::process::Command;
use std::sync::{Arc, Mutex};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use quadfmi_isolation::Limits;
use quadfmi_study::{CaseOptions, Row, Study, Table, Workers};

use crate::errors::to_py;

/// A loaded study (see the Python `quadfmi.Study`).
#[pyclass(module = "quadfmi._native", frozen)]
pub struct NativeStudy {
    study: Arc<Study>,
}

fn options(timeout: Option<f64>) -> PyResult<CaseOptions> {
    let timeout =
        timeout.map(|s| Limits::seconds(s).map_err(|m| PyValueError::new_err(format!("timeout: {m}")))).transpose()?;
    Ok(CaseOptions { timeout, series_dir: None })
}

#[pymethods]
impl NativeStudy {
    /// Reads a study file and loads its systems.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        py.detach(|| Study::load(&path)).map(|s| NativeStudy { study: Arc::new(s) }).map_err(|e| to_py(py, &e, None))
    }

    /// The number of cases.
    #[getter]
    fn case_count(&self) -> u64 {
        self.study.case_count()
    }

    /// The header of the results table.
    #[getter]
    fn header(&self) -> String {
        self.study.columns().header()
    }

    /// Runs `cases` on `workers` threads, or worker processes each started as `worker` (a
    /// command line that ends in serving this study); returns their rows as lines of the
    /// results table, in the order they finished.
    #[pyo3(signature = (cases, workers=1, worker=None, timeout=None))]
    fn run_cases(
        &self,
        py: Python<'_>,
        cases: Vec<u64>,
        workers: usize,
        worker: Option<Vec<String>>,
        timeout: Option<f64>,
    ) -> PyResult<Vec<String>> {
        let options = options(timeout)?;
        let columns = self.study.columns();
        let lines = Mutex::new(Vec::with_capacity(cases.len()));
        let on_row = |row: Row| {
            if let Ok(mut lines) = lines.lock() {
                lines.push(row.to_csv(&columns));
            }
        };
        let study = &self.study;
        let ran = py.detach(|| match &worker {
            None => study.run_cases(cases.iter().copied(), &Workers::Threads(workers.max(1)), &options, &on_row),
            Some(argv) => {
                let command = || {
                    let mut c = Command::new(&argv[0]);
                    c.args(&argv[1..]);
                    c
                };
                study.run_cases(
                    cases.iter().copied(),
                    &Workers::Processes { workers: workers.max(1), command: &command },
                    &options,
                    &on_row,
                )
            }
        });
        match ran {
            Ok(None) => Ok(lines.into_inner().unwrap_or_default()),
            Ok(Some(signal)) => Err(crate::errors::interrupted(py, None)).inspect_err(|e| {
                let _ = e.value(py).setattr("signal", signal);
            }),
            Err(e) => Err(to_py(py, &e, None)),
        }
    }

    /// Serves this study as a worker process of a pool (never returns while the pool runs).
    #[pyo3(signature = (timeout=None))]
    fn serve(&self, py: Python<'_>, timeout: Option<f64>) -> PyResult<()> {
        let options = options(timeout)?;
        py.detach(|| quadfmi_study::serve(&self.study, &options)).map_err(|e| to_py(py, &e, None))
    }

    /// The results table of these rows (lines as `run_cases` gives them), checked: each case
    /// once, all of this study's; written like `quadfmi study` writes it into `out` if given.
    /// Returns the table as CSV text, and without its wall-time column.
    #[pyo3(signature = (lines, out=None))]
    fn table(&self, py: Python<'_>, lines: Vec<String>, out: Option<PathBuf>) -> PyResult<(String, String)> {
        let columns = self.study.columns();
        let rows: Vec<Row> = lines
            .iter()
            .map(|l| Row::from_csv(l, &columns))
            .collect::<Result<_, String>>()
            .map_err(|m| PyValueError::new_err(format!("a row of this study's table cannot be read: {m}")))?;
        let study = &self.study;
        py.detach(|| {
            let table = Table::from_rows(columns.clone(), study.hash(), study.case_count(), rows)?;
            if let Some(dir) = &out {
                std::fs::create_dir_all(dir).map_err(|e| quadfmi_fmi_import::Error::io(dir, "cannot create", e))?;
                let title = study.path().display().to_string();
                quadfmi_study::output::write_outputs(&table, dir, &title)?;
            }
            Ok((table.to_csv(), table.to_csv_without_wall_time()))
        })
        .map_err(|e: quadfmi_fmi_import::Error| to_py(py, &e, None))
    }
}
