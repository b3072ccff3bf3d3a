//! A system read or built once, its FMUs unpacked and loaded once: runs and simulations of it
//! instantiate fresh units each time without reading any FMU again.

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::prelude::*;
use quadfmi_system::System;
use quadfmi_system::{is_ssp, ExtraUnit, SspOptions};

use crate::errors::to_py;
use crate::unit;

/// A loaded system (see the Python `quadfmi.System`).
#[pyclass(module = "quadfmi._native", frozen)]
pub struct NativeSystem {
    pub system: Arc<System>,
}

#[pymethods]
impl NativeSystem {
    /// Reads a TOML or SSP system file (SSP: an .ssp archive, an .ssd or a folder).
    #[staticmethod]
    #[pyo3(signature = (path, ssd=None, parameter_set=None))]
    fn load(py: Python<'_>, path: PathBuf, ssd: Option<String>, parameter_set: Option<String>) -> PyResult<Self> {
        let loaded = py.detach(|| {
            if is_ssp(&path) {
                System::load_ssp(&path, &SspOptions { ssd, parameter_set })
            } else {
                System::load(&path)
            }
        });
        loaded.map(|s| NativeSystem { system: Arc::new(s) }).map_err(|e| to_py(py, &e, None))
    }

    /// A system from TOML text (relative paths from `path`'s folder, errors naming `path`)
    /// with units written in Python: `units` is a list of `(name, period, object)`.
    #[staticmethod]
    #[pyo3(signature = (path, text, units=Vec::new()))]
    fn parse(py: Python<'_>, path: PathBuf, text: String, units: Vec<(String, f64, Py<PyAny>)>) -> PyResult<Self> {
        let extra: Vec<ExtraUnit> = units
            .into_iter()
            .map(|(name, period, object)| unit::extra_unit(py, name, period, object))
            .collect::<PyResult<_>>()?;
        py.detach(|| System::parse_with_units(&path, text, extra))
            .map(|s| NativeSystem { system: Arc::new(s) })
            .map_err(|e| to_py(py, &e, None))
    }

    /// The path the system was read from (or is named by).
    #[getter]
    fn path(&self) -> PathBuf {
        self.system.path().to_path_buf()
    }

    /// The results file the system names, if it names one.
    #[getter]
    fn output(&self) -> Option<PathBuf> {
        self.system.output()
    }

    /// Writes the system as an SSP 1.0 archive at `out`.
    fn export_ssp(&self, py: Python<'_>, out: PathBuf) -> PyResult<()> {
        py.detach(|| self.system.export_ssp(&out)).map(drop).map_err(|e| to_py(py, &e, None))
    }

    /// The instance names.
    #[getter]
    fn units(&self) -> Vec<String> {
        self.system.unit_names()
    }
}
