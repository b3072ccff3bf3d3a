//! An SSD read into the system model, walking the structure SSP 1.0/2.0 defines: the system's
//! elements, connections and parameter bindings, the units, and the default experiment. An
//! element is read only where SSP puts it; an annotation's content only where its type is one
//! we read (the OSP one, ours) and only what that type defines there. Every error names the
//! file, the element and its line.

use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

use quadfmi_fmi_import::description::ModelDescription;
use quadfmi_fmi_import::error::{Error, Result};
use quadfmi_fmi_import::Fmu;
use toml::Spanned;

use super::tree::{line_of, Element, Node, Tree};
use super::units::{BaseUnit, Units, BASE_UNITS};
use super::vocabulary::{OSP_ANNOTATION, QUADFMI_ANNOTATION};
use crate::model::{RawConnection, RawInstance, RawMaster, RawSystem};

/// Choices for reading an SSP.
#[derive(Clone, Debug, Default)]
pub struct SspOptions {
    /// The SSD to read in an archive or folder (default: `SystemStructure.ssd`, else the only one).
    pub ssd: Option<String>,
    /// Apply only the parameter sets (`ssv:ParameterSet name=...`) of this name (default: all).
    pub parameter_set: Option<String>,
}

/// What an SSD gives besides the system: the element each span starts, for messages.
pub(crate) struct Read {
    /// The system.
    pub raw: RawSystem,
    /// The element each recorded span starts, by offset.
    pub elements: BTreeMap<usize, String>,
    /// The names of the parameter sets met, in order.
    pub sets_seen: Vec<String>,
}

/// Whether the reader takes the content of an annotation of this type.
fn is_ours(annotation_type: &str) -> bool {
    annotation_type == OSP_ANNOTATION || annotation_type == QUADFMI_ANNOTATION
}

/// A connector's declared type and unit.
struct Connector {
    unit: Option<String>,
}

/// One parameter value of a parameter set, before it is bound.
struct Parameter {
    name: String,
    value: toml::Value,
    /// The unit the value is given in, if the file says, with the element saying it.
    unit: Option<String>,
    /// The file and line of the value, for messages.
    at: (PathBuf, usize),
    /// The span of the binding in the SSD (what the system's errors name).
    span: std::ops::Range<usize>,
}

/// The reader of one SSD.
pub(crate) struct Reader<'a> {
    /// The name errors give the SSD.
    pub display: PathBuf,
    /// The SSD's text.
    pub text: &'a str,
    /// The SSD's folder, which sources are relative to (absolute).
    pub dir: PathBuf,
    /// The archive's or folder's root (absolute).
    pub root: PathBuf,
    /// Whether the SSD is inside an archive (a source must not leave it).
    pub archive: bool,
    /// The reading options.
    pub options: &'a SspOptions,
    elements: BTreeMap<usize, String>,
    sets_seen: Vec<String>,
    /// The descriptions of the FMUs read so far, by path (for the units of parameters).
    descriptions: BTreeMap<PathBuf, ModelDescription>,
}

impl<'a> Reader<'a> {
    /// A reader of the SSD `text`, shown as `display`, in folder `dir` of archive or folder `root`.
    pub fn new(
        display: PathBuf,
        text: &'a str,
        dir: PathBuf,
        root: PathBuf,
        archive: bool,
        options: &'a SspOptions,
    ) -> Self {
        Reader {
            display,
            text,
            dir,
            root,
            archive,
            options,
            elements: BTreeMap::new(),
            sets_seen: Vec::new(),
            descriptions: BTreeMap::new(),
        }
    }

    fn err(&self, e: &Element, message: impl std::fmt::Display) -> Error {
        Error::config(&self.display, Some(line_of(self.text, e.at)), format!("<{}>: {message}", e.name))
    }

    /// The span of `e` (its start offset), noting the element for later messages.
    fn span(&mut self, e: &Element, what: String) -> std::ops::Range<usize> {
        self.elements.insert(e.at, what);
        e.at..e.at + 1
    }

