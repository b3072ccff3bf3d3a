//! The attributes of one element as the reader takes them: borrowed from the document,
//! unescaped only when needed, looked up by a scan.

use std::borrow::Cow;

use quick_xml::events::attributes::{AttrError, Attribute};
use quick_xml::events::BytesStart;
use quick_xml::XmlVersion;

use super::super::md_error;
use super::plain_attributes;
use crate::error::Result;

/// How many attributes an element keeps without allocating: more than a variable has.
pub(super) const INLINE_ATTRIBUTES: usize = 8;

/// The attributes of one element, in document order (a handful: a scan beats hashing),
/// borrowed from the document unless a value needs unescaping (saves two allocations per
/// attribute). When none does, the first few are kept in place (saves an allocation per
/// element) as plain slices (a smaller value to move, with nothing to drop).
#[derive(Debug, Default)]
pub(super) struct Attributes<'a> {
    pub(super) inline: [(&'a str, &'a str); INLINE_ATTRIBUTES],
    pub(super) len: usize,
    // Those past the first few, or all of them when one needed unescaping.
    pub(super) more: Vec<(&'a str, Cow<'a, str>)>,
}

impl<'a> Attributes<'a> {
    /// Adds a plain attribute.
    pub(super) fn push(&mut self, (key, value): (&'a str, &'a str)) {
        match self.inline.get_mut(self.len).filter(|_| self.more.is_empty()) {
            Some(slot) => {
                *slot = (key, value);
                self.len += 1;
            }
            None => self.more.push((key, Cow::Borrowed(value))),
        }
    }

    /// Reads the attributes of `text`, an element's name of `name_len` bytes and its
    /// attributes, in place of those held (returned by value, these 288 bytes would be copied
    /// several times per element, 6% of parsing 10^6 variables).
    pub(super) fn read(&mut self, text: &'a str, name_len: usize) -> Result<()> {
        self.len = 0;
        self.more.clear();
        if plain_attributes::read(text, name_len, self) {
            return Ok(());
        }
        self.len = 0;
        self.more.clear();
        for a in quick_xml::events::attributes::Attributes::new(text, name_len).with_checks(false) {
            self.more.push(attribute(a)?);
        }
        Ok(())
    }

    /// The value of attribute `key` (the last one, if it is given twice).
    pub(super) fn get(&self, key: &str) -> Option<&str> {
        let more = self.more.iter().rev().find(|(k, _)| *k == key).map(|(_, v)| v.as_ref());
        more.or_else(|| self.inline[..self.len].iter().rev().find(|(k, _)| *k == key).map(|&(_, v)| v))
    }
}

/// The attributes of a variable that the parser reads, found in one pass over an element's
/// attributes: looked up one by one, every key would be compared again for each (5% of
/// parsing).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct VariableKeys<'a> {
    // Of the variable element.
    pub(super) name: Option<&'a str>,
    pub(super) value_reference: Option<&'a str>,
    pub(super) causality: Option<&'a str>,
    pub(super) variability: Option<&'a str>,
    pub(super) initial: Option<&'a str>,
    pub(super) description: Option<&'a str>,
    // Of the type element (FMI 2.0) or the variable element (FMI 3.0).
    pub(super) declared_type: Option<&'a str>,
    pub(super) unit: Option<&'a str>,
    pub(super) display_unit: Option<&'a str>,
    pub(super) start: Option<&'a str>,
}

impl<'a> VariableKeys<'a> {
    /// Those of `a`, each the last one given, as [`Attributes::get`] has it.
    pub(super) fn of(a: &'a Attributes<'a>) -> VariableKeys<'a> {
        let mut keys = VariableKeys::default();
        for (key, value) in a.inline[..a.len].iter().copied().chain(a.more.iter().map(|(k, v)| (*k, v.as_ref()))) {
            let slot = match key {
                "name" => &mut keys.name,
                "valueReference" => &mut keys.value_reference,
                "causality" => &mut keys.causality,
                "variability" => &mut keys.variability,
                "initial" => &mut keys.initial,
                "description" => &mut keys.description,
                "declaredType" => &mut keys.declared_type,
                "unit" => &mut keys.unit,
                "displayUnit" => &mut keys.display_unit,
                "start" => &mut keys.start,
                _ => continue,
            };
            *slot = Some(value);
        }
        keys
    }
}

/// The attributes of `e`, for an element met once or a few times.
pub(super) fn attributes<'a>(e: &'a BytesStart<'_>) -> Result<Attributes<'a>> {
    let mut attributes = Attributes::default();
    attributes.read(e, e.name().as_ref().len())?;
    Ok(attributes)
}

/// The attributes of elements met once per variable or output, each read in place of the
/// last one's.
#[derive(Default)]
pub(super) struct Scratch<'x> {
    /// Those of the FMI 2.0 ScalarVariable being read (its type comes from a child element).
    pub(super) variable: Attributes<'x>,
    /// Those of the element being read.
    pub(super) element: Attributes<'x>,
}

/// Reads the attributes of `e`, an element of the document `xml`, into `into`.
pub(super) fn read_attributes<'x>(into: &mut Attributes<'x>, xml: &'x str, e: &BytesStart<'_>) -> Result<()> {
    into.read(in_document(xml, e)?, e.name().as_ref().len())
}

/// The text of `e` (its name and attributes) as the slice of the document `xml` it was read
/// from: a reader of a `&str` hands out events borrowed from it, and attributes borrowed from
/// the document outlive the event.
pub(super) fn in_document<'x>(xml: &'x str, e: &BytesStart<'_>) -> Result<&'x str> {
    let text: &str = e;
    let inside = || {
        let start = (text.as_ptr() as usize).checked_sub(xml.as_ptr() as usize)?;
        xml.get(start..start.checked_add(text.len())?).filter(|s| s.as_ptr() == text.as_ptr())
    };
    inside().ok_or_else(|| md_error("internal: an element outside the document"))
}

pub(super) fn attribute(attr: std::result::Result<Attribute<'_>, AttrError>) -> Result<(&str, Cow<'_, str>)> {
    let attr = attr.map_err(|err| md_error(format!("malformed attribute: {err}")))?;
    let value = attr
        .normalized_value(XmlVersion::Implicit1_0)
        .map_err(|err| md_error(format!("malformed attribute value: {err}")))?;
    Ok((attr.key.local_name().into_inner(), value))
}

/// The name `qname` without its prefix, as quick-xml's `local_name` (after the first `:`) by
/// a byte loop: a `str` search costs its set-up on every element.
pub(super) fn local_name(qname: &str) -> &str {
    qname.bytes().position(|b| b == b':').map_or(qname, |i| &qname[i + 1..])
}

pub(super) fn flag(attrs: &Attributes, key: &str) -> bool {
    matches!(attrs.get(key), Some("true") | Some("1"))
}

pub(super) fn number(attrs: &Attributes, key: &str) -> Result<Option<f64>> {
    match attrs.get(key) {
        None => Ok(None),
        Some(s) => {
            s.trim().parse::<f64>().map(Some).map_err(|_| md_error(format!("attribute {key}=\"{s}\" is not a number")))
        }
    }
}
