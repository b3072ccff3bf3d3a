//! The thesis flight timed two ways in one process: through the packed FMUs under the
//! co-simulation master, and with the same models called natively in one Rust loop
//! ([`quadfmi_quadrotor::simulation`]). Used by `quadfmi bench` and the `cargo bench` target.
//!
//! The flight is [`ClosedLoopSetup::thesis_ideal`]: Table 5.1 over 30 s on the `linear`
//! reference, plant at 1 kHz (noise-free sensors at its default 50 Hz), geometric controller
//! and reference at 50 Hz, default algorithm.
//! Both runs record the plant's true position and velocity at 50 Hz into memory reserved
//! before the run, so neither allocates per row and both have the same work to do.
//! [`Physics::Aero`] flies the same flight with the rotor aerodynamics on, to price them.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use quadfmi_fmi_import::variables::Value;
use quadfmi_fmi_import::{Fmu, InstanceOptions};
use quadfmi_master::{Algorithm, ExecutionBuilder, Observer, Timing};
use quadfmi_quadrotor::plant::aero::RotorAero;
use quadfmi_quadrotor::plant::StepError;
use quadfmi_quadrotor::simulation::{ClosedLoop, ClosedLoopSetup, Schedule, SetupError};

pub use crate::fmi_version::FmiVersion;

/// Why a benchmarked flight failed or two flights cannot be compared.
#[derive(Debug)]
pub enum BenchError {
    /// The master or an FMU failed.
    Master(quadfmi_fmi_import::Error),
    /// The native closed loop refused its setup.
    NativeSetup(SetupError),
    /// A native step failed.
    NativeStep(StepError),
    /// Two recordings have different numbers of rows.
    RowCounts(usize, usize),
    /// Two recordings have a row at different times.
    RowTimes(f64, f64),
    /// A recording holds a non-finite value at this time.
    NonFinite(f64),
}

impl std::fmt::Display for BenchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BenchError::Master(e) => write!(f, "{e}"),
            BenchError::NativeSetup(e) => write!(f, "native closed loop: {e}"),
            BenchError::NativeStep(e) => write!(f, "native closed loop: step ending at t = {}: {}", e.time, e.message),
            BenchError::RowCounts(a, b) => write!(f, "{a} rows against {b}"),
            BenchError::RowTimes(a, b) => write!(f, "row times differ: {a} against {b}"),
            BenchError::NonFinite(t) => write!(f, "non-finite values at t = {t}"),
        }
    }
}

impl std::error::Error for BenchError {}

impl From<quadfmi_fmi_import::Error> for BenchError {
    fn from(e: quadfmi_fmi_import::Error) -> Self {
        BenchError::Master(e)
    }
}

/// What the plant models in the flight.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Physics {
    /// The thesis' plant (the default parameters).
    #[default]
    Thesis,
    /// The thesis' plant with [`bench_aero`]'s rotor aerodynamics on.
    Aero,
    /// [`Physics::Aero`] with the aerodynamics held over each internal step (`aero_hold`).
    AeroHeld,
}

/// The aerodynamic coefficients of [`Physics::Aero`]: RotorPy's Hummingbird's
/// (`scenarios/vehicles/hummingbird-plant.ssv`), as `scenarios/minsnap_aero.toml` flies them on
/// the thesis vehicle, with a flapping moment so that every term is worked out.
pub fn bench_aero() -> RotorAero {
    RotorAero {
        drag_body: nalgebra::Vector3::new(5e-3, 5e-3, 1e-2),
        rotor_drag_xy: 1.19e-4,
        rotor_drag_z: 2.32e-4,
        translational_lift: 3.39e-3,
        flap_moment: 1e-6,
    }
}

/// The connections of the flight, `instance.variable` pairs (instances `plant`, `ctrl`, `ref`).
pub const CONNECTIONS: [(&str, &str); 14] = [
    ("plant.x_meas", "ctrl.x"),
    ("plant.v_meas", "ctrl.v"),
    ("plant.R_meas", "ctrl.R"),
    ("plant.Omega_meas", "ctrl.Omega"),
    ("ref.xd", "ctrl.xd"),
    ("ref.vd", "ctrl.vd"),
    ("ref.ad", "ctrl.ad"),
    ("ref.jd", "ctrl.jd"),
    ("ref.sd", "ctrl.sd"),
    ("ref.b1d", "ctrl.b1d"),
    ("ref.db1d", "ctrl.db1d"),
    ("ref.d2b1d", "ctrl.d2b1d"),
    ("ref.yawd", "ctrl.yawd"),
    ("ctrl.rotor_speed_cmd", "plant.rotor_speed_cmd"),
];

/// Recorded rows: time, then position `x[3]` and velocity `v[3]`.
pub type Row = [f64; 7];

