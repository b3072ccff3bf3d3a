//! A single-producer, single-consumer ring of framed messages in the channel's shared bytes.
//!
//! A frame is `len: u32, tag: u32, payload[len]`, padded to 8 bytes. The producer writes a
//! frame past `head` and then publishes it by advancing `head` (Release); the consumer reads
//! frames up to `head` (Acquire) and frees them by advancing `tail`. A full ring makes the
//! producer wait for the consumer, so nothing is ever dropped. A message longer than half the
//! ring (the column names or a row of a very wide model) goes as several frames, every one but
//! the last with [`CONTINUED`] in its tag, and the consumer joins them.

use std::sync::atomic::Ordering;
use std::time::Duration;

use quadfmi_fmi_import::error::{Error, ErrorKind, Result};

use super::channel::Channel;

const FRAME_HEADER: usize = 8;

/// The tag bit of a frame that the next frame continues; message tags stay below it.
pub const CONTINUED: u32 = 1 << 31;

/// The longest message a consumer joins; more is taken as a corrupt channel.
const MAX_MESSAGE: usize = u32::MAX as usize;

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
        debug_assert!(tag & CONTINUED == 0, "tag {tag:#x} uses the continuation bit");
        let payload: usize = parts.iter().map(|p| p.len()).sum();
        if payload > MAX_MESSAGE {
            return Err(Error::new(
                ErrorKind::Usage,
                format!(
                    "a message of {payload} bytes is longer than the {MAX_MESSAGE} bytes the supervising process takes"
                ),
            ));
        }
        // At most half the ring per frame, so that the consumer can drain one while the next is written.
        let longest = (self.channel.capacity() / 2 - FRAME_HEADER) / 8 * 8;
        if payload <= longest {
            return self.push_frame(tag, payload, parts);
        }
        let whole = parts.concat();
        let mut pieces = whole.chunks(longest).peekable();
        while let Some(piece) = pieces.next() {
            let more = if pieces.peek().is_some() { CONTINUED } else { 0 };
            self.push_frame(tag | more, piece.len(), &[piece])?;
        }
        Ok(())
    }

    /// Writes one frame of `payload` bytes made of `parts`, which fits half the ring.
    fn push_frame(&mut self, tag: u32, payload: usize, parts: &[&[u8]]) -> Result<()> {
        let total = frame_len(payload);
        let capacity = self.channel.capacity();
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
    /// The frames of a message whose last frame has not come yet.
    joined: Vec<u8>,
}

impl<'a> Consumer<'a> {
    /// The consumer of `channel`; there must be only one.
    pub fn new(channel: &'a Channel) -> Self {
        Consumer { channel, tail: channel.header().tail.load(Ordering::Relaxed), joined: Vec::new() }
    }

    /// The next message: its tag, with its payload in `payload`; `None` if none is waiting
    /// whole.
    pub fn pop(&mut self, payload: &mut Vec<u8>) -> Result<Option<u32>> {
        loop {
            let Some(tag) = self.pop_frame(payload)? else { return Ok(None) };
            if tag & CONTINUED == 0 && self.joined.is_empty() {
                return Ok(Some(tag));
            }
            if self.joined.len() + payload.len() > MAX_MESSAGE {
                return Err(corrupt());
            }
            self.joined.extend_from_slice(payload);
            if tag & CONTINUED == 0 {
                std::mem::swap(payload, &mut self.joined);
                self.joined.clear();
                return Ok(Some(tag));
            }
        }
    }

    /// The next frame, as it is in the ring.
    fn pop_frame(&mut self, payload: &mut Vec<u8>) -> Result<Option<u32>> {
        let header = self.channel.header();
        let head = header.head.load(Ordering::Acquire);
        if head == self.tail {
            return Ok(None);
        }
        let published = head.wrapping_sub(self.tail);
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

fn corrupt() -> Error {
    Error::new(ErrorKind::Usage, "the channel from the child process is corrupt (its memory was overwritten)")
}

#[cfg(test)]
mod tests {
    use super::*;
    use quadfmi_fmi_import::temp_dir::TempDir;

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
    fn messages_longer_than_the_ring_arrive_whole_between_short_ones() {
        let dir = TempDir::new("ring-test").unwrap();
        let channel = Channel::create(&dir.path().join("ch"), 4096).unwrap();
        let reader = Channel::open(channel.path()).unwrap();
        // 10 000 bytes is five frames of the 4 KiB ring; 2048 - 8 is one frame exactly.
        let sizes = [10_000, 5, 2040, 2041, 0, 12_345, 3];
        let message = |i: usize| -> Vec<u8> { (0..sizes[i]).map(|k| (k * 7 + i) as u8).collect() };
        std::thread::scope(|s| {
            s.spawn(|| {
                let mut p = Producer::new(&channel);
                for i in 0..sizes.len() {
                    let m = message(i);
                    let (a, b) = m.split_at(m.len() / 2);
                    p.push(i as u32, &[a, b]).unwrap();
                }
            });
            let mut c = Consumer::new(&reader);
            let mut buf = Vec::new();
            let mut i = 0;
            while i < sizes.len() {
                match c.pop(&mut buf).unwrap() {
                    Some(tag) => {
                        assert_eq!(tag as usize, i);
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
