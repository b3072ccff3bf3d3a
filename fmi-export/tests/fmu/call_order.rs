//! Call-order violations, table-driven: every listed function is called in every reachable
//! state of a fresh instance; the expected outcome per state is written from the standard's
//! state tables (FMI 2.0 section 4.2.4, FMI 3.0 section 4.3), independently of the layer.

use std::ffi::c_void;

use quadfmi_fmi_export::fmi2::{Fmi2Status, FMI2_FALSE, FMI2_LAST_SUCCESSFUL_TIME, FMI2_TRUE};
use quadfmi_fmi_export::fmi3::Fmi3Status;

use crate::drive::{fmi2_new, fmi2_start, fmi3_new, fmi3_start, fmi3_step, refs2, refs3};
use crate::importer::Log;
use crate::*;

#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Instantiated,
    Initialization,
    Step,
    Terminated,
    Error,
}
use S::*;

const STATES: [S; 5] = [Instantiated, Initialization, Step, Terminated, Error];

/// A named call and the states in which the standard allows it.
type Row<Status> = (&'static str, Box<dyn Fn(*mut c_void) -> Status>, &'static [S]);

fn fmi2_into(state: S, log: &Log) -> *mut c_void {
    let c = fmi2_new(log);
    unsafe {
        match state {
            Instantiated => {}
            Initialization => {
                assert_eq!(fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 1.0), Fmi2Status::Ok);
                assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
            }
            Step => fmi2_start(c),
            Terminated => {
                fmi2_start(c);
                assert_eq!(fmi2Terminate(c), Fmi2Status::Ok);
            }
            Error => {
                fmi2_start(c);
                // A wrong communication point is an Error, which leaves the error state.
                assert_eq!(fmi2DoStep(c, 0.5, 0.1, FMI2_TRUE), Fmi2Status::Error);
            }
        }
    }
    log.clear();
    c
}

#[test]
fn fmi2_state_table() {
    let refs = refs2();
    let (x, u) = (refs["x"], refs["u"]);
    let calls: Vec<Row<Fmi2Status>> = vec![
        (
            "fmi2SetupExperiment",
            Box::new(|c| unsafe { fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0) }),
            &[Instantiated],
        ),
        ("fmi2EnterInitializationMode", Box::new(|c| unsafe { fmi2EnterInitializationMode(c) }), &[Instantiated]),
        ("fmi2ExitInitializationMode", Box::new(|c| unsafe { fmi2ExitInitializationMode(c) }), &[Initialization]),
        ("fmi2DoStep", Box::new(|c| unsafe { fmi2DoStep(c, 0.0, 0.1, FMI2_TRUE) }), &[Step]),
        ("fmi2Terminate", Box::new(|c| unsafe { fmi2Terminate(c) }), &[Step]),
        (
            "fmi2GetReal",
            Box::new(move |c| unsafe { fmi2GetReal(c, &x, 1, &mut 0.0) }),
            &[Initialization, Step, Terminated, Error],
        ),
        (
            "fmi2SetReal",
            Box::new(move |c| unsafe { fmi2SetReal(c, &u, 1, &0.25) }),
            &[Instantiated, Initialization, Step],
        ),
        (
            "fmi2GetRealStatus",
            Box::new(|c| unsafe { fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut 0.0) }),
            &[Step, Terminated],
        ),
        ("fmi2CancelStep", Box::new(|c| unsafe { fmi2CancelStep(c) }), &[]),
        ("fmi2Reset", Box::new(|c| unsafe { fmi2Reset(c) }), &[Instantiated, Initialization, Step, Terminated, Error]),
    ];
    let log = Log::new();
    for (name, call, allowed) in &calls {
        for state in STATES {
            let c = fmi2_into(state, &log);
            let status = call(c);
            if allowed.contains(&state) {
                assert_eq!(status, Fmi2Status::Ok, "{name} in {state:?}: {:?}", log.entries());
            } else {
                assert_eq!(status, Fmi2Status::Error, "{name} in {state:?}");
                assert!(log.has(&[name]), "{name} in {state:?} logged nothing: {:?}", log.entries());
                // Error is sticky: no more progress, but outputs stay readable.
                assert_eq!(unsafe { fmi2DoStep(c, 0.0, 0.1, FMI2_TRUE) }, Fmi2Status::Error);
                assert_eq!(unsafe { fmi2GetReal(c, &x, 1, &mut 0.0) }, Fmi2Status::Ok);
            }
            unsafe { fmi2FreeInstance(c) };
        }
    }
}

