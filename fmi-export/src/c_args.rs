//! Checked views of the importer's C arguments: arrays (null with n > 0 is an error) and
//! strings (null or non-UTF-8 is an error).

use std::ffi::{c_char, CStr};

use crate::failure::{CallResult, Failure};

/// The `n` elements at `ptr`; `ptr` may be null only when `n == 0`.
///
/// # Safety
/// A non-null `ptr` must point to `n` readable elements that outlive the call.
pub unsafe fn slice_in<'a, T>(ptr: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(Failure::error(format!("{what} is null but has {n} elements")));
    }
    if !ptr.is_aligned() {
        return Err(Failure::error(format!("{what} is not aligned")));
    }
    // SAFETY: non-null, aligned, `n` readable elements by the caller's promise.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// The `n` writable elements at `ptr`; `ptr` may be null only when `n == 0`.
///
/// # Safety
/// A non-null `ptr` must point to `n` writable elements that outlive the call.
pub unsafe fn slice_out<'a, T>(ptr: *mut T, n: usize, what: &str) -> CallResult<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(Failure::error(format!("{what} is null but has {n} elements")));
    }
    if !ptr.is_aligned() {
        return Err(Failure::error(format!("{what} is not aligned")));
    }
    // SAFETY: non-null, aligned, `n` writable elements by the caller's promise.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A required output pointer.
///
/// # Safety
/// A non-null `ptr` must be writable.
pub unsafe fn out<'a, T>(ptr: *mut T, what: &str) -> CallResult<&'a mut T> {
    if ptr.is_null() || !ptr.is_aligned() {
        return Err(Failure::error(format!("{what} is null")));
    }
    // SAFETY: non-null, aligned, writable by the caller's promise.
    Ok(unsafe { &mut *ptr })
}

/// A C string argument, which may be absent.
///
/// # Safety
/// A non-null `ptr` must point to a NUL-terminated string.
pub unsafe fn opt_str<'a>(ptr: *const c_char, what: &str) -> CallResult<Option<&'a str>> {
    if ptr.is_null() {
        return Ok(None);
    }
    // SAFETY: non-null and NUL-terminated by the caller's promise.
    let text = unsafe { CStr::from_ptr(ptr) };
    text.to_str().map(Some).map_err(|_| Failure::error(format!("{what} is not valid UTF-8")))
}

/// A required C string argument.
///
/// # Safety
/// As for [`opt_str`].
pub unsafe fn req_str<'a>(ptr: *const c_char, what: &str) -> CallResult<&'a str> {
    // SAFETY: forwarded.
    unsafe { opt_str(ptr, what) }?.ok_or_else(|| Failure::error(format!("{what} is null")))
}

/// An array of C strings.
///
/// # Safety
/// As for [`slice_in`] and [`opt_str`] for every element.
pub unsafe fn str_array<'a>(ptr: *const *const c_char, n: usize, what: &str) -> CallResult<Vec<&'a str>> {
    // SAFETY: forwarded.
    let pointers = unsafe { slice_in(ptr, n, what) }?;
    pointers
        .iter()
        .enumerate()
        // SAFETY: forwarded.
        .map(|(i, &p)| unsafe { req_str(p, &format!("{what}[{i}]")) })
        .collect()
}
