//! Values between Python and the master: Python scalars (already flattened by the package,
//! row-major) to the values a system file gives, and read values back to Python.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt, PyString};
use quadfmi_fmi_import::variables::Value;

/// One Python scalar as a value: bool, int, float or str.
pub fn value_of(item: &Bound<'_, PyAny>) -> PyResult<Value> {
    if item.is_instance_of::<PyBool>() {
        return Ok(Value::Bool(item.extract()?));
    }
    if item.is_instance_of::<PyInt>() {
        return Ok(Value::Int(item.extract()?));
    }
    if item.is_instance_of::<PyFloat>() {
        return Ok(Value::Float(item.extract()?));
    }
    if item.is_instance_of::<PyString>() {
        return Ok(Value::Str(item.extract()?));
    }
    // numpy scalars and anything else that converts to a float.
    item.extract::<f64>().map(Value::Float).map_err(|_| {
        PyTypeError::new_err(format!(
            "{} is not a variable value (bool, int, float or str)",
            item.repr().map_or_else(|_| "?".into(), |r| r.to_string())
        ))
    })
}

/// `[(path, [scalar, ...]), ...]` as start values.
pub fn starts_of(items: Vec<(String, Vec<Bound<'_, PyAny>>)>) -> PyResult<Vec<(String, Vec<Value>)>> {
    items
        .into_iter()
        .map(|(path, values)| Ok((path, values.iter().map(value_of).collect::<PyResult<Vec<_>>>()?)))
        .collect()
}

/// A value as a Python object.
pub fn to_object(py: Python<'_>, value: Value) -> PyResult<Py<PyAny>> {
    Ok(match value {
        Value::Float(x) => x.into_pyobject(py)?.into_any().unbind(),
        Value::Int(i) => i.into_pyobject(py)?.into_any().unbind(),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any().unbind(),
        Value::Str(s) => s.into_pyobject(py)?.into_any().unbind(),
    })
}
