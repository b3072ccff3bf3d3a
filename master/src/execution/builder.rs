//! The builder: units, start values, connections and recorded variables, each checked as it is
//! added, then validated and laid out into an [`Execution`] (or only validated, for a system
//! whose FMUs are described but not instantiated).

use std::collections::{BTreeSet, HashMap};
use std::sync::Arc;

use super::components::Components;
use super::layout::{merge_links, ty_of, Columns, Link, Place, Ports, Slot};
use super::limit::{ElementLimit, Limit};
use super::member::{Instance, Member};
use super::output_size::{OutputSize, MAX_ROWS};
use super::plan::{self, AlgebraicLoop};
use super::recording::Recording;
use super::run::{Execution, Loops, Stage};
use super::scheme::{DefaultAlgorithm, Jacobi, Scheme};
use super::setup::{Affine, Connection, Recorded, StartValue, Timing, UnitId};
use super::tick_loop::loops;
use super::unit::{EventTicks, Unit};
use crate::algorithm::{self, Algorithm};
use quadfmi_fmi_import::description::{Causality, ModelDescription, VarType, Variability, Variable};
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::slave::Slave;
use quadfmi_fmi_import::time::{to_nanoseconds, Clock};
use quadfmi_fmi_import::variables::{self, ElementRef, Value};
use quadfmi_fmi_import::Fmu;

/// Collects units, start values, connections and recorded variables, then validates them into an
/// [`Execution`]. Every method fails with a message naming the culprit.
pub struct ExecutionBuilder {
    timing: Timing,
    /// The algorithm's layout and loops, picked once.
    scheme: Picked,
    units: Vec<Member>,
    names: HashMap<String, UnitId>,
    starts: Vec<StartValue>,
    connections: Vec<Connection>,
    /// The inputs already connected, so a second connection to one is refused.
    connected: BTreeSet<(UnitId, usize, usize)>,
    recording: Recording,
    /// The limits on variables: each element of a unit with its range.
    limits: Vec<(UnitId, ElementRef, Limit)>,
    clock: Clock,
    /// The layout of the last [`ExecutionBuilder::validate_and_keep`], until anything but an
    /// instance changes: a build after validation reuses it rather than laying out twice.
    validated: Option<Layout>,
    /// Threads to step the run's connected components on.
    threads: usize,
    /// Whether connected components are stepped apart (else the whole run tick by tick).
    apart: bool,
}

/// What the algorithm of a run decides, each part monomorphised for it: how the builder lays
/// the run out, and the run's loops. The one place that matches the [`Algorithm`] picks it.
#[derive(Clone, Copy)]
struct Picked {
    lay_out: fn(&ExecutionBuilder, bool) -> Result<Layout>,
    loops: Loops,
}

impl Picked {
    fn of<S: Scheme>() -> Picked {
        Picked { lay_out: ExecutionBuilder::lay_out::<S>, loops: loops::<S>() }
    }

    fn for_algorithm(algorithm: Algorithm) -> Picked {
        match algorithm {
            Algorithm::Default => Picked::of::<DefaultAlgorithm>(),
            Algorithm::Jacobi => Picked::of::<Jacobi>(),
        }
    }
}

/// Everything decided before a run, the units' instances apart.
struct Layout {
    stop_tick: u64,
    record_factor: u64,
    order: Vec<usize>,
    inputs: Vec<Ports>,
    outputs: Vec<Ports>,
    extras: Vec<Ports>,
    starts: Vec<Ports>,
    links: Vec<Vec<Link>>,
    /// Per unit: when its outputs are used.
    wanted: Vec<Wanted>,
    targets: Vec<Vec<usize>>,
    columns: Vec<Columns>,
    limits: Vec<ElementLimit>,
    output_size: OutputSize,
}

/// When a unit's outputs are used: every how many ticks, and whether at the stop tick.
#[derive(Debug, Clone, Default)]
struct Wanted {
    every: BTreeSet<u64>,
    at_stop: bool,
}

