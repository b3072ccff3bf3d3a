//! A single-producer, single-consumer ring of framed messages in the channel's shared bytes.
//!
//! A frame is `len: u32, tag: u32, payload[len]`, padded to 8 bytes. The producer writes a
//! frame past `head` and then publishes it by advancing `head` (Release); the consumer reads
//! frames up to `head` (Acquire) and frees them by advancing `tail`. A full ring makes the
//! producer wait for the consumer, so nothing is ever dropped.

use std::sync::atomic::Ordering;
use std::time::Duration;

use crate::error::{Error, ErrorKind, Result};

use super::channel::Channel;

const FRAME_HEADER: usize = 8;

fn frame_len(payload: usize) -> usize {
    FRAME_HEADER + payload.div_ceil(8) * 8
}

/// The child's end of the ring. Several may exist one after the other, or side by side in
/// the one thread that writes (the head is read back at every push), never in two threads.
pub struct Producer<'a> {
    channel: &'a Channel,
}

impl<'a> Producer<'a> {
    /// A producer of `channel`.
    pub fn new(channel: &'a Channel) -> Self {
        Producer { channel }
    }

    /// The channel it writes to.
    pub fn channel(&self) -> &'a Channel {
        self.channel
    }

    /// Sends one message made of `parts` (concatenated), waiting while the ring is full.
    pub fn push(&mut self, tag: u32, parts: &[&[u8]]) -> Result<()> {
        let payload: usize = parts.iter().map(|p| p.len()).sum();
        let total = frame_len(payload);
        let capacity = self.channel.capacity();
        if total > capacity || payload > u32::MAX as usize {
            return Err(Error::new(
                ErrorKind::Usage,
                format!("a message of {payload} bytes does not fit the {capacity}-byte channel to the supervising process"),
            ));
        }
        let header = self.channel.header();
        let head = header.head.load(Ordering::Relaxed);
        while head - header.tail.load(Ordering::Acquire) + total as u64 > capacity as u64 {
            // The consumer formats and writes what it took; a short sleep costs less than
            // spinning on the other core it needs.
            std::thread::sleep(Duration::from_micros(20));
        }
        let mut at = head;
        self.write(at, &(payload as u32).to_le_bytes());
        self.write(at + 4, &tag.to_le_bytes());
        at += FRAME_HEADER as u64;
        for part in parts {
            self.write(at, part);
            at += part.len() as u64;
        }
        header.head.store(head + total as u64, Ordering::Release);
        Ok(())
    }

    fn write(&self, at: u64, bytes: &[u8]) {
        let capacity = self.channel.capacity();
        let start = (at % capacity as u64) as usize;
        let first = bytes.len().min(capacity - start);
        // SAFETY: `start + first <= capacity` and `bytes.len() - first <= capacity` (a frame is
        // never longer than the ring), so both copies stay inside the ring's bytes; they lie
        // past the published `head` and before `tail + capacity`, which the consumer does not
        // read until `head` moves past them.
        unsafe {
            let data = self.channel.data();
            std::ptr::copy_nonoverlapping(bytes.as_ptr(), data.add(start), first);
            std::ptr::copy_nonoverlapping(bytes.as_ptr().add(first), data, bytes.len() - first);
        }
    }
}

/// The parent's end of the ring. It trusts nothing it reads: a frame that does not fit what
/// was published is an error, never a read outside the ring.
pub struct Consumer<'a> {
    channel: &'a Channel,
    tail: u64,
}

impl<'a> Consumer<'a> {
    /// The consumer of `channel`; there must be only one.
    pub fn new(channel: &'a Channel) -> Self {
        Consumer { channel, tail: channel.header().tail.load(Ordering::Relaxed) }
    }

