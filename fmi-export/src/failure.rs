//! The outcome of an exported function's body: the [`Status`] it returns, or a [`Failure`]
//! with the message to log. Below every other module of the layer.

use quadfmi_fmi_types::Status;

/// A failed call: the status to return and the message to log.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// Discard, Error or Fatal.
    pub status: Status,
    /// What went wrong.
    pub message: String,
}

impl Failure {
    /// An Error.
    pub fn error(message: impl Into<String>) -> Self {
        Failure { status: Status::Error, message: message.into() }
    }

    /// A Discard.
    pub fn discard(message: impl Into<String>) -> Self {
        Failure { status: Status::Discard, message: message.into() }
    }
}

/// Result of the body of an exported function.
pub type CallResult<T> = Result<T, Failure>;

/// The message of a caught panic.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_string()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "panic with a non-text payload".to_string()
    }
}
