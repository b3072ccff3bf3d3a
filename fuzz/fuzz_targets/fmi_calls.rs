//! Random sequences of FMI 3.0 or 2.0 calls with random arguments through the C ABI of the
//! QuadrotorPlant FMU (the export layer linked in): no crash, every status one the standard
//! defines, and the statuses the export layer documents: a call out of order or with a null
//! array is refused with Error. A first byte of 254 or 255 frees the instance twice at the end:
//! the export layer must refuse the dead pointer without touching freed memory (which only a
//! memory checker sees; tests/valgrind.sh replays the seeds under valgrind).
#![no_main]

use std::ffi::{c_char, c_int, c_void, CStr};
use std::ptr::{null, null_mut};

use libfuzzer_sys::fuzz_target;

// Links the plant's exported fmi2*/fmi3* symbols into this binary.
use quadfmi_fmu_plant as _;

const TOKEN: &CStr = c"{5b0f3c1e-8a27-4d6b-9e41-c2a7d9f06e13}";
const ERROR: c_int = 3;

type Fmi3Log = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

#[repr(C)]
struct Fmi2Callbacks {
    logger: *const c_void,
    allocate: unsafe extern "C" fn(usize, usize) -> *mut c_void,
    free: unsafe extern "C" fn(*mut c_void),
    step_finished: *const c_void,
    env: *mut c_void,
}

extern "C" {
    fn fmi3InstantiateCoSimulation(
        name: *const c_char,
        token: *const c_char,
        resources: *const c_char,
        visible: bool,
        logging: bool,
        event_mode: bool,
        early_return: bool,
        required: *const u32,
        n_required: usize,
        env: *mut c_void,
        log: Fmi3Log,
        update: *const c_void,
    ) -> *mut c_void;
    fn fmi3FreeInstance(i: *mut c_void);
    fn fmi3EnterInitializationMode(
        i: *mut c_void,
        tol_defined: bool,
        tol: f64,
        start: f64,
        stop_defined: bool,
        stop: f64,
    ) -> c_int;
    fn fmi3ExitInitializationMode(i: *mut c_void) -> c_int;
    fn fmi3DoStep(
        i: *mut c_void,
        t: f64,
        h: f64,
        no_prior: bool,
        event: *mut bool,
        terminate: *mut bool,
        early: *mut bool,
        last: *mut f64,
    ) -> c_int;
    fn fmi3Terminate(i: *mut c_void) -> c_int;
    fn fmi3Reset(i: *mut c_void) -> c_int;
    fn fmi3GetFloat64(i: *mut c_void, vrs: *const u32, nvr: usize, values: *mut f64, n: usize) -> c_int;
    fn fmi3SetFloat64(i: *mut c_void, vrs: *const u32, nvr: usize, values: *const f64, n: usize) -> c_int;
    fn fmi3GetInt32(i: *mut c_void, vrs: *const u32, nvr: usize, values: *mut i32, n: usize) -> c_int;
    fn fmi3SetInt32(i: *mut c_void, vrs: *const u32, nvr: usize, values: *const i32, n: usize) -> c_int;
    fn fmi3GetBoolean(i: *mut c_void, vrs: *const u32, nvr: usize, values: *mut bool, n: usize) -> c_int;
    fn fmi3SetString(i: *mut c_void, vrs: *const u32, nvr: usize, values: *const *const c_char, n: usize) -> c_int;
    fn fmi3GetFMUState(i: *mut c_void, state: *mut *mut c_void) -> c_int;
    fn fmi3SetFMUState(i: *mut c_void, state: *mut c_void) -> c_int;
    fn fmi3FreeFMUState(i: *mut c_void, state: *mut *mut c_void) -> c_int;

    fn fmi2Instantiate(
        name: *const c_char,
        kind: c_int,
        guid: *const c_char,
        resources: *const c_char,
        callbacks: *const Fmi2Callbacks,
        visible: c_int,
        logging: c_int,
    ) -> *mut c_void;
    fn fmi2FreeInstance(c: *mut c_void);
    fn fmi2SetupExperiment(
        c: *mut c_void,
        tol_defined: c_int,
        tol: f64,
        start: f64,
        stop_defined: c_int,
        stop: f64,
    ) -> c_int;
    fn fmi2EnterInitializationMode(c: *mut c_void) -> c_int;
    fn fmi2ExitInitializationMode(c: *mut c_void) -> c_int;
    fn fmi2DoStep(c: *mut c_void, t: f64, h: f64, no_prior: c_int) -> c_int;
    fn fmi2Terminate(c: *mut c_void) -> c_int;
    fn fmi2Reset(c: *mut c_void) -> c_int;
    fn fmi2GetReal(c: *mut c_void, vrs: *const u32, nvr: usize, values: *mut f64) -> c_int;
    fn fmi2SetReal(c: *mut c_void, vrs: *const u32, nvr: usize, values: *const f64) -> c_int;
    fn fmi2GetInteger(c: *mut c_void, vrs: *const u32, nvr: usize, values: *mut c_int) -> c_int;
    fn fmi2SetInteger(c: *mut c_void, vrs: *const u32, nvr: usize, values: *const c_int) -> c_int;
    fn fmi2GetBoolean(c: *mut c_void, vrs: *const u32, nvr: usize, values: *mut c_int) -> c_int;
    fn fmi2SetString(c: *mut c_void, vrs: *const u32, nvr: usize, values: *const *const c_char) -> c_int;
    fn fmi2GetFMUstate(c: *mut c_void, state: *mut *mut c_void) -> c_int;
    fn fmi2SetFMUstate(c: *mut c_void, state: *mut c_void) -> c_int;
    fn fmi2FreeFMUstate(c: *mut c_void, state: *mut *mut c_void) -> c_int;

    fn fuzz_fmi2_logger();
    fn fuzz_fmi2_calloc(count: usize, size: usize) -> *mut c_void;
    fn fuzz_fmi2_free(pointer: *mut c_void);
}

