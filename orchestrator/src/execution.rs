//! An execution owns the units of one run, the time (integer ticks of the base step) and the
//! value buffers, and drives the chosen [`Algorithm`].
//!
//! Everything that can be decided before the run is decided in [`ExecutionBuilder::build`]: per
//! unit and type the value-reference arrays and value buffers (feedthrough outputs first, so
//! reading them is one call on a prefix), the element-wise copies along connections, the
//! evaluation order, the recorded columns and when each unit's outputs are wanted. The loop
//! itself only copies numbers and calls each unit once per type and phase, and only when the
//! call matters: outputs are read when something will use them before they change again (a
//! due consumer or a recorded row), inputs are set when a value differs from the one last set.
//! Between the ticks where anything but stepping can happen (see `EventTicks`) the units due
//! at every tick just step. It does not allocate (except for String values).

use std::collections::{BTreeSet, HashMap};
use std::time::{Duration, Instant};

use crate::algorithm::{self, Algorithm};
use crate::error::{Error, ErrorKind, Result};
use crate::import::description::{Causality, ModelDescription, VarType};
use crate::observer::Observer;
use crate::slave::{Slave, StepOutcome};
use crate::time::{to_nanoseconds, Clock};
use crate::variables::{self, ElementRef, Value};

/// Start, stop, base step and record interval of a run, in seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// Start time.
    pub start: f64,
    /// Stop time; the last step ends exactly here.
    pub stop: f64,
    /// Base step: every period is an integer multiple of it.
    pub base_step: f64,
    /// Interval between recorded rows (a multiple of the base step); `None` records every base step.
    pub record_interval: Option<f64>,
    /// Tolerance handed to FMUs, if any.
    pub tolerance: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum Ty {
    F64,
    I32,
    Bool,
    Str,
}

fn ty_of(t: VarType) -> Option<Ty> {
    match t {
        VarType::Float64 => Some(Ty::F64),
        VarType::Int32 => Some(Ty::I32),
        VarType::Boolean => Some(Ty::Bool),
        VarType::String => Some(Ty::Str),
        VarType::Unsupported(_) => None,
    }
}

/// Value references and values of one type; the first `ft_vrs` references (`ft_values`
/// values) are the feedthrough outputs.
#[derive(Debug, Default, Clone)]
struct Typed<T> {
    vrs: Vec<u32>,
    values: Vec<T>,
    ft_vrs: usize,
    ft_values: usize,
}

/// The buffers of one unit in one direction.
#[derive(Debug, Default, Clone)]
struct Ports {
    f: Typed<f64>,
    i: Typed<i32>,
    b: Typed<bool>,
    s: Typed<String>,
    // Where each variable's values start, by (type, variable index).
    offsets: HashMap<usize, (Ty, usize)>,
}

impl Ports {
    fn is_empty(&self) -> bool {
        self.f.vrs.is_empty() && self.i.vrs.is_empty() && self.b.vrs.is_empty() && self.s.vrs.is_empty()
    }

    /// Whether `part` of the buffers holds anything.
    fn has(&self, part: Part) -> bool {
        match part {
            Part::All => !self.is_empty(),
            Part::Feedthrough => self.f.ft_vrs + self.i.ft_vrs + self.b.ft_vrs + self.s.ft_vrs > 0,
            Part::Rest => {
                self.f.vrs.len() > self.f.ft_vrs
                    || self.i.vrs.len() > self.i.ft_vrs
                    || self.b.vrs.len() > self.b.ft_vrs
                    || self.s.vrs.len() > self.s.ft_vrs
            }
        }
    }

    /// Adds variable `var` (all its elements) with its initial values; returns nothing if present.
    fn add(&mut self, md: &ModelDescription, var: usize, feedthrough: bool) -> Result<()> {
        if self.offsets.contains_key(&var) {
            return Ok(());
        }
        let v = &md.variables[var];
        let n = md.element_count(var)?;
        let ty = ty_of(v.ty).ok_or_else(|| Error::new(ErrorKind::Config, format!("variable '{}' has type {}, which the master does not exchange", v.name, v.ty)))?;
        macro_rules! push {
            ($typed:expr, $parse:expr) => {{
                let t = &mut $typed;
                let offset = t.values.len();
                t.vrs.push(v.vr);
                for e in 0..n {
                    t.values.push($parse(v.start.get(e).or(v.start.first())));
                }
                if feedthrough {
                    t.ft_vrs = t.vrs.len();
                    t.ft_values = t.values.len();
                }
                offset
            }};
        }
        let offset = match ty {
            Ty::F64 => push!(self.f, variables::parse_start_f64),
            Ty::I32 => push!(self.i, variables::parse_start_i32),
            Ty::Bool => push!(self.b, variables::parse_start_bool),
            Ty::Str => push!(self.s, |s: Option<&String>| s.cloned().unwrap_or_default()),
        };
        self.offsets.insert(var, (ty, offset));
        Ok(())
    }

    fn slot(&self, e: &ElementRef) -> Option<(Ty, usize)> {
        self.offsets.get(&e.var).map(|&(ty, off)| (ty, off + e.element))
    }

    fn set_value(&mut self, slot: (Ty, usize), value: &Value) {
        match slot.0 {
            Ty::F64 => self.f.values[slot.1] = value.as_f64().unwrap_or(0.0),
            Ty::I32 => self.i.values[slot.1] = value.as_i32().unwrap_or(0),
            Ty::Bool => self.b.values[slot.1] = matches!(value, Value::Bool(true)),
            Ty::Str => {
                if let Value::Str(s) = value {
                    self.s.values[slot.1] = s.clone();
                }
            }
        }
    }
}

// Inlined, as are `get_all`, `transfer` and the `Execution` methods that use them: they run for
// every unit at every event tick, where a call would cost about as much as their work.
#[inline(always)]
fn set_all(slave: &mut dyn Slave, p: &Ports) -> Result<()> {
    if !p.f.vrs.is_empty() {
        slave.set_f64(&p.f.vrs, &p.f.values)?;
    }
    if !p.i.vrs.is_empty() {
        slave.set_i32(&p.i.vrs, &p.i.values)?;
    }
    if !p.b.vrs.is_empty() {
        slave.set_bool(&p.b.vrs, &p.b.values)?;
    }
    if !p.s.vrs.is_empty() {
        slave.set_string(&p.s.vrs, &p.s.values)?;
    }
    Ok(())
}

