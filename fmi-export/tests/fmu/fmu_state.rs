//! FMU state: get/set and serialise/deserialise reproduce a run bit-exactly; foreign or
//! corrupt bytes are refused with a message.

use std::ffi::c_void;
use std::ptr::null_mut;

use quadfmi_fmi_export::fmi2::{Fmi2Status, FMI2_TRUE};
use quadfmi_fmi_export::fmi3::Fmi3Status;

use crate::drive::{fmi2_new, fmi2_real, fmi2_start, fmi3_new, fmi3_reals, fmi3_start, fmi3_step, refs2, refs3};
use crate::importer::Log;
use crate::*;

/// Steps from `t0` to 1.0 in steps of 0.1 with a time-varying input; returns x after each.
fn run2(c: *mut c_void, u_vr: u32, x_vr: u32, t0: usize) -> Vec<f64> {
    (t0..10)
        .map(|n| unsafe {
            let t = n as f64 * 0.1;
            assert_eq!(fmi2SetReal(c, &u_vr, 1, &(t.sin())), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, t, 0.1, FMI2_TRUE), Fmi2Status::Ok);
            fmi2_real(c, x_vr)
        })
        .collect()
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn get_and_set_state_replays_bit_exactly() {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    fmi2_start(c);
    unsafe {
        for n in 0..4 {
            let t = n as f64 * 0.1;
            assert_eq!(fmi2SetReal(c, &refs["u"], 1, &t.sin()), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, t, 0.1, FMI2_TRUE), Fmi2Status::Ok);
        }
        let saved_time = fmi2_real(c, refs["time"]);
        let mut state = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), Fmi2Status::Ok);
        let first = run2(c, refs["u"], refs["x"], 4);
        let end_time = fmi2_real(c, refs["time"]);
        // Back to the saved point and replay: time and model come back.
        assert_eq!(fmi2SetFMUstate(c, state), Fmi2Status::Ok);
        assert_eq!(fmi2_real(c, refs["time"]), saved_time);
        let again = run2(c, refs["u"], refs["x"], 4);
        assert_eq!(bits(&again), bits(&first));
        // Getting into an existing state overwrites it.
        assert_eq!(fmi2GetFMUstate(c, &mut state), Fmi2Status::Ok);
        assert_eq!(fmi2SetFMUstate(c, state), Fmi2Status::Ok);
        assert_eq!(fmi2_real(c, refs["time"]), end_time);
        assert_eq!(fmi2FreeFMUstate(c, &mut state), Fmi2Status::Ok);
        assert!(state.is_null());
        assert_eq!(fmi2FreeFMUstate(c, &mut state), Fmi2Status::Ok, "freeing NULL is a no-op");
        fmi2FreeInstance(c);
    }
}

