//! The version-neutral core: one instance holding the model, its state machine, time and
//! logger. Every check the standard asks for lives here once; `fmi2.rs` and `fmi3.rs` only
//! convert C arguments and statuses.
//!
//! Status handling: a call's result is one [`Status`]; Error puts the instance in
//! [`State::Error`], Fatal in [`State::Fatal`], and every non-OK result is logged through the
//! importer's callback with the function's name.

use std::ffi::{c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use serde::{Deserialize, Serialize};

use crate::logger::{Logger, Status};
use crate::registry;
use crate::model::{copy_elements, Elements, InstanceContext, Model, ModelResult};
use crate::resolved::{Resolved, Run, Span};
use crate::rules::{settable, SetPhase};
use crate::state::{allowed, Function, State};
use crate::value_refs::{element_name, Target, ValueRefs};
use crate::variable::{Causality, VarType, Variable};
use fmi_types::FmiVersion;

/// The first word of every instance, telling its version (and that it is one of this layer's).
const fn magic(version: FmiVersion) -> u64 {
    match version {
        FmiVersion::Fmi2 => 0x4649_4d32_5f49_4e53, // "FIM2_INS"
        FmiVersion::Fmi3 => 0x4649_4d33_5f49_4e53, // "FIM3_INS"
    }
}

/// A failed call: the status to return and the message to log.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// Discard, Error or Fatal.
    pub status: Status,
    /// What went wrong.
    pub message: String,
}

impl Failure {
    /// An Error.
    pub fn error(message: impl Into<String>) -> Self {
        Failure { status: Status::Error, message: message.into() }
    }

    /// A Discard.
    pub fn discard(message: impl Into<String>) -> Self {
        Failure { status: Status::Discard, message: message.into() }
    }
}

/// Result of the body of an exported function.
pub type CallResult<T> = Result<T, Failure>;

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
        Core { model, state: State::Instantiated, time: 0.0, start_time: 0.0, stop_time: None, step_end_limit: f64::MAX }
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
    /// What the value references of the last get and of the last set stood for.
    last_get: Resolved<M::Var>,
    last_set: Resolved<M::Var>,
    /// Per variable, the set phases in which the importer may set it (bits of [`phase_bit`]).
    settable_in: Vec<u8>,
    /// Per variable, where its values start in the model's block of Float64 outputs (see
    /// [`Model::f64_outputs`]), for the Float64 outputs, and in that of inputs likewise.
    output_offsets: Vec<Option<usize>>,
    input_offsets: Vec<Option<usize>>,
}

/// Per variable of `M`, where its values start in a block of the Float64 variables of
/// `causality`, one after another in table order.
fn block_offsets<M: Model>(causality: Causality) -> Vec<Option<usize>> {
    M::variables()
        .iter()
        .scan(0, |next, var| {
            let in_block = var.ty == VarType::Float64 && var.causality == causality;
            let offset = in_block.then_some(*next);
            *next += if in_block { var.len() } else { 0 };
            Some(offset)
        })
        .collect()
}

/// The bit of a set phase in [`Instance`]'s settability table.
fn phase_bit(phase: SetPhase) -> u8 {
    match phase {
        SetPhase::Instantiated => 1,
        SetPhase::Initialization => 2,
        SetPhase::Stepping => 4,
    }
}

/// Reusable buffers of previous values, one per type.
#[derive(Default)]
pub struct Previous {
    f64: Vec<f64>,
    i32: Vec<i32>,
    bool: Vec<bool>,
    string: Vec<String>,
}