fn config(message: impl Into<String>) -> Error {
    Error::new(ErrorKind::Config, message)
}

impl ExecutionBuilder {
    /// A builder for a run with `timing` and `algorithm`.
    pub fn new(timing: Timing, algorithm: Algorithm) -> Result<Self> {
        let base_ns = to_nanoseconds(timing.base_step, "base step")?;
        if base_ns <= 0 {
            return Err(config(format!("base step must be at least 1 ns, got {:?} s", timing.base_step)));
        }
        let start_ns = to_nanoseconds(timing.start, "start time")?;
        Ok(ExecutionBuilder {
            timing,
            scheme: Picked::for_algorithm(algorithm),
            units: Vec::new(),
            names: HashMap::new(),
            starts: Vec::new(),
            connections: Vec::new(),
            connected: BTreeSet::new(),
            recording: Recording::default(),
            limits: Vec::new(),
            clock: Clock { start_ns, base_ns },
            validated: None,
            threads: 1,
            apart: true,
        })
    }

    /// Steps the run's connected components on `threads` threads (1, the default: on the
    /// calling thread). Results do not depend on it.
    pub fn set_threads(&mut self, threads: usize) {
        self.threads = threads.max(1);
    }

    /// Whether the run's connected components are stepped apart, each many ticks at a time
    /// (the default), or the whole run tick by tick, every unit visited at every tick. Results
    /// do not depend on it; the second is kept to show that they do not.
    pub fn step_components_apart(&mut self, apart: bool) {
        self.apart = apart;
    }

    /// The decimation factor of `period`: an error if it is not a positive multiple of the base step.
    fn factor(&self, what: &str, period: f64) -> Result<u64> {
        let ns = to_nanoseconds(period, what)?;
        if ns <= 0 || ns % self.clock.base_ns != 0 {
            return Err(config(format!(
                "{what} {period:?} s is not a positive multiple of the base step {:?} s",
                self.timing.base_step
            )));
        }
        Ok((ns / self.clock.base_ns) as u64)
    }

    /// Adds a unit stepping every `period` seconds.
    pub fn add_slave(&mut self, slave: Box<dyn Slave>, period: f64) -> Result<UnitId> {
        let name = slave.name().to_string();
        self.add(name, Instance::Live(slave), period)
    }

    /// Adds an instance of `fmu` called `name` by its description only: enough for
    /// [`ExecutionBuilder::validate`], not for [`ExecutionBuilder::build`].
    pub fn add_described(&mut self, name: &str, fmu: Arc<Fmu>, period: f64) -> Result<UnitId> {
        self.add(name.to_string(), Instance::Described(fmu), period)
    }

    /// Adds a unit called `name` by its description only, like [`ExecutionBuilder::add_described`]
    /// for a unit that is not an FMU.
    pub fn add_description(&mut self, name: &str, description: Arc<ModelDescription>, period: f64) -> Result<UnitId> {
        self.add(name.to_string(), Instance::Sketched(description), period)
    }

    fn add(&mut self, name: String, instance: Instance, period: f64) -> Result<UnitId> {
        self.validated = None;
        if name.is_empty() || name.contains('.') {
            return Err(config(format!("instance name '{name}' must be non-empty and contain no '.'")));
        }
        if self.names.contains_key(&name) {
            return Err(config(format!("instance '{name}' is defined twice")));
        }
        let factor = self.factor(&format!("period of instance '{name}'"), period)?;
        let member = Member { name, factor, instance };
        if let Some(fixed) = member.description().co_simulation.as_ref().and_then(|c| c.fixed_internal_step_size) {
            let ratio = period / fixed;
            if ratio.round() < 1.0 || (ratio - ratio.round()).abs() > 1e-9 * ratio {
                return Err(config(format!(
                    "period {period} s of instance '{}' is not a multiple of the FMU's fixedInternalStepSize {fixed} s",
                    member.name
                )));
            }
        }
        let id = UnitId(self.units.len());
        self.names.insert(member.name.clone(), id);
        self.units.push(member);
        Ok(id)
    }

