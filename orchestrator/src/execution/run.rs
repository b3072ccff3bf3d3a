//! The run: an [`Execution`] owns the units of one run, the time (integer ticks of the base
//! step) and the value buffers laid out by the builder, and drives the algorithm tick by
//! tick. The loop only copies numbers and calls each unit once per type and phase, and only
//! when the call matters: outputs are read when something will use them before they change
//! again (a due consumer or a recorded row), inputs are set when a value differs from the one
//! last set. Between the ticks where anything but stepping can happen (see `EventTicks`) the
//! units due at every tick just step. It does not allocate (except for String values).

use std::time::Instant;

use super::layout::{get_all, set_all, transfer, Columns, Link, Part, Place, Ports};
use super::output_size::OutputSize;
use super::scheme::{DefaultAlgorithm, Jacobi, Scheme};
use super::summary::{RunSummary, UnitSummary};
use super::unit::{EventTicks, Unit};
use super::Timing;
use crate::algorithm::Algorithm;
use crate::error::{Error, Result};
use crate::observer::Observer;
use crate::slave::StepOutcome;
use crate::time::Clock;

/// How many progress reports a run makes (besides the one at its end).
const PROGRESS_REPORTS: u64 = 100;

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
    pub(super) column_names: Vec<String>,
    pub(super) row: Vec<f64>,
    pub(super) output_size: OutputSize,
}

impl Execution {
    /// The units' instance names, in the order they were added.
    pub fn unit_names(&self) -> Vec<String> {
        self.units.iter().map(|u| u.slave.name().to_string()).collect()
    }

    /// Names of the recorded columns, in order.
    pub fn column_names(&self) -> &[String] {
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
        let wall = Instant::now();
        let mut result = Ok((self.timing.start, 0u64, None));
        for o in observers.iter_mut() {
            if let Err(e) = o.start(&self.column_names) {
                result = Err(e);
                break;
            }
        }
        if result.is_ok() {
            result = match self.algorithm {
                Algorithm::Default => self.run_loop::<DefaultAlgorithm>(observers),
                Algorithm::Jacobi => self.run_loop::<Jacobi>(observers),
            };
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
            let ports = match c.place {
                Place::Out => &self.outputs[c.unit],
                Place::In => &self.inputs[c.unit],
                Place::Extra => &self.extras[c.unit],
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

    /// The loop; returns the time reached, the rows recorded and who ended the run early.
    fn run_loop<S: Scheme>(&mut self, observers: &mut [&mut dyn Observer]) -> Result<LoopOutcome> {
        self.initialize::<S>()?;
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
