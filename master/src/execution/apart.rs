//! A run of several components (see `components.rs`), each stepped on its own for a stretch
//! of ticks at a time, on a pool of threads (`pool.rs`): every component runs its own loop
//! (the loop of the whole run, over its units) from the tick reached to the end of the
//! stretch, recording its rows into a buffer; then the rows are joined in time order, pushed
//! to the observers and the limits checked, as the whole run would at each row. The join of
//! one stretch runs on the master's thread while the next stretch steps; a failure found in
//! it ends the run once that stretch is done (on any number of threads alike).
//!
//! Results are those of the whole run stepped tick by tick, bit for bit: no value passes
//! between components, and each unit gets the same calls with the same values. How a run
//! ends keeps its meaning too: the first failure in time (a unit's error, an observer's or a
//! limit's) ends it with every row before it kept; a unit asking to end the run ends it at
//! the tick it asked, the last row at the time it reached. Only then may another component
//! have stepped further, up to the end of the stretch (its values in that last row are those
//! of the tick it reached).

use std::panic::{self, AssertUnwindSafe};
use std::sync::MutexGuard;
use std::time::Instant;

use super::components::Components;
use super::run::{Cursor, Ended, Execution};
use crate::column_names::ColumnNames;
use crate::observer::Observer;
use quadfmi_fmi_import::error::{Error, Result};

/// Ticks a component steps at a time, at least (rounded up to whole record intervals): long
/// enough that its units' state is loaded into cache once per stretch, short enough that the
/// rows buffered meanwhile stay small.
const STRETCH_TICKS: u64 = 200;

/// The rows one component recorded in a stretch.
#[derive(Debug, Default)]
pub(super) struct Rows {
    times: Vec<f64>,
    values: Vec<f64>,
    width: usize,
}

impl Rows {
    pub(super) fn new(width: usize) -> Rows {
        Rows { width, ..Rows::default() }
    }

    fn len(&self) -> usize {
        self.times.len()
    }

    fn row(&self, r: usize) -> &[f64] {
        &self.values[r * self.width..(r + 1) * self.width]
    }

    fn clear(&mut self) {
        self.times.clear();
        self.values.clear();
    }
}

impl Observer for Rows {
    fn start(&mut self, _: &ColumnNames) -> Result<()> {
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.times.push(time);
        self.values.extend_from_slice(values);
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Where the whole row's values and the limited values are in the components' rows.
struct Maps<'a> {
    /// How many components there are.
    parts: usize,
    row_map: &'a [(usize, usize)],
    limit_map: &'a [(usize, usize)],
}

/// One component in its stretches: where it stands, what it recorded in the last and how its
/// loop returned.
pub(super) struct Stretch {
    pub(super) part: Execution,
    cursor: Cursor,
    rows: Rows,
    outcome: Result<Option<Ended>>,
}

impl Stretch {
    pub(super) fn new(part: Execution) -> Stretch {
        let width = part.row.len();
        let cursor = Cursor {
            k: 0,
            t: 0.0,
            rows: 0,
            next_row: 0,
            next_event: 0,
            progress_every: 1,
            next_progress: 0,
            wall: Instant::now(),
        };
        Stretch { part, cursor, rows: Rows::new(width), outcome: Ok(None) }
    }

