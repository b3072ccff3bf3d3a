//! A unit whose every call is noted in the breadcrumb before it is made and after it returns,
//! so that the supervising process can name the instance, the FMI call and the time of a
//! crash or a hang. It changes nothing else: values, statuses and errors pass through.

use std::mem::ManuallyDrop;
use std::ops::Range;
use std::sync::Arc;

use quadfmi_fmi_import::description::{FmiVersion, ModelDescription};
use quadfmi_fmi_import::error::Result;
use quadfmi_fmi_import::slave::{Slave, StateId, StepOutcome};
use quadfmi_fmi_import::time::Clock;

use super::breadcrumb::Call;
use super::channel::Channel;

/// A [`Slave`] that notes its calls in a [`Channel`]'s breadcrumb.
pub struct Watched {
    inner: ManuallyDrop<Box<dyn Slave>>,
    unit: u32,
    version: u8,
    channel: Arc<Channel>,
    /// The simulation time of the next call: the start, then the end of the last step.
    now: f64,
}

impl Watched {
    /// Wraps `inner`, the unit numbered `unit` in the names the child announces.
    pub fn new(inner: Box<dyn Slave>, unit: u32, channel: Arc<Channel>) -> Self {
        let version = match inner.description().fmi_version {
            FmiVersion::Fmi2 => 2,
            FmiVersion::Fmi3 => 3,
        };
        Watched { inner: ManuallyDrop::new(inner), unit, version, channel, now: 0.0 }
    }

    #[inline]
    fn noted<T>(&mut self, call: Call, time: f64, f: impl FnOnce(&mut dyn Slave) -> T) -> T {
        self.channel.enter(Some(self.unit), self.version, call, time);
        let result = f(self.inner.as_mut());
        self.channel.leave();
        result
    }
}

impl Slave for Watched {
    fn name(&self) -> &str {
        self.inner.name()
    }

    fn description(&self) -> &ModelDescription {
        self.inner.description()
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>, tolerance: Option<f64>) -> Result<()> {
        self.now = start;
        self.noted(Call::SetupExperiment, start, |s| s.setup_experiment(start, stop, tolerance))
    }

    fn enter_initialization(&mut self, start: f64, stop: Option<f64>, tolerance: Option<f64>) -> Result<()> {
        self.now = start;
        self.noted(Call::EnterInitialization, start, |s| s.enter_initialization(start, stop, tolerance))
    }

    fn exit_initialization(&mut self) -> Result<()> {
        self.noted(Call::ExitInitialization, self.now, |s| s.exit_initialization())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome> {
        let outcome = self.noted(Call::DoStep, t, |s| s.do_step(t, h));
        self.now = t + h;
        outcome
    }

    fn do_steps(&mut self, clock: Clock, ticks: Range<u64>) -> Result<(u64, StepOutcome)> {
        // Step by step (the trait's default), so that the breadcrumb has each step's time.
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

    fn terminate(&mut self) -> Result<()> {
        self.noted(Call::Terminate, self.now, |s| s.terminate())
    }

    fn get_f64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        self.noted(Call::GetFloat64, self.now, |s| s.get_f64(vrs, values))
    }

    fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        self.noted(Call::SetFloat64, self.now, |s| s.set_f64(vrs, values))
    }

    fn get_i32(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        self.noted(Call::GetInt32, self.now, |s| s.get_i32(vrs, values))
    }

    fn set_i32(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        self.noted(Call::SetInt32, self.now, |s| s.set_i32(vrs, values))
    }

    fn get_bool(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<()> {
        self.noted(Call::GetBoolean, self.now, |s| s.get_bool(vrs, values))
    }

    fn set_bool(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        self.noted(Call::SetBoolean, self.now, |s| s.set_bool(vrs, values))
    }

    fn get_string(&mut self, vrs: &[u32], values: &mut [String]) -> Result<()> {
        self.noted(Call::GetString, self.now, |s| s.get_string(vrs, values))
    }

    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Result<()> {
        self.noted(Call::SetString, self.now, |s| s.set_string(vrs, values))
    }

    fn save_state(&mut self) -> Result<StateId> {
        self.noted(Call::GetState, self.now, |s| s.save_state())
    }

    fn restore_state(&mut self, state: StateId) -> Result<()> {
        self.noted(Call::SetState, self.now, |s| s.restore_state(state))
    }

    fn release_state(&mut self, state: StateId) -> Result<()> {
        self.noted(Call::FreeState, self.now, |s| s.release_state(state))
    }

    fn serialize_state(&mut self, state: StateId) -> Result<Vec<u8>> {
        self.noted(Call::SerializeState, self.now, |s| s.serialize_state(state))
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<StateId> {
        self.noted(Call::DeserializeState, self.now, |s| s.deserialize_state(bytes))
    }
}

impl Drop for Watched {
    fn drop(&mut self) {
        // Freeing the instance is a call into the FMU like any other.
        self.channel.enter(Some(self.unit), self.version, Call::FreeInstance, self.now);
        // SAFETY: `inner` is dropped exactly once, here, and not used afterwards.
        unsafe { ManuallyDrop::drop(&mut self.inner) };
        self.channel.leave();
    }
}
