//! A study: its file read, its systems loaded and checked, and its case plan.

use std::path::{Path, PathBuf};

use quadfmi_orchestrator::system::BuildOptions;
use quadfmi_orchestrator::variables::Value;
use quadfmi_orchestrator::{Error, Result, System};

use crate::factor::{lookup, Factor, Target};
use crate::file::{parse, Definition};
use crate::metric::{Metric, MetricKind};
use crate::plan::Plan;
use crate::table::{Columns, Kind};

/// A parameter study: systems, factors, metrics, and which cases to keep series of.
pub struct Study {
    path: PathBuf,
    hash: u64,
    definition: Definition,
    plan: Plan,
    systems: Vec<System>,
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

/// FNV-1a over bytes, continuing from `h`.
fn fnv(h: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(h, |h, b| (h ^ *b as u64).wrapping_mul(0x100_0000_01b3))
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
        let mut hash = fnv(0xcbf2_9ce4_8422_2325, text.as_bytes());
        let mut systems = Vec::new();
        for (system, line) in &definition.systems {
            let loaded = System::load(system).map_err(|e| {
                Error::config(path, Some(*line), format!("system {}: {e}", system.display())).with_source(e)
            })?;
            // The systems' own text is part of what a result depends on.
            if let Ok(bytes) = std::fs::read(system) {
                hash = fnv(hash, &bytes);
            }
            systems.push(loaded);
        }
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
        Ok(Study { path: path.to_path_buf(), hash, definition, plan, systems })
    }

    /// The study file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// A hash of the study file and its system files: tables of different studies do not merge.
    pub fn hash(&self) -> u64 {
        self.hash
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
                quadfmi_orchestrator::ErrorKind::Usage,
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
