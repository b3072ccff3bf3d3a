//! The loop of a run, generic over the master algorithm ([`Scheme`]): initialisation, then
//! tick by tick the exchange, the recorded row and the steps. Each algorithm gets its own
//! loop with no test of which one it is; [`loops`] hands the builder the two entry points of
//! one algorithm's loop, so that the algorithm is picked once.

use super::layout::{set_all, Part};
use super::run::{Cursor, Ended, Execution, Loops};
use super::scheme::Scheme;
use crate::observer::Observer;
use quadfmi_fmi_import::error::{Error, Result};
use quadfmi_fmi_import::slave::StepOutcome;

/// The first unit that asked to end the run, and the time it reached.
type EndedBy = Option<(usize, f64)>;

/// What the steps of one tick tell the loop.
#[derive(Debug, Default)]
struct TickEnd {
    /// The time of the next tick, if a step ended there (so it need not be computed again).
    next_time: Option<f64>,
    ended_by: EndedBy,
}

/// The entry points of the loop of algorithm `S`.
pub(super) fn loops<S: Scheme>() -> Loops {
    Loops { initialize: Execution::initialize::<S>, run: Execution::run_loop::<S> }
}

impl Execution {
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
                self.end_row(k - 1, reached, observers)?;
                let terminated_by = Some((self.name(u), reached));
                return Ok(Some(Ended { end_time: reached, rows: rows + 1, terminated_by, tick: k - 1, wall }));
            }
        }
        Ok(Some(Ended { end_time: self.clock.time(n), rows, terminated_by: None, tick: n, wall }))
    }
}