/// Which of a unit's outputs a read covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Part {
    /// Every output.
    All,
    /// The feedthrough outputs (a prefix of the buffers).
    Feedthrough,
    /// The others (the rest of the buffers).
    Rest,
}

#[inline(always)]
fn get_all(slave: &mut dyn Slave, p: &mut Ports, part: Part) -> Result<()> {
    macro_rules! get {
        ($typed:expr, $call:ident) => {{
            let t = &mut $typed;
            if !t.vrs.is_empty() {
                let (vrs, values) = match part {
                    Part::All => (0..t.vrs.len(), 0..t.values.len()),
                    Part::Feedthrough => (0..t.ft_vrs, 0..t.ft_values),
                    Part::Rest => (t.ft_vrs..t.vrs.len(), t.ft_values..t.values.len()),
                };
                if !vrs.is_empty() {
                    slave.$call(&t.vrs[vrs], &mut t.values[values])?;
                }
            }
        }};
    }
    get!(p.f, get_f64);
    get!(p.i, get_i32);
    get!(p.b, get_bool);
    get!(p.s, get_string);
    Ok(())
}

/// A copy of `len` consecutive values from a source unit's output buffer to a target unit's
/// input buffer: the element connections between two units that are consecutive on both
/// sides (a vector, or variables laid out in the same order) make one link.
#[derive(Debug, Clone, Copy)]
struct Link {
    src: usize,
    ty: Ty,
    from: usize,
    to: usize,
    len: usize,
    lcm: u64,
}

impl Link {
    /// Extends this link by `next` if `next` continues it on both sides.
    fn absorb(&mut self, next: &Link) -> bool {
        let continues = next.src == self.src
            && next.ty == self.ty
            && next.lcm == self.lcm
            && next.from == self.from + self.len
            && next.to == self.to + self.len;
        if continues {
            self.len += next.len;
        }
        continues
    }
}

/// Element links merged into as few runs as possible. Every input element has one source, so
/// the order of the copies does not matter.
fn merge_links(mut links: Vec<Link>) -> Vec<Link> {
    links.sort_by_key(|l| (l.src, l.ty, l.from));
    let mut merged: Vec<Link> = Vec::with_capacity(links.len());
    for l in links {
        if !merged.last_mut().is_some_and(|last| last.absorb(&l)) {
            merged.push(l);
        }
    }
    merged
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Where {
    Out,
    In,
    Extra,
}

/// Recorded columns: `len` consecutive values of one of a unit's buffers, in consecutive
/// columns of the row (columns that continue each other on both sides make one).
#[derive(Debug, Clone, Copy)]
struct Columns {
    unit: usize,
    place: Where,
    ty: Ty,
    from: usize,
    len: usize,
}

impl Columns {
    /// Extends these columns by the value at `next` if it is the next one of the same buffer.
    fn absorb(&mut self, unit: usize, place: Where, (ty, at): (Ty, usize)) -> bool {
        let continues = unit == self.unit && place == self.place && ty == self.ty && at == self.from + self.len;
        if continues {
            self.len += 1;
        }
        continues
    }

    /// Writes the recorded values into `row` (as long as the columns), as numbers.
    fn write(&self, ports: &Ports, row: &mut [f64]) {
        let values = self.from..self.from + self.len;
        match self.ty {
            Ty::F64 => row.copy_from_slice(&ports.f.values[values]),
            Ty::I32 => row.iter_mut().zip(&ports.i.values[values]).for_each(|(v, x)| *v = f64::from(*x)),
            Ty::Bool => row.iter_mut().zip(&ports.b.values[values]).for_each(|(v, x)| *v = f64::from(u8::from(*x))),
            Ty::Str => row.fill(f64::NAN),
        }
    }
}

struct Unit {
    slave: Box<dyn Slave>,
    factor: u64,
    steps: u64,
    /// The tick at which its current step ends (it is due then).
    next_due: u64,
    /// When the unit's outputs are used: at every multiple of these periods (ticks) ...
    wanted_every: Vec<u64>,
    /// ... the next of which, for each, is here ...
    wanted_next: Vec<u64>,
    /// ... and at the stop time.
    wanted_at_stop: bool,
    /// Whether an input value changed since the inputs were last set.
    inputs_changed: bool,
    /// Whether a source of its connected inputs was read since they were last copied: if
    /// none was, there is nothing new to copy.
    sources_read: bool,
}

impl Unit {
    /// Whether the unit is due at tick `k` (its step ends there, and it steps again unless
    /// `last`, the stop tick, where every unit is due).
    fn is_due(&self, k: u64, last: bool) -> bool {
        k == self.next_due || last
    }

    /// Whether outputs read at tick `k` are used before the unit's next step ends (ticks
    /// `[k, min(k + factor, stop))`, or the stop tick itself), so that reading them matters.
    /// Ticks must not decrease from call to call.
    fn outputs_wanted(&mut self, k: u64, stop: u64) -> bool {
        if k >= stop {
            return self.wanted_at_stop || self.wanted_every.iter().any(|&c| stop % c == 0);
        }
        let end = (k + self.factor).min(stop);
        for (&c, next) in self.wanted_every.iter().zip(&mut self.wanted_next) {
            // The first multiple of c at or after k.
            if *next < k {
                *next = k.div_ceil(c) * c;
            }
            if *next < end {
                return true;
            }
        }
        false
    }
}

/// The ticks at which more happens than the stepping of the units due at every tick: the
/// multiples of the other units' periods, of the record interval and of every period at which
/// an every-tick unit's outputs are wanted (the stop tick is handled apart).
///
/// On any other tick the loop only steps: no unit with a longer period is due, no row is
/// recorded, no outputs are wanted, hence none are read; and since nothing was read since the
/// every-tick units last took their inputs (a unit's inputs come from sources read before it
/// in the same tick), copying them again would change nothing, so nothing is set either.
#[derive(Debug, Clone)]
struct EventTicks {
    periods: Vec<u64>,
    /// The units due at every tick, which are the only ones stepping between events.
    every_tick: Vec<usize>,
}

impl EventTicks {
    /// The event ticks of `units` recording every `record_factor` ticks.
    fn new(units: &[Unit], record_factor: u64) -> Self {
        let mut periods = BTreeSet::from([record_factor]);
        let mut every_tick = Vec::new();
        for (i, u) in units.iter().enumerate() {
            if u.factor == 1 {
                periods.extend(&u.wanted_every);
                every_tick.push(i);
            } else {
                periods.insert(u.factor);
            }
        }
        EventTicks { periods: periods.into_iter().collect(), every_tick }
    }

    /// The first event tick after `k`.
    fn next_after(&self, k: u64) -> u64 {
        self.periods.iter().map(|&p| (k / p + 1) * p).min().unwrap_or(k + 1)
    }
}

/// How many progress reports a run makes (besides the one at its end).
const PROGRESS_REPORTS: u64 = 100;

/// Collects units, start values, connections and recorded variables, then validates them into an
/// [`Execution`]. Every method fails with a message naming the culprit.
pub struct ExecutionBuilder {
    timing: Timing,
    algorithm: Algorithm,
    units: Vec<(Box<dyn Slave>, u64)>,
    names: HashMap<String, usize>,
    starts: Vec<(usize, ElementRef, Value)>,
    connections: Vec<(usize, ElementRef, usize, ElementRef)>,
    records: Vec<(usize, ElementRef)>,
    clock: Clock,
}

/// What a summary says about a unit.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitSummary {
    /// Instance name.
    pub name: String,
    /// Period in seconds.
    pub period: f64,
    /// Number of `do_step` calls.
    pub steps: u64,
}

