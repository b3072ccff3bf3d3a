//! A run advanced piece by piece, with variables read and written between the pieces, against
//! the same run made whole: a caller that closes a loop itself (a controller prototyped
//! outside the master, a learning agent) gets the numbers the master's own connection gives.

use quadfmi_fmi_import::ErrorKind;

use quadfmi_master::{Advance, Algorithm, Execution, MemoryObserver, Observer, Timing};

use crate::mock_slave::sampled_loop;

const H: f64 = 0.01;
const TICKS: u64 = 30;

fn tk(k: u64) -> f64 {
    (k as i64 * 10_000_000) as f64 / 1e9
}

/// Plant x' = u (forward Euler, y = x, no feedthrough) and a controller u = -2 x sampled every
/// 3 base steps, its input connected from the plant unless `open`.
fn build(algorithm: Algorithm, open: bool) -> Execution {
    let timing = Timing { start: 0.0, stop: TICKS as f64 * H, base_step: H, record_interval: None, tolerance: None };
    let mut b = sampled_loop(timing, algorithm, 3.0, |h, u, y| y + h * u, |x| -2.0 * x, open);
    b.record("plant.y").expect("record");
    b.record("plant.u").expect("record");
    b.build().expect("build")
}

fn whole(algorithm: Algorithm) -> MemoryObserver {
    let mut memory = MemoryObserver::default();
    build(algorithm, false).run(&mut [&mut memory as &mut dyn Observer]).expect("run");
    memory
}

#[test]
fn pieces_of_any_length_give_the_rows_of_the_whole_run() {
    for algorithm in [Algorithm::Default, Algorithm::Jacobi] {
        let expected = whole(algorithm);
        for piece in [1u64, 2, 3, 7, 30] {
            let mut memory = MemoryObserver::default();
            let mut exec = build(algorithm, false);
            exec.start(&mut [&mut memory as &mut dyn Observer]).expect("start");
            let mut k = 0;
            let end = loop {
                k = (k + piece).min(TICKS + 1);
                match exec.advance_to(tk(k.min(TICKS)), &mut [&mut memory as &mut dyn Observer]).expect("advance") {
                    Advance::Paused(t) => assert_eq!(t, tk(k.min(TICKS))),
                    Advance::Ended { time, terminated_by } => break (time, terminated_by),
                }
            };
            assert_eq!(end, (0.3, None));
            let summary = exec.finish(Ok(()), &mut [&mut memory as &mut dyn Observer]).expect("finish");
            assert_eq!(summary.rows, TICKS + 1);
            assert_eq!(memory.times, expected.times, "{algorithm:?}, pieces of {piece}");
            assert_eq!(memory.rows, expected.rows, "{algorithm:?}, pieces of {piece}");
        }
    }
}

#[test]
fn a_loop_closed_by_the_caller_between_pieces_equals_the_connection() {
    // The controller's input is left unconnected; at each of its sample instants the caller
    // reads the plant's output and writes it into the controller, as the connection would.
    let expected = whole(Algorithm::Default);
    let mut memory = MemoryObserver::default();
    let mut exec = build(Algorithm::Default, true);
    let y = exec.variable("plant.y").expect("y");
    let x = exec.variable("ctrl.x").expect("x");
    exec.start(&mut [&mut memory as &mut dyn Observer]).expect("start");
    let mut value = [0.0];
    for k in (0..=TICKS).step_by(3) {
        let paused = exec.advance_to(tk(k), &mut [&mut memory as &mut dyn Observer]).expect("advance");
        assert_eq!(paused, Advance::Paused(tk(k)));
        exec.get_f64(&y, &mut value).expect("get");
        exec.set_f64(&x, &value).expect("set");
    }
    // Paused at the stop time; once more does its tick and ends the run.
    let end = exec.advance_to(tk(TICKS), &mut [&mut memory as &mut dyn Observer]).expect("advance");
    assert_eq!(end, Advance::Ended { time: 0.3, terminated_by: None });
    assert_eq!(memory.rows, expected.rows);
    assert_ne!(expected.rows[4][0], expected.rows[0][0], "the loop acts");
}

#[test]
fn only_unconnected_inputs_and_tunable_parameters_are_written() {
    let mut exec = build(Algorithm::Default, false);
    let mut none: [&mut dyn Observer; 0] = [];
    exec.start(&mut none).expect("start");
    let connected = exec.variable("ctrl.x").expect("x");
    let e = exec.set_f64(&connected, &[1.0]).expect_err("connected input");
    assert_eq!(e.kind(), ErrorKind::Usage);
    assert!(e.to_string().contains("input 'x' of instance 'ctrl' is fed by a connection"), "{e}");
    let out = exec.variable("plant.y").expect("y");
    let e = exec.set_f64(&out, &[1.0]).expect_err("output");
    assert!(e.to_string().contains("'plant.y' is a continuous output variable"), "{e}");
    assert!(exec.variable("plant.nothing").expect_err("unknown").to_string().contains("unknown variable 'nothing'"));
    assert!(exec.variable("nobody.y").expect_err("unknown").to_string().contains("unknown instance 'nobody'"));
}

#[test]
fn advancing_backwards_or_off_the_grid_is_refused_and_past_the_stop_ends() {
    let mut exec = build(Algorithm::Default, false);
    let mut none: [&mut dyn Observer; 0] = [];
    let e = exec.advance_to(0.1, &mut none).expect_err("not started");
    assert!(e.to_string().contains("has not started"), "{e}");
    exec.start(&mut none).expect("start");
    assert_eq!(exec.advance_to(0.1, &mut none).expect("advance"), Advance::Paused(0.1));
    let e = exec.advance_to(0.05, &mut none).expect_err("backwards");
    assert!(e.to_string().contains("cannot advance to t = 0.05: the run is already at t = 0.1"), "{e}");
    let e = exec.advance_to(0.105, &mut none).expect_err("off the grid");
    assert!(e.to_string().contains("not a whole number of base steps"), "{e}");
    assert_eq!(exec.time(), 0.1, "a refused advance leaves the run where it was");
    assert_eq!(exec.advance_to(100.0, &mut none).expect("to the stop"), Advance::Paused(0.3));
    let end = exec.advance_to(100.0, &mut none).expect("to the end");
    assert_eq!(end, Advance::Ended { time: 0.3, terminated_by: None });
    assert_eq!(exec.advance_to(100.0, &mut none).expect("again"), end);
}
