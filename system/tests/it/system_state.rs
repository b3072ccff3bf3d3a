//! Saving and restoring the state of a whole run (`Execution::save_state`, `restore_state`,
//! `state_to_bytes`, `state_from_bytes`, `run_with_states`) with third-party FMUs that
//! support it: a run restored at T and continued equals the uninterrupted run bit for bit
//! from T on, in the same run and in a fresh one built from the same system.

use quadfmi_master::{Execution, MemoryObserver, Observer, StatePoints};
use quadfmi_system::{BuildOptions, System};

use crate::util::{fmu, patched_fmu, system_file, SystemFile};

/// The Reference FMUs, each on its own at its own rate: the FMI 3.0 bouncing ball (state
/// events inside its steps), the FMI 3.0 Van der Pol oscillator and the FMI 2.0 Dahlquist
/// test equation.
const SYSTEM: &str = r#"
[master]
stop = 2.0
base_step = 1e-3
record_interval = 2e-3

[instances.ball]
fmu = "{fmus}/fmi3-reference/BouncingBall.fmu"
period = 5e-3

[instances.oscillator]
fmu = "{fmus}/fmi3-reference/VanDerPol.fmu"
period = 1e-2

[instances.decay]
fmu = "{fmus}/fmi2-reference/Dahlquist.fmu"
period = 2e-3
"#;

/// The OSP quarter truck: two coupled FMI 2.0 FMUs (Jacobi: they form an algebraic loop).
/// They save and restore their state in memory; their serialized state holds pointers (it
/// cannot be loaded once the instance that wrote it is gone), so it is not used here.
const TRUCK: &str = r#"
connections = [
  ["chassis.velocity", "wheel.in_vel"],
  ["wheel.out_spring_damper_f", "chassis.force"],
]

[master]
stop = 2.0
base_step = 1e-3
record_interval = 2e-3
algorithm = "jacobi"

[instances.chassis]
fmu = "{fmus}/fmi2-quarter-truck/Chassis.fmu"
period = 1e-3
start = { mass = 400.0, solverType = "Euler", timeStep = 1e-4 }

[instances.wheel]
fmu = "{fmus}/fmi2-quarter-truck/Wheel.fmu"
period = 1e-3
start = { mass = 40.0, solverType = "Euler", timeStep = 1e-4 }

[instances.ball]
fmu = "{fmus}/fmi3-reference/BouncingBall.fmu"
period = 5e-3
"#;

fn build(file: &SystemFile) -> Execution {
    System::load(&file.path).expect("load").instantiate(&BuildOptions::default()).expect("build")
}

fn uninterrupted(file: &SystemFile) -> MemoryObserver {
    let mut memory = MemoryObserver::default();
    build(file).run(&mut [&mut memory as &mut dyn Observer]).expect("run");
    memory
}

/// The rows of `whole` from time `t` on.
fn from_time(whole: &MemoryObserver, t: f64) -> (Vec<f64>, Vec<Vec<f64>>) {
    let first = whole.times.iter().position(|&x| x >= t).expect("rows after t");
    (whole.times[first..].to_vec(), whole.rows[first..].to_vec())
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter().map(|r| r.iter().map(|x| x.to_bits()).collect()).collect()
}

#[test]
fn a_run_restored_from_bytes_in_a_fresh_run_continues_bit_for_bit() {
    let file = system_file(SYSTEM);
    let whole = uninterrupted(&file);
    // The ball has bounced by then, the oscillator is on its way: nothing is at its start value.
    let t = 0.7;
    let mut saved = Vec::new();
    let mut first = MemoryObserver::default();
    let mut keep = |bytes: &[u8]| {
        saved = bytes.to_vec();
        Ok(())
    };
    build(&file)
        .run_with_states(
            &mut [&mut first as &mut dyn Observer],
            StatePoints { from: None, save_at: Some((t, &mut keep)) },
        )
        .expect("run saving");
    // Saving changes nothing of the run itself.
    assert_eq!(bits(&first.rows), bits(&whole.rows));
    assert!(saved.len() > 100, "{} bytes", saved.len());

    let mut resumed = MemoryObserver::default();
    build(&file)
        .run_with_states(&mut [&mut resumed as &mut dyn Observer], StatePoints { from: Some(&saved), save_at: None })
        .expect("run from the state");
    let (times, rows) = from_time(&whole, t);
    assert_eq!(resumed.times, times, "the resumed run records from t = {t} on");
    assert_eq!(bits(&resumed.rows), bits(&rows));
    let h = whole.series("ball.h").expect("h");
    assert!(h.iter().any(|&x| x < 0.5) && h[0] == 1.0, "the ball has fallen and bounced");
}