/// What happened in a run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Wall-clock duration of the run (initialisation included).
    pub wall_time: Duration,
    /// Simulated time reached.
    pub end_time: f64,
    /// Simulated seconds per wall-clock second.
    pub real_time_factor: f64,
    /// Per unit: steps taken.
    pub units: Vec<UnitSummary>,
    /// Rows recorded.
    pub rows: u64,
    /// The unit that asked to end the simulation early, and when.
    pub terminated_by: Option<(String, f64)>,
}

impl std::fmt::Display for RunSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "simulated {} s in {:.3} s wall time (real-time factor {:.1}), {} rows recorded",
            self.end_time,
            self.wall_time.as_secs_f64(),
            self.real_time_factor,
            self.rows
        )?;
        if let Some((name, t)) = &self.terminated_by {
            writeln!(f, "instance '{name}' ended the simulation at t = {t}")?;
        }
        for u in &self.units {
            writeln!(f, "  {:<20} period {:>10} s  {:>10} steps", u.name, u.period, u.steps)?;
        }
        Ok(())
    }
}

fn config(message: impl Into<String>) -> Error {
    Error::new(ErrorKind::Config, message)
}

impl ExecutionBuilder {
    /// A builder for a run with `timing` and `algorithm`.
    pub fn new(timing: Timing, algorithm: Algorithm) -> Result<Self> {
        let base_ns = to_nanoseconds(timing.base_step, "base step")?;
        if base_ns <= 0 {
            return Err(config(format!("base step must be > 0, got {}", timing.base_step)));
        }
        let start_ns = to_nanoseconds(timing.start, "start time")?;
        Ok(ExecutionBuilder {
            timing,
            algorithm,
            units: Vec::new(),
            names: HashMap::new(),
            starts: Vec::new(),
            connections: Vec::new(),
            records: Vec::new(),
            clock: Clock { start_ns, base_ns },
        })
    }

    /// The decimation factor of `period`: an error if it is not a positive multiple of the base step.
    fn factor(&self, what: &str, period: f64) -> Result<u64> {
        let ns = to_nanoseconds(period, what)?;
        if ns <= 0 || ns % self.clock.base_ns != 0 {
            return Err(config(format!("{what} {period} s is not a positive multiple of the base step {} s", self.timing.base_step)));
        }
        Ok((ns / self.clock.base_ns) as u64)
    }

    /// Adds a unit stepping every `period` seconds; returns its index.
    pub fn add_slave(&mut self, slave: Box<dyn Slave>, period: f64) -> Result<usize> {
        let name = slave.name().to_string();
        if name.is_empty() || name.contains('.') {
            return Err(config(format!("instance name '{name}' must be non-empty and contain no '.'")));
        }
        if self.names.contains_key(&name) {
            return Err(config(format!("instance '{name}' is defined twice")));
        }
        let factor = self.factor(&format!("period of instance '{name}'"), period)?;
        if let Some(fixed) = slave.description().co_simulation.as_ref().and_then(|c| c.fixed_internal_step_size) {
            let ratio = period / fixed;
            if ratio.round() < 1.0 || (ratio - ratio.round()).abs() > 1e-9 * ratio {
                return Err(config(format!(
                    "period {period} s of instance '{name}' is not a multiple of the FMU's fixedInternalStepSize {fixed} s"
                )));
            }
        }
        self.names.insert(name, self.units.len());
        self.units.push((slave, factor));
        Ok(self.units.len() - 1)
    }

    /// Splits `inst.var` and resolves the variable's elements.
    fn lookup(&self, path: &str) -> Result<(usize, Vec<ElementRef>)> {
        let (inst, var) = path.split_once('.').ok_or_else(|| config(format!("'{path}' must be written instance.variable")))?;
        let &u = self.names.get(inst).ok_or_else(|| config(format!("unknown instance '{inst}' in '{path}'")))?;
        let md = self.units[u].0.description();
        let elements = variables::resolve(md, var).map_err(|m| config(format!("{m} in instance '{inst}'")))?;
        Ok((u, elements))
    }

