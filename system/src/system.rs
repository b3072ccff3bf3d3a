//! The TOML system description: FMU instances, CSV signals, start values, connections, recorded
//! variables and master options. See `system/docs/system-file.md` for the format with a
//! commented example. Paths are relative to the file. Every error names the file, the line and
//! the culprit.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use toml::Spanned;

use crate::model::{line_of, to_limit, to_values, RawInstance, RawMaster, RawSystem};
use crate::ssp::{is_ssp, SspOptions};
use quadfmi_fmi_import::description::ModelDescription;
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::log::LogSink;
use quadfmi_fmi_import::slave::Slave;
use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_fmi_import::time::to_nanoseconds;
use quadfmi_fmi_import::variables::Value;
use quadfmi_fmi_import::{Fmu, InstanceOptions};
use quadfmi_isolation::{Channel, Watched};
use quadfmi_master::algorithm::{gcd, Algorithm};
use quadfmi_master::execution::{AlgebraicLoop, Execution, ExecutionBuilder, Limit, Timing};
use quadfmi_master::profile::Profile;
use quadfmi_master::signal::{CsvSignal, Interpolation};

/// Overrides and options for building an execution from a system.
#[derive(Clone, Default)]
pub struct BuildOptions {
    /// Use this algorithm instead of the file's.
    pub algorithm: Option<Algorithm>,
    /// Use this stop time instead of the file's.
    pub stop: Option<f64>,
    /// Extra start values (`instance.variable` → values), applied after the file's.
    pub starts: Vec<(String, Vec<Value>)>,
    /// Record these variables instead of the file's list.
    pub record: Option<Vec<String>>,
    /// Use this record interval instead of the file's.
    pub record_interval: Option<f64>,
    /// Limits on variables (`instance.variable` → range), each in place of the file's
    /// limit on the same path, if it has one.
    pub limits: Vec<(String, Limit)>,
    /// Where FMU log messages go.
    pub log_sink: Option<LogSink>,
    /// Ask FMUs for debug logging.
    pub debug_logging: bool,
    /// Note every call into a unit in this channel's breadcrumb (a supervised run, see
    /// [`quadfmi_isolation`]); units are numbered in the order of [`Execution::unit_names`].
    pub watch: Option<Arc<Channel>>,
    /// Step the system's independent parts on this many threads instead of the file's
    /// `threads` (default: one per core). A supervised run (`watch`) uses one.
    pub threads: Option<usize>,
    /// Step the whole system tick by tick, every unit visited at every tick, rather than its
    /// independent parts apart (the same results; for comparing the two).
    pub tick_by_tick: bool,
    /// Time every call into a unit into this profile ([`Profile::report`] after the run).
    pub profile: Option<Profile>,
}

/// Puts the values of instance `name`'s SSV parameter files (`parameters`, one path or a list,
/// relative to the system file's folder `dir`) into its start values, in order, a later file's
/// value replacing an earlier one's and the start table's replacing them all.
fn apply_parameter_files(
    path: &Path,
    text: &str,
    dir: &Path,
    fmu: &Path,
    name: &str,
    raw: &mut RawSystem,
) -> Result<()> {
    let Some(inst) = raw.instances.get_mut(name) else { return Ok(()) };
    let Some(files) = inst.get_ref().parameters.clone() else { return Ok(()) };
    let span = files.span();
    let at = Some(line_of(text, span.start));
    let names = match files.get_ref() {
        toml::Value::String(file) => vec![file.clone()],
        toml::Value::Array(list) => {
            list.iter().map(|v| v.as_str().map(str::to_string)).collect::<Option<Vec<_>>>().ok_or_else(|| {
                Error::config(path, at, format!("instance '{name}': parameters must be a file or a list of files"))
            })?
        }
        _ => {
            return Err(Error::config(
                path,
                at,
                format!("instance '{name}': parameters must be a file or a list of files"),
            ))
        }
    };
    let mut values = BTreeMap::new();
    for file in names {
        let shown = dir.join(&file);
        let read = crate::ssp::parameter_file(&shown, &shown, fmu, name, span.clone()).map_err(|e| {
            Error::config(path, at, format!("instance '{name}': parameters \"{file}\": {e}")).with_source(e)
        })?;
        values.extend(read);
    }
    let start = &mut inst.get_mut().start;
    for (var, value) in values {
        start.entry(var).or_insert(value);
    }
    Ok(())
}

