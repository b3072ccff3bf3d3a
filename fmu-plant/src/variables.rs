//! The variable table of the QuadrotorPlant FMU: inputs, outputs, then parameters.
//! Names are the ones shared across the project's FMUs, so connections line up by name.

use quadfmi_fmi_export::{Causality, VarType, Variability, Variable};

/// Identifier of every variable of the FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Var {
    // Inputs
    /// Commanded rotor speeds.
    RotorSpeedCmd,
    /// External force, inertial.
    ForceExt,
    /// External torque, body.
    TorqueExt,
    // Outputs
    /// Position.
    X,
    /// Velocity.
    V,
    /// Rotation matrix.
    R,
    /// Quaternion.
    Q,
    /// Roll, pitch, yaw.
    Rpy,
    /// Body rates.
    Omega,
    /// Rotor speeds.
    RotorSpeed,
    /// Rotor thrusts.
    RotorThrust,
    /// Total thrust.
    Thrust,
    /// Wind velocity.
    Wind,
    /// Wind drag force.
    WindForce,
    /// Measured position.
    XMeas,
    /// Measured velocity.
    VMeas,
    /// Measured rotation matrix.
    RMeas,
    /// Measured roll, pitch, yaw.
    RpyMeas,
    /// Measured body rates.
    OmegaMeas,
    // Parameters
    /// Mass.
    M,
    /// Inertia matrix.
    J,
    /// Gravity.
    G,
    /// Arm length.
    D,
    /// Thrust coefficient.
    CT,
    /// Reaction-torque coefficient.
    CQ,
    /// Lowest rotor speed.
    WMin,
    /// Highest rotor speed.
    WMax,
    /// Rotor layout code.
    Layout,
    /// Motor time constant.
    TauM,
    /// Rotor inertia.
    JR,
    /// Initial position.
    X0,
    /// Initial velocity.
    V0,
    /// Initial roll, pitch, yaw.
    Rpy0,
    /// Initial body rates.
    Omega0,
    /// Internal step.
    Dt,
    /// Wind switch.
    WindEnable,
    /// Turbulence standard code.
    WindSpec,
    /// Wind speed at 20 ft.
    W20,
    /// Turbulence altitude.
    Altitude,
    /// Mean wind.
    WindMean,
    /// Airspeed floor of the turbulence filters.
    VMin,
    /// Drag coefficients.
    Chi,
    /// Drag gain.
    WindGain,
    /// Disturbance torque.
    TorqueDist,
    /// Position noise amplitude.
    NoiseX,
    /// Velocity noise amplitude.
    NoiseV,
    /// Attitude noise amplitude.
    NoiseRpy,
    /// Body-rate noise amplitude.
    NoiseOmega,
    /// Sensor sampling period.
    SensorPeriod,
    /// Random seed.
    Seed,
    // Outputs and parameters added after the thesis' ones.
    /// Total force on the body but gravity, body axes.
    ForceBody,
    /// Total moment on the body, body axes.
    MomentBody,
    /// Parasitic drag per body axis.
    DragBody,
    /// In-plane rotor drag.
    RotorDragXy,
    /// Axial rotor drag.
    RotorDragZ,
    /// Translational lift.
    TranslationalLift,
    /// Blade-flapping moment.
    FlapMoment,
    /// Ground-effect switch.
    GroundEffect,
    /// Height of the ground plane.
    GroundZ,
    /// Rotor radius.
    RotorRadius,
    /// Aerodynamics held over an internal step.
    AeroHold,
}

use Causality::{Input, Output, Parameter};

const fn input(id: Var, name: &'static str) -> Variable<Var> {
    Variable::float64(id, name, Input)
}

const fn output(id: Var, name: &'static str) -> Variable<Var> {
    Variable::float64(id, name, Output)
}

const fn param(id: Var, name: &'static str) -> Variable<Var> {
    Variable::float64(id, name, Parameter)
}