unsafe extern "C" fn fmi3_log(_env: *mut c_void, _status: c_int, category: *const c_char, message: *const c_char) {
    for s in [category, message] {
        if !s.is_null() {
            // SAFETY: the FMU passes NUL-terminated strings or null.
            std::hint::black_box(unsafe { CStr::from_ptr(s) }.to_bytes().len());
        }
    }
}

/// The fuzz input read as a stream of small values.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> Option<u8> {
        let (&b, rest) = self.0.split_first()?;
        self.0 = rest;
        Some(b)
    }
    fn f64(&mut self) -> f64 {
        // Mostly ordinary numbers, sometimes any bit pattern (NaN, infinities, subnormals).
        match self.u8().unwrap_or(0) {
            0..=199 => f64::from(self.u8().unwrap_or(0)) * 0.01,
            200..=249 => -f64::from(self.u8().unwrap_or(0)),
            _ => f64::from_bits(u64::from_le_bytes(std::array::from_fn(|_| self.u8().unwrap_or(0)))),
        }
    }
    /// A step size: mostly up to 25 ms (the plant integrates at 1 kHz, so a long step is only
    /// slow), sometimes one the FMU must refuse.
    fn step(&mut self) -> f64 {
        match self.u8().unwrap_or(0) {
            b @ 0..=249 => f64::from(b) * 1e-4,
            250 => f64::NAN,
            251 => f64::INFINITY,
            252 => -1e-3,
            253 => f64::MIN_POSITIVE / 2.0,
            254 => -0.0,
            _ => f64::NEG_INFINITY,
        }
    }

    /// A few value references, mostly ones the plant has.
    fn vrs(&mut self) -> Vec<u32> {
        let n = usize::from(self.u8().unwrap_or(0) % 6);
        (0..n)
            .map(|_| match self.u8().unwrap_or(0) {
                b @ 0..=239 => u32::from(b % 60),
                b => u32::MAX - u32::from(b),
            })
            .collect()
    }
}

