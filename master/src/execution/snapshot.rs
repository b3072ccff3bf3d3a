//! The saved state of a whole paused run ([`SystemState`]): every unit's FMU state (through
//! the FMI get/set FMU state calls) and the master's own, that is where the run stands (tick,
//! time, rows recorded, the next row, event and progress report), each unit's step count,
//! next due tick and next wanted ticks, and every value the master holds (inputs as last set,
//! outputs as last read, recorded extras). Restoring all of it puts the run back exactly: from
//! there it goes on bit for bit as it did (or would have) from the moment it was saved.
//!
//! A state also goes to bytes and back ([`Execution::state_to_bytes`],
//! [`Execution::state_from_bytes`]), through the FMI serialize calls, so that another process
//! can start a run of the same system from it. The bytes name the system they were saved
//! from (its units, their FMUs' instantiation tokens, its time grid and buffers), and one of
//! another system is refused with what differs.

use std::sync::atomic::{AtomicU64, Ordering};

use serde::{Deserialize, Serialize};

use super::layout::Ports;
use super::run::{Cursor, Execution, Stage};
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::slave::StateId;

/// Opens every saved system state file.
const MAGIC: [u8; 8] = *b"QFMISYS\0";
/// The layout of the bytes after the magic; bump it when [`Saved`] changes.
const FORMAT_VERSION: u32 = 1;

/// A fresh identity for an execution, so that a state is restored only into the run it came
/// from (its FMU states belong to that run's instances).
pub(super) fn new_run_id() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

/// The saved state of a paused run: valid for the [`Execution`] that saved it until released
/// with [`Execution::release_state`] (or the run ends).
#[derive(Debug)]
pub struct SystemState {
    run: u64,
    fmu_states: Vec<StateId>,
    master: MasterState,
}

impl SystemState {
    /// The time the run was paused at when it was saved.
    pub fn time(&self) -> f64 {
        self.master.t
    }

    /// How many rows the run had recorded then (those before that time).
    pub fn rows(&self) -> u64 {
        self.master.rows
    }
}

/// What the master itself holds of a paused run.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
struct MasterState {
    k: u64,
    t: f64,
    rows: u64,
    next_row: u64,
    next_event: u64,
    next_progress: u64,
    units: Vec<UnitState>,
}

/// What the master holds of one unit: its step bookkeeping and its buffers' values.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
struct UnitState {
    steps: u64,
    next_due: u64,
    wanted_next: Vec<u64>,
    inputs_changed: bool,
    sources_read: bool,
    inputs: Values,
    outputs: Values,
    extras: Values,
}

/// The values of one unit's buffers in one direction.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
struct Values {
    f: Vec<f64>,
    i: Vec<i32>,
    b: Vec<bool>,
    s: Vec<String>,
}

impl Values {
    fn of(p: &Ports) -> Values {
        Values { f: p.f.values.clone(), i: p.i.values.clone(), b: p.b.values.clone(), s: p.s.values.clone() }
    }

    fn fits(&self, p: &Ports) -> bool {
        self.f.len() == p.f.values.len()
            && self.i.len() == p.i.values.len()
            && self.b.len() == p.b.values.len()
            && self.s.len() == p.s.values.len()
    }

    fn restore(&self, p: &mut Ports) {
        p.f.values.copy_from_slice(&self.f);
        p.i.values.copy_from_slice(&self.i);
        p.b.values.copy_from_slice(&self.b);
        p.s.values.clone_from_slice(&self.s);
    }
}

/// A state as bytes: the system it belongs to, the master's state and each unit's FMU state.
#[derive(Debug, Serialize, Deserialize)]
struct Saved {
    system: Identity,
    master: MasterState,
    fmu_states: Vec<Vec<u8>>,
}

/// What makes a saved state fit a run: the same units of the same FMUs on the same time grid.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
struct Identity {
    /// Each unit's instance name and its FMU's instantiation token (FMI 2.0 guid).
    units: Vec<(String, String)>,
    start_ns: i64,
    base_ns: i64,
    stop_tick: u64,
    record_factor: u64,
}

