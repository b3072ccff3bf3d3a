//! `run`: one whole run of a system, the GIL released from set-up to the last row.

use pyo3::exceptions::{PyException, PyKeyboardInterrupt};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quadfmi_fmi_import::log::{stderr_sink, LogStatus};
use quadfmi_fmi_import::Error;
use quadfmi_master::profile::Report;
use quadfmi_master::{Algorithm, Limit, Observer, Profile, RunSummary};
use quadfmi_system::BuildOptions;

use crate::errors::{interrupted, to_py};
use crate::rows::Rows;
use crate::system::NativeSystem;
use crate::unit::{catching, Caught};
use crate::values::starts_of;

/// What a caller may override in a system for one run.
pub struct Overrides {
    pub options: BuildOptions,
}

impl Overrides {
    pub fn new(
        stop: Option<f64>,
        algorithm: Option<String>,
        start: Vec<(String, Vec<Bound<'_, PyAny>>)>,
        record: Option<Vec<String>>,
        record_interval: Option<f64>,
        limits: Vec<(String, Bound<'_, PyAny>)>,
    ) -> PyResult<Self> {
        let algorithm = match algorithm {
            None => None,
            Some(a) => Some(Algorithm::parse(&a).ok_or_else(|| {
                crate::errors::ConfigError::new_err(format!("algorithm '{a}' must be \"default\" or \"jacobi\""))
            })?),
        };
        let options = BuildOptions {
            algorithm,
            stop,
            starts: starts_of(start)?,
            record,
            record_interval,
            limits: limits
                .iter()
                .map(|(path, range)| Ok((path.clone(), limit_of(path, range)?)))
                .collect::<PyResult<_>>()?,
            log_sink: Some(stderr_sink(LogStatus::Warning)),
            // One thread: a unit written in Python needs the interpreter, which the caller holds.
            threads: Some(1),
            ..BuildOptions::default()
        };
        Ok(Overrides { options })
    }
}

/// The limit `range` on `path`: a number (a bound on the magnitude) or a pair `(min, max)`.
fn limit_of(path: &str, range: &Bound<'_, PyAny>) -> PyResult<Limit> {
    let limit = match (range.extract::<f64>(), range.extract::<(f64, f64)>()) {
        (Ok(bound), _) => Limit::symmetric(bound),
        (_, Ok((min, max))) => Limit::new(min, max),
        _ => Err(format!("a limit is one number or (min, max), got {range}")),
    };
    limit.map_err(|m| crate::errors::ConfigError::new_err(format!("limit on '{path}': {m}")))
}

/// The Python exception of a failed run, with the rows recorded before it.
pub fn failure(py: Python<'_>, e: &Error, rows: &mut Rows, caught: Caught) -> PyErr {
    let partial = match rows.take(py) {
        Ok(p) => Some(p),
        Err(other) => return other,
    };
    raise(py, e, rows, partial, caught)
}

/// The Python exception of `e` with `partial` attached: Ctrl-C's (also when a unit written
/// in Python heard it), the progress callback's own, what a unit raised that is not an
/// `Exception` (SystemExit, GeneratorExit: as itself), or the master's (caused by what the
/// unit raised, if one did).
pub fn raise(py: Python<'_>, e: &Error, rows: &mut Rows, partial: Option<Py<PyAny>>, caught: Caught) -> PyErr {
    let (stop, from_unit) = match (rows.stopped_by.take(), caught.0) {
        (Some(stop), _) => (stop, false),
        (None, Some(raised)) if !raised.is_instance_of::<PyException>(py) => (raised, true),
        (None, raised) => return chained(py, to_py(py, e, partial), Caught(raised)),
    };
    if stop.is_instance_of::<PyKeyboardInterrupt>(py) {
        let err = interrupted(py, partial);
        if from_unit {
            // Where the unit's code was when Ctrl-C came.
            err.set_cause(py, Some(stop));
        }
        return err;
    }
    // The callback's or the unit's own exception, with the rows attached.
    let _ = stop.value(py).setattr("partial", partial);
    stop
}

/// `err` caused by what a unit raised, or what it raised when that is not an `Exception`.
pub fn chained(py: Python<'_>, err: PyErr, caught: Caught) -> PyErr {
    match caught.0 {
        None => err,
        Some(raised) if !raised.is_instance_of::<PyException>(py) => raised,
        Some(raised) => {
            err.set_cause(py, Some(raised));
            err
        }
    }
}

/// The summary as a dict.
pub fn summary_dict<'py>(py: Python<'py>, s: &RunSummary) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("wall_time", s.wall_time.as_secs_f64())?;
    d.set_item("end_time", s.end_time)?;
    d.set_item("rows", s.rows)?;
    d.set_item("real_time_factor", s.real_time_factor)?;
    d.set_item("terminated_by", s.terminated_by.as_ref().map(|(name, _)| name.clone()))?;
    let steps = PyDict::new(py);
    for u in &s.units {
        steps.set_item(&u.name, u.steps)?;
    }
    d.set_item("steps", steps)?;
    Ok(d)
}

