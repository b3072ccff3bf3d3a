//! A profiled run: every call of every unit counted and timed, the observers' rows as the
//! recording, and the master's share what is left of the wall time. Units whose steps and
//! an observer whose rows take a known time (they sleep) bound what the profile reports.

use std::time::{Duration, Instant};

use quadfmi_fmi_import::description::Causality;
use quadfmi_master::profile::{Function, Report};
use quadfmi_master::{Algorithm, ColumnNames, ExecutionBuilder, Observer, Profile, Timing};

use crate::mock_slave::{input, output, MockSlave, Var};

const H: f64 = 0.01;
const TICKS: u64 = 30;
const STEP_SLEEP: Duration = Duration::from_millis(1);
const ROW_SLEEP: Duration = Duration::from_micros(500);

/// An observer whose every row takes `ROW_SLEEP`.
struct Slow;

impl Observer for Slow {
    fn start(&mut self, _: &ColumnNames) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
    fn record(&mut self, _: f64, _: &[f64]) -> quadfmi_fmi_import::Result<()> {
        std::thread::sleep(ROW_SLEEP);
        Ok(())
    }
    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
}

/// A plant at every tick whose step sleeps, under a controller every 3 ticks: the profile
/// after the run.
fn profiled_run() -> Report {
    let profile = Profile::new();
    let timing = Timing { start: 0.0, stop: TICKS as f64 * H, base_step: H, record_interval: None, tolerance: None };
    let mut b = ExecutionBuilder::new(timing, Algorithm::Default).unwrap();
    let plant = MockSlave::new(
        "plant",
        &[input("u"), Var { name: "y", causality: Causality::Output, depends_on: &[], start: 1.0 }],
        Box::new(|_, h, v| {
            std::thread::sleep(STEP_SLEEP);
            v[1] += h * v[0];
            Ok(())
        }),
        Box::new(|_| {}),
    );
    let ctrl = MockSlave::new(
        "ctrl",
        &[input("x"), output("u", &["x"])],
        Box::new(|_, _, _| Ok(())),
        Box::new(|v| v[1] = -v[0]),
    );
    b.add_slave(profile.wrap(Box::new(plant.without_call_log())), H).unwrap();
    b.add_slave(profile.wrap(Box::new(ctrl.without_call_log())), 3.0 * H).unwrap();
    b.connect("plant.y", "ctrl.x").unwrap();
    b.connect("ctrl.u", "plant.u").unwrap();
    b.record("plant.y").unwrap();
    let execution = b.build().unwrap();
    let started = Instant::now();
    {
        let mut slow = Slow;
        let mut recording = profile.observe(&mut slow);
        let mut observers: [&mut dyn Observer; 1] = [&mut recording];
        execution.run(&mut observers).unwrap();
    }
    profile.report(started.elapsed())
}

#[test]
fn a_profile_counts_every_call_and_its_time_and_leaves_the_rest_to_the_master() {
    let report = profiled_run();
    let names: Vec<&str> = report.units.iter().map(|u| u.name.as_str()).collect();
    assert_eq!(names, ["plant", "ctrl"], "in the order they were built");
    let calls = |unit: usize, f: Function| report.units[unit].calls[f as usize];
    assert_eq!(calls(0, Function::DoStep).count, TICKS, "a step per tick");
    assert_eq!(calls(1, Function::DoStep).count, TICKS / 3);
    for u in 0..2 {
        assert_eq!(calls(u, Function::EnterInitializationMode).count, 1);
        assert_eq!(calls(u, Function::ExitInitializationMode).count, 1);
        assert_eq!(calls(u, Function::Terminate).count, 1);
        assert!(calls(u, Function::GetFloat64).count > 0 && calls(u, Function::SetFloat64).count > 0);
        assert_eq!(calls(u, Function::GetInt32).count, 0, "no Int32 variables");
    }
    // The plant's steps slept 30 ms in all, the observer's 31 rows 15.5 ms; the controller's
    // calls are a few microseconds.
    let plant_steps = calls(0, Function::DoStep).time;
    assert!(plant_steps >= STEP_SLEEP * TICKS as u32, "{plant_steps:?}");
    assert!(calls(1, Function::DoStep).time < plant_steps / 10);
    assert_eq!(report.recording.count, TICKS + 1);
    assert!(report.recording.time >= ROW_SLEEP * (TICKS as u32 + 1), "{:?}", report.recording.time);
    assert!(report.units_time() + report.recording.time <= report.wall, "{report}");
    assert_eq!(report.master_time(), report.wall - report.units_time() - report.recording.time);
    // The table and the CSV list each function called, then the master's two lines.
    let csv = report.to_csv();
    assert!(csv.starts_with("unit,function,calls,total_s,mean_s,share\n"), "{csv}");
    assert!(csv.contains(&format!("\nplant,DoStep,{TICKS},")) && csv.contains("\nctrl,DoStep,10,"), "{csv}");
    assert!(csv.contains("\nmaster,recording (observers),31,") && csv.contains("\nmaster,scheduling and copying,0,"));
    assert!(!csv.contains("GetInt32"), "{csv}");
    let shares: f64 = csv.lines().skip(1).map(|l| l.rsplit(',').next().unwrap().parse::<f64>().unwrap()).sum();
    assert!((shares - 1.0).abs() < 1e-6, "the shares add up to the wall time: {shares}");
    let table = report.to_string();
    assert!(table.lines().any(|l| l.starts_with("plant ") && l.contains(" DoStep ")), "{table}");
}