#[test]
fn a_run_goes_back_to_a_state_saved_in_memory_and_repeats_itself() {
    let file = system_file(TRUCK);
    let mut exec = build(&file);
    let mut memory = MemoryObserver::default();
    exec.start(&mut [&mut memory as &mut dyn Observer]).expect("start");
    exec.advance_to(0.5, &mut [&mut memory as &mut dyn Observer]).expect("to 0.5");
    let state = exec.save_state().expect("save");
    assert_eq!((state.time(), state.rows()), (0.5, memory.times.len() as u64));
    exec.advance_to(1.2, &mut [&mut memory as &mut dyn Observer]).expect("to 1.2");
    let first_pass = memory.rows[state.rows() as usize..].to_vec();
    // Back to 0.5, twice: the same rows each time.
    for _ in 0..2 {
        exec.restore_state(&state).expect("restore");
        assert_eq!(exec.time(), 0.5);
        let mut again = MemoryObserver::default();
        exec.advance_to(1.2, &mut [&mut again as &mut dyn Observer]).expect("again to 1.2");
        assert_eq!(bits(&again.rows), bits(&first_pass));
    }
    exec.release_state(state).expect("release");
    exec.finish(Ok(()), &mut [&mut memory as &mut dyn Observer]).expect("finish");
}

#[test]
fn a_unit_that_cannot_save_its_state_is_named() {
    let dir = quadfmi_fmi_import::temp_dir::TempDir::new("quadfmi-state").expect("dir");
    let no_state = patched_fmu(&fmu("fmi3-reference/BouncingBall.fmu"), dir.path(), "NoState", |md| {
        md.replace("canGetAndSetFMUState=\"true\"", "canGetAndSetFMUState=\"false\"")
    });
    let text = TRUCK.replace("{fmus}/fmi3-reference/BouncingBall.fmu", &no_state.to_string_lossy());
    let file = system_file(&text);
    let mut exec = build(&file);
    let mut memory = MemoryObserver::default();
    exec.start(&mut [&mut memory as &mut dyn Observer]).expect("start");
    exec.advance_to(0.1, &mut [&mut memory as &mut dyn Observer]).expect("advance");
    let e = exec.save_state().expect_err("the ball cannot save its state").to_string();
    assert!(e.contains("'ball'") && e.contains("canGetAndSetFMUState"), "{e}");
    // The others' states were released and the run goes on.
    exec.advance_to(0.2, &mut [&mut memory as &mut dyn Observer]).expect("the run goes on");
}

#[test]
fn bytes_of_another_system_or_broken_bytes_are_refused_with_what_differs() {
    let file = system_file(SYSTEM);
    let mut saved = Vec::new();
    let mut keep = |bytes: &[u8]| {
        saved = bytes.to_vec();
        Ok(())
    };
    let mut memory = MemoryObserver::default();
    build(&file)
        .run_with_states(
            &mut [&mut memory as &mut dyn Observer],
            StatePoints { from: None, save_at: Some((0.3, &mut keep)) },
        )
        .expect("run");
    let refused = |text: &str, bytes: &[u8]| {
        let other = system_file(text);
        let mut m = MemoryObserver::default();
        build(&other)
            .run_with_states(&mut [&mut m as &mut dyn Observer], StatePoints { from: Some(bytes), save_at: None })
            .expect_err("refused")
            .to_string()
    };
    let e = refused(&SYSTEM.replace("[instances.ball]", "[instances.bouncer]"), &saved);
    assert!(e.contains("another system") && e.contains("'ball' there, 'bouncer' here"), "{e}");
    let e = refused(&SYSTEM.replace("stop = 2.0", "stop = 3.0"), &saved);
    assert!(e.contains("stop time differs"), "{e}");
    let e = refused(&SYSTEM.replace("record_interval = 2e-3", "record_interval = 4e-3"), &saved);
    assert!(e.contains("record interval differs"), "{e}");
    let e = refused(SYSTEM, &saved[..saved.len() / 2]);
    assert!(e.contains("corrupt") || e.contains("truncated"), "{e}");
    let e = refused(SYSTEM, b"not a state");
    assert!(e.contains("not a saved system state"), "{e}");
    let mut later = saved.clone();
    later[8] = 9;
    let e = refused(SYSTEM, &later);
    assert!(e.contains("format version 9"), "{e}");
}
