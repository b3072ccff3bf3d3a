//! What the FMI 2.0 and FMI 3.0 bindings share: loading a library's functions into a table
//! of function pointers, and handing an FMU's log message to its instance's log.

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};

use crate::description::ModelDescription;
use crate::error::{Error, ErrorKind, Result};
use crate::log::{InstanceLog, LogStatus};
use crate::slave::StateId;

/// Declares `Api`, the table of the named functions of one FMU library, with `Api::load`,
/// which loads the library at `path` inside the FMU unpacked into `root` from archive `source`
/// (see [`open_library`]) and fails with the
/// library's place in the FMU and the first missing symbol. The functions after `[optional]`
/// are `None` when the library lacks them (an FMU that never serializes its state may not
/// export the serialize calls, though the standard asks it to); the call then fails, naming
/// the function. The library stays loaded as long as the table lives.
macro_rules! fmi_api {
    ($doc:literal, $($field:ident : $sym:literal => $ty:ty,)*
     [optional] $($opt:ident : $opt_sym:literal => $opt_ty:ty,)*) => {
        #[doc = $doc]
        pub(crate) struct Api {
            $(pub(crate) $field: $ty,)*
            $(pub(crate) $opt: Option<$opt_ty>,)*
            _library: libloading::Library,
        }

        impl Api {
            pub(crate) fn load(root: &std::path::Path, source: &std::path::Path, path: &std::path::Path) -> Result<Api> {
                let (library, shown) = $crate::library::open_library(root, source, path)?;
                $(
                    // SAFETY: the symbol has the signature the FMI standard gives it, and the
                    // pointer copied out of it is used only while `_library` keeps it loaded.
                    let $field: $ty = unsafe {
                        *library.get::<$ty>(concat!($sym, "\0").as_bytes()).map_err(|e| {
                            Error::new(ErrorKind::Library, format!("{shown} lacks {}: {}", $sym, $crate::library::reason(&e)))
                        })?
                    };
                )*
                $(
                    let $opt: Option<$opt_ty> =
                        // SAFETY: as above.
                        unsafe { library.get::<$opt_ty>(concat!($opt_sym, "\0").as_bytes()).ok().map(|f| *f) };
                )*
                Ok(Api { $($field,)* $($opt,)* _library: library })
            }
        }
    };
}
pub(crate) use fmi_api;

/// The library error with its cause (libloading says only "dlopen failed" and keeps the
/// system's reason as the source), the unpacked FMU's temporary folder replaced by the FMU.
pub(crate) fn reason(e: &libloading::Error) -> String {
    match std::error::Error::source(e) {
        Some(cause) => format!("{e}: {cause}"),
        None => e.to_string(),
    }
}

/// The library at `path`, which must lie inside folder `root` (the FMU unpacked from archive
/// `source`) also once links are resolved, with the name to show for it:
/// `<archive>: binaries/<platform>/<file>`.
pub(crate) fn open_library(root: &Path, source: &Path, path: &Path) -> Result<(libloading::Library, String)> {
    let inside = path.strip_prefix(root).unwrap_or(path);
    let shown = format!("{}: {}", source.display(), inside.display());
    let real = contained(root, path)
        .map_err(|why| Error::new(ErrorKind::Library, format!("refusing to load {shown}: {why}")))?;
    // SAFETY: loading a library runs its initialisers: the FMU's own code, which the user chose
    // to run; `real` lies inside the unpacked FMU, so nothing else is loaded.
    let library = unsafe { libloading::Library::new(&real) }.map_err(|e| {
        let text = reason(&e).replace(&real.to_string_lossy().into_owned(), &inside.to_string_lossy());
        Error::new(ErrorKind::Library, format!("cannot load {shown}: {text}"))
    })?;
    Ok((library, shown))
}

/// The canonical form of `path`, if it lies inside folder `root` once every link is resolved.
fn contained(root: &Path, path: &Path) -> std::result::Result<PathBuf, String> {
    let real_root = root.canonicalize().map_err(|e| format!("the FMU folder is unreadable ({e})"))?;
    let real = path.canonicalize().map_err(|e| format!("{e}"))?;
    if real.starts_with(&real_root) {
        Ok(real)
    } else {
        Err(format!("it resolves to {}, outside the FMU", real.display()))
    }
}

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
                // SAFETY: a non-null `category` or `message` is NUL-terminated (the contract).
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
        let slot =
            self.0.get_mut(id.0).ok_or_else(|| Error::new(ErrorKind::Usage, format!("no saved state #{}", id.0)))?;
        Ok(slot.take())
    }

    /// Removes every state still held, for the FMU to free before the instance goes.
    pub(crate) fn drain(&mut self) -> impl Iterator<Item = *mut c_void> + '_ {
        self.0.iter_mut().filter_map(Option::take)
    }
}

