//! A fleet of independent closed loops in one system: `n` copies of the thesis flight
//! (plant + geometric controller + reference each, `3n` instances of three FMUs), generated
//! as a system file and loaded through [`System`], as a user's file would be. It measures what
//! grows with the size of a system: the set-up per instance once each FMU is unpacked and
//! loaded, and the cost per vehicle-second of flight.

use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use quadfmi_master::{Observer, RunSummary};
use quadfmi_system::{BuildOptions, System};

use crate::flight_bench::{schedule, FmiVersion, CONNECTIONS, RECORD_EVERY};

/// The system file of `vehicles` closed loops on the FMUs in `dir` (absolute paths, so the
/// file may live anywhere): instances `plant{i}`, `ctrl{i}`, `ref{i}`, recording every plant's
/// position and velocity.
pub fn fleet_system(dir: &Path, version: FmiVersion, vehicles: usize) -> String {
    let s = schedule();
    let base = s.base_ns as f64 / 1e9;
    let control = s.control_factor as f64 * base;
    let fmu = |model: &str| crate::fmi_version::archive(dir, model, version).display().to_string().replace('\\', "/");
    let mut text = String::new();
    let renamed = |path: &str, i: usize| path.replacen('.', &format!("{i}."), 1);
    text.push_str("connections = [\n");
    for i in 0..vehicles {
        for (from, to) in CONNECTIONS {
            let _ = writeln!(text, "  [\"{}\", \"{}\"],", renamed(from, i), renamed(to, i));
        }
    }
    text.push_str("]\nrecord = [\n");
    for i in 0..vehicles {
        let _ = writeln!(text, "  \"plant{i}.x\", \"plant{i}.v\",");
    }
    let _ = write!(
        text,
        "]\n\n[master]\nstart = {:?}\nstop = {:?}\nbase_step = {base:?}\nrecord_interval = {:?}\n",
        s.time(0),
        s.time(s.ticks),
        RECORD_EVERY as f64 * base
    );
    for i in 0..vehicles {
        let _ = write!(
            text,
            "\n[instances.plant{i}]\nfmu = \"{}\"\nperiod = {base:?}\n\
             \n[instances.ctrl{i}]\nfmu = \"{}\"\nperiod = {control:?}\nstart = {{ sample_period = {control:?} }}\n\
             \n[instances.ref{i}]\nfmu = \"{}\"\nperiod = {control:?}\nstart = {{ trajectory = \"linear\" }}\n",
            fmu("QuadrotorPlant"),
            fmu("GeometricController"),
            fmu("Reference")
        );
    }
    text
}

/// The last recorded row of a run, kept in memory reserved when the run starts.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct LastRow(pub Vec<f64>);

impl Observer for LastRow {
    fn start(&mut self, columns: &quadfmi_master::ColumnNames) -> quadfmi_fmi_import::Result<()> {
        self.0 = vec![0.0; columns.len()];
        Ok(())
    }

    fn record(&mut self, _time: f64, values: &[f64]) -> quadfmi_fmi_import::Result<()> {
        self.0.copy_from_slice(values);
        Ok(())
    }

    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
}

/// One fleet flight: how long loading the system and creating its instances took, how long
/// the flight took, and the last row (position and velocity of every plant).
#[derive(Debug, Clone)]
pub struct FleetRun {
    /// Loading the system file (FMUs included) and building an execution.
    pub set_up: Duration,
    /// Resident memory the set-up added (bytes; 0 where it cannot be read).
    pub set_up_memory: u64,
    /// The run, from initialisation to termination.
    pub flight: Duration,
    /// The last recorded row: `x[3], v[3]` of each vehicle in turn.
    pub last: LastRow,
    /// The master's summary.
    pub summary: RunSummary,
}

/// How a fleet is stepped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stepping {
    /// Threads to step the vehicles on.
    pub threads: usize,
    /// The whole system tick by tick (every unit visited at every tick) rather than each
    /// vehicle apart.
    pub tick_by_tick: bool,
}

impl Stepping {
    /// Each vehicle apart, on `threads` threads.
    pub fn apart(threads: usize) -> Stepping {
        Stepping { threads, tick_by_tick: false }
    }
}

/// Flies `vehicles` closed loops at once, the system file written to `scratch`.
pub fn fly_fleet(
    dir: &Path,
    version: FmiVersion,
    vehicles: usize,
    scratch: &Path,
    stepping: Stepping,
) -> quadfmi_fmi_import::Result<FleetRun> {
    let path: PathBuf = scratch.join(format!("fleet-{vehicles}-fmi{}.toml", version.major()));
    let text = fleet_system(&std::path::absolute(dir).unwrap_or_else(|_| dir.to_path_buf()), version, vehicles);
    let memory_before = resident_memory();
    let started = Instant::now();
    let system = System::parse(&path, text)?;
    let options = BuildOptions {
        threads: Some(stepping.threads),
        tick_by_tick: stepping.tick_by_tick,
        ..BuildOptions::default()
    };
    let execution = system.instantiate(&options)?;
    let set_up = started.elapsed();
    let set_up_memory = resident_memory().zip(memory_before).map_or(0, |(after, before)| after.saturating_sub(before));
    let mut last = LastRow::default();
    let started = Instant::now();
    let summary = {
        let mut observers: [&mut dyn Observer; 1] = [&mut last];
        execution.run(&mut observers)?
    };
    Ok(FleetRun { set_up, set_up_memory, flight: started.elapsed(), last, summary })
}

/// Resident memory of this process, bytes (Linux; `None` elsewhere).
pub fn resident_memory() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}