fn fmi3_into(state: S, log: &Log) -> *mut c_void {
    let instance = fmi3_new(log);
    unsafe {
        match state {
            Instantiated => {}
            Initialization => {
                assert_eq!(fmi3EnterInitializationMode(instance, false, 0.0, 0.0, true, 1.0), Fmi3Status::Ok);
            }
            Step => fmi3_start(instance),
            Terminated => {
                fmi3_start(instance);
                assert_eq!(fmi3Terminate(instance), Fmi3Status::Ok);
            }
            Error => {
                fmi3_start(instance);
                assert_eq!(fmi3_step(instance, 0.0, -1.0).0, Fmi3Status::Error);
            }
        }
    }
    log.clear();
    instance
}

#[test]
fn fmi3_state_table() {
    let refs = refs3();
    let (x, u) = (refs["x"], refs["u"]);
    let calls: Vec<Row<Fmi3Status>> = vec![
        (
            "fmi3EnterInitializationMode",
            Box::new(|i| unsafe { fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0) }),
            &[Instantiated],
        ),
        ("fmi3ExitInitializationMode", Box::new(|i| unsafe { fmi3ExitInitializationMode(i) }), &[Initialization]),
        ("fmi3DoStep", Box::new(|i| fmi3_step(i, 0.0, 0.1).0), &[Step]),
        ("fmi3Terminate", Box::new(|i| unsafe { fmi3Terminate(i) }), &[Step]),
        (
            "fmi3GetFloat64",
            Box::new(move |i| unsafe { fmi3GetFloat64(i, &x, 1, &mut 0.0, 1) }),
            &[Initialization, Step, Terminated],
        ),
        (
            "fmi3SetFloat64",
            Box::new(move |i| unsafe { fmi3SetFloat64(i, &u, 1, &0.25, 1) }),
            &[Instantiated, Initialization, Step],
        ),
        ("fmi3EnterStepMode", Box::new(|i| unsafe { fmi3EnterStepMode(i) }), &[]),
        ("fmi3EnterEventMode", Box::new(|i| unsafe { fmi3EnterEventMode(i) }), &[]),
        ("fmi3EnterConfigurationMode", Box::new(|i| unsafe { fmi3EnterConfigurationMode(i) }), &[]),
        ("fmi3Reset", Box::new(|i| unsafe { fmi3Reset(i) }), &[Instantiated, Initialization, Step, Terminated, Error]),
    ];
    let log = Log::new();
    for (name, call, allowed) in &calls {
        for state in STATES {
            let instance = fmi3_into(state, &log);
            let status = call(instance);
            if allowed.contains(&state) {
                assert_eq!(status, Fmi3Status::Ok, "{name} in {state:?}: {:?}", log.entries());
            } else {
                assert_eq!(status, Fmi3Status::Error, "{name} in {state:?}");
                assert!(log.has(&[name]), "{name} in {state:?} logged nothing: {:?}", log.entries());
                assert_eq!(fmi3_step(instance, 0.0, 0.1).0, Fmi3Status::Error);
            }
            unsafe { fmi3FreeInstance(instance) };
        }
    }
}

#[test]
fn reset_returns_to_start_values() {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    unsafe {
        assert_eq!(fmi2SetReal(c, &refs["x0"], 1, &5.0), Fmi2Status::Ok);
        fmi2_start(c);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, FMI2_TRUE), Fmi2Status::Ok);
        assert_eq!(fmi2Reset(c), Fmi2Status::Ok);
        // Back in Instantiated: the start values of the table apply again.
        fmi2_start(c);
        assert_eq!(crate::drive::fmi2_real(c, refs["x"]), 1.0);
        assert_eq!(crate::drive::fmi2_real(c, refs["time"]), 0.0);
        fmi2FreeInstance(c);
    }
}
