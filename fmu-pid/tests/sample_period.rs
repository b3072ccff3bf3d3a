//! A sample period that cannot work is refused where the importer can be told: as it is set
//! (below a microsecond), and at a step that would commit more samples than one step may.

use fmi_export::{InstanceContext, Model};
use fmu_controller::ControllerVar;
use fmu_pid::PidControllerFmu;

fn fresh() -> PidControllerFmu {
    PidControllerFmu::new(&InstanceContext::default()).unwrap()
}

#[test]
fn a_sample_period_below_a_microsecond_is_refused_when_set_and_not_applied() {
    for (bad, shown) in [(1e-10, "1e-10"), (1e-308, "1e-308"), (0.0, "0"), (-0.02, "-0.02")] {
        let mut fmu = fresh();
        let err = fmu.set_f64(ControllerVar::SamplePeriod, 0, bad).unwrap_err();
        assert_eq!(err.message, format!("parameter 'sample_period' = {shown}: must be finite and >= 1e-6 s"));
        assert_eq!(fmu.get_f64(ControllerVar::SamplePeriod, 0).unwrap(), 0.02);
    }
    let mut fmu = fresh();
    fmu.set_f64(ControllerVar::SamplePeriod, 0, 1e-6).unwrap();
    fmu.enter_initialization(0.0, None).unwrap();
    fmu.exit_initialization().unwrap();
}

#[test]
fn a_step_holding_more_than_a_million_samples_is_an_error_naming_sample_period() {
    let mut fmu = fresh();
    fmu.set_f64(ControllerVar::SamplePeriod, 0, 1e-6).unwrap();
    fmu.enter_initialization(0.0, None).unwrap();
    fmu.exit_initialization().unwrap();
    // 0.5 s is 500000 samples of 1 µs: taken.
    fmu.do_step(0.0, 0.5).unwrap();
    let err = fmu.do_step(0.5, 2.0).unwrap_err();
    assert_eq!(
        err.message,
        "a communication step of 2 s holds 2000000 samples of sample_period = 0.000001 s, more than the 1000000 \
         one step may take (raise sample_period or shorten the communication step)"
    );
    assert!(!err.discard);
}
