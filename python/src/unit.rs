//! A unit written in Python, joining a system beside FMU instances as an
//! `quadfmi_fmi_import::Slave`. Its object declares `inputs` and `outputs` (name → shape, `()` for a
//! scalar) and has `step(t, dt, inputs) -> outputs`, the outputs at `t + dt`; optional
//! `start(t, inputs) -> outputs` gives those at the start time (zeros otherwise), and an
//! optional `output(t, inputs) -> outputs` makes its outputs depend directly on its inputs
//! (computed whenever the master reads them after setting inputs, as a sampled controller
//! FMU does; `step` then only advances its state). Variables are Float64; the description
//! is that of an FMI 3.0 unit with array variables.

use std::cell::RefCell;
use std::sync::Arc;

use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use quadfmi_fmi_import::description::{
    Causality, CoSimulation, DefaultExperiment, Dimension, ModelDescription, VarType, Variability, Variable,
};
use quadfmi_fmi_import::slave::{Slave, StateId, StepOutcome};
use quadfmi_fmi_import::{Error, ErrorKind, FmiVersion, Result};
use quadfmi_system::ExtraUnit;

/// One declared variable: its name, shape and place in the unit's values.
#[derive(Clone, Debug)]
struct Port {
    name: String,
    shape: Vec<usize>,
    offset: usize,
    len: usize,
}

/// The declared variables of a Python unit.
#[derive(Clone, Debug)]
struct Ports {
    inputs: Vec<Port>,
    outputs: Vec<Port>,
}

fn ports_of(object: &Bound<'_, PyAny>, attribute: &str) -> PyResult<Vec<Port>> {
    let declared = object.getattr(attribute)?;
    let declared = declared.cast::<PyDict>().map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err(format!("a unit's `{attribute}` must be a dict of name -> shape"))
    })?;
    let mut ports = Vec::new();
    let mut offset = 0;
    for (name, shape) in declared.iter() {
        let name: String = name.extract()?;
        let shape: Vec<usize> =
            if let Ok(n) = shape.extract::<usize>() { vec![n] } else { shape.extract::<Vec<usize>>()? };
        let len = shape.iter().product::<usize>();
        if len == 0 || name.is_empty() || name.contains(['.', '[']) {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "{attribute} '{name}': a name without '.' or '[' and a shape with no zero size"
            )));
        }
        ports.push(Port { name, shape, offset, len });
        offset += len;
    }
    Ok(ports)
}

fn variable(port: &Port, vr: u32, causality: Causality) -> Variable {
    let variability = if causality == Causality::Input { Variability::Continuous } else { Variability::Discrete };
    let start = if causality == Causality::Input { vec!["0".into(); port.len] } else { Vec::new() };
    Variable::new(&port.name, vr, VarType::Float64, causality, variability)
        .with_start(start)
        .with_dimensions(port.shape.iter().map(|&n| Dimension::Fixed(n)).collect())
}

fn description(name: &str, ports: &Ports, feedthrough: bool) -> ModelDescription {
    let mut variables = Vec::new();
    for p in &ports.inputs {
        variables.push(variable(p, variables.len() as u32, Causality::Input));
    }
    let inputs: Vec<usize> = (0..variables.len()).collect();
    let mut outputs = Vec::new();
    for p in &ports.outputs {
        outputs.push((variables.len(), Some(if feedthrough { inputs.clone() } else { Vec::new() })));
        variables.push(variable(p, variables.len() as u32, Causality::Output));
    }
    ModelDescription {
        fmi_version: FmiVersion::Fmi3,
        model_name: name.to_string(),
        token: String::new(),
        description: Some("a unit written in Python".into()),
        generation_tool: None,
        co_simulation: Some(CoSimulation { can_handle_variable_step_size: true, ..CoSimulation::default() }),
        default_experiment: DefaultExperiment::default(),
        log_categories: Vec::new(),
        variables,
        outputs,
        index: Default::default(),
    }
}

/// The unit `name` stepping every `period` seconds, from `object`.
pub fn extra_unit(py: Python<'_>, name: String, period: f64, object: Py<PyAny>) -> PyResult<ExtraUnit> {
    let bound = object.bind(py);
    let ports = Ports { inputs: ports_of(bound, "inputs")?, outputs: ports_of(bound, "outputs")? };
    let feedthrough = bound.hasattr("output")?;
    let description = Arc::new(description(&name, &ports, feedthrough));
    let asarray: Py<PyAny> = py.import("numpy")?.getattr("asarray")?.unbind();
    let (unit_name, md) = (name.clone(), description.clone());
    let instantiate = Arc::new(move || -> Result<Box<dyn Slave>> {
        Python::attach(|py| {
            Ok(Box::new(PythonUnit {
                name: unit_name.clone(),
                object: object.clone_ref(py),
                asarray: asarray.clone_ref(py),
                md: md.clone(),
                ports: ports.clone(),
                inputs: vec![0.0; ports.inputs.iter().map(|p| p.len).sum()],
                outputs: vec![0.0; ports.outputs.iter().map(|p| p.len).sum()],
                feedthrough,
                fresh: false,
                t: 0.0,
            }) as Box<dyn Slave>)
        })
    });
    Ok(ExtraUnit { name, period, description, instantiate })
}

