//! `thesis`: the thesis' Table 5.2 (and the geometric runs with an augmentation), as
//! `quadfmi thesis` computes it, in rows of dicts.

use std::path::PathBuf;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quadfmi_experiment::minsnap::fly_paths;
use quadfmi_experiment::report::{write_report, ReportContext};
use quadfmi_experiment::reproduction::{load_all, reproduce};
use quadfmi_experiment::setup::Setup;
use quadfmi_fmi_import::FmiVersion;

use crate::errors::ConfigError;

/// One dict per run and index: `run`, `controller`, `condition`, `augmentation` (`"none"`,
/// `"integral"`, `"moment priority"`), `index`, `unit`, `ours`, `thesis` (`None` where the
/// thesis gives none). With `report`, the report folder of `quadfmi thesis` is written there.
#[pyfunction]
#[pyo3(signature = (duration=None, fmi=3, scenarios=None, dist=None, report=None))]
pub fn thesis(
    py: Python<'_>,
    duration: Option<f64>,
    fmi: u8,
    scenarios: Option<PathBuf>,
    dist: Option<PathBuf>,
    report: Option<PathBuf>,
) -> PyResult<Vec<Py<PyDict>>> {
    let fmi = match fmi {
        2 => FmiVersion::Fmi2,
        3 => FmiVersion::Fmi3,
        other => return Err(PyValueError::new_err(format!("fmi must be 2 or 3, not {other}"))),
    };
    let reproduction = py
        .detach(|| -> quadfmi_experiment::Result<_> {
            let setup = Setup::locate(scenarios, dist, fmi)?;
            let systems = load_all(&setup)?;
            let reproduction = reproduce(&systems, duration)?;
            if let Some(folder) = &report {
                let ran = reproduction.runs.first().and_then(|(_, f, _)| f.t.last().copied()).unwrap_or(0.0);
                let command = format!("quadfmi.thesis(duration={duration:?}, fmi={})", fmi.major());
                let context = ReportContext { command, fmi: fmi.to_string(), duration: ran };
                let paths = fly_paths(&setup, duration)?;
                write_report(folder, &reproduction, &paths, &context, None)?;
            }
            Ok(reproduction)
        })
        .map_err(|e| ConfigError::new_err(e.to_string()))?;
    let mut rows = Vec::new();
    for (scenario, cells) in &reproduction.comparison.runs {
        for cell in cells {
            let d = PyDict::new(py);
            d.set_item("run", scenario.name)?;
            d.set_item("controller", format!("{:?}", scenario.controller).to_lowercase())?;
            d.set_item("condition", format!("{:?}", scenario.condition).to_lowercase())?;
            d.set_item("augmentation", scenario.augmentation.name())?;
            d.set_item("index", &cell.index)?;
            d.set_item("unit", cell.unit)?;
            d.set_item("ours", cell.ours)?;
            d.set_item("thesis", cell.thesis)?;
            rows.push(d.unbind());
        }
    }
    Ok(rows)
}
