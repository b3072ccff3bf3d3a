//! Thin FMI 3.0 co-simulation binding over `libloading`: a [`Slave`] for one instance, over the
//! function table of `fmi3_api`.

use std::ffi::{c_char, c_void};
use std::sync::Arc;

use crate::description::ModelDescription;
use crate::early_return::{finish_step, Attempt};
use crate::error::{Error, ErrorKind, Result};
use crate::fmi3_api::{Api, Fmi3Status};
use crate::fmu::{Fmu, InstanceOptions};
use crate::library::{
    c_string, check_status, exported, forward_log, require, SavedStates, StateCapability, StringExchange,
};
use crate::log::InstanceLog;
use crate::slave::{Slave, StateId, StepOutcome};

use quadfmi_fmi_types::fmi3::{Fmi3FMUState as FmuState, Fmi3Instance as Instance};

/// FMI 3.0 logger; `env` is the instance's [`InstanceLog`].
unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: Fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the boxed InstanceLog handed to fmi3InstantiateCoSimulation, which outlives the
    // instance; the FMU passes NUL-terminated strings or null.
    unsafe { forward_log(env, status, category, message) }
}

/// One FMI 3.0 co-simulation instance.
pub struct Fmi3Slave {
    name: String,
    fmu: Arc<Fmu>,
    api: Arc<Api>,
    instance: Instance,
    log: Box<InstanceLog>,
    states: SavedStates,
    can_handle_variable_step_size: bool,
    strings: StringExchange,
}

// SAFETY: the FMI 3.0 standard allows an instance to be used from any thread as long as calls are
// not concurrent; `&mut self` on every call guarantees that.
unsafe impl Send for Fmi3Slave {}

impl Fmi3Slave {
    pub(crate) fn instantiate(
        fmu: Arc<Fmu>,
        api: Arc<Api>,
        name: &str,
        options: &InstanceOptions,
    ) -> Result<Fmi3Slave> {
        let md = fmu.description();
        let cs = md
            .co_simulation
            .as_ref()
            .ok_or_else(|| Error::new(ErrorKind::ModelDescription, "the FMU has no co-simulation interface"))?;
        let can_handle_variable_step_size = cs.can_handle_variable_step_size;
        let log = Box::new(InstanceLog::new(name, options.log_sink.clone()));
        let c_name = c_string(name)?;
        let token = c_string(&md.token)?;
        // FMI 3.0 wants a native path ending in a separator.
        let mut resources = fmu.resources_dir().to_string_lossy().into_owned();
        if !resources.ends_with('/') {
            resources.push('/');
        }
        let resources = c_string(&resources)?;
        // SAFETY: valid strings, the boxed log outlives the instance, no intermediate update.
        let instance = unsafe {
            (api.instantiate)(
                c_name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                options.debug_logging,
                false,
                false,
                std::ptr::null(),
                0,
                &*log as *const InstanceLog as *mut c_void,
                log_message,
                None,
            )
        };
        if instance.is_null() {
            return Err(Error::new(
                ErrorKind::Fmu,
                format!("fmi3InstantiateCoSimulation of model '{}' returned NULL", cs.model_identifier),
            )
            .with_instance(name)
            .in_call("fmi3InstantiateCoSimulation")
            .with_log(log.take_recent()));
        }
        Ok(Fmi3Slave {
            name: name.to_string(),
            fmu,
            api,
            instance,
            log,
            states: SavedStates::default(),
            can_handle_variable_step_size,
            strings: StringExchange::default(),
        })
    }

    /// [`check_status`] of a call on this instance.
    #[inline]
    fn check(&self, call: &str, status: Fmi3Status) -> Result<()> {
        check_status(&self.name, &self.log, call, status)
    }

    /// One fmi3DoStep call from `t` by `h`.
    #[inline]
    fn attempt_step(&mut self, t: f64, h: f64) -> Result<Attempt> {
        let mut event = false;
        let mut terminate = false;
        let mut early = false;
        let mut last = t;
        // SAFETY: `self.instance` is live (freed only on drop); the out pointers are locals of the types the call writes.
        let status =
            unsafe { (self.api.do_step)(self.instance, t, h, true, &mut event, &mut terminate, &mut early, &mut last) };
        self.check("fmi3DoStep", status)?;
        Ok(Attempt { terminate, early, last_successful_time: last })
    }