/// The most threads a system file may ask for.
const MAX_THREADS: i64 = 4096;

/// A unit that is not an FMU (one written in Python, say), joining a system beside its FMU
/// instances: its description names its variables, and each execution gets a fresh instance.
#[derive(Clone)]
pub struct ExtraUnit {
    /// The instance name.
    pub name: String,
    /// Its communication period in seconds.
    pub period: f64,
    /// Its variables, as an FMU's model description would list them.
    pub description: Arc<ModelDescription>,
    /// Makes a fresh instance for an execution.
    pub instantiate: Arc<dyn Fn() -> Result<Box<dyn Slave>> + Send + Sync>,
}

/// A parsed system description with its FMUs unpacked; build any number of executions from it.
pub struct System {
    path: PathBuf,
    text: String,
    pub(crate) raw: RawSystem,
    fmus: BTreeMap<String, Arc<Fmu>>,
    signals: BTreeMap<String, CsvSignal>,
    /// For a system read from an SSD: the element each span starts, named in errors.
    elements: BTreeMap<usize, String>,
    /// Units that are not FMUs, after the instances and signals.
    extra: Vec<ExtraUnit>,
    /// For an SSP archive: its unpacked contents.
    _unpacked: Option<TempDir>,
    /// The builder validated at load time, laid out, for the first [`System::instantiate`] with
    /// the file's settings: set-up then lays out once, not twice (2.7 s of a model with 10^6
    /// outputs). Only a system with a stop time and no extra units has one.
    validated: Mutex<Option<ExecutionBuilder>>,
}

