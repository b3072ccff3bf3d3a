//! `quadfmi bench`: the thesis flight through the FMUs against the same models called natively,
//! in the same process; optionally the trajectories' equality, a 1- versus 2-thread sweep and
//! a fleet of independent closed loops in one system.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use quadfmi::fleet_bench::{self, FleetRun, Stepping};
use quadfmi::flight_bench::{self, FlightFmus, FmiVersion, Physics, Rows, Stats};

use super::CommandResult;

/// Arguments of `quadfmi bench`.
#[derive(clap::Args)]
#[command(after_help = "\
The flight: Table 5.1 over 30 s on the `linear` waypoint reference, plant at 1 kHz, geometric
controller and reference at 50 Hz, default algorithm; plant position and velocity recorded at
50 Hz into memory (no file). Each timed run includes instantiation and initialisation; FMU
and native runs take turns, so that both meet the same state of the machine.

Examples:
  quadfmi bench                       FMI 3.0 FMUs from dist/, 20 timed runs each way
  quadfmi bench --fmi 2 --repeat 50
  quadfmi bench --check               also require both trajectories to agree to 1e-9
  quadfmi bench --aero                the same flight with the rotor aerodynamics on
  quadfmi bench --aero --aero-hold    with them held over each internal step
  quadfmi bench --sweep               also time 8 flights on 1 and on 2 threads
  quadfmi bench --fleet               also 64 closed loops in one system (192 instances):
                                      set-up per instance, cost per vehicle-second
  quadfmi bench --fleet 64,1024 --repeat 3
                                      fleets of 64 and 1024 on one thread, each vehicle
                                      apart and tick by tick, and 64 on 2 threads")]
