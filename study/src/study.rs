//! A study: its file read, its systems loaded and checked, and its case plan.

use std::path::{Path, PathBuf};

use quadfmi_fmi_import::variables::Value;
use quadfmi_fmi_import::{Error, Result};
use quadfmi_system::BuildOptions;
use quadfmi_system::System;

use crate::factor::{lookup, Factor, Target};
use crate::file::{parse, Definition, StartAt};
use crate::metric::{Metric, MetricKind};
use crate::plan::Plan;
use crate::table::{Columns, Kind};
use crate::warm_start::{Start, WarmStarts};

/// A parameter study: systems, factors, metrics, and which cases to keep series of.
pub struct Study {
    path: PathBuf,
    hash: u64,
    inputs: Vec<Input>,
    definition: Definition,
    plan: Plan,
    systems: Vec<System>,
    warm_starts: Option<WarmStarts>,
}

/// One case: its number, the system it runs and the values of the factors.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// The case number.
    pub index: u64,
    /// Which of the study's systems it runs.
    pub system: usize,
    /// One value per factor, in column order.
    pub values: Vec<Value>,
    /// The start values they make, `instance.variable` → values.
    pub starts: Vec<(String, Vec<Value>)>,
}

/// One file that a case reads, as the study read it at load: the study file, a system file,
/// an FMU archive, a CSV signal file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// What it is, without its path (`study file`, `system file 1`, `FMU of instance 'a' of
    /// system 1`, `signal file of 'wind' of system 1`): the same on every machine.
    pub what: String,
    /// The file as this process found it.
    pub path: PathBuf,
    /// FNV-1a of its bytes.
    pub hash: u64,
}

impl Input {
    fn of(what: String, path: &Path, bytes: &[u8]) -> Input {
        Input { what, path: path.to_path_buf(), hash: fnv(FNV_START, bytes) }
    }
}

impl std::fmt::Display for Input {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "the {} ({})", self.what, self.path.display())
    }
}

/// The first difference between two lists of inputs, said in words; `None` if they are equal.
pub fn first_difference(ours: &[Input], theirs: &[Input]) -> Option<String> {
    for (a, b) in ours.iter().zip(theirs) {
        if a.what != b.what {
            return Some(format!("{a} stands where the other has {b}"));
        }
        if a.hash != b.hash {
            return Some(format!("{a} differs (hash {:016x}, the other's {:016x})", a.hash, b.hash));
        }
    }
    match (ours.get(theirs.len()), theirs.get(ours.len())) {
        (Some(extra), _) => Some(format!("{extra} is not among the other's inputs")),
        (_, Some(missing)) => Some(format!("the other also reads {missing}")),
        _ => None,
    }
}

/// The identity of a list of inputs: FNV-1a over what each is and its hash (not its path, so
/// that shards run in other folders or on other machines are one study).
pub fn identity(inputs: &[Input]) -> u64 {
    inputs.iter().fold(FNV_START, |h, i| fnv(fnv(fnv(h, i.what.as_bytes()), &[0]), &i.hash.to_le_bytes()))
}

const FNV_START: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a over bytes, continuing from `h`.
fn fnv(h: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(h, |h, b| (h ^ *b as u64).wrapping_mul(0x100_0000_01b3))
}

/// A file's length and modification time: the same before and after a read if nothing wrote it.
type Stamp = Option<(u64, Option<std::time::SystemTime>)>;

fn stamp(path: &Path) -> Stamp {
    std::fs::metadata(path).ok().map(|m| (m.len(), m.modified().ok()))
}

/// Files a system names: (instance or signal, file, its stamp before the system loaded it).
type Named = Vec<(String, PathBuf, Stamp)>;

/// The FMU archives (by instance), signal files (by signal) and SSV parameter files (by
/// instance) a TOML system names, resolved
/// against its folder, with their stamps before the system loads them.
fn named_files(system: &Path, text: &str) -> (Named, Named, Named) {
    let Ok(table) = text.parse::<toml::Table>() else { return Default::default() };
    let dir = system.parent().unwrap_or(Path::new(""));
    let files = |section: &str, key: &str| -> Named {
        let Some(toml::Value::Table(items)) = table.get(section) else { return Vec::new() };
        items
            .iter()
            .filter_map(|(name, item)| {
                let file = dir.join(item.get(key)?.as_str()?);
                let s = stamp(&file);
                Some((name.clone(), file, s))
            })
            .collect()
    };
    // An instance's `parameters`: one SSV file or a list of them.
    let mut parameters = Vec::new();
    if let Some(toml::Value::Table(items)) = table.get("instances") {
        for (name, item) in items {
            let listed = match item.get("parameters") {
                Some(toml::Value::String(f)) => vec![f.as_str()],
                Some(toml::Value::Array(fs)) => fs.iter().filter_map(toml::Value::as_str).collect(),
                _ => Vec::new(),
            };
            for f in listed {
                let file = dir.join(f);
                let s = stamp(&file);
                parameters.push((name.clone(), file, s));
            }
        }
    }
    (files("instances", "fmu"), files("signals", "file"), parameters)
}