    /// Gives `path` (one variable or element, or a vector) a start or parameter value; a list
    /// gives one value per element.
    pub fn set_start(&mut self, path: &str, values: &[Value]) -> Result<()> {
        let (u, elements) = self.lookup(path)?;
        if values.len() != elements.len() {
            return Err(config(format!("'{path}' has {} elements but {} values are given", elements.len(), values.len())));
        }
        let md = self.units[u].0.description();
        for (e, value) in elements.iter().zip(values) {
            let var = &md.variables[e.var];
            if !value.fits(var.ty) {
                return Err(config(format!("type mismatch: '{path}' is {} but the value is a {}", var.ty, value.type_name())));
            }
            if matches!(var.causality, Causality::Output | Causality::Independent | Causality::CalculatedParameter)
                || var.variability == crate::import::description::Variability::Constant
            {
                return Err(config(format!("'{path}' is a {} {} and cannot be given a value", var.variability.as_str(), var.causality.as_str())));
            }
        }
        for (e, value) in elements.into_iter().zip(values) {
            self.starts.push((u, e, value.clone()));
        }
        Ok(())
    }

    /// Connects output `from` to input `to`, element by element (`plant.x` -> `ctrl.x` connects
    /// every element).
    pub fn connect(&mut self, from: &str, to: &str) -> Result<()> {
        let (su, se) = self.lookup(from)?;
        let (du, de) = self.lookup(to)?;
        if se.len() != de.len() {
            return Err(config(format!("'{from}' has {} elements but '{to}' has {}", se.len(), de.len())));
        }
        let smd = self.units[su].0.description();
        let dmd = self.units[du].0.description();
        for (s, d) in se.iter().zip(&de) {
            let sv = &smd.variables[s.var];
            let dv = &dmd.variables[d.var];
            if sv.causality != Causality::Output {
                let hint = if sv.causality == Causality::Input && dv.causality == Causality::Output { " (write [output, input])" } else { "" };
                return Err(config(format!("cannot connect '{from}': '{}' is an {}, not an output{hint}", s.name, sv.causality.as_str())));
            }
            if dv.causality != Causality::Input {
                return Err(config(format!("cannot connect to '{to}': '{}' is an {}, not an input", d.name, dv.causality.as_str())));
            }
            if sv.ty != dv.ty {
                return Err(config(format!("type mismatch: '{from}' is {} but '{to}' is {}", sv.ty, dv.ty)));
            }
            if ty_of(sv.ty).is_none() {
                return Err(config(format!("'{from}' has type {}, which the master does not exchange", sv.ty)));
            }
            if let (Some(a), Some(b)) = (&sv.unit, &dv.unit) {
                if a != b {
                    return Err(config(format!("unit mismatch: '{from}' is in {a} but '{to}' is in {b}")));
                }
            }
            if self.connections.iter().any(|c| c.2 == du && c.3 == *d) {
                return Err(config(format!("input '{}' of '{to}' is already connected", d.name)));
            }
        }
        for (s, d) in se.into_iter().zip(de) {
            self.connections.push((su, s, du, d));
        }
        Ok(())
    }

    /// Records `path` (all its elements) as CSV columns named `instance.element`.
    pub fn record(&mut self, path: &str) -> Result<()> {
        let (u, elements) = self.lookup(path)?;
        let md = self.units[u].0.description();
        for e in elements {
            let ty = md.variables[e.var].ty;
            if !matches!(ty, VarType::Float64 | VarType::Int32 | VarType::Boolean) {
                return Err(config(format!("'{path}' has type {ty}, which cannot be recorded as a number")));
            }
            if !self.records.iter().any(|r| r.0 == u && r.1 == e) {
                self.records.push((u, e));
            }
        }
        Ok(())
    }

    /// Records every numeric output of every unit.
    pub fn record_all_outputs(&mut self) -> Result<()> {
        for u in 0..self.units.len() {
            let md = self.units[u].0.description();
            let mut wanted = Vec::new();
            for (i, v) in md.variables.iter().enumerate() {
                if v.causality == Causality::Output && matches!(v.ty, VarType::Float64 | VarType::Int32 | VarType::Boolean) {
                    wanted.extend(variables::elements_of(md, i).map_err(config)?);
                }
            }
            for e in wanted {
                if !self.records.iter().any(|r| r.0 == u && r.1 == e) {
                    self.records.push((u, e));
                }
            }
        }
        Ok(())
    }

    /// The connections (by the order they were added) that form an algebraic loop, with a
    /// description of the loop, if there is one. Only the default algorithm cares.
    pub fn algebraic_loop(&self) -> Option<(Vec<usize>, String)> {
        self.plan_order().err()
    }

    /// Whether output `out` of unit `u` depends directly on a connected input.
    fn is_feedthrough(&self, u: usize, out: usize) -> bool {
        let md = self.units[u].0.description();
        self.connections.iter().filter(|c| c.2 == u).any(|c| md.output_depends_on(out, c.3.var))
    }

