//! `cosim bench`: the thesis flight through the FMUs against the same models called natively,
//! in the same process; optionally the trajectories' equality and a 1- versus 2-thread sweep.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use super::CommandResult;
use crate::flight_bench::{self, FlightFmus, Rows, Stats};

/// Arguments of `cosim bench`.
#[derive(clap::Args)]
#[command(after_help = "\
The flight: Table 5.1 over 30 s on the `linear` waypoint reference, plant at 1 kHz, geometric
controller and reference at 50 Hz, default algorithm; plant position and velocity recorded at
50 Hz into memory (no file). Each timed run includes instantiation and initialisation; FMU
and native runs take turns, so that both meet the same state of the machine.

Examples:
  cosim bench                         FMI 3.0 FMUs from dist/, 20 timed runs each way
  cosim bench --fmi 2 --repeat 50
  cosim bench --check                 also require both trajectories to agree to 1e-9
  cosim bench --sweep                 also time 8 flights on 1 and on 2 threads")]
pub struct Args {
    /// Folder with the packed FMUs (`fmu-package` output).
    #[arg(long, default_value = "dist")]
    fmus: PathBuf,
    /// FMI version of the FMUs to use.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(2..=3))]
    fmi: u8,
    /// Timed runs of each kind (minimum and median are reported).
    #[arg(long, default_value_t = 20)]
    repeat: usize,
    /// Untimed runs of each kind first.
    #[arg(long, default_value_t = 3)]
    warmup: usize,
    /// Fail unless the FMU and native trajectories agree to within this (m, m/s).
    #[arg(long, num_args = 0..=1, default_missing_value = "1e-9")]
    check: Option<f64>,
    /// Also time independent flights on 1 and on 2 threads.
    #[arg(long)]
    sweep: bool,
    /// Flights in the sweep.
    #[arg(long, default_value_t = 8)]
    sweep_runs: usize,
}

fn line(label: &str, s: &Stats) {
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    println!(
        "{label:<8} min {:>8.3} ms  median {:>8.3} ms  real-time factor {:>8.0}x (min)  {:>8.0}x (median)",
        ms(s.min),
        ms(s.median),
        flight_bench::real_time_factor(s.min),
        flight_bench::real_time_factor(s.median)
    );
}

/// Runs the command.
pub fn run(args: &Args) -> CommandResult {
    let fmus = FlightFmus::load(&args.fmus, args.fmi)?;
    let schedule = flight_bench::schedule();
    println!(
        "thesis flight: {} s, plant {} Hz, controller and reference {} Hz, FMI {}.0, {} timed runs after {} warm-up runs",
        schedule.duration(),
        1e9 / schedule.base_ns as f64,
        1e9 / (schedule.base_ns as f64 * schedule.control_factor as f64),
        args.fmi,
        args.repeat.max(1),
        args.warmup
    );
    if let Some(tolerance) = args.check {
        let (mut via_fmus, mut native) = (Rows::for_flight(), Rows::for_flight());
        fmus.fly(&mut via_fmus)?;
        flight_bench::fly_native(&mut native)?;
        let difference = flight_bench::max_difference(&via_fmus, &native)?;
        println!("check: {} rows, largest difference FMU - native {difference:e} (tolerance {tolerance:e})", native.0.len());
        if difference > tolerance {
            eprintln!("error: the FMU and native trajectories differ by {difference:e}");
            return Ok(ExitCode::FAILURE);
        }
    }
    let (fmu, native) = flight_bench::time_both(&fmus, args.warmup, args.repeat)?;
    line("FMU", &fmu);
    line("native", &native);
    println!(
        "ratio FMU / native: {:.3} (min)  {:.3} (median)",
        fmu.min.as_secs_f64() / native.min.as_secs_f64(),
        fmu.median.as_secs_f64() / native.median.as_secs_f64()
    );
    if args.sweep {
        let runs = args.sweep_runs.max(1);
        let mut best = [Duration::MAX; 2];
        for _ in 0..3 {
            for (i, threads) in [1, 2].into_iter().enumerate() {
                best[i] = best[i].min(flight_bench::time_sweep(&fmus, runs, threads)?);
            }
        }
        println!(
            "sweep of {runs} flights (best of 3): 1 thread {:.3} ms, 2 threads {:.3} ms, speed-up {:.2}",
            best[0].as_secs_f64() * 1e3,
            best[1].as_secs_f64() * 1e3,
            best[0].as_secs_f64() / best[1].as_secs_f64()
        );
    }
    Ok(ExitCode::SUCCESS)
}
