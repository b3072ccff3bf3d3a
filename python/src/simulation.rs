//! A run advanced piece by piece from Python: `advance(until)` runs on with the GIL released
//! and pauses before anything happens at `until`; between pieces any variable can be read,
//! and unconnected inputs and tunable parameters written, with the master's own rules (see
//! `quadfmi_orchestrator::execution`'s access). Advancing allocates nothing per step.

use std::collections::HashMap;
use std::sync::Mutex;

use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use quadfmi_orchestrator::variables::Value;
use quadfmi_orchestrator::{Advance, Execution, Observer, RunSummary, VariableRef};

use crate::errors::to_py;
use crate::rows::Rows;
use crate::run::{failure, raise, summary_dict, Overrides};
use crate::system::NativeSystem;
use crate::values::{to_object, value_of};

struct Inner {
    /// `None` once finished.
    execution: Option<Execution>,
    rows: Rows,
    variables: HashMap<String, VariableRef>,
    stop: f64,
    summary: Option<RunSummary>,
}

/// A started run of a system (see the Python `quadfmi.Simulation`).
#[pyclass(module = "quadfmi._native")]
pub struct NativeSimulation {
    inner: Mutex<Inner>,
}

impl NativeSimulation {
    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, Inner>> {
        self.inner.lock().map_err(|_| PyRuntimeError::new_err("the simulation is unusable after a panic"))
    }
}

impl Inner {
    fn execution(&mut self) -> PyResult<&mut Execution> {
        self.execution.as_mut().ok_or_else(|| PyRuntimeError::new_err("the simulation is finished"))
    }

    fn variable(&mut self, py: Python<'_>, path: &str) -> PyResult<VariableRef> {
        if let Some(v) = self.variables.get(path) {
            return Ok(v.clone());
        }
        let v = self.execution()?.variable(path).map_err(|e| to_py(py, &e, None))?;
        self.variables.insert(path.to_string(), v.clone());
        Ok(v)
    }
}

#[pymethods]
impl NativeSimulation {
    /// Instantiates and initialises `system`; the run then stands at its start time.
    #[new]
    #[pyo3(signature = (system, stop=None, algorithm=None, start=Vec::new(), record=None, record_interval=None, limits=Vec::new()))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        system: &NativeSystem,
        stop: Option<f64>,
        algorithm: Option<String>,
        start: Vec<(String, Vec<Bound<'_, PyAny>>)>,
        record: Option<Vec<String>>,
        record_interval: Option<f64>,
        limits: Vec<(String, Bound<'_, PyAny>)>,
    ) -> PyResult<Self> {
        let overrides = Overrides::new(stop, algorithm, start, record, record_interval, limits)?;
        let system = system.system.clone();
        let mut rows = Rows::new(None);
        let started = py.detach(|| {
            let mut execution = system.instantiate(&overrides.options)?;
            let mut observers: [&mut dyn Observer; 1] = [&mut rows];
            execution.start(&mut observers).map(|()| execution)
        });
        let execution = started.map_err(|e| failure(py, &e, &mut rows))?;
        let stop = execution.stop_time();
        Ok(NativeSimulation {
            inner: Mutex::new(Inner {
                execution: Some(execution),
                rows,
                variables: HashMap::new(),
                stop,
                summary: None,
            }),
        })
    }

    /// The time reached.
    #[getter]
    fn time(&self) -> PyResult<f64> {
        let inner = self.lock()?;
        Ok(match (&inner.execution, &inner.summary) {
            (Some(e), _) => e.time(),
            (None, Some(s)) => s.end_time,
            (None, None) => f64::NAN,
        })
    }

    /// The stop time.
    #[getter]
    fn stop_time(&self) -> PyResult<f64> {
        Ok(self.lock()?.stop)
    }

    /// The recorded column names.
    #[getter]
    fn columns(&self) -> PyResult<Vec<String>> {
        Ok(self.lock()?.rows.columns.clone())
    }

    /// Runs on to `until` (capped at the stop time) and pauses there; returns
    /// `(time, ended, terminated_by)`.
    fn advance(&self, py: Python<'_>, until: f64) -> PyResult<(f64, bool, Option<String>)> {
        let mut guard = self.lock()?;
        let inner = &mut *guard;
        let execution =
            inner.execution.as_mut().ok_or_else(|| PyRuntimeError::new_err("the simulation is finished"))?;
        let rows = &mut inner.rows;
        let advanced = py.detach(|| {
            let mut observers: [&mut dyn Observer; 1] = [rows];
            execution.advance_to(until, &mut observers)
        });
        match advanced {
            Ok(Advance::Paused(t)) => Ok((t, false, None)),
            Ok(Advance::Ended { time, terminated_by }) => Ok((time, true, terminated_by)),
            Err(e) => {
                let partial = inner.rows.snapshot(py).ok();
                Err(raise(py, &e, &mut inner.rows, partial))
            }
        }
    }

    /// The values of a variable: a flat float64 array for Float64 variables, else a list;
    /// with the variable's shape.
    fn get(&self, py: Python<'_>, path: &str) -> PyResult<(Py<PyAny>, Vec<usize>)> {
        let mut inner = self.lock()?;
        let v = inner.variable(py, path)?;
        let execution = inner.execution()?;
        let shape = v.shape().to_vec();
        if v.ty() == quadfmi_orchestrator::import::description::VarType::Float64 {
            let mut values = vec![0.0; v.len()];
            execution.get_f64(&v, &mut values).map_err(|e| to_py(py, &e, None))?;
            return Ok((PyArray1::from_vec(py, values).into_any().unbind(), shape));
        }
        let values = execution.get(&v).map_err(|e| to_py(py, &e, None))?;
        let objects: Vec<Py<PyAny>> = values.into_iter().map(|x| to_object(py, x)).collect::<PyResult<_>>()?;
        Ok((objects.into_pyobject(py)?.into_any().unbind(), shape))
    }

    /// Writes a variable: float64 values (any array-like, flattened row-major), or a list of
    /// Python scalars for other types.
    fn set(&self, py: Python<'_>, path: &str, values: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut inner = self.lock()?;
        let v = inner.variable(py, path)?;
        let execution = inner.execution()?;
        if let Ok(array) = values.cast::<PyArray1<f64>>() {
            let readonly = array.try_readonly()?;
            let slice = readonly.as_slice()?;
            return execution.set_f64(&v, slice).map_err(|e| to_py(py, &e, None));
        }
        let items: Vec<Bound<'_, PyAny>> = values.extract()?;
        let values: Vec<Value> = items.iter().map(value_of).collect::<PyResult<_>>()?;
        execution.set(&v, &values).map_err(|e| to_py(py, &e, None))
    }

    /// The rows recorded so far, as `(columns, rows)`.
    fn rows(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        self.lock()?.rows.snapshot(py)
    }

    /// Ends the run where it stands (terminating every unit); returns `(columns, rows)` and
    /// the summary.
    fn finish(&self, py: Python<'_>) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
        let mut guard = self.lock()?;
        let inner = &mut *guard;
        let execution = inner.execution.take().ok_or_else(|| PyRuntimeError::new_err("the simulation is finished"))?;
        let rows = &mut inner.rows;
        let finished = py.detach(|| {
            let mut observers: [&mut dyn Observer; 1] = [rows];
            execution.finish(Ok(()), &mut observers)
        });
        match finished {
            Ok(summary) => {
                let dict = summary_dict(py, &summary)?.into_any().unbind();
                inner.summary = Some(summary);
                Ok((inner.rows.snapshot(py)?, dict))
            }
            Err(e) => Err(failure(py, &e, &mut inner.rows)),
        }
    }
}
