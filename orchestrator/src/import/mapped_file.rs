//! The bytes of a file just unpacked, read where the kernel holds them (its page cache) instead
//! of in a fresh buffer: on Unix the file is mapped into memory, which for a description of
//! 140 MB takes 7 ms, where filling a fresh buffer took 0.15 s of first touches of memory.

use std::fs::File;

/// A file's bytes, mapped read-only (unmapped on drop) or, elsewhere, read.
pub(crate) struct MappedFile {
    #[cfg(unix)]
    map: Option<(std::ptr::NonNull<libc::c_void>, usize)>,
    #[cfg(not(unix))]
    bytes: Vec<u8>,
}

impl MappedFile {
    /// The `len` bytes of `file`, which this process wrote into a folder of its own and which
    /// nothing changes while they are mapped.
    pub(crate) fn new(file: &File, len: usize) -> std::io::Result<MappedFile> {
        #[cfg(unix)]
        {
            use std::os::fd::AsRawFd;
            if len == 0 {
                return Ok(MappedFile { map: None });
            }
            #[cfg(any(target_os = "linux", target_os = "android"))]
            let populate = libc::MAP_POPULATE;
            #[cfg(not(any(target_os = "linux", target_os = "android")))]
            let populate = 0;
            // SAFETY: a fresh private read-only mapping of `len` bytes of an open file, which
            // aliases no Rust object; the result is checked before use.
            let at = unsafe {
                libc::mmap(
                    std::ptr::null_mut(),
                    len,
                    libc::PROT_READ,
                    libc::MAP_PRIVATE | populate,
                    file.as_raw_fd(),
                    0,
                )
            };
            if at == libc::MAP_FAILED {
                return Err(std::io::Error::last_os_error());
            }
            let at = std::ptr::NonNull::new(at).ok_or_else(|| std::io::Error::other("mapped at address 0"))?;
            Ok(MappedFile { map: Some((at, len)) })
        }
        #[cfg(not(unix))]
        {
            use std::io::Read;
            let mut bytes = Vec::with_capacity(len);
            (&*file).take(len as u64).read_to_end(&mut bytes)?;
            Ok(MappedFile { bytes })
        }
    }

    /// The bytes.
    pub(crate) fn bytes(&self) -> &[u8] {
        #[cfg(unix)]
        match self.map {
            // SAFETY: `len` mapped readable bytes at `at`, mapped until `self` drops. The file
            // is in the process's own folder (mode 0700), unpacked and not yet handed to the
            // FMU's code, so no one truncates or rewrites it meanwhile.
            Some((at, len)) => unsafe { std::slice::from_raw_parts(at.as_ptr().cast::<u8>(), len) },
            None => &[],
        }
        #[cfg(not(unix))]
        &self.bytes
    }
}

impl Drop for MappedFile {
    fn drop(&mut self) {
        #[cfg(unix)]
        if let Some((at, len)) = self.map {
            // SAFETY: the mapping made in `new`, unmapped once; no slice of it outlives `self`.
            unsafe { libc::munmap(at.as_ptr(), len) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::import::temp_dir::TempDir;

    #[test]
    fn a_mapped_file_reads_as_written() {
        let dir = TempDir::new("mapped-file").expect("dir");
        for len in [0, 1, 4095, 4096, 3 << 20] {
            let path = dir.path().join(format!("f{len}"));
            let content: Vec<u8> = (0..len).map(|i| (i % 253) as u8).collect();
            std::fs::write(&path, &content).expect("write");
            let file = File::open(&path).expect("open");
            let mapped = MappedFile::new(&file, len).expect("map");
            assert!(mapped.bytes() == content, "{len} bytes");
        }
    }
}
