//! Independent parts of a system stepped apart, on 1, 2 and 8 threads, against the whole
//! system stepped tick by tick (every unit visited at every tick, as the master did before it
//! knew the parts): the same rows bit for bit, the same failures with the same rows kept, the
//! same values at every pause of a run advanced piece by piece. The units are mock vehicles
//! (a nonlinear plant every tick, a sampled controller with direct feedthrough, a reference
//! at a third rate), each vehicle slightly different, so that a row from the wrong vehicle or
//! the wrong tick shows.

use quadfmi_fmi_import::description::Causality;
use quadfmi_fmi_import::{Error, ErrorKind};
use quadfmi_master::{Advance, Algorithm, ExecutionBuilder, Limit, MemoryObserver, Observer, Timing};

use crate::mock_slave::{input, output, MockSlave, Var};

const H: f64 = 0.001;
/// Not a whole number of the master's stretches, nor of the controller's period.
const TICKS: u64 = 451;

fn timing() -> Timing {
    Timing { start: 0.0, stop: TICKS as f64 * H, base_step: H, record_interval: Some(3.0 * H), tolerance: None }
}

/// How the run is stepped.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    /// The whole system tick by tick.
    PerTick,
    /// Connected components apart, on this many threads.
    Apart(usize),
}

const MODES: [Mode; 4] = [Mode::PerTick, Mode::Apart(1), Mode::Apart(2), Mode::Apart(8)];

/// What can go wrong in a vehicle, to see a failure reported the same way.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Fault {
    None,
    /// Vehicle `i`'s controller errs in its step at `t`.
    StepError(usize, f64),
    /// Vehicle `i`'s plant asks to end the run with the step reaching `t`.
    EndsRun(usize, f64),
}

/// Vehicle `i`: `plant{i}` (every tick), `ctrl{i}` (every 4 ticks, u from x, v, r at once),
/// `ref{i}` (every 6 ticks; with `lead`, its reference is that position plus an offset).
fn add_vehicle(b: &mut ExecutionBuilder, i: usize, lead: Option<usize>, fault: Fault) {
    let c = 0.3 + 0.001 * i as f64;
    let plant_vars = [
        input("u"),
        Var { name: "x", causality: Causality::Output, depends_on: &[], start: 1.0 },
        Var { name: "v", causality: Causality::Output, depends_on: &[], start: 0.0 },
    ];
    let mut plant = MockSlave::new(
        &format!("plant{i}"),
        &plant_vars,
        Box::new(move |_t, h, v| {
            v[2] += h * (v[0] - c * v[1].sin() - 0.1 * v[2] * v[2].abs());
            v[1] += h * v[2];
            Ok(())
        }),
        Box::new(|_| {}),
    )
    .without_call_log();
    if let Fault::EndsRun(j, t) = fault {
        if j == i {
            plant = plant.ending_the_run_at(t);
        }
    }
    let fails_at = match fault {
        Fault::StepError(j, t) if j == i => Some(t),
        _ => None,
    };
    let ctrl_name = format!("ctrl{i}");
    let ctrl = MockSlave::new(
        &ctrl_name,
        &[input("x"), input("v"), input("r"), output("u", &["x", "v", "r"])],
        Box::new(move |t, _, _| match fails_at {
            Some(at) if t >= at - 1e-12 => Err(Error::new(ErrorKind::Fmu, "the controller diverged")),
            _ => Ok(()),
        }),
        Box::new(|v| v[3] = -2.0 * (v[0] - v[2]) - 1.5 * v[1]),
    )
    .without_call_log();
    let gain = 1.0 + 0.01 * i as f64;
    let reference = MockSlave::new(
        &format!("ref{i}"),
        &[input("lead"), output("r", &[])],
        Box::new(move |t, h, v| {
            v[1] = match lead {
                Some(_) => v[0] + 0.5,
                None => gain * (t + h).sin(),
            };
            Ok(())
        }),
        Box::new(|_| {}),
    )
    .without_call_log();
    b.add_slave(Box::new(plant), H).expect("plant");
    b.add_slave(Box::new(ctrl), 4.0 * H).expect("ctrl");
    b.add_slave(Box::new(reference), 6.0 * H).expect("ref");
    for (from, to) in [("plant.x", "ctrl.x"), ("plant.v", "ctrl.v"), ("ref.r", "ctrl.r"), ("ctrl.u", "plant.u")] {
        let named = |p: &str| p.replacen('.', &format!("{i}."), 1);
        b.connect(&named(from), &named(to)).expect("connect");
    }
    if let Some(l) = lead {
        b.connect(&format!("plant{l}.x"), &format!("ref{i}.lead")).expect("coupling");
    }
    for path in ["plant.x", "plant.v", "plant.u", "ctrl.u", "ref.r"] {
        b.record(&path.replacen('.', &format!("{i}."), 1)).expect("record");
    }
}

