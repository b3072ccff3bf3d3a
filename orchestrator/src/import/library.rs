//! What the FMI 2.0 and FMI 3.0 bindings share: loading a library's functions into a table
//! of function pointers, and handing an FMU's log message to its instance's log.

use std::ffi::{c_char, c_void, CStr, CString};

use crate::error::{Error, ErrorKind, Result};
use crate::log::{InstanceLog, LogStatus};
use crate::slave::StateId;

/// Declares `Api`, the table of the named functions of one FMU library, with `Api::load`,
/// which fails with the library path and the first missing symbol. The library stays loaded
/// as long as the table lives.
macro_rules! fmi_api {
    ($doc:literal, $($field:ident : $sym:literal => $ty:ty),* $(,)?) => {
        #[doc = $doc]
        pub(crate) struct Api {
            $($field: $ty,)*
            _library: libloading::Library,
        }

        impl Api {
            pub(crate) fn load(path: &std::path::Path) -> Result<Api> {
                // SAFETY: loading a library runs its initialisers; an FMU's library is trusted code
                // by the nature of co-simulation.
                let library = unsafe { libloading::Library::new(path) }
                    .map_err(|e| Error::new(ErrorKind::Library, format!("cannot load {}: {e}", path.display())))?;
                $(
                    // SAFETY: the symbol has the signature the FMI standard gives it.
                    let $field: $ty = unsafe {
                        *library.get::<$ty>(concat!($sym, "\0").as_bytes()).map_err(|e| {
                            Error::new(ErrorKind::Library, format!("{} lacks {}: {e}", path.display(), $sym))
                        })?
                    };
                )*
                Ok(Api { $($field,)* _library: library })
            }
        }
    };
}
pub(crate) use fmi_api;

/// Appends one FMU log message to the [`InstanceLog`] behind `env`; ignores a null `env` and
/// never unwinds into the FMU.
///
/// # Safety
/// `env` is null or the boxed `InstanceLog` handed to the FMU at instantiation, which outlives
/// the instance; `category` and `message` are null or NUL-terminated C strings.
pub(crate) unsafe fn forward_log(env: *mut c_void, status: i32, category: *const c_char, message: *const c_char) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: as the function's contract says.
        let log = unsafe { &*(env as *const InstanceLog) };
        let text = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        log.push(LogStatus::from_code(status), &text(category), &text(message));
    });
}

/// The FMU states one instance has saved, addressed by [`StateId`]. A released slot stays
/// empty, so an id is never reused for another state.
#[derive(Default)]
pub(crate) struct SavedStates(Vec<Option<*mut c_void>>);

impl SavedStates {
    /// Keeps a state the FMU just handed out.
    pub(crate) fn add(&mut self, state: *mut c_void) -> StateId {
        self.0.push(Some(state));
        StateId(self.0.len() - 1)
    }

    /// The state behind `id`, if it is still held.
    pub(crate) fn get(&self, id: StateId, instance: &str) -> Result<*mut c_void> {
        self.0
            .get(id.0)
            .copied()
            .flatten()
            .ok_or_else(|| Error::new(ErrorKind::Usage, format!("no saved state #{}", id.0)).with_instance(instance))
    }

    /// Removes the state behind `id` (None if it was released already) for the FMU to free.
    pub(crate) fn take(&mut self, id: StateId) -> Result<Option<*mut c_void>> {
        let slot = self.0.get_mut(id.0).ok_or_else(|| Error::new(ErrorKind::Usage, format!("no saved state #{}", id.0)))?;
        Ok(slot.take())
    }

    /// Removes every state still held, for the FMU to free before the instance goes.
    pub(crate) fn drain(&mut self) -> impl Iterator<Item = *mut c_void> + '_ {
        self.0.iter_mut().filter_map(Option::take)
    }
}

/// A C copy of `s`, refused if it holds a NUL byte.
pub(crate) fn c_string(s: &str) -> Result<CString> {
    CString::new(s).map_err(|_| Error::new(ErrorKind::Usage, format!("string contains a NUL byte: {s:?}")))
}

/// Ok for OK and Warning (0 and 1 in both FMI versions), forgetting the log lines of the call;
/// otherwise the error of [`call_failed`]. Inlined, as it follows every call; the error is built
/// out of line.
#[inline]
pub(crate) fn check_status(instance: &str, log: &InstanceLog, call: &str, status: i32) -> Result<()> {
    if matches!(status, 0 | 1) {
        log.clear();
        Ok(())
    } else {
        Err(call_failed(instance, log, call, status))
    }
}

/// The error of call `call` on instance `instance` that returned `status` (neither OK nor
/// Warning), with the FMU's recent log lines.
#[cold]
#[inline(never)]
pub(crate) fn call_failed(instance: &str, log: &InstanceLog, call: &str, status: i32) -> Error {
    Error::new(ErrorKind::Fmu, format!("returned {}", LogStatus::from_code(status).as_str()))
        .with_instance(instance)
        .in_call(call)
        .with_log(log.take_recent())
}

/// The C strings of an instance's last string get or set, kept alive until its next call (the
/// same in both FMI versions; only the call in between differs).
#[derive(Default)]
pub(crate) struct StringExchange {
    owned: Vec<CString>,
    pointers: Vec<*const c_char>,
}

impl StringExchange {
    /// `n` null pointers for the FMU to fill in a get call.
    pub(crate) fn slots(&mut self, n: usize) -> *mut *const c_char {
        self.pointers.clear();
        self.pointers.resize(n, std::ptr::null());
        self.pointers.as_mut_ptr()
    }

    /// Copies the strings the FMU put in the slots into `values` (a null one as empty).
    ///
    /// # Safety
    /// The slots hold null or NUL-terminated strings the FMU keeps valid until its next call.
    pub(crate) unsafe fn read(&self, values: &mut [String]) {
        for (v, p) in values.iter_mut().zip(&self.pointers) {
            v.clear();
            if !p.is_null() {
                // SAFETY: as the function's contract says.
                v.push_str(&unsafe { CStr::from_ptr(*p) }.to_string_lossy());
            }
        }
    }

    /// C copies of `values` for a set call, refused if one holds a NUL byte.
    pub(crate) fn write(&mut self, values: &[String]) -> Result<*const *const c_char> {
        self.owned = values.iter().map(|s| c_string(s)).collect::<Result<_>>()?;
        self.pointers.clear();
        self.pointers.extend(self.owned.iter().map(|s| s.as_ptr()));
        Ok(self.pointers.as_ptr())
    }
}
