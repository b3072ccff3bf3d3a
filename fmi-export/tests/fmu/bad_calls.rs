//! Misuse an importer might commit: each gives an error status and (where an instance exists)
//! a message naming the problem, never a crash, and leaves the model as it was.

use std::ffi::{c_char, c_void};
use std::ptr::{null, null_mut};

use quadfmi_fmi_export::fmi2::{Fmi2Status, FMI2_CO_SIMULATION, FMI2_FALSE, FMI2_TRUE};
use quadfmi_fmi_export::fmi3::Fmi3Status;

use crate::drive::{
    fmi2_new, fmi2_new_with, fmi2_real, fmi2_start, fmi3_new, fmi3_new_with, fmi3_reals, fmi3_start, fmi3_step, refs2,
    refs3,
};
use crate::importer::{cstr, fmi2_callbacks, fmi3_logger, Log, NULL_ENV_LOG};
use crate::model::TOKEN;
use crate::*;

#[test]
fn null_and_foreign_instances_are_refused() {
    let vr = [1u32];
    let mut value = [0.0];
    // Zeroed memory is no instance; an FMI 3.0 instance is no FMI 2.0 one and vice versa.
    let mut garbage = vec![0u64; 1024];
    let garbage = garbage.as_mut_ptr().cast::<c_void>();
    let log = Log::new();
    let fmi3 = fmi3_new(&log);
    let fmi2 = fmi2_new(&log);
    unsafe {
        for c in [null_mut(), garbage, fmi3] {
            assert_eq!(fmi2GetReal(c, vr.as_ptr(), 1, value.as_mut_ptr()), Fmi2Status::Error);
            assert_eq!(fmi2DoStep(c, 0.0, 0.1, FMI2_TRUE), Fmi2Status::Error);
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Error);
            assert_eq!(fmi2Terminate(c), Fmi2Status::Error);
            fmi2FreeInstance(c); // ignored
        }
        for i in [null_mut(), garbage, fmi2] {
            assert_eq!(fmi3GetFloat64(i, vr.as_ptr(), 1, value.as_mut_ptr(), 1), Fmi3Status::Error);
            assert_eq!(fmi3_step(i, 0.0, 0.1).0, Fmi3Status::Error);
            assert_eq!(fmi3SetTime(i, 1.0), Fmi3Status::Error);
            fmi3FreeInstance(i); // ignored
        }
        // Both real instances survived the foreign frees.
        fmi2_start(fmi2);
        fmi3_start(fmi3);
        fmi2FreeInstance(fmi2);
        fmi3FreeInstance(fmi3);
    }
}

#[test]
fn a_freed_instance_is_never_read_again() {
    let vr = [1u32];
    let mut value = [0.0];
    let log = Log::new();
    let fmi2 = fmi2_new(&log);
    let fmi3 = fmi3_new(&log);
    unsafe {
        fmi2FreeInstance(fmi2);
        fmi3FreeInstance(fmi3);
        log.clear();
        // A second free and any call on a freed pointer touch no memory: they are refused by
        // name, through the logger the instance had.
        fmi2FreeInstance(fmi2);
        assert!(log.has(&["fmi2FreeInstance", "already freed"]), "{:?}", log.entries());
        assert_eq!(fmi2GetReal(fmi2, vr.as_ptr(), 1, value.as_mut_ptr()), Fmi2Status::Error);
        assert!(log.has(&["fmi2GetReal", "already freed"]), "{:?}", log.entries());
        fmi3FreeInstance(fmi3);
        assert!(log.has(&["fmi3FreeInstance", "already freed"]), "{:?}", log.entries());
        assert_eq!(fmi3GetFloat64(fmi3, vr.as_ptr(), 1, value.as_mut_ptr(), 1), Fmi3Status::Error);
        assert!(log.has(&["fmi3GetFloat64", "already freed"]), "{:?}", log.entries());
    }
}

