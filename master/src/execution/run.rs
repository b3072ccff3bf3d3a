//! The run: an [`Execution`] owns the units of one run, the time (integer ticks of the base
//! step) and the value buffers laid out by the builder, and drives the algorithm tick by
//! tick. The loop only copies numbers and calls each unit once per type and phase, and only
//! when the call matters: outputs are read when something will use them before they change
//! again (a due consumer or a recorded row), inputs are set when a value differs from the one
//! last set. Between the ticks where anything but stepping can happen (see `EventTicks`) the
//! units due at every tick just step. It does not allocate (except for String values).

use std::collections::BTreeSet;
use std::time::Instant;

use super::components::Components;
use super::layout::{get_all, set_all, transfer, Columns, Link, Part, Ports};
use super::limit::ElementLimit;
use super::output_size::OutputSize;
use super::setup::Timing;
use super::summary::{RunSummary, UnitSummary};
use super::unit::{EventTicks, Unit};
use crate::column_names::ColumnNames;
use crate::observer::Observer;
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::time::Clock;

/// How many progress reports a run makes (besides the one at its end).
pub(super) const PROGRESS_REPORTS: u64 = 100;

/// A validated run, ready to go.
pub struct Execution {
    pub(super) timing: Timing,
    /// The loops of the run's algorithm.
    pub(super) loops: Loops,
    pub(super) clock: Clock,
    pub(super) stop_tick: u64,
    pub(super) record_factor: u64,
    pub(super) events: EventTicks,
    pub(super) units: Vec<Unit>,
    pub(super) order: Vec<usize>,
    pub(super) inputs: Vec<Ports>,
    pub(super) outputs: Vec<Ports>,
    pub(super) extras: Vec<Ports>,
    pub(super) starts: Vec<Ports>,
    pub(super) links: Vec<Vec<Link>>,
    /// Per unit, the units its outputs feed.
    pub(super) targets: Vec<Vec<usize>>,
    pub(super) columns: Vec<Columns>,
    pub(super) column_names: ColumnNames,
    /// The limits, looked at with every recorded row.
    pub(super) limits: Vec<ElementLimit>,
    pub(super) row: Vec<f64>,
    pub(super) output_size: OutputSize,
    /// The input elements fed by a connection, as (unit, variable, element).
    pub(super) connected: BTreeSet<(usize, usize, usize)>,
    pub(super) stage: Stage,
    /// Its connected components, if it has more than one: each is then stepped apart.
    pub(super) components: Option<Components>,
    /// Which run this is, so that a saved state goes back only into the run that saved it.
    pub(super) run_id: u64,
}

/// The initialisation and the loop of a run's algorithm, each monomorphised for it: picked
/// once when the run is built, called once per [`Execution::start`] and per
/// [`Execution::advance_to`] (never per tick).
#[derive(Clone, Copy)]
pub(super) struct Loops {
    /// Initialises every unit.
    pub(super) initialize: fn(&mut Execution) -> Result<()>,
    /// The loop from a cursor to a tick.
    pub(super) run: RunLoop,
}

/// The loop of a run from `cursor` to a tick: `None` when paused there, else how the run ended.
pub(super) type RunLoop = fn(&mut Execution, &mut Cursor, u64, &mut [&mut dyn Observer]) -> Result<Option<Ended>>;

/// Where a run stands between calls of [`Execution::advance_to`].
#[derive(Debug, Clone, Default)]
pub(super) enum Stage {
    /// Built, not initialised.
    #[default]
    Built,
    /// Initialised; paused at the start of a tick, before anything happened at it.
    Running(Cursor),
    /// It reached its stop time or a unit ended it.
    Ended(Ended),
    /// A call failed, at this time if it is known (else where the run stood); the run cannot
    /// go on.
    Failed(f64),
}

/// The tick to do next and its time, the rows recorded so far, and the next tick of each
/// counted event (rows, event ticks, progress reports).
#[derive(Debug, Clone, Copy)]
pub(super) struct Cursor {
    pub(super) k: u64,
    pub(super) t: f64,
    pub(super) rows: u64,
    pub(super) next_row: u64,
    pub(super) next_event: u64,
    pub(super) progress_every: u64,
    pub(super) next_progress: u64,
    /// When the run started, for the summary's wall time.
    pub(super) wall: Instant,
}

/// How a run ended: the time reached, the rows recorded and the unit that ended it early.
#[derive(Debug, Clone)]
pub(super) struct Ended {
    pub(super) end_time: f64,
    pub(super) rows: u64,
    pub(super) terminated_by: Option<(String, f64)>,
    /// The tick of the last steps: the one at which a unit asked to end the run, or the stop tick.
    pub(super) tick: u64,
    pub(super) wall: Instant,
}

