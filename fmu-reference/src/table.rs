//! The variable table of the Reference FMU.

use quadfmi_fmi_export::{Causality, VarType, Variable};

/// The FMU's variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Var {
    /// Trajectory name.
    Trajectory,
    /// Waypoint table text.
    Waypoints,
    /// Waypoint table file.
    WaypointsFile,
    /// Corner acceleration bound of `linear`.
    AccelMax,
    /// Corner yaw-acceleration bound of `linear`.
    YawAccelMax,
    /// Hover position; circle and Lissajous centre.
    Position,
    /// Circle radius.
    Radius,
    /// Circle angular rate.
    AngularRate,
    /// Circle phase.
    Phase,
    /// Lissajous amplitudes.
    Amplitude,
    /// Lissajous frequencies.
    Frequency,
    /// Lissajous phases.
    LissajousPhase,
    /// Yaw at t = 0 (hover, circle, Lissajous).
    Yaw,
    /// Yaw rate (circle, Lissajous).
    YawRate,
    /// Desired position.
    Xd,
    /// Desired velocity.
    Vd,
    /// Desired acceleration.
    Ad,
    /// Desired jerk.
    Jd,
    /// Desired snap.
    Sd,
    /// Desired heading.
    B1d,
    /// Its derivative.
    Db1d,
    /// Its second derivative.
    D2b1d,
    /// Desired yaw.
    Yawd,
    /// Whether `minsnap` allocates its segment times from `v_max`.
    AllocateTimes,
    /// Largest speed of `minsnap` when it allocates its times.
    VMax,
}

const fn param(id: Var, name: &'static str) -> Variable<Var> {
    Variable::float64(id, name, Causality::Parameter)
}

const fn text(id: Var, name: &'static str) -> Variable<Var> {
    Variable::of_type(id, name, VarType::String, Causality::Parameter)
}

const fn output(id: Var, name: &'static str) -> Variable<Var> {
    Variable::float64(id, name, Causality::Output)
}

/// The table, in modelDescription order.
pub static VARIABLES: &[Variable<Var>] = &[
    text(Var::Trajectory, "trajectory")
        .describe("linear | filtered | smooth | minsnap (through the waypoints) | hover | circle | helix | lissajous"),
    text(Var::Waypoints, "waypoints")
        .describe("waypoint table: rows 't, x, y, z, psi' (s, m, m, m, rad; z down) separated by newlines or ';'"),
    text(Var::WaypointsFile, "waypoints_file")
        .describe("waypoint table file, read instead of 'waypoints' when not empty; relative paths are resolved against the FMU's resources folder"),
    param(Var::AccelMax, "a_max")
        .describe("linear: acceleration of each axis in the corners")
        .unit("m/s2")
        .min(0.0),
    param(Var::YawAccelMax, "yaw_accel_max")
        .describe("linear: yaw acceleration in the corners")
        .unit("rad/s2")
        .min(0.0),
    param(Var::Position, "position")
        .describe("hover position; centre of the circle and of the Lissajous curve (z down)")
        .unit("m")
        .shape(&[3]),
    param(Var::Radius, "radius").describe("circle radius").unit("m").min(0.0),
    param(Var::AngularRate, "angular_rate")
        .describe("circle angular rate about +z (z down: clockwise seen from above)")
        .unit("rad/s"),
    param(Var::Phase, "phase").describe("circle angle at t = 0").unit("rad").display("deg"),
    param(Var::Amplitude, "amplitude").describe("Lissajous amplitude per axis").unit("m").shape(&[3]),
    param(Var::Frequency, "frequency").describe("Lissajous angular frequency per axis").unit("rad/s").shape(&[3]),
    param(Var::LissajousPhase, "lissajous_phase").describe("Lissajous phase per axis").unit("rad").shape(&[3]),
    param(Var::Yaw, "yaw").describe("yaw at t = 0 (hover, circle, lissajous)").unit("rad").display("deg"),
    param(Var::YawRate, "yaw_rate").describe("heading rate (circle, lissajous)").unit("rad/s"),
    output(Var::Xd, "xd").describe("desired position, inertial, z down").unit("m").shape(&[3]),
    output(Var::Vd, "vd").describe("desired velocity").unit("m/s").shape(&[3]),
    output(Var::Ad, "ad").describe("desired acceleration").unit("m/s2").shape(&[3]),
    output(Var::Jd, "jd").describe("desired jerk").unit("m/s3").shape(&[3]),
    output(Var::Sd, "sd").describe("desired snap").unit("m/s4").shape(&[3]),
    output(Var::B1d, "b1d").describe("desired heading direction (cos yaw, sin yaw, 0)").shape(&[3]),
    output(Var::Db1d, "db1d").describe("derivative of b1d").unit("1/s").shape(&[3]),
    output(Var::D2b1d, "d2b1d").describe("second derivative of b1d").unit("1/s2").shape(&[3]),
    output(Var::Yawd, "yawd").describe("desired yaw").unit("rad").display("deg"),
    // Added after the outputs so that the value references of the others stay.
    Variable::of_type(Var::AllocateTimes, "allocate_times", VarType::Boolean, Causality::Parameter)
        .describe("minsnap: replace the table's times after the first by durations proportional to the distances between waypoints, scaled so that the largest speed is v_max"),
    param(Var::VMax, "v_max")
        .describe("minsnap with allocate_times: largest speed along the path")
        .unit("m/s")
        .min(0.0),
];