impl Execution {
    /// Saves the state of the paused run (see [`SystemState`]). Fails, naming the unit, if a
    /// unit cannot save its state; nothing stays saved then.
    pub fn save_state(&mut self) -> Result<SystemState> {
        let Stage::Running(c) = &self.stage else {
            return Err(usage("a run's state can be saved only while it is paused (started, not ended or failed)"));
        };
        let c = *c;
        let mut fmu_states = Vec::with_capacity(self.units.len());
        for u in 0..self.units.len() {
            match self.units[u].slave.save_state() {
                Ok(id) => fmu_states.push(id),
                Err(e) => {
                    let e = e.with_instance(&self.name(u)).at_time(c.t);
                    for (v, id) in fmu_states.into_iter().enumerate() {
                        let _ = self.units[v].slave.release_state(id);
                    }
                    return Err(e);
                }
            }
        }
        let units = (0..self.units.len())
            .map(|u| {
                let unit = &self.units[u];
                UnitState {
                    steps: unit.steps,
                    next_due: unit.next_due,
                    wanted_next: unit.wanted_next.clone(),
                    inputs_changed: unit.inputs_changed,
                    sources_read: unit.sources_read,
                    inputs: Values::of(&self.inputs[u]),
                    outputs: Values::of(&self.outputs[u]),
                    extras: Values::of(&self.extras[u]),
                }
            })
            .collect();
        let master = MasterState {
            k: c.k,
            t: c.t,
            rows: c.rows,
            next_row: c.next_row,
            next_event: c.next_event,
            next_progress: c.next_progress,
            units,
        };
        Ok(SystemState { run: self.run_id, fmu_states, master })
    }

    /// Puts the run back to `state`, saved from this run: it is then paused where it was saved.
    /// The run must have started and not failed (a run that ended may go back). Rows recorded
    /// since are the caller's to drop: from here the run records them again.
    pub fn restore_state(&mut self, state: &SystemState) -> Result<()> {
        if state.run != self.run_id {
            return Err(usage("the state was saved from another run: restore it into the run that saved it, or load its bytes with state_from_bytes"));
        }
        let wall = match &self.stage {
            Stage::Running(c) => c.wall,
            Stage::Ended(e) => e.wall,
            Stage::Built => return Err(usage("the run has not started: start it before restoring a state")),
            Stage::Failed(_) => return Err(usage("the run failed and cannot go back to a saved state")),
        };
        let t = state.master.t;
        // A unit that fails to restore leaves the run in no consistent state.
        self.stage = Stage::Failed(t);
        for (u, &id) in state.fmu_states.iter().enumerate() {
            let name = self.name(u);
            self.units[u].slave.restore_state(id).map_err(|e| e.with_instance(&name).at_time(t))?;
        }
        let m = &state.master;
        for (u, saved) in m.units.iter().enumerate() {
            let unit = &mut self.units[u];
            unit.steps = saved.steps;
            unit.next_due = saved.next_due;
            unit.wanted_next.clone_from(&saved.wanted_next);
            unit.inputs_changed = saved.inputs_changed;
            unit.sources_read = saved.sources_read;
            saved.inputs.restore(&mut self.inputs[u]);
            saved.outputs.restore(&mut self.outputs[u]);
            saved.extras.restore(&mut self.extras[u]);
        }
        let progress_every = (self.stop_tick / super::run::PROGRESS_REPORTS).max(1);
        self.stage = Stage::Running(Cursor {
            k: m.k,
            t: m.t,
            rows: m.rows,
            next_row: m.next_row,
            next_event: m.next_event,
            progress_every,
            next_progress: m.next_progress,
            wall,
        });
        Ok(())
    }

    /// Frees the units' saved states of `state`.
    pub fn release_state(&mut self, state: SystemState) -> Result<()> {
        if state.run != self.run_id {
            return Err(usage("the state was saved from another run"));
        }
        for (u, id) in state.fmu_states.into_iter().enumerate() {
            let name = self.name(u);
            self.units[u].slave.release_state(id).map_err(|e| e.with_instance(&name))?;
        }
        Ok(())
    }

    /// `state` as bytes that [`Execution::state_from_bytes`] of a run of the same system
    /// reads, also in another process. Fails, naming the unit, if a unit cannot serialize its
    /// state.
    pub fn state_to_bytes(&mut self, state: &SystemState) -> Result<Vec<u8>> {
        if state.run != self.run_id {
            return Err(usage("the state was saved from another run"));
        }
        let mut fmu_states = Vec::with_capacity(self.units.len());
        for (u, &id) in state.fmu_states.iter().enumerate() {
            let name = self.name(u);
            fmu_states.push(self.units[u].slave.serialize_state(id).map_err(|e| e.with_instance(&name))?);
        }
        let saved = Saved { system: self.identity(), master: state.master.clone(), fmu_states };
        let mut bytes = MAGIC.to_vec();
        bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        postcard::to_io(&saved, &mut bytes)
            .map_err(|e| Error::new(ErrorKind::Usage, format!("writing the system state: {e}")))?;
        Ok(bytes)
    }