/// What [`Execution::advance_to`] reached.
#[derive(Debug, Clone, PartialEq)]
pub enum Advance {
    /// Paused at this time, before anything happened at it: values can be read and unconnected
    /// inputs set before the next call.
    Paused(f64),
    /// The run is over: it reached its stop time, or a unit (named, with the time it reached)
    /// ended it early.
    Ended {
        /// The time reached.
        time: f64,
        /// The unit that asked to end the run, if one did.
        terminated_by: Option<String>,
    },
}

impl Execution {
    /// The units' instance names, in the order they were added.
    pub fn unit_names(&self) -> Vec<String> {
        self.units.iter().map(|u| u.slave.name().to_string()).collect()
    }

    /// Names of the recorded columns, in order.
    pub fn column_names(&self) -> &ColumnNames {
        &self.column_names
    }

    /// How large the results will be if the run reaches its stop time.
    pub fn output_size(&self) -> OutputSize {
        self.output_size
    }

    pub(super) fn name(&self, u: usize) -> String {
        self.units[u].slave.name().to_string()
    }

    /// Runs from start to stop, feeding `observers`. Whatever happens, every observer's
    /// `finish` is called, so recorded rows are kept when a unit fails.
    pub fn run(mut self, observers: &mut [&mut dyn Observer]) -> Result<RunSummary> {
        let end = self.stop_tick + 1;
        let result = self.start(observers).and_then(|()| self.advance_to_tick(end, observers));
        self.finish(result.map(|_| ()), observers)
    }

    /// Starts the run: the observers learn the columns, the units are initialised. Then
    /// [`Execution::advance_to`] runs it piece by piece and [`Execution::finish`] ends it.
    pub fn start(&mut self, observers: &mut [&mut dyn Observer]) -> Result<()> {
        if !matches!(self.stage, Stage::Built) {
            return Err(Error::new(ErrorKind::Usage, "the run has already started"));
        }
        let wall = Instant::now();
        self.stage = Stage::Failed(self.timing.start);
        for o in observers.iter_mut() {
            o.start(&self.column_names)?;
        }
        (self.loops.initialize)(self)?;
        let progress_every = (self.stop_tick / PROGRESS_REPORTS).max(1);
        self.stage = Stage::Running(Cursor {
            k: 0,
            t: self.clock.time(0),
            rows: 0,
            next_row: 0,
            next_event: 0,
            progress_every,
            next_progress: progress_every.min(self.stop_tick),
            wall,
        });
        Ok(())
    }

    /// The stop time.
    pub fn stop_time(&self) -> f64 {
        self.timing.stop
    }

    /// The time the run has reached: where it is paused, where it ended, or where it failed.
    pub fn time(&self) -> f64 {
        match &self.stage {
            Stage::Running(c) => c.t,
            Stage::Ended(e) => e.end_time,
            Stage::Failed(t) => *t,
            Stage::Built => self.timing.start,
        }
    }

    /// Runs on to `time` (a whole number of base steps, at most the stop time) and pauses
    /// there, before anything happens at that tick: its outputs are then those of the steps
    /// that ended there, and inputs written now take part in the exchange at it. Called again
    /// when paused at the stop time, it does the last tick and ends the run.
    pub fn advance_to(&mut self, time: f64, observers: &mut [&mut dyn Observer]) -> Result<Advance> {
        let at = match &self.stage {
            Stage::Running(c) => c.k,
            _ => 0,
        };
        let tick = self.tick_of(time, at)?;
        // Past the stop tick: the loop never pauses, it ends.
        let target = if tick == at && tick == self.stop_tick { tick + 1 } else { tick };
        self.advance_to_tick(target, observers)
    }

    fn advance_to_tick(&mut self, target: u64, observers: &mut [&mut dyn Observer]) -> Result<Advance> {
        let mut cursor = match &self.stage {
            Stage::Running(c) => *c,
            Stage::Ended(e) => {
                return Ok(Advance::Ended {
                    time: e.end_time,
                    terminated_by: e.terminated_by.as_ref().map(|(n, _)| n.clone()),
                })
            }
            Stage::Built => return Err(Error::new(ErrorKind::Usage, "the run has not started")),
            Stage::Failed(_) => return Err(Error::new(ErrorKind::Usage, "the run failed and cannot go on")),
        };
        self.stage = Stage::Failed(cursor.t);
        let result = if self.components.is_some() {
            self.run_apart(&mut cursor, target, observers)
        } else {
            (self.loops.run)(self, &mut cursor, target, observers)
        };
        let ended = result.inspect_err(|e| {
            if let Some(t) = e.time() {
                self.stage = Stage::Failed(t);
            }
        })?;
        match ended {
            None => {
                self.stage = Stage::Running(cursor);
                Ok(Advance::Paused(cursor.t))
            }
            Some(e) => {
                let advance = Advance::Ended {
                    time: e.end_time,
                    terminated_by: e.terminated_by.as_ref().map(|(n, _)| n.clone()),
                };
                self.stage = Stage::Ended(e);
                Ok(advance)
            }
        }
    }

