//! FMU state: a boxed clone of the instance's [`Core`] (model, state machine, time), and its
//! serialised form: a header (magic, format version, instantiation token) followed by the
//! postcard encoding of the core. The FMU-state calls of both versions ([`get`], [`set`],
//! [`free_slot`], [`serialized_size`], [`serialize_into`], [`deserialize_from`]) are written
//! here once.

use std::ffi::c_void;
use std::fmt;
use std::ptr::null_mut;

use crate::c_args::{out, slice_in, slice_out};
use crate::failure::{CallResult, Failure};
use crate::instance::Core;
use crate::logger::Status;
use crate::model::Model;

/// Why an FMU state pointer or serialised state was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FmuStateError {
    /// The pointer is null.
    Null,
    /// The pointer is no FMU state made by this layer.
    Foreign,
    /// The state was made by another FMU (its instantiation token).
    OtherFmu(&'static str),
    /// The bytes do not start with this layer's magic.
    NotSerialised,
    /// The bytes are of another format version.
    FormatVersion(u32),
    /// The bytes end too early.
    Truncated,
    /// The bytes belong to another instantiation token (found, this FMU's).
    OtherToken(String, &'static str),
    /// Postcard refused the bytes.
    Corrupt(String),
    /// Postcard could not write the state.
    Encode(String),
    /// Bytes follow the state.
    Trailing(usize),
}

impl fmt::Display for FmuStateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FmuStateError::Null => write!(f, "the FMU state pointer is null"),
            FmuStateError::Foreign => write!(f, "the FMU state pointer is not an FMU state of this FMU"),
            FmuStateError::OtherFmu(token) => write!(f, "the FMU state belongs to another FMU (token '{token}')"),
            FmuStateError::NotSerialised => write!(f, "the bytes are not a serialised FMU state of this layer"),
            FmuStateError::FormatVersion(version) => {
                write!(f, "serialised FMU state has format version {version}, this FMU reads version {FORMAT_VERSION}")
            }
            FmuStateError::Truncated => write!(f, "serialised FMU state is truncated"),
            FmuStateError::OtherToken(token, expected) => {
                write!(f, "serialised FMU state belongs to instantiation token '{token}', this FMU is '{expected}'")
            }
            FmuStateError::Corrupt(why) => write!(f, "serialised FMU state is corrupt: {why}"),
            FmuStateError::Encode(why) => write!(f, "serialising the FMU state: {why}"),
            FmuStateError::Trailing(n) => write!(f, "serialised FMU state has {n} trailing bytes"),
        }
    }
}

impl std::error::Error for FmuStateError {}

impl From<FmuStateError> for Failure {
    fn from(e: FmuStateError) -> Self {
        Failure::error(e.to_string())
    }
}

const SNAPSHOT_MAGIC: u64 = 0x4649_4d5f_5354_4154; // "FIM_STAT"
/// Magic bytes opening every serialised FMU state.
pub const SERIAL_MAGIC: &[u8; 8] = b"RSFMUSTA";
/// Format version of the serialised state; bump when the layout of [`Core`] changes.
pub const FORMAT_VERSION: u32 = 1;

/// A saved FMU state, handed to the importer as an opaque pointer. `repr(C)` keeps `magic`
/// and `token` at the same offsets for every model, so a foreign state is recognised safely.
#[repr(C)]
pub struct Snapshot<M: Model> {
    magic: u64,
    /// The instantiation token of the model that made it (catches a state of another FMU).
    token: &'static str,
    /// What was saved.
    pub core: Core<M>,
}

impl<M: Model> Snapshot<M> {
    /// Boxes a copy of `core`.
    pub fn new_raw(core: &Core<M>) -> *mut c_void {
        Box::into_raw(Box::new(Snapshot {
            magic: SNAPSHOT_MAGIC,
            token: M::info().instantiation_token,
            core: core.clone(),
        }))
        .cast()
    }

    /// Replaces the snapshot behind `ptr` with a copy of `core`.
    ///
    /// # Safety
    /// `ptr` must come from [`Snapshot::new_raw`] and not have been freed.
    pub unsafe fn overwrite(ptr: *mut c_void, core: &Core<M>) -> Result<(), FmuStateError> {
        // SAFETY: forwarded.
        let snapshot = unsafe { Self::from_raw(ptr) }?;
        snapshot.core = core.clone();
        Ok(())
    }

