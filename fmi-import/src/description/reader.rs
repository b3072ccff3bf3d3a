//! A lenient reader of `modelDescription.xml` for FMI 2.0 and 3.0, producing one version-neutral
//! [`ModelDescription`]. Unknown elements and attributes are ignored; only what the master
//! needs is kept.

mod ahead;
mod attributes;
mod plain_attributes;

use std::collections::HashMap;
use std::sync::atomic::AtomicUsize;

use quick_xml::events::{BytesStart, Event};

use super::*;
use crate::error::{Error, Result};
use ahead::{ReadAhead, Split};
use attributes::{attributes, flag, local_name, number, read_attributes, Attributes, Scratch, VariableKeys};

impl ModelDescription {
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
    crate::huge_pages::advise(&table);
    table
}

/// FMI 3.0 requires every dimension to be positive before any configuration ("All initial
/// dimension sizes ... must be positive integers (i.e. not zero)"): an array of no elements
/// has no value to exchange.
fn empty_dimension(variable: &str, why: &str) -> Error {
    md_error(format!(
        "variable '{variable}' has no elements: {why}, but the FMI 3.0 standard requires every array dimension to be at least 1"
    ))
}

/// Whether `s` is a C identifier, as the FMI standard requires of a `modelIdentifier`: then it
/// is also a plain file name, so the library it names lies in the FMU's `binaries/` folder.
fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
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
    vrs: FxHashMap<u32, usize>,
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
                    can_serialize_state: flag(&a, "canSerializeFMUstate") || flag(&a, "canSerializeFMUState"),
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
                if let Some(units) = self.current_type.as_ref().and_then(|t| self.types.get_mut(t)) {
                    if let Some(u) = a.get("unit") {
                        units.unit = Some(u.to_string());
                    }
                    if let Some(u) = a.get("displayUnit") {
                        units.display_unit = Some(u.to_string());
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
        add_elements(&mut self.array_elements, &var.name, n)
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
            add_elements(&mut self.array_elements, &var.name, n)?;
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

/// Adds a variable's `n` elements to the FMU's `total`, refusing a variable or a total over the
/// limits.
fn add_elements(total: &mut usize, name: &str, n: usize) -> Result<()> {
    if n > MAX_ELEMENTS_PER_VARIABLE {
        return Err(too_many_elements(name, &format!("it has {n} elements")));
    }
    *total += n;
    if *total > MAX_ELEMENTS_PER_FMU {
        return Err(md_error(format!(
            "variable '{name}' brings the arrays to {total} elements in total, more than the limit of {MAX_ELEMENTS_PER_FMU}"
        )));
    }
    Ok(())
}