    fn number(&self, e: &Element, key: &str) -> Result<Option<f64>> {
        number(e, key).map_err(|m| self.err(e, m))
    }

    /// Reads the SSD into the system model.
    pub fn read(mut self) -> Result<Read> {
        refuse_nul(&self.display, self.text)?;
        let tree = Tree::parse(&self.display, self.text, is_ours)?;
        let root = tree.root();
        let re = root.element();
        if re.name != "SystemStructureDescription" {
            return Err(self.err(re, "the root element of an SSD must be <ssd:SystemStructureDescription>"));
        }
        let version = re.get("version").unwrap_or("");
        if !(version.starts_with("1.") || version.starts_with("2.")) {
            return Err(self.err(re, format!("version \"{version}\": only SSP 1.x and 2.x are read")));
        }
        let mut systems = root.children_named("System");
        let Some(system) = systems.next() else { return Err(self.err(re, "no <ssd:System>")) };
        if let Some(second) = systems.next() {
            return Err(self.err(second.element(), "an SSD has one system"));
        }
        let units = self.units(root)?;
        let mut raw = RawSystem::default();
        let mut connectors = BTreeMap::new();
        self.elements_of(system, &units, &mut raw, &mut connectors)?;
        for c in system.grandchildren("Connections", "Connection") {
            let c = self.connection(c, &connectors, &units)?;
            raw.connection.push(c);
        }
        for binding in system.grandchildren("ParameterBindings", "ParameterBinding") {
            self.system_binding(binding, &units, &mut raw)?;
        }
        if let Some(x) = system.children().find(|c| c.element().name == "SignalDictionaries") {
            return Err(self.err(x.element(), "signal dictionaries are not supported"));
        }
        let mut master = RawMaster::default();
        let mut master_span = None;
        if let Some(experiment) = root.children_named("DefaultExperiment").next() {
            master_span = Some(self.default_experiment(experiment, &mut master, &mut raw)?);
        }
        // libcosim steps a component without a step size hint at the base step.
        if let Some(base) = &master.base_step {
            for inst in raw.instances.values_mut() {
                inst.get_mut().period.get_or_insert_with(|| base.clone());
            }
        }
        // Without a stop time, a run needs one from its options (`--stop`).
        if let Some(span) = master_span {
            raw.master = Some(Spanned::new(span, master));
        }
        Ok(Read { raw, elements: self.elements, sets_seen: self.sets_seen })
    }

    /// The components of the system's `ssd:Elements`.
    fn elements_of(
        &mut self,
        system: Node<'_>,
        units: &Units,
        raw: &mut RawSystem,
        connectors: &mut BTreeMap<(String, String), Connector>,
    ) -> Result<()> {
        for element in system.children_named("Elements").flat_map(|e| e.children()) {
            let e = element.element();
            match e.name.as_str() {
                "Component" => {
                    let (name, inst) = self.component(element, units, connectors)?;
                    let span = self.span(e, format!("<ssd:Component name=\"{name}\">"));
                    if raw.instances.insert(name.clone(), Spanned::new(span, inst)).is_some() {
                        return Err(self.err(e, format!("a second component named '{name}'")));
                    }
                }
                "System" => return Err(self.err(e, "nested systems are not supported")),
                "SignalDictionaryReference" => return Err(self.err(e, "signal dictionaries are not supported")),
                _ => {}
            }
        }
        Ok(())
    }

