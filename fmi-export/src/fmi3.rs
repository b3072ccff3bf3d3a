//! FMI 3.0 co-simulation: the C types of `fmi3FunctionTypes.h` and one generic function per
//! entry point. [`crate::export_fmu!`] wraps each in a `#[no_mangle] extern "C"` symbol.
//! Model exchange, scheduled execution, clocks and the value types this layer does not use
//! are exported too and refuse every call with a message.
#![allow(clippy::missing_safety_doc)] // One contract for all: the FMI 3.0 standard's.

use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

use quadfmi_fmi_types::FmiVersion;

use crate::c_args::{opt_str, req_str, slice_in, slice_out, str_array};
use crate::failure::{CallResult, Failure};
use crate::fmu_state;
use crate::instance::{refuse_freed, Instance, Scalar};
use crate::logger::{Logger, Status};
use crate::model::{InstanceContext, Model};
use crate::resource;
pub use quadfmi_fmi_types::fmi3::*;

use crate::state::Function;

unsafe fn with_instance<M: Model>(
    instance: Fmi3Instance,
    name: &str,
    function: Function,
    body: impl FnOnce(&mut Instance<M>) -> CallResult<Status>,
) -> Fmi3Status {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the importer passes what fmi3InstantiateCoSimulation returned.
        match unsafe { Instance::<M>::from_raw(instance, FmiVersion::Fmi3) } {
            Some(inst) => inst.run(name, function, body),
            None => {
                refuse_freed(instance, name);
                Status::Error
            }
        }
    }));
    outcome.unwrap_or(Status::Error).into()
}

