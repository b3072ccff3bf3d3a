//! `inspect`: an FMU's variables as a list of dicts.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use quadfmi_fmi_import::description::Dimension;
use quadfmi_fmi_import::Fmu;

use crate::errors::to_py;

/// The variables of the FMU at `path`: name, causality, variability, type, unit, display
/// unit, start (a string as written, a list for an array), shape and description.
#[pyfunction]
pub fn inspect(py: Python<'_>, path: PathBuf) -> PyResult<Vec<Py<PyDict>>> {
    let fmu = py.detach(|| Fmu::load(&path)).map_err(|e| to_py(py, &e, None))?;
    let md = fmu.description();
    let mut out = Vec::with_capacity(md.variables.len());
    for (i, v) in md.variables.iter().enumerate() {
        let d = PyDict::new(py);
        d.set_item("name", v.name.as_str())?;
        d.set_item("value_reference", v.vr)?;
        d.set_item("causality", v.causality.as_str())?;
        d.set_item("variability", v.variability.as_str())?;
        d.set_item("type", v.ty.to_string())?;
        d.set_item("unit", v.unit())?;
        d.set_item("display_unit", v.display_unit())?;
        match &*v.start {
            [] => d.set_item("start", py.None())?,
            [one] if v.dimensions().is_empty() => d.set_item("start", one)?,
            many => d.set_item("start", many.to_vec())?,
        }
        let shape: Vec<Option<usize>> = v
            .dimensions()
            .iter()
            .map(|dim| match dim {
                Dimension::Fixed(n) => Some(*n),
                Dimension::Parameter(_) => None,
            })
            .collect();
        if shape.iter().any(Option::is_none) {
            d.set_item("shape", md.element_count(i).ok().map(|n| vec![n]))?;
        } else {
            d.set_item("shape", shape.into_iter().flatten().collect::<Vec<_>>())?;
        }
        d.set_item("description", v.description())?;
        out.push(d.unbind());
    }
    Ok(out)
}