/// Where the instance is in the FMI state machine, as far as this driver knows: Some while no
/// call failed (after a failure the standard leaves the state to the FMU).
#[derive(Clone, Copy, PartialEq)]
enum Phase {
    Instantiated,
    Initializing,
    Stepping,
    Terminated,
}

fn check(status: c_int, call: &str) -> c_int {
    assert!((0..=4).contains(&status), "{call} returned {status}, not an FMI status");
    status
}

/// `status` of a call the export layer must refuse with Error when the driver knows the
/// phase; a failed call makes the phase unknown.
fn track(phase: &mut Option<Phase>, status: c_int, call: &str, allowed: &[Phase], then: Option<Phase>) {
    check(status, call);
    if let Some(p) = *phase {
        if !allowed.contains(&p) {
            assert_eq!(status, ERROR, "{call} out of order was not refused");
            return;
        }
    }
    if status >= 2 {
        *phase = None;
    } else if let (Some(_), Some(next)) = (*phase, then) {
        *phase = Some(next);
    }
}

use Phase::*;

fn fmi3(bytes: &mut Bytes, free_twice: bool) {
    let resources = c"/nonexistent/resources/";
    // SAFETY: valid strings and a logger that accepts null; no intermediate update.
    let inst = unsafe {
        fmi3InstantiateCoSimulation(
            c"fuzz".as_ptr(),
            TOKEN.as_ptr(),
            resources.as_ptr(),
            false,
            true,
            false,
            false,
            null(),
            0,
            null_mut(),
            fmi3_log,
            null(),
        )
    };
    assert!(!inst.is_null(), "fmi3InstantiateCoSimulation failed with the right token");
    let mut phase = Some(Instantiated);
    let mut states: Vec<*mut c_void> = Vec::new();
    let mut t = 0.0;
    while let Some(op) = bytes.u8() {
        // SAFETY (every call below): `inst` is live; arrays are valid for the lengths passed,
        // or null with a length the FMU must refuse; states come from this instance.
        unsafe {
            match op % 16 {
                0 => {
                    let (start, stop) = (bytes.f64(), bytes.f64());
                    let s = fmi3EnterInitializationMode(inst, false, 0.0, start, op & 16 != 0, stop);
                    track(&mut phase, s, "fmi3EnterInitializationMode", &[Instantiated], Some(Initializing));
                    t = start;
                }
                1 => {
                    let s = fmi3ExitInitializationMode(inst);
                    track(&mut phase, s, "fmi3ExitInitializationMode", &[Initializing], Some(Stepping));
                }
                2 | 3 => {
                    let h = bytes.step();
                    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
                    let s = fmi3DoStep(inst, t, h, true, &mut event, &mut terminate, &mut early, &mut last);
                    track(&mut phase, s, "fmi3DoStep", &[Stepping], None);
                    if s < 2 {
                        t += h;
                    }
                }
                4 => {
                    let vrs = bytes.vrs();
                    let mut values = vec![0.0; vrs.len() * 9];
                    check(
                        fmi3GetFloat64(inst, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), values.len()),
                        "fmi3GetFloat64",
                    );
                }
                5 => {
                    let vrs = bytes.vrs();
                    let values: Vec<f64> =
                        (0..usize::from(bytes.u8().unwrap_or(0) % 20)).map(|_| bytes.f64()).collect();
                    check(
                        fmi3SetFloat64(inst, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()),
                        "fmi3SetFloat64",
                    );
                }
                6 => {
                    let vrs = bytes.vrs();
                    let mut values = vec![0; vrs.len()];
                    check(
                        fmi3GetInt32(inst, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), values.len()),
                        "fmi3GetInt32",
                    );
                    let values: Vec<i32> = vrs.iter().map(|_| i32::from(bytes.u8().unwrap_or(0) as i8)).collect();
                    check(fmi3SetInt32(inst, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()), "fmi3SetInt32");
                }
                7 => {
                    let vrs = bytes.vrs();
                    let mut values = vec![false; vrs.len()];
                    check(
                        fmi3GetBoolean(inst, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), values.len()),
                        "fmi3GetBoolean",
                    );
                    let strings = [c"smooth".as_ptr(), null()];
                    check(
                        fmi3SetString(inst, vrs.as_ptr(), vrs.len().min(2), strings.as_ptr(), vrs.len().min(2)),
                        "fmi3SetString",
                    );
                }
                8 => {
                    let vrs = [0u32];
                    let s = check(fmi3GetFloat64(inst, vrs.as_ptr(), 1, null_mut(), 1), "fmi3GetFloat64");
                    assert_eq!(s, ERROR, "fmi3GetFloat64 into a null array was not refused");
                }
                9 => {
                    let s = fmi3Terminate(inst);
                    track(&mut phase, s, "fmi3Terminate", &[Stepping, Initializing], Some(Terminated));
                }
                10 => {
                    let s = check(fmi3Reset(inst), "fmi3Reset");
                    phase = if s < 2 { Some(Instantiated) } else { None };
                }
                11 => {
                    let mut state = null_mut();
                    if check(fmi3GetFMUState(inst, &mut state), "fmi3GetFMUState") < 2 {
                        states.push(state);
                    }
                }
                12 => {
                    if let Some(&state) = states.get(usize::from(bytes.u8().unwrap_or(0)) % states.len().max(1)) {
                        // The standard leaves open whether a state saved in another phase
                        // brings its phase back: from here on the phase is unknown.
                        check(fmi3SetFMUState(inst, state), "fmi3SetFMUState");
                        phase = None;
                    }
                }
                13 => {
                    if !states.is_empty() {
                        let mut state = states.swap_remove(usize::from(bytes.u8().unwrap_or(0)) % states.len());
                        check(fmi3FreeFMUState(inst, &mut state), "fmi3FreeFMUState");
                    }
                }
                _ => {
                    // The export layer documents that it skips null out pointers.
                    let s = fmi3DoStep(inst, t, 1e-3, true, null_mut(), null_mut(), null_mut(), null_mut());
                    track(&mut phase, s, "fmi3DoStep", &[Stepping], None);
                    if s < 2 {
                        t += 1e-3;
                    }
                }
            }
        }
    }
    // SAFETY: `inst` is live; each held state is freed once, then the instance (a second time
    // only to check that the export layer refuses a dead instance).
    unsafe {
        for mut state in states {
            check(fmi3FreeFMUState(inst, &mut state), "fmi3FreeFMUState");
        }
        fmi3FreeInstance(inst);
        if free_twice {
            fmi3FreeInstance(inst);
        }
    }
}