    /// A component: its FMU, connectors, step size hint and parameter values.
    fn component(
        &mut self,
        node: Node<'_>,
        units: &Units,
        connectors: &mut BTreeMap<(String, String), Connector>,
    ) -> Result<(String, RawInstance)> {
        let e = node.element();
        let name = e.get("name").ok_or_else(|| self.err(e, "name is missing"))?.to_string();
        let kind = e.get("type").unwrap_or("application/x-fmu-sharedlibrary");
        if kind != "application/x-fmu-sharedlibrary" {
            return Err(self.err(e, format!("component '{name}' has type \"{kind}\": only FMUs are supported")));
        }
        let source = e.get("source").ok_or_else(|| self.err(e, format!("component '{name}' has no source")))?;
        let fmu = self.resolve_source(e, source)?;
        let span = e.at..e.at + 1;
        let mut inst = RawInstance {
            fmu: Spanned::new(span, fmu.to_string_lossy().into_owned()),
            period: None,
            parameters: None,
            start: BTreeMap::new(),
        };
        for c in node.grandchildren("Connectors", "Connector") {
            let ce = c.element();
            let cname = ce.get("name").ok_or_else(|| self.err(ce, "name is missing"))?.to_string();
            let unit = c.children().find(|t| is_type(&t.element().name)).and_then(|t| t.element().get("unit"));
            connectors.insert((name.clone(), cname), Connector { unit: unit.map(str::to_string) });
        }
        for binding in node.grandchildren("ParameterBindings", "ParameterBinding") {
            let parameters = self.binding(binding, units)?;
            for p in parameters {
                let value = self.in_variable_unit(&fmu, &name, &p, units)?;
                inst.start.insert(p.name, value);
            }
        }
        for a in node.grandchildren("Annotations", "Annotation") {
            if a.element().get("type") != Some(OSP_ANNOTATION) {
                continue;
            }
            for hint in a.children_named("StepSizeHint") {
                let he = hint.element();
                let span = self.span(he, format!("<osp:StepSizeHint> of component '{name}'"));
                let Some(v) = self.number(he, "value")? else { return Err(self.err(he, "value is missing")) };
                inst.period = Some(Spanned::new(span, v));
            }
        }
        Ok((name, inst))
    }

    /// The FMU file a component's source names: a relative URI (`file:` or none, `%`-escapes
    /// decoded) against the SSD's folder, else at the archive's root; in an archive, never
    /// outside it.
    fn resolve_source(&self, e: &Element, source: &str) -> Result<PathBuf> {
        let relative = self.relative_uri(e, source)?;
        let candidates = [self.dir.join(&relative), self.root.join(relative.file_name().unwrap_or_default())];
        candidates
            .into_iter()
            .find(|p| p.is_file())
            .ok_or_else(|| self.err(e, format!("FMU \"{source}\" not found (relative to the SSD or at the root)")))
    }

    /// The path of a relative URI reference (RFC 3986) to a file of the SSP.
    fn relative_uri(&self, e: &Element, uri: &str) -> Result<PathBuf> {
        let reference = uri.strip_prefix("file:").unwrap_or(uri);
        if reference.contains("://") || reference.starts_with("//") || reference.contains(['?', '#']) {
            return Err(self.err(e, format!("source \"{uri}\": only files in the SSP are supported")));
        }
        let decoded =
            percent_decoded(reference).ok_or_else(|| self.err(e, format!("source \"{uri}\": a bad %-escape")))?;
        let path = PathBuf::from(decoded);
        if self.archive && path.components().any(|c| matches!(c, Component::ParentDir | Component::RootDir)) {
            return Err(self.err(e, format!("source \"{uri}\" leaves the archive")));
        }
        Ok(path)
    }

