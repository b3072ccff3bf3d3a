//! The third-party FMUs import and run, with results equal to fmpy 0.3.32's
//! `simulate_fmu(path, stop_time=1.0)`: fmpy steps co-simulation FMUs at its default output
//! interval, which is the FMU's fixedInternalStepSize, else the default experiment's step size;
//! our default period is chosen the same way.

use crate::util::run_system;

fn single(fmu: &str, stop: f64) -> String {
    format!("[master]\nstop = {stop}\n\n[instances.m]\nfmu = \"{{fmus}}/{fmu}\"\n")
}

#[test]
fn dahlquist_fmi3_matches_fmpy() {
    let (rows, summary) = run_system(&single("fmi3-reference/Dahlquist.fmu", 1.0)).expect("run");
    // Forward Euler with k = 1, h = 0.1: x(1) = 0.9^10.
    assert_eq!(rows.last("m.x"), Some(0.3486784401));
    assert_eq!(rows.times.len(), 11);
    assert_eq!(*rows.times.last().expect("t"), 1.0);
    assert_eq!(summary.units[0].steps, 10);
}

#[test]
fn dahlquist_fmi2_matches_fmpy() {
    let (rows, _) = run_system(&single("fmi2-reference/Dahlquist.fmu", 1.0)).expect("run");
    assert_eq!(rows.last("m.x"), Some(0.3486784401));
}

#[test]
fn bouncing_ball_matches_fmpy() {
    let (rows, summary) = run_system(&single("fmi3-reference/BouncingBall.fmu", 1.0)).expect("run");
    assert_eq!(rows.last("m.h"), Some(0.23664368699999475));
    assert_eq!(rows.last("m.v"), Some(-2.255319000000016));
    assert_eq!(summary.units[0].steps, 1000);
    // fmpy's first sample after one step of 1 ms.
    assert_eq!(rows.series("m.v").expect("v")[1], -0.009810000000000001);
}

#[test]
fn van_der_pol_matches_fmpy() {
    let (rows, _) = run_system(&single("fmi3-reference/VanDerPol.fmu", 1.0)).expect("run");
    assert_eq!(rows.last("m.x0"), Some(1.509668337511498));
    assert_eq!(rows.last("m.x1"), Some(-0.7809002675117097));
}

#[test]
fn stair_counts_seconds_and_ends_the_run_at_nine() {
    // Time events every second; the FMU asks to terminate when the counter reaches 10, which
    // fmpy records as its last row at t = 9.
    let (rows, summary) = run_system(&single("fmi3-reference/Stair.fmu", 10.0)).expect("run");
    let counter = rows.series("m.counter").expect("counter");
    let at = |t: f64| counter[rows.times.iter().position(|&x| (x - t).abs() < 1e-12).expect("time")];
    assert_eq!(at(0.0), 1.0);
    assert_eq!(at(0.8), 1.0);
    assert_eq!(at(1.0), 2.0);
    assert_eq!(at(4.0), 5.0);
    assert_eq!(*rows.times.last().expect("t"), 9.0);
    assert_eq!(counter.last().copied(), Some(10.0));
    assert_eq!(summary.terminated_by.as_ref().map(|(n, t)| (n.as_str(), *t)), Some(("m", 9.0)));
}

#[test]
fn quarter_truck_runs_in_jacobi_mode() {
    let text = r#"
connections = [
  ["chassis.velocity", "wheel.in_vel"],
  ["wheel.out_spring_damper_f", "chassis.force"],
]

[master]
stop = 0.5
base_step = 1e-4
algorithm = "jacobi"

[instances.chassis]
fmu = "{fmus}/fmi2-quarter-truck/Chassis.fmu"
period = 1e-4
start = { mass = 400.0, solverType = "Euler", timeStep = 1e-5 }

[instances.wheel]
fmu = "{fmus}/fmi2-quarter-truck/Wheel.fmu"
period = 1e-4
start = { mass = 40.0, solverType = "Euler", timeStep = 1e-5 }
"#;
    let (rows, summary) = run_system(text).expect("run");
    assert_eq!(summary.units.iter().map(|u| u.steps).collect::<Vec<_>>(), vec![5000, 5000]);
    // The wheel starts below the ground (groundPos 0.1): the tyre pushes it up.
    let p = rows.series("wheel.position").expect("position");
    assert!(p.iter().all(|x| x.is_finite()));
    assert!(p.last().copied().unwrap_or(0.0) != 0.0);
}

#[test]
fn independent_runs_in_parallel_threads_agree() {
    use quadfmi_fmi_import::variables::Value;
    use quadfmi_master::{MemoryObserver, Observer};
    use quadfmi_system::{BuildOptions, System};

    let file = crate::util::system_file(&single("fmi3-reference/Dahlquist.fmu", 1.0));
    let system = System::load(&file.path).expect("load");
    let ks = [0.5, 1.0, 2.0, 1.0];
    let jobs: Vec<_> = ks
        .iter()
        .map(|&k| {
            let system = &system;
            move || {
                let options =
                    BuildOptions { starts: vec![("m.k".into(), vec![Value::Float(k)])], ..BuildOptions::default() };
                let mut memory = MemoryObserver::default();
                let mut observers: [&mut dyn Observer; 1] = [&mut memory];
                system.instantiate(&options)?.run(&mut observers)?;
                Ok(memory.last("m.x").unwrap_or(f64::NAN))
            }
        })
        .collect();
    let results: Vec<f64> = quadfmi_master::sweep::run_parallel(jobs, 3).into_iter().map(|r| r.expect("run")).collect();
    // Forward Euler, ten steps of 0.1: x(1) = (1 - 0.1 k)^10.
    for (x, k) in results.iter().zip(ks) {
        let expected = (0..10).fold(1.0, |x: f64, _| x + 0.1 * (-k * x));
        assert_eq!(*x, expected, "k = {k}");
    }
    assert_eq!(results[1], results[3]);
}
