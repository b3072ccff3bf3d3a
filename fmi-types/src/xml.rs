//! The XML files of the standards (modelDescription.xml on the export side; SSD and SSV on
//! the system side), written through one element tree with deterministic output: attributes
//! in insertion order, two-space indentation, every attribute value escaped.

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

/// One element with attributes and children.
#[derive(Clone, Debug)]
pub struct Element {
    name: &'static str,
    attrs: Vec<(&'static str, String)>,
    children: Vec<Element>,
}

impl Element {
    /// An element without attributes or children.
    pub fn new(name: &'static str) -> Self {
        Element { name, attrs: Vec::new(), children: Vec::new() }
    }

    /// Adds an attribute.
    pub fn attr(mut self, key: &'static str, value: impl std::fmt::Display) -> Self {
        self.attrs.push((key, value.to_string()));
        self
    }

    /// Adds an attribute if there is a value.
    pub fn opt_attr<T: std::fmt::Display>(self, key: &'static str, value: Option<T>) -> Self {
        match value {
            Some(value) => self.attr(key, value),
            None => self,
        }
    }

    /// Adds a child.
    pub fn child(mut self, child: Element) -> Self {
        self.children.push(child);
        self
    }

    /// Adds a child in place.
    pub fn push(&mut self, child: Element) {
        self.children.push(child);
    }

    fn write(&self, out: &mut String, depth: usize) {
        let indent = "  ".repeat(depth);
        out.push_str(&indent);
        out.push('<');
        out.push_str(self.name);
        for (key, value) in &self.attrs {
            out.push(' ');
            out.push_str(key);
            out.push_str("=\"");
            out.push_str(&escape(value));
            out.push('"');
        }
        if self.children.is_empty() {
            out.push_str("/>\n");
            return;
        }
        out.push_str(">\n");
        for child in &self.children {
            child.write(out, depth + 1);
        }
        out.push_str(&indent);
        out.push_str("</");
        out.push_str(self.name);
        out.push_str(">\n");
    }
}

/// A complete document with the XML declaration.
pub fn document(root: &Element) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    root.write(&mut out, 0);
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

    #[test]
    fn writes_nested_elements() {
        let root = Element::new("a").attr("k", 1).child(Element::new("b").opt_attr("v", Some("x")));
        assert_eq!(document(&root), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a k=\"1\">\n  <b v=\"x\"/>\n</a>\n");
    }
}