    /// The parameters of a parameter binding (inline or in an `.ssv` file), prefixed.
    fn binding(&mut self, node: Node<'_>, units: &Units) -> Result<Vec<Parameter>> {
        let e = node.element();
        let prefix = e.get("prefix").unwrap_or("").to_string();
        if let Some(m) = node.children_named("ParameterMapping").next() {
            return Err(self.err(m.element(), "parameter mappings are not supported"));
        }
        let mut span = 0..0;
        let mut parameters = match e.get("source") {
            Some(source) => {
                let kind = e.get("type").unwrap_or("application/x-ssp-parameter-set");
                if kind != "application/x-ssp-parameter-set" {
                    return Err(self.err(e, format!("parameter source of type \"{kind}\" is not supported")));
                }
                let file = self.dir.join(self.relative_uri(e, source)?);
                let text = std::fs::read_to_string(&file)
                    .map_err(|err| self.err(e, format!("cannot read \"{source}\": {err}")))?;
                let shown = self.display.with_file_name(source);
                refuse_nul(&shown, &text)?;
                let tree = Tree::parse(&shown, &text, is_ours)?;
                let set = tree.root();
                if set.element().name != "ParameterSet" {
                    return Err(Error::config(
                        &shown,
                        Some(line_of(&text, set.element().at)),
                        format!("<{}>: the root element of an SSV must be <ssv:ParameterSet>", set.element().name),
                    ));
                }
                span = self.span(e, format!("<ssd:ParameterBinding source=\"{source}\">"));
                let mut own = units.clone();
                own.extend(read_units(set, &shown, &text)?);
                self.set(set, &shown, &text, &own)?
            }
            None => {
                span = self.span(e, "<ssd:ParameterBinding>".into());
                let (display, text) = (self.display.clone(), self.text);
                let mut out = Vec::new();
                for set in node.grandchildren("ParameterValues", "ParameterSet") {
                    let mut own = units.clone();
                    own.extend(read_units(set, &display, text)?);
                    out.extend(self.set(set, &display, text, &own)?);
                }
                out
            }
        };
        for p in &mut parameters {
            p.name = format!("{prefix}{}", p.name);
            p.span = span.clone();
        }
        Ok(parameters)
    }

    /// The values of one parameter set, if the options select it.
    fn set(&mut self, set: Node<'_>, file: &Path, text: &str, units: &Units) -> Result<Vec<Parameter>> {
        let err = |e: &Element, m: String| Error::config(file, Some(line_of(text, e.at)), format!("<{}>: {m}", e.name));
        let name = set.element().get("name").unwrap_or("").to_string();
        let selected = self.options.parameter_set.as_ref().is_none_or(|s| *s == name);
        if !self.sets_seen.contains(&name) {
            self.sets_seen.push(name.clone());
        }
        if !selected {
            return Ok(Vec::new());
        }
        let mut out: Vec<Parameter> = Vec::new();
        for p in set.grandchildren("Parameters", "Parameter") {
            let pe = p.element();
            let pname = pe.get("name").ok_or_else(|| err(pe, "name is missing".into()))?;
            if out.iter().any(|q| q.name == pname) {
                return Err(err(pe, format!("a second value for parameter '{pname}' in parameter set '{name}'")));
            }
            let Some(typed) = p.children().find(|t| is_type(&t.element().name)) else { continue };
            let t = typed.element();
            let raw = t.get("value").ok_or_else(|| err(t, format!("parameter '{pname}' has no value")))?;
            let value = match t.name.as_str() {
                "Real" => raw.trim().parse::<f64>().ok().filter(|x| x.is_finite()).map(toml::Value::Float),
                "Integer" => raw.trim().parse::<i64>().ok().map(toml::Value::Integer),
                "Boolean" => match raw.trim() {
                    "true" | "1" => Some(toml::Value::Boolean(true)),
                    "false" | "0" => Some(toml::Value::Boolean(false)),
                    _ => None,
                },
                "String" => Some(toml::Value::String(raw.to_string())),
                ty => return Err(err(t, format!("parameter '{pname}': {ty} values are not supported"))),
            };
            let value =
                value.ok_or_else(|| err(t, format!("parameter '{pname}': \"{raw}\" is not a valid {}", t.name)))?;
            let unit = t.get("unit").map(str::to_string);
            if let Some(u) = &unit {
                if t.name != "Real" {
                    return Err(err(t, format!("parameter '{pname}': a unit (\"{u}\") on a {} value", t.name)));
                }
                if !units.contains_key(u) {
                    return Err(err(
                        t,
                        format!("parameter '{pname}': unit '{u}' is not defined in <ssd:Units> or <ssv:Units> with an <ssc:BaseUnit>"),
                    ));
                }
            }
            let at = (file.to_path_buf(), line_of(text, t.at));
            out.push(Parameter { name: pname.to_string(), value, unit, at, span: 0..0 });
        }
        Ok(out)
    }