    /// Evaluation order of units for the default algorithm, or the connections of a loop.
    fn plan_order(&self) -> std::result::Result<Vec<usize>, (Vec<usize>, String)> {
        // Variable-level graph: nodes are (unit, variable); edges follow connections and the
        // FMUs' declared output dependencies.
        let mut node_of: HashMap<(usize, usize), usize> = HashMap::new();
        let mut nodes: Vec<(usize, usize)> = Vec::new();
        let mut node = |key: (usize, usize), nodes: &mut Vec<(usize, usize)>| -> usize {
            *node_of.entry(key).or_insert_with(|| {
                nodes.push(key);
                nodes.len() - 1
            })
        };
        let mut edges: Vec<BTreeSet<usize>> = Vec::new();
        let mut edge_connection: HashMap<(usize, usize), usize> = HashMap::new();
        for (ci, c) in self.connections.iter().enumerate() {
            let a = node((c.0, c.1.var), &mut nodes);
            let b = node((c.2, c.3.var), &mut nodes);
            edges.resize(nodes.len(), BTreeSet::new());
            edges[a].insert(b);
            edge_connection.entry((a, b)).or_insert(ci);
        }
        let snapshot = nodes.clone();
        for (i, &(u, var)) in snapshot.iter().enumerate() {
            let md = self.units[u].0.description();
            if md.variables[var].causality != Causality::Input {
                continue;
            }
            for (j, &(u2, out)) in snapshot.iter().enumerate() {
                if u2 == u && md.variables[out].causality == Causality::Output && md.output_depends_on(out, var) {
                    edges[i].insert(j);
                }
            }
        }
        let adjacency: Vec<Vec<usize>> = edges.iter().map(|s| s.iter().copied().collect()).collect();
        if let Some(cycle) = algorithm::find_cycle(&adjacency) {
            let mut involved = Vec::new();
            let mut names = Vec::new();
            for (k, &n) in cycle.iter().enumerate() {
                let (u, var) = nodes[n];
                names.push(format!("{}.{}", self.units[u].0.name(), self.units[u].0.description().variables[var].name));
                let next = cycle[(k + 1) % cycle.len()];
                if let Some(&ci) = edge_connection.get(&(n, next)) {
                    involved.push(ci);
                }
            }
            names.push(names[0].clone());
            return Err((involved, format!("algebraic loop between direct-feedthrough outputs: {}", names.join(" -> "))));
        }
        // Unit-level graph: u -> v when a feedthrough output of u feeds v.
        let n = self.units.len();
        let mut unit_edges: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); n];
        let mut unit_connection: HashMap<(usize, usize), usize> = HashMap::new();
        for (ci, c) in self.connections.iter().enumerate() {
            if c.0 != c.2 && self.is_feedthrough(c.0, c.1.var) {
                unit_edges[c.0].insert(c.2);
                unit_connection.entry((c.0, c.2)).or_insert(ci);
            }
        }
        let adjacency: Vec<Vec<usize>> = unit_edges.iter().map(|s| s.iter().copied().collect()).collect();
        algorithm::topological_order(&adjacency).map_err(|cycle| {
            let names: Vec<&str> = cycle.iter().map(|&u| self.units[u].0.name()).collect();
            let involved = (0..cycle.len()).filter_map(|k| unit_connection.get(&(cycle[k], cycle[(k + 1) % cycle.len()])).copied()).collect();
            (involved, format!("instances {} feed each other through direct-feedthrough outputs; the default algorithm cannot order them (use jacobi)", names.join(", ")))
        })
    }

    /// Validates everything and lays out the buffers.
    pub fn build(self) -> Result<Execution> {
        let t = self.timing;
        let span_ns = to_nanoseconds(t.stop, "stop time")? - self.clock.start_ns;
        if span_ns <= 0 {
            return Err(config(format!("stop time {} must be after start time {}", t.stop, t.start)));
        }
        if span_ns % self.clock.base_ns != 0 {
            return Err(config(format!("the span from start {} to stop {} is not a multiple of the base step {}", t.start, t.stop, t.base_step)));
        }
        let stop_tick = (span_ns / self.clock.base_ns) as u64;
        let record_factor = match t.record_interval {
            None => 1,
            Some(r) => self.factor("record interval", r)?,
        };
        for (slave, factor) in &self.units {
            let variable_ok = slave.description().co_simulation.as_ref().is_none_or(|c| c.can_handle_variable_step_size);
            if stop_tick % factor != 0 && !variable_ok {
                return Err(config(format!(
                    "instance '{}' cannot handle a variable step size, but its last step would be shorter: the run is not a whole number of its periods",
                    slave.name()
                )));
            }
        }
        let order = match self.algorithm {
            Algorithm::Default => self.plan_order().map_err(|(_, m)| Error::new(ErrorKind::AlgebraicLoop, m))?,
            Algorithm::Jacobi => (0..self.units.len()).collect(),
        };

        let n = self.units.len();
        let mut inputs = vec![Ports::default(); n];
        let mut outputs = vec![Ports::default(); n];
        let mut extras = vec![Ports::default(); n];
        // Outputs: feedthrough ones first so that reading them is one call on a prefix.
        for pass_ft in [true, false] {
            let mut wanted: Vec<(usize, usize)> = self.connections.iter().map(|c| (c.0, c.1.var)).collect();
            wanted.extend(self.records.iter().filter(|r| self.units[r.0].0.description().variables[r.1.var].causality == Causality::Output).map(|r| (r.0, r.1.var)));
            for (u, var) in wanted {
                let ft = self.algorithm == Algorithm::Default && self.is_feedthrough(u, var);
                if ft == pass_ft {
                    outputs[u].add(self.units[u].0.description(), var, ft)?;
                }
            }
        }
        for c in &self.connections {
            inputs[c.2].add(self.units[c.2].0.description(), c.3.var, false)?;
        }
        let mut columns: Vec<Columns> = Vec::new();
        let mut column_names = Vec::new();
        for (u, e) in &self.records {
            let md = self.units[*u].0.description();
            let (place, slot) = if let Some(s) = outputs[*u].slot(e) {
                (Where::Out, s)
            } else if let Some(s) = inputs[*u].slot(e) {
                (Where::In, s)
            } else {
                extras[*u].add(md, e.var, false)?;
                (Where::Extra, extras[*u].slot(e).ok_or_else(|| config("internal: extra slot"))?)
            };
            if !columns.last_mut().is_some_and(|c| c.absorb(*u, place, slot)) {
                columns.push(Columns { unit: *u, place, ty: slot.0, from: slot.1, len: 1 });
            }
            column_names.push(format!("{}.{}", self.units[*u].0.name(), e.name));
        }
        let mut links: Vec<Vec<Link>> = vec![Vec::new(); n];
        for c in &self.connections {
            let (ty, from) = outputs[c.0].slot(&c.1).ok_or_else(|| config("internal: output slot"))?;
            let (_, to) = inputs[c.2].slot(&c.3).ok_or_else(|| config("internal: input slot"))?;
            let lcm = algorithm::lcm(self.units[c.0].1, self.units[c.2].1);
            links[c.2].push(Link { src: c.0, ty, from, to, len: 1, lcm });
        }
        let links: Vec<Vec<Link>> = links.into_iter().map(merge_links).collect();
        // Start values: whole variables (FMI 3.0 arrays are set as a whole) with the user's
        // elements overriding the description's start values.
        let mut starts = vec![Ports::default(); n];
        for (u, e, value) in &self.starts {
            let md = self.units[*u].0.description();
            starts[*u].add(md, e.var, false)?;
            if let Some(slot) = starts[*u].slot(e) {
                starts[*u].set_value(slot, value);
            }
            if let Some(slot) = inputs[*u].slot(e) {
                inputs[*u].set_value(slot, value);
            }
        }
        // Who uses each unit's outputs when: a connection's target at its due ticks (default)
        // or at the common instants (Jacobi); recorded outputs at every row, the last included.
        let mut wanted: Vec<(BTreeSet<u64>, bool)> = vec![(BTreeSet::new(), false); n];
        for (target, links_in) in links.iter().enumerate() {
            for l in links_in {
                let period = match self.algorithm {
                    Algorithm::Default => self.units[target].1,
                    Algorithm::Jacobi => l.lcm,
                };
                wanted[l.src].0.insert(period);
                wanted[l.src].1 |= self.algorithm == Algorithm::Default;
            }
        }
        for c in &columns {
            if matches!(c.place, Where::Out) {
                wanted[c.unit].0.insert(record_factor);
                wanted[c.unit].1 = true;
            }
        }
        let mut targets: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); n];
        for (target, links_in) in links.iter().enumerate() {
            for l in links_in {
                targets[l.src].insert(target);
            }
        }
        let units: Vec<Unit> = self
            .units
            .into_iter()
            .zip(wanted)
            .zip(&links)
            .map(|(((slave, factor), (every, at_stop)), links_in)| Unit {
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
        Ok(Execution {
            timing: t,
            algorithm: self.algorithm,
            clock: self.clock,
            stop_tick,
            record_factor,
            events: EventTicks::new(&units, record_factor),
            units,
            order,
            inputs,
            outputs,
            extras,
            starts,
            links,
            targets: targets.into_iter().map(|t| t.into_iter().collect()).collect(),
            row: vec![0.0; column_names.len()],
            columns,
            column_names,
        })
    }
}

