//! The importer's logging callback, for either version, with the log categories this layer
//! declares in modelDescription.xml and the switches `SetDebugLogging` controls.

use std::ffi::{c_int, c_void, CString};

pub use quadfmi_fmi_types::fmi2::Fmi2Logger;
pub use quadfmi_fmi_types::fmi3::Fmi3Logger;
pub use quadfmi_fmi_types::Status;

/// The log categories, in the order of `<LogCategories>`.
pub const CATEGORIES: [(&str, &str); 5] = [
    ("logEvents", "Mode changes and steps"),
    ("logStatusWarning", "Calls that returned Warning"),
    ("logStatusDiscard", "Calls that returned Discard"),
    ("logStatusError", "Calls that returned Error"),
    ("logStatusFatal", "Calls that returned Fatal"),
];

/// A log category `SetDebugLogging` named that this layer does not declare.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownCategory(pub String);

impl std::fmt::Display for UnknownCategory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "unknown log category '{}'", self.0)
    }
}

impl std::error::Error for UnknownCategory {}

/// What a [`Logger`] needs to report a misuse after its instance is gone, kept without heap
/// memory (the instance name truncated to [`RECALLED_NAME`] bytes): the callback alone.
#[derive(Clone, Copy)]
pub struct Recalled {
    callback: Callback,
    name: [u8; RECALLED_NAME],
    name_len: usize,
}

// As for `Logger`: the environment pointer is only handed back.
unsafe impl Send for Recalled {}

/// How many bytes of an instance name a [`Recalled`] logger keeps.
pub const RECALLED_NAME: usize = 64;

impl Recalled {
    /// A logger of status messages with the recalled callback and name.
    pub fn logger(&self) -> Logger {
        let name = String::from_utf8_lossy(&self.name[..self.name_len]);
        Logger::with(self.callback, &name, false)
    }
}

/// The importer's callback and the category switches of one instance.
#[derive(Clone)]
pub struct Logger {
    callback: Callback,
    instance_name: CString,
    enabled: [bool; CATEGORIES.len()],
}

#[derive(Clone, Copy)]
enum Callback {
    None,
    Fmi2 { logger: Fmi2Logger, env: *mut c_void },
    Fmi3 { logger: Fmi3Logger, env: *mut c_void },
}

// The importer's environment pointer is opaque to this layer and only handed back.
unsafe impl Send for Logger {}

fn cstring(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

impl Logger {
    fn with(callback: Callback, instance_name: &str, logging_on: bool) -> Self {
        Logger {
            callback,
            instance_name: cstring(instance_name),
            // Status categories are on from the start so errors always reach the importer;
            // `logEvents` follows `loggingOn`.
            enabled: [logging_on, true, true, true, true],
        }
    }

    /// The callback and (truncated) name, to report a misuse once the instance is freed.
    pub fn recall(&self) -> Recalled {
        let bytes = self.instance_name.as_bytes();
        let mut end = bytes.len().min(RECALLED_NAME);
        while std::str::from_utf8(&bytes[..end]).is_err() {
            end -= 1;
        }
        let mut name = [0; RECALLED_NAME];
        name[..end].copy_from_slice(&bytes[..end]);
        Recalled { callback: self.callback, name, name_len: end }
    }

    /// A logger that drops every message.
    pub fn none() -> Self {
        Logger::with(Callback::None, "", false)
    }

    /// An FMI 2.0 logger; `logger` may be absent.
    pub fn fmi2(logger: Option<Fmi2Logger>, env: *mut c_void, name: &str, on: bool) -> Self {
        let callback = match logger {
            Some(logger) => Callback::Fmi2 { logger, env },
            None => Callback::None,
        };
        Logger::with(callback, name, on)
    }

    /// An FMI 3.0 logger; `logger` may be absent, `env` may be null.
    pub fn fmi3(logger: Option<Fmi3Logger>, env: *mut c_void, name: &str, on: bool) -> Self {
        let callback = match logger {
            Some(logger) => Callback::Fmi3 { logger, env },
            None => Callback::None,
        };
        Logger::with(callback, name, on)
    }

    /// `SetDebugLogging`: with no categories every category follows `on`; otherwise only the
    /// listed ones, which must exist.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), UnknownCategory> {
        if categories.is_empty() {
            self.enabled = [on; CATEGORIES.len()];
            return Ok(());
        }
        let mut indices = Vec::with_capacity(categories.len());
        for category in categories {
            match CATEGORIES.iter().position(|(name, _)| name == category) {
                Some(index) => indices.push(index),
                None => return Err(UnknownCategory(category.to_string())),
            }
        }
        for index in indices {
            self.enabled[index] = on;
        }
        Ok(())
    }

    /// Sends a message about a call that ended with `status`.
    pub fn status(&self, status: Status, message: &str) {
        let category = match status {
            Status::Ok => 0,
            Status::Warning => 1,
            Status::Discard => 2,
            Status::Error => 3,
            Status::Fatal => 4,
        };
        self.log(category, status, message);
    }

    /// Sends an informational message in category `logEvents`.
    pub fn event(&self, message: &str) {
        self.log(0, Status::Ok, message);
    }

    fn log(&self, category: usize, status: Status, message: &str) {
        if !self.enabled[category] {
            return;
        }
        let category = cstring(CATEGORIES[category].0);
        let message = cstring(message);
        let status = status as c_int;
        // SAFETY: the importer promised valid callbacks; every string is NUL-terminated and
        // outlives the call. The message goes through "%s" so a '%' in it is harmless.
        unsafe {
            match self.callback {
                Callback::None => {}
                Callback::Fmi2 { logger, env } => logger(
                    env,
                    self.instance_name.as_ptr(),
                    status,
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                ),
                Callback::Fmi3 { logger, env } => logger(env, status, category.as_ptr(), message.as_ptr()),
            }
        }
    }
}
