//! The adapter through the `Model` trait, as the export layer drives it.

use std::path::Path;

use quadfmi_fmi_export::{InstanceContext, Model};
use quadfmi_quadrotor::vehicle::{Vehicle, RPM, THESIS_CT};

use crate::variables::{Var, VARIABLES};
use crate::PlantFmu;

fn fresh() -> PlantFmu {
    match PlantFmu::new(&InstanceContext::default()) {
        Ok(m) => m,
        Err(e) => panic!("new failed: {e}"),
    }
}

fn get(m: &mut PlantFmu, var: Var, i: usize) -> f64 {
    match m.get_f64(var, i) {
        Ok(v) => v,
        Err(e) => panic!("get {var:?}[{i}]: {e}"),
    }
}

fn set(m: &mut PlantFmu, var: Var, i: usize, value: f64) {
    if let Err(e) = m.set_f64(var, i, value) {
        panic!("set {var:?}[{i}] = {value}: {e}");
    }
}

fn initialise(m: &mut PlantFmu) {
    if let Err(e) = m.enter_initialization(0.0, None).and_then(|()| m.exit_initialization()) {
        panic!("initialisation failed: {e}");
    }
}

fn steps(m: &mut PlantFmu, h: f64, n: usize) {
    for k in 0..n {
        if let Err(e) = m.do_step(k as f64 * h, h) {
            panic!("step {k}: {e}");
        }
    }
}

fn hover_speed() -> f64 {
    Vehicle::default().hover_speed()
}

#[test]
fn committed_model_descriptions_are_up_to_date() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/QuadrotorPlant");
    if let Err(e) = quadfmi_fmi_export::description::check_committed::<PlantFmu>(&dir) {
        panic!("{e}");
    }
}

#[test]
fn defaults_are_the_thesis_vehicle() {
    let mut m = fresh();
    assert_eq!(get(&mut m, Var::M, 0), 1.5);
    assert_eq!(get(&mut m, Var::J, 8), 0.149);
    assert_eq!(get(&mut m, Var::J, 1), 0.0);
    assert_eq!(get(&mut m, Var::CT, 0), THESIS_CT);
    assert!((get(&mut m, Var::WMax, 0) / RPM - 8000.0).abs() < 1e-9);
    assert_eq!(get(&mut m, Var::Dt, 0), 1e-3);
    assert_eq!(m.get_i32(Var::Layout, 0), Ok(0));
    assert_eq!(m.get_bool(Var::WindEnable, 0), Ok(false));
    assert_eq!(get(&mut m, Var::Chi, 2), 25e-3);
}