    /// The rest of a step from `t` by `h` whose first attempt returned early or asked to end
    /// the simulation (see [`early_return`](super::early_return)).
    #[cold]
    #[inline(never)]
    fn conclude_step(&mut self, t: f64, h: f64, attempt: Attempt) -> Result<StepOutcome> {
        let variable_step_size = self.can_handle_variable_step_size;
        finish_step(t, h, attempt, variable_step_size, |from, step| self.attempt_step(from, step))
            .map_err(|e| e.with_instance(&self.name))
    }
}

impl Slave for Fmi3Slave {
    fn name(&self) -> &str {
        &self.name
    }

    fn description(&self) -> &ModelDescription {
        self.fmu.description()
    }

    fn enter_initialization(&mut self, start: f64, stop: Option<f64>, tolerance: Option<f64>) -> Result<()> {
        // SAFETY: the instance is live.
        let status = unsafe {
            (self.api.enter_initialization_mode)(
                self.instance,
                tolerance.is_some(),
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi3EnterInitializationMode", status)
    }

    fn exit_initialization(&mut self) -> Result<()> {
        // SAFETY: `self.instance` is live (freed only on drop); the call takes no pointer.
        let status = unsafe { (self.api.exit_initialization_mode)(self.instance) };
        self.check("fmi3ExitInitializationMode", status)
    }

    #[inline]
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome> {
        let attempt = self.attempt_step(t, h)?;
        if !attempt.terminate && !attempt.early {
            return Ok(StepOutcome::Complete);
        }
        self.conclude_step(t, h, attempt)
    }

    fn terminate(&mut self) -> Result<()> {
        // SAFETY: `self.instance` is live (freed only on drop); the call takes no pointer.
        let status = unsafe { (self.api.terminate)(self.instance) };
        self.check("fmi3Terminate", status)
    }

    fn get_f64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        // SAFETY: `self.instance` is live (freed only on drop); `vrs` and `values` are valid for the lengths passed with them.
        let status = unsafe {
            (self.api.get_float64)(self.instance, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), values.len())
        };
        self.check("fmi3GetFloat64", status)
    }

    fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        // SAFETY: `self.instance` is live (freed only on drop); `vrs` and `values` are valid for the lengths passed with them.
        let status =
            unsafe { (self.api.set_float64)(self.instance, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) };
        self.check("fmi3SetFloat64", status)
    }

    fn get_i32(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        // SAFETY: `self.instance` is live (freed only on drop); `vrs` and `values` are valid for the lengths passed with them.
        let status =
            unsafe { (self.api.get_int32)(self.instance, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), values.len()) };
        self.check("fmi3GetInt32", status)
    }

    fn set_i32(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        // SAFETY: `self.instance` is live (freed only on drop); `vrs` and `values` are valid for the lengths passed with them.
        let status =
            unsafe { (self.api.set_int32)(self.instance, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) };
        self.check("fmi3SetInt32", status)
    }

    fn get_bool(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<()> {
        // SAFETY: `self.instance` is live (freed only on drop); `vrs` and `values` are valid for the lengths passed with them.
        let status = unsafe {
            (self.api.get_boolean)(self.instance, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), values.len())
        };
        self.check("fmi3GetBoolean", status)
    }

    fn set_bool(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        // SAFETY: `self.instance` is live (freed only on drop); `vrs` and `values` are valid for the lengths passed with them.
        let status =
            unsafe { (self.api.set_boolean)(self.instance, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) };
        self.check("fmi3SetBoolean", status)
    }

    fn get_string(&mut self, vrs: &[u32], values: &mut [String]) -> Result<()> {
        let slots = self.strings.slots(values.len());
        // SAFETY: `self.instance` is live (freed only on drop); `vrs` and the values.len() slots from StringExchange::slots are valid for their lengths.
        let status = unsafe { (self.api.get_string)(self.instance, vrs.as_ptr(), vrs.len(), slots, values.len()) };
        self.check("fmi3GetString", status)?;
        // SAFETY: the FMU returns NUL-terminated strings valid until its next call.
        unsafe { self.strings.read(values) };
        Ok(())
    }

    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Result<()> {
        let strings = self.strings.write(values)?;
        // SAFETY: `self.instance` is live (freed only on drop); `vrs` and the C strings from StringExchange::write stay valid during the call.
        let status = unsafe { (self.api.set_string)(self.instance, vrs.as_ptr(), vrs.len(), strings, values.len()) };
        self.check("fmi3SetString", status)
    }

    fn save_state(&mut self) -> Result<StateId> {
        require(self.fmu.description(), &self.name, StateCapability::GetAndSet)?;
        let mut state: FmuState = std::ptr::null_mut();
        // SAFETY: `self.instance` is live (freed only on drop); `state` is a local the call writes the new state into.
        let status = unsafe { (self.api.get_fmu_state)(self.instance, &mut state) };
        self.check("fmi3GetFMUState", status)?;
        Ok(self.states.add(state))
    }

    fn restore_state(&mut self, id: StateId) -> Result<()> {
        let state = self.states.get(id, &self.name)?;
        // SAFETY: `self.instance` is live (freed only on drop); `state` came from this instance and is still held (a released one leaves SavedStates).
        let status = unsafe { (self.api.set_fmu_state)(self.instance, state) };
        self.check("fmi3SetFMUState", status)
    }

    fn serialize_state(&mut self, id: StateId) -> Result<Vec<u8>> {
        require(self.fmu.description(), &self.name, StateCapability::Serialize)?;
        let size_of = exported(self.api.serialized_fmu_state_size, "fmi3SerializedFMUStateSize", &self.name)?;
        let serialize = exported(self.api.serialize_fmu_state, "fmi3SerializeFMUState", &self.name)?;
        let state = self.states.get(id, &self.name)?;
        let mut size = 0usize;
        // SAFETY: `self.instance` is live (freed only on drop); `state` came from this instance and is still held; `size` is a local the call writes.
        let status = unsafe { size_of(self.instance, state, &mut size) };
        self.check("fmi3SerializedFMUStateSize", status)?;
        let mut bytes = crate::library::state_buffer(size, &self.name)?;
        // SAFETY: as above; `bytes` holds `size` writable bytes.
        let status = unsafe { serialize(self.instance, state, bytes.as_mut_ptr(), size) };
        self.check("fmi3SerializeFMUState", status)?;
        Ok(bytes)
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<StateId> {
        require(self.fmu.description(), &self.name, StateCapability::Serialize)?;
        require(self.fmu.description(), &self.name, StateCapability::GetAndSet)?;
        let deserialize = exported(self.api.deserialize_fmu_state, "fmi3DeserializeFMUState", &self.name)?;
        let mut state: FmuState = std::ptr::null_mut();
        // SAFETY: `self.instance` is live (freed only on drop); `bytes` is valid for its length; `state` is a local the call writes the new state into.
        let status = unsafe { deserialize(self.instance, bytes.as_ptr(), bytes.len(), &mut state) };
        self.check("fmi3DeserializeFMUState", status)?;
        if state.is_null() {
            let call = "fmi3DeserializeFMUState";
            return Err(
                Error::new(ErrorKind::Fmu, format!("{call} returned OK but no state")).with_instance(&self.name)
            );
        }
        Ok(self.states.add(state))
    }

    fn release_state(&mut self, id: StateId) -> Result<()> {
        if let Some(mut state) = self.states.take(id)? {
            // SAFETY: `self.instance` is live (freed only on drop); `state` came from this instance and was taken out of SavedStates, so it is freed once.
            let status = unsafe { (self.api.free_fmu_state)(self.instance, &mut state) };
            self.check("fmi3FreeFMUState", status)?;
        }
        Ok(())
    }
}

impl Drop for Fmi3Slave {
    fn drop(&mut self) {
        for mut state in self.states.drain() {
            // SAFETY: the state belongs to this live instance.
            unsafe { (self.api.free_fmu_state)(self.instance, &mut state) };
        }
        // SAFETY: the instance is live and freed exactly once.
        unsafe { (self.api.free_instance)(self.instance) };
    }
}
