//! Writing a system as an SSP 1.0 archive: the SSD (`SystemStructure.ssd`), the FMUs under
//! `resources/`, each instance's start values as an `.ssv` parameter set beside them, the
//! default experiment with the OSP fixed-step annotation, a step size hint per component, and
//! the master settings SSP has no place for in an annotation of our own ([`QUADFMI_ANNOTATION`]).
//! Reading the archive back gives the same execution: same units, periods, start values,
//! connections (element by element, a connection's factor and offset as an
//! `ssc:LinearTransformation`), recorded columns and master options.
//!
//! Connections and start values are written one connector or parameter per scalar element: an
//! FMI 2.0 structured name `x` becomes `x[1]`, `x[2]`, ... (the FMU's own variables, as other
//! importers need them); an FMI 3.0 array becomes its elements `x[1]`, `x[2]`, ... (which this
//! master reads back; other importers know no array elements).

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

use toml::Spanned;

use super::tree::Tree;
use super::vocabulary::{OSP_ANNOTATION, OSP_NS, QUADFMI_ANNOTATION, QUADFMI_NAMESPACE, SSC_NS, SSD_NS, SSV_NS};
use crate::model::{to_limit, to_values, RawMaster};
use crate::system::System;
use quadfmi_fmi_import::description::{ModelDescription, VarType};
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::variables::{self, Value};
use quadfmi_fmi_types::xml::{document, Element};
use quadfmi_master::algorithm::Algorithm;
use quadfmi_master::execution::Affine;

/// What an export wrote.
#[derive(Clone, Debug, Default)]
pub struct ExportSummary {
    /// The archive's entries, in order.
    pub entries: Vec<String>,
    /// The number of element connections.
    pub connections: usize,
    /// The number of start values written.
    pub start_values: usize,
}

/// A connector of a component: its element name, kind, type and unit.
struct Connector {
    name: String,
    kind: &'static str,
    ty: VarType,
    unit: Option<String>,
}

/// A real as xs:double text that reads back to the same bits.
pub(crate) fn real(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "INF" } else { "-INF" }.into()
    } else {
        format!("{x:?}")
    }
}

/// The SSC element of a connector of type `ty`.
fn ssc_type(ty: VarType) -> &'static str {
    match ty {
        VarType::Int32 => "ssc:Integer",
        VarType::Boolean => "ssc:Boolean",
        VarType::String => "ssc:String",
        VarType::Float64 | VarType::Unsupported(_) => "ssc:Real",
    }
}

/// A start value as an SSV typed element, for a variable of type `ty`.
fn ssv_value(ty: VarType, value: &Value) -> Option<Element> {
    let (kind, text) = match (ty, value) {
        (VarType::Float64, v) => ("ssv:Real", real(v.as_f64()?)),
        (VarType::Int32, v) => ("ssv:Integer", v.as_i32()?.to_string()),
        (VarType::Boolean, Value::Bool(b)) => ("ssv:Boolean", b.to_string()),
        (VarType::String, Value::Str(s)) => ("ssv:String", s.clone()),
        _ => return None,
    };
    Some(Element::new(kind).attr("value", text))
}

/// A file name made of the characters of `name` that are safe in any file system.
fn file_stem(name: &str) -> String {
    let s: String =
        name.chars().map(|c| if c.is_ascii_alphanumeric() || matches!(c, '-' | '_') { c } else { '_' }).collect();
    if s.is_empty() {
        "unit".into()
    } else {
        s
    }
}

/// `wanted`, or `wanted` with `-2`, `-3`, ... before `ext` if `taken` holds it.
fn unique(taken: &[String], stem: &str, ext: &str) -> String {
    let mut name = format!("resources/{stem}{ext}");
    let mut n = 2;
    while taken.contains(&name) {
        name = format!("resources/{stem}-{n}{ext}");
        n += 1;
    }
    name
}

/// The attributes of an `ssc:BaseUnit`, as FMI's `BaseUnit` has them too.
const BASE_UNIT_ATTRIBUTES: [&str; 10] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset"];

