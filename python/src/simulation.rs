//! A run advanced piece by piece from Python: `advance(until)` runs on with the GIL released
//! and pauses before anything happens at `until`; between pieces any variable can be read,
//! and unconnected inputs and tunable parameters written, with the master's own rules (see
//! `quadfmi_master::execution`'s access). Advancing allocates nothing per step.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Condvar, Mutex, MutexGuard, PoisonError};
use std::thread::ThreadId;
use std::time::Duration;

use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use quadfmi_fmi_import::variables::Value;
use quadfmi_master::{Advance, ColumnNames, Execution, Observer, RunSummary, SystemState, VariableRef};

use crate::errors::to_py;
use crate::rows::Rows;
use crate::run::{failure, raise, summary_dict, Overrides};
use crate::system::NativeSystem;
use crate::unit::{catching, Caught};
use crate::values::{to_object, value_of};

/// How often a thread waiting for another's advance looks for Ctrl-C.
const WAIT_CHECK: Duration = Duration::from_millis(50);

struct Inner {
    /// `None` once finished.
    execution: Option<Execution>,
    rows: Rows,
    variables: HashMap<String, VariableRef>,
    summary: Option<RunSummary>,
    /// The states saved with `save_state`, by index; `None` once released.
    states: Vec<Option<SystemState>>,
}

/// Who may use the run: `inner` is taken out by the call using it and put back when it is
/// done, so no lock is held while Python runs (a unit's `step`, a progress callback).
struct Slot {
    inner: Option<Box<Inner>>,
    /// The thread whose call holds `inner`, and what that call does.
    holder: Option<(ThreadId, &'static str)>,
}

/// A started run of a system (see the Python `quadfmi.Simulation`).
///
/// A call from another thread while one advances waits for it (with the GIL released, and
/// Ctrl-C heard); a call from the thread that holds the run (a unit's `step` calling back
/// into the simulation that is stepping it) raises at once. `time`, `stop_time` and `columns`
/// never wait.
#[pyclass(module = "quadfmi._native")]
pub struct NativeSimulation {
    slot: Mutex<Slot>,
    returned: Condvar,
    /// The time reached, as the bits of an f64: where the run stands between calls, the time
    /// of the last recorded row while it advances.
    time: AtomicU64,
    stop: f64,
    columns: Vec<String>,
}

/// The run, held by one call; put back when dropped (also when unwinding from a panic).
struct Held<'a> {
    sim: &'a NativeSimulation,
    inner: Option<Box<Inner>>,
}

impl std::ops::Deref for Held<'_> {
    type Target = Inner;
    fn deref(&self) -> &Inner {
        self.inner.as_deref().expect("held until dropped")
    }
}

impl std::ops::DerefMut for Held<'_> {
    fn deref_mut(&mut self) -> &mut Inner {
        self.inner.as_deref_mut().expect("held until dropped")
    }
}

impl Drop for Held<'_> {
    fn drop(&mut self) {
        let mut slot = self.sim.slot();
        slot.inner = self.inner.take();
        slot.holder = None;
        drop(slot);
        self.sim.returned.notify_all();
    }
}

impl NativeSimulation {
    fn slot(&self) -> MutexGuard<'_, Slot> {
        // Only this file's short critical sections take the lock; none of them panics.
        self.slot.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The run, for a call that `does` something with it: waits while another thread uses it,
    /// raises at once when this thread does (a re-entry from Python code it runs).
    fn hold(&self, py: Python<'_>, does: &'static str) -> PyResult<Held<'_>> {
        let me = std::thread::current().id();
        loop {
            {
                let mut slot = self.slot();
                if let Some(inner) = slot.inner.take() {
                    slot.holder = Some((me, does));
                    return Ok(Held { sim: self, inner: Some(inner) });
                }
                if let Some((holder, busy)) = slot.holder {
                    if holder == me {
                        return Err(PyRuntimeError::new_err(format!(
                            "Simulation is already {busy} (re-entered from a Unit's step or another of its \
                             methods): a Unit cannot call back into the Simulation that runs it, except to \
                             read `time`, `stop_time` and `columns`"
                        )));
                    }
                }
            }
            py.detach(|| {
                let slot = self.slot();
                let _ = self.returned.wait_timeout_while(slot, WAIT_CHECK, |s| s.inner.is_none());
            });
            py.check_signals()?;
        }
    }

    fn set_time(&self, t: f64) {
        self.time.store(t.to_bits(), Ordering::Relaxed);
    }
}

impl Inner {
    fn execution(&mut self) -> PyResult<&mut Execution> {
        self.execution.as_mut().ok_or_else(|| PyRuntimeError::new_err("the simulation is finished"))
    }

    /// Saved state `index` and the run it goes back into.
    fn state(&mut self, index: usize) -> PyResult<(&SystemState, &mut Execution)> {
        let state = self.states.get(index).and_then(Option::as_ref).ok_or_else(|| released(index))?;
        let execution = self.execution.as_mut().ok_or_else(|| PyRuntimeError::new_err("the simulation is finished"))?;
        Ok((state, execution))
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

/// The rows of an advance, publishing the time of each row as the simulation's `time`.
struct Live<'a> {
    rows: &'a mut Rows,
    time: &'a AtomicU64,
}

impl Observer for Live<'_> {
    fn start(&mut self, columns: &ColumnNames) -> quadfmi_fmi_import::Result<()> {
        self.rows.start(columns)
    }