#[test]
fn null_arrays_with_elements_are_refused() {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    fmi2_start(c);
    unsafe {
        // n = 0 with null arrays is a legal no-op.
        assert_eq!(fmi2GetReal(c, null(), 0, null_mut()), Fmi2Status::Ok);
        assert_eq!(fmi2GetReal(c, null(), 1, &mut 0.0), Fmi2Status::Error);
        assert!(log.has(&["fmi2GetReal", "vr[]", "null"]), "{:?}", log.entries());
        fmi2FreeInstance(c);
        let c = fmi2_new(&log);
        fmi2_start(c);
        assert_eq!(fmi2GetReal(c, &refs["x"], 1, null_mut()), Fmi2Status::Error);
        assert!(log.has(&["fmi2GetReal", "value[]", "null"]), "{:?}", log.entries());
        fmi2FreeInstance(c);
    }
    let refs = refs3();
    let i = fmi3_new(&log);
    unsafe {
        assert_eq!(fmi3SetFloat64(i, &refs["u"], 1, null(), 1), Fmi3Status::Error);
        assert!(log.has(&["fmi3SetFloat64", "values[]", "null"]), "{:?}", log.entries());
        fmi3FreeInstance(i);
    }
}

#[test]
fn unknown_value_references_are_named() {
    let log = Log::new();
    let c = fmi2_new(&log);
    fmi2_start(c);
    let vrs = [1u32, 4711];
    let mut values = [0.0; 2];
    unsafe {
        assert_eq!(fmi2GetReal(c, vrs.as_ptr(), 2, values.as_mut_ptr()), Fmi2Status::Error);
        fmi2FreeInstance(c);
    }
    assert!(log.has(&["fmi2GetReal", "unknown value reference 4711"]), "{:?}", log.entries());
    let i = fmi3_new(&log);
    unsafe {
        assert_eq!(fmi3SetFloat64(i, &4711, 1, &1.0, 1), Fmi3Status::Error);
        fmi3FreeInstance(i);
    }
    assert!(log.has(&["fmi3SetFloat64", "unknown value reference 4711"]), "{:?}", log.entries());
}

#[test]
fn wrong_types_are_refused() {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    fmi2_start(c);
    unsafe {
        assert_eq!(fmi2GetReal(c, &refs["steps"], 1, &mut 0.0), Fmi2Status::Error);
        fmi2FreeInstance(c);
    }
    assert!(log.has(&["'steps'", "Integer, not Real"]), "{:?}", log.entries());
    let refs = refs3();
    let i = fmi3_new(&log);
    fmi3_start(i);
    unsafe {
        let mut n = 0i32;
        assert_eq!(fmi3GetInt32(i, &refs["x"], 1, &mut n, 1), Fmi3Status::Error);
        assert!(log.has(&["'x'", "Float64, not Int32"]), "{:?}", log.entries());
        fmi3FreeInstance(i);
        let i = fmi3_new(&log);
        fmi3_start(i);
        let mut f = 0.0f32;
        assert_eq!(fmi3GetFloat32(i, null(), 0, &mut f, 0), Fmi3Status::Ok);
        assert_eq!(fmi3GetFloat32(i, &refs["x"], 1, &mut f, 1), Fmi3Status::Error);
        assert!(log.has(&["fmi3GetFloat32", "no Float32 variables"]), "{:?}", log.entries());
        fmi3FreeInstance(i);
        // nValues must match the elements behind the value references.
        let i = fmi3_new(&log);
        fmi3_start(i);
        let mut y = [0.0; 2];
        assert_eq!(fmi3GetFloat64(i, &refs["y"], 1, y.as_mut_ptr(), 2), Fmi3Status::Error);
        assert!(log.has(&["nValues = 2", "3 elements"]), "{:?}", log.entries());
        fmi3FreeInstance(i);
    }
}

#[test]
fn non_finite_input_is_refused_and_changes_nothing() {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    fmi2_start(c);
    unsafe {
        assert_eq!(fmi2SetReal(c, &refs["u"], 1, &0.5), Fmi2Status::Ok);
        // The first value is fine, the second is not: neither is applied.
        let vrs = [refs["u"], refs["gain"]];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 2, [0.75, f64::NAN].as_ptr()), Fmi2Status::Error);
        assert!(log.has(&["fmi2SetReal", "gain", "NaN", "not a finite number"]), "{:?}", log.entries());
        assert_eq!(fmi2_real(c, refs["u"]), 0.5);
        assert_eq!(fmi2_real(c, refs["gain"]), 2.0);
        fmi2FreeInstance(c);
    }
    let refs = refs3();
    let i = fmi3_new(&log);
    fmi3_start(i);
    unsafe {
        assert_eq!(fmi3SetFloat64(i, &refs["u"], 1, &f64::INFINITY, 1), Fmi3Status::Error);
        assert!(log.has(&["fmi3SetFloat64", "'u' = inf"]), "{:?}", log.entries());
        fmi3FreeInstance(i);
    }
}