/// A unit's `BaseUnit` attributes, as (name, value).
type BaseUnitAttributes = Vec<(&'static str, String)>;

/// The `<BaseUnit>` attributes of each unit the FMU defines, from its modelDescription.xml.
fn unit_definitions(file: &Path, xml: &str) -> BTreeMap<String, BaseUnitAttributes> {
    let Ok(tree) = Tree::parse(file, xml, |_| false) else { return BTreeMap::new() };
    let mut out = BTreeMap::new();
    for unit in tree.root().grandchildren("UnitDefinitions", "Unit") {
        let Some(name) = unit.element().get("name") else { continue };
        let base = unit.children_named("BaseUnit").next().map(|b| {
            let known = BASE_UNIT_ATTRIBUTES.iter().filter_map(|&k| b.element().get(k).map(|v| (k, v.to_string())));
            known.collect()
        });
        out.insert(name.to_string(), base.unwrap_or_default());
    }
    out
}

/// One element connection: output `output` of instance `source` feeds input `input` of `target`.
struct ElementConnection {
    source: String,
    output: String,
    target: String,
    input: String,
    transform: Option<Affine>,
}

/// A start value of one element, to be written as an SSV parameter.
struct StartValue {
    /// (variable, element) in the description, which a later value replaces.
    key: (usize, usize),
    name: String,
    typed: Element,
}

/// What the archive holds, gathered from a system before anything is written.
struct Export<'s> {
    system: &'s System,
    /// The archive's entries so far (FMUs, then SSVs).
    entries: Vec<String>,
    /// Each instance's FMU entry.
    fmu_entry: BTreeMap<String, String>,
    /// (entry, file) of each FMU file.
    fmu_files: Vec<(String, PathBuf)>,
    connectors: BTreeMap<String, Vec<Connector>>,
    connections: Vec<ElementConnection>,
    /// Each instance's SSV: (entry, document).
    ssv: BTreeMap<String, (String, String)>,
    start_values: usize,
    units: BTreeMap<String, BaseUnitAttributes>,
}

impl System {
    /// Writes this system as an SSP 1.0 archive at `out` (see `system/docs/system-file.md`). CSV
    /// signal sources are refused: SSP has no place for them. An output that is an input of
    /// the system, a folder or not a regular file is refused before anything is written.
    pub fn export_ssp(&self, out: &Path) -> Result<ExportSummary> {
        if let Some((name, signal)) = self.raw.signals.iter().next() {
            let line = super::line_of(self.text(), signal.span().start);
            return Err(Error::config(
                self.path(),
                Some(line),
                format!(
                    "signal '{name}': CSV signal sources cannot be written to SSP (SSP has no place for them); \
                     package the signal as an FMU or remove it"
                ),
            ));
        }
        let mut inputs: Vec<PathBuf> = self.path().ancestors().filter(|p| p.is_file()).map(Path::to_path_buf).collect();
        inputs.extend(self.fmus().values().map(|f| f.source().to_path_buf()));
        check_output(out, &inputs)?;
        let export = Export::gather(self)?;
        let ssd = export.ssd()?;
        let entries = write_archive(out, &ssd, &export.fmu_files, &export.ssv)?;
        Ok(ExportSummary { entries, connections: export.connections.len(), start_values: export.start_values })
    }
}

impl<'s> Export<'s> {
    fn gather(system: &'s System) -> Result<Export<'s>> {
        let mut export = Export {
            system,
            entries: Vec::new(),
            fmu_entry: BTreeMap::new(),
            fmu_files: Vec::new(),
            connectors: BTreeMap::new(),
            connections: Vec::new(),
            ssv: BTreeMap::new(),
            start_values: 0,
            units: BTreeMap::new(),
        };
        export.fmu_entries();
        export.element_connections()?;
        export.start_values()?;
        export.connector_units();
        Ok(export)
    }

    fn error(&self, message: String) -> Error {
        Error::config(self.system.path(), None, message)
    }

    fn description(&self, inst: &str) -> Result<&'s ModelDescription> {
        let system: &'s System = self.system;
        system.fmus().get(inst).map(|f| f.description()).ok_or_else(|| self.error(format!("unknown instance '{inst}'")))
    }

