//! Whole-plant tests against physics: equilibria, exact solutions, conservation laws,
//! sign conventions, and the bookkeeping of steps, randomness and failures.

// Tests start from the defaults and change what each one is about, one field at a time.
#![allow(clippy::field_reassign_with_default)]

use super::*;
use crate::vehicle::{Layout, Vehicle};

fn plant(params: PlantParams, cmd: Vector4<f64>) -> Plant {
    let inputs = PlantInputs { rotor_speed_cmd: cmd, ..PlantInputs::default() };
    match Plant::new(params, inputs, 0.0) {
        Ok(p) => p,
        Err(e) => panic!("test parameters refused: {e}"),
    }
}

fn run(p: &mut Plant, h: f64, steps: usize) {
    for _ in 0..steps {
        if let Err(e) = p.step(h) {
            panic!("step failed: {e}");
        }
    }
}

fn hover_cmd(v: &Vehicle) -> Vector4<f64> {
    Vector4::repeat(v.hover_speed())
}

#[test]
fn hover_at_the_hover_speed_holds_position() {
    for layout in [Layout::Plus, Layout::X] {
        for tau_m in [0.0, 0.076] {
            let mut params = PlantParams::default();
            params.vehicle.layout = layout;
            params.motor_time_constant = tau_m;
            params.x0 = Vector3::new(1.0, -2.0, -3.0);
            let cmd = hover_cmd(&params.vehicle);
            let mut p = plant(params, cmd);
            let out = p.outputs();
            // Four rotors carry the weight m g = 14.715 N.
            assert!((out.thrust - 1.5 * 9.81).abs() < 1e-12);
            run(&mut p, 0.01, 1000);
            let drift = (p.state().x - Vector3::new(1.0, -2.0, -3.0)).norm();
            assert!(drift < 1e-9, "{layout:?}, tau_m {tau_m}: drift {drift} m after 10 s");
        }
    }
}

#[test]
fn free_fall_with_rotors_off_is_g_t2_over_2() {
    let mut p = plant(PlantParams::default(), Vector4::zeros());
    // 0.0105 s = 10 internal steps and a 0.5 ms sliver: RK4 is exact for constant
    // acceleration whatever the step.
    run(&mut p, 0.0105, 200);
    let t = p.time();
    assert!((t - 2.1).abs() < 1e-12);
    assert!((p.state().x.z - 0.5 * 9.81 * t * t).abs() < 1e-10, "{}", p.state().x.z - 0.5 * 9.81 * t * t);
    assert!((p.state().v.z - 9.81 * t).abs() < 1e-11);
}

#[test]
fn communication_steps_land_exactly_and_do_not_change_the_result() {
    let mut params = PlantParams::default();
    params.omega0 = Vector3::new(0.3, -0.2, 0.5);
    params.motor_time_constant = 0.05;
    let cmd = hover_cmd(&params.vehicle) * 1.01;
    let mut a = plant(params.clone(), cmd);
    let mut b = plant(params, cmd);
    run(&mut a, 0.02, 50);
    run(&mut b, 0.001, 1000);
    // The same internal steps in the same order: bit-identical states.
    assert_eq!(a.state(), b.state());
    let t = a.time();
    a.step(0.0037).expect("a short step");
    assert_eq!(a.time(), t + 0.0037);
    assert!(a.step(0.0).is_err() && a.step(f64::NAN).is_err());
    assert!(a.step(f64::INFINITY).is_err() && a.step(-0.001).is_err());
    assert_eq!(a.time(), t + 0.0037);
}

#[test]
fn torque_free_tumbling_conserves_energy_and_angular_momentum() {
    // Rotors off: only gravity, which exerts no torque about the centre of mass. RK4's
    // relative error over 100 s at dt = 1e-3 s and |Ω| ≈ 2 rad/s is ~1e-11 (T Ω⁵ dt⁴).
    let mut params = PlantParams::default();
    params.vehicle.inertia = Matrix3::new(0.082, 0.004, -0.002, 0.004, 0.11, 0.003, -0.002, 0.003, 0.149);
    params.omega0 = Vector3::new(1.2, -0.8, 1.5);
    params.rpy0 = Vector3::new(0.3, 0.2, -1.0);
    let j = params.vehicle.inertia;
    let mut p = plant(params, Vector4::zeros());
    let energy = |p: &Plant| 0.5 * p.state().omega.dot(&(j * p.state().omega));
    let momentum = |p: &Plant| p.state().rotation() * (j * p.state().omega);
    let (e0, h0) = (energy(&p), momentum(&p));
    run(&mut p, 0.1, 1000);
    assert!(((energy(&p) - e0) / e0).abs() < 1e-9);
    assert!((momentum(&p) - h0).norm() / h0.norm() < 1e-9);
}

