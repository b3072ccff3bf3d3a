//! Thin FMI 2.0 co-simulation binding over `libloading`: a [`Slave`] for one instance, over the
//! function table of `fmi2_api`.

use std::ffi::{c_char, c_int, c_void};
use std::sync::Arc;

use crate::description::ModelDescription;
use crate::error::{Error, ErrorKind, Result};
use crate::fmi2_api::{Api, Fmi2Status};
use crate::fmu::{Fmu, InstanceOptions};
use crate::library::{
    c_string, check_status, exported, forward_log, require, SavedStates, StateCapability, StringExchange,
};
use crate::log::InstanceLog;
use crate::slave::{Slave, StateId, StepOutcome};

use quadfmi_fmi_types::fmi2::{
    Fmi2Boolean, Fmi2CallbackFunctions, Fmi2Component as Component, Fmi2FMUstate as FmuState, FMI2_CO_SIMULATION,
    FMI2_LAST_SUCCESSFUL_TIME, FMI2_TERMINATED,
};

const FMI2_OK: Fmi2Status = 0;
const FMI2_DISCARD: Fmi2Status = 2;

extern "C" {
    fn quadfmi_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: Fmi2Status,
        category: *const c_char,
        message: *const c_char,
        ...
    );
    fn quadfmi_fmi2_calloc(count: usize, size: usize) -> *mut c_void;
    fn quadfmi_fmi2_free(pointer: *mut c_void);
}

/// Called by the C shim with the finished message; `env` is the instance's [`InstanceLog`].
#[no_mangle]
extern "C" fn quadfmi_fmi2_log_message(
    env: *mut c_void,
    _instance: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the boxed InstanceLog handed to fmi2Instantiate, which outlives the
    // instance; the FMU passes NUL-terminated strings or null.
    unsafe { forward_log(env, status, category, message) }
}

/// One FMI 2.0 co-simulation instance.
pub struct Fmi2Slave {
    name: String,
    fmu: Arc<Fmu>,
    api: Arc<Api>,
    component: Component,
    // Kept alive and at a fixed address for as long as the FMU may call back.
    _callbacks: Box<Fmi2CallbackFunctions>,
    log: Box<InstanceLog>,
    states: SavedStates,
    bool_buffer: Vec<Fmi2Boolean>,
    strings: StringExchange,
    /// Whether fmi2SetupExperiment was called.
    experiment_set: bool,
}

// SAFETY: the FMI 2.0 standard allows an instance to be used from any thread as long as calls are
// not concurrent; `&mut self` on every call guarantees that.
unsafe impl Send for Fmi2Slave {}

impl Fmi2Slave {
    pub(crate) fn instantiate(
        fmu: Arc<Fmu>,
        api: Arc<Api>,
        name: &str,
        options: &InstanceOptions,
    ) -> Result<Fmi2Slave> {
        let md = fmu.description();
        let cs = md
            .co_simulation
            .as_ref()
            .ok_or_else(|| Error::new(ErrorKind::ModelDescription, "the FMU has no co-simulation interface"))?;
        let log = Box::new(InstanceLog::new(name, options.log_sink.clone()));
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger: Some(quadfmi_fmi2_logger),
            allocate_memory: Some(quadfmi_fmi2_calloc),
            free_memory: Some(quadfmi_fmi2_free),
            step_finished: None,
            component_environment: &*log as *const InstanceLog as *mut c_void,
        });
        let c_name = c_string(name)?;
        let guid = c_string(&md.token)?;
        let resources = c_string(&file_uri(&fmu.resources_dir()))?;
        // SAFETY: all pointers are valid NUL-terminated strings / a live callback struct.
        let component = unsafe {
            (api.instantiate)(
                c_name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                c_int::from(options.debug_logging),
            )
        };
        if component.is_null() {
            return Err(Error::new(
                ErrorKind::Fmu,
                format!("fmi2Instantiate of model '{}' returned NULL", cs.model_identifier),
            )
            .with_instance(name)
            .in_call("fmi2Instantiate")
            .with_log(log.take_recent()));
        }
        Ok(Fmi2Slave {
            name: name.to_string(),
            fmu,
            api,
            component,
            _callbacks: callbacks,
            log,
            states: SavedStates::default(),
            bool_buffer: Vec::new(),
            strings: StringExchange::default(),
            experiment_set: false,
        })
    }

    /// [`check_status`] of a call on this instance.
    #[inline]
    fn check(&self, call: &str, status: Fmi2Status) -> Result<()> {
        check_status(&self.name, &self.log, call, status)
    }

    /// [`Slave::do_step`] for a step that returned Discard: with fmi2Terminated the FMU asks to
    /// end the simulation; otherwise it is checked as any call is.
    #[cold]
    #[inline(never)]
    fn discarded_step(&mut self, t: f64) -> Result<StepOutcome> {
        let mut terminated: Fmi2Boolean = 0;
        // SAFETY: `self.component` is live (freed only on drop); the out pointer is a local of the type the call writes.
        let s = unsafe { (self.api.get_boolean_status)(self.component, FMI2_TERMINATED, &mut terminated) };
        if s == FMI2_OK && terminated != 0 {
            let mut reached = t;
            // SAFETY: `self.component` is live (freed only on drop); the out pointer is a local of the type the call writes.
            let s = unsafe { (self.api.get_real_status)(self.component, FMI2_LAST_SUCCESSFUL_TIME, &mut reached) };
            if s != FMI2_OK {
                reached = t;
            }
            self.log.clear();
            return Ok(StepOutcome::Terminated { reached });
        }
        self.check("fmi2DoStep", FMI2_DISCARD)?;
        Ok(StepOutcome::Complete)
    }
}

