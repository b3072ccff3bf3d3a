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

use crate::algorithm::Algorithm;
use crate::error::{Error, ErrorKind, Result};
use crate::execution::Affine;
use crate::import::description::{ModelDescription, VarType};
use crate::system::{to_limit, to_values, RawMaster, System};
use crate::variables::{self, Value};
use quadfmi_fmi_types::xml::escape;

/// The `type` of the SSD annotation holding the master settings SSP has no place for.
pub const QUADFMI_ANNOTATION: &str = "org.quadfmi";
/// The namespace of the elements of [`QUADFMI_ANNOTATION`] (prefix `quadfmi:`).
pub const QUADFMI_NAMESPACE: &str = "urn:org.quadfmi";
/// The `type` of the Open Simulation Platform's annotations.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";

const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const OSP_NS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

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

fn ssc_type(ty: VarType) -> Option<&'static str> {
    match ty {
        VarType::Float64 => Some("Real"),
        VarType::Int32 => Some("Integer"),
        VarType::Boolean => Some("Boolean"),
        VarType::String => Some("String"),
        VarType::Unsupported(_) => None,
    }
}

/// A start value as an SSV typed element, for a variable of type `ty`.
fn ssv_value(ty: VarType, value: &Value) -> Option<String> {
    let (kind, text) = match (ty, value) {
        (VarType::Float64, v) => ("Real", real(v.as_f64()?)),
        (VarType::Int32, v) => ("Integer", v.as_i32()?.to_string()),
        (VarType::Boolean, Value::Bool(b)) => ("Boolean", b.to_string()),
        (VarType::String, Value::Str(s)) => ("String", s.clone()),
        _ => return None,
    };
    Some(format!("<ssv:{kind} value=\"{}\"/>", escape(&text)))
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

/// The `<BaseUnit>` attributes of each unit the FMU defines, from its modelDescription.xml.
fn unit_definitions(file: &Path, xml: &str) -> BTreeMap<String, Vec<(String, String)>> {
    let mut out = BTreeMap::new();
    let mut current: Option<String> = None;
    for (_, t) in super::tags(file, xml).unwrap_or_default() {
        match t.name.as_str() {
            "Unit" => {
                current = t.get("name").map(str::to_string);
                if let Some(name) = &current {
                    out.entry(name.clone()).or_insert_with(Vec::new);
                }
            }
            "BaseUnit" => {
                if let Some(name) = &current {
                    out.insert(name.clone(), t.attrs.clone());
                }
            }
            "DisplayUnit" => {}
            _ => current = None,
        }
    }
    out
}

impl System {
    /// Writes this system as an SSP 1.0 archive at `out` (see `orchestrator/docs/system-file.md`). CSV
    /// signal sources are refused: SSP has no place for them.
    pub fn export_ssp(&self, out: &Path) -> Result<ExportSummary> {
        let raw = &self.raw;
        let text = self.text();
        if let Some((name, signal)) = raw.signals.iter().next() {
            let line = super::line_of(text, signal.span().start);
            return Err(Error::config(
                self.path(),
                Some(line),
                format!(
                    "signal '{name}': CSV signal sources cannot be written to SSP (SSP has no place for them); \
                     package the signal as an FMU or remove it"
                ),
            ));
        }
        let default_master = Spanned::new(0..0, RawMaster::default());
        let master_spanned = raw.master.as_ref().unwrap_or(&default_master);
        let master = master_spanned.get_ref();
        let (periods, base_step) = self.periods(master_spanned)?;
        let start = master.start.as_ref().map_or(0.0, |s| *s.get_ref());
        let Some(stop) = master.stop.as_ref().map(|s| *s.get_ref()) else {
            return Err(Error::config(self.path(), None, "[master] needs a stop time (stop = ...)"));
        };
        let algorithm = master.algorithm.as_ref().and_then(|a| Algorithm::parse(a.get_ref())).unwrap_or_default();
        let fmus = self.fmus();
        let description = |inst: &str| -> Result<&ModelDescription> {
            fmus.get(inst)
                .map(|f| f.description())
                .ok_or_else(|| Error::config(self.path(), None, format!("unknown instance '{inst}'")))
        };
        let resolve = |path: &str| -> Result<(String, Vec<variables::ElementRef>)> {
            let (inst, var) =
                path.split_once('.').ok_or_else(|| Error::config(self.path(), None, format!("bad name '{path}'")))?;
            let md = description(inst)?;
            let elements = variables::resolve(md, var)
                .map_err(|m| Error::config(self.path(), None, format!("{m} in instance '{inst}'")))?;
            Ok((inst.to_string(), elements))
        };

        // The FMU files, one entry per archive (instances sharing an FMU share its entry).
        let mut entries: Vec<String> = Vec::new();
        let mut fmu_entry: BTreeMap<String, String> = BTreeMap::new();
        let mut fmu_files: Vec<(String, PathBuf)> = Vec::new();
        let mut by_file: BTreeMap<PathBuf, String> = BTreeMap::new();
        for name in raw.instances.keys() {
            let source = fmus[name].source().to_path_buf();
            let key = source.canonicalize().unwrap_or_else(|_| source.clone());
            let entry = match by_file.get(&key) {
                Some(e) => e.clone(),
                None => {
                    let stem = source.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
                    let entry = unique(&entries, &file_stem(&stem), ".fmu");
                    entries.push(entry.clone());
                    fmu_files.push((entry.clone(), source.clone()));
                    by_file.insert(key, entry.clone());
                    entry
                }
            };
            fmu_entry.insert(name.clone(), entry);
        }

        // Connections element by element, in the order the builder makes them.
        let mut connectors: BTreeMap<String, Vec<Connector>> = BTreeMap::new();
        let mut connections: Vec<(String, String, String, String, Option<Affine>)> = Vec::new();
        let pairs = raw.connections.iter().filter_map(|c| match c.get_ref().as_slice() {
            [from, to] => Some((from.get_ref().clone(), to.get_ref().clone(), None)),
            _ => None,
        });
        let tables = raw.connection.iter().map(|c| {
            let c = c.get_ref();
            (c.from.get_ref().clone(), c.to.get_ref().clone(), c.transform().filter(|a| !a.is_identity()))
        });
        for (from, to, transform) in pairs.chain(tables) {
            let (source, outputs) = resolve(&from)?;
            let (target, inputs) = resolve(&to)?;
            for (o, i) in outputs.iter().zip(&inputs) {
                for (inst, e, kind) in [(&source, o, "output"), (&target, i, "input")] {
                    let var = &description(inst)?.variables[e.var];
                    let list = connectors.entry(inst.clone()).or_default();
                    if !list.iter().any(|c| c.name == e.name) {
                        list.push(Connector {
                            name: e.name.clone(),
                            kind,
                            ty: var.ty,
                            unit: var.unit().map(str::to_string),
                        });
                    }
                }
                connections.push((source.clone(), o.name.clone(), target.clone(), i.name.clone(), transform));
            }
        }

        // Start values element by element; a later value for an element replaces an earlier one.
        let mut ssv_entries: BTreeMap<String, (String, String)> = BTreeMap::new();
        let mut start_values = 0;
        for (name, inst) in &raw.instances {
            let md = description(name)?;
            let mut values: Vec<((usize, usize), String, String)> = Vec::new();
            for (var, value) in &inst.get_ref().start {
                let mut list = Vec::new();
                to_values(value.get_ref(), &mut list)
                    .map_err(|m| Error::config(self.path(), None, format!("start value of '{name}.{var}': {m}")))?;
                let (_, elements) = resolve(&format!("{name}.{var}"))?;
                for (e, v) in elements.iter().zip(&list) {
                    let ty = md.variables[e.var].ty;
                    let typed = ssv_value(ty, v).ok_or_else(|| {
                        Error::config(
                            self.path(),
                            None,
                            format!("start value of '{name}.{}': {} cannot be written for a {ty}", e.name, v.brief()),
                        )
                    })?;
                    let key = (e.var, e.element);
                    match values.iter_mut().find(|(k, _, _)| *k == key) {
                        Some(slot) => slot.2 = typed,
                        None => values.push((key, e.name.clone(), typed)),
                    }
                }
            }
            if values.is_empty() {
                continue;
            }
            start_values += values.len();
            let entry = unique(&entries, &file_stem(name), ".ssv");
            entries.push(entry.clone());
            let mut ssv = String::new();
            ssv.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
            ssv.push_str(&format!(
                "<ssv:ParameterSet xmlns:ssv=\"{SSV_NS}\" xmlns:ssc=\"{SSC_NS}\" version=\"1.0\" name=\"start\">\n"
            ));
            ssv.push_str("  <ssv:Parameters>\n");
            for (_, pname, typed) in &values {
                ssv.push_str(&format!("    <ssv:Parameter name=\"{}\">{typed}</ssv:Parameter>\n", escape(pname)));
            }
            ssv.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
            ssv_entries.insert(name.clone(), (entry, ssv));
        }

        // Units: each connector unit the FMU defines, with its base units.
        let mut units: BTreeMap<String, Vec<(String, String)>> = BTreeMap::new();
        for (inst, list) in connectors.iter_mut() {
            let md_path = fmus[inst].resources_dir().with_file_name("modelDescription.xml");
            let defined = std::fs::read_to_string(&md_path).map(|x| unit_definitions(&md_path, &x)).unwrap_or_default();
            for c in list.iter_mut() {
                match c.unit.as_ref().and_then(|u| defined.get(u).map(|b| (u, b))) {
                    Some((u, base)) => {
                        units.entry(u.clone()).or_insert_with(|| base.clone());
                    }
                    None => c.unit = None,
                }
            }
        }

        let stem = self.path().file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        let stem = stem.strip_suffix(".ssd").unwrap_or(&stem).to_string();
        let mut ssd = String::new();
        ssd.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        ssd.push_str(&format!(
            "<ssd:SystemStructureDescription xmlns:ssd=\"{SSD_NS}\" xmlns:ssc=\"{SSC_NS}\" xmlns:ssv=\"{SSV_NS}\" \
             xmlns:osp=\"{OSP_NS}\" xmlns:quadfmi=\"{QUADFMI_NAMESPACE}\" version=\"1.0\" name=\"{}\">\n",
            escape(&stem)
        ));
        ssd.push_str(&format!("  <ssd:System name=\"{}\">\n    <ssd:Elements>\n", escape(&stem)));
        for name in raw.instances.keys() {
            ssd.push_str(&format!(
                "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">\n",
                escape(name),
                escape(&fmu_entry[name])
            ));
            if let Some(list) = connectors.get(name) {
                ssd.push_str("        <ssd:Connectors>\n");
                for c in list {
                    let ty = ssc_type(c.ty).unwrap_or("Real");
                    let unit = c.unit.as_ref().map(|u| format!(" unit=\"{}\"", escape(u))).unwrap_or_default();
                    ssd.push_str(&format!(
                        "          <ssd:Connector name=\"{}\" kind=\"{}\"><ssc:{ty}{unit}/></ssd:Connector>\n",
                        escape(&c.name),
                        c.kind
                    ));
                }
                ssd.push_str("        </ssd:Connectors>\n");
            }
            if let Some((entry, _)) = ssv_entries.get(name) {
                ssd.push_str("        <ssd:ParameterBindings>\n");
                ssd.push_str(&format!(
                    "          <ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"{}\"/>\n",
                    escape(entry)
                ));
                ssd.push_str("        </ssd:ParameterBindings>\n");
            }
            let (period, _) = periods[name.as_str()];
            ssd.push_str(&format!(
                "        <ssd:Annotations>\n          <ssc:Annotation type=\"{OSP_ANNOTATION}\">\n            \
                 <osp:StepSizeHint value=\"{}\"/>\n          </ssc:Annotation>\n        </ssd:Annotations>\n",
                real(period)
            ));
            ssd.push_str("      </ssd:Component>\n");
        }
        ssd.push_str("    </ssd:Elements>\n");
        if !connections.is_empty() {
            ssd.push_str("    <ssd:Connections>\n");
            for (a, ac, b, bc, transform) in &connections {
                let open = format!(
                    "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" \
                     endConnector=\"{}\"",
                    escape(a),
                    escape(ac),
                    escape(b),
                    escape(bc)
                );
                match transform {
                    None => ssd.push_str(&format!("{open}/>\n")),
                    Some(t) => ssd.push_str(&format!(
                        "{open}>\n        <ssc:LinearTransformation factor=\"{}\" offset=\"{}\"/>\n      \
                         </ssd:Connection>\n",
                        real(t.factor),
                        real(t.offset)
                    )),
                }
            }
            ssd.push_str("    </ssd:Connections>\n");
        }
        ssd.push_str("  </ssd:System>\n");
        if !units.is_empty() {
            ssd.push_str("  <ssd:Units>\n");
            for (u, base) in &units {
                let attrs: String = base.iter().map(|(k, v)| format!(" {k}=\"{}\"", escape(v))).collect();
                ssd.push_str(&format!("    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>\n", escape(u)));
            }
            ssd.push_str("  </ssd:Units>\n");
        }
        ssd.push_str(&format!(
            "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">\n    <ssd:Annotations>\n",
            real(start),
            real(stop)
        ));
        ssd.push_str(&format!(
            "      <ssc:Annotation type=\"{OSP_ANNOTATION}\">\n        <osp:Algorithm><osp:FixedStepAlgorithm \
             baseStepSize=\"{}\"/></osp:Algorithm>\n      </ssc:Annotation>\n",
            real(base_step)
        ));
        // Ours: what the OSP annotation cannot say (it means the jacobi algorithm).
        let mut master_attrs = String::new();
        if algorithm != Algorithm::Jacobi {
            master_attrs.push_str(" algorithm=\"default\"");
        }
        if let Some(r) = &master.record_interval {
            master_attrs.push_str(&format!(" recordInterval=\"{}\"", real(*r.get_ref())));
        }
        if let Some(t) = &master.tolerance {
            master_attrs.push_str(&format!(" tolerance=\"{}\"", real(*t.get_ref())));
        }
        // An annotation holds one element (the SSP schema says so): quadfmi:Master.
        if !master_attrs.is_empty() || raw.record.is_some() || !raw.limits.is_empty() {
            ssd.push_str(&format!("      <ssc:Annotation type=\"{QUADFMI_ANNOTATION}\">\n"));
            if raw.record.is_none() && raw.limits.is_empty() {
                ssd.push_str(&format!("        <quadfmi:Master{master_attrs}/>\n"));
            } else {
                ssd.push_str(&format!("        <quadfmi:Master{master_attrs}>\n"));
                if let Some(record) = &raw.record {
                    ssd.push_str("          <quadfmi:Record>\n");
                    for r in record {
                        ssd.push_str(&format!("            <quadfmi:Variable name=\"{}\"/>\n", escape(r.get_ref())));
                    }
                    ssd.push_str("          </quadfmi:Record>\n");
                }
                for (path, value) in &raw.limits {
                    let limit = to_limit(value.get_ref())
                        .map_err(|m| Error::config(self.path(), None, format!("limit on '{path}': {m}")))?;
                    // An infinite end is left out (xs:double's INF is not a number to readers).
                    let end = |key: &str, x: f64| match x.is_finite() {
                        true => format!(" {key}=\"{}\"", real(x)),
                        false => String::new(),
                    };
                    ssd.push_str(&format!(
                        "          <quadfmi:Limit name=\"{}\"{}{}/>\n",
                        escape(path),
                        end("min", limit.min),
                        end("max", limit.max)
                    ));
                }
                ssd.push_str("        </quadfmi:Master>\n");
            }
            ssd.push_str("      </ssc:Annotation>\n");
        }
        ssd.push_str("    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n</ssd:SystemStructureDescription>\n");

        // The archive: the SSD, the FMUs (stored: they are compressed already), the SSVs.
        let fail = |e: zip::result::ZipError| Error::new(ErrorKind::Io, format!("cannot write {}: {e}", out.display()));
        let file = std::fs::File::create(out).map_err(|e| Error::io(out, "cannot create", e))?;
        let mut zip = zip::ZipWriter::new(file);
        let deflated = zip::write::SimpleFileOptions::default();
        let stored = deflated.compression_method(zip::CompressionMethod::Stored);
        let result = (|| -> Result<Vec<String>> {
            let mut written = vec!["SystemStructure.ssd".to_string()];
            zip.start_file("SystemStructure.ssd", deflated).map_err(fail)?;
            zip.write_all(ssd.as_bytes()).map_err(|e| Error::io(out, "cannot write", e))?;
            for (entry, path) in &fmu_files {
                let bytes = std::fs::read(path).map_err(|e| Error::io(path, "cannot read", e))?;
                zip.start_file(entry.as_str(), stored).map_err(fail)?;
                zip.write_all(&bytes).map_err(|e| Error::io(out, "cannot write", e))?;
                written.push(entry.clone());
            }
            for (entry, text) in ssv_entries.values() {
                zip.start_file(entry.as_str(), deflated).map_err(fail)?;
                zip.write_all(text.as_bytes()).map_err(|e| Error::io(out, "cannot write", e))?;
                written.push(entry.clone());
            }
            Ok(written)
        })();
        let finished = result.and_then(|written| zip.finish().map(|_| written).map_err(fail));
        match finished {
            Ok(entries) => Ok(ExportSummary { entries, connections: connections.len(), start_values }),
            Err(e) => {
                let _ = std::fs::remove_file(out);
                Err(e)
            }
        }
    }
}
