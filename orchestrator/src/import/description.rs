//! A lenient reader of `modelDescription.xml` for FMI 2.0 and 3.0, producing one version-neutral
//! description. Unknown elements and attributes are ignored; only what the master needs is kept.

mod ahead;
mod name;
mod plain_attributes;

use std::borrow::Cow;
use std::collections::HashMap;
use std::sync::atomic::AtomicUsize;
use std::sync::OnceLock;

use quick_xml::events::attributes::{AttrError, Attribute};
use quick_xml::events::{BytesStart, Event};
use quick_xml::XmlVersion;

use super::name_index::NameIndex;
use crate::error::{Error, ErrorKind, Result};
use crate::hash::{fast_map, FastMap};

use ahead::{ReadAhead, Split};
pub use name::Name;
pub use quadfmi_fmi_types::{Causality, FmiVersion, Variability};

/// The data type of a variable, named as in FMI 3.0 (FMI 2.0 `Real` is `Float64`, `Integer` is
/// `Int32`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    /// 64-bit float.
    Float64,
    /// 32-bit signed integer.
    Int32,
    /// Boolean.
    Boolean,
    /// String.
    String,
    /// Any other FMI 3.0 type (Float32, Int8, UInt64, Binary, Clock, Enumeration, ...), which the
    /// master lists but does not exchange.
    Unsupported(OtherType),
}

impl std::fmt::Display for VarType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            VarType::Float64 => "Float64",
            VarType::Int32 => "Int32",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Unsupported(other) => other.name(),
        })
    }
}

/// A type the master lists but does not exchange: an enum of one byte rather than its name
/// (a `&'static str` would make every variable 16 bytes larger).
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub enum OtherType {
    /// FMI 3.0 `Float32`.
    Float32,
    /// FMI 3.0 `Int8`.
    Int8,
    /// FMI 3.0 `UInt8`.
    UInt8,
    /// FMI 3.0 `Int16`.
    Int16,
    /// FMI 3.0 `UInt16`.
    UInt16,
    /// FMI 3.0 `UInt32`.
    UInt32,
    /// FMI 3.0 `Int64`.
    Int64,
    /// FMI 3.0 `UInt64`.
    UInt64,
    /// FMI 3.0 `Binary`.
    Binary,
    /// FMI 3.0 `Clock`.
    Clock,
    /// `Enumeration` (FMI 2.0 and 3.0).
    Enumeration,
}

impl OtherType {
    /// The element name of the type, as the standard spells it.
    pub fn name(self) -> &'static str {
        match self {
            OtherType::Float32 => "Float32",
            OtherType::Int8 => "Int8",
            OtherType::UInt8 => "UInt8",
            OtherType::Int16 => "Int16",
            OtherType::UInt16 => "UInt16",
            OtherType::UInt32 => "UInt32",
            OtherType::Int64 => "Int64",
            OtherType::UInt64 => "UInt64",
            OtherType::Binary => "Binary",
            OtherType::Clock => "Clock",
            OtherType::Enumeration => "Enumeration",
        }
    }
}

impl std::fmt::Display for OtherType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

// As its quoted name: `Unsupported("Float32")`.
impl std::fmt::Debug for OtherType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Debug::fmt(self.name(), f)
    }
}

/// One `ScalarVariable` (FMI 2.0) or typed variable (FMI 3.0).
///
/// Kept to 56 bytes with nothing on the heap for a variable with a short name and no start
/// value, unit or description (nearly every variable of a large generated model): a
/// description of 10^6 variables is mostly its variables, and on first touch fresh memory
/// costs more than parsing what goes into it.
#[derive(Debug, Clone)]
pub struct Variable {
    /// Full name, for FMI 2.0 possibly structured (`x[1]`, `R[1,2]`).
    pub name: Name,
    /// Value reference (unique per type in FMI 2.0, unique in FMI 3.0).
    pub vr: u32,
    /// Data type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Start value(s) as written (an FMI 3.0 array lists several): a boxed slice, as it does
    /// not grow once read and takes no allocation when empty.
    pub start: Box<[String]>,
    /// What few variables have, on the heap only when there is any.
    details: Option<Box<Details>>,
}

/// The attributes of a variable that are rarely given.
#[derive(Debug, Clone, Default)]
struct Details {
    initial: Option<String>,
    unit: Option<String>,
    display_unit: Option<String>,
    description: Option<String>,
    dimensions: Vec<Dimension>,
}

impl Variable {
    /// A scalar variable with no start value, unit or description.
    pub fn new(
        name: impl Into<Name>,
        vr: u32,
        ty: VarType,
        causality: Causality,
        variability: Variability,
    ) -> Variable {
        Variable { name: name.into(), vr, ty, causality, variability, start: Box::default(), details: None }
    }

    /// With start value(s) `start`.
    pub fn with_start(mut self, start: impl Into<Box<[String]>>) -> Variable {
        self.start = start.into();
        self
    }

    /// With unit `unit`.
    pub fn with_unit(mut self, unit: impl Into<String>) -> Variable {
        self.details_mut().unit = Some(unit.into());
        self
    }

    /// With description `description`.
    pub fn with_description(mut self, description: impl Into<String>) -> Variable {
        self.details_mut().description = Some(description.into());
        self
    }

    /// With array dimensions `dimensions` (none: a scalar).
    pub fn with_dimensions(mut self, dimensions: Vec<Dimension>) -> Variable {
        if !dimensions.is_empty() {
            self.details_mut().dimensions = dimensions;
        }
        self
    }

    /// The `initial` attribute, if given.
    pub fn initial(&self) -> Option<&str> {
        self.details.as_ref()?.initial.as_deref()
    }

    /// Unit, from the variable or its declared type.
    pub fn unit(&self) -> Option<&str> {
        self.details.as_ref()?.unit.as_deref()
    }

    /// Display unit, from the variable or its declared type.
    pub fn display_unit(&self) -> Option<&str> {
        self.details.as_ref()?.display_unit.as_deref()
    }

    /// Description.
    pub fn description(&self) -> Option<&str> {
        self.details.as_ref()?.description.as_deref()
    }

    /// Array dimensions (FMI 3.0); empty for a scalar. Each is a fixed size, or the value
    /// reference of the structural parameter that holds it.
    pub fn dimensions(&self) -> &[Dimension] {
        self.details.as_ref().map_or(&[], |d| d.dimensions.as_slice())
    }

    fn details_mut(&mut self) -> &mut Details {
        self.details.get_or_insert_with(Box::default)
    }
}

/// The size of one array dimension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// A fixed size.
    Fixed(usize),
    /// Given by a structural parameter.
    Parameter(u32),
}

/// Most elements one array variable may have (2^24, 128 MiB of Float64): far above any model
/// a master exchanges values with, far below what exhausts memory.
pub const MAX_ELEMENTS_PER_VARIABLE: usize = 1 << 24;