struct PythonUnit {
    name: String,
    object: Py<PyAny>,
    asarray: Py<PyAny>,
    md: Arc<ModelDescription>,
    ports: Ports,
    inputs: Vec<f64>,
    outputs: Vec<f64>,
    feedthrough: bool,
    /// Whether `outputs` are those of the current time and inputs.
    fresh: bool,
    t: f64,
}

thread_local! {
    /// The first exception a unit written in Python raised during the current call into the
    /// master (see [`catching`]).
    static CAUGHT: RefCell<Option<PyErr>> = const { RefCell::new(None) };
}

/// What a unit written in Python raised while the master ran: the call into the master raises
/// it as itself when it is not an `Exception` (KeyboardInterrupt, SystemExit, GeneratorExit),
/// else as the cause of the master's error.
#[derive(Default)]
pub struct Caught(pub Option<PyErr>);

/// Runs `f`, a call into the master that may call units written in Python on this thread,
/// and returns with its result the first exception they raised. Calls nest: a unit's
/// `step` that runs another system keeps its own run's exception apart.
pub fn catching<T>(f: impl FnOnce() -> T) -> (T, Caught) {
    let outer = CAUGHT.with(|c| c.borrow_mut().take());
    let result = f();
    let caught = CAUGHT.with(|c| std::mem::replace(&mut *c.borrow_mut(), outer));
    (result, Caught(caught))
}

fn python_error(py: Python<'_>, call: &str, e: PyErr) -> Error {
    let kind = e.get_type(py).name().map_or_else(|_| "Exception".to_string(), |n| n.to_string());
    let error = Error::new(ErrorKind::Fmu, format!("{kind}: {}", e.value(py))).in_call(call);
    CAUGHT.with(|c| {
        let mut caught = c.borrow_mut();
        if caught.is_none() {
            *caught = Some(e);
        }
    });
    error
}

impl PythonUnit {
    /// The inputs as a dict of floats and arrays of their shapes.
    fn input_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for p in &self.ports.inputs {
            let values = &self.inputs[p.offset..p.offset + p.len];
            if p.shape.is_empty() {
                d.set_item(&p.name, values[0])?;
            } else {
                let array = numpy::PyArray1::from_slice(py, values).reshape(p.shape.clone())?;
                d.set_item(&p.name, array)?;
            }
        }
        Ok(d)
    }

    /// Calls `method` with `args` followed by the inputs; takes the outputs from its result
    /// unless `keep` (a `step` of a feedthrough unit returns nothing that counts).
    fn call(&mut self, method: &str, args: &[f64], keep: bool) -> Result<()> {
        Python::attach(|py| {
            let inputs = self.input_dict(py).map_err(|e| python_error(py, method, e))?;
            let mut all: Vec<Bound<'_, PyAny>> =
                args.iter().map(|&x| pyo3::types::PyFloat::new(py, x).into_any()).collect();
            all.push(inputs.into_any());
            let args = PyTuple::new(py, all).map_err(|e| python_error(py, method, e))?;
            let returned = self.object.bind(py).call_method1(method, args).map_err(|e| python_error(py, method, e))?;
            if keep {
                return Ok(());
            }
            self.take_outputs(py, method, &returned)
        })
    }

    fn take_outputs(&mut self, py: Python<'_>, method: &str, returned: &Bound<'_, PyAny>) -> Result<()> {
        let bad = |m: String| Error::new(ErrorKind::Fmu, m).in_call(method);
        for p in &self.ports.outputs {
            let value =
                returned.get_item(&p.name).map_err(|_| bad(format!("returned no value for output '{}'", p.name)))?;
            let target = &mut self.outputs[p.offset..p.offset + p.len];
            if p.shape.is_empty() {
                target[0] = value
                    .extract::<f64>()
                    .map_err(|_| bad(format!("output '{}' must be a float, got {value}", p.name)))?;
                continue;
            }
            let array = self.asarray.bind(py).call1((value, "float64")).map_err(|e| python_error(py, method, e))?;
            let array = array
                .cast::<PyArrayDyn<f64>>()
                .map_err(|_| bad(format!("output '{}' is not an array of numbers", p.name)))?;
            if array.len() != p.len {
                return Err(bad(format!(
                    "output '{}' has {} values; its shape {:?} needs {}",
                    p.name,
                    array.len(),
                    p.shape,
                    p.len
                )));
            }
            let readonly = array.try_readonly().map_err(|e| python_error(py, method, e.into()))?;
            match readonly.as_slice() {
                Ok(slice) => target.copy_from_slice(slice),
                // Not contiguous: element by element, row-major.
                Err(_) => target.iter_mut().zip(readonly.as_array().iter()).for_each(|(t, &x)| *t = x),
            }
        }
        if let Some(x) = self.outputs.iter().find(|x| !x.is_finite()) {
            return Err(bad(format!("returned a value that is not finite ({x})")));
        }
        Ok(())
    }

    /// Makes `outputs` those of the current time and inputs.
    fn refresh(&mut self) -> Result<()> {
        if self.fresh {
            return Ok(());
        }
        if self.feedthrough {
            self.call("output", &[self.t], false)?;
        } else if Python::attach(|py| self.object.bind(py).hasattr("start").map_err(|e| python_error(py, "start", e)))?
        {
            self.call("start", &[self.t], false)?;
        }
        self.fresh = true;
        Ok(())
    }

    /// Value ranges of `vrs` in `self.inputs` (`inputs`) or `self.outputs`.
    fn ranges(&self, vrs: &[u32]) -> Result<Vec<(bool, std::ops::Range<usize>)>> {
        let n_in = self.ports.inputs.len();
        vrs.iter()
            .map(|&vr| {
                let vr = vr as usize;
                if vr < n_in {
                    let p = &self.ports.inputs[vr];
                    Ok((true, p.offset..p.offset + p.len))
                } else if let Some(p) = self.ports.outputs.get(vr - n_in) {
                    Ok((false, p.offset..p.offset + p.len))
                } else {
                    Err(Error::new(ErrorKind::Usage, format!("unit '{}' has no value reference {vr}", self.name)))
                }
            })
            .collect()
    }
}

