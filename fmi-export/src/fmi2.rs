//! FMI 2.0 co-simulation: the C types of `fmi2FunctionTypes.h` and one generic function per
//! entry point. [`crate::export_fmu!`] wraps each in a `#[no_mangle] extern "C"` symbol.
//! These functions only convert arguments and statuses; the core is [`crate::instance`].
//!
//! Every function catches panics, refuses a null or foreign instance pointer, checks the
//! state machine and refuses null arrays with a non-zero length.
#![allow(clippy::missing_safety_doc)] // One contract for all: the FMI 2.0 standard's.

use std::ffi::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

use quadfmi_fmi_types::FmiVersion;

use crate::c_args::{opt_str, out, req_str, slice_in, slice_out, str_array};
use crate::failure::{CallResult, Failure};
use crate::fmu_state;
use crate::instance::{refuse_freed, Instance, Scalar};
use crate::logger::{Logger, Status};
use crate::model::{InstanceContext, Model};
use crate::resource;
pub use quadfmi_fmi_types::fmi2::*;

use crate::state::{Function, State};

/// Runs `body` on the instance behind `c`: catches panics, validates the pointer, checks the
/// state machine, logs failures.
unsafe fn with_instance<M: Model>(
    c: Fmi2Component,
    name: &str,
    function: Function,
    body: impl FnOnce(&mut Instance<M>) -> CallResult<Status>,
) -> Fmi2Status {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the importer passes what fmi2Instantiate returned, or garbage we try to catch.
        match unsafe { Instance::<M>::from_raw(c, FmiVersion::Fmi2) } {
            Some(instance) => instance.run(name, function, body),
            None => {
                refuse_freed(c, name);
                Status::Error
            }
        }
    }));
    outcome.unwrap_or(Status::Error).into()
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: checks the interface type and the GUID; NULL (with a log message) on
/// any failure.
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let callbacks = if functions.is_null() {
            None
        } else {
            // SAFETY: non-null; the importer passes a valid struct.
            Some(unsafe { *functions })
        };
        let (callback, env) = match callbacks {
            Some(cb) => (cb.logger, cb.component_environment),
            None => (None, null_mut()),
        };
        // SAFETY: importer strings are NUL-terminated.
        let name = unsafe { opt_str(instance_name, "instanceName") }.ok().flatten().unwrap_or("");
        let logger = Logger::fmi2(callback, env, name, logging_on != FMI2_FALSE);
        // SAFETY: as above.
        match unsafe { instantiate_checked::<M>(name, fmu_type, guid, resource_location, &logger) } {
            Ok(ptr) => ptr,
            Err(failure) => {
                logger.status(failure.status, &format!("fmi2Instantiate: {}", failure.message));
                null_mut()
            }
        }
    }));
    outcome.unwrap_or(null_mut())
}

unsafe fn instantiate_checked<M: Model>(
    name: &str,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    resource_location: Fmi2String,
    logger: &Logger,
) -> CallResult<Fmi2Component> {
    if name.is_empty() {
        return Err(Failure::error("instanceName is null or empty"));
    }
    if fmu_type != FMI2_CO_SIMULATION {
        return Err(Failure::error(format!(
            "fmuType {fmu_type} requested, but this FMU implements co-simulation (1) only"
        )));
    }
    let expected = M::info().instantiation_token;
    // SAFETY: importer strings are NUL-terminated.
    let guid = unsafe { req_str(guid, "fmuGUID") }?;
    if guid != expected {
        return Err(Failure::error(format!("GUID mismatch: this FMU is '{expected}', got '{guid}'")));
    }
    // SAFETY: as above.
    let location = unsafe { opt_str(resource_location, "fmuResourceLocation") }?;
    let resource_dir = match location.filter(|l| !l.is_empty()) {
        None => None,
        Some(uri) => match resource::from_file_uri(uri) {
            Ok(path) => Some(path),
            Err(why) => {
                logger.status(Status::Warning, &format!("fmi2Instantiate: {why}; no resources"));
                None
            }
        },
    };
    let ctx = InstanceContext { instance_name: name.to_string(), resource_dir };
    let instance = Instance::<M>::new(FmiVersion::Fmi2, ctx, logger.clone())
        .map_err(|why| Failure::error(format!("creating the model: {why}")))?;
    Ok(instance.into_raw())
}

