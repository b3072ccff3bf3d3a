//! A minimal XML element tree with deterministic output: attributes in insertion order,
//! two-space indentation, every attribute value escaped.

use quadfmi_fmi_types::xml::escape;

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
    fn writes_nested_elements() {
        let root = Element::new("a").attr("k", 1).child(Element::new("b").opt_attr("v", Some("x")));
        assert_eq!(document(&root), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a k=\"1\">\n  <b v=\"x\"/>\n</a>\n");
    }
}
