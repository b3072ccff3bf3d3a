//! The FMI 2.0 function table of one shared library, and the status its functions return.

use std::ffi::{c_char, c_int};

use crate::error::{Error, ErrorKind, Result};
use crate::library::fmi_api;
use quadfmi_fmi_types::fmi2::{
    Fmi2Boolean, Fmi2CallbackFunctions, Fmi2Component as Component, Fmi2FMUstate as FmuState,
};

/// A status as the FMU returns it: a C int, checked before it means anything.
pub(crate) type Fmi2Status = c_int;

fmi_api! {
    "The FMI 2.0 functions of one shared library.",
    instantiate: "fmi2Instantiate" => unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const Fmi2CallbackFunctions, Fmi2Boolean, Fmi2Boolean) -> Component,
    free_instance: "fmi2FreeInstance" => unsafe extern "C" fn(Component),
    setup_experiment: "fmi2SetupExperiment" => unsafe extern "C" fn(Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status,
    enter_initialization_mode: "fmi2EnterInitializationMode" => unsafe extern "C" fn(Component) -> Fmi2Status,
    exit_initialization_mode: "fmi2ExitInitializationMode" => unsafe extern "C" fn(Component) -> Fmi2Status,
    terminate: "fmi2Terminate" => unsafe extern "C" fn(Component) -> Fmi2Status,
    get_real: "fmi2GetReal" => unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Fmi2Status,
    set_real: "fmi2SetReal" => unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Fmi2Status,
    get_integer: "fmi2GetInteger" => unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> Fmi2Status,
    set_integer: "fmi2SetInteger" => unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> Fmi2Status,
    get_boolean: "fmi2GetBoolean" => unsafe extern "C" fn(Component, *const u32, usize, *mut Fmi2Boolean) -> Fmi2Status,
    set_boolean: "fmi2SetBoolean" => unsafe extern "C" fn(Component, *const u32, usize, *const Fmi2Boolean) -> Fmi2Status,
    get_string: "fmi2GetString" => unsafe extern "C" fn(Component, *const u32, usize, *mut *const c_char) -> Fmi2Status,
    set_string: "fmi2SetString" => unsafe extern "C" fn(Component, *const u32, usize, *const *const c_char) -> Fmi2Status,
    do_step: "fmi2DoStep" => unsafe extern "C" fn(Component, f64, f64, Fmi2Boolean) -> Fmi2Status,
    get_boolean_status: "fmi2GetBooleanStatus" => unsafe extern "C" fn(Component, c_int, *mut Fmi2Boolean) -> Fmi2Status,
    get_real_status: "fmi2GetRealStatus" => unsafe extern "C" fn(Component, c_int, *mut f64) -> Fmi2Status,
    get_fmu_state: "fmi2GetFMUstate" => unsafe extern "C" fn(Component, *mut FmuState) -> Fmi2Status,
    set_fmu_state: "fmi2SetFMUstate" => unsafe extern "C" fn(Component, FmuState) -> Fmi2Status,
    free_fmu_state: "fmi2FreeFMUstate" => unsafe extern "C" fn(Component, *mut FmuState) -> Fmi2Status,
    [optional]
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => unsafe extern "C" fn(Component, FmuState, *mut usize) -> Fmi2Status,
    serialize_fmu_state: "fmi2SerializeFMUstate" => unsafe extern "C" fn(Component, FmuState, *mut u8, usize) -> Fmi2Status,
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => unsafe extern "C" fn(Component, *const u8, usize, *mut FmuState) -> Fmi2Status,
}
