//! The file both processes map: a header (the breadcrumb of the call in progress, the ring's
//! counters, whether the child finished) followed by the ring's bytes.
//!
//! Everything the two processes share is an atomic in the header; the ring's bytes are
//! written by the producer only past `head` and read by the consumer only before it, so the
//! two never touch the same byte at once. The parent treats everything it reads as untrusted
//! (a dying FMU may scribble anywhere in the child's memory, the mapping included).

use std::fs::{File, OpenOptions};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, AtomicU64, Ordering};

use quadfmi_fmi_import::error::{Error, ErrorKind, Result};

use super::breadcrumb::{Call, Crumb, IDLE};

const MAGIC: u64 = u64::from_le_bytes(*b"quadfmi1");

/// The shared header. Producer and consumer counters sit on cache lines of their own.
#[repr(C)]
pub(crate) struct Header {
    magic: AtomicU64,
    capacity: AtomicU64,
    /// Set by the child as its very last act when it ends on its own (success or an error it
    /// reported itself); a child that dies or exits from inside an FMU leaves it 0.
    finished: AtomicU32,
    _pad0: u32,
    pub(crate) crumb_seq: AtomicU64,
    pub(crate) crumb_what: AtomicU64,
    pub(crate) crumb_time: AtomicU64,
    _pad1: [u64; 2],
    /// Bytes ever written into the ring (producer).
    pub(crate) head: AtomicU64,
    _pad2: [u64; 7],
    /// Bytes ever consumed from the ring (consumer).
    pub(crate) tail: AtomicU64,
    _pad3: [u64; 7],
}

/// Where the ring's bytes start in the file.
const DATA_OFFSET: usize = 256;
const _: () = assert!(std::mem::size_of::<Header>() <= DATA_OFFSET);

/// One mapping of the channel file.
pub struct Channel {
    ptr: *mut u8,
    len: usize,
    capacity: usize,
    path: PathBuf,
    _file: File,
}

// SAFETY: the mapping is shared memory whose shared fields are all atomics; the ring's bytes
// are partitioned between one producer and one consumer by the `head`/`tail` protocol of
// `ring.rs`, so handing the mapping to another thread cannot create a data race.
unsafe impl Send for Channel {}
// SAFETY: as above; `&Channel` only gives access through atomics or the ring protocol.
unsafe impl Sync for Channel {}

impl Channel {
    /// Creates the channel file `path` (which must not exist) with room for `capacity` bytes
    /// of messages, a power of two of at least 4 KiB, and maps it.
    pub fn create(path: &Path, capacity: usize) -> Result<Channel> {
        if !capacity.is_power_of_two() || capacity < 4096 {
            return Err(Error::new(
                ErrorKind::Usage,
                format!("channel capacity {capacity} is not a power of two of at least 4096"),
            ));
        }
        let file = OpenOptions::new()
            .read(true)
            .write(true)
            .create_new(true)
            .open(path)
            .map_err(|e| Error::io(path, "cannot create channel file", e))?;
        file.set_len((DATA_OFFSET + capacity) as u64).map_err(|e| Error::io(path, "cannot size channel file", e))?;
        let channel = Channel::map(path, file)?;
        channel.header().capacity.store(capacity as u64, Ordering::Relaxed);
        channel.header().crumb_what.store(IDLE, Ordering::Relaxed);
        channel.header().magic.store(MAGIC, Ordering::Release);
        Ok(channel)
    }

    /// Maps an existing channel file made by [`Channel::create`].
    pub fn open(path: &Path) -> Result<Channel> {
        let file = OpenOptions::new()
            .read(true)
            .write(true)
            .open(path)
            .map_err(|e| Error::io(path, "cannot open channel file", e))?;
        let channel = Channel::map(path, file)?;
        let header = channel.header();
        let capacity = header.capacity.load(Ordering::Relaxed) as usize;
        if header.magic.load(Ordering::Acquire) != MAGIC || capacity != channel.capacity {
            return Err(Error::new(ErrorKind::Usage, format!("{} is not a channel file", path.display())));
        }
        Ok(channel)
    }

    fn map(path: &Path, file: File) -> Result<Channel> {
        use std::os::fd::AsRawFd;
        let len = file.metadata().map_err(|e| Error::io(path, "cannot read channel file", e))?.len() as usize;
        if len <= DATA_OFFSET || !(len - DATA_OFFSET).is_power_of_two() {
            return Err(Error::new(ErrorKind::Usage, format!("{} is not a channel file (size {len})", path.display())));
        }
        // SAFETY: a fresh shared read-write mapping of a file we hold open; the kernel picks the
        // address, and the result is checked before use.
        let ptr = unsafe {
            libc::mmap(
                std::ptr::null_mut(),
                len,
                libc::PROT_READ | libc::PROT_WRITE,
                libc::MAP_SHARED,
                file.as_raw_fd(),
                0,
            )
        };
        if ptr == libc::MAP_FAILED {
            return Err(Error::io(path, "cannot map channel file", std::io::Error::last_os_error()));
        }
        Ok(Channel { ptr: ptr.cast(), len, capacity: len - DATA_OFFSET, path: path.to_path_buf(), _file: file })
    }