#[test]
fn serialised_state_moves_to_another_instance() {
    let refs = refs2();
    let log = Log::new();
    let a = fmi2_new(&log);
    unsafe {
        assert_eq!(fmi2SetReal(a, &refs["k"], 1, &3.0), Fmi2Status::Ok);
        fmi2_start(a);
        for n in 0..5 {
            let t = n as f64 * 0.1;
            assert_eq!(fmi2SetReal(a, &refs["u"], 1, &t.sin()), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(a, t, 0.1, FMI2_TRUE), Fmi2Status::Ok);
        }
        let mut state = null_mut();
        assert_eq!(fmi2GetFMUstate(a, &mut state), Fmi2Status::Ok);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(a, state, &mut size), Fmi2Status::Ok);
        let mut bytes = vec![0 as std::ffi::c_char; size];
        assert_eq!(fmi2SerializeFMUstate(a, state, bytes.as_mut_ptr(), size), Fmi2Status::Ok);
        assert_eq!(fmi2FreeFMUstate(a, &mut state), Fmi2Status::Ok);
        let reference = run2(a, refs["u"], refs["x"], 5);

        // A fresh instance, still in Instantiated, takes over at t = 0.5 with k = 3.
        let b = fmi2_new(&log);
        assert_eq!(fmi2DeSerializeFMUstate(b, bytes.as_ptr(), size, &mut state), Fmi2Status::Ok);
        assert_eq!(fmi2SetFMUstate(b, state), Fmi2Status::Ok);
        assert_eq!(fmi2_real(b, refs["k"]), 3.0);
        let replay = run2(b, refs["u"], refs["x"], 5);
        assert_eq!(bits(&replay), bits(&reference));
        // A buffer of the wrong size is refused.
        assert_eq!(fmi2SerializeFMUstate(b, state, bytes.as_mut_ptr(), size - 1), Fmi2Status::Error);
        assert!(log.has(&["fmi2SerializeFMUstate", "bytes"]), "{:?}", log.entries());
        assert_eq!(fmi2FreeFMUstate(b, &mut state), Fmi2Status::Ok);
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

#[test]
fn foreign_and_corrupt_serialised_states_are_refused() {
    let log = Log::new();
    let i = fmi3_new(&log);
    fmi3_start(i);
    unsafe {
        let mut state = null_mut();
        assert_eq!(fmi3GetFMUState(i, &mut state), Fmi3Status::Ok);
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize(i, state, &mut size), Fmi3Status::Ok);
        let mut good = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(i, state, good.as_mut_ptr(), size), Fmi3Status::Ok);
        assert_eq!(fmi3FreeFMUState(i, &mut state), Fmi3Status::Ok);
        // Header: 8 magic bytes, format version (u32 LE), token length (u32 LE), token.
        let mut wrong_magic = good.clone();
        wrong_magic[0] ^= 0xff;
        let mut wrong_version = good.clone();
        wrong_version[8] = 99;
        let mut wrong_token = good.clone();
        wrong_token[16] = b'X';
        let truncated = good[..good.len() - 1].to_vec();
        let cases: [(&[u8], &str); 4] = [
            (&wrong_magic, "not a serialised FMU state"),
            (&wrong_version, "format version 99"),
            (&wrong_token, "belongs to instantiation token 'X"),
            (&truncated, "corrupt"),
        ];
        for (bytes, why) in cases {
            let i = fmi3_new(&log);
            let mut state = null_mut();
            assert_eq!(fmi3DeserializeFMUState(i, bytes.as_ptr(), bytes.len(), &mut state), Fmi3Status::Error, "{why}");
            assert!(state.is_null());
            assert!(log.has(&["fmi3DeserializeFMUState", why]), "{why}: {:?}", log.entries());
            fmi3FreeInstance(i);
        }
        // A pointer that is no FMU state.
        let mut junk = [0u64; 64];
        assert_eq!(fmi3SetFMUState(i, junk.as_mut_ptr().cast()), Fmi3Status::Error);
        assert!(log.has(&["fmi3SetFMUState", "not an FMU state"]), "{:?}", log.entries());
        fmi3FreeInstance(i);
    }
}

#[test]
fn fmi3_state_round_trip_through_bytes() {
    let refs = refs3();
    let log = Log::new();
    let a = fmi3_new(&log);
    fmi3_start(a);
    let steps = |i: *mut c_void, from: usize| -> Vec<u64> {
        (from..8)
            .map(|n| {
                let t = n as f64 * 0.125;
                unsafe { assert_eq!(fmi3SetFloat64(i, &refs["u"], 1, &(t * t), 1), Fmi3Status::Ok) };
                assert_eq!(fmi3_step(i, t, 0.125).0, Fmi3Status::Ok);
                fmi3_reals(i, refs["x"], 1)[0].to_bits()
            })
            .collect()
    };
    // Run 3 steps, save as bytes, run to the end; a new instance replays from the bytes.
    for n in 0..3 {
        let t = n as f64 * 0.125;
        unsafe { assert_eq!(fmi3SetFloat64(a, &refs["u"], 1, &(t * t), 1), Fmi3Status::Ok) };
        assert_eq!(fmi3_step(a, t, 0.125).0, Fmi3Status::Ok);
    }
    let bytes = unsafe {
        let mut state = null_mut();
        assert_eq!(fmi3GetFMUState(a, &mut state), Fmi3Status::Ok);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(a, state, &mut size), Fmi3Status::Ok);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(a, state, bytes.as_mut_ptr(), size), Fmi3Status::Ok);
        assert_eq!(fmi3FreeFMUState(a, &mut state), Fmi3Status::Ok);
        bytes
    };
    let original = steps(a, 3);
    let b = fmi3_new(&log);
    unsafe {
        let mut state = null_mut();
        assert_eq!(fmi3DeserializeFMUState(b, bytes.as_ptr(), bytes.len(), &mut state), Fmi3Status::Ok);
        assert_eq!(fmi3SetFMUState(b, state), Fmi3Status::Ok);
        assert_eq!(fmi3FreeFMUState(b, &mut state), Fmi3Status::Ok);
    }
    assert_eq!(steps(b, 3), original);
    unsafe {
        fmi3FreeInstance(a);
        fmi3FreeInstance(b);
    }
}