impl Slave for PythonUnit {
    fn name(&self) -> &str {
        &self.name
    }

    fn description(&self) -> &ModelDescription {
        &self.md
    }

    fn enter_initialization(&mut self, start: f64, _stop: Option<f64>, _tolerance: Option<f64>) -> Result<()> {
        self.t = start;
        self.fresh = false;
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<()> {
        self.refresh()
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome> {
        // A feedthrough unit's outputs at t come from `output`; make sure it saw these inputs.
        self.refresh()?;
        let keep = self.feedthrough;
        self.call("step", &[t, h], keep)?;
        self.t = t + h;
        // A feedthrough unit computes its outputs at the new time when next read.
        self.fresh = !self.feedthrough;
        Ok(StepOutcome::Complete)
    }

    fn terminate(&mut self) -> Result<()> {
        Python::attach(|py| {
            let object = self.object.bind(py);
            if object.hasattr("terminate").map_err(|e| python_error(py, "terminate", e))? {
                object.call_method0("terminate").map_err(|e| python_error(py, "terminate", e))?;
            }
            Ok(())
        })
    }

    fn get_f64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        let ranges = self.ranges(vrs)?;
        if ranges.iter().any(|(input, _)| !input) {
            self.refresh()?;
        }
        let mut at = 0;
        for (input, r) in ranges {
            let source = if input { &self.inputs[r] } else { &self.outputs[r] };
            let Some(target) = values.get_mut(at..at + source.len()) else {
                return Err(Error::new(ErrorKind::Usage, "too few values for the value references"));
            };
            target.copy_from_slice(source);
            at += source.len();
        }
        Ok(())
    }

    fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        let mut at = 0;
        for (input, r) in self.ranges(vrs)? {
            if !input {
                return Err(Error::new(ErrorKind::Usage, format!("unit '{}': outputs cannot be set", self.name)));
            }
            let Some(source) = values.get(at..at + r.len()) else {
                return Err(Error::new(ErrorKind::Usage, "too few values for the value references"));
            };
            at += r.len();
            if self.inputs[r.clone()] != *source {
                self.inputs[r].copy_from_slice(source);
                if self.feedthrough {
                    self.fresh = false;
                }
            }
        }
        Ok(())
    }

    // Its variables are Float64: the other types keep the trait's refusals, which name it.

    fn save_state(&mut self) -> Result<StateId> {
        Err(Error::new(ErrorKind::Usage, "a unit written in Python cannot save its state"))
    }
    fn restore_state(&mut self, _: StateId) -> Result<()> {
        Err(Error::new(ErrorKind::Usage, "a unit written in Python cannot restore a state"))
    }
    fn release_state(&mut self, _: StateId) -> Result<()> {
        Ok(())
    }
}