#[test]
fn attitude_stays_on_so3_for_an_hour_of_tumbling() {
    // 3.6e6 internal steps at 1 kHz in release builds; 1.8e5 steps of 20 ms in debug
    // builds, which are 50 times slower: the drift bound is what matters, and it comes from
    // renormalising the quaternion, not from the step size.
    let mut params = PlantParams::default();
    params.dt = if cfg!(debug_assertions) { 2e-2 } else { 1e-3 };
    params.omega0 = Vector3::new(2.0, -1.0, 3.0);
    // Without gravity: an hour of free fall would leave the position bound (at 450 s), and
    // the attitude does not depend on it.
    params.vehicle.gravity = 0.0;
    let mut p = plant(params, Vector4::zeros());
    run(&mut p, 1.0, 3600);
    let err = so3::orthogonality_error(&p.outputs().r);
    assert!(err < 1e-12, "‖RᵀR − I‖ = {err} after one hour");
    assert!((p.state().q.norm() - 1.0).abs() < 1e-14);
}

/// Body rates after 0.1 s of hover speeds plus `delta` on the `raised` rotors (1-based),
/// minus `delta` on the `lowered` ones.
fn rates_after_differential(layout: Layout, raised: &[usize], lowered: &[usize]) -> Vector3<f64> {
    let mut params = PlantParams::default();
    params.vehicle.layout = layout;
    let hover = params.vehicle.hover_speed();
    let delta = 10.0;
    let cmd = Vector4::from_fn(|i, _| {
        if raised.contains(&(i + 1)) {
            hover + delta
        } else if lowered.contains(&(i + 1)) {
            hover - delta
        } else {
            hover
        }
    });
    let mut p = plant(params, cmd);
    run(&mut p, 0.01, 10);
    p.state().omega
}

fn assert_dominant(rates: Vector3<f64>, axis: usize, what: &str) {
    assert!(rates[axis] > 0.0, "{what}: rates {rates}");
    for other in (0..3).filter(|&k| k != axis) {
        assert!(rates[other].abs() < 1e-2 * rates[axis], "{what}: rates {rates}");
    }
}

#[test]
fn differential_thrust_rolls_pitches_and_yaws_the_right_way() {
    // Body x forward, y right, z down. Raising the left rotors rolls right (+p), raising
    // the front rotors pitches nose up (+q); raising the rotors that spin about −b3
    // (counter-clockwise seen from above) yaws the body clockwise seen from above (+r).
    // Plus: 1 front, 2 right, 3 back, 4 left. X: 1 front-right, 2 back-right, 3 back-left,
    // 4 front-left. Rotors 2 and 4 spin about −b3 in both.
    assert_dominant(rates_after_differential(Layout::Plus, &[4], &[2]), 0, "plus roll");
    assert_dominant(rates_after_differential(Layout::Plus, &[1], &[3]), 1, "plus pitch");
    assert_dominant(rates_after_differential(Layout::Plus, &[2, 4], &[1, 3]), 2, "plus yaw");
    assert_dominant(rates_after_differential(Layout::X, &[3, 4], &[1, 2]), 0, "X roll");
    assert_dominant(rates_after_differential(Layout::X, &[1, 4], &[2, 3]), 1, "X pitch");
    assert_dominant(rates_after_differential(Layout::X, &[2, 4], &[1, 3]), 2, "X yaw");
}