    /// A parameter's value in the unit of the variable it sets (of the FMU at `fmu`, instance
    /// `instance`), converted if the value is given in another unit of the same base units.
    fn in_variable_unit(
        &mut self,
        fmu: &Path,
        instance: &str,
        p: &Parameter,
        units: &Units,
    ) -> Result<Spanned<toml::Value>> {
        let at_line = |m: String| Error::config(&p.at.0, Some(p.at.1), m);
        let (Some(unit), toml::Value::Float(v)) = (&p.unit, &p.value) else {
            return Ok(Spanned::new(p.span.clone(), p.value.clone()));
        };
        if !self.descriptions.contains_key(fmu) {
            let md = Fmu::read_description(fmu).map_err(|e| at_line(format!("instance '{instance}': {e}")))?;
            self.descriptions.insert(fmu.to_path_buf(), md);
        }
        let md = &self.descriptions[fmu];
        let base = p.name.split('[').next().unwrap_or(&p.name);
        let variable_unit = md.variable(&p.name).or_else(|| md.variable(base)).and_then(|(_, v)| v.unit());
        let given = &units[unit];
        let converted = match variable_unit {
            Some(vu) if vu == unit => *v,
            Some(vu) => {
                let Some(target) = units.get(vu) else {
                    return Err(at_line(format!(
                        "parameter '{instance}.{}' is given in {unit}, but its variable is in {vu}, which \
                         <ssd:Units> does not define with an <ssc:BaseUnit> to convert into",
                        p.name
                    )));
                };
                let Some((factor, offset)) = given.conversion_to(target) else {
                    return Err(at_line(format!(
                        "parameter '{instance}.{}' is given in {unit} ({}), but its variable is in {vu} ({})",
                        p.name,
                        given.si(),
                        target.si()
                    )));
                };
                factor * v + offset
            }
            None if given.factor == 1.0 && given.offset == 0.0 => *v,
            None => {
                return Err(at_line(format!(
                    "parameter '{instance}.{}' is given in {unit}, but its variable declares no unit to convert into",
                    p.name
                )))
            }
        };
        Ok(Spanned::new(p.span.clone(), toml::Value::Float(converted)))
    }

    /// A binding of the system: its parameter names say the component (`plant.m`, SSP's dot
    /// notation), and its values take the place of the components' own.
    fn system_binding(&mut self, node: Node<'_>, units: &Units, raw: &mut RawSystem) -> Result<()> {
        for p in self.binding(node, units)? {
            let Some((component, parameter)) =
                p.name.clone().split_once('.').map(|(c, q)| (c.to_string(), q.to_string()))
            else {
                return Err(Error::config(
                    &p.at.0,
                    Some(p.at.1),
                    format!("parameter '{}' of the system names no component (write component.parameter)", p.name),
                ));
            };
            let Some(inst) = raw.instances.get(&component) else {
                return Err(Error::config(
                    &p.at.0,
                    Some(p.at.1),
                    format!("parameter '{}': the system has no component '{component}'", p.name),
                ));
            };
            let fmu = PathBuf::from(inst.get_ref().fmu.get_ref());
            let local = Parameter { name: parameter, ..p };
            let value = self.in_variable_unit(&fmu, &component, &local, units)?;
            raw.instances.get_mut(&component).expect("found").get_mut().start.insert(local.name, value);
        }
        Ok(())
    }

