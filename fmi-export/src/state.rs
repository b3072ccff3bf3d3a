//! The FMI state machines as data: one [`State`] per instance and one allowed-state mask per
//! exported function, checked by a single [`allowed`] call on entry.
//!
//! FMI 2.0 co-simulation states: startAndEnd, instantiated, initializationMode, stepComplete,
//! stepInProgress, stepFailed, stepCanceled, terminated, error, fatal. FMI 3.0 co-simulation
//! states: Instantiated, InitializationMode, StepMode, EventMode, ConfigurationMode,
//! ReconfigurationMode, IntermediateUpdateMode, Terminated, plus the error and fatal conditions.
//! Both share one enum; FMI 2.0 `stepComplete` is [`State::StepMode`].

use serde::{Deserialize, Serialize};

/// The state of one instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    /// No instance exists (only instantiate is allowed).
    StartAndEnd,
    /// After instantiate or reset.
    Instantiated,
    /// Between enter- and exit-initialisation-mode.
    InitializationMode,
    /// FMI 2.0 `stepComplete`, FMI 3.0 `StepMode`: ready for the next step.
    StepMode,
    /// FMI 2.0 asynchronous step running (never entered: this layer steps synchronously).
    StepInProgress,
    /// FMI 2.0: the last step returned Discard.
    StepFailed,
    /// FMI 2.0: an asynchronous step was cancelled (never entered).
    StepCanceled,
    /// FMI 3.0 event mode (never entered: `hasEventMode="false"`).
    EventMode,
    /// FMI 3.0 configuration mode (never entered: no structural parameters).
    ConfigurationMode,
    /// FMI 3.0 reconfiguration mode (never entered).
    ReconfigurationMode,
    /// FMI 3.0 intermediate update mode (never entered: no intermediate updates).
    IntermediateUpdateMode,
    /// After terminate.
    Terminated,
    /// A call returned Error: only diagnostics, state restore, reset and free remain.
    Error,
    /// A call returned Fatal: only free remains.
    Fatal,
}

impl State {
    /// Every state, for tables and tests.
    pub const ALL: [State; 14] = [
        State::StartAndEnd,
        State::Instantiated,
        State::InitializationMode,
        State::StepMode,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::EventMode,
        State::ConfigurationMode,
        State::ReconfigurationMode,
        State::IntermediateUpdateMode,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    const fn bit(self) -> u32 {
        1 << self as u32
    }
}

/// A set of states, as a bit mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mask(u32);

impl Mask {
    /// Whether `state` is in the mask.
    pub const fn contains(self, state: State) -> bool {
        self.0 & state.bit() != 0
    }
}

const fn mask(states: &[State]) -> Mask {
    let mut bits = 0;
    let mut i = 0;
    while i < states.len() {
        bits |= states[i].bit();
        i += 1;
    }
    Mask(bits)
}

use State::*;

// FMI 2.0 co-simulation masks (FMI 2.0.4, section 4.2.4, state table).
const F2_ANY: Mask =
    mask(&[Instantiated, InitializationMode, StepMode, StepInProgress, StepFailed, StepCanceled, Terminated, Error]);
const F2_FREE: Mask = mask(&[Instantiated, InitializationMode, StepMode, StepFailed, StepCanceled, Terminated, Error]);
const F2_GET: Mask = mask(&[InitializationMode, StepMode, StepFailed, StepCanceled, Terminated, Error]);
const F2_SET: Mask = mask(&[Instantiated, InitializationMode, StepMode]);
const F2_OUTPUT_DERIVATIVES: Mask = mask(&[StepMode, StepFailed, StepCanceled, Terminated, Error]);
const F2_STATUS: Mask = mask(&[StepMode, StepInProgress, StepFailed, Terminated]);

// FMI 3.0 co-simulation masks (FMI 3.0, section 4.3, state machine of Co-Simulation).
const F3_ANY: Mask = mask(&[
    Instantiated,
    InitializationMode,
    StepMode,
    EventMode,
    ConfigurationMode,
    ReconfigurationMode,
    IntermediateUpdateMode,
    Terminated,
    Error,
]);
const F3_GET: Mask = mask(&[
    InitializationMode,
    StepMode,
    EventMode,
    ConfigurationMode,
    ReconfigurationMode,
    IntermediateUpdateMode,
    Terminated,
]);
const F3_SET: Mask = mask(&[
    Instantiated,
    InitializationMode,
    StepMode,
    EventMode,
    ConfigurationMode,
    ReconfigurationMode,
    IntermediateUpdateMode,
]);
const F3_GET_STATE: Mask =
    mask(&[Instantiated, InitializationMode, StepMode, EventMode, ConfigurationMode, ReconfigurationMode, Terminated]);
const F3_DERIVATIVES: Mask = mask(&[InitializationMode, StepMode, EventMode, Terminated]);

/// Every exported function that takes an instance. Functions of interfaces this layer does not
/// implement (model exchange, scheduled execution, clocks, other value types) are grouped under
/// [`Function::Fmi2Unsupported`] / [`Function::Fmi3Unsupported`]: the call reaches the instance,
/// which refuses it with a message naming the function.
#[allow(missing_docs)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    Fmi2SetDebugLogging,
    Fmi2FreeInstance,
    Fmi2SetupExperiment,
    Fmi2EnterInitializationMode,
    Fmi2ExitInitializationMode,
    Fmi2Terminate,
    Fmi2Reset,
    Fmi2GetReal,
    Fmi2GetInteger,
    Fmi2GetBoolean,
    Fmi2GetString,
    Fmi2SetReal,
    Fmi2SetInteger,
    Fmi2SetBoolean,
    Fmi2SetString,
    Fmi2GetFMUstate,
    Fmi2SetFMUstate,
    Fmi2FreeFMUstate,
    Fmi2SerializedFMUstateSize,
    Fmi2SerializeFMUstate,
    Fmi2DeSerializeFMUstate,
    Fmi2GetDirectionalDerivative,
    Fmi2SetRealInputDerivatives,
    Fmi2GetRealOutputDerivatives,
    Fmi2DoStep,
    Fmi2CancelStep,
    Fmi2GetStatus,
    Fmi2GetRealStatus,
    Fmi2GetIntegerStatus,
    Fmi2GetBooleanStatus,
    Fmi2GetStringStatus,
    /// Model-exchange functions of FMI 2.0.
    Fmi2Unsupported,