fn fmi2(bytes: &mut Bytes, free_twice: bool) {
    let callbacks = Fmi2Callbacks {
        logger: fuzz_fmi2_logger as *const c_void,
        allocate: fuzz_fmi2_calloc,
        free: fuzz_fmi2_free,
        step_finished: null(),
        env: null_mut(),
    };
    // SAFETY: valid strings and a callback struct that outlives the instance.
    let c = unsafe {
        fmi2Instantiate(c"fuzz".as_ptr(), 1, TOKEN.as_ptr(), c"file:///nonexistent/".as_ptr(), &callbacks, 0, 1)
    };
    assert!(!c.is_null(), "fmi2Instantiate failed with the right GUID");
    let mut phase = Some(Instantiated);
    let mut states: Vec<*mut c_void> = Vec::new();
    let mut t = 0.0;
    while let Some(op) = bytes.u8() {
        // SAFETY (every call below): `c` is live; arrays are valid for the lengths passed, or
        // null with a length the FMU must refuse; states come from this instance.
        unsafe {
            match op % 14 {
                0 => {
                    let (start, stop) = (bytes.f64(), bytes.f64());
                    let s = fmi2SetupExperiment(c, 0, 0.0, start, c_int::from(op & 16 != 0), stop);
                    track(&mut phase, s, "fmi2SetupExperiment", &[Instantiated], None);
                    t = start;
                    let s = fmi2EnterInitializationMode(c);
                    track(&mut phase, s, "fmi2EnterInitializationMode", &[Instantiated], Some(Initializing));
                }
                1 => {
                    let s = fmi2ExitInitializationMode(c);
                    track(&mut phase, s, "fmi2ExitInitializationMode", &[Initializing], Some(Stepping));
                }
                2 | 3 => {
                    let h = bytes.step();
                    let s = fmi2DoStep(c, t, h, 1);
                    track(&mut phase, s, "fmi2DoStep", &[Stepping], None);
                    if s < 2 {
                        t += h;
                    }
                }
                4 => {
                    let vrs = bytes.vrs();
                    let mut values = vec![0.0; vrs.len()];
                    check(fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()), "fmi2GetReal");
                    let values: Vec<f64> = vrs.iter().map(|_| bytes.f64()).collect();
                    check(fmi2SetReal(c, vrs.as_ptr(), vrs.len(), values.as_ptr()), "fmi2SetReal");
                }
                5 => {
                    let vrs = bytes.vrs();
                    let mut values = vec![0; vrs.len()];
                    check(fmi2GetInteger(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()), "fmi2GetInteger");
                    let values: Vec<c_int> = vrs.iter().map(|_| c_int::from(bytes.u8().unwrap_or(0) as i8)).collect();
                    check(fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), values.as_ptr()), "fmi2SetInteger");
                }
                6 => {
                    let vrs = bytes.vrs();
                    let mut values = vec![0; vrs.len()];
                    check(fmi2GetBoolean(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()), "fmi2GetBoolean");
                    let strings = [c"smooth".as_ptr(), null()];
                    check(fmi2SetString(c, vrs.as_ptr(), vrs.len().min(2), strings.as_ptr()), "fmi2SetString");
                }
                7 => {
                    let vrs = [0u32];
                    let s = check(fmi2GetReal(c, vrs.as_ptr(), 1, null_mut()), "fmi2GetReal");
                    assert_eq!(s, ERROR, "fmi2GetReal into a null array was not refused");
                }
                8 => {
                    let s = fmi2Terminate(c);
                    track(&mut phase, s, "fmi2Terminate", &[Stepping, Initializing], Some(Terminated));
                }
                9 => {
                    let s = check(fmi2Reset(c), "fmi2Reset");
                    phase = if s < 2 { Some(Instantiated) } else { None };
                }
                10 => {
                    let mut state = null_mut();
                    if check(fmi2GetFMUstate(c, &mut state), "fmi2GetFMUstate") < 2 {
                        states.push(state);
                    }
                }
                11 => {
                    if let Some(&state) = states.get(usize::from(bytes.u8().unwrap_or(0)) % states.len().max(1)) {
                        // The standard leaves open whether a state saved in another phase
                        // brings its phase back: from here on the phase is unknown.
                        check(fmi2SetFMUstate(c, state), "fmi2SetFMUstate");
                        phase = None;
                    }
                }
                12 => {
                    if !states.is_empty() {
                        let mut state = states.swap_remove(usize::from(bytes.u8().unwrap_or(0)) % states.len());
                        check(fmi2FreeFMUstate(c, &mut state), "fmi2FreeFMUstate");
                    }
                }
                _ => {
                    let vrs = [0u32];
                    let s = check(fmi2SetReal(c, vrs.as_ptr(), 1, null()), "fmi2SetReal");
                    assert_eq!(s, ERROR, "fmi2SetReal from a null array was not refused");
                }
            }
        }
    }
    // SAFETY: `c` is live; each held state is freed once, then the instance (a second time only
    // to check that the export layer refuses a dead instance).
    unsafe {
        for mut state in states {
            check(fmi2FreeFMUstate(c, &mut state), "fmi2FreeFMUstate");
        }
        fmi2FreeInstance(c);
        if free_twice {
            fmi2FreeInstance(c);
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut bytes = Bytes(data);
    match bytes.u8() {
        Some(v) if v % 2 == 0 => fmi3(&mut bytes, v == 254),
        Some(v) => fmi2(&mut bytes, v == 255),
        None => {}
    }
});