    /// The default experiment: start and stop time, and the annotations we read.
    fn default_experiment(
        &mut self,
        node: Node<'_>,
        master: &mut RawMaster,
        raw: &mut RawSystem,
    ) -> Result<std::ops::Range<usize>> {
        let e = node.element();
        let span = self.span(e, "<ssd:DefaultExperiment>".into());
        master.start = self.number(e, "startTime")?.map(|v| Spanned::new(span.clone(), v));
        master.stop = self.number(e, "stopTime")?.map(|v| Spanned::new(span.clone(), v));
        let annotations: Vec<Node<'_>> = node.grandchildren("Annotations", "Annotation").collect();
        for a in annotations.iter().filter(|a| a.element().get("type") == Some(OSP_ANNOTATION)) {
            for fixed in a.grandchildren("Algorithm", "FixedStepAlgorithm") {
                let fe = fixed.element();
                let span = self.span(fe, "<osp:FixedStepAlgorithm>".into());
                let Some(base) = self.number(fe, "baseStepSize")? else {
                    return Err(self.err(fe, "baseStepSize is missing"));
                };
                master.base_step = Some(Spanned::new(span.clone(), base));
                // The OSP fixed-step algorithm is libcosim's, which "jacobi" is.
                master.algorithm = Some(Spanned::new(span, "jacobi".to_string()));
            }
        }
        // Ours last: its algorithm replaces the one the OSP annotation implies.
        for a in annotations.iter().filter(|a| a.element().get("type") == Some(QUADFMI_ANNOTATION)) {
            for m in a.children_named("Master") {
                self.quadfmi_master(m, master, raw)?;
            }
        }
        Ok(span)
    }

    /// Our annotation's `quadfmi:Master`: the master settings SSP has no place for, the
    /// recorded variables and the limits.
    fn quadfmi_master(&mut self, node: Node<'_>, master: &mut RawMaster, raw: &mut RawSystem) -> Result<()> {
        let e = node.element();
        let span = self.span(e, "<quadfmi:Master>".into());
        if let Some(a) = e.get("algorithm") {
            master.algorithm = Some(Spanned::new(span.clone(), a.to_string()));
        }
        if let Some(r) = self.number(e, "recordInterval")? {
            master.record_interval = Some(Spanned::new(span.clone(), r));
        }
        if let Some(x) = self.number(e, "tolerance")? {
            master.tolerance = Some(Spanned::new(span, x));
        }
        for record in node.children_named("Record") {
            raw.record.get_or_insert_with(Vec::new);
            for v in record.children_named("Variable") {
                let ve = v.element();
                let name = ve.get("name").ok_or_else(|| self.err(ve, "name is missing"))?.to_string();
                let span = self.span(ve, format!("<quadfmi:Variable name=\"{name}\">"));
                raw.record.get_or_insert_with(Vec::new).push(Spanned::new(span, name));
            }
        }
        for limit in node.children_named("Limit") {
            let le = limit.element();
            let name = le.get("name").ok_or_else(|| self.err(le, "name is missing"))?.to_string();
            let min = self.number(le, "min")?.unwrap_or(f64::NEG_INFINITY);
            let max = self.number(le, "max")?.unwrap_or(f64::INFINITY);
            let span = self.span(le, format!("<quadfmi:Limit name=\"{name}\">"));
            let range = toml::Value::Array(vec![toml::Value::Float(min), toml::Value::Float(max)]);
            raw.limits.insert(name, Spanned::new(span, range));
        }
        Ok(())
    }

    /// The units of the SSD's `ssd:Units` that have an `ssc:BaseUnit`, by name.
    fn units(&self, root: Node<'_>) -> Result<Units> {
        read_units(root, &self.display, self.text)
    }