    Fmi3SetDebugLogging,
    Fmi3FreeInstance,
    Fmi3EnterInitializationMode,
    Fmi3ExitInitializationMode,
    Fmi3EnterEventMode,
    Fmi3Terminate,
    Fmi3Reset,
    Fmi3GetFloat64,
    Fmi3GetInt32,
    Fmi3GetBoolean,
    Fmi3GetString,
    Fmi3SetFloat64,
    Fmi3SetInt32,
    Fmi3SetBoolean,
    Fmi3SetString,
    /// Getters of value types this layer does not use (Float32, Int8, ..., Binary).
    Fmi3GetOther,
    /// Setters of value types this layer does not use.
    Fmi3SetOther,
    Fmi3GetNumberOfVariableDependencies,
    Fmi3GetVariableDependencies,
    Fmi3GetFMUState,
    Fmi3SetFMUState,
    Fmi3FreeFMUState,
    Fmi3SerializedFMUStateSize,
    Fmi3SerializeFMUState,
    Fmi3DeserializeFMUState,
    Fmi3GetDirectionalDerivative,
    Fmi3GetAdjointDerivative,
    Fmi3EnterConfigurationMode,
    Fmi3ExitConfigurationMode,
    Fmi3EnterStepMode,
    Fmi3GetOutputDerivatives,
    Fmi3DoStep,
    /// Clock, model-exchange and scheduled-execution functions of FMI 3.0.
    Fmi3Unsupported,
}

impl Function {
    /// The states in which the standard allows this function.
    #[inline]
    pub const fn mask(self) -> Mask {
        use Function::*;
        match self {
            Fmi2SetDebugLogging => F2_ANY,
            Fmi2FreeInstance | Fmi2Reset => F2_FREE,
            Fmi2SetupExperiment | Fmi2EnterInitializationMode => mask(&[Instantiated]),
            Fmi2ExitInitializationMode => mask(&[InitializationMode]),
            Fmi2Terminate => mask(&[StepMode, StepFailed]),
            Fmi2GetReal | Fmi2GetInteger | Fmi2GetBoolean | Fmi2GetString => F2_GET,
            Fmi2SetReal | Fmi2SetInteger | Fmi2SetBoolean | Fmi2SetString => F2_SET,
            Fmi2GetFMUstate
            | Fmi2SetFMUstate
            | Fmi2FreeFMUstate
            | Fmi2SerializedFMUstateSize
            | Fmi2SerializeFMUstate
            | Fmi2DeSerializeFMUstate => F2_FREE,
            Fmi2GetDirectionalDerivative => F2_GET,
            Fmi2SetRealInputDerivatives => F2_SET,
            Fmi2GetRealOutputDerivatives => F2_OUTPUT_DERIVATIVES,
            Fmi2DoStep => mask(&[StepMode]),
            Fmi2CancelStep => mask(&[StepInProgress]),
            Fmi2GetStatus | Fmi2GetRealStatus | Fmi2GetIntegerStatus | Fmi2GetBooleanStatus | Fmi2GetStringStatus => {
                F2_STATUS
            }
            Fmi2Unsupported => F2_ANY,

            Fmi3SetDebugLogging | Fmi3FreeInstance | Fmi3Reset => F3_ANY,
            Fmi3EnterInitializationMode => mask(&[Instantiated]),
            Fmi3ExitInitializationMode => mask(&[InitializationMode]),
            Fmi3EnterEventMode => mask(&[StepMode]),
            Fmi3Terminate => mask(&[StepMode, EventMode, ReconfigurationMode]),
            Fmi3GetFloat64 | Fmi3GetInt32 | Fmi3GetBoolean | Fmi3GetString | Fmi3GetOther => F3_GET,
            Fmi3SetFloat64 | Fmi3SetInt32 | Fmi3SetBoolean | Fmi3SetString | Fmi3SetOther => F3_SET,
            Fmi3GetNumberOfVariableDependencies | Fmi3GetVariableDependencies => F3_GET_STATE,
            Fmi3GetFMUState => F3_GET_STATE,
            Fmi3SetFMUState
            | Fmi3FreeFMUState
            | Fmi3SerializedFMUStateSize
            | Fmi3SerializeFMUState
            | Fmi3DeserializeFMUState => F3_ANY,
            Fmi3GetDirectionalDerivative | Fmi3GetAdjointDerivative => F3_DERIVATIVES,
            Fmi3EnterConfigurationMode => mask(&[Instantiated, StepMode, EventMode]),
            Fmi3ExitConfigurationMode => mask(&[ConfigurationMode, ReconfigurationMode]),
            Fmi3EnterStepMode => mask(&[EventMode]),
            Fmi3GetOutputDerivatives => mask(&[StepMode, Terminated]),
            Fmi3DoStep => mask(&[StepMode]),
            Fmi3Unsupported => F3_ANY,
        }
    }
}

