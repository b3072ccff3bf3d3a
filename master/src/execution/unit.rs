//! A unit as the loop keeps it (its slave, period, steps taken, when its outputs are wanted)
//! and the event ticks: the ticks at which more happens than the every-tick units stepping.

use std::collections::BTreeSet;

use quadfmi_fmi_import::slave::Slave;

pub(super) struct Unit {
    pub(super) slave: Box<dyn Slave>,
    pub(super) factor: u64,
    pub(super) steps: u64,
    /// The tick at which its current step ends (it is due then).
    pub(super) next_due: u64,
    /// When the unit's outputs are used: at every multiple of these periods (ticks) ...
    pub(super) wanted_every: Vec<u64>,
    /// ... the next of which, for each, is here ...
    pub(super) wanted_next: Vec<u64>,
    /// ... and at the stop time.
    pub(super) wanted_at_stop: bool,
    /// Whether an input value changed since the inputs were last set.
    pub(super) inputs_changed: bool,
    /// Whether a source of its connected inputs was read since they were last copied: if
    /// none was, there is nothing new to copy.
    pub(super) sources_read: bool,
}

impl Unit {
    /// Whether the unit is due at tick `k` (its step ends there, and it steps again unless
    /// `last`, the stop tick, where every unit is due).
    pub(super) fn is_due(&self, k: u64, last: bool) -> bool {
        k == self.next_due || last
    }

    /// Whether outputs read at tick `k` are used before the unit's next step ends (ticks
    /// `[k, min(k + factor, stop))`, or the stop tick itself), so that reading them matters.
    /// Ticks must not decrease from call to call.
    pub(super) fn outputs_wanted(&mut self, k: u64, stop: u64) -> bool {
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
pub(super) struct EventTicks {
    pub(super) periods: Vec<u64>,
    /// The units due at every tick, which are the only ones stepping between events.
    pub(super) every_tick: Vec<usize>,
}

impl EventTicks {
    /// The event ticks of `units` recording every `record_factor` ticks.
    pub(super) fn new(units: &[Unit], record_factor: u64) -> Self {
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

    /// The first event tick at or after `k`.
    pub(super) fn first_from(&self, k: u64) -> u64 {
        self.periods.iter().map(|&p| k.div_ceil(p) * p).min().unwrap_or(k)
    }

    /// The first event tick after `k`.
    pub(super) fn next_after(&self, k: u64) -> u64 {
        self.periods.iter().map(|&p| (k / p + 1) * p).min().unwrap_or(k + 1)
    }
}