    /// The instance and the scalar elements that `path` (`instance.variable`) names.
    fn resolve(&self, path: &str) -> Result<(String, Vec<variables::ElementRef>)> {
        let (inst, var) = path.split_once('.').ok_or_else(|| self.error(format!("bad name '{path}'")))?;
        let elements = variables::resolve(self.description(inst)?, var)
            .map_err(|m| self.error(format!("{m} in instance '{inst}'")))?;
        Ok((inst.to_string(), elements))
    }

    /// The FMU files, one entry per archive (instances sharing an FMU share its entry).
    fn fmu_entries(&mut self) {
        let mut by_file: BTreeMap<PathBuf, String> = BTreeMap::new();
        for (name, fmu) in self.system.fmus() {
            let source = fmu.source().to_path_buf();
            let key = source.canonicalize().unwrap_or_else(|_| source.clone());
            let entry = match by_file.get(&key) {
                Some(e) => e.clone(),
                None => {
                    let stem = source.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
                    let entry = unique(&self.entries, &file_stem(&stem), ".fmu");
                    self.entries.push(entry.clone());
                    self.fmu_files.push((entry.clone(), source.clone()));
                    by_file.insert(key, entry.clone());
                    entry
                }
            };
            self.fmu_entry.insert(name.clone(), entry);
        }
    }

    /// Connections element by element, in the order the builder makes them, and the
    /// connectors they join.
    fn element_connections(&mut self) -> Result<()> {
        let raw = &self.system.raw;
        let pairs = raw.connections.iter().filter_map(|c| match c.get_ref().as_slice() {
            [from, to] => Some((from.get_ref().clone(), to.get_ref().clone(), None)),
            _ => None,
        });
        let tables = raw.connection.iter().map(|c| {
            let c = c.get_ref();
            (c.from.get_ref().clone(), c.to.get_ref().clone(), c.transform().filter(|a| !a.is_identity()))
        });
        for (from, to, transform) in pairs.chain(tables).collect::<Vec<_>>() {
            let (source, outputs) = self.resolve(&from)?;
            let (target, inputs) = self.resolve(&to)?;
            for (o, i) in outputs.iter().zip(&inputs) {
                for (inst, e, kind) in [(&source, o, "output"), (&target, i, "input")] {
                    let var = &self.description(inst)?.variables[e.var];
                    let list = self.connectors.entry(inst.clone()).or_default();
                    if !list.iter().any(|c| c.name == e.name) {
                        let unit = var.unit().map(str::to_string);
                        list.push(Connector { name: e.name.clone(), kind, ty: var.ty, unit });
                    }
                }
                self.connections.push(ElementConnection {
                    source: source.clone(),
                    output: o.name.clone(),
                    target: target.clone(),
                    input: i.name.clone(),
                    transform,
                });
            }
        }
        Ok(())
    }

    /// Start values element by element, one SSV per instance that has any; a later value for
    /// an element replaces an earlier one.
    fn start_values(&mut self) -> Result<()> {
        for (name, inst) in &self.system.raw.instances {
            let md = self.description(name)?;
            let mut values: Vec<StartValue> = Vec::new();
            for (var, value) in &inst.get_ref().start {
                let mut list = Vec::new();
                to_values(value.get_ref(), &mut list)
                    .map_err(|m| self.error(format!("start value of '{name}.{var}': {m}")))?;
                let (_, elements) = self.resolve(&format!("{name}.{var}"))?;
                for (e, v) in elements.iter().zip(&list) {
                    let ty = md.variables[e.var].ty;
                    let typed = ssv_value(ty, v).ok_or_else(|| {
                        self.error(format!(
                            "start value of '{name}.{}': {} cannot be written for a {ty}",
                            e.name,
                            v.brief()
                        ))
                    })?;
                    let key = (e.var, e.element);
                    match values.iter_mut().find(|s| s.key == key) {
                        Some(slot) => slot.typed = typed,
                        None => values.push(StartValue { key, name: e.name.clone(), typed }),
                    }
                }
            }
            if values.is_empty() {
                continue;
            }
            self.start_values += values.len();
            let entry = unique(&self.entries, &file_stem(name), ".ssv");
            self.entries.push(entry.clone());
            self.ssv.insert(name.clone(), (entry, ssv_document(values)));
        }
        Ok(())
    }