/// `file://` URI of a folder, with a trailing slash, percent-encoding what a URI path cannot hold.
pub(crate) fn file_uri(path: &std::path::Path) -> String {
    let mut uri = String::from("file://");
    for b in path.to_string_lossy().bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => uri.push(b as char),
            _ => uri.push_str(&format!("%{b:02X}")),
        }
    }
    if !uri.ends_with('/') {
        uri.push('/');
    }
    uri
}

fn check_len(call: &str, vrs: usize, values: usize) -> Result<()> {
    if vrs != values {
        return Err(Error::new(ErrorKind::Usage, format!("{vrs} value references but {values} values")).in_call(call));
    }
    Ok(())
}

impl Slave for Fmi2Slave {
    fn name(&self) -> &str {
        &self.name
    }

    fn description(&self) -> &ModelDescription {
        self.fmu.description()
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>, tolerance: Option<f64>) -> Result<()> {
        // SAFETY: component is a live instance.
        let status = unsafe {
            (self.api.setup_experiment)(
                self.component,
                c_int::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", status)?;
        self.experiment_set = true;
        Ok(())
    }

    fn enter_initialization(&mut self, start: f64, stop: Option<f64>, tolerance: Option<f64>) -> Result<()> {
        if !self.experiment_set {
            self.setup_experiment(start, stop, tolerance)?;
        }
        // SAFETY: `self.component` is live (freed only on drop); the call takes no pointer.
        let status = unsafe { (self.api.enter_initialization_mode)(self.component) };
        self.check("fmi2EnterInitializationMode", status)
    }

    fn exit_initialization(&mut self) -> Result<()> {
        // SAFETY: `self.component` is live (freed only on drop); the call takes no pointer.
        let status = unsafe { (self.api.exit_initialization_mode)(self.component) };
        self.check("fmi2ExitInitializationMode", status)
    }

    #[inline]
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome> {
        // SAFETY: `self.component` is live (freed only on drop); the arguments are plain values.
        let status = unsafe { (self.api.do_step)(self.component, t, h, 1) };
        if status == FMI2_DISCARD {
            return self.discarded_step(t);
        }
        self.check("fmi2DoStep", status)?;
        Ok(StepOutcome::Complete)
    }

    fn terminate(&mut self) -> Result<()> {
        // SAFETY: `self.component` is live (freed only on drop); the call takes no pointer.
        let status = unsafe { (self.api.terminate)(self.component) };
        self.check("fmi2Terminate", status)
    }

    fn get_f64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        check_len("fmi2GetReal", vrs.len(), values.len())?;
        // SAFETY: `self.component` is live (freed only on drop); check_len made `vrs` and `values` equally long, the length passed.
        let status = unsafe { (self.api.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check("fmi2GetReal", status)
    }

    fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        check_len("fmi2SetReal", vrs.len(), values.len())?;
        // SAFETY: `self.component` is live (freed only on drop); check_len made `vrs` and `values` equally long, the length passed.
        let status = unsafe { (self.api.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", status)
    }

    fn get_i32(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        check_len("fmi2GetInteger", vrs.len(), values.len())?;
        // SAFETY: `self.component` is live (freed only on drop); check_len made `vrs` and `values` equally long, the length passed.
        let status = unsafe { (self.api.get_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check("fmi2GetInteger", status)
    }

    fn set_i32(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        check_len("fmi2SetInteger", vrs.len(), values.len())?;
        // SAFETY: `self.component` is live (freed only on drop); check_len made `vrs` and `values` equally long, the length passed.
        let status = unsafe { (self.api.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetInteger", status)
    }

    fn get_bool(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<()> {
        check_len("fmi2GetBoolean", vrs.len(), values.len())?;
        self.bool_buffer.resize(vrs.len(), 0);
        // SAFETY: `self.component` is live (freed only on drop); `vrs` and `bool_buffer` both hold vrs.len() elements (check_len, resize/extend).
        let status =
            unsafe { (self.api.get_boolean)(self.component, vrs.as_ptr(), vrs.len(), self.bool_buffer.as_mut_ptr()) };
        self.check("fmi2GetBoolean", status)?;
        for (v, b) in values.iter_mut().zip(&self.bool_buffer) {
            *v = *b != 0;
        }
        Ok(())
    }

    fn set_bool(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        check_len("fmi2SetBoolean", vrs.len(), values.len())?;
        self.bool_buffer.clear();
        self.bool_buffer.extend(values.iter().map(|&b| Fmi2Boolean::from(b)));
        // SAFETY: `self.component` is live (freed only on drop); `vrs` and `bool_buffer` both hold vrs.len() elements (check_len, resize/extend).
        let status =
            unsafe { (self.api.set_boolean)(self.component, vrs.as_ptr(), vrs.len(), self.bool_buffer.as_ptr()) };
        self.check("fmi2SetBoolean", status)
    }

    fn get_string(&mut self, vrs: &[u32], values: &mut [String]) -> Result<()> {
        check_len("fmi2GetString", vrs.len(), values.len())?;
        let slots = self.strings.slots(vrs.len());
        // SAFETY: `self.component` is live (freed only on drop); `vrs` and the vrs.len() slots from StringExchange::slots are valid for their lengths.
        let status = unsafe { (self.api.get_string)(self.component, vrs.as_ptr(), vrs.len(), slots) };
        self.check("fmi2GetString", status)?;
        // SAFETY: the FMU returns NUL-terminated strings valid until its next call.
        unsafe { self.strings.read(values) };
        Ok(())
    }

    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Result<()> {
        check_len("fmi2SetString", vrs.len(), values.len())?;
        let strings = self.strings.write(values)?;
        // SAFETY: `self.component` is live (freed only on drop); `vrs` and the C strings from StringExchange::write stay valid during the call.
        let status = unsafe { (self.api.set_string)(self.component, vrs.as_ptr(), vrs.len(), strings) };
        self.check("fmi2SetString", status)
    }

    fn save_state(&mut self) -> Result<StateId> {
        require(self.fmu.description(), &self.name, StateCapability::GetAndSet)?;
        let mut state: FmuState = std::ptr::null_mut();
        // SAFETY: `self.component` is live (freed only on drop); `state` is a local the call writes the new state into.
        let status = unsafe { (self.api.get_fmu_state)(self.component, &mut state) };
        self.check("fmi2GetFMUstate", status)?;
        Ok(self.states.add(state))
    }

    fn restore_state(&mut self, id: StateId) -> Result<()> {
        let state = self.states.get(id, &self.name)?;
        // SAFETY: `self.component` is live (freed only on drop); `state` came from this instance and is still held (a released one leaves SavedStates).
        let status = unsafe { (self.api.set_fmu_state)(self.component, state) };
        self.check("fmi2SetFMUstate", status)
    }

    fn serialize_state(&mut self, id: StateId) -> Result<Vec<u8>> {
        require(self.fmu.description(), &self.name, StateCapability::Serialize)?;
        let size_of = exported(self.api.serialized_fmu_state_size, "fmi2SerializedFMUstateSize", &self.name)?;
        let serialize = exported(self.api.serialize_fmu_state, "fmi2SerializeFMUstate", &self.name)?;
        let state = self.states.get(id, &self.name)?;
        let mut size = 0usize;
        // SAFETY: `self.component` is live (freed only on drop); `state` came from this instance and is still held; `size` is a local the call writes.
        let status = unsafe { size_of(self.component, state, &mut size) };
        self.check("fmi2SerializedFMUstateSize", status)?;
        let mut bytes = crate::library::state_buffer(size, &self.name)?;
        // SAFETY: as above; `bytes` holds `size` writable bytes.
        let status = unsafe { serialize(self.component, state, bytes.as_mut_ptr(), size) };
        self.check("fmi2SerializeFMUstate", status)?;
        Ok(bytes)
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<StateId> {
        require(self.fmu.description(), &self.name, StateCapability::Serialize)?;
        require(self.fmu.description(), &self.name, StateCapability::GetAndSet)?;
        let deserialize = exported(self.api.deserialize_fmu_state, "fmi2DeSerializeFMUstate", &self.name)?;
        let mut state: FmuState = std::ptr::null_mut();
        // SAFETY: `self.component` is live (freed only on drop); `bytes` is valid for its length; `state` is a local the call writes the new state into.
        let status = unsafe { deserialize(self.component, bytes.as_ptr(), bytes.len(), &mut state) };
        self.check("fmi2DeSerializeFMUstate", status)?;
        if state.is_null() {
            let call = "fmi2DeSerializeFMUstate";
            return Err(
                Error::new(ErrorKind::Fmu, format!("{call} returned OK but no state")).with_instance(&self.name)
            );
        }
        Ok(self.states.add(state))
    }

    fn release_state(&mut self, id: StateId) -> Result<()> {
        if let Some(mut state) = self.states.take(id)? {
            // SAFETY: `self.component` is live (freed only on drop); `state` came from this instance and was taken out of SavedStates, so it is freed once.
            let status = unsafe { (self.api.free_fmu_state)(self.component, &mut state) };
            self.check("fmi2FreeFMUstate", status)?;
        }
        Ok(())
    }
}

impl Drop for Fmi2Slave {
    fn drop(&mut self) {
        for mut state in self.states.drain() {
            // SAFETY: the state belongs to this live instance.
            unsafe { (self.api.free_fmu_state)(self.component, &mut state) };
        }
        // SAFETY: the component is live and freed exactly once.
        unsafe { (self.api.free_instance)(self.component) };
    }
}