/// Most elements the arrays of one FMU may have together, those sized by structural
/// parameters at their start values (2^26, 512 MiB of Float64).
pub const MAX_ELEMENTS_PER_FMU: usize = 1 << 26;

/// The co-simulation capabilities.
#[derive(Debug, Clone, Default)]
pub struct CoSimulation {
    /// Base name of the shared library.
    pub model_identifier: String,
    /// The FMU accepts communication steps of different sizes.
    pub can_handle_variable_step_size: bool,
    /// The FMU integrates with this fixed internal step (FMI 3.0).
    pub fixed_internal_step_size: Option<f64>,
    /// `fmiGetFMUstate` / `fmiSetFMUstate` are supported.
    pub can_get_and_set_state: bool,
    /// The FMU might return early from doStep (FMI 3.0).
    pub might_return_early: bool,
    /// Only one instance per process (FMI 2.0).
    pub only_one_instance_per_process: bool,
    /// FMI 3.0 event mode is supported.
    pub has_event_mode: bool,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Default)]
pub struct DefaultExperiment {
    /// Start time.
    pub start_time: Option<f64>,
    /// Stop time.
    pub stop_time: Option<f64>,
    /// Tolerance.
    pub tolerance: Option<f64>,
    /// Step size.
    pub step_size: Option<f64>,
}

/// A parsed modelDescription.xml.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    /// FMI version.
    pub fmi_version: FmiVersion,
    /// Model name.
    pub model_name: String,
    /// FMI 2.0 `guid` or FMI 3.0 `instantiationToken`.
    pub token: String,
    /// Description.
    pub description: Option<String>,
    /// The tool that generated the FMU.
    pub generation_tool: Option<String>,
    /// Co-simulation interface, if the FMU has one.
    pub co_simulation: Option<CoSimulation>,
    /// Default experiment.
    pub default_experiment: DefaultExperiment,
    /// Log categories declared by the FMU.
    pub log_categories: Vec<String>,
    /// All variables, in document order.
    pub variables: Vec<Variable>,
    /// Outputs with their direct dependencies (indices into `variables`); `None` means the FMU
    /// did not say, which the standard defines as "depends on all inputs".
    pub outputs: Vec<(usize, Option<Vec<usize>>)>,
    /// The lookups by name, value reference and output, built from `variables` and `outputs`
    /// on first use (`Default::default()` when constructing a description by hand).
    pub index: Index,
}

/// Lookups into a [`ModelDescription`], each built once so that resolving every variable of a
/// large model is linear in its size.
#[derive(Debug, Clone, Default)]
pub struct Index {
    /// Variable index by name: handed over by the parser, which builds it anyway to refuse
    /// duplicate names (saves hashing every name a second time).
    names: OnceLock<NameIndex>,
    maps: OnceLock<Maps>,
    /// Whether any variable is an input: asked of every recorded output, and without inputs
    /// no output depends on one, so the maps need not be built (100 MB for 10^6 outputs).
    has_inputs: OnceLock<bool>,
}

#[derive(Debug, Clone, Default)]
struct Maps {
    /// FMI 2.0 structured names: for each prefix `x` of a name `x[...]`, the variables so named,
    /// in document order.
    structured: FastMap<String, Vec<usize>>,
    /// The first variable with each value reference.
    vrs: FastMap<u32, usize>,
    /// Position in `outputs` of each output variable.
    outputs: FastMap<usize, usize>,
    /// Sorted dependencies of each output that lists them.
    dependencies: FastMap<usize, Vec<usize>>,
    /// Whether any variable is an input.
    has_inputs: bool,
}

impl Maps {
    fn of(variables: &[Variable], outputs: &[(usize, Option<Vec<usize>>)]) -> Maps {
        let mut maps = Maps { vrs: fast_map(variables.len()), outputs: fast_map(outputs.len()), ..Maps::default() };
        for (i, v) in variables.iter().enumerate() {
            maps.vrs.entry(v.vr).or_insert(i);
            maps.has_inputs |= v.causality == Causality::Input;
            if v.name.ends_with(']') {
                for (open, _) in v.name.match_indices('[') {
                    if !v.name[open + 1..].contains('.') {
                        maps.structured.entry(v.name[..open].to_string()).or_default().push(i);
                    }
                }
            }
        }
        for (k, (i, _)) in outputs.iter().enumerate() {
            maps.outputs.entry(*i).or_insert(k);
        }
        for (&i, &k) in &maps.outputs {
            if let Some(deps) = &outputs[k].1 {
                let mut sorted = deps.clone();
                sorted.sort_unstable();
                maps.dependencies.insert(i, sorted);
            }
        }
        maps
    }
}