    /// Each connector unit the FMU defines, with its base units; a connector whose unit the
    /// FMU does not define is written without one.
    fn connector_units(&mut self) {
        let fmus = self.system.fmus();
        for (inst, list) in self.connectors.iter_mut() {
            let md_path = fmus[inst].resources_dir().with_file_name("modelDescription.xml");
            let defined = std::fs::read_to_string(&md_path).map(|x| unit_definitions(&md_path, &x)).unwrap_or_default();
            for c in list.iter_mut() {
                match c.unit.as_ref().and_then(|u| defined.get(u).map(|b| (u, b))) {
                    Some((u, base)) => {
                        self.units.entry(u.clone()).or_insert_with(|| base.clone());
                    }
                    None => c.unit = None,
                }
            }
        }
    }

    /// The SSD.
    fn ssd(&self) -> Result<String> {
        let stem = self.system.path().file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        let stem = stem.strip_suffix(".ssd").unwrap_or(&stem).to_string();
        let default_master = Spanned::new(0..0, RawMaster::default());
        let master = self.system.raw.master.as_ref().unwrap_or(&default_master);
        let (periods, base_step) = self.system.periods(master)?;
        let mut system = Element::new("ssd:System").attr("name", &stem);
        let mut elements = Element::new("ssd:Elements");
        for name in self.system.raw.instances.keys() {
            elements.push(self.component(name, periods[name.as_str()].0));
        }
        system.push(elements);
        if !self.connections.is_empty() {
            system.push(self.connections.iter().fold(Element::new("ssd:Connections"), |e, c| e.child(connection(c))));
        }
        let mut root = Element::new("ssd:SystemStructureDescription")
            .attr("xmlns:ssd", SSD_NS)
            .attr("xmlns:ssc", SSC_NS)
            .attr("xmlns:ssv", SSV_NS)
            .attr("xmlns:osp", OSP_NS)
            .attr("xmlns:quadfmi", QUADFMI_NAMESPACE)
            .attr("version", "1.0")
            .attr("name", &stem)
            .child(system);
        if !self.units.is_empty() {
            root.push(self.units.iter().fold(Element::new("ssd:Units"), |e, (u, base)| {
                let base = base.iter().fold(Element::new("ssc:BaseUnit"), |b, (k, v)| b.attr(k, v));
                e.child(Element::new("ssc:Unit").attr("name", u).child(base))
            }));
        }
        root.push(self.default_experiment(master.get_ref(), base_step)?);
        Ok(document(&root))
    }

    /// A component: its FMU, connectors, parameter binding and step size hint.
    fn component(&self, name: &str, period: f64) -> Element {
        let mut component = Element::new("ssd:Component")
            .attr("name", name)
            .attr("type", "application/x-fmu-sharedlibrary")
            .attr("source", &self.fmu_entry[name]);
        if let Some(list) = self.connectors.get(name) {
            component.push(list.iter().fold(Element::new("ssd:Connectors"), |e, c| {
                let typed = Element::new(ssc_type(c.ty)).opt_attr("unit", c.unit.as_ref());
                e.child(Element::new("ssd:Connector").attr("name", &c.name).attr("kind", c.kind).child(typed))
            }));
        }
        if let Some((entry, _)) = self.ssv.get(name) {
            let binding = Element::new("ssd:ParameterBinding")
                .attr("type", "application/x-ssp-parameter-set")
                .attr("source", entry);
            component.push(Element::new("ssd:ParameterBindings").child(binding));
        }
        let hint = Element::new("osp:StepSizeHint").attr("value", real(period));
        let annotation = Element::new("ssc:Annotation").attr("type", OSP_ANNOTATION).child(hint);
        component.child(Element::new("ssd:Annotations").child(annotation))
    }