    /// A connection between two component connectors, with its transform if it has one.
    fn connection(
        &mut self,
        node: Node<'_>,
        connectors: &BTreeMap<(String, String), Connector>,
        units: &Units,
    ) -> Result<Spanned<RawConnection>> {
        let e = node.element();
        let get = |key: &str| e.get(key).ok_or_else(|| self.err(e, format!("{key} is missing")));
        let (Some(from_el), Some(to_el)) = (e.get("startElement"), e.get("endElement")) else {
            return Err(self.err(e, "connections to the system's own connectors are not supported"));
        };
        let (from_c, to_c) = (get("startConnector")?, get("endConnector")?);
        let (from, to) = (format!("{from_el}.{from_c}"), format!("{to_el}.{to_c}"));
        let unit = |el: &str, c: &str| connectors.get(&(el.to_string(), c.to_string())).and_then(|c| c.unit.clone());
        let (from_unit, to_unit) = (unit(from_el, from_c), unit(to_el, to_c));
        // (factor, offset, the element giving them)
        let mut transform: Option<(f64, f64, &Element)> = None;
        for x in node.children().map(|x| x.element()) {
            let is_transformation = x.name.ends_with("Transformation") || x.name == "UnitConversion";
            if let (true, Some((_, _, first))) = (is_transformation, transform) {
                return Err(self.err(
                    x,
                    format!(
                        "connection {from} -> {to}: a second transformation after <{}> (a connection has one)",
                        first.name
                    ),
                ));
            }
            let this = match x.name.as_str() {
                "LinearTransformation" => {
                    let factor = self.number(x, "factor")?.unwrap_or(1.0);
                    let offset = self.number(x, "offset")?.unwrap_or(0.0);
                    (factor, offset)
                }
                "UnitConversion" => self.conversion(x, &from, &to, &from_unit, &to_unit, units)?,
                "BooleanMappingTransformation"
                | "IntegerMappingTransformation"
                | "EnumerationMappingTransformation" => {
                    return Err(self.err(
                        x,
                        format!(
                            "connection {from} -> {to}: mapping transformations are not supported \
                             (only ssc:LinearTransformation and ssc:UnitConversion are)"
                        ),
                    ))
                }
                _ => continue,
            };
            transform = Some((this.0, this.1, x));
        }
        if let (Some(a), Some(b), None) = (&from_unit, &to_unit, &transform) {
            if a != b {
                return Err(self.err(e, format!("unit mismatch: '{from}' is in {a} but '{to}' is in {b}")));
            }
        }
        let span = self.span(e, format!("<ssd:Connection {from} -> {to}>"));
        let (factor, offset) = match transform {
            None => (None, None),
            Some((factor, offset, x)) => {
                // The builder's errors about the transform name the transform's line.
                let at = self.span(x, format!("<ssd:Connection {from} -> {to}>"));
                (Some(Spanned::new(at.clone(), factor)), Some(Spanned::new(at, offset)))
            }
        };
        let c = RawConnection {
            from: Spanned::new(span.clone(), from),
            to: Spanned::new(span.clone(), to),
            factor,
            offset,
        };
        Ok(Spanned::new(span, c))
    }

    /// The (factor, offset) of a unit conversion from the unit of connection `from`'s connector
    /// into that of `to`'s, both defined in `ssd:Units` with the same base unit exponents.
    fn conversion(
        &self,
        x: &Element,
        from: &str,
        to: &str,
        from_unit: &Option<String>,
        to_unit: &Option<String>,
        units: &Units,
    ) -> Result<(f64, f64)> {
        let what = format!("connection {from} -> {to}: unit conversion");
        let undefined =
            |u: &str| self.err(x, format!("{what}: unit '{u}' is not defined in <ssd:Units> with an <ssc:BaseUnit>"));
        if let Some(u) = x.get("unit") {
            if !units.contains_key(u) {
                return Err(undefined(u));
            }
        }
        let (Some(a), Some(b)) = (from_unit, to_unit) else {
            return Err(self.err(x, format!("{what}: both connectors need a unit")));
        };
        let (ua, ub) = (units.get(a).ok_or_else(|| undefined(a))?, units.get(b).ok_or_else(|| undefined(b))?);
        ua.conversion_to(ub).ok_or_else(|| {
            self.err(x, format!("{what}: '{a}' and '{b}' have different base units ({} and {})", ua.si(), ub.si()))
        })
    }
}

