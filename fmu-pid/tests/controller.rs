//! The tests every controller FMU passes (`fmu-controller/tests/shared/mod.rs`).

#[path = "../../fmu-controller/tests/shared/mod.rs"]
mod shared;

controller_tests!(quadfmi_fmu_pid::PidControllerFmu);
