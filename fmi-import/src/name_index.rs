//! Variables by name: a hash table of variable indices whose keys are the names the variables
//! hold, so that no name is copied (a map of `String`s cost a copy and an allocation per
//! variable, 10^6 of them and 40 MB for a description of 10^6 variables).
//!
//! A slot's place is given by the top bits of its hash, so the table is built in one sweep:
//! the hashes sorted, each slot lands at or just after the previous one (filling the table
//! in hash order of arrival, each insertion a likely cache miss, took 0.4 s for 10^6 names).

use std::hash::Hasher;

use rustc_hash::FxHasher;

/// What the index keys on: an entry's name (a variable's, in a model description).
pub(crate) trait Named {
    /// The name.
    fn name(&self) -> &str;
}

/// A slot: the variable's index and 32 bits of its name's hash (whose top bits place the
/// slot, and which spare most comparisons of names), or `EMPTY`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Slot {
    index: u32,
    hash: u32,
}

const EMPTY: Slot = Slot { index: u32::MAX, hash: 0 };

/// The index of the first variable of each name, in a table with open addressing and linear
/// probing, never more than seven eighths full.
#[derive(Debug, Clone, Default)]
pub(crate) struct NameIndex {
    slots: Vec<Slot>,
    len: usize,
}

fn hash(name: &str) -> u32 {
    let mut h = FxHasher::default();
    h.write(name.as_bytes());
    // The top bits place a slot, and FxHash leaves some bits of its result alike for names
    // alike (its top ones all equal for names with one first byte, which piled 10^6 names
    // into one run of the table): mix every bit into every bit (the splitmix64 finalizer).
    let mut x = h.finish();
    x = (x ^ (x >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    ((x ^ (x >> 31)) >> 32) as u32
}

impl NameIndex {
    /// An empty index with room for `n` names.
    fn with_capacity(n: usize) -> NameIndex {
        let size = (n + n / 7 + 1).next_power_of_two().max(16);
        NameIndex { slots: vec![EMPTY; size], len: 0 }
    }

    /// Where the probe for hash `h` starts.
    fn home(&self, h: u32) -> usize {
        // The top bits: slots sorted by hash are sorted by place.
        ((u64::from(h) * self.slots.len() as u64) >> 32) as usize
    }

    /// The index of `variables`, the first of each name.
    pub(crate) fn of(variables: &[impl Named]) -> NameIndex {
        let (index, _) = NameIndex::build(variables);
        index
    }

    /// The index of `variables`, the first of each name, and the first variable whose name an
    /// earlier one has (with that earlier one), if there is one.
    pub(crate) fn build(variables: &[impl Named]) -> (NameIndex, Option<(usize, usize)>) {
        let mut index = NameIndex::with_capacity(variables.len());
        // (hash, variable index) in one word, so that equal hashes sort in document order.
        let mut keys: Vec<u64> =
            variables.iter().enumerate().map(|(i, v)| (u64::from(hash(v.name())) << 32) | i as u64).collect();
        keys.sort_unstable();
        let mut duplicate: Option<(usize, usize)> = None;
        for key in keys {
            let i = key as u32 as usize;
            // The hash as sorted: hashing again would read every name in hash order, each
            // read of a variable and its name a cache miss (0.4 s for 10^6 names).
            if let Err(first) = index.insert_hashed(variables, (key >> 32) as u32, || variables[i].name(), i) {
                if duplicate.is_none_or(|(_, second)| i < second) {
                    duplicate = Some((first, i));
                }
            }
        }
        (index, duplicate)
    }

    /// The variable of `variables` called `name`.
    pub(crate) fn get(&self, variables: &[impl Named], name: &str) -> Option<usize> {
        if self.slots.is_empty() {
            return None;
        }
        let h = hash(name);
        let mask = self.slots.len() - 1;
        let mut at = self.home(h);
        loop {
            let slot = self.slots[at];
            if slot == EMPTY {
                return None;
            }
            let Slot { index: i, hash: slot_hash } = slot;
            if slot_hash == h && variables[i as usize].name() == name {
                return Some(i as usize);
            }
            at = (at + 1) & mask;
        }
    }

    /// Adds variable `index` called `name`, of which `variables` holds those added before;
    /// if one of them has that name, refuses it with the index of that one.
    #[cfg(test)]
    pub(crate) fn insert(&mut self, variables: &[impl Named], name: &str, index: usize) -> Result<(), usize> {
        self.insert_hashed(variables, hash(name), || name, index)
    }

    /// Like [`NameIndex::insert`] for a name hashing to `h`, read (by `name`) only when a slot
    /// has that hash.
    fn insert_hashed<'a>(
        &mut self,
        variables: &[impl Named],
        h: u32,
        name: impl Fn() -> &'a str,
        index: usize,
    ) -> Result<(), usize> {
        if (self.len + 1) * 8 > self.slots.len() * 7 {
            self.grow();
        }
        let mask = self.slots.len() - 1;
        let mut at = self.home(h);
        loop {
            let slot = self.slots[at];
            if slot == EMPTY {
                let index = u32::try_from(index).ok().filter(|&i| i != EMPTY.index).expect("fewer than 2^32 variables");
                self.slots[at] = Slot { index, hash: h };
                self.len += 1;
                return Ok(());
            }
            let Slot { index: i, hash: slot_hash } = slot;
            if slot_hash == h && variables[i as usize].name() == name() {
                return Err(i as usize);
            }
            at = (at + 1) & mask;
        }
    }

    /// Doubles the table, placing every slot again by its hash (no name is read).
    fn grow(&mut self) {
        let size = (self.slots.len() * 2).max(16);
        let old = std::mem::replace(&mut self.slots, vec![EMPTY; size]);
        let mask = size - 1;
        for slot in old.into_iter().filter(|&s| s != EMPTY) {
            let mut at = self.home(slot.hash);
            while self.slots[at] != EMPTY {
                at = (at + 1) & mask;
            }
            self.slots[at] = slot;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::ModelDescription;

    #[test]
    fn every_name_is_found_through_growth_and_a_second_name_is_refused() {
        let xml: String = (0..1000)
            .map(|i| format!(r#"<ScalarVariable name="y{i}" valueReference="{i}"><Real/></ScalarVariable>"#))
            .collect();
        let xml = format!(
            r#"<fmiModelDescription fmiVersion="2.0"><ModelVariables>{xml}</ModelVariables></fmiModelDescription>"#
        );
        let variables = ModelDescription::parse(&xml).expect("md").variables;
        let index = NameIndex::of(&variables);
        assert!((0..1000).all(|i| index.get(&variables, &format!("y{i}")) == Some(i)));
        assert_eq!(index.get(&variables, "y1000"), None);
        assert_eq!(index.get(&variables, ""), None);
        let mut again = index.clone();
        assert_eq!(again.insert(&variables, "y17", 1000), Err(17));
        assert_eq!(NameIndex::default().get(&variables, "y1"), None);
        let mut grown = NameIndex::default();
        assert!((0..1000).all(|i| grown.insert(&variables, &variables[i].name, i).is_ok()));
        assert!((0..1000).all(|i| grown.get(&variables, &format!("y{i}")) == Some(i)));
    }

    /// The longest run of slots a lookup may walk.
    fn longest_probe(index: &NameIndex) -> usize {
        let mask = index.slots.len() - 1;
        let mut longest = 0;
        for (at, &Slot { hash: h, .. }) in index.slots.iter().enumerate().filter(|&(_, &s)| s != EMPTY) {
            longest = longest.max(((at + index.slots.len() - index.home(h)) & mask) + 1);
        }
        longest
    }

    #[test]
    fn names_alike_spread_over_the_table() {
        let xml: String = (0..100_000)
            .map(|i| format!(r#"<ScalarVariable name="y[{i}]" valueReference="{i}"><Real/></ScalarVariable>"#))
            .collect();
        let xml = format!(
            r#"<fmiModelDescription fmiVersion="2.0"><ModelVariables>{xml}</ModelVariables></fmiModelDescription>"#
        );
        let md = ModelDescription::parse(&xml).expect("md");
        let index = NameIndex::of(&md.variables);
        // About log2 of the count for a table at most seven eighths full with hashes spread evenly.
        assert!(longest_probe(&index) < 64, "{}", longest_probe(&index));
        assert_eq!(md.variable("y[99999]").map(|(i, _)| i), Some(99_999));
    }

    #[test]
    fn the_first_name_given_twice_in_document_order_is_the_duplicate() {
        let names = ["a", "b", "c", "b", "a", "b"];
        let xml: String = names
            .iter()
            .enumerate()
            .map(|(i, n)| format!(r#"<ScalarVariable name="{n}" valueReference="{i}"><Real/></ScalarVariable>"#))
            .collect();
        let xml = format!(
            r#"<fmiModelDescription fmiVersion="2.0"><ModelVariables>{xml}</ModelVariables></fmiModelDescription>"#
        );
        let e = ModelDescription::parse(&xml).expect_err("duplicates");
        assert!(e.message().contains("'b', ScalarVariable 2 (value reference 1) and ScalarVariable 4"), "{e}");
    }
}
