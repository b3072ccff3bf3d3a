//! Sampling semantics shared by the controllers: a discrete-time law run on its own sample
//! grid, with its outputs held between samples (zero-order hold).
//!
//! Sample k is at t0 + k·Ts; the grid is tracked by integer index, and a time is on the grid
//! when it lies within a relative tolerance of it (so 50 steps of 0.02 s land on 1.0).
//! - At a sample instant t_k the output is u_k = g(state_k, inputs now), recomputed whenever
//!   the inputs change before the step leaves t_k: the output feeds directly through from the
//!   inputs, like a sampled block.
//! - The state update is committed once per sample, from the inputs present when the step
//!   leaves t_k. Samples strictly inside a longer step use the inputs held at the step's start.
//! - Between samples the output is the one of the last committed sample; inputs set there
//!   change nothing until the next sample.
//! - With the optional one-sample delay, the output from t_{k+1} on is u_k (computed from the
//!   inputs at t_k); at t0, which has no predecessor, it is g(state_0, inputs now).

use serde::{Deserialize, Serialize};

use crate::parameter::{InvalidParameter, Number};

/// Shortest sample period, s: a microsecond, four orders of magnitude below the controllers'
/// 20 ms and already a million samples per simulated second. Below it a grid only stalls the
/// simulation, and at a subnormal period (1e-308) t/Ts overflows within seconds.
pub const MIN_SAMPLE_PERIOD: f64 = 1e-6;

/// Most samples one step may commit: a sample costs some 10³ instructions, so 10⁶ of them are
/// about a second of computing, where a longer call looks like a hang to an importer.
pub const MAX_SAMPLES_PER_STEP: u64 = 1_000_000;

/// Refuses a sample period that is not finite or below [`MIN_SAMPLE_PERIOD`].
pub fn check_sample_period(period: f64) -> Result<(), InvalidParameter> {
    if period >= MIN_SAMPLE_PERIOD && period.is_finite() {
        Ok(())
    } else {
        Err(InvalidParameter::new("sample_period", Number(period), "must be finite and >= 1e-6 s"))
    }
}

/// A discrete-time control law: an output map and a once-per-sample state update.
pub trait DiscreteController {
    /// What the law reads at a sample.
    type Input: Clone + std::fmt::Debug;
    /// What the law produces at a sample.
    type Output: Clone + std::fmt::Debug;
    /// The output g(state, input); must not change the state.
    fn output(&self, input: &Self::Input) -> Self::Output;
    /// Advances the state by one sample, from the inputs at that sample and `output`, the
    /// output they give in this state (`output(input)`, which the sample has computed
    /// already: a law need not compute it twice).
    fn commit(&mut self, input: &Self::Input, output: &Self::Output);
}

/// Relative tolerance (in samples) within which a time counts as a sample instant.
const GRID_TOLERANCE: f64 = 1e-9;

/// Largest sample index a time can be on: 2⁵³, beyond which f64 cannot tell neighbouring
/// indices apart (and an infinite t/Ts would pass the tolerance test).
const LAST_INDEX: f64 = 9_007_199_254_740_992.0;

/// A uniform sample grid t0 + k·Ts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SampleClock {
    /// Time of sample 0, s.
    pub start: f64,
    /// Sample period Ts > 0, s.
    pub period: f64,
}

impl SampleClock {
    /// Time of sample `k`.
    pub fn time(&self, k: u64) -> f64 {
        self.start + k as f64 * self.period
    }

    /// The index of the sample at `t`, if `t` is on the grid.
    pub fn index_at(&self, t: f64) -> Option<u64> {
        let x = (t - self.start) / self.period;
        if !(x > -0.5 && x <= LAST_INDEX) {
            return None;
        }
        // The nearest index by a truncating conversion (one instruction, where `round` is a
        // library call); ties cannot matter, as they are half a sample off the grid.
        let k = (x + 0.5) as u64;
        ((x - k as f64).abs() <= GRID_TOLERANCE * x.abs().max(1.0)).then_some(k)
    }

    /// Number of samples strictly before `t` (index of the first sample at or after `t`).
    pub fn samples_before(&self, t: f64) -> u64 {
        if let Some(k) = self.index_at(t) {
            return k;
        }
        let x = (t - self.start) / self.period;
        if x <= 0.0 {
            0
        } else {
            (x.floor() as u64).saturating_add(1)
        }
    }
}

/// A [`DiscreteController`] run on a sample grid, with the rules of the module documentation.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(bound(
    serialize = "C: Serialize, C::Input: Serialize, C::Output: Serialize",
    deserialize = "C: Deserialize<'de>, C::Input: Deserialize<'de>, C::Output: Deserialize<'de>"
))]
pub struct Sampled<C: DiscreteController> {
    controller: C,
    clock: SampleClock,
    delay: bool,
    input: C::Input,
    /// The current time, s.
    now: f64,
    /// Index of the first sample not yet committed.
    next_sample: u64,
    /// Output of the last committed sample; `None` before the first commit.
    held: Option<C::Output>,
    /// Cached g(state, input) for the current state and inputs (cleared when either changes).
    live: Option<C::Output>,
}