    /// The tick of `time`, not before tick `from`, at most the stop tick.
    fn tick_of(&self, time: f64, from: u64) -> Result<u64> {
        let usage = |m: String| Error::new(ErrorKind::Usage, m);
        if time >= self.timing.stop {
            return Ok(self.stop_tick.max(from));
        }
        let ns = quadfmi_fmi_import::time::to_nanoseconds(time, "time to advance to")? - self.clock.start_ns;
        if ns < 0 || ns % self.clock.base_ns != 0 {
            return Err(usage(format!(
                "cannot advance to t = {time}: not a whole number of base steps ({:?} s) after the start",
                self.timing.base_step
            )));
        }
        let tick = (ns / self.clock.base_ns) as u64;
        if tick < from {
            return Err(usage(format!("cannot advance to t = {time}: the run is already at t = {}", self.time())));
        }
        Ok(tick)
    }

    /// Ends the run: every observer's `finish` is called (also after a failure, so that what
    /// was recorded is kept), then every unit is terminated. `result` is how the run went;
    /// a run that has not reached its end is ended where it is.
    pub fn finish(mut self, result: Result<()>, observers: &mut [&mut dyn Observer]) -> Result<RunSummary> {
        let mut result = result;
        for o in observers.iter_mut() {
            let finished = o.finish();
            if let (Ok(_), Err(e)) = (&result, finished) {
                result = Err(e);
            }
        }
        result?;
        let ended = match std::mem::take(&mut self.stage) {
            Stage::Ended(e) => e,
            Stage::Running(c) => Ended { end_time: c.t, rows: c.rows, terminated_by: None, tick: c.k, wall: c.wall },
            Stage::Built | Stage::Failed(_) => return Err(Error::new(ErrorKind::Usage, "the run has not started")),
        };
        let end_time = ended.end_time;
        // Terminate politely; a failing terminate after a good run is still an error.
        for u in 0..self.units.len() {
            let name = self.name(u);
            self.units[u].slave.terminate().map_err(|e| e.with_instance(&name).at_time(end_time))?;
        }
        let wall_time = ended.wall.elapsed();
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
            rows: ended.rows,
            terminated_by: ended.terminated_by,
        })
    }

    /// Sets unit `u`'s connected inputs, unless none changed since they were last set (an FMU
    /// holds its inputs, so setting the same values again would change nothing).
    #[inline(always)]
    pub(super) fn set_inputs(&mut self, u: usize, t: f64) -> Result<()> {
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
    pub(super) fn read_outputs(&mut self, u: usize, part: Part, t: f64) -> Result<()> {
        if !self.outputs[u].has(part) {
            return Ok(());
        }
        let unit = &mut self.units[u];
        get_all(unit.slave.as_mut(), &mut self.outputs[u], part)
            .map_err(|e| e.with_instance(unit.slave.name()).at_time(t))?;
        for &target in &self.targets[u] {
            self.units[target].sources_read = true;
        }
        Ok(())
    }

    /// Copies every connected input of unit `u` from its sources, unless no source was read
    /// since the last copy.
    pub(super) fn transfer_all_into(&mut self, u: usize) {
        let unit = &mut self.units[u];
        if unit.sources_read {
            unit.sources_read = false;
            unit.inputs_changed |= transfer(&self.links[u], &self.outputs, &mut self.inputs[u], None);
        }
    }

    /// The last row of a run a unit ended early at `reached`, after the steps at tick
    /// `stepped`: the outputs of the units that stepped then are read first.
    pub(super) fn end_row(&mut self, stepped: u64, reached: f64, observers: &mut [&mut dyn Observer]) -> Result<()> {
        for v in 0..self.units.len() {
            if self.units[v].next_due == stepped + self.units[v].factor {
                self.read_outputs(v, Part::All, reached)?;
            }
        }
        self.record(reached, observers)
    }

    pub(super) fn record(&mut self, t: f64, observers: &mut [&mut dyn Observer]) -> Result<()> {
        for u in 0..self.units.len() {
            if !self.extras[u].is_empty() {
                get_all(self.units[u].slave.as_mut(), &mut self.extras[u], Part::All)
                    .map_err(|e| e.with_instance(self.units[u].slave.name()).at_time(t))?;
            }
        }
        let mut at = 0;
        for c in &self.columns {
            c.write(c.buffer(&self.outputs, &self.inputs, &self.extras), &mut self.row[at..at + c.len]);
            at += c.len;
        }
        for o in observers.iter_mut() {
            o.record(t, &self.row)?;
        }
        for l in &self.limits {
            let mut value = [0.0];
            l.at.write(l.at.buffer(&self.outputs, &self.inputs, &self.extras), &mut value);
            l.check(value[0], t)?;
        }
        Ok(())
    }
}
