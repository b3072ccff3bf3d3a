//! The status of a call, version-neutral.

/// Status of a call, ordered so that the worst status wins. The discriminants are those of
/// `fmi2Status` and `fmi3Status` (FMI 2.0 `fmi2Pending` has no counterpart: steps here are
/// synchronous).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    /// All well.
    Ok = 0,
    /// Something worth knowing; the call did its job.
    Warning = 1,
    /// The call was refused; the instance is still usable.
    Discard = 2,
    /// The call failed; the instance is in the error state.
    Error = 3,
    /// The instance is beyond use.
    Fatal = 4,
}

impl Status {
    /// The status behind a C status integer of either version; `None` for any other value
    /// (FMI 2.0 `fmi2Pending` included).
    pub fn from_c(code: std::ffi::c_int) -> Option<Status> {
        Some(match code {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            _ => return None,
        })
    }
}