    /// The next message: its tag, with its payload in `payload`; `None` if none is waiting.
    pub fn pop(&mut self, payload: &mut Vec<u8>) -> Result<Option<u32>> {
        let header = self.channel.header();
        let head = header.head.load(Ordering::Acquire);
        if head == self.tail {
            return Ok(None);
        }
        let published = head.wrapping_sub(self.tail);
        let corrupt = || Error::new(ErrorKind::Usage, "the channel from the child process is corrupt (its memory was overwritten)");
        if published < FRAME_HEADER as u64 || published > self.channel.capacity() as u64 {
            return Err(corrupt());
        }
        let mut word = [0u8; 4];
        self.read(self.tail, &mut word);
        let len = u32::from_le_bytes(word) as usize;
        self.read(self.tail + 4, &mut word);
        let tag = u32::from_le_bytes(word);
        let total = frame_len(len);
        if total as u64 > published {
            return Err(corrupt());
        }
        payload.resize(len, 0);
        self.read(self.tail + FRAME_HEADER as u64, payload);
        self.tail += total as u64;
        header.tail.store(self.tail, Ordering::Release);
        Ok(Some(tag))
    }

    fn read(&self, at: u64, out: &mut [u8]) {
        let capacity = self.channel.capacity();
        let start = (at % capacity as u64) as usize;
        let first = out.len().min(capacity - start);
        // SAFETY: as in `Producer::write`: both copies stay inside the ring's bytes (the caller
        // checked the frame against what was published), which the producer does not write
        // again until `tail` moves past them.
        unsafe {
            let data = self.channel.data();
            std::ptr::copy_nonoverlapping(data.add(start), out.as_mut_ptr(), first);
            std::ptr::copy_nonoverlapping(data, out.as_mut_ptr().add(first), out.len() - first);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::import::temp_dir::TempDir;

    #[test]
    fn messages_arrive_whole_and_in_order_across_wraps_and_threads() {
        let dir = TempDir::new("ring-test").unwrap();
        let channel = Channel::create(&dir.path().join("ch"), 4096).unwrap();
        let reader = Channel::open(channel.path()).unwrap();
        // Sizes that are not multiples of 8 and that wrap around the 4 KiB ring many times.
        let message = |i: u32| -> Vec<u8> { (0..(i * 37) % 1500).map(|k| (k ^ i) as u8).collect() };
        std::thread::scope(|s| {
            s.spawn(|| {
                let mut p = Producer::new(&channel);
                for i in 0..2000 {
                    let m = message(i);
                    let (a, b) = m.split_at(m.len() / 3);
                    p.push(i, &[a, b]).unwrap();
                }
            });
            let mut c = Consumer::new(&reader);
            let mut buf = Vec::new();
            let mut i = 0;
            while i < 2000 {
                match c.pop(&mut buf).unwrap() {
                    Some(tag) => {
                        assert_eq!(tag, i);
                        assert_eq!(buf, message(i), "message {i}");
                        i += 1;
                    }
                    None => std::thread::yield_now(),
                }
            }
            assert_eq!(c.pop(&mut buf).unwrap(), None);
        });
    }

    #[test]
    fn a_message_larger_than_the_ring_is_an_error_not_a_hang() {
        let dir = TempDir::new("ring-test").unwrap();
        let channel = Channel::create(&dir.path().join("ch"), 4096).unwrap();
        let e = Producer::new(&channel).push(1, &[&[0u8; 4096]]).unwrap_err();
        assert!(e.to_string().contains("does not fit"), "{e}");
    }

    #[test]
    fn a_scribbled_frame_is_reported_not_followed() {
        let dir = TempDir::new("ring-test").unwrap();
        let channel = Channel::create(&dir.path().join("ch"), 4096).unwrap();
        Producer::new(&channel).push(7, &[b"hello"]).unwrap();
        // Overwrite the frame's length with more than was published.
        // SAFETY: the first 4 bytes of the ring, inside the mapping.
        unsafe { std::ptr::copy_nonoverlapping(9999u32.to_le_bytes().as_ptr(), channel.data(), 4) };
        let e = Consumer::new(&channel).pop(&mut Vec::new()).unwrap_err();
        assert!(e.to_string().contains("corrupt"), "{e}");
    }
}