    fn record(&mut self, time: f64, values: &[f64]) -> quadfmi_fmi_import::Result<()> {
        self.time.store(time.to_bits(), Ordering::Relaxed);
        self.rows.record(time, values)
    }

    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        self.rows.finish()
    }

    fn progress(&mut self, tick: u64, total: u64) {
        self.rows.progress(tick, total)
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
        let (started, caught) = catching(|| {
            py.detach(|| {
                let mut execution = system.instantiate(&overrides.options)?;
                let mut observers: [&mut dyn Observer; 1] = [&mut rows];
                execution.start(&mut observers).map(|()| execution)
            })
        });
        let execution = started.map_err(|e| failure(py, &e, &mut rows, caught))?;
        let stop = execution.stop_time();
        let time = execution.time();
        Ok(NativeSimulation {
            columns: rows.columns.clone(),
            slot: Mutex::new(Slot {
                inner: Some(Box::new(Inner {
                    execution: Some(execution),
                    rows,
                    variables: HashMap::new(),
                    summary: None,
                    states: Vec::new(),
                })),
                holder: None,
            }),
            returned: Condvar::new(),
            time: AtomicU64::new(time.to_bits()),
            stop,
        })
    }

    /// The time reached; while another thread (or a unit's `step`) advances the run, the time
    /// of the last row recorded. Never waits.
    #[getter]
    fn time(&self) -> f64 {
        f64::from_bits(self.time.load(Ordering::Relaxed))
    }

    /// The stop time.
    #[getter]
    fn stop_time(&self) -> f64 {
        self.stop
    }

    /// The recorded column names.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.columns.clone()
    }

    /// Runs on to `until` (capped at the stop time) and pauses there; returns
    /// `(time, ended, terminated_by)`.
    fn advance(&self, py: Python<'_>, until: f64) -> PyResult<(f64, bool, Option<String>)> {
        let mut held = self.hold(py, "advancing")?;
        let inner = &mut *held;
        let execution =
            inner.execution.as_mut().ok_or_else(|| PyRuntimeError::new_err("the simulation is finished"))?;
        let rows = &mut inner.rows;
        let (advanced, caught) = catching(|| {
            py.detach(|| {
                let mut live = Live { rows, time: &self.time };
                let mut observers: [&mut dyn Observer; 1] = [&mut live];
                execution.advance_to(until, &mut observers)
            })
        });
        self.set_time(execution.time());
        match advanced {
            Ok(Advance::Paused(t)) => Ok((t, false, None)),
            Ok(Advance::Ended { time, terminated_by }) => Ok((time, true, terminated_by)),
            Err(e) => {
                let partial = inner.rows.snapshot(py).ok();
                Err(raise(py, &e, &mut inner.rows, partial, caught))
            }
        }
    }

    /// The values of a variable: a flat float64 array for Float64 variables, else a list;
    /// with the variable's shape.
    fn get(&self, py: Python<'_>, path: &str) -> PyResult<(Py<PyAny>, Vec<usize>)> {
        let mut inner = self.hold(py, "reading a variable")?;
        let v = inner.variable(py, path)?;
        let execution = inner.execution()?;
        let shape = v.shape().to_vec();
        if v.ty() == quadfmi_fmi_import::description::VarType::Float64 {
            let mut values = vec![0.0; v.len()];
            let (read, caught) = catching(|| execution.get_f64(&v, &mut values));
            read.map_err(|e| unit_failure(py, &e, caught))?;
            return Ok((PyArray1::from_vec(py, values).into_any().unbind(), shape));
        }
        let (values, caught) = catching(|| execution.get(&v));
        let values = values.map_err(|e| unit_failure(py, &e, caught))?;
        let objects: Vec<Py<PyAny>> = values.into_iter().map(|x| to_object(py, x)).collect::<PyResult<_>>()?;
        Ok((objects.into_pyobject(py)?.into_any().unbind(), shape))
    }

    /// Writes a variable: float64 values (any array-like, flattened row-major), or a list of
    /// Python scalars for other types.
    fn set(&self, py: Python<'_>, path: &str, values: &Bound<'_, PyAny>) -> PyResult<()> {
        // The values first: converting them may run Python code, which must not find the run held.
        let values = match values.cast::<PyArray1<f64>>() {
            Ok(array) => Written::Floats(array.try_readonly()?.as_slice()?.to_vec()),
            Err(_) => {
                let items: Vec<Bound<'_, PyAny>> = values.extract()?;
                Written::Values(items.iter().map(value_of).collect::<PyResult<_>>()?)
            }
        };
        let mut inner = self.hold(py, "writing a variable")?;
        let v = inner.variable(py, path)?;
        let execution = inner.execution()?;
        match values {
            Written::Floats(floats) => execution.set_f64(&v, &floats),
            Written::Values(values) => execution.set(&v, &values),
        }
        .map_err(|e| to_py(py, &e, None))
    }

    /// Saves the state of the whole paused run; returns `(index, time)` of the saved state.
    fn save_state(&self, py: Python<'_>) -> PyResult<(usize, f64)> {
        let mut held = self.hold(py, "saving its state")?;
        let inner = &mut *held;
        let execution = inner.execution()?;
        let (saved, caught) = catching(|| py.detach(|| execution.save_state()));
        let state = saved.map_err(|e| unit_failure(py, &e, caught))?;
        let time = state.time();
        inner.states.push(Some(state));
        Ok((inner.states.len() - 1, time))
    }

    /// Goes back to saved state `index`; the rows recorded since are dropped.
    fn restore_state(&self, py: Python<'_>, index: usize) -> PyResult<f64> {
        let mut held = self.hold(py, "restoring a state")?;
        let inner = &mut *held;
        let (state, execution) = inner.state(index)?;
        let (restored, caught) = catching(|| py.detach(|| execution.restore_state(state)));
        restored.map_err(|e| unit_failure(py, &e, caught))?;
        let (time, rows) = (state.time(), state.rows());
        inner.rows.truncate(rows);
        self.set_time(time);
        Ok(time)
    }

    /// The bytes of saved state `index`, for `restore_bytes` of a run of the same system.
    fn state_bytes(&self, py: Python<'_>, index: usize) -> PyResult<Py<pyo3::types::PyBytes>> {
        let mut held = self.hold(py, "serializing a state")?;
        let inner = &mut *held;
        let (state, execution) = inner.state(index)?;
        let (bytes, caught) = catching(|| py.detach(|| execution.state_to_bytes(state)));
        let bytes = bytes.map_err(|e| unit_failure(py, &e, caught))?;
        Ok(pyo3::types::PyBytes::new(py, &bytes).unbind())
    }

    /// Goes to the state in `bytes` (saved from a run of the same system, also in another
    /// process); the rows recorded after its time are dropped. Returns its time.
    fn restore_bytes(&self, py: Python<'_>, bytes: Vec<u8>) -> PyResult<f64> {
        let mut held = self.hold(py, "restoring a state")?;
        let inner = &mut *held;
        let execution = inner.execution()?;
        let (restored, caught) = catching(|| {
            py.detach(|| {
                let state = execution.state_from_bytes(&bytes)?;
                let restored = execution.restore_state(&state);
                let at = (state.time(), state.rows());
                execution.release_state(state)?;
                restored.map(|()| at)
            })
        });
        let (time, rows) = restored.map_err(|e| unit_failure(py, &e, caught))?;
        inner.rows.truncate(rows);
        self.set_time(time);
        Ok(time)
    }

    /// Frees saved state `index` (its units' copies); it cannot be restored after.
    fn release_state(&self, py: Python<'_>, index: usize) -> PyResult<()> {
        let mut held = self.hold(py, "releasing a state")?;
        let inner = &mut *held;
        let Some(state) = inner.states.get_mut(index).and_then(Option::take) else {
            return Ok(());
        };
        let execution = inner.execution()?;
        execution.release_state(state).map_err(|e| to_py(py, &e, None))
    }

    /// The rows recorded so far, as `(columns, rows)`.
    fn rows(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        self.hold(py, "copying its rows")?.rows.snapshot(py)
    }

    /// Ends the run where it stands (terminating every unit); returns `(columns, rows)` and
    /// the summary.
    fn finish(&self, py: Python<'_>) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
        let mut held = self.hold(py, "finishing")?;
        let inner = &mut *held;
        let execution = inner.execution.take().ok_or_else(|| PyRuntimeError::new_err("the simulation is finished"))?;
        let rows = &mut inner.rows;
        let (finished, caught) = catching(|| {
            py.detach(|| {
                let mut observers: [&mut dyn Observer; 1] = [rows];
                execution.finish(Ok(()), &mut observers)
            })
        });
        match finished {
            Ok(summary) => {
                self.set_time(summary.end_time);
                let dict = summary_dict(py, &summary)?.into_any().unbind();
                inner.summary = Some(summary);
                Ok((inner.rows.snapshot(py)?, dict))
            }
            Err(e) => Err(failure(py, &e, &mut inner.rows, caught)),
        }
    }
}

/// The error of using a state that was released (or never saved).
fn released(index: usize) -> PyErr {
    PyRuntimeError::new_err(format!("saved state #{index} was released (or belongs to another simulation)"))
}

/// Values to write: float64 ones, or Python scalars of any type.
enum Written {
    Floats(Vec<f64>),
    Values(Vec<Value>),
}

/// The exception of a unit failing while a variable is read from Python: what it raised
/// when that is not an `Exception` (SystemExit, KeyboardInterrupt), else the master's error
/// caused by it.
fn unit_failure(py: Python<'_>, e: &quadfmi_fmi_import::Error, caught: Caught) -> PyErr {
    crate::run::chained(py, to_py(py, e, None), caught)
}
