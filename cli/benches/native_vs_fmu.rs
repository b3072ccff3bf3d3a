//! `cargo bench -p quadfmi`: the thesis flight through the FMUs against the same models called
//! natively, in one process (std::time, no framework).
//!
//! Reports, for FMI 3.0 and FMI 2.0: minimum and median wall time of a 30 s flight over
//! repeated runs after warm-up, real-time factors and the FMU / native ratio; the speed-up
//! of 8 independent flights on 2 threads over 1; and the heap allocations of a flight of
//! 1 s against one of 30 s (equal counts: the stepping loop does not allocate — counted here
//! for the master and the native loop; the FMU side is counted by the fmi-export tests).
//! Both trajectories must agree to 1e-9 before anything is timed.
//!
//! The FMUs are read from `dist/` at the repository root (`cargo run --release -p
//! quadfmi-fmu-package` writes them), or from the folder in `FMU_DIST`.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use quadfmi::flight_bench::{self, BenchError, FlightFmus, FmiVersion, Physics, Rows, Stats};

#[global_allocator]
static ALLOCATOR: quadfmi_counting_allocator::CountingAllocator = quadfmi_counting_allocator::CountingAllocator;

const WARMUP: usize = 5;
const REPEAT: usize = 30;
const SWEEP_RUNS: usize = 8;

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn report(label: &str, s: &Stats) {
    println!(
        "  {label:<7} min {:>7.3} ms  median {:>7.3} ms  real-time factor {:>6.0}x (min) {:>6.0}x (median)",
        ms(s.min),
        ms(s.median),
        flight_bench::real_time_factor(s.min),
        flight_bench::real_time_factor(s.median)
    );
}

/// Allocations made by `run` (on this thread, where it runs).
fn allocations_of(run: impl FnOnce() -> Result<(), BenchError>) -> Result<u64, BenchError> {
    let before = quadfmi_counting_allocator::allocations();
    run()?;
    Ok(quadfmi_counting_allocator::allocations() - before)
}

fn bench() -> Result<(), Box<dyn std::error::Error>> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let dist = std::env::var_os("FMU_DIST").map_or_else(|| root.join("dist"), PathBuf::from);
    let schedule = flight_bench::schedule();
    println!(
        "thesis flight: {} s, plant {} Hz, controller and reference {} Hz, 50 Hz rows in memory; {REPEAT} runs after {WARMUP} warm-up runs",
        schedule.duration(),
        1e9 / schedule.base_ns as f64,
        1e9 / (schedule.base_ns as f64 * schedule.control_factor as f64),
    );
    let mut fmi3 = None;
    for version in [FmiVersion::Fmi3, FmiVersion::Fmi2] {
        let fmus = FlightFmus::load(&dist, version, Physics::Thesis)
            .map_err(|e| format!("{e} (build the FMUs with `cargo run --release -p quadfmi-fmu-package`)"))?;
        let (mut via_fmus, mut native) = (Rows::for_flight(), Rows::for_flight());
        fmus.fly(&mut via_fmus)?;
        flight_bench::fly_native(&mut native, Physics::Thesis)?;
        let difference = flight_bench::max_difference(&via_fmus, &native)?;
        if difference > 1e-9 {
            return Err(format!("FMI {version}: FMU and native trajectories differ by {difference:e}").into());
        }
        let (fmu, native) = flight_bench::time_both(&fmus, WARMUP, REPEAT)?;
        println!("FMI {version} (trajectories agree: largest difference {difference:e})");
        report("FMU", &fmu);
        report("native", &native);
        println!(
            "  ratio FMU / native {:.3} (min) {:.3} (median)",
            fmu.min.as_secs_f64() / native.min.as_secs_f64(),
            fmu.median.as_secs_f64() / native.median.as_secs_f64()
        );
        if version == FmiVersion::Fmi3 {
            fmi3 = Some(fmus);
        }
    }
    let fmus = fmi3.ok_or("no FMI 3.0 FMUs")?;
    let mut best = [Duration::MAX; 2];
    for _ in 0..3 {
        for (i, threads) in [1, 2].into_iter().enumerate() {
            best[i] = best[i].min(flight_bench::time_sweep(&fmus, SWEEP_RUNS, threads)?);
        }
    }
    println!(
        "sweep of {SWEEP_RUNS} FMU flights (best of 3): 1 thread {:.3} ms, 2 threads {:.3} ms, speed-up {:.2}",
        ms(best[0]),
        ms(best[1]),
        best[0].as_secs_f64() / best[1].as_secs_f64()
    );
    // Allocations do not grow with the length of the flight.
    let short = |native: bool| {
        allocations_of(|| {
            let mut rows = Rows::for_flight();
            if native {
                flight_bench::fly_native_for(&mut rows, 1_000, Physics::Thesis)
            } else {
                fmus.fly_for(&mut rows, 1_000).map_err(BenchError::Master)
            }
        })
    };
    let long = |native: bool| {
        allocations_of(|| {
            let mut rows = Rows::for_flight();
            if native {
                flight_bench::fly_native(&mut rows, Physics::Thesis)
            } else {
                fmus.fly(&mut rows).map_err(BenchError::Master)
            }
        })
    };
    for (label, native) in [("FMU", false), ("native", true)] {
        let (a, b) = (short(native)?, long(native)?);
        println!("allocations, {label:<6}: {a} for a 1 s flight, {b} for the 30 s flight");
        if a != b {
            return Err(format!("{label}: the stepping loop allocates ({a} against {b})").into());
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    // `cargo test` runs bench targets with `--bench` absent: nothing to time then.
    if !std::env::args().any(|a| a == "--bench") {
        return ExitCode::SUCCESS;
    }
    match bench() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
