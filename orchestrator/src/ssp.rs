//! SSP 1.0 (and 2.0, which keeps its namespaces) system structure files: an `.ssp` archive, a
//! folder holding `SystemStructure.ssd`, or a bare `.ssd`. The SSD is read into the same
//! description as a TOML system file, so that [`crate::System`] validates and builds both alike;
//! see `orchestrator/docs/system-file.md` for what is read and what is refused. Every error
//! names the file, the element and its line.
//!
//! Namespace prefixes are not resolved: elements are recognised by their local names, so that a
//! file using a prefix it does not declare (as OSP files do with `osp:`) stays readable.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

use quick_xml::events::{BytesStart, Event};
use quick_xml::XmlVersion;
use toml::Spanned;

use crate::error::{Error, Result};
use crate::import::extract::{extract, DEFAULT_SIZE_LIMIT};
use crate::import::temp_dir::TempDir;
use crate::system::{RawConnection, RawInstance, RawMaster, RawSystem};

mod export;
pub use export::{ExportSummary, OSP_ANNOTATION, QUADFMI_ANNOTATION, QUADFMI_NAMESPACE};

/// Choices for reading an SSP.
#[derive(Clone, Debug, Default)]
pub struct SspOptions {
    /// The SSD to read in an archive or folder (default: `SystemStructure.ssd`, else the only one).
    pub ssd: Option<String>,
    /// Apply only the parameter sets (`ssv:ParameterSet name=...`) of this name (default: all).
    pub parameter_set: Option<String>,
}

/// Whether `path` is read as SSP: an `.ssp` or `.ssd` file, or a folder.
pub fn is_ssp(path: &Path) -> bool {
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
    matches!(ext.as_deref(), Some("ssp" | "ssd")) || path.is_dir()
}

/// An SSD read into a system description.
pub(crate) struct Ssd {
    /// The name errors give the SSD: its path, inside the archive as `archive.ssp/name.ssd`.
    pub display: PathBuf,
    pub text: String,
    pub raw: RawSystem,
    /// The element each recorded span starts, by offset, for error messages.
    pub elements: BTreeMap<usize, String>,
    /// The unpacked archive, kept as long as the system.
    pub unpacked: Option<TempDir>,
}

const DEFAULT_SSD: &str = "SystemStructure.ssd";

/// Reads the SSD of `path` (archive, folder or `.ssd`).
pub(crate) fn read(path: &Path, options: &SspOptions) -> Result<Ssd> {
    let plain = |message: String| Error::config(path, None, message);
    let is_ssd = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("ssd"));
    let (unpacked, root) = if path.is_dir() {
        (None, path.to_path_buf())
    } else if is_ssd {
        if options.ssd.is_some() {
            return Err(plain("--ssd chooses an SSD in an archive or folder, but this is an SSD".into()));
        }
        (None, path.parent().map(Path::to_path_buf).unwrap_or_default())
    } else {
        let dir = extract(path, DEFAULT_SIZE_LIMIT)?;
        let root = dir.path().to_path_buf();
        (Some(dir), root)
    };
    let ssd_path = if is_ssd {
        path.to_path_buf()
    } else {
        let ssds: Vec<String> = std::fs::read_dir(&root)
            .map_err(|e| Error::io(path, "cannot list", e))?
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.to_ascii_lowercase().ends_with(".ssd"))
            .collect();
        let name = match &options.ssd {
            Some(name) => {
                let with_ext =
                    if name.to_ascii_lowercase().ends_with(".ssd") { name.clone() } else { format!("{name}.ssd") };
                if !ssds.contains(&with_ext) {
                    return Err(plain(format!("no SSD '{with_ext}' here; there are: {}", list(&ssds))));
                }
                with_ext
            }
            None if ssds.iter().any(|n| n == DEFAULT_SSD) => DEFAULT_SSD.to_string(),
            None if ssds.len() == 1 => ssds[0].clone(),
            None if ssds.is_empty() => return Err(plain(format!("no {DEFAULT_SSD} (no .ssd file at all)"))),
            None => return Err(plain(format!("no {DEFAULT_SSD}; choose one with --ssd: {}", list(&ssds)))),
        };
        root.join(name)
    };
    let display = match &unpacked {
        Some(_) => path.join(ssd_path.file_name().unwrap_or_default()),
        None => ssd_path.clone(),
    };
    let text = std::fs::read_to_string(&ssd_path).map_err(|e| Error::io(&display, "cannot read SSD", e))?;
    let mut reader = Reader {
        display: display.clone(),
        text: &text,
        dir: ssd_path.parent().map(Path::to_path_buf).unwrap_or_default(),
        root: root.clone(),
        archive: unpacked.is_some(),
        options,
        elements: BTreeMap::new(),
        sets_seen: Vec::new(),
    };
    let raw = reader.run()?;
    if let Some(set) = &options.parameter_set {
        if !reader.sets_seen.contains(set) {
            return Err(Error::config(
                &display,
                None,
                format!("no parameter set named '{set}'; there are: {}", list(&reader.sets_seen)),
            ));
        }
    }
    let elements = reader.elements;
    Ok(Ssd { display, text, raw, elements, unpacked })
}