impl ModelDescription {
    fn maps(&self) -> &Maps {
        self.index.maps.get_or_init(|| Maps::of(&self.variables, &self.outputs))
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<(usize, &Variable)> {
        let names = self.index.names.get_or_init(|| NameIndex::of(&self.variables));
        names.get(&self.variables, name).map(|i| (i, &self.variables[i]))
    }

    /// The FMI 2.0 structured variables `name[...]` (as `x[1]`, `x[2]` for `x`), in document order.
    pub fn structured(&self, name: &str) -> &[usize] {
        self.maps().structured.get(name).map_or(&[], Vec::as_slice)
    }

    /// The first variable with value reference `vr`.
    pub fn by_value_reference(&self, vr: u32) -> Option<(usize, &Variable)> {
        self.maps().vrs.get(&vr).map(|&i| (i, &self.variables[i]))
    }

    /// The direct dependencies of output variable `index`: `None` if it is not an output listed in
    /// ModelStructure (then the standard says it depends on all inputs), else the listed indices.
    pub fn output_dependencies(&self, index: usize) -> Option<&[usize]> {
        let &k = self.maps().outputs.get(&index)?;
        self.outputs[k].1.as_deref()
    }

    /// Whether output `index` depends directly on any input.
    pub fn output_depends_on_an_input(&self, index: usize) -> bool {
        let has_inputs =
            *self.index.has_inputs.get_or_init(|| self.variables.iter().any(|v| v.causality == Causality::Input));
        if !has_inputs {
            return false;
        }
        match self.maps().dependencies.get(&index) {
            Some(deps) => deps.iter().any(|&d| self.variables[d].causality == Causality::Input),
            None => self.maps().has_inputs,
        }
    }

    /// Whether output `index` depends directly on input `input`.
    pub fn output_depends_on(&self, index: usize, input: usize) -> bool {
        match self.maps().dependencies.get(&index) {
            Some(deps) => deps.binary_search(&input).is_ok(),
            None => true,
        }
    }

    /// Number of elements of variable `index` (product of its dimensions; 1 for a scalar),
    /// refused above [`MAX_ELEMENTS_PER_VARIABLE`].
    pub fn element_count(&self, index: usize) -> Result<usize> {
        let var = &self.variables[index];
        let mut n = 1usize;
        for d in var.dimensions() {
            let size = match *d {
                Dimension::Fixed(s) => s,
                Dimension::Parameter(vr) => {
                    let (_, p) = self.by_value_reference(vr).ok_or_else(|| {
                        md_error(format!("dimension of '{}' refers to unknown value reference {vr}", var.name))
                    })?;
                    let size = p.start.first().and_then(|s| s.parse::<u64>().ok()).ok_or_else(|| {
                        md_error(format!("structural parameter '{}' has no usable start value", p.name))
                    })?;
                    if size > MAX_ELEMENTS_PER_VARIABLE as u64 {
                        return Err(too_many_elements(&var.name, &format!("its dimension '{}' is {size}", p.name)));
                    }
                    size as usize
                }
            };
            n = n.saturating_mul(size);
        }
        if n > MAX_ELEMENTS_PER_VARIABLE {
            return Err(too_many_elements(&var.name, &format!("it has {n} elements")));
        }
        Ok(n)
    }

    /// Parses the text of a modelDescription.xml.
    pub fn parse(xml: &str) -> Result<ModelDescription> {
        Parser { variables: table_for(xml), ..Parser::default() }.run(xml, Split::Auto)
    }

    /// Parses `xml` as [`ModelDescription::parse`] does, but with the variables or outputs
    /// from byte `at` on (if it begins an element of their list) read by a second thread,
    /// whatever the document's length: to check that both readings give one result.
    #[doc(hidden)]
    pub fn parse_split_at(xml: &str, at: usize) -> Result<ModelDescription> {
        Parser { variables: table_for(xml), ..Parser::default() }.run(xml, Split::At(at))
    }

    /// What a reading gave, as text: all of the description but its lookups, or the error's
    /// message. [`ModelDescription::parse`] and [`ModelDescription::parse_split_at`] of one
    /// document must give the same (the tests and the fuzz target compare them).
    #[doc(hidden)]
    pub fn reading_text(reading: &Result<ModelDescription>) -> String {
        match reading {
            Ok(md) => format!(
                "{:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?}",
                md.fmi_version,
                md.model_name,
                md.token,
                md.description,
                md.co_simulation,
                md.default_experiment,
                md.log_categories,
                md.variables,
                md.outputs
            ),
            Err(e) => format!("error: {}", e.message()),
        }
    }
}

/// An empty table of variables with room for those of `xml`, to size it once (growing it moved
/// 200 MB for 10^6 variables): a variable element with its name and value reference takes more
/// than 32 bytes, so room for one per 32 bytes, up to 2^21 (pages of the table never written
/// take no memory; counting the variables took 30 ms for 10^6).
fn table_for(xml: &str) -> Vec<Variable> {
    let table = Vec::with_capacity((xml.len() / 32).min(1 << 21));
    super::huge_pages::advise(&table);
    table
}

fn md_error(message: impl Into<String>) -> Error {
    Error::new(ErrorKind::ModelDescription, message)
}

/// FMI 3.0 requires every dimension to be positive before any configuration ("All initial
/// dimension sizes ... must be positive integers (i.e. not zero)"): an array of no elements
/// has no value to exchange.
fn empty_dimension(variable: &str, why: &str) -> Error {
    md_error(format!(
        "variable '{variable}' has no elements: {why}, but the FMI 3.0 standard requires every array dimension to be at least 1"
    ))
}

fn too_many_elements(variable: &str, why: &str) -> Error {
    md_error(format!(
        "variable '{variable}' is too large: {why}, more than the limit of {MAX_ELEMENTS_PER_VARIABLE} elements"
    ))
}

/// Whether `s` is a C identifier, as the FMI standard requires of a `modelIdentifier`: then it
/// is also a plain file name, so the library it names lies in the FMU's `binaries/` folder.
fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// How many attributes an element keeps without allocating: more than a variable has.
const INLINE_ATTRIBUTES: usize = 8;

/// The attributes of one element, in document order (a handful: a scan beats hashing),
/// borrowed from the document unless a value needs unescaping (saves two allocations per
/// attribute). When none does, the first few are kept in place (saves an allocation per
/// element) as plain slices (a smaller value to move, with nothing to drop).
#[derive(Debug, Default)]
struct Attributes<'a> {
    inline: [(&'a str, &'a str); INLINE_ATTRIBUTES],
    len: usize,
    // Those past the first few, or all of them when one needed unescaping.
    more: Vec<(&'a str, Cow<'a, str>)>,
}

impl<'a> Attributes<'a> {
    /// Adds a plain attribute.
    fn push(&mut self, (key, value): (&'a str, &'a str)) {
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
    fn read(&mut self, text: &'a str, name_len: usize) -> Result<()> {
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
    fn get(&self, key: &str) -> Option<&str> {
        let more = self.more.iter().rev().find(|(k, _)| *k == key).map(|(_, v)| v.as_ref());
        more.or_else(|| self.inline[..self.len].iter().rev().find(|(k, _)| *k == key).map(|&(_, v)| v))
    }
}

/// The attributes of a variable that the parser reads, found in one pass over an element's
/// attributes: looked up one by one, every key would be compared again for each (5% of
/// parsing).
#[derive(Debug, Clone, Copy, Default)]
struct VariableKeys<'a> {
    // Of the variable element.
    name: Option<&'a str>,
    value_reference: Option<&'a str>,
    causality: Option<&'a str>,
    variability: Option<&'a str>,
    initial: Option<&'a str>,
    description: Option<&'a str>,
    // Of the type element (FMI 2.0) or the variable element (FMI 3.0).
    declared_type: Option<&'a str>,
    unit: Option<&'a str>,
    display_unit: Option<&'a str>,
    start: Option<&'a str>,
}

impl<'a> VariableKeys<'a> {
    /// Those of `a`, each the last one given, as [`Attributes::get`] has it.
    fn of(a: &'a Attributes<'a>) -> VariableKeys<'a> {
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
fn attributes<'a>(e: &'a BytesStart<'_>) -> Result<Attributes<'a>> {
    let mut attributes = Attributes::default();
    attributes.read(e, e.name().as_ref().len())?;
    Ok(attributes)
}

/// The attributes of elements met once per variable or output, each read in place of the
/// last one's.
#[derive(Default)]
struct Scratch<'x> {
    /// Those of the FMI 2.0 ScalarVariable being read (its type comes from a child element).
    variable: Attributes<'x>,
    /// Those of the element being read.
    element: Attributes<'x>,
}

/// Reads the attributes of `e`, an element of the document `xml`, into `into`.
fn read_attributes<'x>(into: &mut Attributes<'x>, xml: &'x str, e: &BytesStart<'_>) -> Result<()> {
    into.read(in_document(xml, e)?, e.name().as_ref().len())
}