    /// The snapshot behind an importer's pointer.
    ///
    /// # Safety
    /// `ptr` must be null or readable for the size of a snapshot.
    pub unsafe fn from_raw<'a>(ptr: *mut c_void) -> Result<&'a mut Self, FmuStateError> {
        let snapshot = ptr.cast::<Self>();
        if snapshot.is_null() {
            return Err(FmuStateError::Null);
        }
        if !snapshot.is_aligned() {
            return Err(FmuStateError::Foreign);
        }
        // SAFETY: non-null, aligned, readable by the caller's promise; only the magic is read
        // before the memory is known to be a snapshot.
        let magic = unsafe { std::ptr::addr_of!((*snapshot).magic).read() };
        if magic != SNAPSHOT_MAGIC {
            return Err(FmuStateError::Foreign);
        }
        // SAFETY: the magic says this is a live snapshot made by this module, maybe for another
        // model; the token (a `&'static str`) is valid in either case.
        let token = unsafe { std::ptr::addr_of!((*snapshot).token).read() };
        if token != M::info().instantiation_token {
            return Err(FmuStateError::OtherFmu(token));
        }
        // SAFETY: a live snapshot of this model.
        Ok(unsafe { &mut *snapshot })
    }

    /// Frees a snapshot.
    ///
    /// # Safety
    /// As for [`Snapshot::from_raw`]; the pointer must not be used afterwards.
    pub unsafe fn free(ptr: *mut c_void) -> Result<(), FmuStateError> {
        // SAFETY: forwarded.
        let snapshot = unsafe { Self::from_raw(ptr) }?;
        snapshot.magic = 0;
        // SAFETY: came from Box::into_raw in new_raw; magic now marks it freed.
        drop(unsafe { Box::from_raw(ptr.cast::<Self>()) });
        Ok(())
    }

    /// Boxes a deserialised core.
    pub fn from_core_raw(core: Core<M>) -> *mut c_void {
        Box::into_raw(Box::new(Snapshot { magic: SNAPSHOT_MAGIC, token: M::info().instantiation_token, core })).cast()
    }
}

/// Serialises a core: header, then postcard bytes.
pub fn serialize<M: Model>(core: &Core<M>) -> Result<Vec<u8>, FmuStateError> {
    let token = M::info().instantiation_token.as_bytes();
    let mut bytes = Vec::with_capacity(64);
    bytes.extend_from_slice(SERIAL_MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(token.len() as u32).to_le_bytes());
    bytes.extend_from_slice(token);
    postcard::to_extend(core, bytes).map_err(|e| FmuStateError::Encode(e.to_string()))
}

/// Deserialises what [`serialize`] wrote, refusing another format or another FMU.
pub fn deserialize<M: Model>(bytes: &[u8]) -> Result<Core<M>, FmuStateError> {
    let rest = bytes.strip_prefix(SERIAL_MAGIC.as_slice()).ok_or(FmuStateError::NotSerialised)?;
    let (version, rest) = split_u32(rest)?;
    if version != FORMAT_VERSION {
        return Err(FmuStateError::FormatVersion(version));
    }
    let (len, rest) = split_u32(rest)?;
    let len = len as usize;
    if rest.len() < len {
        return Err(FmuStateError::Truncated);
    }
    let (token, rest) = rest.split_at(len);
    let expected = M::info().instantiation_token;
    if token != expected.as_bytes() {
        return Err(FmuStateError::OtherToken(String::from_utf8_lossy(token).into_owned(), expected));
    }
    let (core, rest) = postcard::take_from_bytes::<Core<M>>(rest).map_err(|e| FmuStateError::Corrupt(e.to_string()))?;
    if !rest.is_empty() {
        return Err(FmuStateError::Trailing(rest.len()));
    }
    Ok(core)
}

