//! The threads a run of independent parts steps on: the same ones for the whole run, paused
//! or not, and none left running once the run has ended, failed or panicked, while the
//! execution itself is still there. Each unit notes the thread (Linux thread id) of every
//! step; a thread is running while `/proc/self/task/<id>` exists.

#![cfg(target_os = "linux")]

use std::collections::BTreeSet;
use std::panic::{self, AssertUnwindSafe};
use std::sync::{Arc, Mutex};

use quadfmi_fmi_import::{Error, ErrorKind};
use quadfmi_master::{Advance, Algorithm, Execution, ExecutionBuilder, MemoryObserver, Observer, Timing};

use crate::mock_slave::{output, MockSlave};

const H: f64 = 0.001;
const TICKS: u64 = 1000;
const UNITS: usize = 32;
const THREADS: usize = 4;

/// The Linux id of the calling thread.
fn thread_id() -> u64 {
    let link = std::fs::read_link("/proc/thread-self").expect("/proc/thread-self");
    link.file_name().and_then(|n| n.to_str()).and_then(|n| n.parse().ok()).expect("a thread id")
}

fn running(id: u64) -> bool {
    std::path::Path::new(&format!("/proc/self/task/{id}")).exists()
}

/// What goes wrong in unit `unit` at time `at`.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Fault {
    None,
    Error { unit: usize, at: f64 },
    Panic { unit: usize, at: f64 },
}

type Seen = Arc<Mutex<BTreeSet<u64>>>;

/// `UNITS` unconnected units (each a part of its own, `x' = -c x`), stepped on `THREADS`
/// threads, noting theirs in `seen`.
fn parts(fault: Fault, seen: &Seen) -> Execution {
    let timing =
        Timing { start: 0.0, stop: TICKS as f64 * H, base_step: H, record_interval: Some(10.0 * H), tolerance: None };
    let mut b = ExecutionBuilder::new(timing, Algorithm::Default).expect("builder");
    for i in 0..UNITS {
        let seen = Arc::clone(seen);
        let c = 1.0 + 0.01 * i as f64;
        let step = Box::new(move |t: f64, h: f64, v: &mut [f64]| {
            seen.lock().expect("lock").insert(thread_id());
            match fault {
                Fault::Error { unit, at } if unit == i && t >= at - 1e-12 => {
                    return Err(Error::new(ErrorKind::Fmu, "the part diverged"));
                }
                Fault::Panic { unit, at } if unit == i && t >= at - 1e-12 => panic!("part {i} broke at t = {t}"),
                _ => {}
            }
            v[0] -= h * c * v[0];
            Ok(())
        });
        let unit = MockSlave::new(&format!("part{i}"), &[output("x", &[])], step, Box::new(|_| {})).without_call_log();
        b.add_slave(Box::new(unit), H).expect("unit");
        b.record(&format!("part{i}.x")).expect("record");
    }
    b.set_threads(THREADS);
    b.build().expect("build")
}

/// The worker threads among `seen` (not this one) that are still running.
fn left_running(seen: &Seen) -> Vec<u64> {
    let me = thread_id();
    seen.lock().expect("lock").iter().copied().filter(|&id| id != me && running(id)).collect()
}

#[test]
fn a_run_paused_many_times_steps_on_the_same_threads_throughout() {
    let seen = Seen::default();
    let mut exec = parts(Fault::None, &seen);
    let mut memory = MemoryObserver::default();
    let mut observers: [&mut dyn Observer; 1] = [&mut memory];
    exec.start(&mut observers).expect("start");
    // Ten pauses, each a stretch or more of every part.
    for p in 1..=10 {
        let t = p as f64 * 100.0 * H;
        let reached = exec.advance_to(t, &mut observers).expect("advance");
        assert!(matches!(reached, Advance::Paused(_) | Advance::Ended { .. }), "{reached:?}");
        // Between stretches the workers are parked, not ended.
        assert!(!left_running(&seen).is_empty(), "pause {p}");
    }
    exec.advance_to(TICKS as f64 * H, &mut observers).expect("end");
    let ids = seen.lock().expect("lock").clone();
    // Eleven calls, at least as many stretches: never more threads than the run's.
    assert!(ids.len() <= THREADS && ids.len() >= 2, "{ids:?}");
    // Ended: the workers are gone, though the execution is not.
    assert_eq!(left_running(&seen), Vec::<u64>::new());
    exec.finish(Ok(()), &mut []).expect("finish");
}

#[test]
fn an_error_in_a_part_ends_every_worker_and_keeps_the_rows_before_it() {
    let seen = Seen::default();
    let mut exec = parts(Fault::Error { unit: 21, at: 0.5 }, &seen);
    let mut memory = MemoryObserver::default();
    let error = {
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        exec.start(&mut observers).expect("start");
        exec.advance_to(TICKS as f64 * H, &mut observers).expect_err("the part fails")
    };
    assert!(error.to_string().contains("instance 'part21' at t = 0.5"), "{error}");
    // Rows 0, 0.01, ..., 0.5 (the row at 0.5 is recorded before the steps).
    assert_eq!(memory.times.len(), 51);
    assert_eq!(memory.times.last(), Some(&0.5));
    assert!(seen.lock().expect("lock").len() >= 2);
    assert_eq!(left_running(&seen), Vec::<u64>::new());
    drop(exec);
}

#[test]
fn a_panic_in_a_part_reaches_the_caller_after_every_worker_has_ended() {
    let seen = Seen::default();
    let mut exec = parts(Fault::Panic { unit: 13, at: 0.5 }, &seen);
    let mut memory = MemoryObserver::default();
    let caught = {
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        exec.start(&mut observers).expect("start");
        panic::catch_unwind(AssertUnwindSafe(|| exec.advance_to(TICKS as f64 * H, &mut observers)))
    };
    let payload = caught.expect_err("the panic reaches the caller");
    let message = payload.downcast_ref::<String>().cloned().unwrap_or_default();
    assert!(message.starts_with("part 13 broke at t = 0.5"), "{message}");
    // The rows of the stretches before the panicking one were pushed, in order.
    assert!(!memory.times.is_empty() && memory.times.len() < 51);
    assert!(memory.times.windows(2).all(|w| w[0] < w[1]));
    assert!(seen.lock().expect("lock").len() >= 2);
    assert_eq!(left_running(&seen), Vec::<u64>::new());
    // The run cannot go on, and says so.
    let mut observers: [&mut dyn Observer; 0] = [];
    assert!(exec.advance_to(TICKS as f64 * H, &mut observers).is_err());
}