/// Outputs that follow the rotor command at once (ideal motors).
const ROTOR_FEEDTHROUGH: &[Var] = &[Var::RotorSpeedCmd];
/// The total force: the rotors and the external force.
const ROTOR_FEEDTHROUGH_AND_FORCE: &[Var] = &[Var::RotorSpeedCmd, Var::ForceExt];
/// The total moment: the rotors and the external torque.
const ROTOR_FEEDTHROUGH_AND_TORQUE: &[Var] = &[Var::RotorSpeedCmd, Var::TorqueExt];

/// The table, in modelDescription order.
pub static VARIABLES: &[Variable<Var>] = &[
    input(Var::RotorSpeedCmd, "rotor_speed_cmd")
        .describe("Commanded rotor speeds, clamped to [w_min, w_max]")
        .shape(&[4])
        .unit("rad/s")
        .display("rpm"),
    input(Var::ForceExt, "force_ext")
        .describe("External force on the centre of mass, inertial frame (z down)")
        .shape(&[3])
        .unit("N"),
    input(Var::TorqueExt, "torque_ext").describe("External torque, body frame").shape(&[3]).unit("N.m"),
    output(Var::X, "x").describe("Position, inertial frame (z down)").shape(&[3]).unit("m"),
    output(Var::V, "v").describe("Velocity, inertial frame").shape(&[3]).unit("m/s"),
    output(Var::R, "R").describe("Rotation matrix body to inertial, row-major").shape(&[3, 3]),
    output(Var::Q, "q").describe("Attitude quaternion (w, x, y, z), body to inertial").shape(&[4]),
    output(Var::Rpy, "rpy").describe("Roll, pitch, yaw (ZYX Euler angles)").shape(&[3]).unit("rad").display("deg"),
    output(Var::Omega, "Omega").describe("Body angular velocity").shape(&[3]).unit("rad/s").display("deg/s"),
    output(Var::RotorSpeed, "rotor_speed")
        .describe("Actual rotor speeds (the clamped command when tau_m = 0)")
        .shape(&[4])
        .unit("rad/s")
        .display("rpm")
        .depends_on(ROTOR_FEEDTHROUGH),
    output(Var::RotorThrust, "rotor_thrust")
        .describe("Rotor thrusts cT w^2")
        .shape(&[4])
        .unit("N")
        .depends_on(ROTOR_FEEDTHROUGH),
    output(Var::Thrust, "thrust").describe("Total thrust along -b3").unit("N").depends_on(ROTOR_FEEDTHROUGH),
    output(Var::Wind, "wind")
        .describe("Wind velocity (mean plus Dryden turbulence), inertial frame; 0 when wind is disabled")
        .shape(&[3])
        .unit("m/s"),
    output(Var::WindForce, "wind_force")
        .describe("Wind drag force -wind_gain*chi*sgn(Vrel)*Vrel^2, body frame")
        .shape(&[3])
        .unit("N"),
    output(Var::XMeas, "x_meas")
        .describe("Measured position (sampled every sensor_period, held)")
        .shape(&[3])
        .unit("m")
        .variability(Variability::Discrete),
    output(Var::VMeas, "v_meas")
        .describe("Measured velocity (sampled, held)")
        .shape(&[3])
        .unit("m/s")
        .variability(Variability::Discrete),
    output(Var::RMeas, "R_meas")
        .describe("Rotation matrix of the measured roll, pitch, yaw, row-major")
        .shape(&[3, 3])
        .variability(Variability::Discrete),
    output(Var::RpyMeas, "rpy_meas")
        .describe("Measured roll, pitch, yaw (sampled, held)")
        .shape(&[3])
        .unit("rad")
        .display("deg")
        .variability(Variability::Discrete),
    output(Var::OmegaMeas, "Omega_meas")
        .describe("Measured body angular velocity (sampled, held)")
        .shape(&[3])
        .unit("rad/s")
        .display("deg/s")
        .variability(Variability::Discrete),
    param(Var::M, "m").describe("Mass").unit("kg"),
    param(Var::J, "J")
        .describe("Inertia about the centre of mass, body axes, row-major; symmetric positive definite")
        .shape(&[3, 3])
        .unit("kg.m2"),
    param(Var::G, "g").describe("Gravitational acceleration (along +z, down)").unit("m/s2").min(0.0),
    param(Var::D, "d").describe("Arm length, centre of mass to rotor axis").unit("m"),
    param(Var::CT, "cT").describe("Thrust coefficient: T = cT w^2").unit("N.s2/rad2"),
    param(Var::CQ, "cQ").describe("Reaction-torque coefficient: Q = cQ w^2").unit("N.m.s2/rad2").min(0.0),
    param(Var::WMin, "w_min").describe("Lowest rotor speed").unit("rad/s").display("rpm").min(0.0),
    param(Var::WMax, "w_max").describe("Highest rotor speed (> w_min)").unit("rad/s").display("rpm"),
    Variable::of_type(Var::Layout, "layout", VarType::Int32, Parameter)
        .describe("Rotor layout: 0 plus (rotor 1 on +x, 2 on +y), 1 X (rotor 1 front-right, 2 back-right), 2 X from the front-left rotor (1 front-left, 2 front-right: RotorPy's numbering)")
        .range(0.0, 2.0),
    param(Var::TauM, "tau_m")
        .describe("Motor time constant; 0 = ideal motor (QuadSim uses 0.076 s)")
        .unit("s")
        .min(0.0),
    param(Var::JR, "J_r")
        .describe("Rotor moment of inertia about its spin axis (gyroscopic torque); 0 = none")
        .unit("kg.m2")
        .min(0.0),
    param(Var::X0, "x0").describe("Initial position").shape(&[3]).unit("m"),
    param(Var::V0, "v0").describe("Initial velocity").shape(&[3]).unit("m/s"),
    param(Var::Rpy0, "rpy0").describe("Initial roll, pitch, yaw").shape(&[3]).unit("rad").display("deg"),
    param(Var::Omega0, "Omega0").describe("Initial body angular velocity").shape(&[3]).unit("rad/s").display("deg/s"),
    param(Var::Dt, "dt").describe("Internal integration step (RK4)").unit("s"),
    Variable::of_type(Var::WindEnable, "wind_enable", VarType::Boolean, Parameter)
        .describe("Enables the wind (mean plus Dryden turbulence) and its drag force"),
    Variable::of_type(Var::WindSpec, "wind_spec", VarType::Int32, Parameter)
        .describe("Dryden scale lengths: 0 MIL-F-8785C, 1 MIL-HDBK-1797")
        .range(0.0, 1.0),
    param(Var::W20, "W20")
        .describe("Wind speed at 20 ft, sets the turbulence intensity (light 15 kn, moderate 30, severe 45)")
        .unit("m/s")
        .display("kn")
        .min(0.0),
    param(Var::Altitude, "altitude")
        .describe("Altitude for the low-altitude Dryden scales and intensities (up to 1000 ft)")
        .unit("m")
        .display("ft")
        .range(0.0, 304.8),
    param(Var::WindMean, "wind_mean").describe("Mean wind, inertial frame").shape(&[3]).unit("m/s"),
    param(Var::VMin, "V_min").describe("Lowest airspeed |v - wind_mean| used by the turbulence filters").unit("m/s"),
    param(Var::Chi, "chi")
        .describe("Wind drag coefficients, body axes (thesis eq. 5.6)")
        .shape(&[3])
        .unit("N.s2/m2")
        .min(0.0),
    param(Var::WindGain, "wind_gain")
        .describe("Gain on the wind drag force (the thesis' SR test used 10)")
        .min(0.0)
        .variability(Variability::Tunable),
    param(Var::TorqueDist, "torque_dist")
        .describe("Constant disturbance torque, body frame")
        .shape(&[3])
        .unit("N.m")
        .variability(Variability::Tunable),
    param(Var::NoiseX, "noise_x")
        .describe("Position noise amplitude (uniform in [-a, a])")
        .shape(&[3])
        .unit("m")
        .min(0.0),
    param(Var::NoiseV, "noise_v").describe("Velocity noise amplitude").shape(&[3]).unit("m/s").min(0.0),
    param(Var::NoiseRpy, "noise_rpy")
        .describe("Roll, pitch, yaw noise amplitude; R_meas is rebuilt from the noisy angles")
        .shape(&[3])
        .unit("rad")
        .display("deg")
        .min(0.0),
    param(Var::NoiseOmega, "noise_Omega")
        .describe("Body-rate noise amplitude")
        .shape(&[3])
        .unit("rad/s")
        .display("deg/s")
        .min(0.0),
    param(Var::SensorPeriod, "sensor_period")
        .describe("Sensor sample-and-hold period; 0 samples after every internal step")
        .unit("s")
        .min(0.0),
    Variable::of_type(Var::Seed, "seed", VarType::Int32, Parameter)
        .describe("Seed of the wind and sensor random streams; set between steps, both streams start again from it")
        .variability(Variability::Tunable),
    // Added after the thesis' variables, so that their value references stay as they were.
    output(Var::ForceBody, "force_body")
        .describe("Every force on the body but gravity (rotors, aerodynamics, drag, force_ext), body frame")
        .shape(&[3])
        .unit("N")
        .depends_on(ROTOR_FEEDTHROUGH_AND_FORCE),
    output(Var::MomentBody, "moment_body")
        .describe("Every moment on the body about its centre of mass (rotors, aerodynamics, gyroscopic, torque_dist, torque_ext), body frame")
        .shape(&[3])
        .unit("N.m")
        .depends_on(ROTOR_FEEDTHROUGH_AND_TORQUE),
    param(Var::DragBody, "drag_body")
        .describe("Parasitic drag per body axis, -|Vrel| diag(drag_body) Vrel at the centre of mass (RotorPy c_Dx, c_Dy, c_Dz); adds to chi's drag when the wind is on; 0 = none")
        .shape(&[3])
        .unit("N.s2/m2")
        .min(0.0),
    param(Var::RotorDragXy, "rotor_drag_xy")
        .describe("In-plane rotor drag (H force) -w k_d v_hub at each hub (RotorPy k_d); 0 = none")
        .unit("kg/rad")
        .min(0.0),
    param(Var::RotorDragZ, "rotor_drag_z")
        .describe("Axial rotor drag (induced inflow) -w k_z v_hub,z at each hub (RotorPy k_z); 0 = none")
        .unit("kg/rad")
        .min(0.0),
    param(Var::TranslationalLift, "translational_lift")
        .describe("Translational lift, thrust + k_h (v_hub,x^2 + v_hub,y^2) per rotor (RotorPy k_h); 0 = none")
        .unit("N.s2/m2")
        .min(0.0),
    param(Var::FlapMoment, "flap_moment")
        .describe("Blade-flapping moment k_flap w (v_hub x e3) per rotor, body z down (RotorPy k_flap, whose z is up: -k_flap w (v_hub x e3_up)); 0 = none")
        .unit("kg.m/rad"),
    Variable::of_type(Var::GroundEffect, "ground_effect", VarType::Boolean, Parameter)
        .describe("Ground effect (Cheeseman-Bennett): each rotor's thrust times 1/(1 - (rotor_radius/(4h))^2), h the hub's height above the plane z = ground_z, clamped at h >= rotor_radius/2"),
    param(Var::GroundZ, "ground_z").describe("Inertial z of the ground plane (z down: the vehicle flies at z < ground_z)").unit("m"),
    param(Var::RotorRadius, "rotor_radius").describe("Rotor radius, for the ground effect").unit("m").min(0.0),
    Variable::of_type(Var::AeroHold, "aero_hold", VarType::Boolean, Parameter)
        .describe("Work the aerodynamics (rotor drag, translational lift, flapping, drag_body, ground effect) out once per internal step, at its start, and hold them over the RK4 stages as the wind is held: cheaper, first order in that wrench; false = at every stage"),
];