fn split_u32(bytes: &[u8]) -> Result<(u32, &[u8]), FmuStateError> {
    if bytes.len() < 4 {
        return Err(FmuStateError::Truncated);
    }
    let (head, rest) = bytes.split_at(4);
    let mut word = [0u8; 4];
    word.copy_from_slice(head);
    Ok((u32::from_le_bytes(word), rest))
}

/// `GetFMUState`: a new state at `*slot` if it is null, else the state there overwritten.
///
/// # Safety
/// `slot` must be null or writable; a non-null `*slot` must be null or a state of this FMU.
pub unsafe fn get<M: Model>(core: &Core<M>, slot: *mut *mut c_void, what: &str) -> CallResult<Status> {
    // SAFETY: forwarded.
    let slot = unsafe { out(slot, what) }?;
    if slot.is_null() {
        *slot = Snapshot::new_raw(core);
    } else {
        // SAFETY: forwarded.
        unsafe { Snapshot::overwrite(*slot, core) }?;
    }
    Ok(Status::Ok)
}

/// `SetFMUState`: restores model, time and state machine.
///
/// # Safety
/// As for [`Snapshot::from_raw`].
pub unsafe fn set<M: Model>(core: &mut Core<M>, state: *mut c_void) -> CallResult<Status> {
    // SAFETY: forwarded.
    let snapshot = unsafe { Snapshot::<M>::from_raw(state) }?;
    *core = snapshot.core.clone();
    Ok(Status::Ok)
}

/// `FreeFMUState`: frees the state at `*slot` (if any) and nulls the slot.
///
/// # Safety
/// As for [`get`].
pub unsafe fn free_slot<M: Model>(slot: *mut *mut c_void, what: &str) -> CallResult<Status> {
    // SAFETY: forwarded.
    let slot = unsafe { out(slot, what) }?;
    if !slot.is_null() {
        // SAFETY: forwarded.
        unsafe { Snapshot::<M>::free(*slot) }?;
        *slot = null_mut();
    }
    Ok(Status::Ok)
}

/// `SerializedFMUStateSize`.
///
/// # Safety
/// As for [`Snapshot::from_raw`]; `size` must be null or writable.
pub unsafe fn serialized_size<M: Model>(state: *mut c_void, size: *mut usize) -> CallResult<Status> {
    // SAFETY: forwarded.
    let snapshot = unsafe { Snapshot::<M>::from_raw(state) }?;
    let bytes = serialize(&snapshot.core)?;
    // SAFETY: forwarded.
    *unsafe { out(size, "size") }? = bytes.len();
    Ok(Status::Ok)
}

/// `SerializeFMUState` into the importer's `size` bytes at `buffer`.
///
/// # Safety
/// As for [`Snapshot::from_raw`]; `buffer` must hold `size` writable bytes.
pub unsafe fn serialize_into<M: Model>(state: *mut c_void, buffer: *mut u8, size: usize) -> CallResult<Status> {
    // SAFETY: forwarded.
    let snapshot = unsafe { Snapshot::<M>::from_raw(state) }?;
    let bytes = serialize(&snapshot.core)?;
    if size != bytes.len() {
        return Err(Failure::error(format!("size is {size} but the serialised FMU state has {} bytes", bytes.len())));
    }
    // SAFETY: forwarded.
    unsafe { slice_out(buffer, size, "serializedState") }?.copy_from_slice(&bytes);
    Ok(Status::Ok)
}

/// `DeserializeFMUState` from `size` bytes at `buffer` into a new state at `*slot`, or the
/// state there.
///
/// # Safety
/// `buffer` must hold `size` readable bytes; `slot` as for [`get`].
pub unsafe fn deserialize_from<M: Model>(buffer: *const u8, size: usize, slot: *mut *mut c_void) -> CallResult<Status> {
    // SAFETY: forwarded.
    let bytes = unsafe { slice_in(buffer, size, "serializedState") }?;
    let core = deserialize::<M>(bytes)?;
    // SAFETY: forwarded.
    let slot = unsafe { out(slot, "FMUstate") }?;
    if slot.is_null() {
        *slot = Snapshot::from_core_raw(core);
    } else {
        // SAFETY: a non-null slot holds a state from this FMU.
        unsafe { Snapshot::<M>::from_raw(*slot) }?.core = core;
    }
    Ok(Status::Ok)
}
