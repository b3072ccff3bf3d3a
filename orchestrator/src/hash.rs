//! A fast hasher for the internal maps keyed by variable names, value references and indices.
//!
//! The std default (SipHash) resists crafted keys, which buys nothing here: the keys come from
//! an FMU's own description and a system file, and an FMU runs its own code anyway. This is the
//! multiply-rotate hash of the Rust compiler ("FxHash"), a few times faster on short keys, which
//! matters when a description has a million variables.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// A `HashMap` with [`FxHasher`].
pub(crate) type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FxHasher>>;

/// A `FastMap` with room for `n` entries.
pub(crate) fn fast_map<K, V>(n: usize) -> FastMap<K, V> {
    FastMap::with_capacity_and_hasher(n, BuildHasherDefault::default())
}

/// Hashes eight bytes at a time: rotate, xor in, multiply by an odd constant.
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct FxHasher(u64);

impl FxHasher {
    fn add(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

impl Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut words = bytes.chunks_exact(8);
        for word in &mut words {
            self.add(u64::from_le_bytes(word.try_into().expect("eight bytes")));
        }
        let rest = words.remainder();
        if !rest.is_empty() {
            // The bytes as a little-endian word, gathered one by one: a copy of a length known
            // only here is a call to `memcpy` (a twentieth of reading 10^6 names).
            let last = rest.iter().rev().fold(0u64, |word, &b| (word << 8) | u64::from(b));
            self.add(last);
        }
    }

    fn write_u8(&mut self, i: u8) {
        self.add(u64::from(i));
    }

    fn write_u32(&mut self, i: u32) {
        self.add(u64::from(i));
    }

    fn write_u64(&mut self, i: u64) {
        self.add(i);
    }

    fn write_usize(&mut self, i: usize) {
        self.add(i as u64);
    }

    // The multiply mixes each input bit only into higher bits, and the map picks buckets by the
    // low bits: rotate the well-mixed upper middle down (as rustc-hash 2 does), else names that
    // share their first bytes crowd a few buckets.
    fn finish(&self) -> u64 {
        self.0.rotate_left(26)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_keys_hash_equally_and_near_keys_differ() {
        let hash = |s: &str| {
            let mut h = FxHasher::default();
            h.write(s.as_bytes());
            h.finish()
        };
        assert_eq!(hash("y123456789"), hash("y123456789"));
        // The last bytes count as a little-endian word padded with zeros.
        let mut padded = FxHasher::default();
        padded.add(u64::from_le_bytes(*b"y1234567"));
        padded.add(u64::from_le_bytes([b'8', b'9', 0, 0, 0, 0, 0, 0]));
        assert_eq!(hash("y123456789"), padded.finish());
        assert_ne!(hash("y123456789"), hash("y123456788"));
        let mut map: FastMap<String, usize> = fast_map(4);
        for i in 0..1000 {
            map.insert(format!("y{i}"), i);
        }
        assert!((0..1000).all(|i| map[&format!("y{i}")] == i));
    }
}