/// The units of the `Units` child of `node` that have an `ssc:BaseUnit`, by name.
fn read_units(node: Node<'_>, file: &Path, text: &str) -> Result<Units> {
    let err = |e: &Element, m: String| Error::config(file, Some(line_of(text, e.at)), format!("<{}>: {m}", e.name));
    let mut units = Units::new();
    for u in node.grandchildren("Units", "Unit") {
        let ue = u.element();
        let name = ue.get("name").ok_or_else(|| err(ue, "name is missing".into()))?.to_string();
        // A unit without a base unit cannot be converted: as if it were not defined.
        let Some(b) = u.children_named("BaseUnit").next().map(|b| b.element()) else { continue };
        let mut exponents = [0i64; 8];
        for (x, key) in exponents.iter_mut().zip(BASE_UNITS) {
            if let Some(v) = b.get(key) {
                *x = v.trim().parse().map_err(|_| err(b, format!("unit '{name}': {key}=\"{v}\" is not an integer")))?;
            }
        }
        let factor = number(b, "factor").map_err(|m| err(b, m))?.unwrap_or(1.0);
        let offset = number(b, "offset").map_err(|m| err(b, m))?.unwrap_or(0.0);
        if factor == 0.0 {
            return Err(err(b, format!("unit '{name}': factor 0 converts nothing")));
        }
        if units.insert(name.clone(), BaseUnit { exponents, factor, offset }).is_some() {
            return Err(err(ue, format!("a second unit named '{name}'")));
        }
    }
    Ok(units)
}

fn number(e: &Element, key: &str) -> std::result::Result<Option<f64>, String> {
    match e.get(key) {
        None => Ok(None),
        Some(v) => match v.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(format!("{key}=\"{v}\" is not a number")),
        },
    }
}

/// The values of the SSV parameter file `file` (shown as `shown`) for instance `instance` of
/// the FMU at `fmu`: every parameter set in it, in the units of the FMU's variables (converted
/// as an SSD's are, through the file's own `ssv:Units`), each spanned `span` (the place that
/// names the file).
pub(crate) fn parameter_file(
    file: &Path,
    shown: &Path,
    fmu: &Path,
    instance: &str,
    span: std::ops::Range<usize>,
) -> Result<Vec<(String, Spanned<toml::Value>)>> {
    let text = std::fs::read_to_string(file).map_err(|e| Error::io(shown, "cannot read parameter file", e))?;
    refuse_nul(shown, &text)?;
    let tree = Tree::parse(shown, &text, is_ours)?;
    let set = tree.root();
    if set.element().name != "ParameterSet" {
        return Err(Error::config(
            shown,
            Some(line_of(&text, set.element().at)),
            format!("<{}>: the root element of an SSV must be <ssv:ParameterSet>", set.element().name),
        ));
    }
    let units = read_units(set, shown, &text)?;
    let dir = file.parent().map(Path::to_path_buf).unwrap_or_default();
    let options = SspOptions::default();
    let mut reader = Reader::new(shown.to_path_buf(), &text, dir.clone(), dir, false, &options);
    let mut out = Vec::new();
    for p in reader.set(set, shown, &text, &units)? {
        let value = reader.in_variable_unit(fmu, instance, &p, &units)?;
        out.push((p.name, Spanned::new(span.clone(), value.into_inner())));
    }
    Ok(out)
}

/// Refuses a file holding a NUL byte (XML 1.0 allows none), naming its line.
fn refuse_nul(file: &Path, text: &str) -> Result<()> {
    match text.find('\0') {
        Some(at) => Err(Error::config(file, Some(line_of(text, at)), "a NUL byte (XML allows none)")),
        None => Ok(()),
    }
}

/// The typed children of connectors and parameters.
fn is_type(name: &str) -> bool {
    matches!(name, "Real" | "Integer" | "Boolean" | "String" | "Enumeration" | "Binary")
}

/// `s` with its `%XX` escapes decoded, if they are valid and give UTF-8.
fn percent_decoded(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_escapes_are_decoded_and_bad_ones_refused() {
        assert_eq!(percent_decoded("resources/my%20ref.fmu").as_deref(), Some("resources/my ref.fmu"));
        assert_eq!(percent_decoded("a%C3%A9.fmu").as_deref(), Some("aé.fmu"));
        assert_eq!(percent_decoded("plain.fmu").as_deref(), Some("plain.fmu"));
        assert_eq!(percent_decoded("bad%2"), None);
        assert_eq!(percent_decoded("bad%zz.fmu"), None);
        assert_eq!(percent_decoded("%ff"), None);
    }
}
