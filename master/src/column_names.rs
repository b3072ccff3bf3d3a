//! The names of the recorded columns, held in one buffer: a run of 10^6 columns names them in
//! two allocations instead of 10^6 (building those strings took 0.06 s, decoding them again in
//! a supervised run's parent 0.1 s, and freeing them as long again).

/// Column names in order, each as the recorder writes it (`instance.element`).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ColumnNames {
    text: String,
    /// Where each name ends in `text`.
    ends: Vec<usize>,
}

impl ColumnNames {
    /// No names yet.
    pub fn new() -> ColumnNames {
        ColumnNames::default()
    }

    /// Room for `columns` more names.
    pub fn reserve(&mut self, columns: usize) {
        self.ends.reserve(columns);
    }

    /// Adds the name made of `parts`, one after another.
    pub fn push_joined(&mut self, parts: &[&str]) {
        parts.iter().for_each(|part| self.text.push_str(part));
        self.ends.push(self.text.len());
    }

    /// Adds `name`.
    pub fn push(&mut self, name: &str) {
        self.push_joined(&[name]);
    }

    /// The number of names.
    pub fn len(&self) -> usize {
        self.ends.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.ends.is_empty()
    }

    /// Name `i`, if there are that many.
    pub fn get(&self, i: usize) -> Option<&str> {
        let end = *self.ends.get(i)?;
        let start = if i == 0 { 0 } else { self.ends[i - 1] };
        Some(&self.text[start..end])
    }

    /// The position of the first column called `name`.
    pub fn position(&self, name: &str) -> Option<usize> {
        self.iter().position(|n| n == name)
    }

    /// The names, in order.
    pub fn iter(&self) -> Iter<'_> {
        Iter { names: self, next: 0 }
    }

    /// The names one after another, and where each ends in that text.
    pub fn as_parts(&self) -> (&str, &[usize]) {
        (&self.text, &self.ends)
    }

    /// The names of [`ColumnNames::as_parts`]; `None` unless `ends` never fall, each lies at
    /// the start of a character and the last is `text`'s length.
    pub fn from_parts(text: String, ends: Vec<usize>) -> Option<ColumnNames> {
        let rising = ends.windows(2).all(|pair| pair[0] <= pair[1]);
        let whole = ends.last().map_or(text.is_empty(), |&end| end == text.len());
        let on_characters = ends.iter().all(|&end| text.is_char_boundary(end));
        (rising && whole && on_characters).then_some(ColumnNames { text, ends })
    }

    /// The names as strings of their own.
    pub fn to_vec(&self) -> Vec<String> {
        self.iter().map(str::to_string).collect()
    }
}

impl<S: AsRef<str>> FromIterator<S> for ColumnNames {
    fn from_iter<I: IntoIterator<Item = S>>(names: I) -> ColumnNames {
        let mut columns = ColumnNames::new();
        names.into_iter().for_each(|name| columns.push(name.as_ref()));
        columns
    }
}

/// The names of a [`ColumnNames`], in order.
#[derive(Debug, Clone)]
pub struct Iter<'a> {
    names: &'a ColumnNames,
    next: usize,
}

impl<'a> Iterator for Iter<'a> {
    type Item = &'a str;

    fn next(&mut self) -> Option<&'a str> {
        let name = self.names.get(self.next)?;
        self.next += 1;
        Some(name)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.names.len() - self.next;
        (left, Some(left))
    }
}

impl ExactSizeIterator for Iter<'_> {}

impl<'a> IntoIterator for &'a ColumnNames {
    type Item = &'a str;
    type IntoIter = Iter<'a>;

    fn into_iter(self) -> Iter<'a> {
        self.iter()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_read_back_in_order_and_by_position() {
        let mut columns = ColumnNames::new();
        assert!(columns.is_empty());
        columns.push_joined(&["a", ".", "x[1]"]);
        columns.push("");
        columns.push("b.é");
        assert_eq!(columns.len(), 3);
        assert_eq!(columns.iter().collect::<Vec<_>>(), ["a.x[1]", "", "b.é"]);
        assert_eq!(
            (columns.get(0), columns.get(1), columns.get(2), columns.get(3)),
            (Some("a.x[1]"), Some(""), Some("b.é"), None)
        );
        assert_eq!((columns.position("b.é"), columns.position("c")), (Some(2), None));
        assert_eq!(columns, ["a.x[1]", "", "b.é"].into_iter().collect::<ColumnNames>());
        assert_eq!(columns.to_vec(), ["a.x[1]", "", "b.é"]);
    }

    #[test]
    fn parts_make_the_same_names_only_when_they_fit() {
        let columns: ColumnNames = ["a.x", "", "b.é"].into_iter().collect();
        let (text, ends) = columns.as_parts();
        assert_eq!((text, ends), ("a.xb.é", &[3, 3, 7][..]));
        assert_eq!(ColumnNames::from_parts(text.to_string(), ends.to_vec()), Some(columns));
        assert_eq!(ColumnNames::from_parts(String::new(), vec![]), Some(ColumnNames::new()));
        let refused = |text: &str, ends: &[usize]| ColumnNames::from_parts(text.to_string(), ends.to_vec()).is_none();
        assert!(refused("ab", &[2, 1, 2]), "falling");
        assert!(refused("ab", &[1]), "text left over");
        assert!(refused("ab", &[3]), "past the end");
        assert!(refused("ab", &[]), "text without names");
        assert!(refused("é", &[1, 2]), "inside a character");
    }
}