/// A value type the importer can get and set.
pub trait Scalar: Sized + Clone + std::fmt::Debug {
    /// The table type it belongs to.
    const TYPE: VarType;
    /// Reads one element from the model.
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self>;
    /// Writes one element to the model.
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()>;
    /// Reads the elements of a whole get call, variable by variable (see [`Model::get_f64s`]).
    fn get_list<M: Model>(model: &mut M, list: &[Elements<M::Var>], out: &mut [Self]) -> ModelResult<()> {
        let mut slots = out.iter_mut();
        for e in list {
            for (element, slot) in (e.first..e.first + e.len).zip(slots.by_ref()) {
                *slot = Self::get(model, e.var, element)?;
            }
        }
        Ok(())
    }
    /// Writes the elements of a whole set call of inputs (see [`Model::set_f64s`]).
    fn set_list<M: Model>(model: &mut M, list: &[Elements<M::Var>], values: &[Self]) -> ModelResult<()> {
        let mut values = values.iter();
        for e in list {
            for (element, value) in (e.first..e.first + e.len).zip(values.by_ref()) {
                Self::set(model, e.var, element, value.clone())?;
            }
        }
        Ok(())
    }
    /// The value of `time` (only Float64 has one).
    fn from_time(_time: f64) -> Option<Self> {
        None
    }
    /// Reads `runs` of the model's block of outputs of this type into `out`; false if the model
    /// keeps no such block (see [`Model::f64_outputs`]).
    fn read_block<M: Model>(_model: &mut M, _runs: &[Run], _out: &mut [Self]) -> ModelResult<bool> {
        Ok(false)
    }
    /// Writes `values` into `runs` of the model's block of inputs of this type; false if the
    /// model lends no such block (see [`Model::f64_inputs`]).
    fn write_block<M: Model>(_model: &mut M, _runs: &[Run], _values: &[Self]) -> ModelResult<bool> {
        Ok(false)
    }
    /// Whether a value passes every check that does not depend on its variable.
    fn is_plain(&self) -> bool {
        true
    }
    /// Whether all of `values` do (see [`Scalar::is_plain`]).
    fn all_plain(values: &[Self]) -> bool {
        values.iter().all(Self::is_plain)
    }
    /// Checks a value before any value of the call is applied.
    fn check<V>(&self, _var: &Variable<V>) -> Result<(), String> {
        Ok(())
    }
    /// Checks values of one variable: the index of the first refused one and why.
    fn check_all<V>(values: &[Self], var: &Variable<V>) -> Result<(), (usize, String)> {
        for (k, value) in values.iter().enumerate() {
            value.check(var).map_err(|why| (k, why))?;
        }
        Ok(())
    }
    /// The buffer of previous values of this type.
    fn previous(buffers: &mut Previous) -> &mut Vec<Self>;
}

#[inline]
fn check_range<V>(var: &Variable<V>, value: f64) -> Result<(), String> {
    if var.min.is_some_and(|min| value < min) || var.max.is_some_and(|max| value > max) {
        return Err(out_of_range(var, value));
    }
    Ok(())
}

#[cold]
fn out_of_range<V>(var: &Variable<V>, value: f64) -> String {
    format!(
        "'{}' = {value} is outside [{}, {}]",
        var.name,
        var.min.unwrap_or(f64::NEG_INFINITY),
        var.max.unwrap_or(f64::INFINITY)
    )
}

#[cold]
fn short_block(what: &str, len: usize, run: &Run) -> crate::model::ModelError {
    crate::model::ModelError::error(format!(
        "the model's block of Float64 {what} has {len} values, fewer than the {} of its variable table",
        run.from + run.len
    ))
}

#[cold]
fn not_finite<V>(var: &Variable<V>, value: f64) -> String {
    format!("'{}' = {value} is not a finite number", var.name)
}

impl Scalar for f64 {
    const TYPE: VarType = VarType::Float64;
    fn previous(buffers: &mut Previous) -> &mut Vec<Self> {
        &mut buffers.f64
    }
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self> {
        model.get_f64(var, index)
    }
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()> {
        model.set_f64(var, index, value)
    }
    fn get_list<M: Model>(model: &mut M, list: &[Elements<M::Var>], out: &mut [Self]) -> ModelResult<()> {
        model.get_f64s(list, out)
    }
    fn set_list<M: Model>(model: &mut M, list: &[Elements<M::Var>], values: &[Self]) -> ModelResult<()> {
        model.set_f64s(list, values)
    }
    fn from_time(time: f64) -> Option<Self> {
        Some(time)
    }
    fn read_block<M: Model>(model: &mut M, runs: &[Run], out: &mut [Self]) -> ModelResult<bool> {
        let Some(block) = model.f64_outputs()? else {
            return Ok(false);
        };
        let mut at = 0;
        for run in runs {
            let Some(from) = block.get(run.from..run.from + run.len) else {
                return Err(short_block("outputs", block.len(), run));
            };
            copy_elements(from, 0, &mut out[at..at + run.len])?;
            at += run.len;
        }
        Ok(true)
    }
    fn write_block<M: Model>(model: &mut M, runs: &[Run], values: &[Self]) -> ModelResult<bool> {
        let Some(block) = model.f64_inputs() else {
            return Ok(false);
        };
        let mut at = 0;
        for run in runs {
            let Some(to) = block.get_mut(run.from..run.from + run.len) else {
                return Err(short_block("inputs", block.len(), run));
            };
            to.copy_from_slice(&values[at..at + run.len]);
            at += run.len;
        }
        model.f64_inputs_written()?;
        Ok(true)
    }
    fn is_plain(&self) -> bool {
        self.is_finite()
    }
    fn all_plain(values: &[Self]) -> bool {
        // x * 0 is ±0 for a finite x and NaN otherwise; summed in four independent lanes, the
        // common call (all finite) is checked in one branch-free, vectorised pass.
        let mut lanes = [0.0; 4];
        let chunks = values.chunks_exact(4);
        let tail: f64 = chunks.remainder().iter().map(|v| v * 0.0).sum();
        for chunk in chunks {
            for (lane, v) in lanes.iter_mut().zip(chunk) {
                *lane += v * 0.0;
            }
        }
        lanes.iter().sum::<f64>() + tail == 0.0
    }
    fn check<V>(&self, var: &Variable<V>) -> Result<(), String> {
        if !self.is_finite() {
            return Err(not_finite(var, *self));
        }
        check_range(var, *self)
    }
}

