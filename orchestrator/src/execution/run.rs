//! The run: an [`Execution`] owns the units of one run, the time (integer ticks of the base
//! step) and the value buffers laid out by the builder, and drives the algorithm tick by
//! tick. The loop only copies numbers and calls each unit once per type and phase, and only
//! when the call matters: outputs are read when something will use them before they change
//! again (a due consumer or a recorded row), inputs are set when a value differs from the one
//! last set. Between the ticks where anything but stepping can happen (see `EventTicks`) the
//! units due at every tick just step. It does not allocate (except for String values).

use std::collections::BTreeSet;
use std::time::Instant;

use super::layout::{get_all, set_all, transfer, Columns, Link, Part, Ports};
use super::limit::ElementLimit;
use super::output_size::OutputSize;
use super::scheme::{DefaultAlgorithm, Jacobi, Scheme};
use super::summary::{RunSummary, UnitSummary};
use super::unit::{EventTicks, Unit};
use super::Timing;
use crate::algorithm::Algorithm;
use crate::column_names::ColumnNames;
use crate::error::{Error, ErrorKind, Result};
use crate::observer::Observer;
use crate::slave::StepOutcome;
use crate::time::Clock;

/// How many progress reports a run makes (besides the one at its end).
const PROGRESS_REPORTS: u64 = 100;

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
    pub(super) timing: Timing,
    pub(super) algorithm: Algorithm,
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
}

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
    k: u64,
    t: f64,
    rows: u64,
    next_row: u64,
    next_event: u64,
    progress_every: u64,
    next_progress: u64,
    /// When the run started, for the summary's wall time.
    wall: Instant,
}

/// How a run ended: the time reached, the rows recorded and the unit that ended it early.
#[derive(Debug, Clone)]
pub(super) struct Ended {
    end_time: f64,
    rows: u64,
    terminated_by: Option<(String, f64)>,
    wall: Instant,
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

    fn name(&self, u: usize) -> String {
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
        match self.algorithm {
            Algorithm::Default => self.initialize::<DefaultAlgorithm>()?,
            Algorithm::Jacobi => self.initialize::<Jacobi>()?,
        }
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
        let result = match self.algorithm {
            Algorithm::Default => self.run_loop::<DefaultAlgorithm>(&mut cursor, target, observers),
            Algorithm::Jacobi => self.run_loop::<Jacobi>(&mut cursor, target, observers),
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
        let ns = crate::time::to_nanoseconds(time, "time to advance to")? - self.clock.start_ns;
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
            Stage::Running(c) => Ended { end_time: c.t, rows: c.rows, terminated_by: None, wall: c.wall },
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

    fn initialize<S: Scheme>(&mut self) -> Result<()> {
        let t0 = self.timing.start;
        let n = self.units.len();
        for u in 0..n {
            let name = self.name(u);
            let ctx = |e: Error| e.with_instance(&name).at_time(t0);
            let (stop, tolerance) = (Some(self.timing.stop), self.timing.tolerance);
            self.units[u].slave.setup_experiment(t0, stop, tolerance).map_err(ctx)?;
            set_all(self.units[u].slave.as_mut(), &self.starts[u]).map_err(ctx)?;
            self.units[u].slave.enter_initialization(t0, Some(self.timing.stop), self.timing.tolerance).map_err(ctx)?;
        }
        S::initialize(self, t0)?;
        for u in 0..n {
            let name = self.name(u);
            self.units[u].slave.exit_initialization().map_err(|e| e.with_instance(&name).at_time(t0))?;
        }
        for u in 0..n {
            self.read_outputs(u, Part::All, t0)?;
        }
        S::after_initialization(self);
        Ok(())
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

    fn record(&mut self, t: f64, observers: &mut [&mut dyn Observer]) -> Result<()> {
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

    /// Steps 1 and 2 of tick `k` (time `t`): read the outputs of the units whose step ended,
    /// then move values along the connections.
    #[inline(always)]
    fn exchange<S: Scheme>(&mut self, k: u64, t: f64, last: bool) -> Result<()> {
        // 1. Outputs of units whose step ended now, if anything uses them. The default
        // algorithm reads feedthrough outputs in step 2, once the unit's inputs are set.
        if k > 0 {
            for u in 0..self.units.len() {
                if self.units[u].is_due(k, last) && self.units[u].outputs_wanted(k, self.stop_tick) {
                    self.read_outputs(u, S::READ_AFTER_STEP, t)?;
                }
            }
        }
        // 2. Exchange.
        S::exchange(self, k, t, last)
    }

    /// Step 4 for unit `u` at tick `k` (time `t`): it steps to the end of its period (cut at
    /// the stop time), and `tick` learns when that is and whether it asked to end the run.
    fn step<S: Scheme>(&mut self, u: usize, k: u64, t: f64, tick: &mut TickEnd) -> Result<()> {
        S::before_step(self, u, t)?;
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
            let (k, outcome) =
                unit.slave.do_steps(self.clock, from..to).map_err(|e| e.with_instance(unit.slave.name()))?;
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
                let outcome =
                    unit.slave.do_step(t, t_end - t).map_err(|e| e.with_instance(unit.slave.name()).at_time(t))?;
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

    /// The loop from `cursor` to tick `target`: returns `None` when paused there (before
    /// anything happens at it), or how the run ended (at the stop tick or early; a target
    /// past the stop tick runs to the end).
    fn run_loop<S: Scheme>(
        &mut self,
        cursor: &mut Cursor,
        target: u64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<Option<Ended>> {
        let n = self.stop_tick;
        // Due ticks are kept as counters (the next due tick of each unit, the next row, the
        // next event, the next progress report) rather than tested by division at every tick.
        let Cursor { mut k, mut t, mut rows, mut next_row, mut next_event, progress_every, mut next_progress, wall } =
            *cursor;
        loop {
            if k == target {
                *cursor = Cursor { k, t, rows, next_row, next_event, progress_every, next_progress, wall };
                return Ok(None);
            }
            let ended_by;
            if k == next_event || k == n {
                let last = k == n;
                self.exchange::<S>(k, t, last)?;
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
                        self.step::<S>(u, k, t, &mut tick)?;
                    }
                }
                ended_by = tick.ended_by;
                k += 1;
                t = tick.next_time.unwrap_or_else(|| self.clock.time(k));
            } else {
                // Up to the next event (or progress report, or pause) only the every-tick units step.
                (k, t, ended_by) = self.step_between_events(k, next_event.min(next_progress).min(target), t)?;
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
                let terminated_by = Some((self.name(u), reached));
                return Ok(Some(Ended { end_time: reached, rows: rows + 1, terminated_by, wall }));
            }
        }
        Ok(Some(Ended { end_time: self.clock.time(n), rows, terminated_by: None, wall }))
    }
}