impl System {
    /// Reads and validates the system at `path` and unpacks its FMUs: a TOML file, or an SSP
    /// (`.ssp` archive, `.ssd` file or a folder, see [`crate::ssp`]) read with default options.
    pub fn load(path: &Path) -> Result<System> {
        if is_ssp(path) {
            return System::load_ssp(path, &SspOptions::default());
        }
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, "cannot read system file", e))?;
        System::parse(path, text)
    }

    /// Like [`System::load`] with the text given; `path` locates relative paths and names the file.
    pub fn parse(path: &Path, text: String) -> Result<System> {
        let raw: RawSystem = toml::from_str(&text).map_err(|e| {
            let line = e.span().map(|s| line_of(&text, s.start));
            Error::config(path, line, e.message().trim().to_string())
        })?;
        System::from_raw(path, text, raw, BTreeMap::new(), None, Vec::new())
    }

    /// Like [`System::parse`], with units that are not FMUs added beside the file's instances
    /// (connections and records of the file may name them).
    pub fn parse_with_units(path: &Path, text: String, units: Vec<ExtraUnit>) -> Result<System> {
        let raw: RawSystem = toml::from_str(&text).map_err(|e| {
            let line = e.span().map(|s| line_of(&text, s.start));
            Error::config(path, line, e.message().trim().to_string())
        })?;
        System::from_raw(path, text, raw, BTreeMap::new(), None, units)
    }

    /// Reads and validates the SSP at `path` (an `.ssp` archive, an `.ssd` file or a folder
    /// holding one) and unpacks its FMUs.
    pub fn load_ssp(path: &Path, options: &SspOptions) -> Result<System> {
        let ssd = crate::ssp::load(path, options)?;
        System::from_raw(&ssd.display, ssd.text, ssd.raw, ssd.elements, ssd.unpacked, Vec::new())
    }

    fn from_raw(
        path: &Path,
        text: String,
        mut raw: RawSystem,
        elements: BTreeMap<usize, String>,
        unpacked: Option<TempDir>,
        extra: Vec<ExtraUnit>,
    ) -> Result<System> {
        let element = |offset: usize| elements.get(&offset).map(|e| format!("{e}: ")).unwrap_or_default();
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let mut fmus = BTreeMap::new();
        let mut parameter_sets = Vec::new();
        for (name, inst) in &raw.instances {
            let at = || Some(line_of(&text, inst.get_ref().fmu.span().start));
            if name.is_empty() || name.contains('.') {
                return Err(Error::config(
                    path,
                    at(),
                    format!("instance name '{name}' must be non-empty and contain no '.'"),
                ));
            }
            let named = inst.get_ref().fmu.get_ref();
            let fmu_path = match crate::shipped::resolve(named) {
                None => dir.join(named),
                Some(found) => found.map_err(|why| Error::config(path, at(), format!("instance '{name}': {why}")))?,
            };
            let fmu = Fmu::load(&fmu_path).map_err(|e| {
                let element = element(inst.get_ref().fmu.span().start);
                Error::config(path, at(), format!("{element}instance '{name}': {e}")).with_source(e)
            })?;
            fmus.insert(name.clone(), fmu);
            parameter_sets.push((name.clone(), fmu_path));
        }
        for (name, fmu_path) in parameter_sets {
            apply_parameter_files(path, &text, &dir, &fmu_path, &name, &mut raw)?;
        }
        let mut signals = BTreeMap::new();
        for (name, sig) in &raw.signals {
            let s = sig.get_ref();
            let at = Some(line_of(&text, s.file.span().start));
            if raw.instances.contains_key(name) {
                return Err(Error::config(path, at, format!("signal '{name}' has the name of an instance")));
            }
            let interpolation = match &s.interpolation {
                None => Interpolation::Linear,
                Some(i) => Interpolation::parse(i.get_ref()).ok_or_else(|| {
                    Error::config(
                        path,
                        Some(line_of(&text, i.span().start)),
                        format!("interpolation '{}' of signal '{name}' must be \"linear\" or \"hold\"", i.get_ref()),
                    )
                })?,
            };
            let file = dir.join(s.file.get_ref());
            let signal = CsvSignal::load(name, &file, s.time_column.as_deref(), interpolation)
                .map_err(|e| Error::config(path, at, format!("signal '{name}': {e}")))?;
            signals.insert(name.clone(), signal);
        }
        let system = System {
            path: path.to_path_buf(),
            text,
            raw,
            fmus,
            signals,
            elements,
            extra,
            _unpacked: unpacked,
            validated: Mutex::new(None),
        };
        // Validate the whole wiring once, without instantiating, so errors surface at load time.
        let mut b = system.builder(&BuildOptions::default(), true)?;
        let has_stop = system.raw.master.as_ref().is_some_and(|m| m.get_ref().stop.is_some());
        if !has_stop {
            b.validate_without_stop().map_err(|e| system.timing_error(e))?;
        } else if system.extra.is_empty() {
            b.validate_and_keep().map_err(|e| system.timing_error(e))?;
            *system.validated.lock().unwrap_or_else(|poisoned| poisoned.into_inner()) = Some(b);
        } else {
            // Units that are not FMUs are laid out by their instances' descriptions, at build.
            b.validate().map_err(|e| system.timing_error(e))?;
        }
        Ok(system)
    }

    /// The system file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The text of the system file (TOML or SSD).
    pub(crate) fn text(&self) -> &str {
        &self.text
    }

    /// The CSV output file named in the system, relative to the system file.
    pub fn output(&self) -> Option<PathBuf> {
        let dir = self.path.parent().map(Path::to_path_buf).unwrap_or_default();
        self.raw.output.as_ref().map(|o| dir.join(o.get_ref()))
    }

    /// The instance names of the units an execution of this system has, in the order the
    /// breadcrumb of a supervised run numbers them: the FMU instances, then the signals.
    pub fn unit_names(&self) -> Vec<String> {
        let extra = self.extra.iter().map(|u| &u.name);
        self.raw.instances.keys().chain(self.raw.signals.keys()).chain(extra).cloned().collect()
    }

    /// The loaded FMUs by instance name.
    pub fn fmus(&self) -> &BTreeMap<String, Arc<Fmu>> {
        &self.fmus
    }

    /// The start values the system gives instance `name`, by variable (as a TOML system's
    /// `start` table names them): its `start` table over its parameter files, in the units of
    /// the FMU's variables; `None` when there is no such instance.
    pub fn start_values(&self, name: &str) -> Option<BTreeMap<String, toml::Value>> {
        let instance = self.raw.instances.get(name)?;
        Some(instance.get_ref().start.iter().map(|(var, value)| (var.clone(), value.get_ref().clone())).collect())
    }

    fn err<T>(&self, span: std::ops::Range<usize>, message: impl Into<String>) -> Result<T> {
        let message = format!("{}{}", self.element(span.start), message.into());
        Err(Error::config(&self.path, Some(line_of(&self.text, span.start)), message))
    }

    /// `"<element>: "` for a span of an SSD, naming the element it starts; empty for TOML.
    fn element(&self, offset: usize) -> String {
        self.elements.get(&offset).map(|e| format!("{e}: ")).unwrap_or_default()
    }

    /// Adds the file and the line of `span` to an error; the line is counted only when there
    /// is an error, so that set-up stays linear in the length of the file.
    fn at(&self, span: std::ops::Range<usize>) -> impl Fn(Error) -> Error + '_ {
        move |e: Error| {
            e.with_prefix(&self.element(span.start)).at_file(&self.path, Some(line_of(&self.text, span.start)))
        }
    }

    /// Creates fresh instances and builds an execution.
    pub fn instantiate(&self, options: &BuildOptions) -> Result<Execution> {
        // What the validation at load time built with: the file's settings.
        let file_settings = options.algorithm.is_none()
            && options.stop.is_none()
            && options.starts.is_empty()
            && options.record.is_none()
            && options.record_interval.is_none()
            && options.limits.is_empty();
        let validated = match file_settings {
            true => self.validated.lock().unwrap_or_else(|poisoned| poisoned.into_inner()).take(),
            false => None,
        };
        let mut b = match validated {
            Some(b) => self.fill(b, options)?,
            None => self.builder(options, false)?,
        };
        b.set_threads(self.threads(options));
        b.step_components_apart(!options.tick_by_tick);
        b.build().map_err(|e| self.build_error(e, options))
    }

    /// Checks `options` against the system without instantiating anything: the errors that
    /// [`System::instantiate`] would give for them (the FMUs' own apart), naming the file.
    pub fn check_options(&self, options: &BuildOptions) -> Result<()> {
        let b = self.builder(options, true)?;
        match options.stop.is_some() || self.raw.master.as_ref().is_some_and(|m| m.get_ref().stop.is_some()) {
            true => b.validate(),
            false => b.validate_without_stop(),
        }
        .map_err(|e| e.at_file(&self.path, None))
    }

    /// An error of the final build: of the stop time or record interval given in place of the
    /// file's, when one is (the file's own were checked at load time), else of the [master]
    /// table.
    fn build_error(&self, e: Error, options: &BuildOptions) -> Error {
        let given: Vec<String> = [("stop", options.stop), ("record_interval", options.record_interval)]
            .into_iter()
            .filter_map(|(key, value)| value.map(|v| format!("{key} = {v}")))
            .collect();
        if given.is_empty() {
            return self.timing_error(e);
        }
        e.with_prefix(&format!("with {} given in place of the system's: ", given.join(" and ")))
            .at_file(&self.path, None)
    }

    /// The validated builder `b` (its FMU instances described, its signals not watched) with
    /// fresh instances in their places, numbered as [`System::builder`] numbers them.
    fn fill(&self, mut b: ExecutionBuilder, options: &BuildOptions) -> Result<ExecutionBuilder> {
        let instance_options =
            InstanceOptions { debug_logging: options.debug_logging, log_sink: options.log_sink.clone() };
        let mut units = 0;
        for (k, (name, inst)) in self.raw.instances.iter().enumerate() {
            let slave = self.instance(name, inst, &instance_options)?;
            b.replace_instance(k, watched(slave, options, &mut units))?;
        }
        for (k, name) in self.raw.signals.keys().enumerate() {
            let signal = watched(Box::new(self.signals[name].clone()), options, &mut units);
            b.replace_instance(self.raw.instances.len() + k, signal)?;
        }
        Ok(b)
    }

    /// A fresh instance `name` of its FMU.
    fn instance(
        &self,
        name: &str,
        inst: &Spanned<RawInstance>,
        options: &InstanceOptions,
    ) -> Result<Box<dyn quadfmi_fmi_import::slave::Slave>> {
        self.fmus[name].instantiate(name, options).map_err(|e| {
            let line = line_of(&self.text, inst.get_ref().fmu.span().start);
            e.at_file(&self.path, Some(line))
        })
    }

    /// Errors of the final build concern timing and layout: point at the [master] table.
    fn timing_error(&self, e: Error) -> Error {
        let line = self.raw.master.as_ref().map(|m| line_of(&self.text, m.span().start));
        e.at_file(&self.path, line)
    }

    /// Checks the times of the [master] table that the execution checks too, so that an error
    /// names the line of its key rather than the table's: start, stop (if the file's is used)
    /// and record_interval, each alone, then stop against start and record_interval against
    /// the base step (whose own errors name its line when the execution reads it).
    /// The threads a run of `options` steps on: the option's, else the file's, else one per
    /// core; one for a supervised run, whose breadcrumb notes one call at a time.
    fn threads(&self, options: &BuildOptions) -> usize {
        if options.watch.is_some() {
            return 1;
        }
        let file = self.raw.master.as_ref().and_then(|m| m.get_ref().threads.as_ref()).map(|t| *t.get_ref() as usize);
        options.threads.or(file).unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())).max(1)
    }

    fn check_master_times(&self, master: &RawMaster, file_stop: bool, base_step: f64) -> Result<()> {
        if let Some(t) = &master.threads {
            if !(1..=MAX_THREADS).contains(t.get_ref()) {
                return self.err(
                    t.span(),
                    format!("threads = {} must be a whole number from 1 to {MAX_THREADS}", t.get_ref()),
                );
            }
        }
        let ns = |key: &Option<Spanned<f64>>, what: &str| -> Result<Option<(f64, i64, std::ops::Range<usize>)>> {
            match key {
                None => Ok(None),
                Some(k) => to_nanoseconds(*k.get_ref(), what)
                    .map(|ns| Some((*k.get_ref(), ns, k.span())))
                    .map_err(self.at(k.span())),
            }
        };
        let start = ns(&master.start, "start time")?;
        let stop = if file_stop { ns(&master.stop, "stop time")? } else { None };
        let record_interval = ns(&master.record_interval, "record interval")?;
        let (start_s, start_ns) = start.map_or((0.0, 0), |(s, ns, _)| (s, ns));
        if let Some((stop_s, stop_ns, span)) = stop {
            if stop_ns <= start_ns {
                return self.err(span, format!("stop time {stop_s} must be after start time {start_s}"));
            }
        }
        if let (Some((r, r_ns, span)), Ok(base_ns)) = (record_interval, to_nanoseconds(base_step, "base step")) {
            if base_ns > 0 && (r_ns <= 0 || r_ns % base_ns != 0) {
                return self.err(
                    span,
                    format!("record interval {r:?} s is not a positive multiple of the base step {base_step:?} s"),
                );
            }
        }
        Ok(())
    }

    /// Each instance's period (given, else the FMU's fixed internal step, else its default
    /// step, else the base step) with the span an error names, and the base step (given, else
    /// the greatest common divisor of the periods).
    #[allow(clippy::type_complexity)]
    pub(crate) fn periods(
        &self,
        master_spanned: &Spanned<RawMaster>,
    ) -> Result<(BTreeMap<&str, (f64, std::ops::Range<usize>)>, f64)> {
        let master = master_spanned.get_ref();
        let mut periods: BTreeMap<&str, (f64, std::ops::Range<usize>)> = BTreeMap::new();
        for (name, inst) in &self.raw.instances {
            let i = inst.get_ref();
            let md = self.fmus[name].description();
            let fallback =
                md.co_simulation.as_ref().and_then(|c| c.fixed_internal_step_size).or(md.default_experiment.step_size);
            let period = match (&i.period, fallback, &master.base_step) {
                (Some(p), _, _) => (*p.get_ref(), p.span()),
                (None, Some(f), _) => (f, i.fmu.span()),
                (None, None, Some(b)) => (*b.get_ref(), i.fmu.span()),
                (None, None, None) => {
                    return self.err(inst.span(), format!("instance '{name}' needs a period (its FMU suggests none)"))
                }
            };
            if period.0 <= 0.0 || !period.0.is_finite() {
                return self.err(period.1, format!("period {} of instance '{name}' must be > 0", period.0));
            }
            periods.insert(name, period);
        }
        let base_step = match &master.base_step {
            Some(b) => *b.get_ref(),
            None => {
                let mut g = 0u64;
                for (name, (p, span)) in &periods {
                    let ns =
                        to_nanoseconds(*p, &format!("period of instance '{name}'")).map_err(self.at(span.clone()))?;
                    g = gcd(g, ns.max(1) as u64);
                }
                for u in &self.extra {
                    let ns = to_nanoseconds(u.period, &format!("period of unit '{}'", u.name))?;
                    g = gcd(g, ns.max(1) as u64);
                }
                if g == 0 {
                    return self.err(master_spanned.span(), "[master] needs a base_step (no instance has a period)");
                }
                g as f64 / 1e9
            }
        };
        Ok((periods, base_step))
    }

    fn builder(&self, options: &BuildOptions, dry_run: bool) -> Result<ExecutionBuilder> {
        let default_master = Spanned::new(0..0, RawMaster::default());
        let master_spanned = self.raw.master.as_ref().unwrap_or(&default_master);
        let master = master_spanned.get_ref();
        let start = master.start.as_ref().map_or(0.0, |s| *s.get_ref());
        let stop = match (options.stop, &master.stop) {
            (Some(s), _) => Some(s),
            (None, Some(s)) => Some(*s.get_ref()),
            // Validating at load time: the stop time may come with the build options later.
            (None, None) if dry_run => None,
            (None, None) if is_ssp(&self.path) => {
                return self.err(
                    master_spanned.span(),
                    "no stopTime in <ssd:DefaultExperiment>: the master needs a stop time (give one with --stop)",
                )
            }
            (None, None) => {
                return self.err(master_spanned.span(), "[master] needs a stop time (stop = ..., or --stop)")
            }
        };
        let algorithm = match (options.algorithm, &master.algorithm) {
            (Some(a), _) => a,
            (None, None) => Algorithm::Default,
            (None, Some(a)) => match Algorithm::parse(a.get_ref()) {
                Some(a) => a,
                None => {
                    return self.err(a.span(), format!("algorithm '{}' must be \"default\" or \"jacobi\"", a.get_ref()))
                }
            },
        };
        let (periods, base_step) = self.periods(master_spanned)?;
        let record_interval = options.record_interval.or(master.record_interval.as_ref().map(|r| *r.get_ref()));
        let tolerance = master.tolerance.as_ref().map(|t| *t.get_ref());
        if let Some(t) = &master.tolerance {
            if !(*t.get_ref() > 0.0 && t.get_ref().is_finite()) {
                return self.err(t.span(), format!("tolerance {} must be a number > 0", t.get_ref()));
            }
        }
        self.check_master_times(master, options.stop.is_none(), base_step)?;
        // Without a stop time, a validation lays out one base step and skips the checks of the
        // stop time (see `ExecutionBuilder::validate_without_stop`).
        let stop = stop.unwrap_or(start + base_step);
        let timing = Timing { start, stop, base_step, record_interval, tolerance };
        let base_span = master.base_step.as_ref().map_or(master_spanned.span(), |b| b.span());
        let mut b = ExecutionBuilder::new(timing, algorithm).map_err(self.at(base_span.clone()))?;
        let mut units = 0;
        let instance_options =
            InstanceOptions { debug_logging: options.debug_logging, log_sink: options.log_sink.clone() };
        for (name, inst) in &self.raw.instances {
            let (period, span) = periods[name.as_str()].clone();
            if dry_run {
                b.add_described(name, self.fmus[name].clone(), period).map_err(self.at(span))?;
            } else {
                let slave = self.instance(name, inst, &instance_options)?;
                b.add_slave(watched(slave, options, &mut units), period).map_err(self.at(span))?;
            }
        }
        for (name, sig) in &self.raw.signals {
            let s = sig.get_ref();
            let (period, span) = s.period.as_ref().map_or((base_step, s.file.span()), |p| (*p.get_ref(), p.span()));
            let signal = watched(Box::new(self.signals[name].clone()), options, &mut units);
            b.add_slave(signal, period).map_err(self.at(span))?;
        }
        for unit in &self.extra {
            if dry_run {
                b.add_description(&unit.name, unit.description.clone(), unit.period)?;
            } else {
                let slave = (unit.instantiate)().map_err(|e| e.with_instance(&unit.name))?;
                b.add_slave(watched(slave, options, &mut units), unit.period)?;
            }
        }
        for (name, inst) in &self.raw.instances {
            for (var, value) in &inst.get_ref().start {
                let mut values = Vec::new();
                if let Err(m) = to_values(value.get_ref(), &mut values) {
                    return self.err(value.span(), format!("start value of '{name}.{var}': {m}"));
                }
                b.set_start(&format!("{name}.{var}"), &values).map_err(self.at(value.span()))?;
            }
        }
        for (path, values) in &options.starts {
            b.set_start(path, values).map_err(|e| e.at_file(&self.path, None))?;
        }
        // Connections, in file order: the pair form first, then [[connection]] tables; the
        // span of each element connection, so that a loop names the lines of its connections.
        let mut spans = Vec::new();
        for c in &self.raw.connections {
            let [from, to] = c.get_ref().as_slice() else {
                let names: Vec<&str> = c.get_ref().iter().map(|n| n.get_ref().as_str()).collect();
                return self.err(
                    c.span(),
                    format!(
                        "a connection is [output, input], but {:?} has {} name{}",
                        names,
                        names.len(),
                        if names.len() == 1 { "" } else { "s" }
                    ),
                );
            };
            let made = b.connect(from.get_ref(), to.get_ref()).map_err(self.at(c.span()))?;
            spans.extend(std::iter::repeat_n(c.span(), made));
        }
        for c in &self.raw.connection {
            let c2 = c.get_ref();
            let made = b.connect_with(c2.from.get_ref(), c2.to.get_ref(), c2.transform()).map_err(self.at(c.span()))?;
            spans.extend(std::iter::repeat_n(c.span(), made));
        }
        if algorithm == Algorithm::Default {
            if let Some(AlgebraicLoop { connections: involved, message }) = b.algebraic_loop() {
                let line = involved.first().and_then(|&i| builder_span_line(&self.text, &spans, i));
                let mut lines: Vec<usize> =
                    involved.iter().filter_map(|&i| builder_span_line(&self.text, &spans, i)).collect();
                lines.sort_unstable();
                lines.dedup();
                let listed: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
                let on = if listed.len() == 1 { "connection on line" } else { "connections on lines" };
                return Err(Error::new(ErrorKind::AlgebraicLoop, format!("{message} ({on} {})", listed.join(", ")))
                    .at_file(&self.path, line));
            }
        }
        match (&options.record, &self.raw.record) {
            (Some(list), _) => {
                for r in list {
                    b.record(r).map_err(|e| e.at_file(&self.path, None))?;
                }
            }
            (None, None) => b.record_all_outputs().map_err(|e| e.at_file(&self.path, None))?,
            (None, Some(list)) => {
                for r in list {
                    b.record(r.get_ref()).map_err(self.at(r.span()))?;
                }
            }
        }
        for (path, value) in &self.raw.limits {
            if options.limits.iter().any(|(p, _)| p == path) {
                continue;
            }
            let limit = to_limit(value.get_ref()).map_err(|m| format!("limit on '{path}': {m}"));
            let limit = match limit {
                Ok(limit) => limit,
                Err(m) => return self.err(value.span(), m),
            };
            b.limit(path, limit).map_err(self.at(value.span()))?;
        }
        for (path, limit) in &options.limits {
            b.limit(path, *limit).map_err(|e| e.at_file(&self.path, None))?;
        }
        Ok(b)
    }
}

fn builder_span_line(text: &str, spans: &[std::ops::Range<usize>], i: usize) -> Option<usize> {
    spans.get(i).map(|s| line_of(text, s.start))
}

/// `slave`, its calls timed into the options' profile if there is one, then noted in their
/// watch's breadcrumb as unit number `*units` if there is one (so the profile times the unit
/// alone).
fn watched(
    slave: Box<dyn quadfmi_fmi_import::slave::Slave>,
    options: &BuildOptions,
    units: &mut u32,
) -> Box<dyn quadfmi_fmi_import::slave::Slave> {
    let slave = match &options.profile {
        Some(profile) => profile.wrap(slave),
        None => slave,
    };
    let Some(channel) = &options.watch else { return slave };
    *units += 1;
    Box::new(Watched::new(slave, *units - 1, channel.clone()))
}