/// Whether the standard allows calling `function` in `state`.
#[inline]
pub const fn allowed(function: Function, state: State) -> bool {
    function.mask().contains(state)
}

#[cfg(test)]
mod tests {
    use super::*;
    use Function::*;

    /// Rows of the standard's state tables, written out independently of the masks above.
    #[test]
    fn state_table_matches_the_standard() {
        let table: &[(Function, &[State])] = &[
            (Fmi2SetupExperiment, &[Instantiated]),
            (Fmi2EnterInitializationMode, &[Instantiated]),
            (Fmi2ExitInitializationMode, &[InitializationMode]),
            (Fmi2DoStep, &[StepMode]),
            (Fmi2Terminate, &[StepMode, StepFailed]),
            (Fmi2CancelStep, &[StepInProgress]),
            (Fmi2SetReal, &[Instantiated, InitializationMode, StepMode]),
            (Fmi2GetReal, &[InitializationMode, StepMode, StepFailed, StepCanceled, Terminated, Error]),
            (Fmi2Reset, &[Instantiated, InitializationMode, StepMode, StepFailed, StepCanceled, Terminated, Error]),
            (Fmi2GetRealStatus, &[StepMode, StepInProgress, StepFailed, Terminated]),
            (Fmi3EnterInitializationMode, &[Instantiated]),
            (Fmi3ExitInitializationMode, &[InitializationMode]),
            (Fmi3DoStep, &[StepMode]),
            (Fmi3EnterStepMode, &[EventMode]),
            (Fmi3Terminate, &[StepMode, EventMode, ReconfigurationMode]),
        ];
        for (function, states) in table {
            for state in State::ALL {
                assert_eq!(allowed(*function, state), states.contains(&state), "{function:?} in {state:?}");
            }
        }
    }

    #[test]
    fn nothing_but_instantiate_in_start_and_end_nothing_in_fatal() {
        let all = [
            Fmi2SetDebugLogging,
            Fmi2FreeInstance,
            Fmi2GetReal,
            Fmi2SetReal,
            Fmi2DoStep,
            Fmi2GetFMUstate,
            Fmi2SetFMUstate,
            Fmi2Unsupported,
            Fmi3SetDebugLogging,
            Fmi3FreeInstance,
            Fmi3GetFloat64,
            Fmi3SetFloat64,
            Fmi3DoStep,
            Fmi3Reset,
            Fmi3SetFMUState,
            Fmi3Unsupported,
        ];
        for function in all {
            assert!(!allowed(function, StartAndEnd), "{function:?}");
            assert!(!allowed(function, Fatal), "{function:?}");
        }
    }

    #[test]
    fn error_state_allows_recovery_but_no_progress() {
        for f in [Fmi2SetFMUstate, Fmi2Reset, Fmi2GetReal, Fmi3SetFMUState, Fmi3Reset] {
            assert!(allowed(f, Error), "{f:?}");
        }
        for f in [Fmi2DoStep, Fmi2SetReal, Fmi2Terminate, Fmi3DoStep, Fmi3SetFloat64, Fmi3GetFMUState] {
            assert!(!allowed(f, Error), "{f:?}");
        }
    }
}
