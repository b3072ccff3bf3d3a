//! The attributes of an element when all are written plainly, `key="value"` with no value
//! needing normalization (no `&`, tab or line break), read in one scan: quick-xml's iterator
//! and its normalization of each value took a fifth of parsing 10^6 variables. Anything else
//! goes to quick-xml, so that both read alike and quick-xml alone reports malformed attributes.

use super::Attributes;

/// XML white space, as quick-xml has it.
fn is_whitespace(b: u8) -> bool {
    matches!(b, b' ' | b'\r' | b'\n' | b'\t')
}

/// Reads into `attributes` (empty) those of `text` (an element's name of `name_len` bytes and
/// its attributes, as the reader hands them out), keyed by local name; false, with some read,
/// unless every one is written plainly.
pub(super) fn read<'a>(text: &'a str, name_len: usize, attributes: &mut Attributes<'a>) -> bool {
    let bytes = text.as_bytes();
    let mut at = name_len;
    loop {
        while bytes.get(at).copied().is_some_and(is_whitespace) {
            at += 1;
        }
        if at == bytes.len() {
            return true;
        }
        let key_start = at;
        while bytes.get(at).is_some_and(|&b| b != b'=' && !is_whitespace(b)) {
            at += 1;
        }
        // No key, a key without `=`, or white space around it: quick-xml.
        if at == key_start || bytes.get(at) != Some(&b'=') {
            return false;
        }
        let key = &text[key_start..at];
        let Some(&quote) = bytes.get(at + 1).filter(|&&q| q == b'"' || q == b'\'') else { return false };
        let value_start = at + 2;
        let Some(value_len) = memchr::memchr(quote, &bytes[value_start..]) else { return false };
        let value = &text[value_start..value_start + value_len];
        // A byte loop: values are short, and a search costs its set-up.
        if value.bytes().any(|b| matches!(b, b'&' | b'\t' | b'\n' | b'\r')) {
            return false;
        }
        attributes.push((super::local_name(key), value));
        at = value_start + value_len + 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The attributes quick-xml reads from `text` (an element `e` and its attributes).
    fn general(text: &str) -> Vec<(String, String)> {
        quick_xml::events::attributes::Attributes::new(text, 1)
            .with_checks(false)
            .map(|a| {
                let a = a.expect("attribute");
                let value = a.normalized_value(quick_xml::XmlVersion::Implicit1_0).expect("value").into_owned();
                (a.key.local_name().into_inner().to_string(), value)
            })
            .collect()
    }

    fn plain(text: &str) -> Option<Vec<(String, String)>> {
        let mut a = Attributes::default();
        if !read(text, 1, &mut a) {
            return None;
        }
        let inline = a.inline.iter().take(a.len).map(|&(k, v)| (k.to_string(), v.to_string()));
        Some(inline.chain(a.more.iter().map(|(k, v)| (k.to_string(), v.to_string()))).collect())
    }

    #[test]
    fn plain_attributes_read_as_quick_xml_reads_them() {
        for text in [
            "e",
            "e ",
            "e a=\"1\"",
            "e a=\"1\" b='x y' c=\"\"",
            "e\n\ta=\"1\"\r\n  b=\"2\"  ",
            "e a=\"1\"b=\"2\"",
            "e xsi:a=\"1\" b:c:d='2'",
            "e name=\"y[1]\" valueReference=\"1\" causality=\"output\" description=\"an 'x'\"",
            "e a=\"1\" b=\"2\" c=\"3\" d=\"4\" e=\"5\" f=\"6\" g=\"7\" h=\"8\" i=\"9\" j=\"10\"",
            "e é=\"ü\"",
        ] {
            assert_eq!(plain(text).as_ref(), Some(&general(text)), "{text:?}");
        }
    }

    #[test]
    fn anything_else_is_left_to_quick_xml() {
        for text in [
            "e a",
            "e a =\"1\"",
            "e a= \"1\"",
            "e a=1",
            "e a=\"1",
            "e a=\"&lt;\"",
            "e a=\"1\tb\"",
            "e a=\"1\nb\"",
            "e a=\"1\rb\"",
            "e =\"1\"",
        ] {
            assert!(plain(text).is_none(), "{text:?}");
        }
    }
}