/// `fmi2FreeInstance`.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    // SAFETY: the importer passes what fmi2Instantiate returned; it is not used afterwards.
    let _ = catch_unwind(|| unsafe { Instance::<M>::free(c, FmiVersion::Fmi2, "fmi2FreeInstance") });
}

/// `fmi2SetDebugLogging`.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SetDebugLogging", Function::Fmi2SetDebugLogging, |inst| {
        // SAFETY: importer arrays hold n_categories strings.
        let categories = unsafe { str_array(categories, n_categories, "categories") }?;
        inst.logger
            .set_debug_logging(logging_on != FMI2_FALSE, &categories)
            .map_err(|e| Failure::error(e.to_string()))?;
        Ok(Status::Ok)
    })
}

/// `fmi2SetupExperiment`. The tolerance is ignored: the models step with fixed methods.
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SetupExperiment", Function::Fmi2SetupExperiment, |inst| {
        let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
        inst.setup_experiment(start_time, stop)
    })
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2EnterInitializationMode", Function::Fmi2EnterInitializationMode, |inst| {
        inst.enter_initialization()
    })
}

/// `fmi2ExitInitializationMode`.
pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2ExitInitializationMode", Function::Fmi2ExitInitializationMode, |inst| {
        inst.exit_initialization()
    })
}

/// `fmi2Terminate`.
pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2Terminate", Function::Fmi2Terminate, |inst| inst.terminate())
}

/// `fmi2Reset`.
pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2Reset", Function::Fmi2Reset, |inst| inst.reset())
}

/// A get of a type the importer and the model share (Real, Integer): one generic body.
unsafe fn get_values<M: Model, T: Scalar>(
    c: Fmi2Component,
    name: &str,
    function: Function,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
) -> Fmi2Status {
    with_instance::<M>(c, name, function, |inst| {
        // SAFETY: importer arrays hold nvr elements.
        let (vrs, out) = unsafe { (slice_in(vr, nvr, "vr[]")?, slice_out(value, nvr, "value[]")?) };
        inst.get_into(vrs, out)?;
        Ok(Status::Ok)
    })
}

/// A set of such a type: one generic body.
unsafe fn set_values<M: Model, T: Scalar>(
    c: Fmi2Component,
    name: &str,
    function: Function,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
) -> Fmi2Status {
    with_instance::<M>(c, name, function, |inst| {
        // SAFETY: importer arrays hold nvr elements.
        let (vrs, values) = unsafe { (slice_in(vr, nvr, "vr[]")?, slice_in(value, nvr, "value[]")?) };
        inst.set_from(vrs, values)
    })
}

/// `fmi2GetReal`.
pub unsafe fn get_real<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe { get_values::<M, _>(c, "fmi2GetReal", Function::Fmi2GetReal, vr, nvr, value) }
}

/// `fmi2GetInteger`.
pub unsafe fn get_integer<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe { get_values::<M, _>(c, "fmi2GetInteger", Function::Fmi2GetInteger, vr, nvr, value) }
}

/// `fmi2GetBoolean`.
pub unsafe fn get_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetBoolean", Function::Fmi2GetBoolean, |inst| {
        // SAFETY: importer arrays hold nvr elements.
        let (vrs, out) = unsafe { (slice_in(vr, nvr, "vr[]")?, slice_out(value, nvr, "value[]")?) };
        inst.get_each(vrs, |i, v: bool| out[i] = if v { FMI2_TRUE } else { FMI2_FALSE })?;
        Ok(Status::Ok)
    })
}