    /// The state in `bytes` (from [`Execution::state_to_bytes`] of a run of this system), for
    /// [`Execution::restore_state`]. Refused, saying what differs, if they belong to another
    /// system; fails, naming the unit, if a unit cannot load its part.
    pub fn state_from_bytes(&mut self, bytes: &[u8]) -> Result<SystemState> {
        let bad = |m: String| Error::new(ErrorKind::Config, m);
        let Some(rest) = bytes.strip_prefix(&MAGIC) else {
            return Err(bad("not a saved system state (it does not start as one)".into()));
        };
        let (version, body) =
            rest.split_at_checked(4).ok_or_else(|| bad("the saved system state is truncated".into()))?;
        let version = u32::from_le_bytes(version.try_into().expect("4 bytes"));
        if version != FORMAT_VERSION {
            return Err(bad(format!(
                "the saved system state has format version {version}; this master reads version {FORMAT_VERSION}"
            )));
        }
        let (saved, trailing): (Saved, _) =
            postcard::take_from_bytes(body).map_err(|e| bad(format!("the saved system state is corrupt: {e}")))?;
        if !trailing.is_empty() {
            return Err(bad(format!("the saved system state has {} bytes after its end", trailing.len())));
        }
        if let Some(why) = self.identity().differs_from(&saved.system) {
            return Err(bad(format!("the saved system state belongs to another system: {why}")));
        }
        if let Some(why) = self.misfit(&saved.master) {
            return Err(bad(format!("the saved system state does not fit this system: {why}")));
        }
        let mut fmu_states = Vec::with_capacity(self.units.len());
        for (u, part) in saved.fmu_states.iter().enumerate() {
            let name = self.name(u);
            match self.units[u].slave.deserialize_state(part) {
                Ok(id) => fmu_states.push(id),
                Err(e) => {
                    for (v, id) in fmu_states.into_iter().enumerate() {
                        let _ = self.units[v].slave.release_state(id);
                    }
                    return Err(e.with_instance(&name));
                }
            }
        }
        Ok(SystemState { run: self.run_id, fmu_states, master: saved.master })
    }

    fn identity(&self) -> Identity {
        Identity {
            units: self
                .units
                .iter()
                .map(|u| (u.slave.name().to_string(), u.slave.description().token.clone()))
                .collect(),
            start_ns: self.clock.start_ns,
            base_ns: self.clock.base_ns,
            stop_tick: self.stop_tick,
            record_factor: self.record_factor,
        }
    }

    /// What in `m` does not fit this run's buffers and bookkeeping, if anything.
    fn misfit(&self, m: &MasterState) -> Option<String> {
        if m.units.len() != self.units.len() {
            return Some(format!("{} units saved, {} here", m.units.len(), self.units.len()));
        }
        if m.k > self.stop_tick {
            return Some(format!("saved at tick {}, after the stop tick {}", m.k, self.stop_tick));
        }
        for (u, saved) in m.units.iter().enumerate() {
            let fits = saved.wanted_next.len() == self.units[u].wanted_next.len()
                && saved.inputs.fits(&self.inputs[u])
                && saved.outputs.fits(&self.outputs[u])
                && saved.extras.fits(&self.extras[u]);
            if !fits {
                return Some(format!(
                    "instance '{}' exchanges or records other variables here (connections or recorded variables changed)",
                    self.name(u)
                ));
            }
        }
        None
    }
}

impl Identity {
    /// What differs between `self` (this run) and `saved`, if anything.
    fn differs_from(&self, saved: &Identity) -> Option<String> {
        if self.units.len() != saved.units.len() {
            return Some(format!("it has {} units, this system {}", saved.units.len(), self.units.len()));
        }
        for (i, ((name, token), (saved_name, saved_token))) in self.units.iter().zip(&saved.units).enumerate() {
            if name != saved_name {
                return Some(format!("unit {} is '{saved_name}' there, '{name}' here", i + 1));
            }
            if token != saved_token {
                return Some(format!(
                    "instance '{name}' is of another FMU (instantiation token '{saved_token}' there, '{token}' here)"
                ));
            }
        }
        let grid = |i: &Identity| (i.start_ns, i.base_ns);
        if grid(self) != grid(saved) {
            return Some(format!(
                "its time grid differs (start {} ns, base step {} ns there; start {} ns, base step {} ns here)",
                saved.start_ns, saved.base_ns, self.start_ns, self.base_ns
            ));
        }
        if self.stop_tick != saved.stop_tick {
            return Some(format!(
                "its stop time differs ({} base steps there, {} here)",
                saved.stop_tick, self.stop_tick
            ));
        }
        if self.record_factor != saved.record_factor {
            return Some(format!(
                "its record interval differs ({} base steps there, {} here)",
                saved.record_factor, self.record_factor
            ));
        }
        None
    }
}

fn usage(message: &str) -> Error {
    Error::new(ErrorKind::Usage, message)
}
