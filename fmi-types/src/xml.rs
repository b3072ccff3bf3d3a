//! Attribute text for the XML files of the standards (modelDescription.xml, SSD, SSV), which
//! both sides write.

/// `text` as the value of an XML 1.0 attribute: markup and quotes escaped, tab and line breaks
/// as character references (so they survive attribute normalisation), and the other control
/// characters, which XML 1.0 cannot hold at all, replaced by U+FFFD.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c if (c as u32) < 0x20 => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup_quotes_and_control_characters() {
        assert_eq!(escape(r#"a<b & "c" 'd'>"#), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
        assert_eq!(escape("x\ny\tz\r\u{1}é"), "x&#10;y&#9;z&#13;\u{FFFD}é");
    }
}
