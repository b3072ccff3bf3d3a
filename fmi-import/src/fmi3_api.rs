//! The FMI 3.0 function table of one shared library, the status its functions return and the
//! callbacks it takes.

use std::ffi::{c_char, c_int, c_void};

use crate::error::{Error, ErrorKind, Result};
use crate::library::fmi_api;
use quadfmi_fmi_types::fmi3::{Fmi3FMUState as FmuState, Fmi3Instance as Instance};

/// A status as the FMU returns it (or passes to the logger): a C int, checked before use.
pub(crate) type Fmi3Status = c_int;

type LogMessage = unsafe extern "C" fn(*mut c_void, Fmi3Status, *const c_char, *const c_char);
type IntermediateUpdate = unsafe extern "C" fn(*mut c_void, f64, bool, bool, bool, bool, *mut bool, *mut f64);

fmi_api! {
    "The FMI 3.0 functions of one shared library.",
    instantiate: "fmi3InstantiateCoSimulation" => unsafe extern "C" fn(*const c_char, *const c_char, *const c_char, bool, bool, bool, bool, *const u32, usize, *mut c_void, LogMessage, Option<IntermediateUpdate>) -> Instance,
    free_instance: "fmi3FreeInstance" => unsafe extern "C" fn(Instance),
    enter_initialization_mode: "fmi3EnterInitializationMode" => unsafe extern "C" fn(Instance, bool, f64, f64, bool, f64) -> Fmi3Status,
    exit_initialization_mode: "fmi3ExitInitializationMode" => unsafe extern "C" fn(Instance) -> Fmi3Status,
    terminate: "fmi3Terminate" => unsafe extern "C" fn(Instance) -> Fmi3Status,
    get_float64: "fmi3GetFloat64" => unsafe extern "C" fn(Instance, *const u32, usize, *mut f64, usize) -> Fmi3Status,
    set_float64: "fmi3SetFloat64" => unsafe extern "C" fn(Instance, *const u32, usize, *const f64, usize) -> Fmi3Status,
    get_int32: "fmi3GetInt32" => unsafe extern "C" fn(Instance, *const u32, usize, *mut i32, usize) -> Fmi3Status,
    set_int32: "fmi3SetInt32" => unsafe extern "C" fn(Instance, *const u32, usize, *const i32, usize) -> Fmi3Status,
    get_boolean: "fmi3GetBoolean" => unsafe extern "C" fn(Instance, *const u32, usize, *mut bool, usize) -> Fmi3Status,
    set_boolean: "fmi3SetBoolean" => unsafe extern "C" fn(Instance, *const u32, usize, *const bool, usize) -> Fmi3Status,
    get_string: "fmi3GetString" => unsafe extern "C" fn(Instance, *const u32, usize, *mut *const c_char, usize) -> Fmi3Status,
    set_string: "fmi3SetString" => unsafe extern "C" fn(Instance, *const u32, usize, *const *const c_char, usize) -> Fmi3Status,
    do_step: "fmi3DoStep" => unsafe extern "C" fn(Instance, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> Fmi3Status,
    get_fmu_state: "fmi3GetFMUState" => unsafe extern "C" fn(Instance, *mut FmuState) -> Fmi3Status,
    set_fmu_state: "fmi3SetFMUState" => unsafe extern "C" fn(Instance, FmuState) -> Fmi3Status,
    free_fmu_state: "fmi3FreeFMUState" => unsafe extern "C" fn(Instance, *mut FmuState) -> Fmi3Status,
    [optional]
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize" => unsafe extern "C" fn(Instance, FmuState, *mut usize) -> Fmi3Status,
    serialize_fmu_state: "fmi3SerializeFMUState" => unsafe extern "C" fn(Instance, FmuState, *mut u8, usize) -> Fmi3Status,
    deserialize_fmu_state: "fmi3DeserializeFMUState" => unsafe extern "C" fn(Instance, *const u8, usize, *mut FmuState) -> Fmi3Status,
}
