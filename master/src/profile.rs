//! Where a run's time goes: per unit and per FMI function the calls and their time, and the
//! master's own share. A profiled run has each unit wrapped in a [`Profiled`] when it is
//! built (the wrapper is chosen once, at set-up), and its observers in a
//! [`ProfiledObserver`]; a run without a profile has no clock read in its loop at all.
//!
//! A call is timed by the processor's time-stamp counter on x86_64 (one instruction, where
//! reading `Instant` is a call into the system's clock, several times dearer for a call of a
//! microsecond), converted to seconds at the report by comparing it with `Instant` over the
//! whole profile; elsewhere by `Instant` itself.

use std::fmt;
use std::ops::Range;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::column_names::ColumnNames;
use crate::observer::Observer;
use quadfmi_fmi_import::description::ModelDescription;
use quadfmi_fmi_import::error::Result;
use quadfmi_fmi_import::slave::{Slave, StateId, StepOutcome};
use quadfmi_fmi_import::time::Clock;

/// The unit calls a profile counts, named as FMI 3.0 names its functions (an FMI 2.0 FMU's
/// `fmi2GetReal` is `GetFloat64` here).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    /// `fmi2SetupExperiment` (FMI 3.0 declares the experiment on entering initialisation).
    SetupExperiment,
    /// `EnterInitializationMode`.
    EnterInitializationMode,
    /// `ExitInitializationMode`.
    ExitInitializationMode,
    /// `DoStep` (a stretch of steps made in one call counts each step).
    DoStep,
    /// `Terminate`.
    Terminate,
    /// `GetFloat64`.
    GetFloat64,
    /// `SetFloat64`.
    SetFloat64,
    /// `GetInt32`.
    GetInt32,
    /// `SetInt32`.
    SetInt32,
    /// `GetBoolean`.
    GetBoolean,
    /// `SetBoolean`.
    SetBoolean,
    /// `GetString`.
    GetString,
    /// `SetString`.
    SetString,
    /// `GetFMUState`.
    GetFMUState,
    /// `SetFMUState`.
    SetFMUState,
    /// `FreeFMUState`.
    FreeFMUState,
    /// `SerializeFMUState`.
    SerializeFMUState,
    /// `DeserializeFMUState`.
    DeserializeFMUState,
}

impl Function {
    /// Every function, in the order a report lists them.
    pub const ALL: [Function; 18] = [
        Function::SetupExperiment,
        Function::EnterInitializationMode,
        Function::ExitInitializationMode,
        Function::DoStep,
        Function::Terminate,
        Function::GetFloat64,
        Function::SetFloat64,
        Function::GetInt32,
        Function::SetInt32,
        Function::GetBoolean,
        Function::SetBoolean,
        Function::GetString,
        Function::SetString,
        Function::GetFMUState,
        Function::SetFMUState,
        Function::FreeFMUState,
        Function::SerializeFMUState,
        Function::DeserializeFMUState,
    ];

    /// The FMI 3.0 name without its prefix.
    pub fn name(self) -> &'static str {
        match self {
            Function::SetupExperiment => "SetupExperiment",
            Function::EnterInitializationMode => "EnterInitializationMode",
            Function::ExitInitializationMode => "ExitInitializationMode",
            Function::DoStep => "DoStep",
            Function::Terminate => "Terminate",
            Function::GetFloat64 => "GetFloat64",
            Function::SetFloat64 => "SetFloat64",
            Function::GetInt32 => "GetInt32",
            Function::SetInt32 => "SetInt32",
            Function::GetBoolean => "GetBoolean",
            Function::SetBoolean => "SetBoolean",
            Function::GetString => "GetString",
            Function::SetString => "SetString",
            Function::GetFMUState => "GetFMUState",
            Function::SetFMUState => "SetFMUState",
            Function::FreeFMUState => "FreeFMUState",
            Function::SerializeFMUState => "SerializeFMUState",
            Function::DeserializeFMUState => "DeserializeFMUState",
        }
    }
}

/// The calls of one function and the time spent in them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Calls {
    /// How many (steps, for `DoStep`).
    pub count: u64,
    /// Their total wall time.
    pub time: Duration,
}

/// What one unit's calls cost.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitProfile {
    /// The instance name.
    pub name: String,
    /// Per function of [`Function::ALL`], in its order.
    pub calls: [Calls; Function::ALL.len()],
}

impl UnitProfile {
    /// The time of all its calls.
    pub fn time(&self) -> Duration {
        self.calls.iter().map(|c| c.time).sum()
    }
}