/// The text of `e` (its name and attributes) as the slice of the document `xml` it was read
/// from: a reader of a `&str` hands out events borrowed from it, and attributes borrowed from
/// the document outlive the event.
fn in_document<'x>(xml: &'x str, e: &BytesStart<'_>) -> Result<&'x str> {
    let text: &str = e;
    let inside = || {
        let start = (text.as_ptr() as usize).checked_sub(xml.as_ptr() as usize)?;
        xml.get(start..start.checked_add(text.len())?).filter(|s| s.as_ptr() == text.as_ptr())
    };
    inside().ok_or_else(|| md_error("internal: an element outside the document"))
}

fn attribute(attr: std::result::Result<Attribute<'_>, AttrError>) -> Result<(&str, Cow<'_, str>)> {
    let attr = attr.map_err(|err| md_error(format!("malformed attribute: {err}")))?;
    let value = attr
        .normalized_value(XmlVersion::Implicit1_0)
        .map_err(|err| md_error(format!("malformed attribute value: {err}")))?;
    Ok((attr.key.local_name().into_inner(), value))
}

/// The name `qname` without its prefix, as quick-xml's `local_name` (after the first `:`) by
/// a byte loop: a `str` search costs its set-up on every element.
fn local_name(qname: &str) -> &str {
    qname.bytes().position(|b| b == b':').map_or(qname, |i| &qname[i + 1..])
}

fn flag(attrs: &Attributes, key: &str) -> bool {
    matches!(attrs.get(key), Some("true") | Some("1"))
}

fn number(attrs: &Attributes, key: &str) -> Result<Option<f64>> {
    match attrs.get(key) {
        None => Ok(None),
        Some(s) => {
            s.trim().parse::<f64>().map(Some).map_err(|_| md_error(format!("attribute {key}=\"{s}\" is not a number")))
        }
    }
}

fn fmi3_type(tag: &str) -> Option<VarType> {
    Some(match tag {
        "Float64" => VarType::Float64,
        "Int32" => VarType::Int32,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        "Float32" => VarType::Unsupported(OtherType::Float32),
        "Int8" => VarType::Unsupported(OtherType::Int8),
        "UInt8" => VarType::Unsupported(OtherType::UInt8),
        "Int16" => VarType::Unsupported(OtherType::Int16),
        "UInt16" => VarType::Unsupported(OtherType::UInt16),
        "UInt32" => VarType::Unsupported(OtherType::UInt32),
        "Int64" => VarType::Unsupported(OtherType::Int64),
        "UInt64" => VarType::Unsupported(OtherType::UInt64),
        "Binary" => VarType::Unsupported(OtherType::Binary),
        "Clock" => VarType::Unsupported(OtherType::Clock),
        "Enumeration" => VarType::Unsupported(OtherType::Enumeration),
        _ => return None,
    })
}

fn fmi2_type(tag: &str) -> Option<VarType> {
    Some(match tag {
        "Real" => VarType::Float64,
        "Integer" => VarType::Int32,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        "Enumeration" => VarType::Unsupported(OtherType::Enumeration),
        _ => return None,
    })
}

/// Units of declared types, by type name.
#[derive(Debug, Clone, Default)]
struct TypeUnits {
    unit: Option<String>,
    display_unit: Option<String>,
}

/// The parent elements the parser looks at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Parent {
    LogCategories,
    TypeDefinitions,
    ModelVariables,
    ScalarVariable,
    Outputs,
    ModelStructure,
    Other,
}

impl Parent {
    fn of(name: &str) -> Parent {
        match name {
            "LogCategories" => Parent::LogCategories,
            "TypeDefinitions" => Parent::TypeDefinitions,
            "ModelVariables" => Parent::ModelVariables,
            "ScalarVariable" => Parent::ScalarVariable,
            "Outputs" => Parent::Outputs,
            "ModelStructure" => Parent::ModelStructure,
            _ => Parent::Other,
        }
    }
}

#[derive(Default)]
struct Parser<'x> {
    xml: &'x str,
    version: Option<FmiVersion>,
    root: Option<BytesStart<'x>>,
    co_simulation: Option<CoSimulation>,
    experiment: DefaultExperiment,
    categories: Vec<String>,
    types: HashMap<String, TypeUnits>,
    variables: Vec<Variable>,
    // The variables read so far by name, and (FMI 3.0, where they are unique) by value reference.
    vrs: FastMap<u32, usize>,
    // ModelStructure outputs, resolved as they are read (the variables come first).
    outputs: Vec<(usize, Option<Vec<usize>>)>,
    // Those of a document that lists an output before its variable: a place in `outputs`, the
    // FMI 2.0 1-based index or FMI 3.0 value reference, and the dependencies so written.
    unresolved: Vec<(usize, u64, Option<Vec<u64>>)>,
    // The open elements, by what the parser needs to know of them (saves a name copy per element).
    stack: Vec<Parent>,
    // Whether an FMI 2.0 ScalarVariable is being read and has no type element yet (its
    // attributes: `Scratch::variable`).
    open_fmi2: bool,
    // The FMI 3.0 variable being read (children: Dimension, Start).
    open_fmi3: Option<usize>,
    // Its start values once a <Start> child is read, set on it when it closes (a boxed slice
    // grown by one each time is copied each time).
    open_start: Option<Vec<String>>,
    // Elements of the arrays read so far, bounded by MAX_ELEMENTS_PER_FMU.
    array_elements: usize,
    current_type: Option<String>,
    // For a part read ahead on another thread: its outputs as written, left for the parser to
    // resolve.
    raw_outputs: Option<Vec<(u64, Option<Vec<u64>>)>>,
}

impl<'x> Parser<'x> {
    fn run(mut self, xml: &'x str, split: Split) -> Result<ModelDescription> {
        self.xml = xml;
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut scratch = Scratch::default();
        // The bytes the reader was moved past, read by the other thread.
        let mut skipped = 0;
        let wanted = AtomicUsize::new(0);
        std::thread::scope(|scope| {
            let mut ahead = None;
            let mut split = Some(split);
            loop {
                let at = reader.buffer_position() as usize + skipped;
                if let Some(ahead) = ahead.as_mut().filter(|a: &&mut ReadAhead| a.next_from().is_some_and(|f| at >= f))
                {
                    if let Some(to) = ahead.hand_over(&mut self, at) {
                        *reader.get_mut() = &xml.as_bytes()[to..];
                        skipped += to - at;
                    }
                }
                let event = reader.read_event().map_err(|e| {
                    md_error(format!("malformed XML at byte {}: {e}", reader.buffer_position() as usize + skipped))
                })?;
                if self.handle(event, &mut scratch)? {
                    break;
                }
                if self.stack.len() == 2 && self.stack[1] == Parent::ModelVariables {
                    if let Some(split) = split.take() {
                        let at = reader.buffer_position() as usize + skipped;
                        ahead = ReadAhead::start(scope, &wanted, &self, at, split);
                    }
                }
            }
            drop(ahead);
            self.finish()
        })
    }