/// Every how many plant steps a row is recorded (50 Hz).
pub const RECORD_EVERY: u64 = 20;

/// The schedule of the benchmarked flight (the one of [`ClosedLoopSetup::thesis_ideal`]).
pub fn schedule() -> Schedule {
    Schedule::THESIS
}

/// Rows of one flight, in memory reserved up front.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Rows(pub Vec<Row>);

impl Rows {
    /// Room for every row of the flight, so recording never allocates.
    pub fn for_flight() -> Self {
        let s = schedule();
        Rows(Vec::with_capacity((s.ticks / RECORD_EVERY + 2) as usize))
    }
}

impl Observer for Rows {
    fn start(&mut self, columns: &quadfmi_master::ColumnNames) -> quadfmi_fmi_import::Result<()> {
        if columns.len() + 1 != std::mem::size_of::<Row>() / std::mem::size_of::<f64>() {
            return Err(quadfmi_fmi_import::Error::new(
                quadfmi_fmi_import::ErrorKind::Usage,
                format!("expected 6 columns, got {columns:?}"),
            ));
        }
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> quadfmi_fmi_import::Result<()> {
        let mut row = [time; 7];
        row[1..].copy_from_slice(values);
        self.0.push(row);
        Ok(())
    }

    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
}

/// The three FMUs of the flight, unpacked once and instantiated afresh for every run.
pub struct FlightFmus {
    physics: Physics,
    plant: Arc<Fmu>,
    controller: Arc<Fmu>,
    reference: Arc<Fmu>,
}

impl FlightFmus {
    /// Loads `QuadrotorPlant`, `GeometricController` and `Reference` for FMI `version` from
    /// `dir` (as `quadfmi-fmu-package` names them), to fly with the plant's `physics`.
    pub fn load(dir: &Path, version: FmiVersion, physics: Physics) -> quadfmi_fmi_import::Result<Self> {
        let path = |model: &str| -> PathBuf { crate::fmi_version::archive(dir, model, version) };
        Ok(FlightFmus {
            physics,
            plant: Fmu::load(&path("QuadrotorPlant"))?,
            controller: Fmu::load(&path("GeometricController"))?,
            reference: Fmu::load(&path("Reference"))?,
        })
    }

    /// Flies once through the FMUs, recording into `rows`. Kept out of line, so that an
    /// instruction count can name the flight.
    #[inline(never)]
    pub fn fly(&self, rows: &mut Rows) -> quadfmi_fmi_import::Result<()> {
        self.fly_for(rows, schedule().ticks)
    }

    /// Flies the first `ticks` plant steps of the flight through the FMUs.
    pub fn fly_for(&self, rows: &mut Rows, ticks: u64) -> quadfmi_fmi_import::Result<()> {
        let s = Schedule { ticks, ..schedule() };
        let base = s.base_ns as f64 / 1e9;
        let control = s.control_factor as f64 * base;
        let timing = Timing {
            start: s.time(0),
            stop: s.time(s.ticks),
            base_step: base,
            record_interval: Some(RECORD_EVERY as f64 * base),
            tolerance: None,
        };
        let options = InstanceOptions::default();
        let mut b = ExecutionBuilder::new(timing, Algorithm::Default)?;
        b.add_slave(self.plant.instantiate("plant", &options)?, base)?;
        b.add_slave(self.controller.instantiate("ctrl", &options)?, control)?;
        b.add_slave(self.reference.instantiate("ref", &options)?, control)?;
        // The setup of ClosedLoopSetup::thesis_ideal; everything else is the FMUs' defaults.
        b.set_start("ctrl.sample_period", &[Value::Float(control)])?;
        b.set_start("ref.trajectory", &[Value::Str("linear".into())])?;
        if self.physics != Physics::Thesis {
            let a = bench_aero();
            b.set_start("plant.drag_body", &a.drag_body.iter().map(|&c| Value::Float(c)).collect::<Vec<_>>())?;
            b.set_start("plant.rotor_drag_xy", &[Value::Float(a.rotor_drag_xy)])?;
            b.set_start("plant.rotor_drag_z", &[Value::Float(a.rotor_drag_z)])?;
            b.set_start("plant.translational_lift", &[Value::Float(a.translational_lift)])?;
            b.set_start("plant.flap_moment", &[Value::Float(a.flap_moment)])?;
            b.set_start("plant.aero_hold", &[Value::Bool(self.physics == Physics::AeroHeld)])?;
        }
        for (from, to) in CONNECTIONS {
            b.connect(from, to)?;
        }
        b.record("plant.x")?;
        b.record("plant.v")?;
        let mut observers: [&mut dyn Observer; 1] = [rows];
        b.build()?.run(&mut observers)?;
        Ok(())
    }
}

/// Flies once natively, recording into `rows` (out of line, as [`FlightFmus::fly`]).
#[inline(never)]
pub fn fly_native(rows: &mut Rows, physics: Physics) -> Result<(), BenchError> {
    fly_native_for(rows, schedule().ticks, physics)
}

/// Flies the first `ticks` plant steps of the flight natively.
pub fn fly_native_for(rows: &mut Rows, ticks: u64, physics: Physics) -> Result<(), BenchError> {
    let mut setup = ClosedLoopSetup::thesis_ideal();
    setup.schedule.ticks = ticks;
    if physics != Physics::Thesis {
        setup.plant.aero = bench_aero();
        setup.plant.aero_hold = physics == Physics::AeroHeld;
    }
    let closed_loop = ClosedLoop::new(setup).map_err(BenchError::NativeSetup)?;
    closed_loop
        .run(Some(RECORD_EVERY), |t, plant| {
            let s = plant.state();
            rows.0.push([t, s.x.x, s.x.y, s.x.z, s.v.x, s.v.y, s.v.z]);
        })
        .map_err(BenchError::NativeStep)?;
    Ok(())
}

/// The largest absolute difference between two recordings, or why they cannot be compared.
pub fn max_difference(a: &Rows, b: &Rows) -> Result<f64, BenchError> {
    if a.0.len() != b.0.len() {
        return Err(BenchError::RowCounts(a.0.len(), b.0.len()));
    }
    let mut worst: f64 = 0.0;
    for (ra, rb) in a.0.iter().zip(&b.0) {
        if ra[0] != rb[0] {
            return Err(BenchError::RowTimes(ra[0], rb[0]));
        }
        for (x, y) in ra[1..].iter().zip(&rb[1..]) {
            let d = (x - y).abs();
            if d.is_nan() {
                return Err(BenchError::NonFinite(ra[0]));
            }
            worst = worst.max(d);
        }
    }
    Ok(worst)
}

/// Minimum and median of repeated timings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stats {
    /// Fastest run.
    pub min: Duration,
    /// Median run.
    pub median: Duration,
}

