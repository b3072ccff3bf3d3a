//! Short ways to create instances and bring them into a given state, for both versions.

use std::collections::HashMap;
use std::ffi::{c_void, CString};
use std::ptr::{null, null_mut};

use quadfmi_fmi_export::description::{fmi2_xml, fmi3_scalar_xml, fmi3_xml};
use quadfmi_fmi_export::fmi2::{Fmi2Status, FMI2_CO_SIMULATION, FMI2_FALSE, FMI2_TRUE};
use quadfmi_fmi_export::fmi3::Fmi3Status;

use crate::importer::{cstr, fmi2_callbacks, fmi3_logger, parse, value_refs, Log};
use crate::model::TOKEN;
use crate::*;

pub fn refs2() -> HashMap<String, u32> {
    value_refs(&parse(&fmi2_xml::<crate::model::Dahlquist>()))
}

pub fn refs3() -> HashMap<String, u32> {
    value_refs(&parse(&fmi3_xml::<crate::model::Dahlquist>()))
}

pub fn refs3_scalar() -> HashMap<String, u32> {
    value_refs(&parse(&fmi3_scalar_xml::<crate::model::Dahlquist>()))
}

/// A fresh FMI 2.0 instance logging into `log`, with an optional resource URI.
pub fn fmi2_new_with(log: &Log, resource: Option<&str>) -> *mut c_void {
    let callbacks = fmi2_callbacks(log);
    let (name, guid) = (cstr("dq2"), cstr(TOKEN));
    let resource: Option<CString> = resource.map(cstr);
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            resource.as_ref().map_or(null(), |r| r.as_ptr()),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        )
    };
    assert!(!c.is_null(), "{:?}", log.entries());
    c
}

pub fn fmi2_new(log: &Log) -> *mut c_void {
    fmi2_new_with(log, None)
}

/// Instantiated -> initialised (start 0, stop 1) -> step mode.
pub fn fmi2_start(c: *mut c_void) {
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 1.0), Fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
    }
}

pub fn fmi2_real(c: *mut c_void, vr: u32) -> f64 {
    let mut value = f64::NAN;
    assert_eq!(unsafe { fmi2GetReal(c, &vr, 1, &mut value) }, Fmi2Status::Ok);
    value
}

/// A fresh FMI 3.0 instance logging into `log` (or with a null environment).
pub fn fmi3_new_with(log: Option<&Log>, resource: Option<&str>) -> *mut c_void {
    let (name, token) = (cstr("dq3"), cstr(TOKEN));
    let resource: Option<CString> = resource.map(cstr);
    let instance = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            resource.as_ref().map_or(null(), |r| r.as_ptr()),
            false,
            false,
            false,
            false,
            null(),
            0,
            log.map_or(null_mut(), |l| l.env()),
            Some(fmi3_logger),
            None,
        )
    };
    assert!(!instance.is_null(), "{:?}", log.map(|l| l.entries()));
    instance
}

pub fn fmi3_new(log: &Log) -> *mut c_void {
    fmi3_new_with(Some(log), None)
}

/// Instantiated -> initialised (start 0, stop 1) -> step mode.
pub fn fmi3_start(instance: *mut c_void) {
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(instance, false, 0.0, 0.0, true, 1.0), Fmi3Status::Ok);
        assert_eq!(fmi3ExitInitializationMode(instance), Fmi3Status::Ok);
    }
}

pub fn fmi3_reals(instance: *mut c_void, vr: u32, n: usize) -> Vec<f64> {
    let mut values = vec![f64::NAN; n];
    assert_eq!(unsafe { fmi3GetFloat64(instance, &vr, 1, values.as_mut_ptr(), n) }, Fmi3Status::Ok);
    values
}

/// One FMI 3.0 step; returns the status and lastSuccessfulTime.
pub fn fmi3_step(instance: *mut c_void, t: f64, h: f64) -> (Fmi3Status, f64) {
    let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
    let status = unsafe { fmi3DoStep(instance, t, h, true, &mut event, &mut terminate, &mut early, &mut last) };
    assert!(!event && !terminate && !early);
    (status, last)
}