impl Scalar for i32 {
    const TYPE: VarType = VarType::Int32;
    fn previous(buffers: &mut Previous) -> &mut Vec<Self> {
        &mut buffers.i32
    }
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self> {
        model.get_i32(var, index)
    }
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()> {
        model.set_i32(var, index, value)
    }
    fn check<V>(&self, var: &Variable<V>) -> Result<(), String> {
        check_range(var, f64::from(*self))
    }
}

impl Scalar for bool {
    const TYPE: VarType = VarType::Boolean;
    fn previous(buffers: &mut Previous) -> &mut Vec<Self> {
        &mut buffers.bool
    }
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self> {
        model.get_bool(var, index)
    }
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()> {
        model.set_bool(var, index, value)
    }
}

impl Scalar for String {
    const TYPE: VarType = VarType::String;
    fn previous(buffers: &mut Previous) -> &mut Vec<Self> {
        &mut buffers.string
    }
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self> {
        model.get_string(var, index)
    }
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()> {
        model.set_string(var, index, &value)
    }
}

#[cold]
fn invalid_value<V: Copy>(var: &Variable<V>, element: usize, why: String) -> Failure {
    Failure::error(format!("{} ({why})", element_name(var, element)))
}

/// The name of elements `first..first + count` of `var`: the element's name for one, the
/// variable's for several.
fn span_name<V: Copy>(var: &Variable<V>, first: usize, count: usize) -> String {
    if count == 1 {
        element_name(var, first)
    } else {
        var.name.to_string()
    }
}

/// A model call for a whole get or set (`what`: "reading" or "setting") that failed.
#[cold]
fn list_failed<M: Model>(what: &str, spans: &[Span], e: crate::model::ModelError) -> Failure {
    let variables = M::variables();
    let names: Vec<String> = spans
        .iter()
        .filter_map(|span| match *span {
            Span::Time => None,
            Span::Elements { var, first, count } => Some(format!("'{}'", span_name(&variables[var], first, count))),
        })
        .collect();
    Failure { status: if e.discard { Status::Discard } else { Status::Error }, message: format!("{what} {}: {e}", names.join(", ")) }
}

/// What `vr` stands for in an instance of `M` created through `version`, checked to be of
/// type `ty`. Runs for every value reference of every get and set: the failures are built
/// out of line.
#[inline]
fn span_of<M: Model>(refs: &ValueRefs, version: FmiVersion, vr: u32, ty: VarType) -> CallResult<Span> {
    let variables = M::variables();
    let target = match version {
        FmiVersion::Fmi2 => refs.fmi2(vr),
        FmiVersion::Fmi3 => refs.fmi3(vr),
    };
    let (actual, span) = match target {
        None => return Err(unknown_reference(vr)),
        Some(Target::Time) => (VarType::Float64, Span::Time),
        Some(Target::Element { var, element }) => {
            (variables[var].ty, Span::Elements { var, first: element, count: 1 })
        }
        Some(Target::Whole { var }) => {
            (variables[var].ty, Span::Elements { var, first: 0, count: refs.len(var) })
        }
    };
    if actual != ty {
        return Err(wrong_type::<M>(version, vr, span, actual, ty));
    }
    Ok(span)
}