    /// Reads `event`; true at the document's end.
    fn handle(&mut self, event: Event<'x>, scratch: &mut Scratch<'x>) -> Result<bool> {
        match event {
            Event::Start(e) => {
                let name = local_name(e.name().into_inner());
                self.element(name, &e, scratch)?;
                self.stack.push(Parent::of(name));
            }
            Event::Empty(e) => {
                let name = local_name(e.name().into_inner());
                self.element(name, &e, scratch)?;
                self.close(name, scratch)?;
            }
            Event::End(e) => {
                self.stack.pop();
                self.close(local_name(e.name().into_inner()), scratch)?;
            }
            Event::Eof => return Ok(true),
            _ => {}
        }
        Ok(false)
    }

    fn element(&mut self, name: &str, e: &BytesStart<'x>, scratch: &mut Scratch<'x>) -> Result<()> {
        if self.stack.is_empty() {
            if name != "fmiModelDescription" {
                return Err(md_error(format!("root element is <{name}>, expected <fmiModelDescription>")));
            }
            let attrs = attributes(e)?;
            let version = attrs.get("fmiVersion").unwrap_or("");
            self.version = Some(if version.starts_with("2.") {
                FmiVersion::Fmi2
            } else if version.starts_with("3.") {
                FmiVersion::Fmi3
            } else {
                return Err(md_error(format!("unsupported fmiVersion \"{version}\"")));
            });
            self.root = Some(e.clone());
            return Ok(());
        }
        let parent = self.stack.last().copied().unwrap_or(Parent::Other);
        let depth = self.stack.len();
        match (depth, name) {
            (1, "CoSimulation") => {
                let a = attributes(e)?;
                let model_identifier = a.get("modelIdentifier").unwrap_or_default().to_string();
                if !is_c_identifier(&model_identifier) {
                    return Err(md_error(format!(
                        "modelIdentifier \"{model_identifier}\" is not a C identifier (letters, digits and _), as the FMI standard requires"
                    )));
                }
                self.co_simulation = Some(CoSimulation {
                    model_identifier,
                    can_handle_variable_step_size: flag(&a, "canHandleVariableCommunicationStepSize"),
                    fixed_internal_step_size: number(&a, "fixedInternalStepSize")?,
                    can_get_and_set_state: flag(&a, "canGetAndSetFMUstate") || flag(&a, "canGetAndSetFMUState"),
                    might_return_early: flag(&a, "mightReturnEarlyFromDoStep"),
                    only_one_instance_per_process: flag(&a, "canBeInstantiatedOnlyOncePerProcess"),
                    has_event_mode: flag(&a, "hasEventMode"),
                });
            }
            (1, "DefaultExperiment") => {
                let a = attributes(e)?;
                self.experiment = DefaultExperiment {
                    start_time: number(&a, "startTime")?,
                    stop_time: number(&a, "stopTime")?,
                    tolerance: number(&a, "tolerance")?,
                    step_size: number(&a, "stepSize")?,
                };
            }
            (2, "Category") if parent == Parent::LogCategories => {
                if let Some(n) = attributes(e)?.get("name") {
                    self.categories.push(n.to_string());
                }
            }
            (2, _) if parent == Parent::TypeDefinitions => {
                let a = attributes(e)?;
                if let Some(type_name) = a.get("name") {
                    // FMI 3.0 puts units on <Float64Type>; FMI 2.0 on a <Real> child of <SimpleType>.
                    self.current_type = Some(type_name.to_string());
                    self.types.insert(
                        type_name.to_string(),
                        TypeUnits {
                            unit: a.get("unit").map(str::to_string),
                            display_unit: a.get("displayUnit").map(str::to_string),
                        },
                    );
                }
            }
            (3, _) if self.stack.get(1) == Some(&Parent::TypeDefinitions) => {
                let a = attributes(e)?;
                if let Some(t) = self.current_type.clone().and_then(|t| self.types.get_mut(&t).map(|u| (t, u))) {
                    if let Some(u) = a.get("unit") {
                        t.1.unit = Some(u.to_string());
                    }
                    if let Some(u) = a.get("displayUnit") {
                        t.1.display_unit = Some(u.to_string());
                    }
                }
            }
            (2, "ScalarVariable") if parent == Parent::ModelVariables => {
                read_attributes(&mut scratch.variable, self.xml, e)?;
                self.open_fmi2 = true;
            }
            // The type element; another child (Annotations, which the schema puts after it)
            // leaves the variable open for its type.
            (3, tag) if parent == Parent::ScalarVariable => {
                if let Some(ty) = fmi2_type(tag) {
                    if std::mem::take(&mut self.open_fmi2) {
                        read_attributes(&mut scratch.element, self.xml, e)?;
                        self.push_variable(&scratch.variable, Some(&scratch.element), ty)?;
                    }
                }
            }
            (2, tag) if parent == Parent::ModelVariables => {
                if let Some(ty) = fmi3_type(tag) {
                    read_attributes(&mut scratch.element, self.xml, e)?;
                    self.push_variable(&scratch.element, None, ty)?;
                    self.open_fmi3 = Some(self.variables.len() - 1);
                }
            }
            (3, "Dimension") => {
                if let Some(i) = self.open_fmi3 {
                    let dim = dimension(&attributes(e)?, &self.variables[i].name)?;
                    self.variables[i].details_mut().dimensions.push(dim);
                }
            }
            (3, "Start") if self.open_fmi3.is_some() => {
                if let (Some(i), Some(v)) = (self.open_fmi3, attributes(e)?.get("value")) {
                    let variables = &mut self.variables;
                    let start =
                        self.open_start.get_or_insert_with(|| std::mem::take(&mut variables[i].start).into_vec());
                    start.push(v.to_string());
                }
            }
            // FMI 2.0: <ModelStructure><Outputs><Unknown index=".." dependencies=".."/></Outputs>
            (3, "Unknown") if parent == Parent::Outputs && self.stack.get(1) == Some(&Parent::ModelStructure) => {
                read_attributes(&mut scratch.element, self.xml, e)?;
                let a = &scratch.element;
                let index = parse_u64(a.get("index"), "Unknown index")?;
                self.push_output(index, parse_list(a.get("dependencies"))?);
            }
            (2, "Output") if parent == Parent::ModelStructure => {
                read_attributes(&mut scratch.element, self.xml, e)?;
                let a = &scratch.element;
                let vr = parse_u64(a.get("valueReference"), "Output valueReference")?;
                self.push_output(vr, parse_list(a.get("dependencies"))?);
            }
            _ => {}
        }
        Ok(())
    }