    /// The default experiment, with the OSP fixed-step algorithm and ours.
    fn default_experiment(&self, master: &RawMaster, base_step: f64) -> Result<Element> {
        let start = master.start.as_ref().map_or(0.0, |s| *s.get_ref());
        let Some(stop) = master.stop.as_ref().map(|s| *s.get_ref()) else {
            return Err(self.error("[master] needs a stop time (stop = ...)".into()));
        };
        let fixed = Element::new("osp:FixedStepAlgorithm").attr("baseStepSize", real(base_step));
        let osp = Element::new("ssc:Annotation")
            .attr("type", OSP_ANNOTATION)
            .child(Element::new("osp:Algorithm").child(fixed));
        let mut annotations = Element::new("ssd:Annotations").child(osp);
        // An annotation holds one element (the SSP schema says so): quadfmi:Master.
        if let Some(ours) = self.quadfmi_master(master)? {
            annotations.push(Element::new("ssc:Annotation").attr("type", QUADFMI_ANNOTATION).child(ours));
        }
        Ok(Element::new("ssd:DefaultExperiment")
            .attr("startTime", real(start))
            .attr("stopTime", real(stop))
            .child(annotations))
    }

    /// What the OSP annotation cannot say (it means the jacobi algorithm): the algorithm, the
    /// record interval, the tolerance, the recorded variables and the limits; `None` if nothing.
    fn quadfmi_master(&self, master: &RawMaster) -> Result<Option<Element>> {
        let raw = &self.system.raw;
        let algorithm = master.algorithm.as_ref().and_then(|a| Algorithm::parse(a.get_ref())).unwrap_or_default();
        let mut ours = Element::new("quadfmi:Master")
            .opt_attr("algorithm", (algorithm != Algorithm::Jacobi).then_some("default"))
            .opt_attr("recordInterval", master.record_interval.as_ref().map(|r| real(*r.get_ref())))
            .opt_attr("tolerance", master.tolerance.as_ref().map(|t| real(*t.get_ref())));
        if let Some(record) = &raw.record {
            ours.push(record.iter().fold(Element::new("quadfmi:Record"), |e, r| {
                e.child(Element::new("quadfmi:Variable").attr("name", r.get_ref()))
            }));
        }
        for (path, value) in &raw.limits {
            let limit = to_limit(value.get_ref()).map_err(|m| self.error(format!("limit on '{path}': {m}")))?;
            // An infinite end is left out (xs:double's INF is not a number to readers).
            let end = |x: f64| x.is_finite().then(|| real(x));
            ours.push(
                Element::new("quadfmi:Limit")
                    .attr("name", path)
                    .opt_attr("min", end(limit.min))
                    .opt_attr("max", end(limit.max)),
            );
        }
        let said = algorithm != Algorithm::Jacobi
            || master.record_interval.is_some()
            || master.tolerance.is_some()
            || raw.record.is_some()
            || !raw.limits.is_empty();
        Ok(said.then_some(ours))
    }
}

/// A connection element, with its linear transformation if it has one.
fn connection(c: &ElementConnection) -> Element {
    let e = Element::new("ssd:Connection")
        .attr("startElement", &c.source)
        .attr("startConnector", &c.output)
        .attr("endElement", &c.target)
        .attr("endConnector", &c.input);
    match c.transform {
        None => e,
        Some(t) => e.child(
            Element::new("ssc:LinearTransformation").attr("factor", real(t.factor)).attr("offset", real(t.offset)),
        ),
    }
}