/// Reads `path` whole for its hash, refusing a file that changed since `before` (the stamp
/// taken before the system loaded it): what was loaded and what was hashed must be one file.
fn read_unchanged(path: &Path, before: Option<&Stamp>, what: &str, study: &Path) -> Result<Vec<u8>> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, &format!("cannot read the {what}"), e))?;
    if let Some(before) = before {
        if *before != stamp(path) {
            return Err(Error::config(
                study,
                None,
                format!("the {what} ({}) changed while the study was loading", path.display()),
            ));
        }
    }
    Ok(bytes)
}

impl Study {
    /// Reads the study file at `path`, loads its systems and checks every factor and metric
    /// against them; errors name the study file and line.
    pub fn load(path: &Path) -> Result<Study> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, "cannot read study file", e))?;
        Study::parse(path, &text)
    }

    /// Like [`Study::load`] with the text given; `path` names the file and locates the systems.
    pub fn parse(path: &Path, text: &str) -> Result<Study> {
        let definition = parse(path, text)?;
        // Every file a case reads is part of the study's identity, each read once here.
        let mut inputs = vec![Input::of("study file".into(), path, text.as_bytes())];
        let mut systems = Vec::new();
        for (k, (system, line)) in definition.systems.iter().enumerate() {
            let at =
                |e: Error| Error::config(path, Some(*line), format!("system {}: {e}", system.display())).with_source(e);
            let n = k + 1;
            let (loaded, named) = if quadfmi_system::is_ssp(system) {
                // An archive or an .ssd is hashed as a file; a folder by the FMUs it holds.
                if system.is_file() {
                    let bytes = std::fs::read(system).map_err(|e| at(Error::io(system, "cannot read", e)))?;
                    inputs.push(Input::of(format!("system file {n}"), system, &bytes));
                }
                (System::load(system).map_err(at)?, Default::default())
            } else {
                let text =
                    std::fs::read_to_string(system).map_err(|e| at(Error::io(system, "cannot read system file", e)))?;
                inputs.push(Input::of(format!("system file {n}"), system, text.as_bytes()));
                let named = named_files(system, &text);
                (System::parse(system, text).map_err(at)?, named)
            };
            let (fmus, signals, parameters) = named;
            let mut read: std::collections::BTreeMap<PathBuf, u64> = Default::default();
            for (instance, fmu) in loaded.fmus() {
                let what = format!("FMU of instance '{instance}' of system {n}");
                let file = fmu.source();
                let hash = match read.get(file) {
                    Some(h) => *h,
                    None => {
                        let before = fmus.iter().find(|(i, _, _)| i == instance).map(|(_, _, s)| s);
                        let bytes = read_unchanged(file, before, &what, path)?;
                        let h = fnv(FNV_START, &bytes);
                        read.insert(file.to_path_buf(), h);
                        h
                    }
                };
                inputs.push(Input { what, path: file.to_path_buf(), hash });
            }
            for (signal, file, before) in &signals {
                let what = format!("signal file of '{signal}' of system {n}");
                let bytes = read_unchanged(file, Some(before), &what, path)?;
                inputs.push(Input::of(what, file, &bytes));
            }
            for (k, (instance, file, before)) in parameters.iter().enumerate() {
                let what = format!("parameter file {} of instance '{instance}' of system {n}", k + 1);
                let bytes = read_unchanged(file, Some(before), &what, path)?;
                inputs.push(Input::of(what, file, &bytes));
            }
            systems.push(loaded);
        }
        let warm_starts = match &definition.start {
            None => None,
            Some((StartAt::WarmUp(t), _)) => Some(WarmStarts::new(Start::WarmUp(*t))),
            Some((StartAt::FromState(file), line)) => {
                let bytes = std::fs::read(file)
                    .map_err(|e| Error::config(path, Some(*line), format!("from_state {}: {e}", file.display())))?;
                inputs.push(Input::of("state file".into(), file, &bytes));
                Some(WarmStarts::new(Start::FromState(std::sync::Arc::new(bytes))))
            }
        };
        let hash = identity(&inputs);
        // The stop time replaces each system's: its errors are the study's, on its line.
        if let Some(stop) = definition.stop {
            for system in &systems {
                let options = BuildOptions { stop: Some(stop), ..BuildOptions::default() };
                system.check_options(&options).map_err(|e| {
                    let message = format!("stop {stop}: {} (system {})", e.message(), system.path().display());
                    Error::config(path, definition.stop_line, message)
                })?;
            }
        }
        for f in &definition.factors {
            for system in &systems {
                f.check_against(system).map_err(|m| {
                    Error::config(
                        path,
                        Some(f.line),
                        format!("factor '{}': {m} (system {})", f.name, system.path().display()),
                    )
                })?;
            }
        }
        for m in &definition.metrics {
            if matches!(m.kind, MetricKind::Thesis(_)) {
                continue;
            }
            for system in &systems {
                let one = lookup(system, &m.signal).and_then(|(_, found)| match found.len() {
                    1 => Ok(()),
                    n => {
                        Err(format!("'{}' has {n} elements; a metric reads one, such as '{}'", m.signal, found[0].name))
                    }
                });
                one.map_err(|why| Error::config(path, Some(m.line), format!("metric '{}': {why}", m.name)))?;
            }
        }
        let mut set_by: std::collections::BTreeMap<String, &str> = Default::default();
        for f in &definition.factors {
            let paths: Vec<String> = match &f.target {
                Target::Variable(p) => vec![p.clone()],
                Target::Scaled(bases) => bases.iter().map(|(p, _)| p.clone()).collect(),
                Target::System => Vec::new(),
            };
            for p in paths {
                if let Some(other) = set_by.insert(p.clone(), &f.name) {
                    let message = format!("factor '{}' sets '{p}', which factor '{other}' sets too", f.name);
                    return Err(Error::config(path, Some(f.line), message));
                }
            }
        }
        let names: Vec<&str> = definition.metrics.iter().map(|m| m.name.as_str()).collect();
        for f in &definition.factors {
            if names.contains(&f.name.as_str()) || ["case", "status", "message", "wall_time"].contains(&f.name.as_str())
            {
                return Err(Error::config(path, Some(f.line), format!("the column name '{}' is taken twice", f.name)));
            }
        }
        let plan =
            Plan::new(definition.factors.clone(), definition.samples, definition.seed, definition.latin_hypercube)
                .map_err(|m| Error::config(path, None, m))?;
        if let Some(k) = definition.keep_series.iter().find(|k| **k >= plan.count()) {
            return Err(Error::config(
                path,
                None,
                format!("keep_series names case {k}, but the study has {} cases", plan.count()),
            ));
        }
        Ok(Study { path: path.to_path_buf(), hash, inputs, definition, plan, systems, warm_starts })
    }

    /// The study file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The study's identity: a hash of every file a case reads ([`Study::inputs`]); tables of
    /// different studies, or of one study with an FMU or a signal file changed, do not merge.
    pub fn hash(&self) -> u64 {
        self.hash
    }

    /// The files a case reads, each hashed when the study loaded: the study file, then per
    /// system its file, its FMUs (by instance) and its signal files (by signal).
    pub fn inputs(&self) -> &[Input] {
        &self.inputs
    }

    /// Number of cases.
    pub fn case_count(&self) -> u64 {
        self.plan.count()
    }

    /// The factors, in column order.
    pub fn factors(&self) -> &[Factor] {
        self.plan.factors()
    }

    /// The metrics, in column order.
    pub fn metrics(&self) -> &[Metric] {
        &self.definition.metrics
    }

    /// The loaded systems, in the order of the study file.
    pub fn systems(&self) -> &[System] {
        &self.systems
    }

    /// The stop time that replaces the systems' own, if the study gives one.
    pub fn stop(&self) -> Option<f64> {
        self.definition.stop
    }

    /// Where the cases start, if not at the start time (`warm_up`, `from_state`).
    pub fn warm_starts(&self) -> Option<&WarmStarts> {
        self.warm_starts.as_ref()
    }

    /// Whether the full time series of case `index` is kept.
    pub fn keeps_series(&self, index: u64) -> bool {
        self.definition.keep_series.contains(&index)
    }

    /// The columns of the results table.
    pub fn columns(&self) -> Columns {
        Columns {
            factors: self.factors().iter().map(|f| (f.name.clone(), Kind::of(f))).collect(),
            metrics: self.metrics().iter().map(|m| m.name.clone()).collect(),
        }
    }

    /// Case `index`: the same values whatever runs it.
    pub fn case(&self, index: u64) -> Result<Case> {
        if index >= self.case_count() {
            return Err(Error::new(
                quadfmi_fmi_import::ErrorKind::Usage,
                format!("case {index} does not exist (the study has {} cases)", self.case_count()),
            ));
        }
        let values = self.plan.values(index);
        let mut system = 0;
        let mut starts = Vec::new();
        for (f, v) in self.factors().iter().zip(&values) {
            match (&f.target, v) {
                (Target::System, Value::Str(name)) => {
                    let names = self.definition.systems.iter().map(|(p, _)| p);
                    let wanted = self.path.parent().unwrap_or(Path::new("")).join(name);
                    system = names.clone().position(|p| *p == wanted).unwrap_or(0);
                }
                _ => starts.extend(f.starts(v)),
            }
        }
        Ok(Case { index, system, values, starts })
    }
}
