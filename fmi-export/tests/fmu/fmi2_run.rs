//! A correct FMI 2.0 run against the analytic solution.

use std::ptr::null;

use quadfmi_fmi_export::description::fmi2_xml;
use quadfmi_fmi_export::fmi2::{Fmi2Status, FMI2_CO_SIMULATION, FMI2_FALSE, FMI2_TRUE};

use crate::importer::{cstr, fmi2_callbacks, parse, value_refs, Log};
use crate::model::{Dahlquist, TOKEN};
use crate::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance, fmi2GetReal,
    fmi2Instantiate, fmi2SetReal, fmi2SetupExperiment, fmi2Terminate,
};

#[test]
fn run_matches_the_analytic_solution() {
    let refs = value_refs(&parse(&fmi2_xml::<Dahlquist>()));
    let log = Log::new();
    let callbacks = fmi2_callbacks(&log);
    let (name, guid) = (cstr("dq"), cstr(TOKEN));
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            null(),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        );
        assert!(!c.is_null(), "{:?}", log.entries());
        let (k, x0, u): (f64, f64, f64) = (2.0, 1.5, 0.5);
        let vrs = [refs["k"], refs["x0"]];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 2, [k, x0].as_ptr()), Fmi2Status::Ok);
        assert_eq!(fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 1.0), Fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
        assert_eq!(fmi2SetReal(c, &refs["u"], 1, &u), Fmi2Status::Ok);
        let h = 0.1;
        let mut t = 0.0;
        for _ in 0..10 {
            assert_eq!(fmi2DoStep(c, t, h, FMI2_TRUE), Fmi2Status::Ok, "{:?}", log.entries());
            t += h;
        }
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(c, &refs["x"], 1, &mut x), Fmi2Status::Ok);
        let analytic = u / k + (x0 - u / k) * (-k * t).exp();
        assert!((x - analytic).abs() < 1e-12, "x = {x}, analytic {analytic}");
        let mut y = [0.0; 3];
        let y_vrs = [refs["y[1]"], refs["y[2]"], refs["y[3]"]];
        assert_eq!(fmi2GetReal(c, y_vrs.as_ptr(), 3, y.as_mut_ptr()), Fmi2Status::Ok);
        assert_eq!(y, [x, 2.0 * x, x + u]);
        // Elements of the block of outputs in any order, some of them consecutive there.
        let vrs = [refs["mat[2,2]"], refs["y[3]"], refs["mat[1,1]"], refs["mat[1,2]"], refs["x"], refs["y[1]"]];
        let mut some = [0.0; 6];
        assert_eq!(fmi2GetReal(c, vrs.as_ptr(), 6, some.as_mut_ptr()), Fmi2Status::Ok);
        assert_eq!(some, [2.0, x + u, x, k, x, x]);
        let mut time = 0.0;
        assert_eq!(fmi2GetReal(c, &0, 1, &mut time), Fmi2Status::Ok);
        assert_eq!(time, t);
        assert_eq!(fmi2Terminate(c), Fmi2Status::Ok);
        fmi2FreeInstance(c);
    }
    assert!(log.entries().iter().all(|e| e.status == 0), "{:?}", log.entries());
}
