//! A correct FMI 3.0 run against the analytic solution, arrays included.

use quadfmi_fmi_export::fmi3::Fmi3Status;

use crate::drive::{fmi3_new, fmi3_reals, fmi3_start, fmi3_step, refs3};
use crate::importer::Log;
use crate::*;

#[test]
fn run_matches_the_analytic_solution() {
    let refs = refs3();
    let log = Log::new();
    let instance = fmi3_new(&log);
    let (k, x0, u): (f64, f64, f64) = (0.5, -2.0, 1.25);
    unsafe {
        let vrs = [refs["k"], refs["x0"]];
        assert_eq!(fmi3SetFloat64(instance, vrs.as_ptr(), 2, [k, x0].as_ptr(), 2), Fmi3Status::Ok);
        fmi3_start(instance);
        assert_eq!(fmi3SetFloat64(instance, &refs["u"], 1, &u, 1), Fmi3Status::Ok);
        let h = 0.125; // exactly representable: t + h accumulates without rounding
        let mut t = 0.0;
        for _ in 0..8 {
            let (status, last) = fmi3_step(instance, t, h);
            assert_eq!(status, Fmi3Status::Ok, "{:?}", log.entries());
            t += h;
            assert_eq!(last, t);
        }
        let x = fmi3_reals(instance, refs["x"], 1)[0];
        let analytic = u / k + (x0 - u / k) * (-k * t).exp();
        assert!((x - analytic).abs() < 1e-12, "x = {x}, analytic {analytic}");
        assert_eq!(fmi3_reals(instance, refs["y"], 3), vec![x, 2.0 * x, x + u]);
        // Matrix elements come row-major.
        assert_eq!(fmi3_reals(instance, refs["mat"], 4), vec![x, k, u, 2.0]);
        // Several arrays in one call, with time.
        let vrs = [refs["time"], refs["y"], refs["x"]];
        let mut all = [0.0; 5];
        assert_eq!(fmi3GetFloat64(instance, vrs.as_ptr(), 3, all.as_mut_ptr(), 5), Fmi3Status::Ok);
        assert_eq!(all, [t, x, 2.0 * x, x + u, x]);
        // Outputs alone come from the model's block, in any order, whole or element-wise.
        let vrs = [refs["mat"], refs["x"], refs["y"]];
        let mut outputs = [0.0; 8];
        assert_eq!(fmi3GetFloat64(instance, vrs.as_ptr(), 3, outputs.as_mut_ptr(), 8), Fmi3Status::Ok);
        assert_eq!(outputs, [x, k, u, 2.0, x, x, 2.0 * x, x + u]);
        // Inputs alone go into the block the model lends, in any order.
        let vrs = [refs["hold"], refs["u"]];
        assert_eq!(fmi3SetFloat64(instance, vrs.as_ptr(), 2, [7.0, 8.0, 3.0 * u].as_ptr(), 3), Fmi3Status::Ok);
        assert_eq!(fmi3_reals(instance, refs["hold"], 2), [7.0, 8.0]);
        assert_eq!(fmi3_reals(instance, refs["y"], 3), [x, 2.0 * x, x + 3.0 * u]);
        let mut steps = 0;
        assert_eq!(fmi3GetInt32(instance, &refs["steps"], 1, &mut steps, 1), Fmi3Status::Ok);
        assert_eq!(steps, 8);
        assert_eq!(fmi3Terminate(instance), Fmi3Status::Ok);
        fmi3FreeInstance(instance);
    }
    assert!(log.entries().is_empty(), "{:?}", log.entries());
}

#[test]
fn euler_substeps_converge_to_the_exact_step() {
    // Explicit Euler's error over one step shrinks like 1/n: checks Int32 and Boolean sets.
    let refs = refs3();
    let log = Log::new();
    let error = |n: i32| unsafe {
        let instance = fmi3_new(&log);
        let exact = [false];
        assert_eq!(fmi3SetBoolean(instance, &refs["exact"], 1, exact.as_ptr(), 1), Fmi3Status::Ok);
        assert_eq!(fmi3SetInt32(instance, &refs["substeps"], 1, &n, 1), Fmi3Status::Ok);
        fmi3_start(instance);
        assert_eq!(fmi3_step(instance, 0.0, 1.0).0, Fmi3Status::Ok);
        let x = fmi3_reals(instance, refs["x"], 1)[0];
        fmi3FreeInstance(instance);
        (x - (-1.0f64).exp()).abs()
    };
    let (e10, e100) = (error(10), error(100));
    assert!((e10 / e100 - 10.0).abs() < 0.7, "e10 = {e10}, e100 = {e100}");
    assert!(log.entries().is_empty(), "{:?}", log.entries());
}