#[test]
fn outputs_calculated_and_fixed_parameters_cannot_be_set() {
    let refs = refs2();
    let log = Log::new();
    let cases: [(&str, bool, &str); 5] = [
        ("x", false, "it is an output"),
        ("tau", false, "calculated parameter"),
        ("time", false, "independent variable"),
        ("k", true, "fixed parameter and initialisation is over"),
        ("y[2]", true, "it is an output"),
    ];
    for (name, after_init, why) in cases {
        let c = fmi2_new(&log);
        if after_init {
            fmi2_start(c);
        }
        assert_eq!(unsafe { fmi2SetReal(c, &refs[name], 1, &1.0) }, Fmi2Status::Error, "{name}");
        assert!(log.has(&[name, why]), "{name}: {:?}", log.entries());
        unsafe { fmi2FreeInstance(c) };
    }
    // Inputs and tunable parameters may be set while stepping.
    let c = fmi2_new(&log);
    fmi2_start(c);
    let vrs = [refs["u"], refs["gain"]];
    assert_eq!(unsafe { fmi2SetReal(c, vrs.as_ptr(), 2, [1.0, 3.0].as_ptr()) }, Fmi2Status::Ok);
    assert_eq!(fmi2_real(c, refs["y[2]"]), 3.0 * fmi2_real(c, refs["x"]));
    // Out of the declared range.
    assert_eq!(unsafe { fmi2SetInteger(fmi2_new(&log), &refs["substeps"], 1, &0) }, Fmi2Status::Error);
    assert!(log.has(&["'substeps' = 0 is outside [1, 1000]"]), "{:?}", log.entries());
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn bad_steps_are_refused_with_expected_and_actual() {
    let log = Log::new();
    let c = fmi2_new(&log);
    fmi2_start(c);
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.25, FMI2_TRUE), Fmi2Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.3, 0.25, FMI2_TRUE), Fmi2Status::Error);
        fmi2FreeInstance(c);
    }
    assert!(log.has(&["fmi2DoStep", "expected 0.25, got 0.3"]), "{:?}", log.entries());
    for (h, why) in
        [(0.0, "must be > 0"), (-0.1, "must be > 0"), (f64::NAN, "must be > 0"), (1.5, "past the stop time 1")]
    {
        let i = fmi3_new(&log);
        fmi3_start(i);
        let (status, last) = fmi3_step(i, 0.0, h);
        assert_eq!(status, Fmi3Status::Error, "h = {h}");
        assert_eq!(last, 0.0, "time stays where it was");
        assert!(log.has(&["fmi3DoStep", why]), "h = {h}: {:?}", log.entries());
        unsafe { fmi3FreeInstance(i) };
    }
}

#[test]
fn a_discarded_step_keeps_the_model() {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    unsafe {
        assert_eq!(fmi2SetReal(c, &refs["max_step"], 1, &0.2), Fmi2Status::Ok);
        fmi2_start(c);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, FMI2_TRUE), Fmi2Status::Ok);
        let x = fmi2_real(c, refs["x"]);
        assert_eq!(fmi2DoStep(c, 0.1, 0.5, FMI2_TRUE), Fmi2Status::Discard);
        assert!(log.has(&["fmi2DoStep", "max_step"]), "{:?}", log.entries());
        // stepFailed: the last successful time and the model are those before the step.
        let mut last = f64::NAN;
        assert_eq!(
            fmi2GetRealStatus(c, quadfmi_fmi_export::fmi2::FMI2_LAST_SUCCESSFUL_TIME, &mut last),
            Fmi2Status::Ok
        );
        assert_eq!(last, 0.1);
        let mut terminated = FMI2_TRUE;
        assert_eq!(fmi2GetBooleanStatus(c, quadfmi_fmi_export::fmi2::FMI2_TERMINATED, &mut terminated), Fmi2Status::Ok);
        assert_eq!(terminated, FMI2_FALSE);
        assert_eq!(fmi2_real(c, refs["x"]), x);
        assert_eq!(fmi2DoStep(c, 0.1, 0.1, FMI2_TRUE), Fmi2Status::Error, "stepFailed allows no step");
        fmi2FreeInstance(c);
    }
    // FMI 3.0 stays in Step Mode: a shorter retry succeeds.
    let refs = refs3();
    let i = fmi3_new(&log);
    unsafe {
        assert_eq!(fmi3SetFloat64(i, &refs["max_step"], 1, &0.2, 1), Fmi3Status::Ok);
        fmi3_start(i);
        assert_eq!(fmi3_step(i, 0.0, 0.5), (Fmi3Status::Discard, 0.0));
        assert_eq!(fmi3_reals(i, refs["x"], 1), vec![1.0]);
        assert_eq!(fmi3_step(i, 0.0, 0.2), (Fmi3Status::Ok, 0.2));
        fmi3FreeInstance(i);
    }
}