/// Time reached, rows recorded, and the unit that ended the run early (with its time).
type LoopOutcome = (f64, u64, Option<(String, f64)>);

/// The first unit that asked to end the run, and the time it reached.
type EndedBy = Option<(usize, f64)>;

/// What the steps of one tick tell the loop.
#[derive(Debug, Default)]
struct TickEnd {
    /// The time of the next tick, if a step ended there (so it need not be computed again).
    next_time: Option<f64>,
    ended_by: EndedBy,
}

/// A validated run, ready to go.
pub struct Execution {
    timing: Timing,
    algorithm: Algorithm,
    clock: Clock,
    stop_tick: u64,
    record_factor: u64,
    events: EventTicks,
    units: Vec<Unit>,
    order: Vec<usize>,
    inputs: Vec<Ports>,
    outputs: Vec<Ports>,
    extras: Vec<Ports>,
    starts: Vec<Ports>,
    links: Vec<Vec<Link>>,
    /// Per unit, the units its outputs feed.
    targets: Vec<Vec<usize>>,
    columns: Vec<Columns>,
    column_names: Vec<String>,
    row: Vec<f64>,
}

/// Copies the values of `links` into `inputs`; with `tick`, only links due at that tick.
/// Returns whether any value changed (bit for bit, so that -0.0 and NaN payloads count).
#[inline(always)]
fn transfer(links: &[Link], outputs: &[Ports], inputs: &mut Ports, tick: Option<u64>) -> bool {
    let mut changed = false;
    for l in links {
        if let Some(k) = tick {
            if k % l.lcm != 0 {
                continue;
            }
        }
        let src = &outputs[l.src];
        let (from, to) = (l.from..l.from + l.len, l.to..l.to + l.len);
        changed |= match l.ty {
            Ty::F64 => copy_bits(&src.f.values[from], &mut inputs.f.values[to]),
            Ty::I32 => copy_changed(&src.i.values[from], &mut inputs.i.values[to]),
            Ty::Bool => copy_changed(&src.b.values[from], &mut inputs.b.values[to]),
            Ty::Str => copy_strings(&src.s.values[from], &mut inputs.s.values[to]),
        };
    }
    changed
}

/// Copies `from` into `to` if they differ bit for bit; whether they did.
fn copy_bits(from: &[f64], to: &mut [f64]) -> bool {
    let changed = from.iter().zip(&*to).any(|(a, b)| a.to_bits() != b.to_bits());
    if changed {
        to.copy_from_slice(from);
    }
    changed
}

/// Copies `from` into `to` if they differ; whether they did.
fn copy_changed<T: Copy + PartialEq>(from: &[T], to: &mut [T]) -> bool {
    let changed = from != to;
    if changed {
        to.copy_from_slice(from);
    }
    changed
}

/// Copies the strings of `from` that differ into `to` (reusing its buffers); whether any did.
fn copy_strings(from: &[String], to: &mut [String]) -> bool {
    let mut changed = false;
    for (a, b) in from.iter().zip(to) {
        if a != b {
            changed = true;
            b.clone_from(a);
        }
    }
    changed
}

impl Execution {
    /// Names of the recorded columns, in order.
    pub fn column_names(&self) -> &[String] {
        &self.column_names
    }

    /// Number of base steps in the run.
    pub fn total_ticks(&self) -> u64 {
        self.stop_tick
    }

    fn name(&self, u: usize) -> String {
        self.units[u].slave.name().to_string()
    }

    /// Runs from start to stop, feeding `observers`. Whatever happens, every observer's
    /// `finish` is called, so recorded rows are kept when a unit fails.
    pub fn run(mut self, observers: &mut [&mut dyn Observer]) -> Result<RunSummary> {
        let wall = Instant::now();
        let mut result = Ok((self.timing.start, 0u64, None));
        for o in observers.iter_mut() {
            if let Err(e) = o.start(&self.column_names) {
                result = Err(e);
                break;
            }
        }
        if result.is_ok() {
            result = self.run_loop(observers);
        }
        for o in observers.iter_mut() {
            let finished = o.finish();
            if let (Ok(_), Err(e)) = (&result, finished) {
                result = Err(e);
            }
        }
        let (end_time, rows, terminated_by) = result?;
        // Terminate politely; a failing terminate after a good run is still an error.
        for u in 0..self.units.len() {
            let name = self.name(u);
            self.units[u].slave.terminate().map_err(|e| e.with_instance(&name).at_time(end_time))?;
        }
        let wall_time = wall.elapsed();
        let simulated = end_time - self.timing.start;
        Ok(RunSummary {
            wall_time,
            end_time,
            real_time_factor: simulated / wall_time.as_secs_f64().max(1e-9),
            units: self
                .units
                .iter()
                .map(|u| UnitSummary {
                    name: u.slave.name().to_string(),
                    period: u.factor as f64 * self.timing.base_step,
                    steps: u.steps,
                })
                .collect(),
            rows,
            terminated_by,
        })
    }