    /// Steps the component on to tick `to`, recording anew.
    pub(super) fn run(&mut self, to: u64) {
        self.rows.clear();
        let run = self.part.loops.run;
        let (part, cursor, rows) = (&mut self.part, &mut self.cursor, &mut self.rows);
        self.outcome = run(part, cursor, to, &mut [rows]);
    }
}

impl Execution {
    /// The loop of a run of several components, from `cursor` to tick `target`: what the
    /// loop of the whole run returns.
    pub(super) fn run_apart(
        &mut self,
        cursor: &mut Cursor,
        target: u64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<Option<Ended>> {
        let Some(mut components) = self.components.take() else {
            return (self.loops.run)(self, cursor, target, observers);
        };
        components.take_units(self);
        let result =
            panic::catch_unwind(AssertUnwindSafe(|| self.stretches(&mut components, cursor, target, observers)));
        // A panic may leave a stretch under way: it ends before the units are moved back.
        let waited = panic::catch_unwind(AssertUnwindSafe(|| components.pool.wait()));
        components.give_units(self);
        if !matches!(result, Ok(Ok(None))) {
            // Ended, failed or panicked: the run cannot go on, its threads end now.
            components.pool.stop();
        }
        self.components = Some(components);
        match (result, waited) {
            (Ok(r), Ok(())) => r,
            (Err(payload), _) | (_, Err(payload)) => panic::resume_unwind(payload),
        }
    }

    fn stretches(
        &mut self,
        c: &mut Components,
        cursor: &mut Cursor,
        target: u64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<Option<Ended>> {
        let n = self.stop_tick;
        let stretch = STRETCH_TICKS.div_ceil(self.record_factor) * self.record_factor;
        let Components { pool, joined, members, row_map, limit_map, .. } = c;
        let c = Maps { parts: pool.len(), row_map, limit_map };
        for p in 0..pool.len() {
            let mut s = pool.slot(p);
            s.cursor = Cursor {
                next_event: s.part.events.first_from(cursor.k).min(n),
                progress_every: n.max(1),
                next_progress: n,
                ..*cursor
            };
        }
        let mut k = cursor.k;
        let mut rows = cursor.rows;
        let next_row = if k == target {
            pool.slot(0).cursor.next_row
        } else {
            let end_of = |k: u64| target.min((k / stretch + 1) * stretch);
            let mut to = end_of(k);
            pool.start(to);
            pool.finish();
            loop {
                let mut stretches: Vec<MutexGuard<Stretch>> = (0..pool.len()).map(|p| pool.slot(p)).collect();
                if let Some(ended) = self.failed_or_ended(&c, members, &mut stretches, rows, observers)? {
                    return Ok(Some(ended));
                }
                // The rows of this stretch are joined while the next one steps.
                for (s, j) in stretches.iter_mut().zip(joined.iter_mut()) {
                    std::mem::swap(&mut s.rows, j);
                }
                let next_row = stretches[0].cursor.next_row;
                drop(stretches);
                k = to.min(n + 1);
                let more = k < target;
                if more {
                    to = end_of(k);
                    pool.start(to);
                }
                let count = joined[0].len();
                let pushed = self.join_rows(&c, |p| &joined[p], 0..count, observers);
                if pushed.is_err() {
                    // The next stretch steps to its end, as it would on one thread.
                    pool.finish();
                }
                pushed?;
                rows += count as u64;
                for o in observers.iter_mut() {
                    o.progress(k.min(n), n);
                }
                if k > n {
                    let wall = cursor.wall;
                    return Ok(Some(Ended { end_time: self.clock.time(n), rows, terminated_by: None, tick: n, wall }));
                }
                if !more {
                    break next_row;
                }
                pool.finish();
            }
        };
        *cursor = Cursor {
            k,
            t: self.clock.time(k),
            rows,
            next_row,
            next_event: self.events.first_from(k).min(n),
            next_progress: cursor.next_progress.max(k.min(n)),
            ..*cursor
        };
        Ok(None)
    }

    /// After a stretch: if a component failed or a unit asked to end the run, the rows before
    /// it pushed, and how the run ended (`rows` recorded before the stretch). Once per
    /// stretch, out of line (as `join_rows`) so that a profile shows the master's own share.
    #[inline(never)]
    fn failed_or_ended(
        &mut self,
        c: &Maps,
        members: &[Vec<usize>],
        stretches: &mut [MutexGuard<Stretch>],
        rows: u64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<Option<Ended>> {
        // The first failure in time, by the rows recorded before it (an error in an
        // exchange comes before a step's at the same tick), then by unit.
        let failed = stretches
            .iter()
            .enumerate()
            .filter_map(|(i, s)| s.outcome.as_ref().err().map(|e| (i, s, e)))
            .min_by(|(_, a, ea), (_, b, eb)| {
                let at = |e: &Error, s: &Stretch| e.time().unwrap_or(s.cursor.t);
                at(ea, a).total_cmp(&at(eb, b)).then(a.rows.len().cmp(&b.rows.len()))
            })
            .map(|(i, s, _)| (i, s.rows.len()));
        // The first unit to ask to end the run, by the tick it asked at, then by unit.
        let ended_early = stretches
            .iter()
            .enumerate()
            .filter_map(|(i, s)| match &s.outcome {
                Ok(Some(e)) => e.terminated_by.as_ref().map(|(name, _)| {
                    let u = s.part.units.iter().position(|u| u.slave.name() == name).unwrap_or(0);
                    (i, e.tick, members[i][u])
                }),
                _ => None,
            })
            .min_by_key(|&(_, tick, unit)| (tick, unit))
            .map(|(i, tick, _)| (i, tick));
        let error_first = |i: usize, s: &[MutexGuard<Stretch>]| {
            let time = s[i].outcome.as_ref().err().and_then(Error::time);
            ended_early.is_none_or(|(_, tick)| time.is_none_or(|t| t <= self.clock.time(tick)))
        };
        if let Some((i, kept)) = failed.filter(|&(i, _)| error_first(i, stretches)) {
            let kept = stretches.iter().map(|s| s.rows.len()).fold(kept, usize::min);
            self.join_rows(c, |p| &stretches[p].rows, 0..kept, observers)?;
            let error = std::mem::replace(&mut stretches[i].outcome, Ok(None));
            return error.map(|_| None);
        }
        let Some((i, tick)) = ended_early else { return Ok(None) };
        let ended = std::mem::replace(&mut stretches[i].outcome, Ok(None))?.expect("ended early");
        let regular = stretches[i].rows.len() - 1;
        self.join_rows(c, |p| &stretches[p].rows, 0..regular, observers)?;
        // The last row: the others' values after their step at that tick (or, those that
        // stepped further in the stretch, at the tick they reached).
        for (p, s) in stretches.iter_mut().enumerate() {
            let stepped = match &s.outcome {
                _ if p == i => continue,
                Ok(Some(_)) => continue,
                Ok(None) => s.cursor.k - 1,
                Err(_) => tick,
            };
            let s = &mut **s;
            s.rows.clear();
            s.part.end_row(stepped, ended.end_time, &mut [&mut s.rows])?;
        }
        let last: Vec<usize> = stretches.iter().map(|s| s.rows.len() - 1).collect();
        self.join_row(c, |p| &stretches[p].rows, |p| last[p], ended.end_time, observers)?;
        Ok(Some(Ended { rows: rows + regular as u64 + 1, ..ended }))
    }

    /// Pushes rows `range` of every component's rows (`of(component)`), joined, to the
    /// observers, checking the limits at each.
    #[inline(never)]
    fn join_rows<'r>(
        &mut self,
        c: &Maps,
        of: impl Fn(usize) -> &'r Rows,
        range: std::ops::Range<usize>,
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        // Every component holds these rows (one that failed, those before its failure).
        let end = (0..c.parts).map(|p| of(p).len()).fold(range.end, usize::min);
        for r in range.start..end {
            let t = of(0).times[r];
            self.join_row(c, &of, |_| r, t, observers)?;
        }
        Ok(())
    }

    /// Pushes one joined row at time `t` (row `which(component)` of each component's rows).
    fn join_row<'r>(
        &mut self,
        c: &Maps,
        of: impl Fn(usize) -> &'r Rows,
        which: impl Fn(usize) -> usize,
        t: f64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        let value = |p: usize, at: usize| of(p).row(which(p))[at];
        for (v, &(p, at)) in self.row.iter_mut().zip(c.row_map) {
            *v = value(p, at);
        }
        for o in observers.iter_mut() {
            o.record(t, &self.row)?;
        }
        for (l, &(p, at)) in self.limits.iter().zip(c.limit_map) {
            l.check(value(p, at), t)?;
        }
        Ok(())
    }
}
