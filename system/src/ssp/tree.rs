//! An SSP file as a tree of elements, for a reader that walks the structure SSP defines.
//!
//! Elements are named by their local names: namespace prefixes are not resolved, so that a
//! file using a prefix it does not declare (as OSP files do with `osp:`) stays readable. The
//! content of an `Annotation` whose `type` is not one the reader asks for is skipped unread:
//! whatever a vendor puts there (components, connections, units, elements nested a million
//! deep) never becomes part of the tree. Nodes live in one arena, so that neither building nor
//! dropping a deep tree recurses.

use std::borrow::Cow;
use std::path::Path;

use quadfmi_fmi_import::error::{Error, Result};
use quick_xml::events::{BytesStart, Event};
use quick_xml::XmlVersion;

/// Elements nested deeper than this are refused (the SSP schema nests about ten deep).
pub const MAX_DEPTH: usize = 256;

/// One element: its local name, attributes (by local name) and byte offset in the text.
#[derive(Debug)]
pub struct Element {
    /// The local name (`Component` for `<ssd:Component>`).
    pub name: String,
    attrs: Vec<(String, String)>,
    /// The byte offset of its start tag.
    pub at: usize,
    children: Vec<usize>,
}

impl Element {
    /// The value of attribute `key`, if it is there.
    pub fn get(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }
}

/// The elements of one file.
#[derive(Debug)]
pub struct Tree {
    nodes: Vec<Element>,
}

/// A node of a [`Tree`].
#[derive(Debug, Clone, Copy)]
pub struct Node<'t> {
    tree: &'t Tree,
    index: usize,
}

impl<'t> Node<'t> {
    /// The element.
    pub fn element(self) -> &'t Element {
        &self.tree.nodes[self.index]
    }

    /// The child elements, in document order.
    pub fn children(self) -> impl Iterator<Item = Node<'t>> + 't {
        let tree = self.tree;
        tree.nodes[self.index].children.iter().map(move |&index| Node { tree, index })
    }

    /// The child elements called `name`.
    pub fn children_named(self, name: &'t str) -> impl Iterator<Item = Node<'t>> + 't {
        self.children().filter(move |c| c.element().name == name)
    }

    /// The children of the child elements called `name` (`Elements` → every `Component`, ...).
    pub fn grandchildren(self, name: &'t str, inner: &'t str) -> impl Iterator<Item = Node<'t>> + 't {
        self.children_named(name).flat_map(move |c| c.children_named(inner))
    }
}