    fn initialize(&mut self) -> Result<()> {
        let t0 = self.timing.start;
        let n = self.units.len();
        for u in 0..n {
            let name = self.name(u);
            let ctx = |e: Error| e.with_instance(&name).at_time(t0);
            set_all(self.units[u].slave.as_mut(), &self.starts[u]).map_err(ctx)?;
            self.units[u].slave.enter_initialization(t0, Some(self.timing.stop), self.timing.tolerance).map_err(ctx)?;
        }
        match self.algorithm {
            Algorithm::Default => {
                // Sweep in dependency order until outputs settle (one sweep when declared
                // dependencies are complete; more when an FMU says "depends on everything").
                for sweep in 0..n.max(1) {
                    let before: Vec<Vec<f64>> = self.outputs.iter().map(|p| p.f.values.clone()).collect();
                    for k in 0..self.order.len() {
                        let u = self.order[k];
                        self.exchange_into(u, None)?;
                        self.read_outputs(u, Part::All, t0)?;
                    }
                    let settled = self.outputs.iter().zip(&before).all(|(p, b)| p.f.values == *b);
                    if sweep > 0 && settled {
                        break;
                    }
                }
            }
            Algorithm::Jacobi => {
                // libcosim: N iterations of (set inputs, get outputs) for every unit, each
                // followed by a transfer along all connections.
                for _ in 0..n {
                    for u in 0..n {
                        self.set_inputs(u, t0)?;
                        self.read_outputs(u, Part::All, t0)?;
                    }
                    for u in 0..n {
                        self.units[u].inputs_changed |= transfer(&self.links[u], &self.outputs, &mut self.inputs[u], None);
                    }
                }
            }
        }
        for u in 0..n {
            let name = self.name(u);
            self.units[u].slave.exit_initialization().map_err(|e| e.with_instance(&name).at_time(t0))?;
        }
        for u in 0..n {
            self.read_outputs(u, Part::All, t0)?;
        }
        if self.algorithm == Algorithm::Jacobi {
            for u in 0..n {
                self.units[u].inputs_changed |= transfer(&self.links[u], &self.outputs, &mut self.inputs[u], None);
            }
        }
        Ok(())
    }

    /// Sets unit `u`'s connected inputs, unless none changed since they were last set (an FMU
    /// holds its inputs, so setting the same values again would change nothing).
    #[inline(always)]
    fn set_inputs(&mut self, u: usize, t: f64) -> Result<()> {
        let unit = &mut self.units[u];
        if !unit.inputs_changed || self.inputs[u].is_empty() {
            return Ok(());
        }
        set_all(unit.slave.as_mut(), &self.inputs[u]).map_err(|e| e.with_instance(unit.slave.name()).at_time(t))?;
        unit.inputs_changed = false;
        Ok(())
    }

    /// Reads `part` of unit `u`'s outputs (nothing, and no call, when that part is empty).
    #[inline(always)]
    fn read_outputs(&mut self, u: usize, part: Part, t: f64) -> Result<()> {
        if !self.outputs[u].has(part) {
            return Ok(());
        }
        let unit = &mut self.units[u];
        get_all(unit.slave.as_mut(), &mut self.outputs[u], part).map_err(|e| e.with_instance(unit.slave.name()).at_time(t))?;
        for &target in &self.targets[u] {
            self.units[target].sources_read = true;
        }
        Ok(())
    }

    /// Copies every connected input of unit `u` from its sources, unless no source was read
    /// since the last copy.
    fn transfer_all_into(&mut self, u: usize) {
        let unit = &mut self.units[u];
        if unit.sources_read {
            unit.sources_read = false;
            unit.inputs_changed |= transfer(&self.links[u], &self.outputs, &mut self.inputs[u], None);
        }
    }

    /// Default algorithm, one unit: copy its connected inputs, set them, read feedthrough
    /// outputs (if anything uses them before the unit's next step ends).
    /// `tick` is the tick and its time while stepping, `None` in initialisation.
    #[inline(always)]
    fn exchange_into(&mut self, u: usize, tick: Option<(u64, f64)>) -> Result<()> {
        let t = tick.map_or(self.timing.start, |(_, t)| t);
        self.transfer_all_into(u);
        self.set_inputs(u, t)?;
        if let Some((k, _)) = tick {
            if self.outputs[u].has(Part::Feedthrough) && self.units[u].outputs_wanted(k, self.stop_tick) {
                self.read_outputs(u, Part::Feedthrough, t)?;
            }
        }
        Ok(())
    }

    fn record(&mut self, t: f64, observers: &mut [&mut dyn Observer]) -> Result<()> {
        for u in 0..self.units.len() {
            if !self.extras[u].is_empty() {
                get_all(self.units[u].slave.as_mut(), &mut self.extras[u], Part::All)
                    .map_err(|e| e.with_instance(self.units[u].slave.name()).at_time(t))?;
            }
        }
        let mut at = 0;
        for c in &self.columns {
            let ports = match c.place {
                Where::Out => &self.outputs[c.unit],
                Where::In => &self.inputs[c.unit],
                Where::Extra => &self.extras[c.unit],
            };
            c.write(ports, &mut self.row[at..at + c.len]);
            at += c.len;
        }
        for o in observers.iter_mut() {
            o.record(t, &self.row)?;
        }
        Ok(())
    }