/// The profile as a list of dicts, one per line of its table: `unit`, `function`, `calls`,
/// `total` and `mean` (s; `mean` None where calls are not counted) and `share` of the wall time.
fn profile_list<'py>(py: Python<'py>, report: &Report) -> PyResult<Bound<'py, pyo3::types::PyList>> {
    let list = pyo3::types::PyList::empty(py);
    let wall = report.wall.as_secs_f64().max(1e-12);
    for line in report.lines() {
        let d = PyDict::new(py);
        d.set_item("unit", &line.unit)?;
        d.set_item("function", &line.function)?;
        d.set_item("calls", line.calls)?;
        d.set_item("total", line.time.as_secs_f64())?;
        d.set_item("mean", line.mean().map(|m| m.as_secs_f64()))?;
        d.set_item("share", line.time.as_secs_f64() / wall)?;
        list.append(d)?;
    }
    Ok(list)
}

/// Runs `system` whole; returns `(columns, rows, summary)` where `rows` has shape
/// `(n, 1 + len(columns))`, time first; with `profile`, the summary's `profile` is where the
/// run's time went (see [`profile_list`]).
#[pyfunction]
#[pyo3(signature = (system, stop=None, algorithm=None, start=Vec::new(), record=None, record_interval=None, limits=Vec::new(), progress=None, profile=false))]
#[allow(clippy::too_many_arguments)]
pub fn run(
    py: Python<'_>,
    system: &NativeSystem,
    stop: Option<f64>,
    algorithm: Option<String>,
    start: Vec<(String, Vec<Bound<'_, PyAny>>)>,
    record: Option<Vec<String>>,
    record_interval: Option<f64>,
    limits: Vec<(String, Bound<'_, PyAny>)>,
    progress: Option<Py<PyAny>>,
    profile: bool,
) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
    let mut overrides = Overrides::new(stop, algorithm, start, record, record_interval, limits)?;
    overrides.options.profile = profile.then(Profile::new);
    let mut rows = Rows::new(progress);
    let system = system.system.clone();
    let profile = overrides.options.profile.clone();
    let (result, caught) = catching(|| {
        py.detach(|| {
            let execution = system.instantiate(&overrides.options)?;
            match &profile {
                Some(p) => {
                    let mut recording = p.observe(&mut rows);
                    let mut observers: [&mut dyn Observer; 1] = [&mut recording];
                    execution.run(&mut observers)
                }
                None => {
                    let mut observers: [&mut dyn Observer; 1] = [&mut rows];
                    execution.run(&mut observers)
                }
            }
        })
    });
    match result {
        Ok(summary) => {
            let dict = summary_dict(py, &summary)?;
            if let Some(p) = &profile {
                dict.set_item("profile", profile_list(py, &p.report(summary.wall_time))?)?;
            }
            Ok((rows.take(py)?, dict.into_any().unbind()))
        }
        Err(e) => Err(failure(py, &e, &mut rows, caught)),
    }
}