    /// Splits `inst.var` and resolves the variable's elements.
    fn lookup(&self, path: &str) -> Result<(UnitId, Vec<ElementRef>)> {
        let (inst, var) =
            path.split_once('.').ok_or_else(|| config(format!("'{path}' must be written instance.variable")))?;
        let &u = self.names.get(inst).ok_or_else(|| config(format!("unknown instance '{inst}' in '{path}'")))?;
        let md = self.units[u.0].description();
        let elements = variables::resolve(md, var).map_err(|m| config(format!("{m} in instance '{inst}'")))?;
        Ok((u, elements))
    }

    /// Gives `path` (one variable or element, or a vector) a start or parameter value; a list
    /// gives one value per element.
    pub fn set_start(&mut self, path: &str, values: &[Value]) -> Result<()> {
        self.validated = None;
        let (unit, elements) = self.lookup(path)?;
        if values.len() != elements.len() {
            return Err(config(format!(
                "'{path}' has {} elements but {} values are given",
                elements.len(),
                values.len()
            )));
        }
        let md = self.units[unit.0].description();
        for (e, value) in elements.iter().zip(values) {
            let var = &md.variables[e.var];
            if let Some(why) = value.misfit(var.ty) {
                return Err(config(format!("type mismatch: '{path}' is {} but {why}", var.ty)));
            }
            if matches!(var.causality, Causality::Output | Causality::Independent | Causality::CalculatedParameter)
                || var.variability == Variability::Constant
            {
                return Err(config(format!(
                    "'{path}' is a {} {} and cannot be given a value",
                    var.variability.as_str(),
                    var.causality.as_str()
                )));
            }
        }
        for (element, value) in elements.into_iter().zip(values) {
            self.starts.push(StartValue { unit, element, value: value.clone() });
        }
        Ok(())
    }

    /// Connects output `from` to input `to`, element by element (`plant.x` -> `ctrl.x` connects
    /// every element); returns the number of element connections made.
    pub fn connect(&mut self, from: &str, to: &str) -> Result<usize> {
        self.connect_with(from, to, None)
    }

    /// Like [`ExecutionBuilder::connect`], each input receiving `transform` of its output: only
    /// Real (Float64) variables can be transformed, and the units of the two ends are not
    /// compared (the transform converts them). An identity transform is no transform.
    pub fn connect_with(&mut self, from: &str, to: &str, transform: Option<Affine>) -> Result<usize> {
        self.validated = None;
        let transform = transform.filter(|a| !a.is_identity());
        if let Some(a) = transform {
            if !a.factor.is_finite() || !a.offset.is_finite() {
                return Err(config(format!(
                    "connection '{from}' -> '{to}': factor {} and offset {} must be finite numbers",
                    a.factor, a.offset
                )));
            }
        }
        let (source, outputs) = self.lookup(from)?;
        let (target, inputs) = self.lookup(to)?;
        if outputs.len() != inputs.len() {
            return Err(config(format!("'{from}' has {} elements but '{to}' has {}", outputs.len(), inputs.len())));
        }
        let smd = self.units[source.0].description();
        let dmd = self.units[target.0].description();
        for (s, d) in outputs.iter().zip(&inputs) {
            let sv = &smd.variables[s.var];
            let dv = &dmd.variables[d.var];
            if sv.causality != Causality::Output {
                let hint = if sv.causality == Causality::Input && dv.causality == Causality::Output {
                    " (write [output, input])"
                } else {
                    ""
                };
                return Err(config(format!(
                    "cannot connect '{from}': '{}' is an {}, not an output{hint}",
                    s.name,
                    sv.causality.as_str()
                )));
            }
            if dv.causality != Causality::Input {
                return Err(config(format!(
                    "cannot connect to '{to}': '{}' is an {}, not an input",
                    d.name,
                    dv.causality.as_str()
                )));
            }
            if sv.ty != dv.ty {
                return Err(config(format!("type mismatch: '{from}' is {} but '{to}' is {}", sv.ty, dv.ty)));
            }
            if ty_of(sv.ty).is_none() {
                return Err(config(format!("'{from}' has type {}, which the master does not exchange", sv.ty)));
            }
            if let Some(a) = transform {
                if sv.ty != VarType::Float64 {
                    return Err(config(format!(
                        "connection '{from}' -> '{to}': factor {} and offset {} apply to Real (Float64) variables only, but '{}' is {}",
                        a.factor, a.offset, s.name, sv.ty
                    )));
                }
            }
            if let (Some(a), Some(b), None) = (sv.unit(), dv.unit(), transform) {
                if a != b {
                    return Err(config(format!("unit mismatch: '{from}' is in {a} but '{to}' is in {b}")));
                }
            }
            if self.connected.contains(&(target, d.var, d.element)) {
                return Err(config(format!("input '{}' of '{to}' is already connected", d.name)));
            }
        }
        let made = outputs.len();
        for (output, input) in outputs.into_iter().zip(inputs) {
            self.connected.insert((target, input.var, input.element));
            self.connections.push(Connection { source, output, target, input, transform });
        }
        Ok(made)
    }

