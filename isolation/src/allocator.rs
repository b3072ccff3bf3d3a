//! The C allocator set up for runs that follow one another in one process.

/// Keeps freed memory in the process for the next run. Each run of a study or a sweep
/// allocates and frees the same tens of megabytes (rows, series, buffers); by default glibc
/// hands blocks that large back to the kernel, so every run pays again for the page faults
/// that map them in: a fifth of the time of a case of `scenarios/sr_study.toml`. Blocks over
/// 32 MB (the largest threshold glibc takes) are still mapped apart and returned when freed.
///
/// Called by `quadfmi` as it starts and by every worker process of a pool
/// ([`crate::pool::serve`]); never behind a library user's back.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt changes two settings of glibc's allocator under the allocator's own
    // lock; a value it does not take is refused with 0 and changes nothing.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 512 << 20);
    }
}
