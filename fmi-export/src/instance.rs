//! The version-neutral core: one instance holding the model, its state machine, time and
//! logger. Every check the standard asks for lives here once; `fmi2.rs` and `fmi3.rs` only
//! convert C arguments and statuses.
//!
//! Split by concern: this file holds the instance and its lifecycle (creation, the registry
//! of live pointers, the call wrapper, initialisation, steps, reset); [`Scalar`] the value
//! types and their checks (`scalar.rs`); what value references stand for (`lookup.rs`); the
//! get path (`get.rs`) and the set path (`set.rs`).
//!
//! Status handling: a call's result is one [`Status`]; Error puts the instance in
//! [`State::Error`], Fatal in [`State::Fatal`], and every non-OK result is logged through the
//! importer's callback with the function's name.

use std::ffi::{c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use serde::{Deserialize, Serialize};

use quadfmi_fmi_types::FmiVersion;

use crate::block::BlockLayout;
use crate::failure::{panic_message, CallResult, Failure};
use crate::logger::{Logger, Status};
use crate::model::{InstanceContext, Model, ModelError, ModelResult};
use crate::registry;
use crate::resolved::{LastTwo, Resolved};
use crate::rules::{settable, SetPhase};
use crate::state::{allowed, Function, State};
use crate::value_refs::ValueRefs;
use crate::variable::Causality;

mod get;
mod lookup;
mod scalar;
mod set;

pub use scalar::{Previous, Scalar};
use set::phase_bit;

/// The first word of every instance, telling its version (and that it is one of this layer's).
const fn magic(version: FmiVersion) -> u64 {
    match version {
        FmiVersion::Fmi2 => 0x4649_4d32_5f49_4e53, // "FIM2_INS"
        FmiVersion::Fmi3 => 0x4649_4d33_5f49_4e53, // "FIM3_INS"
    }
}

/// Everything an FMU state snapshot captures: the model and the layer's own state.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound(serialize = "M: Serialize", deserialize = "M: serde::de::DeserializeOwned"))]
pub struct Core<M> {
    /// The model.
    pub model: M,
    /// The state machine.
    pub state: State,
    /// Current time: the last `t + h` the importer stepped to, or the start time.
    pub time: f64,
    /// Start time from SetupExperiment / EnterInitializationMode.
    pub start_time: f64,
    /// Stop time, if the importer defined one.
    pub stop_time: Option<f64>,
    /// The latest end a step may have: the stop time within the time tolerance, if defined.
    step_end_limit: f64,
}

impl<M: Model> Core<M> {
    fn fresh(model: M) -> Self {
        Core {
            model,
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            step_end_limit: f64::MAX,
        }
    }
}

/// One FMU instance, boxed and handed to the importer as an opaque pointer. `repr(C)` keeps
/// `magic` first for every model.
#[repr(C)]
pub struct Instance<M: Model> {
    magic: u64,
    version: FmiVersion,
    /// The importer's callback.
    pub logger: Logger,
    /// Model, state and time.
    pub core: Core<M>,
    ctx: InstanceContext,
    refs: ValueRefs,
    /// Strings handed out by the last GetString; valid until the next call.
    strings: Vec<CString>,
    /// Previous values of the elements a set call writes, kept to write them back if the
    /// model refuses one (reused, so setting values does not allocate).
    previous: Previous,
    /// What the value references of the last two gets and of the last set stood for.
    last_gets: LastTwo<M::Var>,
    last_set: Resolved<M::Var>,
    /// Per variable, the set phases in which the importer may set it (bits of [`phase_bit`]).
    settable_in: Vec<u8>,
    /// Where the Float64 outputs and inputs sit in the model's blocks of them (see
    /// [`Model::f64_outputs`]).
    outputs: BlockLayout<M::Var>,
    inputs: BlockLayout<M::Var>,
}

/// A step the model refused (Discard if it may be retried) or panicked in.
#[cold]
fn step_failed(t: f64, h: f64, why: &str, discard: bool) -> Failure {
    let message = format!("step from t = {t} by h = {h}: {why}");
    if discard {
        Failure::discard(message)
    } else {
        Failure::error(message)
    }
}

/// Logs, through the logger it had, that exported function `name` was called on an instance
/// that was already freed; any other pointer that is no live instance has no logger to tell.
#[cold]
pub fn refuse_freed(ptr: *mut c_void, name: &str) {
    if let Some(logger) = registry::freed_logger(ptr as usize) {
        let message = format!("{name}: the instance was already freed; the call is ignored");
        let _ = catch_unwind(AssertUnwindSafe(|| logger.status(Status::Error, &message)));
    }
}

/// Relative tolerance for comparing the importer's time with the instance's.
fn time_tolerance(time: f64) -> f64 {
    1e-9 * time.abs().max(1.0)
}

impl<M: Model> Instance<M> {
    /// Creates an instance with the model at its start values.
    pub fn new(version: FmiVersion, ctx: InstanceContext, logger: Logger) -> Result<Self, ModelError> {
        let model = M::new(&ctx)?;
        Ok(Instance {
            magic: magic(version),
            version,
            logger,
            core: Core::fresh(model),
            ctx,
            refs: ValueRefs::new(M::variables()),
            strings: Vec::new(),
            previous: Previous::default(),
            last_gets: LastTwo::default(),
            last_set: Resolved::default(),
            settable_in: M::variables()
                .iter()
                .map(|var| {
                    [SetPhase::Instantiated, SetPhase::Initialization, SetPhase::Stepping]
                        .into_iter()
                        .filter(|&phase| settable(var, phase).is_ok())
                        .map(phase_bit)
                        .sum()
                })
                .collect(),
            outputs: BlockLayout::new(M::variables(), Causality::Output),
            inputs: BlockLayout::new(M::variables(), Causality::Input),
        })
    }

    /// Boxes the instance for the importer and records it as live.
    pub fn into_raw(self) -> *mut c_void {
        let ptr = Box::into_raw(Box::new(self));
        registry::register(ptr as usize);
        ptr.cast()
    }

    /// The instance behind an importer's pointer, if it is a live instance of `version`. A
    /// pointer that is not live (null, freed, foreign) is refused without being read.
    ///
    /// # Safety
    /// No other reference to the instance may be in use (FMI: one call per instance at a time).
    #[inline]
    pub unsafe fn from_raw<'a>(ptr: *mut c_void, version: FmiVersion) -> Option<&'a mut Self> {
        if !registry::is_live(ptr as usize) {
            return None;
        }
        let instance = ptr.cast::<Self>();
        // SAFETY: a live instance of this library, made by `into_raw`. Only the magic is read
        // before it is known to be one of this version.
        let found = unsafe { std::ptr::addr_of!((*instance).magic).read() };
        if found != magic(version) {
            return None;
        }
        // SAFETY: a live instance made by `into_raw` for `version`.
        Some(unsafe { &mut *instance })
    }

    /// Frees an instance from [`Instance::into_raw`]; ignores null and foreign pointers, and
    /// logs a second free of the same pointer through the freed instance's logger.
    ///
    /// # Safety
    /// As for [`Instance::from_raw`].
    pub unsafe fn free(ptr: *mut c_void, version: FmiVersion, name: &str) {
        // SAFETY: forwarded.
        match unsafe { Self::from_raw(ptr, version) } {
            Some(instance) if registry::unregister(ptr as usize, &instance.logger) => {
                // SAFETY: the pointer came from Box::into_raw and is no longer live.
                drop(unsafe { Box::from_raw(ptr.cast::<Self>()) });
            }
            _ => refuse_freed(ptr, name),
        }
    }

    /// Runs the body of exported function `name` if the state machine allows it, catching
    /// panics, then applies and logs the result.
    #[inline]
    pub fn run(
        &mut self,
        name: &str,
        function: Function,
        body: impl FnOnce(&mut Self) -> CallResult<Status>,
    ) -> Status {
        if !allowed(function, self.core.state) {
            return self.refuse_in_state(name);
        }
        // The result is applied inside the catch, so that only the status crosses it: a result
        // passed out of `catch_unwind` is read back wider than it was written, which stalls
        // every call.
        match catch_unwind(AssertUnwindSafe(|| {
            let result = body(self);
            self.finish(name, result)
        })) {
            Ok(status) => status,
            Err(payload) => {
                let failure = Failure::error(format!("internal error (panic): {}", panic_message(payload.as_ref())));
                self.fail(name, failure)
            }
        }
    }

    /// Refuses a call that the state machine does not allow now.
    #[cold]
    #[inline(never)]
    fn refuse_in_state(&mut self, name: &str) -> Status {
        let state = self.core.state;
        self.fail(name, Failure::error(format!("not allowed in state {state:?} (illegal call sequence)")))
    }

    /// Applies a call's result to the state machine and logs a failure.
    #[inline]
    pub fn finish(&mut self, name: &str, result: CallResult<Status>) -> Status {
        match result {
            Ok(status) => status,
            Err(failure) => self.fail(name, failure),
        }
    }

    /// The failure half of [`Instance::finish`], kept out of every call's fast path.
    #[cold]
    #[inline(never)]
    fn fail(&mut self, name: &str, failure: Failure) -> Status {
        match failure.status {
            Status::Error if self.core.state != State::Fatal => self.core.state = State::Error,
            Status::Fatal => self.core.state = State::Fatal,
            _ => {}
        }
        let logger = &self.logger;
        let message = format!("{name}: {}", failure.message);
        // A panicking callback must not unwind into the importer either.
        let _ = catch_unwind(AssertUnwindSafe(|| logger.status(failure.status, &message)));
        failure.status
    }

    /// Logs an informational message in category `logEvents`.
    pub fn event(&self, message: &str) {
        let logger = &self.logger;
        let _ = catch_unwind(AssertUnwindSafe(|| logger.event(message)));
    }

    /// Runs a model call that must leave the model unchanged when it fails or panics.
    fn guarded(&mut self, what: &str, call: impl FnOnce(&mut M) -> ModelResult<()>) -> CallResult<()> {
        let backup = self.core.model.clone();
        let model = &mut self.core.model;
        let outcome = catch_unwind(AssertUnwindSafe(|| call(model)));
        let failure = match outcome {
            Ok(Ok(())) => return Ok(()),
            Ok(Err(e)) if e.discard => Failure::discard(format!("{what}: {e}")),
            Ok(Err(e)) => Failure::error(format!("{what}: {e}")),
            Err(payload) => {
                Failure::error(format!("{what}: internal error (panic): {}", panic_message(payload.as_ref())))
            }
        };
        self.core.model = backup;
        Err(failure)
    }

    /// FMI 2.0 SetupExperiment (and the first half of FMI 3.0 EnterInitializationMode).
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult<Status> {
        if !start.is_finite() {
            return Err(Failure::error(format!("start time {start} is not finite")));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start {
                return Err(Failure::error(format!("stop time {stop} is before the start time {start}")));
            }
        }
        self.core.start_time = start;
        self.core.time = start;
        self.core.stop_time = stop;
        self.core.step_end_limit = stop.map_or(f64::MAX, |stop| stop + time_tolerance(stop));
        Ok(Status::Ok)
    }

    /// Enters initialisation mode.
    pub fn enter_initialization(&mut self) -> CallResult<Status> {
        let (start, stop) = (self.core.start_time, self.core.stop_time);
        self.guarded("entering initialisation", |m| m.enter_initialization(start, stop))?;
        self.core.state = State::InitializationMode;
        self.event(&format!("initialisation mode, start time {start}, stop time {stop:?}"));
        Ok(Status::Ok)
    }

    /// Leaves initialisation mode for step mode.
    pub fn exit_initialization(&mut self) -> CallResult<Status> {
        self.guarded("leaving initialisation", |m| m.exit_initialization())
            .map_err(|f| Failure { status: f.status.max(Status::Error), ..f })?;
        self.core.state = State::StepMode;
        self.event("step mode");
        Ok(Status::Ok)
    }

    /// Advances from `t` to `t + h`. Refuses a communication point other than the instance's
    /// time, `h <= 0` and stepping past the stop time; a model failure leaves the model as it
    /// was and returns Discard or Error.
    #[inline(always)]
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult<Status> {
        let now = self.core.time;
        let end = t + h;
        let limit = self.core.step_end_limit;
        // One test passes every acceptable step: h > 0, t at the instance's time, a finite end
        // not past the stop time (NaN and infinities fail it). A refused one is explained apart.
        if !(h > 0.0 && (t - now).abs() <= time_tolerance(now) && end <= limit) {
            return Err(self.refused_step(t, h));
        }
        // No copy of the model: `Model::do_step` leaves the model as it was when it fails, and
        // a panic puts the instance in the Error state, from which only a restored FMU state,
        // a reset or freeing the instance lead on.
        let model = &mut self.core.model;
        match catch_unwind(AssertUnwindSafe(|| model.do_step(t, h))) {
            Ok(Ok(())) => {}
            Ok(Err(e)) => return Err(step_failed(t, h, &e.message, e.discard)),
            Err(payload) => {
                let why = format!("internal error (panic): {}", panic_message(payload.as_ref()));
                return Err(step_failed(t, h, &why, false));
            }
        }
        // Exactly what the importer computes for the next communication point.
        self.core.time = end;
        Ok(Status::Ok)
    }

    /// Why `do_step(t, h)` is refused.
    #[cold]
    fn refused_step(&self, t: f64, h: f64) -> Failure {
        let now = self.core.time;
        let end = t + h;
        if !t.is_finite() {
            Failure::error(format!("communication point {t} is not finite"))
        } else if !(h > 0.0 && h.is_finite()) {
            Failure::error(format!("communication step size must be > 0, got {h}"))
        } else if (t - now).abs() > time_tolerance(now) {
            Failure::error(format!("communication point {t} differs from the FMU's time: expected {now}, got {t}"))
        } else {
            let stop = self.core.stop_time.unwrap_or(f64::INFINITY);
            Failure::error(format!("a step from {t} by {h} ends at {end}, past the stop time {stop}"))
        }
    }

    /// Terminates the simulation.
    pub fn terminate(&mut self) -> CallResult<Status> {
        self.core.state = State::Terminated;
        self.event("terminated");
        Ok(Status::Ok)
    }

    /// Recreates the model with [`Model::new`] and returns to the instantiated state.
    pub fn reset(&mut self) -> CallResult<Status> {
        let ctx = &self.ctx;
        let model = catch_unwind(AssertUnwindSafe(|| M::new(ctx)))
            .map_err(|p| Failure::error(format!("internal error (panic): {}", panic_message(p.as_ref()))))?
            .map_err(|e| Failure::error(format!("recreating the model: {e}")))?;
        self.core = Core::fresh(model);
        self.strings.clear();
        self.event("reset");
        Ok(Status::Ok)
    }
}