    fn close(&mut self, name: &str, scratch: &Scratch<'x>) -> Result<()> {
        match name {
            "ScalarVariable" if self.open_fmi2 => {
                let n = scratch.variable.get("name").unwrap_or_default().to_string();
                return Err(md_error(format!("variable '{n}' has no type element")));
            }
            _ if fmi3_type(name).is_some() && self.stack.len() == 2 => {
                if let Some(i) = self.open_fmi3.take() {
                    self.set_open_start(i);
                    self.count_fixed_elements(i)?;
                }
            }
            _ => {}
        }
        if self.stack.len() == 2 && self.stack.get(1) == Some(&Parent::TypeDefinitions) {
            self.current_type = None;
        }
        Ok(())
    }

    /// Sets the start values read from <Start> children on variable `i`.
    fn set_open_start(&mut self, i: usize) {
        if let Some(start) = self.open_start.take() {
            self.variables[i].start = start.into_boxed_slice();
        }
    }

    /// The variable that ModelStructure refers to as `key` (FMI 2.0: 1-based index; FMI 3.0:
    /// value reference), among those read so far.
    fn resolve(&self, key: u64) -> Option<usize> {
        match self.version {
            Some(FmiVersion::Fmi2) => {
                usize::try_from(key).ok().filter(|&i| i >= 1 && i <= self.variables.len()).map(|i| i - 1)
            }
            _ => u32::try_from(key).ok().and_then(|vr| self.vrs.get(&vr).copied()),
        }
    }

    /// Adds output `key` with dependencies `deps`, resolved now if every one is among the
    /// variables read so far (variables are only ever added, so later that stays so), else
    /// once all are read.
    fn push_output(&mut self, key: u64, deps: Option<Vec<u64>>) {
        if let Some(raw) = &mut self.raw_outputs {
            return raw.push((key, deps));
        }
        let resolved = self.resolve(key).filter(|_| deps.iter().flatten().all(|&k| self.resolve(k).is_some()));
        match resolved {
            Some(index) => {
                let deps = deps.map(|list| list.into_iter().map(|k| self.resolve(k).unwrap_or_default()).collect());
                self.outputs.push((index, deps));
            }
            None => {
                self.unresolved.push((self.outputs.len(), key, deps));
                self.outputs.push((0, None));
            }
        }
    }

    /// Adds the elements of variable `i` (unless a structural parameter sizes it) to the FMU's total, refusing a variable or
    /// a total over the limits.
    fn count_fixed_elements(&mut self, i: usize) -> Result<()> {
        let var = &self.variables[i];
        // Counted with their structural parameters, once all variables are read.
        if var.dimensions().iter().any(|d| matches!(d, Dimension::Parameter(_))) {
            return Ok(());
        }
        let mut n = 1usize;
        for d in var.dimensions() {
            if let Dimension::Fixed(size) = *d {
                n = n.saturating_mul(size);
            }
        }
        if n > MAX_ELEMENTS_PER_VARIABLE {
            return Err(too_many_elements(&var.name, &format!("it has {n} elements")));
        }
        self.array_elements += n;
        if self.array_elements > MAX_ELEMENTS_PER_FMU {
            return Err(md_error(format!(
                "variable '{}' brings the arrays to {} elements in total, more than the limit of {MAX_ELEMENTS_PER_FMU}",
                var.name, self.array_elements
            )));
        }
        Ok(())
    }

    /// Adds the variable of attributes `var` and those of its type element `ty_attrs` (FMI 2.0;
    /// FMI 3.0 has one element, `var`).
    fn push_variable(&mut self, var: &Attributes, ty_attrs: Option<&Attributes>, ty: VarType) -> Result<()> {
        let v = VariableKeys::of(var);
        let t = ty_attrs.map_or(v, VariableKeys::of);
        let name = Name::from(v.name.ok_or_else(|| md_error("a variable has no name"))?);
        let vr = parse_u64(v.value_reference, "valueReference")
            .map_err(|e| md_error(format!("variable '{name}': {}", e.message())))?;
        let vr =
            u32::try_from(vr).map_err(|_| md_error(format!("variable '{name}': value reference {vr} too large")))?;
        let declared = t.declared_type.and_then(|t| self.types.get(t));
        let details = Details {
            initial: v.initial.map(str::to_string),
            unit: t.unit.or(declared.and_then(|d| d.unit.as_deref())).map(str::to_string),
            display_unit: t.display_unit.or(declared.and_then(|d| d.display_unit.as_deref())).map(str::to_string),
            description: v.description.map(str::to_string),
            dimensions: Vec::new(),
        };
        let has_details = details.initial.is_some()
            || details.unit.is_some()
            || details.display_unit.is_some()
            || details.description.is_some();
        self.check_unique_value_reference(&name, vr, ty)?;
        let start = match (ty, t.start) {
            (_, None) => Box::default(),
            (VarType::String, Some(s)) => Box::new([s.to_string()]) as Box<[String]>,
            (_, Some(s)) => s.split_whitespace().map(str::to_string).collect(),
        };
        self.variables.push(Variable {
            name,
            vr,
            ty,
            // Lenient: an unknown causality reads as local, an unknown variability as continuous.
            causality: v.causality.map_or(Causality::Local, |c| Causality::from_name(c).unwrap_or(Causality::Local)),
            variability: v.variability.map_or(
                if matches!(ty, VarType::Float64) { Variability::Continuous } else { Variability::Discrete },
                |v| Variability::from_name(v).unwrap_or(Variability::Continuous),
            ),
            start,
            details: has_details.then(|| Box::new(details)),
        });
        Ok(())
    }

    /// Refuses, in FMI 3.0, a second variable with value reference `vr` (FMI 2.0 allows
    /// aliases: variables of one type sharing a value reference). Names are checked once all
    /// variables are read (see [`Parser::names`]).
    fn check_unique_value_reference(&mut self, name: &str, vr: u32, ty: VarType) -> Result<()> {
        let index = self.variables.len();
        let fmi2 = self.version == Some(FmiVersion::Fmi2);
        if !fmi2 {
            if let Some(&first) = self.vrs.get(&vr) {
                let other = &self.variables[first];
                return Err(md_error(format!(
                    "variables '{}' ({}) and '{name}' ({ty}) share value reference {vr}: FMI 3.0 requires unique value references",
                    other.name, other.ty
                )));
            }
            self.vrs.insert(vr, index);
        }
        Ok(())
    }