#[test]
fn invalid_parameters_are_reported_by_name() {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    unsafe {
        assert_eq!(fmi2SetReal(c, &refs["k"], 1, &0.0), Fmi2Status::Error);
        fmi2FreeInstance(c);
    }
    assert!(log.has(&["fmi2SetReal", "parameter 'k' = 0: must be > 0"]), "{:?}", log.entries());
}

#[test]
fn a_panicking_model_gives_error_and_the_host_survives() {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    unsafe {
        assert_eq!(fmi2SetReal(c, &refs["panic_after"], 1, &0.15), Fmi2Status::Ok);
        fmi2_start(c);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, FMI2_TRUE), Fmi2Status::Ok);
        let x = fmi2_real(c, refs["x"]);
        let mut state = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), Fmi2Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.1, 0.1, FMI2_TRUE), Fmi2Status::Error);
        assert!(
            log.has(&["fmi2DoStep", "panic", "deliberate panic at t = 0.1 (100% on purpose)"]),
            "{:?}",
            log.entries()
        );
        assert_eq!(fmi2_real(c, refs["x"]), x, "the model is as it was before the step");
        // Error state: restoring an FMU state is the way back.
        assert_eq!(fmi2DoStep(c, 0.1, 0.01, FMI2_TRUE), Fmi2Status::Error);
        assert_eq!(fmi2SetFMUstate(c, state), Fmi2Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.1, 0.01, FMI2_TRUE), Fmi2Status::Ok);
        assert_eq!(fmi2FreeFMUstate(c, &mut state), Fmi2Status::Ok);
        assert!(state.is_null());
        fmi2FreeInstance(c);
    }
}

#[test]
fn a_wrong_guid_or_interface_gives_null_and_a_message() {
    let log = Log::new();
    let callbacks = fmi2_callbacks(&log);
    let (name, wrong) = (cstr("dq"), cstr("{00000000-0000-0000-0000-000000000000}"));
    let c = unsafe {
        fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, wrong.as_ptr(), null(), &callbacks, FMI2_FALSE, FMI2_FALSE)
    };
    assert!(c.is_null());
    assert!(log.has(&["fmi2Instantiate", "GUID mismatch", TOKEN, "{00000000"]), "{:?}", log.entries());
    let guid = cstr(TOKEN);
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 0, guid.as_ptr(), null(), &callbacks, FMI2_FALSE, FMI2_FALSE) };
    assert!(c.is_null());
    assert!(log.has(&["fmi2Instantiate", "co-simulation"]), "{:?}", log.entries());
    // Without any callbacks nothing can be logged, but nothing crashes either.
    let c = unsafe {
        fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, wrong.as_ptr(), null(), null(), FMI2_FALSE, FMI2_FALSE)
    };
    assert!(c.is_null());

    // FMI 3.0 with a null instance environment still logs.
    let i = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            wrong.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            Some(fmi3_logger),
            None,
        )
    };
    assert!(i.is_null());
    assert!(NULL_ENV_LOG.has(&["fmi3InstantiateCoSimulation", "token mismatch"]), "{:?}", NULL_ENV_LOG.entries());
    let log = Log::new();
    let i = unsafe {
        fmi3InstantiateModelExchange(name.as_ptr(), guid.as_ptr(), null(), false, false, log.env(), Some(fmi3_logger))
    };
    assert!(i.is_null());
    assert!(log.has(&["fmi3InstantiateModelExchange", "co-simulation only"]), "{:?}", log.entries());
    let i = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            guid.as_ptr(),
            null(),
            false,
            false,
            true,
            false,
            null(),
            0,
            log.env(),
            Some(fmi3_logger),
            None,
        )
    };
    assert!(i.is_null());
    assert!(log.has(&["eventModeUsed"]), "{:?}", log.entries());
}