fn list(names: &[String]) -> String {
    if names.is_empty() {
        return "none".into();
    }
    names.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(", ")
}

pub(crate) fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())].iter().filter(|&&b| b == b'\n').count() + 1
}

/// One XML element start, with its local name, attributes and byte offset.
struct Tag {
    name: String,
    attrs: Vec<(String, String)>,
    at: usize,
}

impl Tag {
    fn get(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }
}

/// Reads the elements of `text` as a flat list of (depth, tag) in document order; errors name
/// `file` and the line.
fn tags(file: &Path, text: &str) -> Result<Vec<(usize, Tag)>> {
    let mut reader = quick_xml::Reader::from_str(text);
    let mut out = Vec::new();
    let mut depth = 0usize;
    loop {
        let at = reader.buffer_position() as usize;
        let event = reader.read_event().map_err(|e| {
            let line = line_of(text, reader.error_position() as usize);
            Error::config(file, Some(line), format!("malformed XML: {e}"))
        })?;
        let (start, open) = match &event {
            Event::Start(e) => (e, true),
            Event::Empty(e) => (e, false),
            Event::End(_) => {
                depth = depth.saturating_sub(1);
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        out.push((depth, tag(file, text, start, at)?));
        if open {
            depth += 1;
        }
    }
    Ok(out)
}

fn tag(file: &Path, text: &str, e: &BytesStart<'_>, at: usize) -> Result<Tag> {
    let name = e.local_name().into_inner().to_string();
    let mut attrs = Vec::new();
    for a in e.attributes().with_checks(false) {
        let bad =
            |m: String| Error::config(file, Some(line_of(text, at)), format!("<{name}>: malformed attribute: {m}"));
        let a = a.map_err(|err| bad(err.to_string()))?;
        let value: Cow<'_, str> = a.normalized_value(XmlVersion::Implicit1_0).map_err(|err| bad(err.to_string()))?;
        attrs.push((a.key.local_name().into_inner().to_string(), value.into_owned()));
    }
    Ok(Tag { name, attrs, at })
}

struct Reader<'a> {
    display: PathBuf,
    text: &'a str,
    /// The SSD's folder, which sources are relative to.
    dir: PathBuf,
    /// The archive's or folder's root.
    root: PathBuf,
    archive: bool,
    options: &'a SspOptions,
    elements: BTreeMap<usize, String>,
    /// The names of the parameter sets met, in order.
    sets_seen: Vec<String>,
}

/// A parameter value read from a parameter set: the parameter name and the value.
type Parameter = (String, toml::Value);

impl Reader<'_> {
    fn err(&self, t: &Tag, message: impl std::fmt::Display) -> Error {
        Error::config(&self.display, Some(line_of(self.text, t.at)), format!("<{}>: {message}", t.name))
    }

    /// The span of `t` (its start offset), noting the element for later messages.
    fn span(&mut self, t: &Tag, what: String) -> std::ops::Range<usize> {
        self.elements.insert(t.at, what);
        t.at..t.at + 1
    }

    fn number(&self, t: &Tag, key: &str) -> Result<Option<f64>> {
        match t.get(key) {
            None => Ok(None),
            Some(v) => match v.trim().parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(Some(x)),
                _ => Err(self.err(t, format!("{key}=\"{v}\" is not a number"))),
            },
        }
    }

    fn run(&mut self) -> Result<RawSystem> {
        let all = tags(&self.display, self.text)?;
        let Some((_, root)) = all.first() else {
            return Err(Error::config(&self.display, None, "no XML element in the file"));
        };
        if root.name != "SystemStructureDescription" {
            return Err(self.err(root, "the root element of an SSD must be <ssd:SystemStructureDescription>"));
        }
        let version = root.get("version").unwrap_or("");
        if !(version.starts_with("1.") || version.starts_with("2.")) {
            return Err(self.err(root, format!("version \"{version}\": only SSP 1.x and 2.x are read")));
        }
        let mut raw = RawSystem::default();
        let mut master = RawMaster::default();
        let mut master_span = None;
        let mut systems = 0;
        // Connector declarations: (component, connector) -> (type, unit).
        let mut connectors: BTreeMap<(String, String), (String, Option<String>)> = BTreeMap::new();
        let units = self.units(&all)?;
        let mut i = 1;
        while i < all.len() {
            let (depth, t) = &all[i];
            let end = subtree_end(&all, i);
            match (t.name.as_str(), *depth) {
                ("System", 1) => {
                    systems += 1;
                    if systems > 1 {
                        return Err(self.err(t, "an SSD has one system"));
                    }
                }
                ("System", _) => return Err(self.err(t, "nested systems are not supported")),
                ("Component", _) => {
                    let (name, inst) = self.component(&all[i..end], &mut connectors)?;
                    let span = self.span(t, format!("<ssd:Component name=\"{name}\">"));
                    if raw.instances.insert(name.clone(), Spanned::new(span, inst)).is_some() {
                        return Err(self.err(t, format!("a second component named '{name}'")));
                    }
                    i = end;
                    continue;
                }
                ("SignalDictionary" | "SignalDictionaryReference", _) => {
                    return Err(self.err(t, "signal dictionaries are not supported"))
                }
                ("Connection", _) => {
                    let c = self.connection(&all[i..end], &connectors, &units)?;
                    raw.connection.push(c);
                    i = end;
                    continue;
                }
                ("DefaultExperiment", 1) => {
                    let span = self.span(t, "<ssd:DefaultExperiment>".into());
                    master_span = Some(span.clone());
                    master.start = self.number(t, "startTime")?.map(|v| Spanned::new(span.clone(), v));
                    master.stop = self.number(t, "stopTime")?.map(|v| Spanned::new(span.clone(), v));
                    let mut ours = None;
                    for (k, (_, a)) in all.iter().enumerate().take(end).skip(i + 1) {
                        if a.name == "Annotation" && a.get("type") == Some(QUADFMI_ANNOTATION) {
                            ours = Some(k);
                        }
                        if a.name == "FixedStepAlgorithm" {
                            let span = self.span(a, "<osp:FixedStepAlgorithm>".into());
                            let Some(base) = self.number(a, "baseStepSize")? else {
                                return Err(self.err(a, "baseStepSize is missing"));
                            };
                            master.base_step = Some(Spanned::new(span.clone(), base));
                            // The OSP fixed-step algorithm is libcosim's, which "jacobi" is.
                            master.algorithm = Some(Spanned::new(span, "jacobi".to_string()));
                        }
                    }
                    // Ours last: its algorithm replaces the one the OSP annotation implies.
                    if let Some(k) = ours {
                        self.quadfmi_annotation(&all[k..subtree_end(&all, k)], &mut master, &mut raw)?;
                    }
                    i = end;
                    continue;
                }
                _ => {}
            }
            i += 1;
        }
        // libcosim steps a component without a step size hint at the base step.
        if let Some(base) = &master.base_step {
            for inst in raw.instances.values_mut() {
                let inst = inst.get_mut();
                inst.period.get_or_insert_with(|| base.clone());
            }
        }
        if systems == 0 {
            return Err(self.err(root, "no <ssd:System>"));
        }
        // Without a stop time, a run needs one from its options (`--stop`).
        if let Some(span) = master_span {
            raw.master = Some(Spanned::new(span, master));
        }
        Ok(raw)
    }

    /// Our annotation of the default experiment ([`QUADFMI_ANNOTATION`]): the master settings SSP
    /// has no place for, the recorded variables and the limits.
    fn quadfmi_annotation(&mut self, tags: &[(usize, Tag)], master: &mut RawMaster, raw: &mut RawSystem) -> Result<()> {
        for (_, t) in &tags[1..] {
            match t.name.as_str() {
                "Master" => {
                    let span = self.span(t, "<quadfmi:Master>".into());
                    if let Some(a) = t.get("algorithm") {
                        master.algorithm = Some(Spanned::new(span.clone(), a.to_string()));
                    }
                    if let Some(r) = self.number(t, "recordInterval")? {
                        master.record_interval = Some(Spanned::new(span.clone(), r));
                    }
                    if let Some(x) = self.number(t, "tolerance")? {
                        master.tolerance = Some(Spanned::new(span, x));
                    }
                }
                "Record" => {
                    raw.record.get_or_insert_with(Vec::new);
                }
                "Variable" => {
                    let name = t.get("name").ok_or_else(|| self.err(t, "name is missing"))?.to_string();
                    let span = self.span(t, format!("<quadfmi:Variable name=\"{name}\">"));
                    raw.record.get_or_insert_with(Vec::new).push(Spanned::new(span, name));
                }
                "Limit" => {
                    let name = t.get("name").ok_or_else(|| self.err(t, "name is missing"))?.to_string();
                    let min = self.number(t, "min")?.unwrap_or(f64::NEG_INFINITY);
                    let max = self.number(t, "max")?.unwrap_or(f64::INFINITY);
                    let span = self.span(t, format!("<quadfmi:Limit name=\"{name}\">"));
                    let range = toml::Value::Array(vec![toml::Value::Float(min), toml::Value::Float(max)]);
                    raw.limits.insert(name, Spanned::new(span, range));
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// A component: its FMU, connectors, step size hint and parameter values.
    fn component(
        &mut self,
        tags: &[(usize, Tag)],
        connectors: &mut BTreeMap<(String, String), (String, Option<String>)>,
    ) -> Result<(String, RawInstance)> {
        let t = &tags[0].1;
        let name = t.get("name").ok_or_else(|| self.err(t, "name is missing"))?.to_string();
        let kind = t.get("type").unwrap_or("application/x-fmu-sharedlibrary");
        if kind != "application/x-fmu-sharedlibrary" {
            return Err(self.err(t, format!("component '{name}' has type \"{kind}\": only FMUs are supported")));
        }
        let source = t.get("source").ok_or_else(|| self.err(t, format!("component '{name}' has no source")))?;
        let fmu = self.resolve_source(t, source)?;
        let span = t.at..t.at + 1;
        let mut inst = RawInstance {
            fmu: Spanned::new(span, fmu.to_string_lossy().into_owned()),
            period: None,
            start: BTreeMap::new(),
        };
        let mut k = 1;
        while k < tags.len() {
            let (_, c) = &tags[k];
            let end = subtree_end(tags, k);
            match c.name.as_str() {
                "Connector" => {
                    let cname = c.get("name").ok_or_else(|| self.err(c, "name is missing"))?.to_string();
                    let (ty, unit) = tags[k + 1..end]
                        .iter()
                        .find(|(_, x)| is_type(&x.name))
                        .map(|(_, x)| (x.name.clone(), x.get("unit").map(str::to_string)))
                        .unwrap_or_default();
                    connectors.insert((name.clone(), cname), (ty, unit));
                    k = end;
                    continue;
                }
                "ParameterBinding" => {
                    self.binding(&tags[k..end], &mut inst)?;
                    k = end;
                    continue;
                }
                "ParameterMapping" => return Err(self.err(c, "parameter mappings are not supported")),
                "StepSizeHint" => {
                    let what = format!("<osp:StepSizeHint> of component '{name}'");
                    let span = self.span(c, what);
                    let Some(v) = self.number(c, "value")? else { return Err(self.err(c, "value is missing")) };
                    inst.period = Some(Spanned::new(span, v));
                }
                _ => {}
            }
            k += 1;
        }
        Ok((name, inst))
    }

    /// The FMU file a component's source names: relative to the SSD, else at the archive's root;
    /// in an archive, never outside it.
    fn resolve_source(&self, t: &Tag, source: &str) -> Result<PathBuf> {
        let relative = source.strip_prefix("file:").unwrap_or(source);
        if relative.contains("://") {
            return Err(self.err(t, format!("source \"{source}\": only files in the SSP are supported")));
        }
        let escapes = Path::new(relative).components().any(|c| matches!(c, Component::ParentDir | Component::RootDir));
        if self.archive && escapes {
            return Err(self.err(t, format!("source \"{source}\" leaves the archive")));
        }
        let candidates = [self.dir.join(relative), self.root.join(Path::new(relative).file_name().unwrap_or_default())];
        candidates
            .into_iter()
            .find(|p| p.is_file())
            .ok_or_else(|| self.err(t, format!("FMU \"{source}\" not found (relative to the SSD or at the root)")))
    }

    /// A parameter binding: inline values or an `.ssv` file, with its prefix.
    fn binding(&mut self, tags: &[(usize, Tag)], inst: &mut RawInstance) -> Result<()> {
        let t = &tags[0].1;
        let prefix = t.get("prefix").unwrap_or("").to_string();
        if tags.iter().any(|(_, x)| x.name == "ParameterMapping") {
            let m = &tags.iter().find(|(_, x)| x.name == "ParameterMapping").expect("found").1;
            return Err(self.err(m, "parameter mappings are not supported"));
        }
        let (sets, span) = match t.get("source") {
            Some(source) => {
                let kind = t.get("type").unwrap_or("application/x-ssp-parameter-set");
                if kind != "application/x-ssp-parameter-set" {
                    return Err(self.err(t, format!("parameter source of type \"{kind}\" is not supported")));
                }
                let relative = Path::new(source);
                if self.archive && relative.components().any(|c| matches!(c, Component::ParentDir | Component::RootDir))
                {
                    return Err(self.err(t, format!("source \"{source}\" leaves the archive")));
                }
                let file = self.dir.join(relative);
                let text = std::fs::read_to_string(&file)
                    .map_err(|e| self.err(t, format!("cannot read \"{source}\": {e}")))?;
                let shown = self.display.with_file_name(source);
                let ssv = tags_of_ssv(&shown, &text)?;
                let span = self.span(t, format!("<ssd:ParameterBinding source=\"{source}\">"));
                (self.sets(&shown, &text, &ssv)?, span)
            }
            None => {
                let span = self.span(t, "<ssd:ParameterBinding>".into());
                let display = self.display.clone();
                let text = self.text;
                (self.sets(&display, text, &tags[1..])?, span)
            }
        };
        for (name, value) in sets {
            inst.start.insert(format!("{prefix}{name}"), Spanned::new(span.clone(), value));
        }
        Ok(())
    }

    /// The values of the parameter sets in `tags` that the options select.
    fn sets(&mut self, file: &Path, text: &str, tags: &[(usize, Tag)]) -> Result<Vec<Parameter>> {
        let err = |t: &Tag, m: String| Error::config(file, Some(line_of(text, t.at)), format!("<{}>: {m}", t.name));
        let mut out = Vec::new();
        let mut selected = false;
        let mut parameter: Option<&Tag> = None;
        for (_, t) in tags {
            match t.name.as_str() {
                "ParameterSet" => {
                    let name = t.get("name").unwrap_or("").to_string();
                    selected = self.options.parameter_set.as_ref().is_none_or(|s| *s == name);
                    if !self.sets_seen.contains(&name) {
                        self.sets_seen.push(name);
                    }
                }
                "Parameter" => parameter = Some(t),
                ty if is_type(ty) && selected => {
                    let Some(p) = parameter else { continue };
                    let pname = p.get("name").ok_or_else(|| err(p, "name is missing".into()))?;
                    let raw = t.get("value").ok_or_else(|| err(t, format!("parameter '{pname}' has no value")))?;
                    let value = match ty {
                        "Real" => raw.trim().parse::<f64>().ok().map(toml::Value::Float),
                        "Integer" => raw.trim().parse::<i64>().ok().map(toml::Value::Integer),
                        "Boolean" => match raw.trim() {
                            "true" | "1" => Some(toml::Value::Boolean(true)),
                            "false" | "0" => Some(toml::Value::Boolean(false)),
                            _ => None,
                        },
                        "String" => Some(toml::Value::String(raw.to_string())),
                        _ => return Err(err(t, format!("parameter '{pname}': {ty} values are not supported"))),
                    };
                    let value =
                        value.ok_or_else(|| err(t, format!("parameter '{pname}': \"{raw}\" is not a valid {ty}")))?;
                    out.push((pname.to_string(), value));
                }
                _ => {}
            }
        }
        Ok(out)
    }

    /// The units of `ssd:Units` that have an `ssc:BaseUnit`, by name.
    fn units(&mut self, all: &[(usize, Tag)]) -> Result<BTreeMap<String, BaseUnit>> {
        let mut units = BTreeMap::new();
        for (k, (_, t)) in all.iter().enumerate() {
            if t.name != "Unit" {
                continue;
            }
            let name = t.get("name").ok_or_else(|| self.err(t, "name is missing"))?.to_string();
            let end = subtree_end(all, k);
            // A unit without a base unit cannot be converted: as if it were not defined.
            let Some((_, b)) = all[k + 1..end].iter().find(|(_, x)| x.name == "BaseUnit") else {
                continue;
            };
            let mut exponents = [0i64; 8];
            for (e, key) in exponents.iter_mut().zip(BASE_UNITS) {
                if let Some(v) = b.get(key) {
                    *e = v
                        .trim()
                        .parse()
                        .map_err(|_| self.err(b, format!("unit '{name}': {key}=\"{v}\" is not an integer")))?;
                }
            }
            let factor = self.number(b, "factor")?.unwrap_or(1.0);
            let offset = self.number(b, "offset")?.unwrap_or(0.0);
            if factor == 0.0 {
                return Err(self.err(b, format!("unit '{name}': factor 0 converts nothing")));
            }
            if units.insert(name.clone(), BaseUnit { exponents, factor, offset }).is_some() {
                return Err(self.err(t, format!("a second unit named '{name}'")));
            }
        }
        Ok(units)
    }

    /// A connection between two component connectors, with its transform if it has one.
    fn connection(
        &mut self,
        tags: &[(usize, Tag)],
        connectors: &BTreeMap<(String, String), (String, Option<String>)>,
        units: &BTreeMap<String, BaseUnit>,
    ) -> Result<Spanned<RawConnection>> {
        let t = &tags[0].1;
        let get = |key: &str| t.get(key).ok_or_else(|| self.err(t, format!("{key} is missing")));
        let (Some(from_el), Some(to_el)) = (t.get("startElement"), t.get("endElement")) else {
            return Err(self.err(t, "connections to the system's own connectors are not supported"));
        };
        let (from_c, to_c) = (get("startConnector")?, get("endConnector")?);
        let (from, to) = (format!("{from_el}.{from_c}"), format!("{to_el}.{to_c}"));
        let unit = |el: &str, c: &str| connectors.get(&(el.to_string(), c.to_string())).and_then(|(_, u)| u.clone());
        let (from_unit, to_unit) = (unit(from_el, from_c), unit(to_el, to_c));
        // (factor, offset, the element giving them)
        let mut transform: Option<(f64, f64, &Tag)> = None;
        for (_, x) in &tags[1..] {
            match x.name.as_str() {
                "LinearTransformation" => {
                    let factor = self.number(x, "factor")?.unwrap_or(1.0);
                    let offset = self.number(x, "offset")?.unwrap_or(0.0);
                    transform = Some((factor, offset, x));
                }
                "UnitConversion" => {
                    let (factor, offset) = self.conversion(x, &from, &to, &from_unit, &to_unit, units)?;
                    transform = Some((factor, offset, x));
                }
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
                _ => {}
            }
        }
        if let (Some(a), Some(b), None) = (&from_unit, &to_unit, &transform) {
            if a != b {
                return Err(self.err(t, format!("unit mismatch: '{from}' is in {a} but '{to}' is in {b}")));
            }
        }
        let span = self.span(t, format!("<ssd:Connection {from} -> {to}>"));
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
        x: &Tag,
        from: &str,
        to: &str,
        from_unit: &Option<String>,
        to_unit: &Option<String>,
        units: &BTreeMap<String, BaseUnit>,
    ) -> Result<(f64, f64)> {
        let what = format!("connection {from} -> {to}: unit conversion");
        if let Some(u) = x.get("unit") {
            if !units.contains_key(u) {
                return Err(
                    self.err(x, format!("{what}: unit '{u}' is not defined in <ssd:Units> with an <ssc:BaseUnit>"))
                );
            }
        }
        let (Some(a), Some(b)) = (from_unit, to_unit) else {
            return Err(self.err(x, format!("{what}: both connectors need a unit")));
        };
        let find = |u: &str| {
            units.get(u).ok_or_else(|| {
                self.err(x, format!("{what}: unit '{u}' is not defined in <ssd:Units> with an <ssc:BaseUnit>"))
            })
        };
        let (ua, ub) = (find(a)?, find(b)?);
        if ua.exponents != ub.exponents {
            return Err(
                self.err(x, format!("{what}: '{a}' and '{b}' have different base units ({} and {})", ua.si(), ub.si()))
            );
        }
        // value_SI = factor_a * v + offset_a = factor_b * w + offset_b, solved for w.
        Ok((ua.factor / ub.factor, (ua.offset - ub.offset) / ub.factor))
    }
}

/// The SI base units of `ssc:BaseUnit`, in the order of [`BaseUnit::exponents`].
const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// A unit of `ssd:Units`: value_SI = factor * value + offset, in the SI units of `exponents`.
struct BaseUnit {
    exponents: [i64; 8],
    factor: f64,
    offset: f64,
}

impl BaseUnit {
    /// The SI units, as `m.s-1` (`1` for none).
    fn si(&self) -> String {
        let parts: Vec<String> = BASE_UNITS
            .iter()
            .zip(self.exponents)
            .filter(|(_, e)| *e != 0)
            .map(|(u, e)| if e == 1 { u.to_string() } else { format!("{u}{e}") })
            .collect();
        if parts.is_empty() {
            "1".into()
        } else {
            parts.join(".")
        }
    }
}

fn tags_of_ssv(file: &Path, text: &str) -> Result<Vec<(usize, Tag)>> {
    let all = tags(file, text)?;
    match all.first() {
        Some((_, t)) if t.name == "ParameterSet" => Ok(all),
        Some((_, t)) => Err(Error::config(
            file,
            Some(line_of(text, t.at)),
            format!("<{}>: the root element of an SSV must be <ssv:ParameterSet>", t.name),
        )),
        None => Err(Error::config(file, None, "no XML element in the file")),
    }
}

/// The typed children of connectors and parameters.
fn is_type(name: &str) -> bool {
    matches!(name, "Real" | "Integer" | "Boolean" | "String" | "Enumeration" | "Binary")
}

/// The index after the subtree of `tags[i]`.
fn subtree_end(tags: &[(usize, Tag)], i: usize) -> usize {
    let depth = tags[i].0;
    tags[i + 1..].iter().position(|(d, _)| *d <= depth).map_or(tags.len(), |p| i + 1 + p)
}