/// What a profiled run collects; clones share it. Give one to the build (each unit is then
/// wrapped in a [`Profiled`]) and its observers to [`Profile::observe`], then read
/// [`Profile::report`] after the run.
#[derive(Clone, Debug, Default)]
pub struct Profile {
    shared: Arc<Mutex<Shared>>,
}

#[derive(Debug)]
struct Shared {
    /// By the order the units were wrapped in: name and counts.
    units: Vec<(usize, String, [Counts; Function::ALL.len()])>,
    wrapped: usize,
    observers: Counts,
    /// When the profile began, by both clocks.
    began: (Instant, u64),
}

impl Default for Shared {
    fn default() -> Shared {
        Shared { units: Vec::new(), wrapped: 0, observers: Counts::default(), began: (Instant::now(), ticks()) }
    }
}

/// Calls and their time in ticks of [`ticks`].
#[derive(Clone, Copy, Debug, Default)]
struct Counts {
    count: u64,
    ticks: u64,
}

/// The time-stamp counter.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn ticks() -> u64 {
    // SAFETY: RDTSC reads a counter; it has no operands and no precondition, and every
    // x86_64 processor has it.
    #[allow(unused_unsafe)]
    unsafe {
        std::arch::x86_64::_rdtsc()
    }
}

/// Nanoseconds since the first call.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn ticks() -> u64 {
    static EPOCH: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();
    EPOCH.get_or_init(Instant::now).elapsed().as_nanos() as u64
}

impl Profile {
    /// A new, empty profile.
    pub fn new() -> Profile {
        Profile::default()
    }

    /// `slave`, its calls timed into this profile.
    pub fn wrap(&self, slave: Box<dyn Slave>) -> Box<dyn Slave> {
        let index = {
            let mut shared = self.lock();
            shared.wrapped += 1;
            shared.wrapped - 1
        };
        Box::new(Profiled {
            inner: slave,
            calls: [Counts::default(); Function::ALL.len()],
            index,
            profile: self.clone(),
        })
    }

    /// `observer`, its rows' time counted into this profile as the recording's.
    pub fn observe<'a>(&self, observer: &'a mut dyn Observer) -> ProfiledObserver<'a> {
        ProfiledObserver { inner: observer, calls: Counts::default(), profile: self.clone() }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Shared> {
        self.shared.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// The profile of a run that took `wall` (its summary's wall time): the units' calls, the
    /// observers' and the rest, the master's own. Units report when they are dropped, that
    /// is when the run has ended.
    pub fn report(&self, wall: Duration) -> Report {
        let shared = self.lock();
        let (instant, tick) = shared.began;
        let elapsed_ticks = ticks().saturating_sub(tick).max(1);
        let seconds_per_tick = instant.elapsed().as_secs_f64() / elapsed_ticks as f64;
        let calls =
            |c: &Counts| Calls { count: c.count, time: Duration::from_secs_f64(c.ticks as f64 * seconds_per_tick) };
        let mut units = shared.units.clone();
        units.sort_by_key(|(i, _, _)| *i);
        Report {
            wall,
            units: units
                .iter()
                .map(|(_, name, c)| UnitProfile { name: name.clone(), calls: c.each_ref().map(calls) })
                .collect(),
            recording: calls(&shared.observers),
        }
    }
}

/// A unit whose calls are timed into a [`Profile`]; it hands its counts over when dropped.
pub struct Profiled {
    inner: Box<dyn Slave>,
    calls: [Counts; Function::ALL.len()],
    index: usize,
    profile: Profile,
}

impl Profiled {
    #[inline(always)]
    fn timed<T>(&mut self, f: Function, call: impl FnOnce(&mut dyn Slave) -> T) -> T {
        let started = ticks();
        let result = call(self.inner.as_mut());
        let c = &mut self.calls[f as usize];
        c.count += 1;
        c.ticks += ticks().wrapping_sub(started);
        result
    }
}

impl Drop for Profiled {
    fn drop(&mut self) {
        let name = self.inner.name().to_string();
        self.profile.lock().units.push((self.index, name, self.calls));
    }
}

impl Slave for Profiled {
    fn name(&self) -> &str {
        self.inner.name()
    }

    fn description(&self) -> &ModelDescription {
        self.inner.description()
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>, tolerance: Option<f64>) -> Result<()> {
        self.timed(Function::SetupExperiment, |s| s.setup_experiment(start, stop, tolerance))
    }