#[test]
fn unsupported_functions_name_themselves() {
    let log = Log::new();
    let i = fmi3_new(&log);
    let c = fmi2_new(&log);
    unsafe {
        assert_eq!(fmi3SetTime(i, 1.0), Fmi3Status::Error);
        assert!(log.has(&["fmi3SetTime", "co-simulation only"]), "{:?}", log.entries());
        let mut n = 0usize;
        assert_eq!(fmi3GetNumberOfContinuousStates(i, &mut n), Fmi3Status::Error);
        assert_eq!(fmi3ActivateModelPartition(i, 1, 0.0), Fmi3Status::Error);
        assert_eq!(fmi2SetTime(c, 1.0), Fmi2Status::Error);
        assert!(log.has(&["fmi2SetTime", "co-simulation only"]), "{:?}", log.entries());
        fmi3FreeInstance(i);
        fmi2FreeInstance(c);
    }
}

#[test]
fn resource_locations_reach_the_model() {
    let refs = refs2();
    let log = Log::new();
    let read_label = |c: *mut c_void| unsafe {
        let mut text: *const c_char = null();
        assert_eq!(fmi2GetString(c, &refs["label"], 1, &mut text), Fmi2Status::Ok);
        std::ffi::CStr::from_ptr(text).to_string_lossy().into_owned()
    };
    for uri in
        ["file:///opt/my%20fmu/resources/", "file:/opt/my%20fmu/resources/", "file://localhost/opt/my%20fmu/resources/"]
    {
        let c = fmi2_new_with(&log, Some(uri));
        fmi2_start(c);
        assert_eq!(read_label(c), "/opt/my fmu/resources/");
        unsafe { fmi2FreeInstance(c) };
    }
    // A URI that is not a local file: a warning, no resources.
    let c = fmi2_new_with(&log, Some("http://example.org/r"));
    fmi2_start(c);
    assert_eq!(read_label(c), "a 100% <label>");
    assert!(log.entries().iter().any(|e| e.status == 1 && e.category == "logStatusWarning"), "{:?}", log.entries());
    unsafe { fmi2FreeInstance(c) };

    let refs = refs3();
    for path in ["/opt/fmu/resources/", "/opt/fmu/resources"] {
        let i = fmi3_new_with(Some(&log), Some(path));
        fmi3_start(i);
        let mut text: *const c_char = null();
        assert_eq!(unsafe { fmi3GetString(i, &refs["label"], 1, &mut text, 1) }, Fmi3Status::Ok);
        assert_eq!(unsafe { std::ffi::CStr::from_ptr(text) }.to_str().unwrap(), "/opt/fmu/resources");
        unsafe { fmi3FreeInstance(i) };
    }
}

#[test]
fn debug_logging_categories() {
    let log = Log::new();
    let c = fmi2_new(&log);
    let good = [cstr("logEvents")];
    let good: Vec<*const c_char> = good.iter().map(|s| s.as_ptr()).collect();
    unsafe {
        assert_eq!(fmi2SetDebugLogging(c, FMI2_TRUE, 1, good.as_ptr()), Fmi2Status::Ok);
        fmi2_start(c);
        assert!(log.entries().iter().any(|e| e.category == "logEvents" && e.status == 0), "{:?}", log.entries());
        let bad = [cstr("logNonsense")];
        let bad: Vec<*const c_char> = bad.iter().map(|s| s.as_ptr()).collect();
        assert_eq!(fmi2SetDebugLogging(c, FMI2_TRUE, 1, bad.as_ptr()), Fmi2Status::Error);
        assert!(log.has(&["unknown log category 'logNonsense'"]), "{:?}", log.entries());
        fmi2FreeInstance(c);
    }
}