#[test]
fn outputs_read_during_initialisation_show_the_initial_state() {
    let mut m = fresh();
    let _ = m.enter_initialization(0.0, Some(30.0));
    set(&mut m, Var::X0, 2, -4.0);
    set(&mut m, Var::Rpy0, 2, std::f64::consts::FRAC_PI_2);
    assert_eq!(get(&mut m, Var::X, 2), -4.0);
    // Yaw 90°: body x points along inertial y. Row-major R: R[1,2] is element 1.
    assert!((get(&mut m, Var::R, 1) + 1.0).abs() < 1e-15);
    assert!((get(&mut m, Var::R, 3) - 1.0).abs() < 1e-15);
    assert!((get(&mut m, Var::Rpy, 2) - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!((get(&mut m, Var::RMeas, 3) - 1.0).abs() < 1e-15);
    // q = (cos 45°, 0, 0, sin 45°)
    assert!((get(&mut m, Var::Q, 3) - 0.5f64.sqrt()).abs() < 1e-15);
    // A change during initialisation shows up at once.
    set(&mut m, Var::X0, 2, -5.0);
    assert_eq!(get(&mut m, Var::X, 2), -5.0);
    assert_eq!(m.exit_initialization(), Ok(()));
    assert_eq!(get(&mut m, Var::X, 2), -5.0);
}

#[test]
fn hover_through_the_model_interface() {
    let mut m = fresh();
    for i in 0..4 {
        set(&mut m, Var::RotorSpeedCmd, i, hover_speed());
    }
    set(&mut m, Var::X0, 2, -1.0);
    initialise(&mut m);
    assert!((get(&mut m, Var::Thrust, 0) - 1.5 * 9.81).abs() < 1e-12);
    steps(&mut m, 0.01, 1000);
    for (i, x0) in [0.0, 0.0, -1.0].into_iter().enumerate() {
        assert!((get(&mut m, Var::X, i) - x0).abs() < 1e-9);
    }
}

#[test]
fn rotor_outputs_follow_the_command_at_once() {
    let mut m = fresh();
    initialise(&mut m);
    set(&mut m, Var::RotorSpeedCmd, 2, 500.0);
    assert_eq!(get(&mut m, Var::RotorSpeed, 2), 500.0);
    let thrust = THESIS_CT * 500.0 * 500.0;
    assert!((get(&mut m, Var::RotorThrust, 2) - thrust).abs() < 1e-15 * thrust);
    assert!((get(&mut m, Var::Thrust, 0) - thrust).abs() < 1e-15 * thrust);
    // Beyond w_max the command is clamped.
    set(&mut m, Var::RotorSpeedCmd, 2, 1e4);
    assert!((get(&mut m, Var::RotorSpeed, 2) / RPM - 8000.0).abs() < 1e-9);
}

fn refusal(change: impl FnOnce(&mut PlantFmu)) -> String {
    let mut m = fresh();
    let _ = m.enter_initialization(0.0, None);
    change(&mut m);
    match m.exit_initialization() {
        Err(e) => e.message,
        Ok(()) => String::from("(accepted)"),
    }
}

/// The refusal of setting `var[i]` to `value` before initialisation, with the value kept
/// unchanged; "(accepted)" if it was taken.
fn refused_when_set(var: Var, i: usize, value: f64) -> String {
    let mut m = fresh();
    let before = get(&mut m, var, i);
    match m.set_f64(var, i, value) {
        Err(e) => {
            assert_eq!(get(&mut m, var, i).to_bits(), before.to_bits(), "{var:?}[{i}] changed");
            e.message
        }
        Ok(()) => String::from("(accepted)"),
    }
}

#[test]
fn a_parameter_invalid_on_its_own_is_refused_when_set_by_name_and_value() {
    assert_eq!(refused_when_set(Var::M, 0, -1.0), "parameter 'm' = -1: must be > 0");
    assert_eq!(refused_when_set(Var::M, 0, 1e-300), "parameter 'm' = 1e-300: must be in [1e-4, 1e5] kg");
    assert!(refused_when_set(Var::J, 0, -0.082).starts_with("parameter 'J[1,1]' = -0.082"));
    assert_eq!(refused_when_set(Var::TauM, 0, -0.1), "parameter 'tau_m' = -0.1: must be >= 0");
    assert!(refused_when_set(Var::Dt, 0, 1e-9).starts_with("parameter 'dt' = 1e-9: must be >= 1e-6 s"));
    assert!(refused_when_set(Var::NoiseRpy, 1, -0.005).starts_with("parameter 'noise_rpy[2]' = -0.005"));
    assert!(refused_when_set(Var::X0, 2, -2e6).starts_with("parameter 'x0[3]' = -2000000"));
    assert_eq!(refused_when_set(Var::M, 0, 2.0), "(accepted)");
    // Rules between parameters are no reason to refuse one of them as it is set.
    assert_eq!(refused_when_set(Var::J, 1, 0.01), "(accepted)");
    assert_eq!(refused_when_set(Var::SensorPeriod, 0, 1e-4), "(accepted)");
    let mut m = fresh();
    let layout = m.get_i32(Var::Layout, 0).ok();
    assert_eq!(
        m.set_i32(Var::Layout, 0, 3).map_err(|e| e.message),
        Err("parameter 'layout' = 3: must be 0 (plus), 1 (X) or 2 (X from the front-left rotor)".into())
    );
    assert_eq!(m.get_i32(Var::Layout, 0).ok(), layout);
    assert!(matches!(m.set_i32(Var::WindSpec, 0, -1), Err(e) if e.message.starts_with("parameter 'wind_spec' = -1")));
    assert_eq!(m.get_i32(Var::WindSpec, 0).ok(), Some(0));
    // Every start value passes, and the instance goes on after a refusal.
    initialise(&mut m);
}

#[test]
fn rules_between_parameters_are_checked_at_the_end_of_initialisation() {
    assert!(refusal(|m| set(m, Var::J, 1, 0.01)).contains("'J'"));
    assert!(refusal(|m| set(m, Var::WMin, 0, 2000.0)).starts_with("parameter 'w_max'"));
    assert_eq!(
        refusal(|m| set(m, Var::SensorPeriod, 0, 1e-4)),
        "parameter 'sensor_period' = 0.0001 (dt = 0.001): must be 0 (every internal step) or >= dt"
    );
    assert_eq!(refusal(|m| set(m, Var::SensorPeriod, 0, 0.0)), "(accepted)");
}

#[test]
fn outputs_read_in_initialisation_leave_rules_between_parameters_to_its_end() {
    let mut m = fresh();
    m.enter_initialization(0.0, None).unwrap();
    set(&mut m, Var::SensorPeriod, 0, 1e-4);
    set(&mut m, Var::J, 1, 0.01);
    set(&mut m, Var::X0, 2, -1.5);
    // The initial state of the parameters as set, for a master that reads it now.
    assert_eq!(get(&mut m, Var::X, 2), -1.5);
    assert_eq!(get(&mut m, Var::XMeas, 2), -1.5);
    let err = m.exit_initialization().unwrap_err();
    assert!(err.message.starts_with("parameter 'J' = [[0.082, 0.01, 0]"), "{}", err.message);
    set(&mut m, Var::J, 1, 0.0);
    let err = m.exit_initialization().unwrap_err();
    assert!(err.message.starts_with("parameter 'sensor_period' = 0.0001 (dt = 0.001)"), "{}", err.message);
    set(&mut m, Var::SensorPeriod, 0, 0.0);
    m.exit_initialization().unwrap();
}

#[test]
fn a_step_of_too_many_internal_steps_is_an_error_naming_dt() {
    let mut m = fresh();
    set(&mut m, Var::Dt, 0, 1e-6);
    initialise(&mut m);
    let err = m.do_step(0.0, 2.0).map_err(|e| e.message);
    assert!(
        matches!(&err, Err(e) if e.starts_with("a communication step of 2 s needs 2.000e6 internal steps of dt = 0.000001 s, more than the 1000000")),
        "{err:?}"
    );
    assert!(get(&mut m, Var::X, 2) == 0.0);
}

#[test]
fn a_diverged_state_is_an_error_naming_it_and_nothing_changes() {
    let mut m = fresh();
    set(&mut m, Var::V0, 2, 9999.995);
    initialise(&mut m);
    let before = get(&mut m, Var::X, 2);
    let err = m.do_step(0.0, 0.01).map_err(|e| e.message);
    assert!(
        matches!(&err, Err(e) if e.starts_with("the plant state diverged: v = [0e0, 0e0, 1.0000") && e.ends_with("(at t = 0.001 s)")),
        "{err:?}"
    );
    assert_eq!(get(&mut m, Var::X, 2), before);
}

#[test]
fn a_non_finite_state_is_an_error_and_nothing_changes() {
    let mut m = fresh();
    for i in 0..4 {
        set(&mut m, Var::RotorSpeedCmd, i, hover_speed());
    }
    set(&mut m, Var::Omega0, 0, 0.5);
    initialise(&mut m);
    steps(&mut m, 0.01, 3);
    let before: Vec<f64> = (0..3).map(|i| get(&mut m, Var::Omega, i)).collect();
    set(&mut m, Var::TorqueExt, 0, 1e308);
    let err = m.do_step(0.03, 0.01);
    assert!(matches!(&err, Err(e) if e.message.contains("non-finite") && !e.discard), "{err:?}");
    let after: Vec<f64> = (0..3).map(|i| get(&mut m, Var::Omega, i)).collect();
    assert_eq!(before, after);
}

#[test]
fn tunable_wind_gain_and_disturbance_act_after_initialisation() {
    let mut m = fresh();
    let _ = m.set_bool(Var::WindEnable, 0, true);
    set(&mut m, Var::WindMean, 0, 3.0);
    initialise(&mut m);
    // 6.1e-3 × 3² = 0.0549 N along the wind.
    assert!((get(&mut m, Var::WindForce, 0) - 0.0549).abs() < 1e-15);
    set(&mut m, Var::WindGain, 0, 10.0);
    assert!((get(&mut m, Var::WindForce, 0) - 0.549).abs() < 1e-14);
    assert_eq!(get(&mut m, Var::WindGain, 0), 10.0);
    // A refused tunable value leaves the previous one.
    assert!(m.set_f64(Var::WindGain, 0, -1.0).is_err());
    assert_eq!(get(&mut m, Var::WindGain, 0), 10.0);
    // A disturbance yaw torque spins the vehicle up at τ/Jzz.
    set(&mut m, Var::TorqueDist, 2, 0.149);
    steps(&mut m, 0.01, 10);
    assert!((get(&mut m, Var::Omega, 2) - 0.1).abs() < 1e-12);
}

#[test]
fn seeds_select_the_noise_and_state_round_trips_through_serialisation() {
    let run = |seed: i32| {
        let mut m = fresh();
        let _ = m.set_i32(Var::Seed, 0, seed);
        set(&mut m, Var::NoiseX, 0, 0.01);
        set(&mut m, Var::SensorPeriod, 0, 0.0);
        initialise(&mut m);
        steps(&mut m, 0.01, 5);
        m
    };
    let mut a = run(1);
    let mut b = run(2);
    let xa = get(&mut a, Var::XMeas, 0);
    assert_ne!(xa, get(&mut b, Var::XMeas, 0));
    assert!(xa.abs() <= 0.01 && get(&mut a, Var::XMeas, 1) == 0.0);
    // Serialise mid-run, restore, and continue: the same numbers as the original.
    let bytes = postcard::to_allocvec(&a).unwrap_or_default();
    let mut restored: PlantFmu = match postcard::from_bytes(&bytes) {
        Ok(m) => m,
        Err(e) => panic!("deserialise: {e}"),
    };
    assert_eq!(get(&mut restored, Var::XMeas, 0), xa);
    steps(&mut a, 0.01, 5);
    steps(&mut restored, 0.01, 5);
    assert_eq!(get(&mut a, Var::XMeas, 0).to_bits(), get(&mut restored, Var::XMeas, 0).to_bits());
}

#[test]
fn the_blocks_agree_with_element_access() {
    use quadfmi_fmi_export::{BlockLayout, Causality};
    let (outputs, inputs) =
        (BlockLayout::new(VARIABLES, Causality::Output), BlockLayout::new(VARIABLES, Causality::Input));
    let mut m = fresh();
    set(&mut m, Var::Rpy0, 0, 0.3);
    set(&mut m, Var::Rpy0, 1, -0.2);
    set(&mut m, Var::Rpy0, 2, 1.1);
    initialise(&mut m);
    let speeds = [0.9, 1.0, 1.1, 1.05].map(|f| f * hover_speed());
    let at = inputs.range(Var::RotorSpeedCmd).expect("rotor_speed_cmd is an input");
    m.f64_inputs(&inputs).expect("a block")[at].copy_from_slice(&speeds);
    if let Err(e) = m.f64_inputs_written(&inputs) {
        panic!("set rotor_speed_cmd: {e}");
    }
    steps(&mut m, 1e-3, 50);
    for (i, &speed) in speeds.iter().enumerate() {
        assert_eq!(get(&mut m, Var::RotorSpeedCmd, i), speed);
    }
    // The block of outputs is every Float64 output of the table in order, each equal to the
    // same output read element by element (row-major for the rotation matrices, which are not
    // symmetric here).
    let float_outputs = || {
        VARIABLES.iter().filter(|v| v.causality == Causality::Output && v.ty == quadfmi_fmi_export::VarType::Float64)
    };
    let one_by_one: Vec<f64> =
        float_outputs().flat_map(|v| (0..v.len()).map(|i| get(&mut m, v.id, i)).collect::<Vec<_>>()).collect();
    match m.f64_outputs(&outputs) {
        Ok(Some(block)) => assert_eq!(block, one_by_one.as_slice()),
        other => panic!("no block of outputs: {other:?}"),
    }
    // The block of inputs is all of them in table order, and what is written into it arrives.
    let input_vars: Vec<_> = VARIABLES.iter().filter(|v| v.causality == Causality::Input).collect();
    let current: Vec<f64> =
        input_vars.iter().flat_map(|v| (0..v.len()).map(|i| get(&mut m, v.id, i)).collect::<Vec<_>>()).collect();
    let lent = m.f64_inputs(&inputs).map(|block| block.to_vec());
    assert_eq!(lent.as_deref(), Some(current.as_slice()));
    let written: Vec<f64> = (0..current.len()).map(|k| k as f64 + 100.0).collect();
    m.f64_inputs(&inputs).expect("a block").copy_from_slice(&written);
    if let Err(e) = m.f64_inputs_written(&inputs) {
        panic!("written inputs: {e}");
    }
    let now: Vec<f64> =
        input_vars.iter().flat_map(|v| (0..v.len()).map(|i| get(&mut m, v.id, i)).collect::<Vec<_>>()).collect();
    assert_eq!(now, written);
    // Written inputs reach the running plant: the outputs that feed through change at once.
    let thrust = outputs.range(Var::Thrust).expect("thrust is an output");
    let new_thrust = m.f64_outputs(&outputs).ok().flatten().map(|block| block[thrust.start]);
    assert_ne!(new_thrust, Some(one_by_one[thrust.start]));
    // Element 2 of R (row-major) is row 1, column 2 of R(q); R is not symmetric here.
    let q = nalgebra::Vector4::from_fn(|i, _| get(&mut m, Var::Q, i));
    let r = quadfmi_quadrotor::plant::rigid_body::rotation(&q);
    assert!((get(&mut m, Var::R, 1) - r[(0, 1)]).abs() < 1e-15);
    assert!((r[(0, 1)] - r[(1, 0)]).abs() > 1e-3);
    assert!(m.get_f64(Var::R, 9).is_err());
}

#[test]
fn aerodynamic_parameters_reach_the_plant_and_its_force_outputs() {
    use quadfmi_quadrotor::plant::aero::RotorAero;
    use quadfmi_quadrotor::plant::{Plant, PlantInputs, PlantParams};
    let mut m = fresh();
    let _ = m.enter_initialization(0.0, None);
    let cmd = [450.0, 470.0, 460.0, 480.0];
    for (i, w) in cmd.iter().enumerate() {
        set(&mut m, Var::RotorSpeedCmd, i, *w);
    }
    set(&mut m, Var::V0, 0, 3.0);
    set(&mut m, Var::Omega0, 2, 0.5);
    set(&mut m, Var::Rpy0, 0, 0.1);
    set(&mut m, Var::X0, 2, -0.2);
    for (i, c) in [5e-3, 5e-3, 1e-2].iter().enumerate() {
        set(&mut m, Var::DragBody, i, *c);
    }
    set(&mut m, Var::RotorDragXy, 0, 1.19e-4);
    set(&mut m, Var::RotorDragZ, 0, 2.32e-4);
    set(&mut m, Var::TranslationalLift, 0, 3.39e-3);
    set(&mut m, Var::FlapMoment, 0, 1e-6);
    assert_eq!(m.set_bool(Var::GroundEffect, 0, true), Ok(()));
    set(&mut m, Var::GroundZ, 0, 0.1);
    set(&mut m, Var::RotorRadius, 0, 0.12);
    assert_eq!(m.set_i32(Var::Layout, 0, 2), Ok(()));
    // The same plant built natively.
    let mut params = PlantParams::default();
    params.v0.x = 3.0;
    params.omega0.z = 0.5;
    params.rpy0.x = 0.1;
    params.x0.z = -0.2;
    params.vehicle.layout = quadfmi_quadrotor::vehicle::Layout::XFrontLeft;
    params.aero = RotorAero {
        drag_body: nalgebra::Vector3::new(5e-3, 5e-3, 1e-2),
        rotor_drag_xy: 1.19e-4,
        rotor_drag_z: 2.32e-4,
        translational_lift: 3.39e-3,
        flap_moment: 1e-6,
    };
    params.ground.enable = true;
    params.ground.ground_z = 0.1;
    params.ground.rotor_radius = 0.12;
    let inputs = PlantInputs { rotor_speed_cmd: nalgebra::Vector4::from(cmd), ..PlantInputs::default() };
    let native = Plant::new(params.clone(), inputs.clone(), 0.0).expect("valid").outputs();
    for i in 0..3 {
        assert_eq!(get(&mut m, Var::ForceBody, i), native.force_body[i], "force_body[{}]", i + 1);
        assert_eq!(get(&mut m, Var::MomentBody, i), native.moment_body[i], "moment_body[{}]", i + 1);
    }
    // The aerodynamics are there: not the bare thrust.
    assert!((native.force_body.x).abs() > 1e-2);
    // Held over the internal step, as the native plant holds them, and not as it does at every stage.
    assert_eq!(m.get_bool(Var::AeroHold, 0), Ok(false));
    assert_eq!(m.set_bool(Var::AeroHold, 0, true), Ok(()));
    assert_eq!(m.get_bool(Var::AeroHold, 0), Ok(true));
    assert_eq!(m.exit_initialization(), Ok(()));
    assert_eq!(m.do_step(0.0, 1e-3), Ok(()));
    let stepped = |aero_hold: bool| {
        let mut p = Plant::new(PlantParams { aero_hold, ..params.clone() }, inputs.clone(), 0.0).expect("valid");
        p.step(1e-3).expect("step");
        p.state().v
    };
    let (held, every_stage) = (stepped(true), stepped(false));
    for i in 0..3 {
        assert_eq!(get(&mut m, Var::V, i), held[i], "v[{}]", i + 1);
    }
    assert!(held != every_stage);
    assert!(refused_when_set(Var::RotorDragXy, 0, -1.0).starts_with("parameter 'rotor_drag_xy' = -1"));
    assert!(refused_when_set(Var::RotorRadius, 0, 0.0).starts_with("parameter 'rotor_radius' = 0"));
}