#[cold]
fn unknown_reference(vr: u32) -> Failure {
    Failure::error(format!("unknown value reference {vr}"))
}

#[cold]
fn wrong_type<M: Model>(version: FmiVersion, vr: u32, span: Span, actual: VarType, ty: VarType) -> Failure {
    let name = match span {
        Span::Time => "time",
        Span::Elements { var, .. } => M::variables()[var].name,
    };
    Failure::error(format!(
        "value reference {vr} ('{name}') is of type {}, not {}",
        type_name(version, actual),
        type_name(version, ty)
    ))
}

/// The standard's name of a value type.
fn type_name(version: FmiVersion, ty: VarType) -> &'static str {
    match version {
        FmiVersion::Fmi2 => ty.fmi2_name(),
        FmiVersion::Fmi3 => ty.fmi3_name(),
    }
}

/// The message of a caught panic.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_string()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "panic with a non-text payload".to_string()
    }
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
    pub fn new(version: FmiVersion, ctx: InstanceContext, logger: Logger) -> Result<Self, String> {
        let model = M::new(&ctx).map_err(|e| e.message)?;
        Ok(Instance {
            magic: magic(version),
            version,
            logger,
            core: Core::fresh(model),
            ctx,
            refs: ValueRefs::new(M::variables()),
            strings: Vec::new(),
            previous: Previous::default(),
            last_get: Resolved::default(),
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
            output_offsets: block_offsets::<M>(Causality::Output),
            input_offsets: block_offsets::<M>(Causality::Input),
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

    /// The FMI version of this instance.
    pub fn version(&self) -> FmiVersion {
        self.version
    }

    /// The context the model was created with.
    pub fn context(&self) -> &InstanceContext {
        &self.ctx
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
        let state = self.core.state;
        let result = if !allowed(function, state) {
            Err(Failure::error(format!("not allowed in state {state:?} (illegal call sequence)")))
        } else {
            match catch_unwind(AssertUnwindSafe(|| body(self))) {
                Ok(result) => result,
                Err(payload) => Err(Failure::error(format!(
                    "internal error (panic): {}",
                    panic_message(payload.as_ref())
                ))),
            }
        };
        self.finish(name, result)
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

    fn resolve(&self, vr: u32) -> CallResult<Target> {
        let target = match self.version {
            FmiVersion::Fmi2 => self.refs.fmi2(vr),
            FmiVersion::Fmi3 => self.refs.fmi3(vr),
        };
        target.ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))
    }

    /// What `vr` stands for, checked to be of type `ty`.
    fn span(&self, vr: u32, ty: VarType) -> CallResult<Span> {
        span_of::<M>(&self.refs, self.version, vr, ty)
    }

    /// Refuses value references of a type this layer does not export (FMI 3.0 Float32, ...).
    pub fn refuse_type(&self, vrs: &[u32], type_name: &str) -> CallResult<Status> {
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(&vr) => {
                self.resolve(vr)?;
                Err(Failure::error(format!(
                    "value reference {vr} is not of type {type_name}: this FMU has no {type_name} variables"
                )))
            }
        }
    }

    /// Number of elements behind `vrs` of type `ty` (FMI 3.0 `nValues`).
    pub fn element_count(&self, vrs: &[u32], ty: VarType) -> CallResult<usize> {
        let mut count = 0;
        for &vr in vrs {
            count += match self.span(vr, ty)? {
                Span::Time => 1,
                Span::Elements { count, .. } => count,
            };
        }
        Ok(count)
    }

    /// Reads every element behind `vrs`, handing each to `put(position, value)`; returns the
    /// number of elements. Allocates nothing.
    pub fn get_each<T: Scalar>(
        &mut self,
        vrs: &[u32],
        mut put: impl FnMut(usize, T),
    ) -> CallResult<usize> {
        let variables = M::variables();
        let mut position = 0;
        for &vr in vrs {
            match self.span(vr, T::TYPE)? {
                Span::Time => {
                    let time = T::from_time(self.core.time)
                        .ok_or_else(|| Failure::error("time is a Float64 variable"))?;
                    put(position, time);
                    position += 1;
                }
                Span::Elements { var, first, count } => {
                    let variable = &variables[var];
                    for element in first..first + count {
                        let value =
                            T::get(&mut self.core.model, variable.id, element).map_err(|e| {
                                Failure::error(format!(
                                    "reading '{}': {e}",
                                    element_name(variable, element)
                                ))
                            })?;
                        put(position, value);
                        position += 1;
                    }
                }
            }
        }
        Ok(position)
    }

    /// Reads every element behind `vrs` into `out`, which must hold exactly that many (FMI 3.0
    /// `nValues`); an array is read with one model call. Allocates nothing once the same
    /// references have been read before.
    pub fn get_into<T: Scalar>(&mut self, vrs: &[u32], out: &mut [T]) -> CallResult<()> {
        let (refs, version) = (&self.refs, self.version);
        let span = |vr| span_of::<M>(refs, version, vr, T::TYPE);
        self.last_get.resolve(vrs, T::TYPE, span, M::variables(), &self.settable_in, &self.output_offsets)?;
        let count = self.last_get.count();
        if count != out.len() {
            return Err(Failure::error(format!(
                "nValues = {}, but the value references have {count} elements",
                out.len()
            )));
        }
        if let Some(runs) = self.last_get.runs() {
            let read = T::read_block(&mut self.core.model, runs, out);
            if read.map_err(|e| list_failed::<M>("reading", self.last_get.spans(), e))? {
                return Ok(());
            }
        }
        match self.last_get.elements() {
            Some(list) => T::get_list(&mut self.core.model, list, out)
                .map_err(|e| list_failed::<M>("reading", self.last_get.spans(), e)),
            None => self.read_with_time(out),
        }
    }

    /// [`Instance::get_into`] for references that include `time`: span by span.
    fn read_with_time<T: Scalar>(&mut self, out: &mut [T]) -> CallResult<()> {
        let variables = M::variables();
        let mut position = 0;
        for span in self.last_get.spans() {
            let slots = &mut out[position..position + span.len()];
            match *span {
                Span::Time => {
                    slots[0] = T::from_time(self.core.time)
                        .ok_or_else(|| Failure::error("time is a Float64 variable"))?;
                }
                Span::Elements { var, first, count } => {
                    let variable = &variables[var];
                    let list = [Elements { var: variable.id, first, len: count }];
                    T::get_list(&mut self.core.model, &list, slots)
                        .map_err(|e| list_failed::<M>("reading", std::slice::from_ref(span), e))?;
                }
            }
            position += span.len();
        }
        Ok(())
    }

    /// Reads every element behind `vrs` into a new vector.
    pub fn get<T: Scalar>(&mut self, vrs: &[u32]) -> CallResult<Vec<T>> {
        let mut values = Vec::with_capacity(vrs.len());
        self.get_each(vrs, |_, v| values.push(v))?;
        Ok(values)
    }

    /// Reads strings and keeps them alive until the next call.
    pub fn get_strings(&mut self, vrs: &[u32]) -> CallResult<&[CString]> {
        let values: Vec<String> = self.get(vrs)?;
        self.strings = values
            .into_iter()
            .map(|s| CString::new(s.replace('\0', " ")).unwrap_or_default())
            .collect();
        Ok(&self.strings)
    }

    fn set_phase(&self) -> CallResult<SetPhase> {
        match self.core.state {
            State::Instantiated => Ok(SetPhase::Instantiated),
            State::InitializationMode => Ok(SetPhase::Initialization),
            State::StepMode | State::EventMode => Ok(SetPhase::Stepping),
            state => Err(Failure::error(format!("values cannot be set in state {state:?}"))),
        }
    }

    /// Writes every element behind `vrs`, element `i` taking `value(i)`; `n_values` is the
    /// number of values the importer passed. Everything is checked before anything is
    /// applied, and if the model refuses a value, the elements already written get their
    /// previous values back, so a refused call changes no variable. Allocates nothing for
    /// numbers and Booleans.
    pub fn set_each<T: Scalar>(
        &mut self,
        vrs: &[u32],
        n_values: usize,
        value: impl Fn(usize) -> T,
    ) -> CallResult<Status> {
        let plain = || (0..n_values).all(|i| value(i).is_plain());
        let check = |variable: &Variable<M::Var>, position: usize, end: usize| {
            (position..end).try_for_each(|i| value(i).check(variable).map_err(|why| (i - position, why)))
        };
        self.set_with(vrs, n_values, plain, check, &value, |model, list, _| {
            let mut position = 0;
            for e in list {
                for element in e.first..e.first + e.len {
                    T::set(model, e.var, element, value(position))?;
                    position += 1;
                }
            }
            Ok(())
        })
    }

    /// [`Instance::set_each`] for values that need no conversion: a call that sets only inputs
    /// writes them with one model call, or into the model's block of inputs.
    pub fn set_from<T: Scalar>(&mut self, vrs: &[u32], values: &[T]) -> CallResult<Status> {
        let check = |variable: &Variable<M::Var>, position: usize, end: usize| {
            T::check_all(&values[position..end], variable)
        };
        self.set_with(vrs, values.len(), || T::all_plain(values), check, &|i| values[i].clone(), |model, list, runs| {
            match runs {
                Some(runs) if T::write_block(model, runs, values)? => Ok(()),
                _ => T::set_list(model, list, values),
            }
        })
    }

    /// Checks a set call, then applies it. `plain()` says whether every value passes the checks
    /// that do not depend on its variable; otherwise, or if a variable declares a range, the
    /// values of positions `position..end`, which belong to one variable, go through
    /// `check(variable, position, end)`. A call that sets only inputs goes to the model through
    /// `write_inputs(model, elements, runs of the model's block of inputs if all are in it)`,
    /// any other one element by element, undone if the model refuses a value.
    fn set_with<T: Scalar>(
        &mut self,
        vrs: &[u32],
        n_values: usize,
        plain: impl FnOnce() -> bool,
        check: impl Fn(&Variable<M::Var>, usize, usize) -> Result<(), (usize, String)>,
        value: &impl Fn(usize) -> T,
        write_inputs: impl FnOnce(&mut M, &[Elements<M::Var>], Option<&[Run]>) -> ModelResult<()>,
    ) -> CallResult<Status> {
        let (refs, version) = (&self.refs, self.version);
        let span = |vr| span_of::<M>(refs, version, vr, T::TYPE);
        self.last_set.resolve(vrs, T::TYPE, span, M::variables(), &self.settable_in, &self.input_offsets)?;
        let phase = self.set_phase()?;
        let set = &self.last_set;
        // The usual call (variables settable now, no ranges, finite values) needs no check
        // per variable; any other one is checked variable by variable, naming the culprit.
        if !(set.settable_in(phase_bit(phase)) && !set.ranged() && plain()) {
            self.check_set(set.spans(), phase, n_values, check)?;
        }
        let count = set.count();
        if count != n_values {
            return Err(Failure::error(format!(
                "{n_values} values given for value references with {count} elements"
            )));
        }
        if let (true, Some(list)) = (set.inputs_only(), set.elements()) {
            write_inputs(&mut self.core.model, list, set.runs()).map_err(|e| list_failed::<M>("setting", set.spans(), e))?;
            return Ok(Status::Ok);
        }
        let resolved = std::mem::take(&mut self.last_set);
        let outcome = self.apply(resolved.spans(), value);
        self.last_set = resolved;
        outcome
    }

    /// Checks a set call in `phase` without touching the model, variable by variable:
    /// settability and the values (those missing from a short call are reported as a count
    /// mismatch later).
    fn check_set(
        &self,
        spans: &[Span],
        phase: SetPhase,
        n_values: usize,
        check: impl Fn(&Variable<M::Var>, usize, usize) -> Result<(), (usize, String)>,
    ) -> CallResult<()> {
        let variables = M::variables();
        let mut position = 0;
        for span in spans {
            let Span::Elements { var, first, count } = *span else {
                return Err(Failure::error("'time' is the independent variable and cannot be set"));
            };
            let variable = &variables[var];
            if self.settable_in[var] & phase_bit(phase) == 0 {
                let why = settable(variable, phase).err().unwrap_or("not settable");
                return Err(Failure::error(format!(
                    "variable '{}' cannot be set: {why}",
                    element_name(variable, first)
                )));
            }
            let end = (position + count).min(n_values);
            if position < end {
                check(variable, position, end).map_err(|(k, why)| invalid_value(variable, first + k, why))?;
            }
            position += count;
        }
        Ok(())
    }

    /// Writes the checked values of a set call to the elements `spans` stand for (see
    /// [`Instance::set_each`]).
    fn apply<T: Scalar>(
        &mut self,
        spans: &[Span],
        value: impl Fn(usize) -> T,
    ) -> CallResult<Status> {
        let variables = M::variables();
        // Apply, remembering each element's previous value to write it back if the model
        // refuses a later one (a model that cannot say what is there is copied whole instead).
        let mut previous = std::mem::take(T::previous(&mut self.previous));
        previous.clear();
        let mut backup = None;
        let mut position = 0;
        let mut refused = None;
        'vrs: for span in spans {
            let Span::Elements { var, first, count } = *span else { continue };
            let variable = &variables[var];
            for element in first..first + count {
                let model = &mut self.core.model;
                match T::get(model, variable.id, element) {
                    Ok(old) if backup.is_none() => previous.push(old),
                    Ok(_) => {}
                    Err(_) => {
                        if backup.is_none() {
                            backup = Some(self.core.model.clone());
                        }
                    }
                }
                if let Err(e) = T::set(&mut self.core.model, variable.id, element, value(position))
                {
                    refused = Some(Failure {
                        status: if e.discard { Status::Discard } else { Status::Error },
                        message: format!("setting '{}': {e}", element_name(variable, element)),
                    });
                    break 'vrs;
                }
                position += 1;
            }
        }
        if let Some(failure) = refused {
            // The copy undoes the elements from the first one whose value could not be read;
            // the remembered values undo the ones before.
            if let Some(model) = backup {
                self.core.model = model;
            }
            self.write_back::<T>(spans, &previous, position);
            *T::previous(&mut self.previous) = previous;
            return Err(failure);
        }
        *T::previous(&mut self.previous) = previous;
        Ok(Status::Ok)
    }

    /// Writes `previous[i]` back into element `i` of `spans`, for `i <= up_to` (the elements a
    /// refused set call wrote, the refused one included), ignoring further refusals.
    fn write_back<T: Scalar>(&mut self, spans: &[Span], previous: &[T], up_to: usize) {
        let variables = M::variables();
        let mut position = 0;
        for span in spans {
            let Span::Elements { var, first, count } = *span else { continue };
            for element in first..first + count {
                if position > up_to {
                    return;
                }
                if let Some(old) = previous.get(position) {
                    let _ = T::set(&mut self.core.model, variables[var].id, element, old.clone());
                }
                position += 1;
            }
        }
    }

    /// Writes the elements behind `vrs` (see [`Instance::set_each`]).
    pub fn set<T: Scalar>(&mut self, vrs: &[u32], values: Vec<T>) -> CallResult<Status> {
        let n = values.len();
        self.set_each(vrs, n, |i| values[i].clone())
    }

    /// Runs a model call that must leave the model unchanged when it fails or panics.
    fn guarded(
        &mut self,
        what: &str,
        call: impl FnOnce(&mut M) -> ModelResult<()>,
    ) -> CallResult<()> {
        let backup = self.core.model.clone();
        let model = &mut self.core.model;
        let outcome = catch_unwind(AssertUnwindSafe(|| call(model)));
        let failure = match outcome {
            Ok(Ok(())) => return Ok(()),
            Ok(Err(e)) if e.discard => Failure::discard(format!("{what}: {e}")),
            Ok(Err(e)) => Failure::error(format!("{what}: {e}")),
            Err(payload) => Failure::error(format!(
                "{what}: internal error (panic): {}",
                panic_message(payload.as_ref())
            )),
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
                return Err(Failure::error(format!(
                    "stop time {stop} is before the start time {start}"
                )));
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
            .map_err(|p| {
                Failure::error(format!("internal error (panic): {}", panic_message(p.as_ref())))
            })?
            .map_err(|e| Failure::error(format!("recreating the model: {e}")))?;
        self.core = Core::fresh(model);
        self.strings.clear();
        self.event("reset");
        Ok(Status::Ok)
    }
}

#[cfg(test)]
mod tests {
    use super::Scalar;

    #[test]
    fn a_value_that_is_not_finite_is_found_wherever_it_is() {
        for len in 0..11 {
            let values: Vec<f64> = (0..len).map(|i| [1.0, -0.0, -f64::MAX, 1e-310][i % 4]).collect();
            assert!(f64::all_plain(&values), "{values:?}");
            for at in 0..len {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut v = values.clone();
                    v[at] = bad;
                    assert!(!f64::all_plain(&v), "{v:?}");
                }
            }
        }
    }
}
