//! The Python exceptions: `QuadfmiError`, and below it `ConfigError` (the system, a file or an
//! FMU archive is wrong: found before or while setting up), `FmuError` (a unit failed while
//! running, with its instance, time, FMI call and log lines) and `LimitError` (a value left
//! its limit). Each carries the message the
//! command line prints after `error: `, and the rows recorded before the failure.

use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyKeyboardInterrupt};
use pyo3::prelude::*;
use quadfmi_fmi_import::{Error, ErrorKind};

create_exception!(quadfmi, QuadfmiError, PyException, "A failure of the co-simulation master.");
create_exception!(quadfmi, ConfigError, QuadfmiError, "The system, one of its files or an FMU archive is wrong.");
create_exception!(quadfmi, FmuError, QuadfmiError, "A unit failed during the run.");
create_exception!(quadfmi, LimitError, QuadfmiError, "A value left its limit; the rows up to it are kept.");
create_exception!(quadfmi, Interrupted, PyKeyboardInterrupt, "Ctrl-C stopped the run; the rows so far are kept.");

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("QuadfmiError", py.get_type::<QuadfmiError>())?;
    m.add("ConfigError", py.get_type::<ConfigError>())?;
    m.add("FmuError", py.get_type::<FmuError>())?;
    m.add("LimitError", py.get_type::<LimitError>())?;
    m.add("Interrupted", py.get_type::<Interrupted>())?;
    Ok(())
}

/// The Python exception of `e`, with its context as attributes (`None` where unknown) and
/// `partial`, the rows recorded before it (or `None`).
pub fn to_py(py: Python<'_>, e: &Error, partial: Option<Py<PyAny>>) -> PyErr {
    let message = e.to_string();
    let err = match e.kind() {
        ErrorKind::Fmu => FmuError::new_err(message),
        ErrorKind::Limit => LimitError::new_err(message),
        _ if e.instance().is_some() && e.time().is_some() => FmuError::new_err(message),
        _ => ConfigError::new_err(message),
    };
    let value = err.value(py);
    let attributes = || -> PyResult<()> {
        value.setattr("kind", format!("{:?}", e.kind()).to_lowercase())?;
        value.setattr("instance", e.instance())?;
        value.setattr("time", e.time())?;
        value.setattr("call", e.call())?;
        value.setattr("log", e.log().to_vec())?;
        value.setattr("file", e.file().map(|f| f.display().to_string()))?;
        value.setattr("line", e.line())?;
        value.setattr("partial", partial)?;
        Ok(())
    };
    match attributes() {
        Ok(()) => err,
        Err(other) => other,
    }
}

/// A Python exception raised by Ctrl-C, with the rows so far.
pub fn interrupted(py: Python<'_>, partial: Option<Py<PyAny>>) -> PyErr {
    let err = Interrupted::new_err("the run was interrupted");
    if let Err(other) = err.value(py).setattr("partial", partial) {
        return other;
    }
    err
}
