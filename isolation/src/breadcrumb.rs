//! The breadcrumb: which unit is in which call at which simulation time, written by the child
//! before and after every call into a unit, read by the parent to name the culprit of a crash
//! or a hang. Three stores per call, no system call ([`Channel::enter`](crate::Channel::enter)
//! and [`Channel::leave`](crate::Channel::leave) write them).

/// A call into a unit, named per FMI version by [`Call::fmi_name`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
#[allow(missing_docs)]
pub enum Call {
    /// Loading the FMUs and instantiating them, before the run.
    SetUp = 0,
    EnterInitialization,
    ExitInitialization,
    DoStep,
    Terminate,
    GetFloat64,
    SetFloat64,
    GetInt32,
    SetInt32,
    GetBoolean,
    SetBoolean,
    GetString,
    SetString,
    GetState,
    SetState,
    FreeState,
    FreeInstance,
    SetupExperiment,
    SerializeState,
    DeserializeState,
}

const CALLS: [Call; 20] = [
    Call::SetUp,
    Call::EnterInitialization,
    Call::ExitInitialization,
    Call::DoStep,
    Call::Terminate,
    Call::GetFloat64,
    Call::SetFloat64,
    Call::GetInt32,
    Call::SetInt32,
    Call::GetBoolean,
    Call::SetBoolean,
    Call::GetString,
    Call::SetString,
    Call::GetState,
    Call::SetState,
    Call::FreeState,
    Call::FreeInstance,
    Call::SetupExperiment,
    Call::SerializeState,
    Call::DeserializeState,
];

impl Call {
    /// The FMI function's name for FMI `version` (2 or 3; 0 for units that are no FMU).
    pub fn fmi_name(self, version: u8) -> &'static str {
        let (v2, v3, plain) = match self {
            Call::SetUp => ("loading and instantiating", "loading and instantiating", "set-up"),
            Call::EnterInitialization => {
                ("fmi2EnterInitializationMode", "fmi3EnterInitializationMode", "enter_initialization")
            }
            Call::ExitInitialization => {
                ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode", "exit_initialization")
            }
            Call::DoStep => ("fmi2DoStep", "fmi3DoStep", "do_step"),
            Call::Terminate => ("fmi2Terminate", "fmi3Terminate", "terminate"),
            Call::GetFloat64 => ("fmi2GetReal", "fmi3GetFloat64", "get_f64"),
            Call::SetFloat64 => ("fmi2SetReal", "fmi3SetFloat64", "set_f64"),
            Call::GetInt32 => ("fmi2GetInteger", "fmi3GetInt32", "get_i32"),
            Call::SetInt32 => ("fmi2SetInteger", "fmi3SetInt32", "set_i32"),
            Call::GetBoolean => ("fmi2GetBoolean", "fmi3GetBoolean", "get_bool"),
            Call::SetBoolean => ("fmi2SetBoolean", "fmi3SetBoolean", "set_bool"),
            Call::GetString => ("fmi2GetString", "fmi3GetString", "get_string"),
            Call::SetString => ("fmi2SetString", "fmi3SetString", "set_string"),
            Call::GetState => ("fmi2GetFMUstate", "fmi3GetFMUState", "save_state"),
            Call::SetState => ("fmi2SetFMUstate", "fmi3SetFMUState", "restore_state"),
            Call::FreeState => ("fmi2FreeFMUstate", "fmi3FreeFMUState", "release_state"),
            Call::FreeInstance => ("fmi2FreeInstance", "fmi3FreeInstance", "free"),
            // FMI 3.0 declares the experiment on entering initialisation.
            Call::SetupExperiment => ("fmi2SetupExperiment", "fmi3EnterInitializationMode", "setup_experiment"),
            Call::SerializeState => ("fmi2SerializeFMUstate", "fmi3SerializeFMUState", "serialize_state"),
            Call::DeserializeState => ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState", "deserialize_state"),
        };
        match version {
            2 => v2,
            3 => v3,
            _ => plain,
        }
    }
}

/// What the breadcrumb said when it was read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crumb {
    /// Changes with every call entered; the parent tells a hung call from a busy run by it.
    pub seq: u64,
    /// The unit's index in the run (the order the child announced), or `None` before any.
    pub unit: Option<u32>,
    /// The call.
    pub call: Call,
    /// FMI version of the unit (2, 3, or 0).
    pub version: u8,
    /// Simulation time at the call.
    pub time: f64,
    /// Whether the call was still in progress.
    pub inside: bool,
}

const NO_UNIT: u32 = u32::MAX;
/// The breadcrumb of a fresh channel: no unit, set-up, not in a call.
pub(crate) const IDLE: u64 = NO_UNIT as u64;
const INSIDE: u64 = 1 << 48;

impl Crumb {
    pub(crate) fn unpack(seq: u64, what: u64, time: f64) -> Crumb {
        let unit = (what & 0xffff_ffff) as u32;
        // A scribbled byte must not panic the parent: unknown calls read as set-up.
        let call = CALLS.get(((what >> 32) & 0xff) as usize).copied().unwrap_or(Call::SetUp);
        Crumb {
            seq,
            unit: (unit != NO_UNIT).then_some(unit),
            call,
            version: ((what >> 40) & 0xff) as u8,
            time,
            inside: what & INSIDE != 0,
        }
    }
}

impl Crumb {
    /// The packed breadcrumb of entering `call` of `unit` (or none) of FMI version `version`.
    #[inline]
    pub(crate) fn entering(unit: Option<u32>, version: u8, call: Call) -> u64 {
        u64::from(unit.unwrap_or(NO_UNIT)) | (call as u64) << 32 | u64::from(version) << 40 | INSIDE
    }

    /// The packed breadcrumb `what` once its call has returned.
    #[inline]
    pub(crate) fn returned(what: u64) -> u64 {
        what & !INSIDE
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_call_has_a_name_in_both_versions() {
        for call in CALLS {
            assert!(call.fmi_name(2).starts_with("fmi2") || call == Call::SetUp, "{call:?}");
            assert!(call.fmi_name(3).starts_with("fmi3") || call == Call::SetUp, "{call:?}");
            assert_eq!(Crumb::unpack(0, (call as u64) << 32, 0.0).call, call);
        }
        assert_eq!(Crumb::unpack(0, 0xff << 32, 0.0).call, Call::SetUp, "a scribbled call reads as set-up");
    }
}