    /// Records `path` (all its elements) as CSV columns named `instance.element`.
    pub fn record(&mut self, path: &str) -> Result<()> {
        let (unit, elements) = self.lookup(path)?;
        let md = self.units[unit.0].description();
        for e in &elements {
            let ty = md.variables[e.var].ty;
            if !matches!(ty, VarType::Float64 | VarType::Int32 | VarType::Boolean) {
                return Err(config(format!("'{path}' has type {ty}, which cannot be recorded as a number")));
            }
        }
        self.validated = None;
        let member = &self.units[unit.0];
        for e in &elements {
            self.recording.add(&member.name, member.description(), unit, e.var, e.element, &e.name)?;
        }
        Ok(())
    }

    /// Ends the run with an error at the first recorded row where an element of `path` (every
    /// element of a vector) lies outside `limit`; the variable need not be recorded.
    pub fn limit(&mut self, path: &str, limit: Limit) -> Result<()> {
        let (unit, elements) = self.lookup(path)?;
        let member = &self.units[unit.0];
        let ty = member.description().variables[elements[0].var].ty;
        if !matches!(ty, VarType::Float64 | VarType::Int32 | VarType::Boolean) {
            return Err(config(format!("'{path}' has type {ty}, which a limit cannot bound")));
        }
        self.validated = None;
        self.limits.extend(elements.into_iter().map(|e| (unit, e, limit)));
        Ok(())
    }

    /// Records every numeric output of every unit.
    pub fn record_all_outputs(&mut self) -> Result<()> {
        self.validated = None;
        let recordable = |v: &Variable| {
            v.causality == Causality::Output && matches!(v.ty, VarType::Float64 | VarType::Int32 | VarType::Boolean)
        };
        // Room for a column per recordable variable at once: growing the lists copied them
        // (a twentieth of the set-up of 10^6 outputs).
        let columns = self.units.iter().map(|m| m.description().variables.iter().filter(|v| recordable(v)).count());
        self.recording.reserve(columns.sum());
        for u in 0..self.units.len() {
            let member = &self.units[u];
            let md = member.description();
            for (i, v) in md.variables.iter().enumerate() {
                if !recordable(v) {
                    continue;
                }
                // A scalar's element is named as the variable: no list of elements to build.
                if v.dimensions().is_empty() {
                    self.recording.add(&member.name, md, UnitId(u), i, 0, &v.name)?;
                    continue;
                }
                for e in variables::elements_of(md, i).map_err(config)? {
                    self.recording.add(&member.name, md, UnitId(u), e.var, e.element, &e.name)?;
                }
            }
        }
        Ok(())
    }