impl Tree {
    /// Reads `text`, keeping the content of an `Annotation` only if `keep` takes its `type`;
    /// errors name `file` and the line.
    pub fn parse(file: &Path, text: &str, keep: impl Fn(&str) -> bool) -> Result<Tree> {
        let mut reader = quick_xml::Reader::from_str(text);
        let mut nodes: Vec<Element> = Vec::new();
        let mut open: Vec<usize> = Vec::new();
        let malformed = |at: u64, e: &dyn std::fmt::Display| {
            Error::config(file, Some(line_of(text, at as usize)), format!("malformed XML: {e}"))
        };
        loop {
            let at = reader.buffer_position() as usize;
            let event = reader.read_event().map_err(|e| malformed(reader.error_position(), &e))?;
            let (start, is_open) = match &event {
                Event::Start(e) => (e, true),
                Event::Empty(e) => (e, false),
                Event::End(_) => {
                    open.pop();
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let element = element(file, text, start, at)?;
            let index = nodes.len();
            match open.last() {
                Some(&parent) => nodes[parent].children.push(index),
                None if index > 0 => {
                    return Err(Error::config(
                        file,
                        Some(line_of(text, at)),
                        format!("<{}>: a second root element", element.name),
                    ))
                }
                None => {}
            }
            let skip = element.name == "Annotation" && !element.get("type").is_some_and(&keep);
            nodes.push(element);
            if is_open && skip {
                // A vendor's annotation: its content is not ours to read.
                reader.read_to_end(start.name()).map_err(|e| malformed(reader.error_position(), &e))?;
            } else if is_open {
                if open.len() == MAX_DEPTH {
                    return Err(Error::config(
                        file,
                        Some(line_of(text, at)),
                        format!("<{}>: elements nested more than {MAX_DEPTH} deep", nodes[index].name),
                    ));
                }
                open.push(index);
            }
        }
        if nodes.is_empty() {
            return Err(Error::config(file, None, "no XML element in the file"));
        }
        Ok(Tree { nodes })
    }

    /// The root element.
    pub fn root(&self) -> Node<'_> {
        Node { tree: self, index: 0 }
    }
}

fn element(file: &Path, text: &str, e: &BytesStart<'_>, at: usize) -> Result<Element> {
    let name = e.local_name().into_inner().to_string();
    let mut attrs = Vec::new();
    for a in e.attributes().with_checks(false) {
        let bad =
            |m: String| Error::config(file, Some(line_of(text, at)), format!("<{name}>: malformed attribute: {m}"));
        let a = a.map_err(|err| bad(err.to_string()))?;
        let value: Cow<'_, str> = a.normalized_value(XmlVersion::Implicit1_0).map_err(|err| bad(err.to_string()))?;
        attrs.push((a.key.local_name().into_inner().to_string(), value.into_owned()));
    }
    Ok(Element { name, attrs, at, children: Vec::new() })
}

/// The 1-based line of byte `offset` in `text`.
pub fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())].iter().filter(|&&b| b == b'\n').count() + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tree(xml: &str) -> Result<Tree> {
        Tree::parse(Path::new("t.ssd"), xml, |t| t == "ours")
    }

    fn names(n: Node<'_>) -> Vec<String> {
        n.children().map(|c| c.element().name.clone()).collect()
    }

    #[test]
    fn elements_keep_their_structure_and_local_names() {
        let t = tree(r#"<a:R x="1"><a:B/><C y="2"><D/></C></a:R>"#).expect("tree");
        let root = t.root();
        assert_eq!(root.element().name, "R");
        assert_eq!(root.element().get("x"), Some("1"));
        assert_eq!(names(root), ["B", "C"]);
        let c = root.children_named("C").next().expect("C");
        assert_eq!(c.element().get("y"), Some("2"));
        assert_eq!(names(c), ["D"]);
    }

    #[test]
    fn a_foreign_annotation_has_no_children_and_ours_keeps_them() {
        let xml = r#"<R><Annotation type="vendor"><Component name="ghost"/><Annotation type="ours"><X/></Annotation></Annotation><Annotation type="ours"><Y/></Annotation></R>"#;
        let t = tree(xml).expect("tree");
        let annotations: Vec<_> = t.root().children_named("Annotation").collect();
        assert_eq!(annotations.len(), 2);
        assert!(names(annotations[0]).is_empty(), "a vendor's content is skipped, ours inside it too");
        assert_eq!(names(annotations[1]), ["Y"]);
        assert_eq!(t.nodes.len(), 4);
    }

    #[test]
    fn deep_nesting_in_a_foreign_annotation_is_skipped_and_elsewhere_refused() {
        let deep = |n: usize| format!("{}{}", "<E>".repeat(n), "</E>".repeat(n));
        let xml = format!(r#"<R><Annotation type="vendor">{}</Annotation></R>"#, deep(160_000));
        assert_eq!(tree(&xml).expect("tree").nodes.len(), 2);
        let e = tree(&format!("<R>{}</R>", deep(MAX_DEPTH + 1))).expect_err("too deep");
        assert!(e.to_string().contains("nested more than 256 deep"), "{e}");
        assert!(tree(&format!("<R>{}</R>", deep(MAX_DEPTH - 1))).is_ok());
    }

    #[test]
    fn malformed_files_are_refused_with_their_line() {
        let e = tree("<R>\n<A></B></R>").expect_err("mismatched");
        assert!(e.to_string().contains("t.ssd") && e.to_string().contains("malformed XML"), "{e}");
        assert!(tree("").expect_err("empty").to_string().contains("no XML element"));
        assert!(tree("<R/><S/>").expect_err("two roots").to_string().contains("a second root element"));
        let e = tree("<R>\n<Annotation type=\"vendor\"><A></R>").expect_err("unclosed annotation");
        assert!(e.to_string().contains("malformed XML"), "{e}");
    }
}
