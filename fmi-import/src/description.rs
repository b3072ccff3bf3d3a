//! The model description, one for FMI 2.0 and 3.0: the crate's vocabulary (variables, their
//! types, causalities and dimensions, the co-simulation capabilities) and the lookups into it.
//! It is read from `modelDescription.xml` by the lenient reader in `reader`
//! ([`ModelDescription::parse`]).

mod name;
mod reader;
#[cfg(test)]
mod tests;

use std::sync::OnceLock;

use crate::error::{Error, ErrorKind, Result};
use crate::name_index::NameIndex;
use rustc_hash::FxHashMap;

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

impl crate::name_index::Named for Variable {
    fn name(&self) -> &str {
        &self.name
    }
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
    /// `fmiSerializeFMUstate` / `fmiDeSerializeFMUstate` are supported.
    pub can_serialize_state: bool,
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
    structured: FxHashMap<String, Vec<usize>>,
    /// The first variable with each value reference.
    vrs: FxHashMap<u32, usize>,
    /// Position in `outputs` of each output variable.
    outputs: FxHashMap<usize, usize>,
    /// Sorted dependencies of each output that lists them.
    dependencies: FxHashMap<usize, Vec<usize>>,
    /// Whether any variable is an input.
    has_inputs: bool,
}

impl Maps {
    fn of(variables: &[Variable], outputs: &[(usize, Option<Vec<usize>>)]) -> Maps {
        let mut maps = Maps {
            vrs: FxHashMap::with_capacity_and_hasher(variables.len(), Default::default()),
            outputs: FxHashMap::with_capacity_and_hasher(outputs.len(), Default::default()),
            ..Maps::default()
        };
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
            let (_, listed) = &outputs[k];
            if let Some(deps) = listed {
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
        let (_, listed) = &self.outputs[k];
        listed.as_deref()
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
}

fn md_error(message: impl Into<String>) -> Error {
    Error::new(ErrorKind::ModelDescription, message)
}

fn too_many_elements(variable: &str, why: &str) -> Error {
    md_error(format!(
        "variable '{variable}' is too large: {why}, more than the limit of {MAX_ELEMENTS_PER_VARIABLE} elements"
    ))
}