    /// The algebraic loop of the connections, if there is one (its connections are element
    /// connections, by the order they were made). Only the default algorithm cares.
    pub fn algebraic_loop(&self) -> Option<AlgebraicLoop> {
        plan::evaluation_order(&self.units, &self.connections).err()
    }

    /// Validates everything without building: the checks of [`ExecutionBuilder::build`], also
    /// for units added by description only.
    pub fn validate(&self) -> Result<()> {
        (self.scheme.lay_out)(self, true).map(drop)
    }

    /// Like [`ExecutionBuilder::validate`], but for a system whose stop time is not known yet:
    /// the stop time of the timing and what depends on it (the span, the number of rows, a
    /// last step shorter than a period) are not checked.
    pub fn validate_without_stop(&self) -> Result<()> {
        (self.scheme.lay_out)(self, false).map(drop)
    }

    /// Like [`ExecutionBuilder::validate`], keeping the layout for a build that follows (after
    /// [`ExecutionBuilder::replace_instance`] of the units added by description).
    pub fn validate_and_keep(&mut self) -> Result<()> {
        self.validated = Some(self.lay_out_with_stop()?);
        Ok(())
    }

    /// Puts `slave` in place of the unit added `unit`-th (a described instance, or a signal),
    /// keeping what was validated: the caller guarantees that `slave` has the unit's
    /// description. An error if the names differ.
    pub fn replace_instance(&mut self, unit: usize, slave: Box<dyn Slave>) -> Result<()> {
        let member = self.units.get_mut(unit).ok_or_else(|| config(format!("no unit #{unit}")))?;
        if member.name != slave.name() {
            return Err(config(format!("instance '{}' cannot take the place of '{}'", slave.name(), member.name)));
        }
        member.instance = Instance::Live(slave);
        Ok(())
    }

    fn lay_out_with_stop(&self) -> Result<Layout> {
        (self.scheme.lay_out)(self, true)
    }

    /// Validates everything and lays out the buffers.
    pub fn build(mut self) -> Result<Execution> {
        let layout = match self.validated.take() {
            Some(layout) => layout,
            None => self.lay_out_with_stop()?,
        };
        let connected = self.connected.iter().map(|&(u, var, element)| (u.0, var, element)).collect();
        let mut slaves = Vec::with_capacity(self.units.len());
        for member in self.units {
            match member.instance {
                Instance::Live(slave) => slaves.push((slave, member.factor)),
                Instance::Described(_) | Instance::Sketched(_) => {
                    return Err(Error::new(
                        ErrorKind::Usage,
                        format!("instance '{}' has a description but no instance to run", member.name),
                    ))
                }
            }
        }
        let units: Vec<Unit> = slaves
            .into_iter()
            .zip(layout.wanted)
            .zip(&layout.links)
            .map(|(((slave, factor), Wanted { every, at_stop }), links_in)| Unit {
                slave,
                factor,
                steps: 0,
                next_due: 0,
                wanted_next: vec![0; every.len()],
                wanted_every: every.into_iter().collect(),
                wanted_at_stop: at_stop,
                inputs_changed: true,
                sources_read: !links_in.is_empty(),
            })
            .collect();
        let mut execution = Execution {
            timing: self.timing,
            loops: self.scheme.loops,
            clock: self.clock,
            stop_tick: layout.stop_tick,
            record_factor: layout.record_factor,
            events: EventTicks::new(&units, layout.record_factor),
            units,
            order: layout.order,
            inputs: layout.inputs,
            outputs: layout.outputs,
            extras: layout.extras,
            starts: layout.starts,
            links: layout.links,
            targets: layout.targets,
            row: vec![0.0; self.recording.column_names.len()],
            output_size: layout.output_size,
            columns: layout.columns,
            limits: layout.limits,
            column_names: self.recording.column_names,
            connected,
            stage: Stage::Built,
            components: None,
            run_id: super::snapshot::new_run_id(),
        };
        if self.apart {
            execution.components = Components::of(&execution, self.threads);
        }
        Ok(execution)
    }