/// An instance's start values as an SSV parameter set named `start`.
fn ssv_document(values: Vec<StartValue>) -> String {
    let parameters = values.into_iter().fold(Element::new("ssv:Parameters"), |e, v| {
        e.child(Element::new("ssv:Parameter").attr("name", v.name).child(v.typed))
    });
    let set = Element::new("ssv:ParameterSet")
        .attr("xmlns:ssv", SSV_NS)
        .attr("xmlns:ssc", SSC_NS)
        .attr("version", "1.0")
        .attr("name", "start")
        .child(parameters);
    document(&set)
}

/// The archive: the SSD, the FMUs (stored: they are compressed already), the SSVs, written
/// beside `out` and renamed onto it once whole, so that a failure leaves what was at `out` as
/// it was and removes only what this export created. Returns the entries written.
fn write_archive(
    out: &Path,
    ssd: &str,
    fmu_files: &[(String, PathBuf)],
    ssv: &BTreeMap<String, (String, String)>,
) -> Result<Vec<String>> {
    let partial = partial_path(out);
    let fail = |e: zip::result::ZipError| Error::new(ErrorKind::Io, format!("cannot write {}: {e}", out.display()));
    let file = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&partial)
        .map_err(|e| Error::io(&partial, "cannot create", e))?;
    let mut zip = zip::ZipWriter::new(file);
    let deflated = zip::write::SimpleFileOptions::default();
    let stored = deflated.compression_method(zip::CompressionMethod::Stored);
    let result = (|| -> Result<Vec<String>> {
        let mut written = vec!["SystemStructure.ssd".to_string()];
        zip.start_file("SystemStructure.ssd", deflated).map_err(fail)?;
        zip.write_all(ssd.as_bytes()).map_err(|e| Error::io(out, "cannot write", e))?;
        for (entry, path) in fmu_files {
            let bytes = std::fs::read(path).map_err(|e| Error::io(path, "cannot read", e))?;
            zip.start_file(entry.as_str(), stored).map_err(fail)?;
            zip.write_all(&bytes).map_err(|e| Error::io(out, "cannot write", e))?;
            written.push(entry.clone());
        }
        for (entry, text) in ssv.values() {
            zip.start_file(entry.as_str(), deflated).map_err(fail)?;
            zip.write_all(text.as_bytes()).map_err(|e| Error::io(out, "cannot write", e))?;
            written.push(entry.clone());
        }
        let file = zip.finish().map_err(fail)?;
        file.sync_all().map_err(|e| Error::io(out, "cannot write", e))?;
        std::fs::rename(&partial, out).map_err(|e| Error::io(out, "cannot write", e))?;
        Ok(written)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&partial);
    }
    result
}

/// The file an export writes before it is renamed onto `out`: beside it, hidden, this
/// process's.
fn partial_path(out: &Path) -> PathBuf {
    let name = out.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    out.with_file_name(format!(".{name}.{}.partial", std::process::id()))
}

/// Refuses an output path that is a folder, not a regular file (a device, a pipe), or one of
/// the files the system was read from, before anything is written.
fn check_output(out: &Path, inputs: &[PathBuf]) -> Result<()> {
    let refuse = |why: String| Err(Error::new(ErrorKind::Usage, format!("cannot export to {}: {why}", out.display())));
    if out.as_os_str().is_empty() || out.file_name().is_none() {
        return refuse("not a file name".into());
    }
    let Ok(meta) = std::fs::metadata(out) else { return Ok(()) };
    if meta.is_dir() {
        return refuse("it is a folder".into());
    }
    if !meta.is_file() {
        return refuse("it is not a regular file (a device, a pipe or a socket)".into());
    }
    for input in inputs {
        if same_file(out, input) {
            return refuse(format!("it is {}, an input of the system", input.display()));
        }
    }
    Ok(())
}

/// Whether `a` and `b` name one file (the same device and inode).
fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
        _ => false,
    }
}
