//! Failure is a result: a case whose FMU segfaults is a failed row naming the call, one that
//! hangs past the time limit is a timeout row, and the others are done.

mod common;

use std::sync::Mutex;

use common::{misbehaving_fmu, serve_if_worker, worker_command, Scratch};
use quadfmi_study::{CaseOptions, Status, Study, Workers};

#[test]
fn worker_role() {
    serve_if_worker();
}

#[test]
fn a_segfaulting_case_fails_alone_and_a_hanging_one_times_out() {
    let dir = Scratch::new("failures");
    let fmu = misbehaving_fmu(&dir.0);
    dir.write(
        "system.toml",
        &format!(
            "record = [\"bad.y\"]\n[master]\nstop = 2.0\n[instances.bad]\nfmu = \"{}\"\nperiod = 0.1\n",
            fmu.display()
        ),
    );
    // mode 1 dereferences a bad pointer at t = 1 s, mode 4 never returns from that step.
    let path = dir.write(
        "study.toml",
        "system = \"system.toml\"\n[factors]\nbad.mode = [0, 1, 0, 4, 0]\n[metrics]\ny_end = { final = \"bad.y\" }\n",
    );
    let study = Study::load(&path).unwrap();
    std::env::set_var("STUDY_TEST_TIMEOUT", "1.5");
    let command = worker_command(&path, "worker_role");
    let rows = Mutex::new(Vec::new());
    let options = CaseOptions { timeout: Some(std::time::Duration::from_secs_f64(1.5)), series_dir: None };
    let signal = study
        .run_cases(0..5, &Workers::Processes { workers: 2, command: &command }, &options, &|r| {
            rows.lock().unwrap().push(r)
        })
        .unwrap();
    assert_eq!(signal, None);
    let mut rows = rows.into_inner().unwrap();
    rows.sort_by_key(|r| r.case);
    let statuses: Vec<Status> = rows.iter().map(|r| r.status).collect();
    assert_eq!(statuses, [Status::Ok, Status::Failed, Status::Ok, Status::Timeout, Status::Ok]);
    assert_eq!(
        rows[1].message,
        "instance 'bad' in fmi2DoStep at t = 0.9: the process crashed (signal 11, SIGSEGV, invalid memory access)"
    );
    assert!(rows[3].message.contains("within 1.5 s"), "{}", rows[3].message);
    // The misbehaving FMU's output is the time: y(2 s) = 2 in the cases that ran through.
    for r in [&rows[0], &rows[2], &rows[4]] {
        assert_eq!(r.metrics, vec![2.0]);
    }
    assert_eq!(
        rows[1].parameters,
        vec![quadfmi_fmi_import::variables::Value::Int(1)],
        "a failed row keeps its parameters"
    );
}

#[test]
fn a_time_limit_stops_a_case_in_a_thread_between_two_rows() {
    let dir = Scratch::new("thread-timeout");
    let fmu = common::shared_fmu("fmi3-reference/Dahlquist.fmu");
    // 10^7 steps of 0.1 s: far more than 0.2 s of computing.
    dir.write(
        "system.toml",
        &format!("[master]\nstop = 1e6\n[instances.a]\nfmu = \"{}\"\nperiod = 0.1\n", fmu.display()),
    );
    let path = dir.write("study.toml", "system = \"system.toml\"\n[factors]\na.k = [1.0, 2.0]\n");
    let study = Study::load(&path).unwrap();
    let rows = Mutex::new(Vec::new());
    let options = CaseOptions { timeout: Some(std::time::Duration::from_millis(200)), series_dir: None };
    let started = std::time::Instant::now();
    study.run_cases(0..2, &Workers::Threads(2), &options, &|r| rows.lock().unwrap().push(r)).unwrap();
    assert!(started.elapsed().as_secs_f64() < 5.0);
    for r in rows.into_inner().unwrap() {
        assert_eq!(r.status, Status::Timeout, "{}", r.message);
        assert!(r.message.starts_with("the case did not finish within 0.2 s (stopped at t = "), "{}", r.message);
        assert!(r.wall_time.unwrap() >= 0.2);
    }
}

#[test]
fn a_case_whose_value_leaves_a_limit_of_its_system_is_a_limit_row() {
    let dir = Scratch::new("limit");
    let fmu = common::shared_fmu("fmi3-reference/Dahlquist.fmu");
    // Explicit Euler with h = 0.1 on x' = -k x, x(0) = 1: with k = -5, x = 1.5^n passes 10 at
    // n = 6 (11.390625); with k = 1 it decays.
    dir.write(
        "system.toml",
        &format!(
            "record = [\"a.x\"]\n[limits]\n\"a.x\" = 10\n[master]\nstop = 1.0\n[instances.a]\nfmu = \"{}\"\nperiod = 0.1\n",
            fmu.display()
        ),
    );
    let path = dir.write(
        "study.toml",
        "system = \"system.toml\"\n[factors]\na.k = [1.0, -5.0]\n[metrics]\nx_end = { final = \"a.x\" }\n",
    );
    let study = Study::load(&path).unwrap();
    let rows = Mutex::new(Vec::new());
    let options = CaseOptions { timeout: None, series_dir: None };
    study.run_cases(0..2, &Workers::Threads(2), &options, &|r| rows.lock().unwrap().push(r)).unwrap();
    let mut rows = rows.into_inner().unwrap();
    rows.sort_by_key(|r| r.case);
    assert_eq!((rows[0].status, rows[1].status), (Status::Ok, Status::Limit), "{}", rows[1].message);
    let x_end = (0..10).fold(1.0f64, |x, _| x + 0.1 * -x);
    assert_eq!(rows[0].metrics, vec![x_end]);
    assert_eq!(
        rows[1].message,
        "instance 'a' at t = 0.6: 'a.x' = 11.390625 left its limit [-10.0, 10.0]; the run stops at this row"
    );
}
