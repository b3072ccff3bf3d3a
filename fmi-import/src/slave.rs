//! One simulation unit as the scheduler sees it, whatever the FMI version (or none: signal sources
//! and test mocks implement it too).
//!
//! Call order: [`Slave::enter_initialization`] → gets/sets → [`Slave::exit_initialization`] →
//! (sets, [`Slave::do_step`], gets)* → [`Slave::terminate`]. Start values may be set between
//! creation and `enter_initialization`. Values move as arrays addressed by value references; for
//! an FMI 3.0 array variable one value reference covers several consecutive values, so `values`
//! may be longer than `vrs`.

use std::ops::Range;

use crate::description::ModelDescription;
use crate::error::{Error, ErrorKind, Result};
use crate::time::Clock;

/// How a communication step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// The step reached its end time.
    Complete,
    /// The unit asks to end the simulation (FMI terminateSimulation); the step reached
    /// `reached` seconds.
    Terminated {
        /// The time the unit reached.
        reached: f64,
    },
}

/// A saved state, valid for the slave that produced it until released.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateId(pub usize);

/// One instance of a co-simulation unit. Implementations must never panic on foreign input:
/// every failure is an `Err` naming the call.
pub trait Slave: Send {
    /// The instance name.
    fn name(&self) -> &str;

    /// The unit's description: variables, causalities, dependencies, capabilities.
    fn description(&self) -> &ModelDescription;

    /// Declares the experiment before any start value is set, as fmpy and libcosim do: FMI 2.0
    /// FMUs may reset their variables in `fmi2SetupExperiment` (20-sim FMUs do). Optional:
    /// [`Slave::enter_initialization`] declares the experiment if this was not called.
    fn setup_experiment(&mut self, _start: f64, _stop: Option<f64>, _tolerance: Option<f64>) -> Result<()> {
        Ok(())
    }

    /// Declares the experiment (unless [`Slave::setup_experiment`] did) and enters initialisation mode.
    fn enter_initialization(&mut self, start: f64, stop: Option<f64>, tolerance: Option<f64>) -> Result<()>;

    /// Leaves initialisation mode; the unit is then ready to step.
    fn exit_initialization(&mut self) -> Result<()>;

    /// Advances from `t` by `h` seconds.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome>;

    /// Steps from tick `ticks.start` of `clock` to tick `ticks.end`, one tick at a time, with
    /// nothing exchanged in between; a step that does not complete ends the stretch (an error
    /// names the time it started at). Returns the tick reached and how the last step ended.
    /// One call for a stretch of steps saves the master a dynamic call and its bookkeeping
    /// per step.
    fn do_steps(&mut self, clock: Clock, ticks: Range<u64>) -> Result<(u64, StepOutcome)> {
        let mut t = clock.time(ticks.start);
        for k in ticks.clone() {
            let t_end = clock.time(k + 1);
            let outcome = self.do_step(t, t_end - t).map_err(|e| e.at_time(t))?;
            if outcome != StepOutcome::Complete {
                return Ok((k + 1, outcome));
            }
            t = t_end;
        }
        Ok((ticks.end.max(ticks.start), StepOutcome::Complete))
    }

    /// Ends the simulation of this instance.
    fn terminate(&mut self) -> Result<()>;

    /// Reads Float64 values.
    fn get_f64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()>;
    /// Writes Float64 values.
    fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()>;
    /// Reads Int32 values. A unit without Int32 variables need not implement it: the default
    /// is an error naming the unit and the type.
    fn get_i32(&mut self, _vrs: &[u32], _values: &mut [i32]) -> Result<()> {
        Err(lacks(self.name(), "Int32 values"))
    }
    /// Writes Int32 values (by default an error, as [`Slave::get_i32`]).
    fn set_i32(&mut self, _vrs: &[u32], _values: &[i32]) -> Result<()> {
        Err(lacks(self.name(), "Int32 values"))
    }
    /// Reads Boolean values (by default an error naming the unit and the type).
    fn get_bool(&mut self, _vrs: &[u32], _values: &mut [bool]) -> Result<()> {
        Err(lacks(self.name(), "Boolean values"))
    }
    /// Writes Boolean values (by default an error naming the unit and the type).
    fn set_bool(&mut self, _vrs: &[u32], _values: &[bool]) -> Result<()> {
        Err(lacks(self.name(), "Boolean values"))
    }
    /// Reads String values (by default an error naming the unit and the type).
    fn get_string(&mut self, _vrs: &[u32], _values: &mut [String]) -> Result<()> {
        Err(lacks(self.name(), "String values"))
    }
    /// Writes String values (by default an error naming the unit and the type).
    fn set_string(&mut self, _vrs: &[u32], _values: &[String]) -> Result<()> {
        Err(lacks(self.name(), "String values"))
    }

    /// Saves the current state (by default an error: the unit cannot save its state).
    fn save_state(&mut self) -> Result<StateId> {
        Err(lacks(self.name(), "saving its state"))
    }
    /// Goes back to a saved state (by default an error, as [`Slave::save_state`]).
    fn restore_state(&mut self, _state: StateId) -> Result<()> {
        Err(lacks(self.name(), "saving its state"))
    }
    /// Forgets a saved state (by default an error, as [`Slave::save_state`]).
    fn release_state(&mut self, _state: StateId) -> Result<()> {
        Err(lacks(self.name(), "saving its state"))
    }
    /// The bytes of a saved state, which [`Slave::deserialize_state`] of an instance of the
    /// same unit (also in another process) turns back into a state (by default an error: the
    /// unit cannot serialize its state).
    fn serialize_state(&mut self, _state: StateId) -> Result<Vec<u8>> {
        Err(lacks(self.name(), "serializing its state"))
    }
    /// A saved state made from the bytes of [`Slave::serialize_state`], to be restored with
    /// [`Slave::restore_state`] (by default an error, as [`Slave::serialize_state`]).
    fn deserialize_state(&mut self, _bytes: &[u8]) -> Result<StateId> {
        Err(lacks(self.name(), "serializing its state"))
    }
}

/// The error of a call that unit `name` does not support: it has no `what`.
fn lacks(name: &str, what: &str) -> Error {
    Error::new(ErrorKind::Usage, format!("instance '{name}' does not support {what}"))
}