impl<C: DiscreteController> Sampled<C> {
    /// Starts at the clock's sample 0 with the given inputs.
    pub fn new(controller: C, input: C::Input, clock: SampleClock, delay: bool) -> Self {
        Sampled { controller, clock, delay, input, now: clock.start, next_sample: 0, held: None, live: None }
    }

    /// The law (e.g. to read its parameters).
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// Replaces the law, e.g. after a parameter change before the first sample is committed.
    pub fn set_controller(&mut self, controller: C) {
        self.controller = controller;
        self.live = None;
    }

    /// Restarts the grid at sample 0 of `clock` (entering initialisation).
    pub fn restart(&mut self, clock: SampleClock, delay: bool) {
        self.clock = clock;
        self.delay = delay;
        self.now = clock.start;
        self.next_sample = 0;
        self.held = None;
        self.live = None;
    }

    /// The grid.
    pub fn clock(&self) -> SampleClock {
        self.clock
    }

    /// The current time, s.
    pub fn time(&self) -> f64 {
        self.now
    }

    /// The inputs currently held.
    pub fn input(&self) -> &C::Input {
        &self.input
    }

    /// Mutable access to the inputs; the output is recomputed if this is a sample instant.
    pub fn input_mut(&mut self) -> &mut C::Input {
        self.live = None;
        &mut self.input
    }

    /// True if the current time is a sample instant whose state update is still pending.
    pub fn at_pending_sample(&self) -> bool {
        self.clock.index_at(self.now) == Some(self.next_sample)
    }

    /// The output at the current time.
    pub fn output(&mut self) -> &C::Output {
        let feeds_through = self.at_pending_sample() && (!self.delay || self.next_sample == 0);
        match (&self.held, feeds_through) {
            (Some(held), false) => held,
            _ => self.live.get_or_insert_with(|| self.controller.output(&self.input)),
        }
    }

    /// How many samples a step by `h` from the current time would commit.
    pub fn samples_in(&self, h: f64) -> u64 {
        self.clock.samples_before(self.now + h).saturating_sub(self.next_sample)
    }