    /// Refuses an array whose dimension is a structural parameter that does not exist, has no
    /// start value, or whose start value is 0 or more than [`MAX_ELEMENTS_PER_VARIABLE`] (or
    /// makes the array larger): at load, not when the array is first exchanged or recorded.
    fn check_structural_dimensions(&mut self) -> Result<()> {
        for i in 0..self.variables.len() {
            let var = &self.variables[i];
            if !var.dimensions().iter().any(|d| matches!(d, Dimension::Parameter(_))) {
                continue;
            }
            let mut n = 1usize;
            for d in var.dimensions() {
                let size = match *d {
                    Dimension::Fixed(s) => s,
                    Dimension::Parameter(vr) => {
                        let p = self.vrs.get(&vr).map(|&k| &self.variables[k]).ok_or_else(|| {
                            md_error(format!("dimension of '{}' refers to unknown value reference {vr}", var.name))
                        })?;
                        let start = p.start.first().map(|s| s.trim());
                        let size = start.and_then(|s| s.parse::<u64>().ok()).ok_or_else(|| {
                            md_error(format!(
                                "dimension of '{}': structural parameter '{}' has no usable start value ({})",
                                var.name,
                                p.name,
                                start.map_or("none".to_string(), |s| format!("\"{s}\"")),
                            ))
                        })?;
                        if size > MAX_ELEMENTS_PER_VARIABLE as u64 {
                            return Err(too_many_elements(&var.name, &format!("its dimension '{}' is {size}", p.name)));
                        }
                        if size == 0 {
                            return Err(empty_dimension(&var.name, &format!("its dimension '{}' starts at 0", p.name)));
                        }
                        size as usize
                    }
                };
                n = n.saturating_mul(size);
            }
            if n > MAX_ELEMENTS_PER_VARIABLE {
                return Err(too_many_elements(&var.name, &format!("it has {n} elements")));
            }
            self.array_elements += n;
            if self.array_elements > MAX_ELEMENTS_PER_FMU {
                return Err(md_error(format!(
                    "variable '{}' brings the arrays to {} elements in total, more than the limit of {MAX_ELEMENTS_PER_FMU}",
                    var.name, self.array_elements
                )));
            }
        }
        Ok(())
    }

    /// The variables by name, refusing a name given twice: the first such variable in document
    /// order is named, with the variable that has its name before.
    fn names(&self) -> Result<NameIndex> {
        let (names, duplicate) = NameIndex::build(&self.variables);
        let Some((first, second)) = duplicate else { return Ok(names) };
        let (name, vr, other) = (&self.variables[second].name, self.variables[second].vr, self.variables[first].vr);
        let (a, b) = if self.version == Some(FmiVersion::Fmi2) {
            (
                format!("ScalarVariable {} (value reference {other})", first + 1),
                format!("ScalarVariable {} (value reference {vr})", second + 1),
            )
        } else {
            (format!("value reference {other}"), format!("value reference {vr}"))
        };
        Err(md_error(format!("two variables are named '{name}', {a} and {b}: the FMI standard requires unique names")))
    }

    fn finish(mut self) -> Result<ModelDescription> {
        let version = self.version.ok_or_else(|| md_error("no <fmiModelDescription> element"))?;
        if let Some(i) = self.open_fmi3 {
            self.set_open_start(i);
        }
        let names = self.names()?;
        if version == FmiVersion::Fmi3 {
            self.check_structural_dimensions()?;
        }
        let token_key = if version == FmiVersion::Fmi2 { "guid" } else { "instantiationToken" };
        let root = match &self.root {
            Some(e) => attributes(e)?,
            None => Attributes::default(),
        };
        for (at, key, deps) in std::mem::take(&mut self.unresolved) {
            let resolve = |k: u64| -> Result<usize> {
                self.resolve(k).ok_or_else(|| {
                    md_error(match version {
                        FmiVersion::Fmi2 => {
                            format!("ModelStructure refers to variable index {k}, which does not exist")
                        }
                        FmiVersion::Fmi3 => {
                            format!("ModelStructure refers to value reference {k}, which does not exist")
                        }
                    })
                })
            };
            let index = resolve(key)?;
            let deps = match deps {
                None => None,
                Some(list) => Some(list.into_iter().map(resolve).collect::<Result<Vec<_>>>()?),
            };
            self.outputs[at] = (index, deps);
        }
        Ok(ModelDescription {
            fmi_version: version,
            model_name: root.get("modelName").unwrap_or_default().to_string(),
            token: root.get(token_key).unwrap_or_default().to_string(),
            description: root.get("description").map(str::to_string),
            generation_tool: root.get("generationTool").map(str::to_string),
            co_simulation: self.co_simulation,
            default_experiment: self.experiment,
            log_categories: self.categories,
            index: Index { names: OnceLock::from(names), ..Index::default() },
            variables: self.variables,
            outputs: self.outputs,
        })
    }
}

/// One `<Dimension>` of variable `variable`: a fixed size up to [`MAX_ELEMENTS_PER_VARIABLE`],
/// or the value reference of a structural parameter.
fn dimension(a: &Attributes, variable: &str) -> Result<Dimension> {
    if let Some(s) = a.get("start") {
        let size: u64 = s.trim().parse().map_err(|_| {
            md_error(format!("variable '{variable}': Dimension start \"{s}\" is not a non-negative integer"))
        })?;
        if size > MAX_ELEMENTS_PER_VARIABLE as u64 {
            return Err(too_many_elements(variable, &format!("a dimension has {size} elements")));
        }
        if size == 0 {
            return Err(empty_dimension(variable, "Dimension start=\"0\""));
        }
        Ok(Dimension::Fixed(size as usize))
    } else if let Some(vr) = a.get("valueReference") {
        let vr = vr.trim().parse().map_err(|_| {
            md_error(format!("variable '{variable}': Dimension valueReference \"{vr}\" is not a value reference"))
        })?;
        Ok(Dimension::Parameter(vr))
    } else {
        Err(md_error(format!("variable '{variable}': <Dimension> without start or valueReference")))
    }
}

fn parse_u64(s: Option<&str>, what: &str) -> Result<u64> {
    let s = s.ok_or_else(|| md_error(format!("{what} missing")))?;
    s.trim().parse().map_err(|_| md_error(format!("{what} \"{s}\" is not a non-negative integer")))
}