    fn enter_initialization(&mut self, start: f64, stop: Option<f64>, tolerance: Option<f64>) -> Result<()> {
        self.timed(Function::EnterInitializationMode, |s| s.enter_initialization(start, stop, tolerance))
    }

    fn exit_initialization(&mut self) -> Result<()> {
        self.timed(Function::ExitInitializationMode, |s| s.exit_initialization())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome> {
        self.timed(Function::DoStep, |s| s.do_step(t, h))
    }

    fn do_steps(&mut self, clock: Clock, ticks: Range<u64>) -> Result<(u64, StepOutcome)> {
        let started = self::ticks();
        let result = self.inner.do_steps(clock, ticks.clone());
        let c = &mut self.calls[Function::DoStep as usize];
        // Each step of the stretch counts; a failed stretch at least its first.
        c.count += match &result {
            Ok((reached, _)) => reached.saturating_sub(ticks.start),
            Err(_) => 1,
        };
        c.ticks += self::ticks().wrapping_sub(started);
        result
    }

    fn terminate(&mut self) -> Result<()> {
        self.timed(Function::Terminate, |s| s.terminate())
    }

    fn get_f64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        self.timed(Function::GetFloat64, |s| s.get_f64(vrs, values))
    }

    fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        self.timed(Function::SetFloat64, |s| s.set_f64(vrs, values))
    }

    fn get_i32(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        self.timed(Function::GetInt32, |s| s.get_i32(vrs, values))
    }

    fn set_i32(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        self.timed(Function::SetInt32, |s| s.set_i32(vrs, values))
    }

    fn get_bool(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<()> {
        self.timed(Function::GetBoolean, |s| s.get_bool(vrs, values))
    }

    fn set_bool(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        self.timed(Function::SetBoolean, |s| s.set_bool(vrs, values))
    }

    fn get_string(&mut self, vrs: &[u32], values: &mut [String]) -> Result<()> {
        self.timed(Function::GetString, |s| s.get_string(vrs, values))
    }

    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Result<()> {
        self.timed(Function::SetString, |s| s.set_string(vrs, values))
    }

    fn save_state(&mut self) -> Result<StateId> {
        self.timed(Function::GetFMUState, |s| s.save_state())
    }

    fn restore_state(&mut self, state: StateId) -> Result<()> {
        self.timed(Function::SetFMUState, |s| s.restore_state(state))
    }

    fn release_state(&mut self, state: StateId) -> Result<()> {
        self.timed(Function::FreeFMUState, |s| s.release_state(state))
    }

    fn serialize_state(&mut self, state: StateId) -> Result<Vec<u8>> {
        self.timed(Function::SerializeFMUState, |s| s.serialize_state(state))
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<StateId> {
        self.timed(Function::DeserializeFMUState, |s| s.deserialize_state(bytes))
    }
}

/// An observer whose rows' time is counted as the recording's; it hands its count over when
/// dropped.
pub struct ProfiledObserver<'a> {
    inner: &'a mut dyn Observer,
    calls: Counts,
    profile: Profile,
}

impl Drop for ProfiledObserver<'_> {
    fn drop(&mut self) {
        let mut shared = self.profile.lock();
        shared.observers.count += self.calls.count;
        shared.observers.ticks += self.calls.ticks;
    }
}

impl Observer for ProfiledObserver<'_> {
    fn start(&mut self, columns: &ColumnNames) -> Result<()> {
        self.inner.start(columns)
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        let started = ticks();
        let result = self.inner.record(time, values);
        self.calls.count += 1;
        self.calls.ticks += ticks().wrapping_sub(started);
        result
    }

    fn finish(&mut self) -> Result<()> {
        let started = ticks();
        let result = self.inner.finish();
        self.calls.ticks += ticks().wrapping_sub(started);
        result
    }

    fn progress(&mut self, tick: u64, total: u64) {
        self.inner.progress(tick, total);
    }
}

/// A run's profile: the rows of its table.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The run's wall time (initialisation, loop, termination).
    pub wall: Duration,
    /// Per unit, in the order they were built.
    pub units: Vec<UnitProfile>,
    /// The observers' rows (the recording: files, memory, channels).
    pub recording: Calls,
}

/// One line of a report: who, what, how many calls, their total time.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// The unit's instance name, or `master` for the master's own share.
    pub unit: String,
    /// The FMI function, or what the master did.
    pub function: String,
    /// Calls (steps, for `DoStep`; rows, for the recording), 0 where not counted.
    pub calls: u64,
    /// Their total time.
    pub time: Duration,
}