impl Stats {
    /// Statistics of `samples` (not empty).
    pub fn of(samples: &mut [Duration]) -> Stats {
        samples.sort();
        let n = samples.len();
        let median = if n == 0 {
            Duration::ZERO
        } else if n % 2 == 1 {
            samples[n / 2]
        } else {
            (samples[n / 2 - 1] + samples[n / 2]) / 2
        };
        Stats { min: samples.first().copied().unwrap_or_default(), median }
    }
}

/// Times the flight through the FMUs and natively, `repeat` times each after `warmup`
/// untimed runs of each, taking turns so that both see the same conditions of the machine
/// (clock, caches, other load); each run gets fresh rows. Returns the FMU's and the native
/// statistics.
pub fn time_both(fmus: &FlightFmus, warmup: usize, repeat: usize) -> Result<(Stats, Stats), BenchError> {
    type Flight<'a> = &'a dyn Fn(&mut Rows) -> Result<(), BenchError>;
    let via_fmus = |rows: &mut Rows| fmus.fly(rows).map_err(BenchError::Master);
    let native = |rows: &mut Rows| fly_native(rows, fmus.physics);
    let runs: [Flight; 2] = [&via_fmus, &native];
    for _ in 0..warmup {
        for run in runs {
            run(&mut Rows::for_flight())?;
        }
    }
    let mut samples = [Vec::with_capacity(repeat), Vec::with_capacity(repeat)];
    for _ in 0..repeat.max(1) {
        for (run, samples) in runs.iter().zip(&mut samples) {
            let mut rows = Rows::for_flight();
            let started = Instant::now();
            run(&mut rows)?;
            samples.push(started.elapsed());
        }
    }
    let [fmu, native] = &mut samples;
    Ok((Stats::of(fmu), Stats::of(native)))
}

/// Wall time of `runs` independent FMU flights spread over `threads` threads.
pub fn time_sweep(fmus: &FlightFmus, runs: usize, threads: usize) -> quadfmi_fmi_import::Result<Duration> {
    let jobs: Vec<_> = (0..runs)
        .map(|_| {
            move || -> quadfmi_fmi_import::Result<()> {
                let mut rows = Rows::for_flight();
                fmus.fly(&mut rows)
            }
        })
        .collect();
    let started = Instant::now();
    let results = quadfmi_master::sweep::run_parallel(jobs, threads);
    let elapsed = started.elapsed();
    for r in results {
        r?;
    }
    Ok(elapsed)
}

/// Simulated seconds per wall-clock second for one flight taking `wall`.
pub fn real_time_factor(wall: Duration) -> f64 {
    schedule().duration() / wall.as_secs_f64().max(1e-12)
}
