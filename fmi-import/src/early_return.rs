//! The FMI 3.0 early-return rule for one communication step. An FMU that returns early
//! (`earlyReturn = true`) has reached `lastSuccessfulTime`; the step is resumed from there up to
//! its end when the FMU can handle variable step sizes, and fails otherwise. Without
//! `earlyReturn`, `lastSuccessfulTime` means nothing (an FMU may report its solver's time) and
//! the step is complete. `terminateSimulation` ends the run at the time reached.

use crate::error::{Error, ErrorKind, Result};
use crate::slave::StepOutcome;

/// How often one communication step may be resumed after an early return before giving up.
pub(crate) const MAX_EARLY_RETURNS: usize = 10_000;

/// What one fmi3DoStep call reported.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Attempt {
    pub terminate: bool,
    pub early: bool,
    pub last_successful_time: f64,
}

/// Finishes the step from `t` by `h` whose first call reported `first`, calling
/// `retry(from, step)` after each early return. Errors name the call, not the instance.
pub(crate) fn finish_step(
    t: f64,
    h: f64,
    first: Attempt,
    variable_step_size: bool,
    mut retry: impl FnMut(f64, f64) -> Result<Attempt>,
) -> Result<StepOutcome> {
    let end = t + h;
    let (mut current, mut step) = (t, h);
    let mut attempt = first;
    let mut attempts = 1;
    loop {
        let last = attempt.last_successful_time;
        if attempt.terminate {
            return Ok(StepOutcome::Terminated { reached: if attempt.early { last } else { current + step } });
        }
        if !attempt.early || last >= end {
            return Ok(StepOutcome::Complete);
        }
        let refused = |message: String| Err(Error::new(ErrorKind::Fmu, message).in_call("fmi3DoStep"));
        if !variable_step_size || last <= current {
            return refused(format!("returned early at t = {last} and cannot finish the step to {end}"));
        }
        if attempts == MAX_EARLY_RETURNS {
            return refused(format!("returned early {MAX_EARLY_RETURNS} times in one step"));
        }
        (current, step) = (last, end - last);
        attempt = retry(current, step)?;
        attempts += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn complete(last: f64) -> Attempt {
        Attempt { terminate: false, early: false, last_successful_time: last }
    }

    fn early(last: f64) -> Attempt {
        Attempt { terminate: false, early: true, last_successful_time: last }
    }

    /// Runs a step from 0 by 1 whose calls report `reports` in turn; returns the outcome and the
    /// (from, step) of every resumed call.
    fn run(reports: &[Attempt], variable_step_size: bool) -> (Result<StepOutcome>, Vec<(f64, f64)>) {
        let mut resumed = Vec::new();
        let mut next = reports[1..].iter();
        let outcome = finish_step(0.0, 1.0, reports[0], variable_step_size, |from, step| {
            resumed.push((from, step));
            Ok(*next.next().expect("no more reports"))
        });
        (outcome, resumed)
    }

    #[test]
    fn an_early_return_is_resumed_from_the_time_reached_to_the_step_end() {
        let (outcome, resumed) = run(&[early(0.25), early(0.5), complete(1.0)], true);
        assert_eq!(outcome.unwrap(), StepOutcome::Complete);
        assert_eq!(resumed, [(0.25, 0.75), (0.5, 0.5)]);
    }

    #[test]
    fn last_successful_time_counts_only_with_early_return() {
        // An FMU reporting its solver's time without returning early has completed the step.
        let (outcome, resumed) = run(&[complete(0.3)], true);
        assert_eq!(outcome.unwrap(), StepOutcome::Complete);
        assert!(resumed.is_empty());
        // An early return that reached the end needs no resumption either.
        assert_eq!(run(&[early(1.0)], false).0.unwrap(), StepOutcome::Complete);
    }

    #[test]
    fn termination_reports_the_time_reached() {
        let stop_early = Attempt { terminate: true, early: true, last_successful_time: 0.4 };
        let stop_at_end = Attempt { terminate: true, early: false, last_successful_time: 0.4 };
        assert_eq!(run(&[stop_early], true).0.unwrap(), StepOutcome::Terminated { reached: 0.4 });
        assert_eq!(run(&[stop_at_end], true).0.unwrap(), StepOutcome::Terminated { reached: 1.0 });
        // Termination on a resumed call ends at that call's time.
        let (outcome, _) = run(&[early(0.5), stop_early], true);
        assert_eq!(outcome.unwrap(), StepOutcome::Terminated { reached: 0.4 });
    }

    #[test]
    fn a_step_that_cannot_be_finished_is_an_error_naming_the_call() {
        let (outcome, resumed) = run(&[early(0.25)], false);
        let message = outcome.unwrap_err().to_string();
        assert!(message.contains("fmi3DoStep") && message.contains("returned early at t = 0.25"), "{message}");
        assert!(resumed.is_empty());
        // No progress: resuming would loop for ever.
        let message = run(&[early(0.5), early(0.5)], true).0.unwrap_err().to_string();
        assert!(message.contains("cannot finish the step to 1"), "{message}");
        // An FMU that keeps returning early a little further each time is given up on.
        let mut t = 0.0;
        let outcome = finish_step(0.0, 1.0, early(1e-9), true, |from, _| {
            t = from + 1e-9;
            Ok(early(t))
        });
        assert!(outcome.unwrap_err().to_string().contains(&format!("{MAX_EARLY_RETURNS} times")));
    }
}