#[test]
fn plus_layout_roll_with_only_the_left_and_right_rotors() {
    // Plus: rotor 4 (left) up and 2 (right) down, 1 and 3 at hover: a rolling moment
    // d (T4 − T2) only (plus a tiny yaw from T2 + T4 > 2 T_hover).
    let mut params = PlantParams::default();
    let h = params.vehicle.hover_speed();
    params.dt = 1e-3;
    let mut p = plant(params.clone(), Vector4::new(h, h - 10.0, h, h + 10.0));
    run(&mut p, 0.01, 10);
    let c_t = params.vehicle.c_t;
    let tau_x = params.vehicle.arm * c_t * ((h + 10.0).powi(2) - (h - 10.0).powi(2));
    // Rates grow linearly while they are small: p(t) ≈ τx t / Jxx.
    let expected = tau_x * 0.1 / 0.082;
    assert!((p.state().omega.x / expected - 1.0).abs() < 1e-3, "{} vs {expected}", p.state().omega.x);
}

#[test]
fn disturbance_torque_and_external_force_act_as_rigid_body_loads() {
    // At hover with a constant yaw torque: Ω_z = τ t / Jzz exactly (Ω × JΩ = 0 for a spin
    // about a principal axis). A constant inertial force adds F t² / (2 m).
    let mut params = PlantParams::default();
    params.torque_dist = Vector3::new(0.0, 0.0, 0.04);
    let cmd = hover_cmd(&params.vehicle);
    let mut p = plant(params, cmd);
    p.inputs.force_ext = Vector3::new(3.0, 0.0, 0.0);
    run(&mut p, 0.01, 100);
    assert!((p.state().omega.z - 0.04 / 0.149).abs() < 1e-12);
    assert!((p.state().x.x - 3.0 / (2.0 * 1.5)).abs() < 1e-10);
    // A torque input adds to the disturbance.
    p.inputs.torque_ext = Vector3::new(0.0, 0.0, -0.04);
    let r0 = p.state().omega.z;
    run(&mut p, 0.01, 10);
    assert!((p.state().omega.z - r0).abs() < 1e-12);
}

#[test]
fn gyroscopic_torque_has_the_sign_of_the_rotor_momentum() {
    // Rotors 1 and 3 (spin about +b3) faster than 2 and 4: net rotor momentum h = Jr Σ s_i ω_i
    // along +b3. Rolling at p carries h around; the rotors' dh/dt = Ω × h = −p h e2 is
    // supplied by the body, which feels +p h e2: a pitch-up torque.
    let mut params = PlantParams::default();
    params.rotor_inertia = 6e-5;
    let p = plant(params, Vector4::new(600.0, 400.0, 600.0, 400.0));
    let mut s = *p.state();
    s.omega = Vector3::new(2.0, 0.0, 0.0);
    let w = p.rotor_speed();
    let with = p.wrench(&s, &p.rotor_load(&w), &Vector3::zeros()).torque;
    let mut no_gyro = p.clone();
    no_gyro.params.rotor_inertia = 0.0;
    let without = no_gyro.wrench(&s, &no_gyro.rotor_load(&w), &Vector3::zeros()).torque;
    let expected = Vector3::new(0.0, 2.0 * 6e-5 * 400.0, 0.0);
    assert!((with - without - expected).norm() < 1e-15, "{}", with - without);
}

#[test]
fn motor_lag_reaches_63_percent_in_one_time_constant() {
    let mut params = PlantParams::default();
    params.motor_time_constant = 0.076;
    let hover = params.vehicle.hover_speed();
    let mut p = plant(params, Vector4::repeat(hover));
    p.inputs.rotor_speed_cmd = Vector4::repeat(hover + 100.0);
    // An ideal motor would jump; the lagged one still turns at hover speed.
    assert_eq!(p.outputs().rotor_speed, Vector4::repeat(hover));
    run(&mut p, 0.004, 19);
    let rise = (p.outputs().rotor_speed[0] - hover) / 100.0;
    assert!((rise - (1.0 - (-1.0f64).exp())).abs() < 1e-12, "{rise}");
}

#[test]
fn ideal_motors_feed_the_clamped_command_through() {
    let params = PlantParams::default();
    let w_max = params.vehicle.w_max;
    let mut p = plant(params, Vector4::zeros());
    p.inputs.rotor_speed_cmd = Vector4::new(100.0, 2.0 * w_max, -5.0, 300.0);
    let out = p.outputs();
    assert_eq!(out.rotor_speed, Vector4::new(100.0, w_max, 0.0, 300.0));
    let c_t = p.params().vehicle.c_t;
    assert_eq!(out.rotor_thrust[0], c_t * 100.0 * 100.0);
    assert!((out.thrust - out.rotor_thrust.sum()).abs() < 1e-15);
}