/// Most bytes a serialized FMU state may have (1 GiB): far above any model state, far below
/// what exhausts memory when an FMU reports a broken size.
const MAX_STATE_BYTES: usize = 1 << 30;

/// A zeroed buffer of the `size` bytes an FMU says its serialized state has, refused above
/// [`MAX_STATE_BYTES`].
pub(crate) fn state_buffer(size: usize, instance: &str) -> Result<Vec<u8>> {
    if size > MAX_STATE_BYTES {
        let message =
            format!("the FMU reports a serialized state of {size} bytes, more than the {MAX_STATE_BYTES} accepted");
        return Err(Error::new(ErrorKind::Fmu, message).with_instance(instance));
    }
    Ok(vec![0; size])
}

/// `function` of the library, or the error of an instance whose FMU does not export it.
pub(crate) fn exported<F>(function: Option<F>, name: &str, instance: &str) -> Result<F> {
    function.ok_or_else(|| {
        Error::new(ErrorKind::Library, format!("its FMU does not export {name}")).with_instance(instance)
    })
}

/// The FMU state calls an FMU may refuse by its capability flags.
#[derive(Debug, Clone, Copy)]
pub(crate) enum StateCapability {
    GetAndSet,
    Serialize,
}

/// Ok if the FMU of `md` declares `capability`; else an error naming the instance and the flag.
pub(crate) fn require(md: &ModelDescription, instance: &str, capability: StateCapability) -> Result<()> {
    let cs = md.co_simulation.as_ref();
    // FMI 2.0 writes `FMUstate`, FMI 3.0 `FMUState`.
    let fmi3 = md.fmi_version == quadfmi_fmi_types::FmiVersion::Fmi3;
    let (declared, what, flag) = match capability {
        StateCapability::GetAndSet => (
            cs.is_some_and(|c| c.can_get_and_set_state),
            "saving its state",
            if fmi3 { "canGetAndSetFMUState" } else { "canGetAndSetFMUstate" },
        ),
        StateCapability::Serialize => (
            cs.is_some_and(|c| c.can_serialize_state),
            "serializing its state",
            if fmi3 { "canSerializeFMUState" } else { "canSerializeFMUstate" },
        ),
    };
    if declared {
        return Ok(());
    }
    let message = format!("does not support {what}: its FMU does not declare {flag}=\"true\"");
    Err(Error::new(ErrorKind::Usage, message).with_instance(instance))
}

/// A C copy of `s`, refused if it holds a NUL byte.
pub(crate) fn c_string(s: &str) -> Result<CString> {
    CString::new(s)
        .map_err(|_| Error::new(ErrorKind::Usage, format!("string contains a NUL byte: {:?}", crate::log::cut(s, 200))))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::temp_dir::TempDir;

    #[cfg(unix)]
    #[test]
    fn a_library_reached_through_a_link_out_of_the_fmu_is_refused() {
        let outside = TempDir::new("library-outside").expect("dir");
        std::fs::write(outside.path().join("m.so"), b"x").expect("write");
        let fmu = TempDir::new("library-fmu").expect("dir");
        std::fs::create_dir(fmu.path().join("binaries")).expect("mkdir");
        std::os::unix::fs::symlink(outside.path(), fmu.path().join("binaries").join("x86_64-linux")).expect("link");
        std::fs::write(fmu.path().join("binaries").join("own.so"), b"x").expect("write");
        let why = contained(fmu.path(), &fmu.path().join("binaries/x86_64-linux/m.so")).expect_err("outside");
        assert!(why.contains("outside the FMU"), "{why}");
        assert!(contained(fmu.path(), &fmu.path().join("binaries/own.so")).is_ok());
        assert!(contained(fmu.path(), &fmu.path().join("binaries/../../m.so")).is_err());
    }
}