/// `vehicles` vehicles (vehicle `i` following vehicle `leads[i]`, if any), stepped in `mode`.
fn fleet(vehicles: usize, leads: &[(usize, usize)], fault: Fault, mode: Mode) -> ExecutionBuilder {
    let mut b = ExecutionBuilder::new(timing(), Algorithm::Default).expect("builder");
    for i in 0..vehicles {
        let lead = leads.iter().find(|(f, _)| *f == i).map(|(_, l)| *l);
        add_vehicle(&mut b, i, lead, fault);
    }
    match mode {
        Mode::PerTick => b.step_components_apart(false),
        Mode::Apart(threads) => b.set_threads(threads),
    }
    b
}

/// How a run ended: its end time and the unit that ended it early, or the error's text.
type Ending = Result<(f64, Option<(String, f64)>), String>;

/// Runs to the end: the rows and how the run ended.
fn run(b: ExecutionBuilder) -> (MemoryObserver, Ending) {
    let mut memory = MemoryObserver::default();
    let exec = b.build().expect("build");
    let ended = {
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        exec.run(&mut observers)
    };
    (memory, ended.map(|s| (s.end_time, s.terminated_by)).map_err(|e| e.to_string()))
}

fn bits(m: &MemoryObserver) -> Vec<Vec<u64>> {
    m.rows.iter().map(|r| r.iter().map(|v| v.to_bits()).collect()).collect()
}

fn assert_same(expected: &MemoryObserver, got: &MemoryObserver, what: &str) {
    assert_eq!(expected.columns, got.columns, "{what}: columns");
    assert_eq!(expected.times, got.times, "{what}: times");
    assert!(bits(expected) == bits(got), "{what}: rows differ");
}

#[test]
fn fleets_give_the_rows_of_the_whole_system_stepped_tick_by_tick_on_any_number_of_threads() {
    for vehicles in [1, 2, 64, 1024] {
        let (expected, ended) = run(fleet(vehicles, &[], Fault::None, Mode::PerTick));
        assert_eq!(ended, Ok((TICKS as f64 * H, None)));
        // Rows at 0, 3, ..., 450 and the stop.
        assert_eq!(expected.times.len(), 152);
        assert_eq!(expected.columns.len(), 5 * vehicles);
        // Vehicles differ: the last plant ends elsewhere than the first.
        let last = expected.rows.last().expect("rows");
        assert!(vehicles == 1 || last[0] != last[5 * (vehicles - 1)]);
        for mode in &MODES[1..] {
            let (got, ended) = run(fleet(vehicles, &[], Fault::None, *mode));
            assert_eq!(ended, Ok((TICKS as f64 * H, None)), "{vehicles} vehicles, {mode:?}");
            assert_same(&expected, &got, &format!("{vehicles} vehicles, {mode:?}"));
        }
    }
}

#[test]
fn vehicles_coupled_through_a_connection_step_together_and_give_the_same_rows() {
    // Vehicle 1 follows vehicle 0's position; vehicles 2 and 3 fly alone.
    let leads = [(1, 0)];
    let (expected, _) = run(fleet(4, &leads, Fault::None, Mode::PerTick));
    let (alone, _) = run(fleet(4, &[], Fault::None, Mode::PerTick));
    // The coupling matters: vehicle 1's reference is not the one it has alone.
    assert!(expected.last("ref1.r") != alone.last("ref1.r"));
    assert_eq!(expected.last("ref2.r"), alone.last("ref2.r"));
    for mode in &MODES[1..] {
        let (got, _) = run(fleet(4, &leads, Fault::None, *mode));
        assert_same(&expected, &got, &format!("coupled, {mode:?}"));
    }
}

#[test]
fn an_error_in_one_vehicle_stops_the_run_naming_its_unit_and_time_with_every_row_before_it() {
    // Vehicle 37's controller fails in its step at t = 0.3 (tick 300, inside a stretch).
    let fault = Fault::StepError(37, 0.3);
    let (expected, ended) = run(fleet(64, &[], fault, Mode::PerTick));
    let message = ended.expect_err("the run fails");
    assert!(message.contains("instance 'ctrl37' at t = 0.3"), "{message}");
    // Rows up to and including tick 300's (recorded before the steps).
    assert_eq!(expected.times.last(), Some(&0.3));
    for mode in &MODES[1..] {
        let (got, ended) = run(fleet(64, &[], fault, *mode));
        assert_eq!(ended.as_ref().expect_err("fails"), &message, "{mode:?}");
        assert_same(&expected, &got, &format!("failure, {mode:?}"));
    }
}

