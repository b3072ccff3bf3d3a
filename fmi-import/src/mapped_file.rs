//! The bytes of a file just unpacked, read where the kernel holds them (its page cache) instead
//! of in a fresh buffer: the file is mapped into memory (`memmap2`), which for a description of
//! 140 MB takes 7 ms, where filling a fresh buffer took 0.15 s of first touches of memory.

use std::fs::File;

/// A file's bytes, mapped read-only (unmapped on drop).
pub(crate) struct MappedFile {
    /// `None` for an empty file, which has nothing to map.
    map: Option<memmap2::Mmap>,
}

impl MappedFile {
    /// The `len` bytes of `file`, which this process wrote into a folder of its own and which
    /// nothing changes while they are mapped.
    pub(crate) fn new(file: &File, len: usize) -> std::io::Result<MappedFile> {
        if len == 0 {
            return Ok(MappedFile { map: None });
        }
        // SAFETY: a private read-only mapping of `len` bytes of a file in the process's own
        // folder (mode 0700), unpacked and not yet handed to the FMU's code, so no one
        // truncates or rewrites it while it is mapped. Pages are read in at once (populate).
        let map = unsafe { memmap2::MmapOptions::new().len(len).populate().map_copy_read_only(file)? };
        Ok(MappedFile { map: Some(map) })
    }

    /// The bytes.
    pub(crate) fn bytes(&self) -> &[u8] {
        self.map.as_deref().unwrap_or(&[])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::temp_dir::TempDir;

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