#[test]
fn mean_wind_pushes_a_hovering_vehicle_downwind() {
    let mut params = PlantParams::default();
    params.wind.enable = true;
    params.wind.mean = Vector3::new(0.0, 2.0, 0.0);
    params.wind.gain = 10.0;
    let cmd = hover_cmd(&params.vehicle);
    let mut p = plant(params, cmd);
    let out = p.outputs();
    assert_eq!(out.wind, Vector3::new(0.0, 2.0, 0.0));
    // 10 × 6.1e-3 × 2² = 0.244 N along the wind (body = inertial at level hover).
    assert!((out.wind_force - Vector3::new(0.0, 0.244, 0.0)).norm() < 1e-14);
    run(&mut p, 0.01, 100);
    // Level flight along y only: dv/dt = c (w − v)², c = gain χ_y / m, so with u = w − v,
    // u = w / (1 + c w t) and y = w t − ln(1 + c w t) / c.
    let (c, w, t) = (10.0 * 6.1e-3 / 1.5, 2.0, p.time());
    let y = w * t - (1.0 + c * w * t).ln() / c;
    assert!((p.state().x.y - y).abs() < 1e-10, "{} vs {y}", p.state().x.y);
    assert!(p.state().x.x.abs() < 1e-15 && p.state().x.z.abs() < 1e-12);
}

#[test]
fn wind_disabled_means_no_force_even_when_moving() {
    let mut params = PlantParams::default();
    params.v0 = Vector3::new(5.0, 0.0, 0.0);
    params.wind.w20 = 15.0;
    let cmd = hover_cmd(&params.vehicle);
    let p = plant(params, cmd);
    assert_eq!(p.outputs().wind, Vector3::zeros());
    assert_eq!(p.outputs().wind_force, Vector3::zeros());
}