pub struct Args {
    /// Folder with the packed FMUs (`quadfmi-fmu-package` output).
    #[arg(long, default_value = "dist")]
    fmus: PathBuf,
    /// FMI version of the FMUs to use.
    #[arg(long, value_parser = quadfmi::fmi_version::parser(), default_value = "3")]
    fmi: FmiVersion,
    /// Timed runs of each kind (minimum and median are reported).
    #[arg(long, default_value_t = 20)]
    repeat: usize,
    /// Untimed runs of each kind first.
    #[arg(long, default_value_t = 3)]
    warmup: usize,
    /// Fail unless the FMU and native trajectories agree to within this (m, m/s).
    #[arg(long, num_args = 0..=1, default_missing_value = "1e-9")]
    check: Option<f64>,
    /// Fly with the rotor aerodynamics on: RotorPy's Hummingbird's coefficients on the thesis
    /// vehicle (rotor drag, translational lift, parasitic drag) and a flapping moment.
    #[arg(long)]
    aero: bool,
    /// With `--aero`: the aerodynamics worked out once per internal step (`aero_hold`).
    #[arg(long, requires = "aero")]
    aero_hold: bool,
    /// Also time independent flights on 1 and on 2 threads.
    #[arg(long)]
    sweep: bool,
    /// Flights in the sweep.
    #[arg(long, default_value_t = 8)]
    sweep_runs: usize,
    /// Also fly this many closed loops in one system (set-up and cost per vehicle-second
    /// against one closed loop in a system of its own, on one thread, each vehicle apart and
    /// the whole system tick by tick); several sizes are separated by commas.
    #[arg(long, num_args = 0..=1, value_delimiter = ',', default_missing_value = "64", value_parser = clap::value_parser!(u32).range(2..))]
    fleet: Vec<u32>,
    /// Also fly the first fleet on this many threads against one.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=4096))]
    fleet_threads: u32,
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
    let physics = match (args.aero, args.aero_hold) {
        (false, _) => Physics::Thesis,
        (true, false) => Physics::Aero,
        (true, true) => Physics::AeroHeld,
    };
    let fmus = FlightFmus::load(&args.fmus, args.fmi, physics)?;
    let schedule = flight_bench::schedule();
    println!(
        "thesis flight{}: {} s, plant {} Hz, controller and reference {} Hz, FMI {}, {} timed runs after {} warm-up runs",
        match physics {
            Physics::Thesis => "",
            Physics::Aero => " with the rotor aerodynamics",
            Physics::AeroHeld => " with the rotor aerodynamics held over each internal step",
        },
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
        flight_bench::fly_native(&mut native, physics)?;
        let difference = flight_bench::max_difference(&via_fmus, &native)?;
        println!(
            "check: {} rows, largest difference FMU - native {difference:e} (tolerance {tolerance:e})",
            native.0.len()
        );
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
    if !args.fleet.is_empty() {
        return fleet(args);
    }
    Ok(ExitCode::SUCCESS)
}

/// The fleets: each against one closed loop in a system of its own, the best of
/// `--repeat` runs each (3 at most), on one thread, each vehicle apart and the whole system
/// tick by tick; then the first on `--fleet-threads` threads against one. Every vehicle must
/// end where the lone one does, bit for bit.
fn fleet(args: &Args) -> CommandResult {
    let scratch = quadfmi_fmi_import::temp_dir::TempDir::new("quadfmi-fleet")?;
    let repeat = args.repeat.clamp(1, 3);
    let best = |n: usize, stepping: Stepping| -> Result<(FleetRun, Duration, Duration), Box<dyn std::error::Error>> {
        let mut runs = Vec::new();
        for _ in 0..repeat {
            runs.push(fleet_bench::fly_fleet(&args.fmus, args.fmi, n, scratch.path(), stepping)?);
        }
        let set_up = runs.iter().map(|r| r.set_up).min().unwrap_or_default();
        let flight = runs.iter().map(|r| r.flight).min().unwrap_or_default();
        Ok((runs.swap_remove(0), set_up, flight))
    };
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let duration = flight_bench::schedule().duration();
    let one_thread = Stepping::apart(1);
    let (one, one_set_up, one_flight) = best(1, one_thread)?;
    let lone = &one.last.0;
    let ends_apart = |run: &FleetRun| {
        run.last
            .0
            .chunks(lone.len())
            .position(|vehicle| vehicle.iter().zip(lone).any(|(a, b)| a.to_bits() != b.to_bits()))
    };
    let cost_one = one_flight.as_secs_f64() / duration;
    println!(
        "fleets of closed loops in one system, best of {repeat}; cost per vehicle-second of flight against one vehicle alone ({:.3} ms):",
        cost_one * 1e3
    );
    for &vehicles in &args.fleet {
        let vehicles = vehicles as usize;
        let mut lines = Vec::new();
        for (label, stepping) in [("apart", one_thread), ("tick by tick", Stepping { threads: 1, tick_by_tick: true })]
        {
            let (many, many_set_up, many_flight) = best(vehicles, stepping)?;
            if let Some(v) = ends_apart(&many) {
                eprintln!(
                    "error: vehicle {v} of the fleet of {vehicles} ({label}) ends elsewhere than the lone vehicle"
                );
                return Ok(ExitCode::FAILURE);
            }
            let cost_many = many_flight.as_secs_f64() / (vehicles as f64 * duration);
            lines.push(format!(
                "  {vehicles:>5} vehicles, 1 thread, {label:<12} flight {:>10.3} ms: {:.3} ms per vehicle-second, ratio {:.3}",
                ms(many_flight),
                cost_many * 1e3,
                cost_many / cost_one
            ));
            if stepping == one_thread {
                let per_instance = many_set_up.saturating_sub(one_set_up).as_secs_f64() / (3 * (vehicles - 1)) as f64;
                lines.push(format!(
                    "  {vehicles:>5} vehicles, set-up {:.3} ms ({:.3} ms per added instance), {:.1} MB resident added (first run)",
                    ms(many_set_up),
                    per_instance * 1e3,
                    many.set_up_memory as f64 / 1e6
                ));
            }
        }
        lines.iter().for_each(|l| println!("{l}"));
    }
    let vehicles = args.fleet[0] as usize;
    let threads = args.fleet_threads as usize;
    if threads > 1 {
        let (_, _, single) = best(vehicles, one_thread)?;
        let (many, _, parallel) = best(vehicles, Stepping::apart(threads))?;
        if let Some(v) = ends_apart(&many) {
            eprintln!("error: vehicle {v} of the fleet of {vehicles} on {threads} threads ends elsewhere than the lone vehicle");
            return Ok(ExitCode::FAILURE);
        }
        println!(
            "  {vehicles:>5} vehicles on {threads} threads {:>10.3} ms against {:.3} ms on 1: {:.2}x",
            ms(parallel),
            ms(single),
            single.as_secs_f64() / parallel.as_secs_f64()
        );
    }
    Ok(ExitCode::SUCCESS)
}