    pub(crate) fn header(&self) -> &Header {
        // SAFETY: the mapping is page-aligned and at least DATA_OFFSET long, which holds a
        // Header; every field is an atomic (or padding), valid for any bit pattern.
        unsafe { &*self.ptr.cast::<Header>() }
    }

    /// The ring's bytes. Only the ring module reads and writes them, each side only its part.
    pub(crate) fn data(&self) -> *mut u8 {
        // SAFETY: DATA_OFFSET is inside the mapping (checked in `map`).
        unsafe { self.ptr.add(DATA_OFFSET) }
    }

    /// The ring's size in bytes.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// The channel file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The child's last act when it ends on its own.
    pub fn mark_finished(&self) {
        self.header().finished.store(1, Ordering::Release);
    }

    /// Whether the child ended on its own.
    pub fn finished(&self) -> bool {
        self.header().finished.load(Ordering::Acquire) == 1
    }

    /// The call in progress (or the last one), as the child last noted it.
    pub fn crumb(&self) -> Crumb {
        let h = self.header();
        let seq = h.crumb_seq.load(Ordering::Acquire);
        Crumb::unpack(seq, h.crumb_what.load(Ordering::Relaxed), f64::from_bits(h.crumb_time.load(Ordering::Relaxed)))
    }

    /// The child notes that `unit` (or none) enters `call` at simulation time `time`. One
    /// writer per channel: the child's thread that runs the units.
    #[inline]
    pub fn enter(&self, unit: Option<u32>, version: u8, call: Call, time: f64) {
        let h = self.header();
        let what = Crumb::entering(unit, version, call);
        h.crumb_time.store(time.to_bits(), Ordering::Relaxed);
        h.crumb_what.store(what, Ordering::Relaxed);
        // Single writer: a plain increment; Release orders the two stores before it.
        let seq = h.crumb_seq.load(Ordering::Relaxed);
        h.crumb_seq.store(seq.wrapping_add(1), Ordering::Release);
    }

    /// The call entered last has returned.
    #[inline]
    pub fn leave(&self) {
        let h = self.header();
        let what = h.crumb_what.load(Ordering::Relaxed);
        h.crumb_what.store(Crumb::returned(what), Ordering::Release);
    }
}

impl Drop for Channel {
    fn drop(&mut self) {
        // SAFETY: `ptr`/`len` are the mapping made in `map`, unmapped exactly once here; no
        // reference into it outlives `self`.
        unsafe {
            libc::munmap(self.ptr.cast(), self.len);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quadfmi_fmi_import::temp_dir::TempDir;

    #[test]
    fn a_second_mapping_sees_what_the_first_wrote() {
        let dir = TempDir::new("channel-test").unwrap();
        let path = dir.path().join("ch");
        let a = Channel::create(&path, 4096).unwrap();
        let b = Channel::open(&path).unwrap();
        assert_eq!(b.capacity(), 4096);
        assert!(!b.finished());
        a.mark_finished();
        assert!(b.finished());
    }

    #[test]
    fn files_that_are_not_channels_are_refused() {
        let dir = TempDir::new("channel-test").unwrap();
        let path = dir.path().join("junk");
        std::fs::write(&path, vec![0u8; 256 + 4096]).unwrap();
        let e = Channel::open(&path).err().unwrap();
        assert!(e.to_string().contains("is not a channel file"), "{e}");
        assert!(Channel::create(&dir.path().join("odd"), 5000).is_err());
        assert!(Channel::create(&path, 4096).is_err(), "an existing file is not overwritten");
    }

    #[test]
    fn the_reader_sees_unit_call_time_and_whether_it_returned() {
        let dir = TempDir::new("crumb-test").unwrap();
        let ch = Channel::create(&dir.path().join("ch"), 4096).unwrap();
        let before = ch.crumb();
        assert_eq!((before.unit, before.call, before.inside), (None, Call::SetUp, false));
        ch.enter(Some(2), 3, Call::DoStep, 1.25);
        let c = ch.crumb();
        assert_eq!((c.unit, c.call, c.version, c.time, c.inside), (Some(2), Call::DoStep, 3, 1.25, true));
        assert_eq!(c.call.fmi_name(c.version), "fmi3DoStep");
        ch.leave();
        let after = ch.crumb();
        assert_eq!((after.seq, after.inside), (c.seq, false));
        ch.enter(None, 0, Call::SetUp, 0.0);
        assert_ne!(ch.crumb().seq, c.seq);
    }
}