    /// The tick of the stop time, checked: after the start, a whole number of base steps, not
    /// too many rows, and a last step every unit can take.
    fn stop_tick(&self, record_factor: u64) -> Result<u64> {
        let t = self.timing;
        let span_ns = to_nanoseconds(t.stop, "stop time")? - self.clock.start_ns;
        if span_ns <= 0 {
            return Err(config(format!("stop time {} must be after start time {}", t.stop, t.start)));
        }
        if span_ns % self.clock.base_ns != 0 {
            return Err(config(format!(
                "the span from start {} to stop {} is not a multiple of the base step {}",
                t.start, t.stop, t.base_step
            )));
        }
        let stop_tick = (span_ns / self.clock.base_ns) as u64;
        let output_size = OutputSize::of(stop_tick, record_factor, self.recording.records.len());
        if output_size.rows > MAX_ROWS {
            let interval = t.record_interval.unwrap_or(t.base_step);
            return Err(config(format!(
                "the run would record {} rows (from {} s to {} s every {interval:?} s), more than the limit of {MAX_ROWS}: give a larger record_interval",
                output_size.rows, t.start, t.stop
            )));
        }
        for member in &self.units {
            let variable_ok =
                member.description().co_simulation.as_ref().is_none_or(|c| c.can_handle_variable_step_size);
            if stop_tick % member.factor != 0 && !variable_ok {
                return Err(config(format!(
                    "instance '{}' cannot handle a variable step size, but its last step would be shorter: the run is not a whole number of its periods",
                    member.name
                )));
            }
        }
        Ok(stop_tick)
    }

