//! The variable table keeps no heap memory (`fmu-controller/tests/shared/mod.rs`), alone in
//! its test binary.

#[path = "../../fmu-controller/tests/shared/mod.rs"]
mod shared;

table_memory_test!(quadfmi_fmu_pid::PidControllerFmu);