/// `fmi2GetString`: the strings stay valid until the next call on this instance.
pub unsafe fn get_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetString", Function::Fmi2GetString, |inst| {
        // SAFETY: importer arrays hold nvr elements.
        let (vrs, out) = unsafe { (slice_in(vr, nvr, "vr[]")?, slice_out(value, nvr, "value[]")?) };
        let strings = inst.get_strings(vrs)?;
        for (o, s) in out.iter_mut().zip(strings) {
            *o = s.as_ptr();
        }
        Ok(Status::Ok)
    })
}

/// `fmi2SetReal`: every value is checked (finite, settable, in range) before any is applied.
pub unsafe fn set_real<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe { set_values::<M, _>(c, "fmi2SetReal", Function::Fmi2SetReal, vr, nvr, value) }
}

/// `fmi2SetInteger`.
pub unsafe fn set_integer<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe { set_values::<M, _>(c, "fmi2SetInteger", Function::Fmi2SetInteger, vr, nvr, value) }
}

/// `fmi2SetBoolean`.
pub unsafe fn set_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SetBoolean", Function::Fmi2SetBoolean, |inst| {
        // SAFETY: importer arrays hold nvr elements.
        let (vrs, values) = unsafe { (slice_in(vr, nvr, "vr[]")?, slice_in(value, nvr, "value[]")?) };
        inst.set_each(vrs, values.len(), |i| values[i] != FMI2_FALSE)
    })
}

/// `fmi2SetString`.
pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SetString", Function::Fmi2SetString, |inst| {
        // SAFETY: importer arrays hold nvr elements, each a NUL-terminated string.
        let (vrs, values) = unsafe { (slice_in(vr, nvr, "vr[]")?, str_array(value, nvr, "value[]")?) };
        inst.set(vrs, values.into_iter().map(str::to_string).collect())
    })
}

/// `fmi2GetFMUstate`: a new state, or the one at `*state` overwritten.
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FMUstate) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetFMUstate", Function::Fmi2GetFMUstate, |inst| {
        // SAFETY: the importer passes a writable pointer to null or a state of this FMU.
        unsafe { fmu_state::get(&inst.core, state, "FMUstate") }
    })
}

/// `fmi2SetFMUstate`: restores model, time and state machine.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FMUstate) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SetFMUstate", Function::Fmi2SetFMUstate, |inst| {
        // SAFETY: the importer passes a state from fmi2GetFMUstate.
        unsafe { fmu_state::set(&mut inst.core, state) }
    })
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL.
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FMUstate) -> Fmi2Status {
    with_instance::<M>(c, "fmi2FreeFMUstate", Function::Fmi2FreeFMUstate, |_| {
        // SAFETY: the importer passes a writable pointer to a state from this FMU.
        unsafe { fmu_state::free_slot::<M>(state, "FMUstate") }
    })
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FMUstate,
    size: *mut usize,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SerializedFMUstateSize", Function::Fmi2SerializedFMUstateSize, |_| {
        // SAFETY: the importer passes a state from this FMU and a writable size.
        unsafe { fmu_state::serialized_size::<M>(state, size) }
    })
}

/// `fmi2SerializeFMUstate`.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FMUstate,
    serialized_state: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SerializeFMUstate", Function::Fmi2SerializeFMUstate, |_| {
        // SAFETY: the importer passes a state from this FMU and `size` writable bytes.
        unsafe { fmu_state::serialize_into::<M>(state, serialized_state.cast(), size) }
    })
}

/// `fmi2DeSerializeFMUstate`: refuses bytes of another format or another FMU.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    serialized_state: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FMUstate,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2DeSerializeFMUstate", Function::Fmi2DeSerializeFMUstate, |_| {
        // SAFETY: the importer passes `size` readable bytes and a writable state slot.
        unsafe { fmu_state::deserialize_from::<M>(serialized_state.cast(), size, state) }
    })
}