#[test]
fn a_limit_left_in_one_vehicle_stops_the_run_at_the_same_row() {
    let with_limit = |mode| {
        let mut b = fleet(16, &[], Fault::None, mode);
        // Vehicle 9 gets below 0.9 first at some row; the others share the bound.
        b.limit("plant9.x", Limit::new(0.9, 10.0).expect("limit")).expect("limit");
        b.limit("plant3.x", Limit::new(0.0, 10.0).expect("limit")).expect("limit");
        run(b)
    };
    let (expected, ended) = with_limit(Mode::PerTick);
    let message = ended.expect_err("the limit stops the run");
    assert!(message.contains("'plant9.x'") && message.contains("left its limit"), "{message}");
    assert!(expected.times.len() > 2 && expected.times.len() < 152);
    for mode in &MODES[1..] {
        let (got, ended) = with_limit(*mode);
        assert_eq!(ended.as_ref().expect_err("fails"), &message, "{mode:?}");
        assert_same(&expected, &got, &format!("limit, {mode:?}"));
    }
}

#[test]
fn a_unit_ending_the_run_ends_it_at_the_time_it_reached_with_its_name() {
    // Plant 5 asks to end the run with its step reaching t = 0.2 (from tick 199).
    let fault = Fault::EndsRun(5, 0.2);
    let (expected, ended) = run(fleet(8, &[], fault, Mode::PerTick));
    assert_eq!(ended, Ok((0.2, Some(("plant5".to_string(), 0.2)))));
    for mode in &MODES[1..] {
        let (got, ended) = run(fleet(8, &[], fault, *mode));
        assert_eq!(ended, Ok((0.2, Some(("plant5".to_string(), 0.2)))), "{mode:?}");
        assert_eq!(expected.times, got.times, "{mode:?}");
        // Every row is the same but the last, where the vehicles that did not ask may have
        // stepped on to the end of their stretch: the vehicle that asked is the same there too.
        let n = expected.rows.len();
        assert!(bits(&expected)[..n - 1] == bits(&got)[..n - 1], "{mode:?}");
        let own = 5 * 5..5 * 6;
        assert_eq!(expected.rows[n - 1][own.clone()], got.rows[n - 1][own], "{mode:?}");
    }
}

#[test]
fn a_run_advanced_piece_by_piece_pauses_with_the_values_of_the_whole_run() {
    let pauses = [0.0, 0.037, 0.2, 0.201, 0.333, TICKS as f64 * H];
    let stepwise = |mode| {
        let mut exec = fleet(6, &[(4, 1)], Fault::None, mode).build().expect("build");
        let mut memory = MemoryObserver::default();
        let mut seen = Vec::new();
        let x3 = exec.variable("plant3.x").expect("variable");
        {
            let mut observers: [&mut dyn Observer; 1] = [&mut memory];
            exec.start(&mut observers).expect("start");
            for &t in &pauses {
                assert_eq!(exec.advance_to(t, &mut observers).expect("advance"), Advance::Paused(t));
                let mut x = [0.0];
                exec.get_f64(&x3, &mut x).expect("read");
                seen.push(x[0].to_bits());
            }
            let end = exec.advance_to(TICKS as f64 * H, &mut observers).expect("end");
            assert!(matches!(end, Advance::Ended { terminated_by: None, .. }));
        }
        exec.finish(Ok(()), &mut []).expect("finish");
        (memory, seen)
    };
    let (expected, expected_seen) = stepwise(Mode::PerTick);
    let (whole, _) = run(fleet(6, &[(4, 1)], Fault::None, Mode::PerTick));
    assert_same(&whole, &expected, "piece by piece against whole");
    for mode in &MODES[1..] {
        let (got, seen) = stepwise(*mode);
        assert_same(&expected, &got, &format!("piece by piece, {mode:?}"));
        assert_eq!(expected_seen, seen, "{mode:?}");
    }
}

#[test]
fn a_unit_that_may_exist_only_once_per_process_steps_on_the_thread_that_runs_the_master() {
    use std::collections::BTreeSet;
    use std::sync::{Arc, Mutex};
    let threads: Arc<Mutex<BTreeSet<String>>> = Arc::default();
    let mut b = fleet(64, &[], Fault::None, Mode::Apart(8));
    let seen = threads.clone();
    let single = MockSlave::new(
        "single",
        &[output("y", &[])],
        Box::new(move |t, h, v| {
            seen.lock().expect("lock").insert(format!("{:?}", std::thread::current().id()));
            v[0] = t + h;
            Ok(())
        }),
        Box::new(|_| {}),
    )
    .without_call_log()
    .only_once_per_process();
    b.add_slave(Box::new(single), H).expect("single");
    b.record("single.y").expect("record");
    let (rows, ended) = run(b);
    assert!(ended.is_ok(), "{ended:?}");
    assert_eq!(rows.last("single.y"), Some(TICKS as f64 * H));
    let main = format!("{:?}", std::thread::current().id());
    assert_eq!(*threads.lock().expect("lock"), BTreeSet::from([main]));
}
