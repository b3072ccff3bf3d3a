//! Stepping does not allocate: once an instance is in step mode, setting inputs, getting
//! outputs (scalars and whole arrays) and stepping make no heap allocation, in both versions.
//! Counted by the test binary's global allocator, per thread, so parallel tests do not
//! disturb the count. Also: a set call the model refuses halfway changes no variable.

use quadfmi_counting_allocator::allocations;

use quadfmi_fmi_export::fmi2::Fmi2Status;
use quadfmi_fmi_export::fmi3::Fmi3Status;

use crate::drive::*;
use crate::importer::Log;
use crate::*;

#[test]
fn fmi3_stepping_does_not_allocate() {
    let refs = refs3();
    let log = Log::new();
    let i = fmi3_new(&log);
    fmi3_start(i);
    let set_vrs = [refs["u"], refs["gain"]];
    let get_vrs = [refs["x"], refs["y"], refs["mat"]];
    let mut out = [0.0; 8];
    let mut t = 0.0;
    let mut before = allocations();
    for k in 0..100 {
        // Setup ends with the first call of each kind (a set keeps a reusable buffer).
        if k == 1 {
            before = allocations();
        }
        let inputs = [f64::from(k) * 0.01, 2.0];
        unsafe {
            assert_eq!(fmi3SetFloat64(i, set_vrs.as_ptr(), 2, inputs.as_ptr(), 2), Fmi3Status::Ok);
            assert_eq!(fmi3GetFloat64(i, get_vrs.as_ptr(), 3, out.as_mut_ptr(), 8), Fmi3Status::Ok);
        }
        assert_eq!(fmi3_step(i, t, 0.01).0, Fmi3Status::Ok);
        t += 0.01;
    }
    assert_eq!(allocations() - before, 0);
    // The values are the model's: x, then y = (x, gain x, x + u), then mat.
    assert_eq!(out[1], out[0]);
    assert_eq!(out[2], 2.0 * out[0]);
    unsafe { fmi3FreeInstance(i) };
}

#[test]
fn fmi3_scalar_flavour_stepping_does_not_allocate() {
    let refs = refs3_scalar();
    let log = Log::new();
    let i = fmi3_new(&log);
    fmi3_start(i);
    let set_vrs = [refs["u"], refs["hold[2]"]];
    let get_vrs = [refs["x"], refs["y[2]"], refs["mat[2,1]"], refs["hold[2]"]];
    let mut out = [0.0; 4];
    let mut t = 0.0;
    let mut before = allocations();
    for k in 0..100 {
        if k == 1 {
            before = allocations();
        }
        let inputs = [f64::from(k) * 0.01, 4.0];
        unsafe {
            assert_eq!(fmi3SetFloat64(i, set_vrs.as_ptr(), 2, inputs.as_ptr(), 2), Fmi3Status::Ok);
            assert_eq!(fmi3GetFloat64(i, get_vrs.as_ptr(), 4, out.as_mut_ptr(), 4), Fmi3Status::Ok);
        }
        assert_eq!(fmi3_step(i, t, 0.01).0, Fmi3Status::Ok);
        t += 0.01;
    }
    assert_eq!(allocations() - before, 0);
    // x, gain x (gain 2), u (the last one set), the held element.
    assert_eq!(out[1], 2.0 * out[0]);
    assert_eq!(out[2..], [0.99, 4.0]);
    unsafe { fmi3FreeInstance(i) };
}

#[test]
fn fmi2_stepping_does_not_allocate() {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    fmi2_start(c);
    let set_vrs = [refs["u"], refs["gain"]];
    let get_vrs = [refs["x"], refs["y[1]"], refs["y[2]"], refs["mat[2,1]"]];
    let mut out = [0.0; 4];
    let mut t = 0.0;
    let mut before = allocations();
    for k in 0..100 {
        if k == 1 {
            before = allocations();
        }
        let inputs = [f64::from(k) * 0.01, 3.0];
        unsafe {
            assert_eq!(fmi2SetReal(c, set_vrs.as_ptr(), 2, inputs.as_ptr()), Fmi2Status::Ok);
            assert_eq!(fmi2GetReal(c, get_vrs.as_ptr(), 4, out.as_mut_ptr()), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, t, 0.01, 1), Fmi2Status::Ok);
        }
        t += 0.01;
    }
    assert_eq!(allocations() - before, 0);
    assert_eq!(out[2], 3.0 * out[1]);
    assert_eq!(out[3], 0.99);
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn a_set_refused_halfway_changes_no_variable() {
    // x0 is accepted, then the model refuses k = 0 (it passes the declared range k >= 0):
    // x0 must be back at its previous value. FMI 2.0 allows reading values in the Error state.
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    let vrs = [refs["x0"], refs["k"]];
    unsafe {
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 2, [1.5, 3.0].as_ptr()), Fmi2Status::Ok);
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 2, [7.0, 0.0].as_ptr()), Fmi2Status::Error);
    }
    assert!(log.has(&["fmi2SetReal", "setting 'k'", "must be > 0"]), "{:?}", log.entries());
    assert_eq!(fmi2_real(c, refs["x0"]), 1.5);
    assert_eq!(fmi2_real(c, refs["x"]), 1.5, "setting x0 sets x; writing x0 back restores x too");
    assert_eq!(fmi2_real(c, refs["k"]), 3.0);
    unsafe { fmi2FreeInstance(c) };
}