/// `fmi3GetVersion`.
pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3InstantiateCoSimulation`: checks the token and refuses event mode; NULL (with a log
/// message) on any failure.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    _early_return_allowed: Fmi3Boolean,
    required_intermediate_variables: *const Fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3Logger>,
    _intermediate_update: Fmi3IntermediateUpdateCallback,
) -> Fmi3Instance {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: importer strings are NUL-terminated.
        let name = unsafe { opt_str(instance_name, "instanceName") }.ok().flatten().unwrap_or("");
        let logger = Logger::fmi3(log_message, instance_environment, name, logging_on);
        let checked = (|| {
            if name.is_empty() {
                return Err(Failure::error("instanceName is null or empty"));
            }
            let expected = M::info().instantiation_token;
            // SAFETY: as above.
            let token = unsafe { req_str(instantiation_token, "instantiationToken") }?;
            if token != expected {
                return Err(Failure::error(format!(
                    "instantiation token mismatch: this FMU is '{expected}', got '{token}'"
                )));
            }
            if event_mode_used {
                return Err(Failure::error("eventModeUsed requested, but hasEventMode=\"false\""));
            }
            // SAFETY: importer arrays hold n elements.
            unsafe {
                slice_in(
                    required_intermediate_variables,
                    n_required_intermediate_variables,
                    "requiredIntermediateVariables",
                )
            }?;
            // SAFETY: as above.
            let resource_dir = unsafe { opt_str(resource_path, "resourcePath") }?
                .filter(|p| !p.is_empty())
                .map(resource::from_native_path);
            let ctx = InstanceContext { instance_name: name.to_string(), resource_dir };
            Instance::<M>::new(FmiVersion::Fmi3, ctx, logger.clone())
                .map(Instance::into_raw)
                .map_err(|why| Failure::error(format!("creating the model: {why}")))
        })();
        checked.unwrap_or_else(|failure| {
            logger.status(failure.status, &format!("fmi3InstantiateCoSimulation: {}", failure.message));
            null_mut()
        })
    }));
    outcome.unwrap_or(null_mut())
}

fn refuse_instantiate(name: &str, env: Fmi3InstanceEnvironment, log_message: Option<Fmi3Logger>) -> Fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        Logger::fmi3(log_message, env, "", true)
            .status(Status::Error, &format!("{name}: this FMU implements FMI 3.0 co-simulation only"))
    }));
    null_mut()
}

/// `fmi3InstantiateModelExchange`: always NULL.
pub unsafe fn instantiate_model_exchange(
    _instance_name: Fmi3String,
    _instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    _logging_on: Fmi3Boolean,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3Logger>,
) -> Fmi3Instance {
    refuse_instantiate("fmi3InstantiateModelExchange", instance_environment, log_message)
}

/// `fmi3InstantiateScheduledExecution`: always NULL.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_scheduled_execution(
    _instance_name: Fmi3String,
    _instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    _logging_on: Fmi3Boolean,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3Logger>,
    _clock_update: Fmi3ClockUpdateCallback,
    _lock_preemption: Fmi3PreemptionCallback,
    _unlock_preemption: Fmi3PreemptionCallback,
) -> Fmi3Instance {
    refuse_instantiate("fmi3InstantiateScheduledExecution", instance_environment, log_message)
}

/// `fmi3FreeInstance`.
pub unsafe fn free_instance<M: Model>(instance: Fmi3Instance) {
    // SAFETY: the importer passes what it instantiated; it is not used afterwards.
    let _ = catch_unwind(|| unsafe { Instance::<M>::free(instance, FmiVersion::Fmi3, "fmi3FreeInstance") });
}

/// `fmi3SetDebugLogging`.
pub unsafe fn set_debug_logging<M: Model>(
    instance: Fmi3Instance,
    logging_on: Fmi3Boolean,
    n_categories: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3SetDebugLogging", Function::Fmi3SetDebugLogging, |inst| {
        // SAFETY: importer arrays hold n_categories strings.
        let categories = unsafe { str_array(categories, n_categories, "categories") }?;
        inst.logger.set_debug_logging(logging_on, &categories).map_err(|e| Failure::error(e.to_string()))?;
        Ok(Status::Ok)
    })
}

/// `fmi3EnterInitializationMode`. The tolerance is ignored: the models step with fixed methods.
pub unsafe fn enter_initialization_mode<M: Model>(
    instance: Fmi3Instance,
    _tolerance_defined: Fmi3Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi3Boolean,
    stop_time: f64,
) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3EnterInitializationMode", Function::Fmi3EnterInitializationMode, |inst| {
        inst.setup_experiment(start_time, stop_time_defined.then_some(stop_time))?;
        inst.enter_initialization()
    })
}

/// `fmi3ExitInitializationMode`: goes to Step Mode (no event mode).
pub unsafe fn exit_initialization_mode<M: Model>(instance: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3ExitInitializationMode", Function::Fmi3ExitInitializationMode, |inst| {
        inst.exit_initialization()
    })
}

/// `fmi3EnterEventMode`: refused (`hasEventMode="false"`).
pub unsafe fn enter_event_mode<M: Model>(instance: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3EnterEventMode", Function::Fmi3EnterEventMode, |_| {
        Err(Failure::error("this FMU has no event mode (hasEventMode=\"false\")"))
    })
}

/// `fmi3Terminate`.
pub unsafe fn terminate<M: Model>(instance: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3Terminate", Function::Fmi3Terminate, |inst| inst.terminate())
}

/// `fmi3Reset`.
pub unsafe fn reset<M: Model>(instance: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3Reset", Function::Fmi3Reset, |inst| inst.reset())
}

/// Reads `n_values` elements of type `T` into `values`.
unsafe fn get_values<M: Model, T: Scalar>(
    instance: Fmi3Instance,
    name: &str,
    function: Function,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *mut T,
    n_values: usize,
) -> Fmi3Status {
    with_instance::<M>(instance, name, function, |inst| {
        // SAFETY: importer arrays hold n_vrs and n_values elements.
        let (vrs, out) =
            unsafe { (slice_in(vrs, n_vrs, "valueReferences[]")?, slice_out(values, n_values, "values[]")?) };
        inst.get_into(vrs, out)?;
        Ok(Status::Ok)
    })
}

/// `fmi3GetFloat64`: arrays are returned whole, row-major.
pub unsafe fn get_float64<M: Model>(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *mut f64,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded; `values` holds n_values elements.
    unsafe { get_values::<M, f64>(instance, "fmi3GetFloat64", Function::Fmi3GetFloat64, vrs, n_vrs, values, n_values) }
}

/// `fmi3GetInt32`.
pub unsafe fn get_int32<M: Model>(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *mut i32,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded; `values` holds n_values elements.
    unsafe { get_values::<M, i32>(instance, "fmi3GetInt32", Function::Fmi3GetInt32, vrs, n_vrs, values, n_values) }
}

/// `fmi3GetBoolean`.
pub unsafe fn get_boolean<M: Model>(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *mut Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded; `values` holds n_values elements.
    unsafe { get_values::<M, bool>(instance, "fmi3GetBoolean", Function::Fmi3GetBoolean, vrs, n_vrs, values, n_values) }
}

/// `fmi3GetString`: the strings stay valid until the next call on this instance.
pub unsafe fn get_string<M: Model>(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *mut Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3GetString", Function::Fmi3GetString, |inst| {
        // SAFETY: importer arrays hold n_vrs / n_values elements.
        let vrs = unsafe { slice_in(vrs, n_vrs, "valueReferences[]") }?;
        let count = inst.element_count(vrs, crate::VarType::String)?;
        if count != n_values {
            return Err(Failure::error(format!(
                "nValues = {n_values}, but the value references have {count} elements"
            )));
        }
        // SAFETY: as above.
        let out = unsafe { slice_out(values, n_values, "values[]") }?;
        for (o, s) in out.iter_mut().zip(inst.get_strings(vrs)?) {
            *o = s.as_ptr();
        }
        Ok(Status::Ok)
    })
}

/// Writes `n_values` elements of type `T` taken as they are.
unsafe fn set_slice<M: Model, T: Scalar>(
    instance: Fmi3Instance,
    name: &str,
    function: Function,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *const T,
    n_values: usize,
) -> Fmi3Status {
    with_instance::<M>(instance, name, function, |inst| {
        // SAFETY: importer arrays hold n_vrs / n_values elements.
        let (vrs, values) =
            unsafe { (slice_in(vrs, n_vrs, "valueReferences[]")?, slice_in(values, n_values, "values[]")?) };
        inst.set_from(vrs, values)
    })
}

/// Writes `n_values` elements of type `T`, element `i` taking `value(values[i])`.
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<M: Model, T: Scalar, C: Copy>(
    instance: Fmi3Instance,
    name: &str,
    function: Function,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *const C,
    n_values: usize,
    value: impl Fn(C) -> T,
) -> Fmi3Status {
    with_instance::<M>(instance, name, function, |inst| {
        // SAFETY: importer arrays hold n_vrs / n_values elements.
        let vrs = unsafe { slice_in(vrs, n_vrs, "valueReferences[]") }?;
        // SAFETY: as above.
        let values = unsafe { slice_in(values, n_values, "values[]") }?;
        inst.set_each(vrs, values.len(), |i| value(values[i]))
    })
}

/// `fmi3SetFloat64`: every value is checked (finite, settable, in range) before any is applied.
pub unsafe fn set_float64<M: Model>(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *const f64,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded; `values` holds n_values elements.
    unsafe { set_slice::<M, f64>(instance, "fmi3SetFloat64", Function::Fmi3SetFloat64, vrs, n_vrs, values, n_values) }
}

/// `fmi3SetInt32`.
pub unsafe fn set_int32<M: Model>(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *const i32,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded; `values` holds n_values elements.
    unsafe { set_slice::<M, i32>(instance, "fmi3SetInt32", Function::Fmi3SetInt32, vrs, n_vrs, values, n_values) }
}

/// `fmi3SetBoolean`.
pub unsafe fn set_boolean<M: Model>(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *const Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded; `values` holds n_values elements, read as bytes so that no bit
    // pattern is undefined behaviour.
    unsafe {
        set_values::<M, bool, u8>(
            instance,
            "fmi3SetBoolean",
            Function::Fmi3SetBoolean,
            vrs,
            n_vrs,
            values.cast::<u8>(),
            n_values,
            |b| b != 0,
        )
    }
}

/// `fmi3SetString`.
pub unsafe fn set_string<M: Model>(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *const Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3SetString", Function::Fmi3SetString, |inst| {
        // SAFETY: importer arrays hold n_vrs elements and n_values NUL-terminated strings.
        let (vrs, values) =
            unsafe { (slice_in(vrs, n_vrs, "valueReferences[]")?, str_array(values, n_values, "values[]")?) };
        inst.set_each(vrs, values.len(), |i| values[i].to_string())
    })
}

/// Getters and setters of value types this FMU has no variables of (Float32, Int8, UInt8,
/// Int16, UInt16, UInt32, Int64, UInt64, Binary, Clock): OK for no value references, Error
/// naming the first one otherwise.
pub unsafe fn other_type<M: Model>(
    instance: Fmi3Instance,
    name: &str,
    type_name: &str,
    setter: bool,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
) -> Fmi3Status {
    let function = if setter { Function::Fmi3SetOther } else { Function::Fmi3GetOther };
    with_instance::<M>(instance, name, function, |inst| {
        // SAFETY: importer arrays hold n_vrs elements.
        let vrs = unsafe { slice_in(vrs, n_vrs, "valueReferences[]") }?;
        inst.refuse_type(vrs, type_name)
    })
}

/// `fmi3GetNumberOfVariableDependencies` / `fmi3GetVariableDependencies`: refused; the
/// dependencies are declared in modelDescription.xml.
pub unsafe fn variable_dependencies<M: Model>(instance: Fmi3Instance, name: &str, number: bool) -> Fmi3Status {
    let function =
        if number { Function::Fmi3GetNumberOfVariableDependencies } else { Function::Fmi3GetVariableDependencies };
    with_instance::<M>(instance, name, function, |_| {
        Err(Failure::error("dependencies are declared in modelDescription.xml only"))
    })
}

/// `fmi3GetFMUState`: a new state, or the one at `*state` overwritten.
pub unsafe fn get_fmu_state<M: Model>(instance: Fmi3Instance, state: *mut Fmi3FMUState) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3GetFMUState", Function::Fmi3GetFMUState, |inst| {
        // SAFETY: the importer passes a writable pointer to null or a state of this FMU.
        unsafe { fmu_state::get(&inst.core, state, "FMUState") }
    })
}

/// `fmi3SetFMUState`: restores model, time and state machine.
pub unsafe fn set_fmu_state<M: Model>(instance: Fmi3Instance, state: Fmi3FMUState) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3SetFMUState", Function::Fmi3SetFMUState, |inst| {
        // SAFETY: the importer passes a state from fmi3GetFMUState.
        unsafe { fmu_state::set(&mut inst.core, state) }
    })
}

/// `fmi3FreeFMUState`.
pub unsafe fn free_fmu_state<M: Model>(instance: Fmi3Instance, state: *mut Fmi3FMUState) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3FreeFMUState", Function::Fmi3FreeFMUState, |_| {
        // SAFETY: the importer passes a writable pointer to a state from this FMU.
        unsafe { fmu_state::free_slot::<M>(state, "FMUstate") }
    })
}

/// `fmi3SerializedFMUStateSize`.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    instance: Fmi3Instance,
    state: Fmi3FMUState,
    size: *mut usize,
) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3SerializedFMUStateSize", Function::Fmi3SerializedFMUStateSize, |_| {
        // SAFETY: the importer passes a state from this FMU and a writable size.
        unsafe { fmu_state::serialized_size::<M>(state, size) }
    })
}

/// `fmi3SerializeFMUState`.
pub unsafe fn serialize_fmu_state<M: Model>(
    instance: Fmi3Instance,
    state: Fmi3FMUState,
    serialized_state: *mut Fmi3Byte,
    size: usize,
) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3SerializeFMUState", Function::Fmi3SerializeFMUState, |_| {
        // SAFETY: the importer passes a state from this FMU and `size` writable bytes.
        unsafe { fmu_state::serialize_into::<M>(state, serialized_state, size) }
    })
}

/// `fmi3DeserializeFMUState`: refuses bytes of another format or another FMU.
pub unsafe fn deserialize_fmu_state<M: Model>(
    instance: Fmi3Instance,
    serialized_state: *const Fmi3Byte,
    size: usize,
    state: *mut Fmi3FMUState,
) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3DeserializeFMUState", Function::Fmi3DeserializeFMUState, |_| {
        // SAFETY: the importer passes `size` readable bytes and a writable state slot.
        unsafe { fmu_state::deserialize_from::<M>(serialized_state, size, state) }
    })
}

/// `fmi3GetDirectionalDerivative` / `fmi3GetAdjointDerivative`: not provided.
pub unsafe fn derivative<M: Model>(instance: Fmi3Instance, name: &str, adjoint: bool) -> Fmi3Status {
    let function = if adjoint { Function::Fmi3GetAdjointDerivative } else { Function::Fmi3GetDirectionalDerivative };
    with_instance::<M>(instance, name, function, |_| {
        Err(Failure::error("this FMU provides no directional or adjoint derivatives"))
    })
}

/// `fmi3EnterConfigurationMode`: refused (no structural parameters).
pub unsafe fn enter_configuration_mode<M: Model>(instance: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3EnterConfigurationMode", Function::Fmi3EnterConfigurationMode, |_| {
        Err(Failure::error("this FMU has no structural parameters"))
    })
}

/// `fmi3ExitConfigurationMode`: never in configuration mode, so always an illegal call.
pub unsafe fn exit_configuration_mode<M: Model>(instance: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3ExitConfigurationMode", Function::Fmi3ExitConfigurationMode, |_| {
        Err(Failure::error("this FMU has no structural parameters"))
    })
}

/// `fmi3EnterStepMode`: only from event mode, which this FMU never enters.
pub unsafe fn enter_step_mode<M: Model>(instance: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3EnterStepMode", Function::Fmi3EnterStepMode, |_| {
        Err(Failure::error("this FMU has no event mode; it is in step mode after initialisation"))
    })
}

/// `fmi3GetOutputDerivatives`: not provided (`maxOutputDerivativeOrder="0"`).
pub unsafe fn get_output_derivatives<M: Model>(
    instance: Fmi3Instance,
    _vrs: *const Fmi3ValueReference,
    _n_vrs: usize,
    _orders: *const i32,
    _values: *mut f64,
    _n_values: usize,
) -> Fmi3Status {
    with_instance::<M>(instance, "fmi3GetOutputDerivatives", Function::Fmi3GetOutputDerivatives, |_| {
        Err(Failure::error("this FMU provides no output derivatives (maxOutputDerivativeOrder=\"0\")"))
    })
}

/// `fmi3DoStep`: never asks for event handling, termination or early return;
/// `lastSuccessfulTime` is `t + h` as the importer computes it (or the unchanged time on
/// failure).
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    instance: Fmi3Instance,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    // The flags are false whatever happens; null pointers are skipped.
    for flag in [event_handling_needed, terminate_simulation, early_return] {
        if !flag.is_null() {
            // SAFETY: a non-null flag is writable by the importer's promise (bool has alignment 1).
            unsafe { flag.write(false) };
        }
    }
    // Skipped as well when null (or misaligned). SAFETY: writable by the importer's promise.
    let last_successful_time =
        if last_successful_time.is_aligned() { unsafe { last_successful_time.as_mut() } } else { None };
    with_instance::<M>(instance, "fmi3DoStep", Function::Fmi3DoStep, |inst| {
        let result = inst.do_step(current_communication_point, communication_step_size);
        if let Some(time) = last_successful_time {
            *time = inst.core.time;
        }
        result
    })
}

/// Any FMI 3.0 function of model exchange, scheduled execution or clocks: refused with a
/// message naming it.
pub unsafe fn unsupported<M: Model>(instance: Fmi3Instance, name: &str) -> Fmi3Status {
    with_instance::<M>(instance, name, Function::Fmi3Unsupported, |_| {
        Err(Failure::error("this FMU implements FMI 3.0 co-simulation only (no clocks, no model exchange)"))
    })
}