impl Line {
    /// The mean time of a call, if there were calls.
    pub fn mean(&self) -> Option<Duration> {
        u32::try_from(self.calls).ok().filter(|n| *n > 0).map(|n| self.time / n)
    }
}

impl Report {
    /// The time spent in the units' calls.
    pub fn units_time(&self) -> Duration {
        self.units.iter().map(UnitProfile::time).sum()
    }

    /// The master's own time besides the recording: scheduling and copying values (the wall
    /// time less the units' calls and the observers').
    pub fn master_time(&self) -> Duration {
        self.wall.saturating_sub(self.units_time()).saturating_sub(self.recording.time)
    }

    /// The lines of the table: every function a unit called, then the master's recording and
    /// its own share.
    pub fn lines(&self) -> Vec<Line> {
        let mut lines = Vec::new();
        for u in &self.units {
            for (f, c) in Function::ALL.iter().zip(&u.calls) {
                if c.count > 0 {
                    lines.push(Line { unit: u.name.clone(), function: f.name().into(), calls: c.count, time: c.time });
                }
            }
        }
        let master =
            |function: &str, calls, time| Line { unit: "master".into(), function: function.into(), calls, time };
        lines.push(master("recording (observers)", self.recording.count, self.recording.time));
        lines.push(master("scheduling and copying", 0, self.master_time()));
        lines
    }

    /// The report as CSV: `unit,function,calls,total_s,mean_s,share` (times in seconds, the
    /// share of the run's wall time).
    pub fn to_csv(&self) -> String {
        let mut out = String::from("unit,function,calls,total_s,mean_s,share\n");
        let wall = self.wall.as_secs_f64().max(1e-12);
        for l in self.lines() {
            let mean = l.mean().map(|m| m.as_secs_f64().to_string()).unwrap_or_default();
            let total = l.time.as_secs_f64();
            out.push_str(&format!(
                "{},{},{},{total},{mean},{}\n",
                csv_field(&l.unit),
                l.function,
                l.calls,
                total / wall
            ));
        }
        out
    }
}

/// A CSV field, quoted if it holds a comma, a quote or a line break.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

impl fmt::Display for Report {
    /// The table: one line per unit and function, then the master's share, and the total.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let lines = self.lines();
        let width = lines.iter().map(|l| l.unit.len()).chain([4]).max().unwrap_or(4);
        let wall = self.wall.as_secs_f64().max(1e-12);
        writeln!(
            f,
            "{:<width$}  {:<24} {:>10} {:>12} {:>11} {:>7}",
            "unit", "function", "calls", "total ms", "mean µs", "share"
        )?;
        for l in &lines {
            let mean = l.mean().map(|m| format!("{:.3}", m.as_secs_f64() * 1e6)).unwrap_or_else(|| "-".into());
            let calls = if l.calls > 0 { l.calls.to_string() } else { "-".into() };
            writeln!(
                f,
                "{:<width$}  {:<24} {:>10} {:>12.3} {:>11} {:>6.1}%",
                l.unit,
                l.function,
                calls,
                l.time.as_secs_f64() * 1e3,
                mean,
                100.0 * l.time.as_secs_f64() / wall
            )?;
        }
        writeln!(
            f,
            "{:<width$}  {:<24} {:>10} {:>12.3} {:>11} {:>6.1}%",
            "run",
            "wall time",
            "-",
            wall * 1e3,
            "-",
            100.0
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_master_share_is_what_the_units_and_observers_leave() {
        let mut calls = [Calls::default(); Function::ALL.len()];
        calls[Function::DoStep as usize] = Calls { count: 1000, time: Duration::from_millis(6) };
        calls[Function::GetFloat64 as usize] = Calls { count: 10, time: Duration::from_millis(1) };
        let report = Report {
            wall: Duration::from_millis(10),
            units: vec![UnitProfile { name: "plant, 1".into(), calls }],
            recording: Calls { count: 5, time: Duration::from_millis(2) },
        };
        assert_eq!(report.master_time(), Duration::from_millis(1));
        let csv = report.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 5, "{csv}");
        assert_eq!(lines[1], "\"plant, 1\",DoStep,1000,0.006,0.000006,0.6");
        assert!(lines[3].starts_with("master,recording (observers),5,0.002,"), "{csv}");
        assert!(lines[4].starts_with("master,scheduling and copying,0,0.001,,"), "{csv}");
        let table = report.to_string();
        assert!(table.contains("DoStep") && table.contains("60.0%"), "{table}");
    }
}