    /// Advances from the current time by `h` > 0, committing every sample in [now, now + h).
    pub fn step(&mut self, h: f64) {
        let end = self.now + h;
        let stop = self.clock.samples_before(end);
        while self.next_sample < stop {
            // The cached output, if any, is g of this very state and input.
            let u = self.live.take().unwrap_or_else(|| self.controller.output(&self.input));
            self.controller.commit(&self.input, &u);
            self.held = Some(u);
            self.next_sample += 1;
        }
        self.now = end;
        self.live = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A running sum: output = state + input, commit adds the input to the state.
    #[derive(Clone, Debug, Default)]
    struct Sum {
        state: f64,
        commits: Vec<f64>,
    }

    impl DiscreteController for Sum {
        type Input = f64;
        type Output = f64;
        fn output(&self, input: &f64) -> f64 {
            self.state + input
        }
        fn commit(&mut self, input: &f64, _output: &f64) {
            self.state += input;
            self.commits.push(*input);
        }
    }

    #[test]
    fn a_time_whose_index_overflows_is_on_no_sample() {
        // Ts = 1e-308: t/Ts passes f64::MAX at t = 1.79 s; an infinite quotient passed the
        // tolerance test as sample u64::MAX, and a step to it tried to commit 1.8e19 samples.
        let clock = SampleClock { start: 0.0, period: 1e-308 };
        assert_eq!(clock.index_at(1.80), None);
        assert_eq!(clock.index_at(1.70), None);
        assert_eq!(clock.samples_before(1.80), u64::MAX);
        let mut s = Sampled::new(Sum::default(), 1.0, SampleClock { start: 0.0, period: 0.02 }, false);
        assert_eq!(s.samples_in(1.0), 50);
        s.step(0.03);
        assert_eq!(s.samples_in(0.01), 0);
        assert_eq!(s.samples_in(0.02), 1);
    }

    #[test]
    fn sample_periods_below_a_microsecond_are_refused() {
        assert_eq!(check_sample_period(1e-6), Ok(()));
        assert_eq!(check_sample_period(0.02), Ok(()));
        for bad in [1e-10, 1e-308, 0.0, -0.02, f64::INFINITY, f64::NAN] {
            assert_eq!(check_sample_period(bad).map_err(|e| e.name), Err("sample_period".into()), "{bad}");
        }
        assert_eq!(
            check_sample_period(1e-10).map_err(|e| e.to_string()),
            Err("parameter 'sample_period' = 1e-10: must be finite and >= 1e-6 s".into())
        );
    }

    fn sampled(delay: bool) -> Sampled<Sum> {
        Sampled::new(Sum::default(), 0.0, SampleClock { start: 0.0, period: 0.02 }, delay)
    }

    #[test]
    fn grid_uses_integer_indices_with_a_relative_tolerance() {
        let clock = SampleClock { start: 0.0, period: 0.02 };
        let mut t = 0.0;
        for _ in 0..50 {
            t += 0.02;
        }
        assert_ne!(t, 1.0);
        assert_eq!(clock.index_at(t), Some(50));
        assert_eq!(clock.index_at(0.02 * 50.0), Some(50));
        assert_eq!(clock.index_at(0.01), None);
        assert_eq!(clock.samples_before(0.01), 1);
        assert_eq!(clock.samples_before(0.02), 1);
        assert_eq!(clock.samples_before(0.0), 0);
        let late = SampleClock { start: 1.0, period: 0.5 };
        assert_eq!(late.index_at(0.5), None);
        assert_eq!(late.samples_before(0.5), 0);
        assert_eq!(late.index_at(2.5), Some(3));
    }

    #[test]
    fn output_feeds_through_inputs_set_at_a_sample_instant() {
        let mut s = sampled(false);
        *s.input_mut() = 3.0;
        assert_eq!(*s.output(), 3.0);
        *s.input_mut() = 5.0;
        assert_eq!(*s.output(), 5.0);
        // Leaving t0 commits once, with the inputs present then.
        s.step(0.02);
        assert_eq!(s.controller().commits, vec![5.0]);
        // At t1 the output is g(state_1, inputs held) and follows new inputs.
        assert_eq!(*s.output(), 10.0);
        *s.input_mut() = 1.0;
        assert_eq!(*s.output(), 6.0);
    }

    #[test]
    fn short_steps_hold_the_output_between_samples() {
        let mut s = sampled(false);
        *s.input_mut() = 2.0;
        s.step(0.005);
        assert_eq!(*s.output(), 2.0);
        // Inputs set between samples change nothing until the next sample.
        *s.input_mut() = 7.0;
        assert_eq!(*s.output(), 2.0);
        s.step(0.005);
        s.step(0.005);
        assert_eq!(*s.output(), 2.0);
        assert_eq!(s.controller().commits, vec![2.0]);
        s.step(0.005);
        // t = 0.02: sample 1 with the input held (7).
        assert!(s.at_pending_sample());
        assert_eq!(*s.output(), 9.0);
    }

    #[test]
    fn long_steps_compute_every_inner_sample_from_the_held_inputs() {
        let mut s = sampled(false);
        *s.input_mut() = 1.0;
        s.step(0.1);
        // Samples 0..4 committed with input 1; t = 0.1 is sample 5, pending.
        assert_eq!(s.controller().commits, vec![1.0; 5]);
        assert_eq!(*s.output(), 6.0);
        s.step(0.05);
        // Samples 5, 6, 7 committed; t = 0.15 is between samples: output of sample 7.
        assert_eq!(s.controller().commits.len(), 8);
        assert_eq!(*s.output(), 8.0);
    }

    #[test]
    fn set_then_step_then_read_gives_the_same_numbers_one_step_later() {
        let inputs = [1.0, 4.0, -2.0, 0.5];
        // Importer A: set, read, step.
        let mut a = sampled(false);
        let mut read_before: Vec<f64> = Vec::new();
        for u in inputs {
            *a.input_mut() = u;
            read_before.push(*a.output());
            a.step(0.02);
        }
        // Importer B: set, step, read (reads at t_{k+1} the value computed at t_k).
        let mut b = sampled(false);
        let mut read_after: Vec<f64> = Vec::new();
        for u in inputs {
            *b.input_mut() = u;
            b.step(0.02);
            read_after.push(*b.output());
        }
        // B reads g(state_{k+1}, u_k), A read g(state_k, u_k): the states agree.
        assert_eq!(a.controller().state, b.controller().state);
        for k in 0..inputs.len() - 1 {
            assert_eq!(read_after[k], read_before[k] + inputs[k]);
        }
    }

    #[test]
    fn one_sample_delay_publishes_the_previous_sample() {
        let mut s = sampled(true);
        *s.input_mut() = 3.0;
        // t0 has no predecessor: computed from the inputs now.
        assert_eq!(*s.output(), 3.0);
        s.step(0.02);
        *s.input_mut() = 100.0;
        // At t1: u_0 = g(state_0, 3) = 3, not affected by the new input.
        assert_eq!(*s.output(), 3.0);
        s.step(0.02);
        // At t2: u_1 = g(state_1 = 3, 100) = 103.
        assert_eq!(*s.output(), 103.0);
    }
}