/// `fmi2GetDirectionalDerivative`: not provided (`providesDirectionalDerivative="false"`).
pub unsafe fn get_directional_derivative<M: Model>(
    c: Fmi2Component,
    _v_unknown_ref: *const Fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetDirectionalDerivative", Function::Fmi2GetDirectionalDerivative, |_| {
        Err(Failure::error("this FMU does not provide directional derivatives"))
    })
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs="false"`).
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SetRealInputDerivatives", Function::Fmi2SetRealInputDerivatives, |_| {
        Err(Failure::error("this FMU cannot interpolate inputs (canInterpolateInputs=\"false\")"))
    })
}

/// `fmi2GetRealOutputDerivatives`: not supported (`maxOutputDerivativeOrder="0"`).
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetRealOutputDerivatives", Function::Fmi2GetRealOutputDerivatives, |_| {
        Err(Failure::error("this FMU provides no output derivatives (maxOutputDerivativeOrder=\"0\")"))
    })
}

/// `fmi2DoStep`: synchronous; Discard from the model leads to stepFailed.
pub unsafe fn do_step<M: Model>(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2DoStep", Function::Fmi2DoStep, |inst| {
        let result = inst.do_step(current_communication_point, communication_step_size);
        if matches!(&result, Err(f) if f.status == Status::Discard) {
            inst.core.state = State::StepFailed;
        }
        result
    })
}

/// `fmi2CancelStep`: there is never a step to cancel.
pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2CancelStep", Function::Fmi2CancelStep, |_| {
        Err(Failure::error("fmi2DoStep is synchronous; there is no step to cancel"))
    })
}

fn no_such_status(kind: Fmi2StatusKind) -> Failure {
    let what = match kind {
        FMI2_DO_STEP_STATUS | FMI2_PENDING_STATUS => {
            "fmi2DoStep is synchronous and never returns fmi2Pending".to_string()
        }
        FMI2_LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime is a Real status".to_string(),
        FMI2_TERMINATED => "fmi2Terminated is a Boolean status".to_string(),
        other => format!("unknown status kind {other}"),
    };
    Failure::discard(what)
}

/// `fmi2GetStatus`.
pub unsafe fn get_status<M: Model>(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut c_int) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetStatus", Function::Fmi2GetStatus, |_| {
        // SAFETY: the importer passes a writable pointer.
        unsafe { out(value, "value") }?;
        Err(no_such_status(kind))
    })
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the instance's time.
pub unsafe fn get_real_status<M: Model>(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut Fmi2Real) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetRealStatus", Function::Fmi2GetRealStatus, |inst| {
        // SAFETY: the importer passes a writable pointer.
        let value = unsafe { out(value, "value") }?;
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return Err(no_such_status(kind));
        }
        *value = inst.core.time;
        Ok(Status::Ok)
    })
}

/// `fmi2GetIntegerStatus`: FMI 2.0 defines no Integer status.
pub unsafe fn get_integer_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetIntegerStatus", Function::Fmi2GetIntegerStatus, |_| {
        // SAFETY: the importer passes a writable pointer.
        unsafe { out(value, "value") }?;
        Err(no_such_status(kind))
    })
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false (the FMU never asks to stop).
pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetBooleanStatus", Function::Fmi2GetBooleanStatus, |_| {
        // SAFETY: the importer passes a writable pointer.
        let value = unsafe { out(value, "value") }?;
        if kind != FMI2_TERMINATED {
            return Err(no_such_status(kind));
        }
        *value = FMI2_FALSE;
        Ok(Status::Ok)
    })
}

/// `fmi2GetStringStatus`: there is never a pending step to describe.
pub unsafe fn get_string_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetStringStatus", Function::Fmi2GetStringStatus, |_| {
        // SAFETY: the importer passes a writable pointer.
        unsafe { out(value, "value") }?;
        Err(no_such_status(kind))
    })
}

/// Any FMI 2.0 model-exchange function: refused with a message naming it.
pub unsafe fn unsupported<M: Model>(c: Fmi2Component, name: &str) -> Fmi2Status {
    with_instance::<M>(c, name, Function::Fmi2Unsupported, |_| {
        Err(Failure::error("this FMU implements FMI 2.0 co-simulation only"))
    })
}