fn parse_list(s: Option<&str>) -> Result<Option<Vec<u64>>> {
    match s {
        None => Ok(None),
        Some(s) => s
            .split_whitespace()
            .map(|x| x.parse::<u64>().map_err(|_| md_error(format!("dependency \"{x}\" is not an integer"))))
            .collect::<Result<Vec<_>>>()
            .map(Some),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_annotation_before_the_type_element_leaves_the_variable_as_it_is() {
        let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g"><ModelVariables>
    <ScalarVariable name="a" valueReference="0" causality="output"><Annotations><Tool name="t"/></Annotations><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="1" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="c" valueReference="2" causality="output"><Annotations/></ScalarVariable>
    </ModelVariables></fmiModelDescription>"#;
        let err = ModelDescription::parse(xml).expect_err("c has no type");
        assert!(err.to_string().contains("variable 'c' has no type element"), "{err}");
        let md = ModelDescription::parse(&xml.replace("<Annotations/>", "<Real/>")).expect("md");
        let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["a", "b", "c"]);
        assert_eq!(md.variables[0].unit(), Some("m"));
    }

    const FMI2: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}" unknownAttr="1">
  <CoSimulation modelIdentifier="m" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m"/></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Length"><Real unit="m" displayUnit="mm"/></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="1" declaredType="Length"/></ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="1" causality="output"><Real/><Annotations><Tool name="t"/></Annotations></ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="2" causality="output"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed"><Integer start="3"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies="1"/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn fmi2_variables_units_and_dependencies() {
        let md = ModelDescription::parse(FMI2).expect("parse");
        assert_eq!(md.fmi_version, FmiVersion::Fmi2);
        assert_eq!(md.token, "{g}");
        assert_eq!(md.variables.len(), 4);
        let (_, u) = md.variable("u").expect("u");
        assert_eq!(u.unit(), Some("m"));
        assert_eq!(u.display_unit(), Some("mm"));
        assert_eq!(*u.start, ["1"]);
        assert_eq!(md.variables[3].ty, VarType::Int32);
        assert_eq!(md.variables[3].variability, Variability::Fixed);
        assert!(md.output_depends_on(1, 0));
        assert!(!md.output_depends_on(2, 0));
    }

    const FMI3: &str = r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t">
  <CoSimulation modelIdentifier="m" fixedInternalStepSize="1e-3" mightReturnEarlyFromDoStep="true"/>
  <TypeDefinitions><Float64Type name="P" unit="m"/></TypeDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent"/>
    <UInt64 name="n" valueReference="5" causality="structuralParameter" variability="fixed" start="2"/>
    <Float64 name="A" valueReference="1" causality="output" declaredType="P" start="1 2 3 4 5 6"><Dimension start="3"/><Dimension valueReference="5"/></Float64>
    <String name="s" valueReference="2" causality="parameter" variability="fixed"><Start value="a b"/></String>
  </ModelVariables>
  <ModelStructure><Output valueReference="1"/></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn fmi3_arrays_structural_dimensions_and_string_start() {
        let md = ModelDescription::parse(FMI3).expect("parse");
        assert_eq!(md.fmi_version, FmiVersion::Fmi3);
        let cs = md.co_simulation.as_ref().expect("cs");
        assert_eq!(cs.fixed_internal_step_size, Some(1e-3));
        assert!(cs.might_return_early);
        let (i, a) = md.variable("A").expect("A");
        assert_eq!(a.unit(), Some("m"));
        assert_eq!(a.start.len(), 6);
        assert_eq!(md.element_count(i).expect("count"), 6);
        assert_eq!(*md.variables[3].start, ["a b"]);
        // No dependencies attribute: depends on everything.
        assert!(md.output_depends_on(i, 0));
    }

    #[test]
    fn a_plain_variable_is_small_and_keeps_nothing_on_the_heap() {
        assert!(std::mem::size_of::<Variable>() <= 64, "{}", std::mem::size_of::<Variable>());
        let md = ModelDescription::parse(FMI2).expect("parse");
        let x = &md.variables[1];
        assert!(x.details.is_none() && x.start.is_empty());
        assert_eq!(
            (x.unit(), x.display_unit(), x.description(), x.initial(), x.dimensions()),
            (None, None, None, None, &[][..])
        );
        let u = Variable::new("u", 0, VarType::Float64, Causality::Input, Variability::Continuous)
            .with_unit("m")
            .with_description("d")
            .with_dimensions(vec![Dimension::Fixed(2)]);
        assert_eq!((u.unit(), u.description(), u.dimensions()), (Some("m"), Some("d"), &[Dimension::Fixed(2)][..]));
    }

    #[test]
    fn other_types_print_as_their_element_names() {
        let more =
            r#"<Clock name="c" valueReference="9"/><Enumeration name="e" valueReference="10"/></ModelVariables>"#;
        let xml = FMI3.replace("</ModelVariables>", more);
        let md = ModelDescription::parse(&xml).expect("parse");
        let types: Vec<String> = md.variables.iter().map(|v| v.ty.to_string()).collect();
        assert_eq!(types, ["Float64", "UInt64", "Float64", "String", "Clock", "Enumeration"]);
        assert_eq!(format!("{:?}", md.variables[1].ty), r#"Unsupported("UInt64")"#);
    }

    #[test]
    fn start_children_follow_a_start_attribute() {
        let xml = FMI3
            .replace(r#"<Start value="a b"/>"#, r#"<Start value="a b"/><Start value="c"/>"#)
            .replace(r#"<String name="s" valueReference="2""#, r#"<String name="s" valueReference="2" start="z""#);
        let md = ModelDescription::parse(&xml).expect("parse");
        assert_eq!(*md.variables[3].start, ["z", "a b", "c"]);
    }

    #[test]
    fn outputs_listed_before_their_variables_are_resolved_once_all_are_read() {
        let early = r#"<ModelStructure><Outputs><Unknown index="2" dependencies="1"/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>"#;
        let xml = FMI2.replace(early, "").replace("<ModelVariables>", &format!("{early}<ModelVariables>"));
        let md = ModelDescription::parse(&xml).expect("parse");
        assert_eq!(md.outputs, [(1, Some(vec![0])), (2, Some(vec![]))]);
        let both = FMI2.replace(
            "<ModelVariables>",
            r#"<ModelStructure><Outputs><Unknown index="4"/></Outputs></ModelStructure><ModelVariables>"#,
        );
        let md = ModelDescription::parse(&both).expect("parse");
        assert_eq!(md.outputs, [(3, None), (1, Some(vec![0])), (2, Some(vec![]))]);
        let unknown = FMI2.replace(r#"dependencies="1""#, r#"dependencies="1 5""#);
        let e = ModelDescription::parse(&unknown).expect_err("index 5");
        assert_eq!(e.message(), "ModelStructure refers to variable index 5, which does not exist");
        let e = ModelDescription::parse(
            &FMI3.replace(r#"<Output valueReference="1"/>"#, r#"<Output valueReference="7"/>"#),
        )
        .expect_err("vr 7");
        assert_eq!(e.message(), "ModelStructure refers to value reference 7, which does not exist");
    }

    #[test]
    fn an_attribute_given_twice_reads_as_its_last_value_escaped_or_not() {
        for description in ["plain", "x &amp; y"] {
            let xml = FMI2.replace(
                r#"<ScalarVariable name="n" valueReference="0""#,
                &format!(r#"<ScalarVariable name="m" valueReference="0" name="n" description="{description}""#),
            );
            let md = ModelDescription::parse(&xml).expect("parse");
            let n = &md.variables[3];
            assert_eq!((n.name.as_str(), n.description()), ("n", Some(description.replace("&amp;", "&").as_str())));
        }
    }

    #[test]
    fn malformed_or_foreign_documents_are_errors() {
        assert!(ModelDescription::parse("<html/>").is_err());
        assert!(ModelDescription::parse("<fmiModelDescription fmiVersion=\"1.0\"/>").is_err());
        assert!(
            ModelDescription::parse("<fmiModelDescription fmiVersion=\"2.0\"><a></b></fmiModelDescription>").is_err()
        );
    }
}
