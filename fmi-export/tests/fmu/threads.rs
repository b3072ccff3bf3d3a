//! Instances share nothing: two instances stepping on two threads at once give exactly what
//! each gives alone.

use quadfmi_fmi_export::fmi2::{Fmi2Status, FMI2_TRUE};

use crate::drive::{fmi2_new, fmi2_real, fmi2_start, refs2};
use crate::importer::Log;
use crate::*;

/// 2000 steps of an instance with decay rate `k` and input sin(t); x after each step.
fn trajectory(k: f64) -> Vec<u64> {
    let refs = refs2();
    let log = Log::new();
    let c = fmi2_new(&log);
    let mut out = Vec::with_capacity(2000);
    unsafe {
        assert_eq!(fmi2SetReal(c, &refs["k"], 1, &k), Fmi2Status::Ok);
        fmi2_start(c);
        let h = 1.0 / 2000.0;
        let mut t: f64 = 0.0;
        for _ in 0..2000 {
            assert_eq!(fmi2SetReal(c, &refs["u"], 1, &(10.0 * t).sin()), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, t, h, FMI2_TRUE), Fmi2Status::Ok, "{:?}", log.entries());
            t += h;
            out.push(fmi2_real(c, refs["x"]).to_bits());
        }
        fmi2FreeInstance(c);
    }
    out
}

#[test]
fn two_threads_equal_one() {
    let alone = (trajectory(0.5), trajectory(4.0));
    let a = std::thread::spawn(|| trajectory(0.5));
    let b = std::thread::spawn(|| trajectory(4.0));
    let together = (a.join().unwrap(), b.join().unwrap());
    assert_eq!(together, alone);
    assert_ne!(alone.0, alone.1, "different parameters give different runs");
}
