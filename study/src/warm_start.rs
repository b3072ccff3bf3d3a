//! Cases that start from a common state rather than from the start time.
//!
//! With `warm_up = T`, the system runs once to T and its state is saved (see
//! `quadfmi_master::SystemState`); every case then starts there, its factors set at T, and the
//! rows of the common part are handed to its metrics and series as if it had flown them. A
//! factor that can change while the system runs (a tunable parameter, an input no connection
//! feeds) is set at T; one that cannot (a fixed parameter) is set from the start, in the
//! warm-up: the cases that share those values share one warm-up. So a case equals, bit for
//! bit, the run of its system with its fixed factors from the start and the others set at T.
//!
//! With `from_state = "FILE"` (saved by `quadfmi run --state-out` from the study's one
//! system), every case starts from that state, its factors set there, and its metrics cover
//! the flight from the state's time on; every factor must then be one that can change.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, PoisonError};

use quadfmi_fmi_import::variables::Value;
use quadfmi_fmi_import::{Error, ErrorKind, Result};
use quadfmi_master::{ColumnNames, Execution, Observer};
use quadfmi_system::{BuildOptions, System};

/// Where every case starts.
#[derive(Debug, Clone)]
pub enum Start {
    /// After a run of the system to this time.
    WarmUp(f64),
    /// From this saved state.
    FromState(Arc<Vec<u8>>),
}

/// The start values of a case: `instance.variable` → values.
type Starts = Vec<(String, Vec<Value>)>;

/// A common start as each case takes it: the state and the rows recorded before it.
struct Common {
    state: Vec<u8>,
    rows: Vec<(f64, Vec<f64>)>,
}

/// The warm starts of a study, made as cases first need them and kept for the others.
pub struct WarmStarts {
    start: Start,
    /// Per system and values of its fixed factors (as text), the common start.
    commons: Mutex<HashMap<(usize, String), Arc<Common>>>,
    /// Per system and variable, whether it can be set while the system runs.
    writable: Mutex<HashMap<(usize, String), bool>>,
}

impl WarmStarts {
    /// Warm starts from `start`.
    pub fn new(start: Start) -> WarmStarts {
        WarmStarts { start, commons: Mutex::default(), writable: Mutex::default() }
    }

    /// Runs one case of `system` (number `index` of the study's systems) with `starts` from
    /// the common start, feeding `observers`; `build` holds everything else the case is built
    /// with.
    pub fn run_case(
        &self,
        index: usize,
        system: &System,
        starts: &Starts,
        build: &BuildOptions,
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        let (fixed, running) = self.split(index, system, starts, build)?;
        if matches!(self.start, Start::FromState(_)) {
            if let Some((path, _)) = fixed.first() {
                return Err(Error::new(
                    ErrorKind::Config,
                    format!(
                        "'{path}' cannot be set while the system runs, so it cannot differ between cases that start from_state (only tunable parameters and unconnected inputs can)"
                    ),
                ));
            }
        }
        let common = self.common(index, system, &fixed, build)?;
        let options = BuildOptions { starts: fixed, ..build.clone() };
        let mut execution = system.instantiate(&options)?;
        let result = resume(&mut execution, &common, &running, observers);
        execution.finish(result, observers).map(|_| ())
    }

    /// `starts` parted into those that must be set from the start and those that can be set
    /// while the system runs.
    fn split(&self, index: usize, system: &System, starts: &Starts, build: &BuildOptions) -> Result<(Starts, Starts)> {
        let mut known = self.writable.lock().unwrap_or_else(PoisonError::into_inner);
        let mut probe: Option<Execution> = None;
        let (mut fixed, mut running) = (Vec::new(), Vec::new());
        for (path, values) in starts {
            let writable = match known.get(&(index, path.clone())) {
                Some(&w) => w,
                None => {
                    if probe.is_none() {
                        let options = BuildOptions { starts: Vec::new(), watch: None, ..build.clone() };
                        probe = Some(system.instantiate(&options)?);
                    }
                    let w = probe.as_ref().expect("built above").variable(path)?.is_writable();
                    known.insert((index, path.clone()), w);
                    w
                }
            };
            if writable { &mut running } else { &mut fixed }.push((path.clone(), values.clone()));
        }
        Ok((fixed, running))
    }

    /// The common start of the cases of system `index` with the fixed starts `fixed`.
    fn common(&self, index: usize, system: &System, fixed: &Starts, build: &BuildOptions) -> Result<Arc<Common>> {
        let key = (index, format!("{fixed:?}"));
        // Held while a warm-up runs: the other cases wait for it rather than run their own.
        let mut commons = self.commons.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(c) = commons.get(&key) {
            return Ok(c.clone());
        }
        let common = Arc::new(match &self.start {
            Start::FromState(bytes) => Common { state: bytes.to_vec(), rows: Vec::new() },
            Start::WarmUp(t) => warm_up(system, &BuildOptions { starts: fixed.clone(), ..build.clone() }, *t)?,
        });
        commons.insert(key, common.clone());
        Ok(common)
    }
}

/// Runs `system` built with `options` to `t` and keeps its state and rows.
fn warm_up(system: &System, options: &BuildOptions, t: f64) -> Result<Common> {
    let fail = |e: Error| {
        let message = format!("the warm-up to t = {t}: {}", e.message());
        Error::new(e.kind(), message).with_source(e)
    };
    let mut execution = system.instantiate(options).map_err(fail)?;
    let mut rows = Rows::default();
    let saved = (|| {
        execution.start(&mut [&mut rows])?;
        if t >= execution.stop_time() {
            let message = format!("it must end before the stop time {}", execution.stop_time());
            return Err(Error::new(ErrorKind::Config, message));
        }
        execution.advance_to(t, &mut [&mut rows])?;
        let state = execution.save_state()?;
        let bytes = execution.state_to_bytes(&state);
        execution.release_state(state)?;
        bytes
    })();
    let state = match saved {
        Ok(bytes) => bytes,
        Err(e) => {
            let _ = execution.finish(Err(Error::new(ErrorKind::Usage, "the warm-up failed")), &mut []);
            return Err(fail(e));
        }
    };
    execution.finish(Ok(()), &mut []).map_err(fail)?;
    Ok(Common { state, rows: rows.0 })
}

/// Puts `execution` (started by this) at the common start, hands the observers its rows, sets
/// the running starts and runs to the end.
fn resume(
    execution: &mut Execution,
    common: &Common,
    running: &Starts,
    observers: &mut [&mut dyn Observer],
) -> Result<()> {
    execution.start(observers)?;
    let state = execution.state_from_bytes(&common.state)?;
    let restored = execution.restore_state(&state);
    execution.release_state(state)?;
    restored?;
    for (t, row) in &common.rows {
        for o in observers.iter_mut() {
            o.record(*t, row)?;
        }
    }
    for (path, values) in running {
        let v = execution.variable(path)?;
        execution.set(&v, values)?;
    }
    let stop = execution.stop_time();
    execution.advance_to(stop, observers)?;
    // Paused at the stop time: its last tick ends the run.
    execution.advance_to(stop, observers).map(|_| ())
}

/// The rows of a warm-up.
#[derive(Default)]
struct Rows(Vec<(f64, Vec<f64>)>);

impl Observer for Rows {
    fn start(&mut self, _columns: &ColumnNames) -> Result<()> {
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.0.push((time, values.to_vec()));
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}