#[test]
fn turbulence_axes_follow_the_mean_wind() {
    let a = turbulence_axes(&Vector3::new(0.0, 3.0, 1.0));
    assert!((a.column(0) - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
    assert!((a.column(1) - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-15);
    assert_eq!(a.column(2).into_owned(), Vector3::new(0.0, 0.0, 1.0));
    assert_eq!(turbulence_axes(&Vector3::zeros()), Matrix3::identity());
}

fn noisy_windy(seed: i32, noise: f64) -> PlantParams {
    let mut params = PlantParams::default();
    params.seed = seed;
    params.wind.enable = true;
    params.wind.w20 = 15.0 * 0.514_444;
    params.wind.mean = Vector3::new(1.0, 1.0, 0.0);
    params.sensors.noise_x = Vector3::repeat(noise);
    params.sensors.noise_rpy = Vector3::repeat(noise);
    params.sensors.noise_omega = Vector3::repeat(noise);
    params
}

fn trace(params: PlantParams) -> Vec<u64> {
    let cmd = hover_cmd(&params.vehicle);
    let mut p = plant(params, cmd);
    let mut out = Vec::new();
    for _ in 0..100 {
        run(&mut p, 0.01, 1);
        let o = p.outputs();
        out.extend(o.wind.iter().chain(&o.x).chain(&o.measured.x).chain(&o.measured.rpy).map(|e| e.to_bits()));
    }
    out
}

#[test]
fn same_seed_is_bit_identical_and_another_seed_differs() {
    assert_eq!(trace(noisy_windy(3, 0.005)), trace(noisy_windy(3, 0.005)));
    assert_ne!(trace(noisy_windy(3, 0.005)), trace(noisy_windy(4, 0.005)));
}

#[test]
fn reseeding_restarts_both_streams_from_the_new_seed() {
    // Two plants that differ in their seed until 0.5 s, both reseeded to 11 there: the position
    // noise they draw from then on is the same (the flights, and so the truth, differ), and a
    // third plant reseeded to another seed draws other noise.
    let cmd = hover_cmd(&Vehicle::default());
    // Sampled after every internal step, so that a measurement less the state is its noise.
    let every_step = |seed| {
        let mut params = noisy_windy(seed, 0.005);
        params.sensors.period = 0.0;
        plant(params, cmd)
    };
    let (mut a, mut b, mut c) = (every_step(3), every_step(4), every_step(3));
    let noise = |p: &Plant| p.outputs().measured.x - p.state().x;
    run(&mut a, 0.01, 50);
    run(&mut b, 0.01, 50);
    run(&mut c, 0.01, 50);
    assert_ne!(noise(&a), noise(&b));
    a.reseed(11);
    b.reseed(11);
    c.reseed(12);
    assert_eq!(a.params.seed, 11);
    for _ in 0..20 {
        run(&mut a, 0.01, 1);
        run(&mut b, 0.01, 1);
        run(&mut c, 0.01, 1);
        assert!((noise(&a) - noise(&b)).amax() < 1e-12, "{} {}", noise(&a), noise(&b));
        assert!((noise(&a) - noise(&c)).amax() > 1e-6);
    }
    assert_ne!(a.state().x, b.state().x);
}

#[test]
fn sensor_noise_does_not_change_the_wind_or_the_flight() {
    let cmd = hover_cmd(&Vehicle::default());
    let mut quiet = plant(noisy_windy(9, 0.0), cmd);
    let mut noisy = plant(noisy_windy(9, 0.005), cmd);
    run(&mut quiet, 0.01, 100);
    run(&mut noisy, 0.01, 100);
    assert_eq!(quiet.state(), noisy.state());
    assert_eq!(quiet.outputs().wind, noisy.outputs().wind);
    let (mq, mn) = (quiet.outputs().measured, noisy.outputs().measured);
    assert_eq!(mq.x, quiet.state().x);
    assert!((mn.x - mq.x).amax() <= 0.005 && mn.x != mq.x);
}

#[test]
fn a_state_that_becomes_non_finite_is_an_error_and_the_plant_is_unchanged() {
    let cmd = hover_cmd(&Vehicle::default());
    let mut p = plant(PlantParams::default(), cmd);
    run(&mut p, 0.01, 5);
    let before = p.clone();
    // 1e308 N m over Jxx = 0.082 kg m² overflows the angular acceleration.
    p.inputs.torque_ext = Vector3::new(1e308, 0.0, 0.0);
    let err = p.step(0.01);
    assert!(matches!(&err, Err(e) if e.message.contains("non-finite")), "{err:?}");
    assert_eq!(p.dynamic, before.dynamic);
    // Still usable once the input is sane.
    p.inputs.torque_ext = Vector3::zeros();
    run(&mut p, 0.01, 1);
    assert!(p.outputs().x.iter().all(|e| e.is_finite()));
}

#[test]
fn a_single_internal_step_that_becomes_non_finite_leaves_the_plant_unchanged() {
    // A step of exactly one internal step goes back without a copy of the state.
    let cmd = hover_cmd(&Vehicle::default());
    let mut p = plant(PlantParams::default(), cmd);
    let dt = p.params.dt;
    run(&mut p, dt, 5);
    let before = p.clone();
    p.inputs.torque_ext = Vector3::new(1e308, 0.0, 0.0);
    let err = p.step(dt);
    assert!(matches!(&err, Err(e) if e.message.contains("non-finite")), "{err:?}");
    assert_eq!(p.dynamic, before.dynamic);
    // A sliver shorter than one internal step too.
    let err = p.step(0.5 * dt);
    assert!(matches!(&err, Err(e) if e.message.contains("non-finite")), "{err:?}");
    assert_eq!(p.dynamic, before.dynamic);
}

#[test]
fn a_step_of_more_internal_steps_than_one_call_may_take_is_refused_and_changes_nothing() {
    let cmd = hover_cmd(&Vehicle::default());
    let mut p = plant(PlantParams::default(), cmd);
    run(&mut p, 0.01, 3);
    let before = p.clone();
    // dt = 1 ms: 1000.5 s is 1000500 internal steps, past the bound of 10⁶.
    let err = p.step(1000.5).map_err(|e| e.to_string());
    assert_eq!(
        err,
        Err(
            "a communication step of 1000.5 s needs 1.000e6 internal steps of dt = 0.001 s, more than the 1000000 one \
             step may take (raise dt or shorten the communication step); nothing was computed (at t = 0.03 s)"
                .into()
        )
    );
    assert_eq!(p.dynamic, before.dynamic);
    // A long step within the bound is taken.
    run(&mut p, 30.0, 1);
    assert!((p.dynamic.time - 30.03).abs() < 1e-9);
}

#[test]
fn a_state_that_diverges_past_a_physical_bound_is_an_error_naming_it() {
    let cmd = hover_cmd(&Vehicle::default());
    // 100 m/s towards the position bound, 0.5 m from it: reached at 5 ms, passed at 6 ms.
    let mut params = PlantParams::default();
    params.x0.x = rigid_body::POSITION_BOUND - 0.5;
    params.v0.x = 100.0;
    let mut p = plant(params, cmd);
    run(&mut p, 0.001, 4);
    let before = p.clone();
    let err = p.step(0.01).map_err(|e| e.to_string());
    assert!(
        matches!(&err, Err(e) if e.starts_with("the plant state diverged: x = [1.0000000") && e.contains("is beyond ±1e6 (at t = 0.006")),
        "{err:?}"
    );
    assert_eq!(p.dynamic, before.dynamic);
    // A speed that passes its bound: falling at 1e4 - 0.005 m/s gains 0.01 m/s in 1 ms.
    let mut params = PlantParams::default();
    params.v0.z = rigid_body::SPEED_BOUND - 0.005;
    let mut p = plant(params, Vector4::zeros());
    let err = p.step(0.001).map_err(|e| e.to_string());
    assert!(
        matches!(&err, Err(e) if e.starts_with("the plant state diverged: v = [0e0, 0e0, 1.0000") && e.contains("±1e4")),
        "{err:?}"
    );
}

#[test]
fn invalid_parameters_are_refused_by_name() {
    let mut params = PlantParams::default();
    params.motor_time_constant = -1.0;
    let err = Plant::new(params, PlantInputs::default(), 0.0).err().map(|e| e.name);
    assert_eq!(err.as_deref(), Some("tau_m"));
}

/// Cost of one internal step in release builds: `cargo test --release -p quadfmi-quadrotor --
/// --ignored --nocapture step_cost`.
#[test]
#[ignore]
fn step_cost() {
    for (what, windy) in [("calm", false), ("turbulent", true)] {
        let mut params = PlantParams::default();
        params.omega0 = Vector3::new(0.1, 0.2, 0.3);
        params.motor_time_constant = 0.076;
        params.rotor_inertia = 6e-5;
        if windy {
            params = PlantParams { wind: noisy_windy(1, 0.005).wind, ..params };
        }
        let cmd = hover_cmd(&params.vehicle);
        let mut p = plant(params, cmd);
        let steps = 2_000_000;
        let start = std::time::Instant::now();
        run(&mut p, 1.0, steps / 1000);
        let ns = start.elapsed().as_nanos() as f64 / steps as f64;
        println!("{what}: {ns:.0} ns per internal step (x = {:?})", p.state().x);
    }
}

#[test]
fn rotor_drag_slows_a_level_vehicle_exponentially() {
    // Level at the hover speed, moving forward at 2 m/s in still air: the four H forces
    // −ω k_d v (in the rotor plane, equal, so without moment) give m dv/dt = −4 ω k_d v, and
    // the axial drag sees no vertical airspeed: v(t) = 2 exp(−4 ω k_d t / m) at constant height.
    let mut params = PlantParams::default();
    params.aero.rotor_drag_xy = 1.19e-4;
    params.aero.rotor_drag_z = 2.32e-4;
    params.v0 = Vector3::new(2.0, 0.0, 0.0);
    let w = params.vehicle.hover_speed();
    let rate = 4.0 * w * 1.19e-4 / params.vehicle.mass;
    let mut p = plant(params, hover_cmd(&Vehicle::default()));
    let out = p.outputs();
    assert!((out.force_body - Vector3::new(-4.0 * w * 1.19e-4 * 2.0, 0.0, -1.5 * 9.81)).norm() < 1e-12);
    assert!(out.moment_body.norm() < 1e-15);
    run(&mut p, 0.01, 200);
    let expected = 2.0 * (-rate * 2.0f64).exp();
    assert!((p.state().v.x - expected).abs() < 1e-12, "{} vs {expected}", p.state().v.x);
    assert!(p.state().x.z.abs() < 1e-12 && p.state().omega.norm() < 1e-12);
    // The same vehicle without the coefficients keeps its speed: the thesis' plant.
    let mut params = PlantParams::default();
    params.v0 = Vector3::new(2.0, 0.0, 0.0);
    let mut p = plant(params, hover_cmd(&Vehicle::default()));
    run(&mut p, 0.01, 200);
    assert_eq!(p.state().v.x, 2.0);
}

#[test]
fn force_and_moment_outputs_are_what_the_body_feels() {
    // Aerodynamics off: the mixer, the gyroscopic, disturbance and external torques, the
    // drag and the external force turned into body axes.
    let mut params = PlantParams::default();
    params.rpy0 = Vector3::new(0.1, -0.2, 0.3);
    params.omega0 = Vector3::new(0.5, -0.4, 0.3);
    params.v0 = Vector3::new(1.0, 2.0, -0.5);
    params.rotor_inertia = 6e-5;
    params.torque_dist = Vector3::new(0.02, 0.03, 0.04);
    params.wind.enable = true;
    let cmd = Vector4::new(500.0, 520.0, 510.0, 530.0);
    let inputs = PlantInputs {
        rotor_speed_cmd: cmd,
        force_ext: Vector3::new(0.3, -0.1, 0.2),
        torque_ext: Vector3::new(-0.01, 0.0, 0.005),
    };
    let p = Plant::new(params.clone(), inputs.clone(), 0.0).expect("valid");
    let out = p.outputs();
    let v = &params.vehicle;
    let (f, tau) = v.thrust_and_torque(&cmd.component_mul(&cmd).map(|s| s * v.c_t));
    let h = 6e-5 * (cmd[0] - cmd[1] + cmd[2] - cmd[3]);
    let gyro = -h * params.omega0.cross(&Vector3::z());
    let drag = drag::wind_drag_body(&params.wind.chi, 1.0, &out.r, &out.v, &Vector3::zeros());
    let force = Vector3::new(0.0, 0.0, -f) + drag + out.r.transpose() * inputs.force_ext;
    assert!((out.force_body - force).norm() < 1e-14 * f, "{:?} vs {force:?}", out.force_body);
    let moment = tau + gyro + params.torque_dist + inputs.torque_ext;
    assert!((out.moment_body - moment).norm() < 1e-15, "{:?} vs {moment:?}", out.moment_body);
    // With every aerodynamic coefficient, the same plus the aerodynamics.
    params.aero = aero::RotorAero {
        drag_body: Vector3::new(5e-3, 5e-3, 1e-2),
        rotor_drag_xy: 1.19e-4,
        rotor_drag_z: 2.32e-4,
        translational_lift: 3.39e-3,
        flap_moment: 1e-6,
    };
    let p = Plant::new(params.clone(), inputs.clone(), 0.0).expect("valid");
    let on = p.outputs();
    let model = p.aero.expect("aerodynamics on");
    let added = model.wrench(&model.load(&cmd), &(out.r.transpose() * out.v), &out.omega, &out.r, &out.x);
    assert!((on.force_body - (force + added.force)).norm() < 1e-14 * f);
    assert!((on.moment_body - (moment + added.moment)).norm() < 1e-15);
    assert!(added.moment.norm() > 1e-3, "the aerodynamics change the moment");
}

#[test]
fn ground_effect_lifts_a_hovering_vehicle() {
    // Hovering 0.3 m above the ground with the thrust that carries the weight out of ground
    // effect: 1/(1 − (ρ/4h)²) − 1 of the weight is left over, and accelerates the vehicle up.
    let mut params = PlantParams::default();
    params.x0 = Vector3::new(0.0, 0.0, -0.3);
    params.ground = aero::GroundEffect { enable: true, ground_z: 0.0, rotor_radius: 0.12 };
    let ratio = params.ground.thrust_ratio(0.3);
    let p = plant(params, hover_cmd(&Vehicle::default()));
    let out = p.outputs();
    assert!((out.force_body.z + 1.5 * 9.81 * ratio).abs() < 1e-12);
    // The thesis' thrust output stays cT ω².
    assert!((out.thrust - 1.5 * 9.81).abs() < 1e-12);
}

/// Every aerodynamic coefficient at RotorPy's Hummingbird's order of magnitude, with a flapping
/// moment.
fn every_aero_term() -> aero::RotorAero {
    aero::RotorAero {
        drag_body: Vector3::new(5e-3, 5e-3, 1e-2),
        rotor_drag_xy: 1.19e-4,
        rotor_drag_z: 2.32e-4,
        translational_lift: 3.39e-3,
        flap_moment: 1e-6,
    }
}

/// A state that moves on every axis, with motor lag, rotor inertia and every aerodynamic term.
fn tumbling_aero_params() -> PlantParams {
    let mut params = PlantParams::default();
    params.rpy0 = Vector3::new(0.2, -0.3, 0.5);
    params.omega0 = Vector3::new(0.6, -0.5, 0.4);
    params.v0 = Vector3::new(3.0, -2.0, 1.0);
    params.motor_time_constant = 0.03;
    params.rotor_inertia = 6e-5;
    params.aero = every_aero_term();
    params
}

#[test]
fn held_aerodynamics_are_the_start_wrench_added_to_every_stage() {
    // With `aero_hold`, an internal step is the thesis' RK4 step with the aerodynamic wrench of
    // the start state as a constant external force (inertial axes) and torque (body axes).
    let mut params = tumbling_aero_params();
    params.aero_hold = true;
    params.wind.enable = true;
    let cmd = Vector4::new(480.0, 530.0, 505.0, 545.0);
    let mut held = plant(params.clone(), cmd);
    let out = held.outputs();
    let model = held.aero.expect("aerodynamics on");
    // The motors still turn at their initial speeds at the start of the first step.
    let w0 = held.dynamic.rotor_speed;
    let a = model.wrench(&model.load(&w0), &(out.r.transpose() * (out.v - out.wind)), &out.omega, &out.r, &out.x);
    let inputs = PlantInputs { rotor_speed_cmd: cmd, force_ext: out.r * a.force, torque_ext: a.moment };
    let mut thesis =
        Plant::new(PlantParams { aero: aero::RotorAero::default(), ..params }, inputs, 0.0).expect("valid");
    held.step(1e-3).expect("step");
    thesis.step(1e-3).expect("step");
    let (h, t) = (held.state(), thesis.state());
    for (name, x, y) in [("x", h.x, t.x), ("v", h.v, t.v), ("omega", h.omega, t.omega)] {
        assert!((x - y).norm() <= 1e-15 * y.norm().max(1.0), "{name}: {x:?} vs {y:?}");
    }
    assert!((h.q - t.q).norm() <= 1e-15);
    assert!(a.force.norm() > 0.1 && a.moment.norm() > 1e-3, "the aerodynamics are not negligible");
}

#[test]
fn aerodynamics_are_fourth_order_at_every_stage_and_first_order_held() {
    // Three seconds of a tumbling vehicle (open loop, constant commands) at internal steps of
    // 8, 4 and 2 ms against 1/8 ms at every stage. Halving the step divides the error of RK4
    // by 2⁴ = 16; holding the aerodynamics over each step makes them first order: by 2.
    let cmd = Vector4::new(480.0, 530.0, 505.0, 545.0);
    let final_state = |dt: f64, hold: bool| {
        let params = PlantParams { dt, aero_hold: hold, ..tumbling_aero_params() };
        let mut p = plant(params, cmd);
        run(&mut p, dt, (3.0 / dt).round() as usize);
        let s = p.state();
        (s.x, s.v)
    };
    let (x_ref, v_ref) = final_state(1.25e-4, false);
    let error = |dt: f64, hold: bool| {
        let (x, v) = final_state(dt, hold);
        (x - x_ref).norm() + (v - v_ref).norm()
    };
    let steps = [8e-3, 4e-3, 2e-3];
    let exact = steps.map(|dt| error(dt, false));
    let held = steps.map(|dt| error(dt, true));
    for k in 0..2 {
        let (e, h) = (exact[k] / exact[k + 1], held[k] / held[k + 1]);
        assert!((13.0..19.0).contains(&e), "every stage: error ratio {e} ({exact:?})");
        assert!((1.8..2.2).contains(&h), "held: error ratio {h} ({held:?})");
    }
}