    /// Validates everything and decides the layout for algorithm `S`; without `with_stop`, the
    /// checks of the stop time are skipped and the layout spans one step of every unit.
    fn lay_out<S: Scheme>(&self, with_stop: bool) -> Result<Layout> {
        let t = self.timing;
        let record_factor = match t.record_interval {
            None => 1,
            Some(r) => self.factor("record interval", r)?,
        };
        let stop_tick = if with_stop {
            self.stop_tick(record_factor)?
        } else {
            self.units.iter().fold(record_factor, |l, m| algorithm::lcm(l, m.factor).min(1 << 40))
        };
        let output_size = OutputSize::of(stop_tick, record_factor, self.recording.records.len());
        let (order, feedthrough_of) = S::order(&self.units, &self.connections)?;

        let n = self.units.len();
        let into = plan::connections_into(n, &self.connections);
        let mut inputs = vec![Ports::default(); n];
        let mut outputs = vec![Ports::default(); n];
        let mut extras = vec![Ports::default(); n];
        // Outputs: feedthrough ones first so that reading them is one call on a prefix.
        let mut wanted: Vec<(usize, usize)> = self.connections.iter().map(|c| (c.source.0, c.output.var)).collect();
        wanted.extend(
            self.recording
                .records
                .iter()
                .filter(|r| self.units[r.unit.0].description().variables[r.var].causality == Causality::Output)
                .map(|r| (r.unit.0, r.var)),
        );
        let feedthrough: Vec<bool> = wanted
            .iter()
            .map(|&(u, var)| {
                S::FEEDTHROUGH_APART
                    && plan::is_feedthrough(&self.units, &into, &self.connections, u, var, feedthrough_of)
            })
            .collect();
        for pass_ft in [true, false] {
            for (&(u, var), &ft) in wanted.iter().zip(&feedthrough) {
                if ft == pass_ft {
                    outputs[u].add(self.units[u].description(), var, ft)?;
                }
            }
        }
        for c in &self.connections {
            inputs[c.target.0].add(self.units[c.target.0].description(), c.input.var, false)?;
        }
        // Where the value of element `element` of variable `var` of unit `u` is read from: its
        // output or input slot, or else a slot of its own among the unit's extras.
        let mut place_of = |u: usize, var: usize, element: usize| -> Result<(Place, Slot)> {
            if let Some(s) = outputs[u].slot(var, element) {
                return Ok((Place::Out, s));
            }
            if let Some(s) = inputs[u].slot(var, element) {
                return Ok((Place::In, s));
            }
            extras[u].add(self.units[u].description(), var, false)?;
            Ok((Place::Extra, extras[u].slot(var, element).ok_or_else(|| config("internal: extra slot"))?))
        };
        let mut columns: Vec<Columns> = Vec::new();
        for &Recorded { unit, var, element } in &self.recording.records {
            let u = unit.0;
            let (place, slot) = place_of(u, var, element)?;
            if !columns.last_mut().is_some_and(|c| c.absorb(u, place, slot)) {
                columns.push(Columns { unit: u, place, ty: slot.ty, from: slot.at, len: 1 });
            }
        }
        // Limits: where each limited value is, like a column of its own (not in the row).
        let mut limits = Vec::with_capacity(self.limits.len());
        for (unit, e, limit) in &self.limits {
            let u = unit.0;
            let (place, Slot { ty, at: from }) = place_of(u, e.var, e.element)?;
            let at = Columns { unit: u, place, ty, from, len: 1 };
            let name = format!("{}.{}", self.units[u].name, e.name);
            limits.push(ElementLimit { at, name, limit: *limit });
        }
        let mut links: Vec<Vec<Link>> = vec![Vec::new(); n];
        for c in &self.connections {
            let Slot { ty, at: from } = outputs[c.source.0]
                .slot(c.output.var, c.output.element)
                .ok_or_else(|| config("internal: output slot"))?;
            let Slot { at: to, .. } =
                inputs[c.target.0].slot(c.input.var, c.input.element).ok_or_else(|| config("internal: input slot"))?;
            let lcm = algorithm::lcm(self.units[c.source.0].factor, self.units[c.target.0].factor);
            links[c.target.0].push(Link { src: c.source.0, ty, from, to, len: 1, lcm, transform: c.transform });
        }
        let links: Vec<Vec<Link>> = links.into_iter().map(merge_links).collect();
        // Start values: whole variables (FMI 3.0 arrays are set as a whole) with the user's
        // elements overriding the description's start values.
        let mut starts = vec![Ports::default(); n];
        for StartValue { unit, element: e, value } in &self.starts {
            let u = unit.0;
            starts[u].add(self.units[u].description(), e.var, false)?;
            if let Some(slot) = starts[u].slot(e.var, e.element) {
                starts[u].set_value(slot, value);
            }
            if let Some(slot) = inputs[u].slot(e.var, e.element) {
                inputs[u].set_value(slot, value);
            }
        }
        // Who uses each unit's outputs when: a connection's target (as the algorithm says);
        // recorded outputs at every row, the last included.
        let mut wanted: Vec<Wanted> = vec![Wanted::default(); n];
        for (target, links_in) in links.iter().enumerate() {
            for l in links_in {
                let (every, at_stop) = S::use_of(l, self.units[target].factor);
                wanted[l.src].every.insert(every);
                wanted[l.src].at_stop |= at_stop;
            }
        }
        for c in columns.iter().chain(limits.iter().map(|l| &l.at)) {
            if c.place == Place::Out {
                wanted[c.unit].every.insert(record_factor);
                wanted[c.unit].at_stop = true;
            }
        }
        let mut targets: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); n];
        for (target, links_in) in links.iter().enumerate() {
            for l in links_in {
                targets[l.src].insert(target);
            }
        }
        Ok(Layout {
            stop_tick,
            record_factor,
            order,
            inputs,
            outputs,
            extras,
            starts,
            links,
            wanted,
            targets: targets.into_iter().map(|t| t.into_iter().collect()).collect(),
            columns,
            limits,
            output_size,
        })
    }
}