    /// Steps 1 and 2 of tick `k` (time `t`): read the outputs of the units whose step ended,
    /// then move values along the connections.
    fn exchange(&mut self, k: u64, t: f64, last: bool) -> Result<()> {
        // 1. Outputs of units whose step ended now, if anything uses them. The default
        // algorithm reads feedthrough outputs in step 2, once the unit's inputs are set.
        if k > 0 {
            let part = if self.algorithm == Algorithm::Default { Part::Rest } else { Part::All };
            for u in 0..self.units.len() {
                if self.units[u].is_due(k, last) && self.units[u].outputs_wanted(k, self.stop_tick) {
                    self.read_outputs(u, part, t)?;
                }
            }
        }
        // 2. Exchange.
        match self.algorithm {
            Algorithm::Default => {
                for i in 0..self.order.len() {
                    let u = self.order[i];
                    if self.units[u].is_due(k, last) {
                        self.exchange_into(u, Some((k, t)))?;
                    }
                }
            }
            Algorithm::Jacobi => {
                for u in 0..self.units.len() {
                    self.units[u].inputs_changed |= transfer(&self.links[u], &self.outputs, &mut self.inputs[u], Some(k));
                }
            }
        }
        Ok(())
    }

    /// Step 4 for unit `u` at tick `k` (time `t`): it steps to the end of its period (cut at
    /// the stop time), and `tick` learns when that is and whether it asked to end the run.
    fn step(&mut self, u: usize, k: u64, t: f64, tick: &mut TickEnd) -> Result<()> {
        if self.algorithm == Algorithm::Jacobi {
            self.set_inputs(u, t)?;
        }
        let unit = &mut self.units[u];
        let end = (k + unit.factor).min(self.stop_tick);
        let t_end = self.clock.time(end);
        if end == k + 1 {
            tick.next_time = Some(t_end);
        }
        let outcome = unit.slave.do_step(t, t_end - t).map_err(|e| e.with_instance(unit.slave.name()).at_time(t))?;
        unit.steps += 1;
        unit.next_due = k + unit.factor;
        if let StepOutcome::Terminated { reached } = outcome {
            tick.ended_by.get_or_insert((u, reached));
        }
        Ok(())
    }

    /// Ticks `from..to` (time `t` at `from`), none of them an event tick: the every-tick units
    /// step, tick after tick, until `to` or until one asks to end the run. Returns the tick
    /// and time reached, and who asked to end the run and the time it reached.
    fn step_between_events(&mut self, from: u64, to: u64, mut t: f64) -> Result<(u64, f64, EndedBy)> {
        if let [u] = self.events.every_tick[..] {
            // A lone every-tick unit steps the whole stretch with one call.
            let unit = &mut self.units[u];
            let (k, outcome) = unit.slave.do_steps(self.clock, from..to).map_err(|e| e.with_instance(unit.slave.name()))?;
            unit.steps += k - from;
            unit.next_due = k;
            let ended_by = match outcome {
                StepOutcome::Complete => None,
                StepOutcome::Terminated { reached } => Some((u, reached)),
            };
            return Ok((k, self.clock.time(k), ended_by));
        }
        let mut k = from;
        let mut ended_by = None;
        while k < to && ended_by.is_none() {
            let t_end = self.clock.time(k + 1);
            for &u in &self.events.every_tick {
                let unit = &mut self.units[u];
                // Nothing changed an input since the last event tick (see `EventTicks`).
                debug_assert!(!unit.inputs_changed || self.inputs[u].is_empty());
                let outcome = unit.slave.do_step(t, t_end - t).map_err(|e| e.with_instance(unit.slave.name()).at_time(t))?;
                if let StepOutcome::Terminated { reached } = outcome {
                    ended_by.get_or_insert((u, reached));
                }
            }
            t = t_end;
            k += 1;
        }
        // Counted once for the stretch (a failed step ends the run, and the counts with it).
        for &u in &self.events.every_tick {
            self.units[u].steps += k - from;
            self.units[u].next_due = k;
        }
        Ok((k, t, ended_by))
    }

    /// The loop; returns the time reached, the rows recorded and who ended the run early.
    fn run_loop(&mut self, observers: &mut [&mut dyn Observer]) -> Result<LoopOutcome> {
        self.initialize()?;
        let n = self.stop_tick;
        let mut rows = 0u64;
        // Due ticks are kept as counters (the next due tick of each unit, the next row, the
        // next event, the next progress report) rather than tested by division at every tick.
        let mut next_row = 0u64;
        let mut next_event = 0u64;
        let progress_every = (n / PROGRESS_REPORTS).max(1);
        let mut next_progress = progress_every.min(n);
        // The tick to do next and its time.
        let mut k = 0u64;
        let mut t = self.clock.time(0);
        loop {
            let ended_by;
            if k == next_event || k == n {
                let last = k == n;
                self.exchange(k, t, last)?;
                // 3. Record the values at t_k.
                if k == next_row || last {
                    self.record(t, observers)?;
                    rows += 1;
                    next_row += self.record_factor;
                }
                if last {
                    break;
                }
                next_event = self.events.next_after(k).min(n);
                // 4. Every due unit steps.
                let mut tick = TickEnd::default();
                for u in 0..self.units.len() {
                    if self.units[u].next_due == k {
                        self.step(u, k, t, &mut tick)?;
                    }
                }
                ended_by = tick.ended_by;
                k += 1;
                t = tick.next_time.unwrap_or_else(|| self.clock.time(k));
            } else {
                // Up to the next event (or progress report) only the every-tick units step.
                (k, t, ended_by) = self.step_between_events(k, next_event.min(next_progress), t)?;
            }
            if k == next_progress || ended_by.is_some() {
                for o in observers.iter_mut() {
                    o.progress(k, n);
                }
                next_progress = (next_progress + progress_every).min(n);
            }
            if let Some((u, reached)) = ended_by {
                // Keep the values the units reached: read the outputs of those that stepped.
                let stepped = k - 1;
                for v in 0..self.units.len() {
                    if self.units[v].next_due == stepped + self.units[v].factor {
                        self.read_outputs(v, Part::All, reached)?;
                    }
                }
                self.record(reached, observers)?;
                return Ok((reached, rows + 1, Some((self.name(u), reached))));
            }
        }
        Ok((self.clock.time(n), rows, None))
    }
}
