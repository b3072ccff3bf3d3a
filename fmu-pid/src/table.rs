//! The variable table of the PidController FMU: its gains and limits, and the attitude
//! commands it reports besides the shared entries.

use quadfmi_fmi_export::Variable;
use quadfmi_fmu_controller::table::{assemble_array, inputs_named, output, parameter, table_len, OwnVariables};
use quadfmi_fmu_controller::ControllerVar;
use quadfmi_quadrotor::control::InputSignal as In;
use std::sync::OnceLock;
use PidVar::*;

/// The FMU's variables.
pub type Var = ControllerVar<PidVar>;

/// The variables only the PID cascade has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PidVar {
    /// Position PD proportional gain.
    PositionKp,
    /// Position PD derivative gain.
    PositionKd,
    /// Roll PID gains.
    RollPid,
    /// Pitch PID gains.
    PitchPid,
    /// Yaw PID gains.
    YawPid,
    /// Altitude PID gains.
    AltitudePid,
    /// Integral bounds.
    IntegralLimit,
    /// Tilt command limit.
    MaxTilt,
    /// Thrust command limit.
    MaxThrust,
    /// Thrust command.
    F,
    /// Torque command.
    M,
    /// Thrust the allocation produces.
    FAlloc,
    /// Torque the allocation produces.
    MAlloc,
    /// Roll, pitch, yaw commands.
    RpyCmd,
}

/// The table, in modelDescription order.
pub fn variables() -> &'static [Variable<Var>] {
    static TABLE: OnceLock<[Variable<Var>; table_len(&OWN)]> = OnceLock::new();
    TABLE.get_or_init(|| assemble_array(&OWN))
}

const OWN: OwnVariables<PidVar> = OwnVariables {
    // The cascade ignores the higher derivatives of the reference.
    feedthrough: &inputs_named([In::X, In::V, In::R, In::Omega, In::Xd, In::Vd, In::B1d, In::Db1d, In::Yawd]),
    parameters: &[
        parameter(PositionKp, "position_kp")
            .describe("position PD: tilt command per metre of body-frame position error (rad/m)")
            .min(0.0),
        parameter(PositionKd, "position_kd")
            .describe("position PD: tilt command per m/s of body-frame velocity error (rad.s/m)")
            .min(0.0),
        parameter(RollPid, "roll_pid")
            .describe("roll PID (kp, ki, kd), output a body angular-acceleration command, M = J alpha")
            .shape(&[3])
            .min(0.0),
        parameter(PitchPid, "pitch_pid")
            .describe("pitch PID (kp, ki, kd), output a body angular-acceleration command")
            .shape(&[3])
            .min(0.0),
        parameter(YawPid, "yaw_pid")
            .describe("yaw PID (kp, ki, kd), output a body angular-acceleration command")
            .shape(&[3])
            .min(0.0),
        parameter(AltitudePid, "altitude_pid")
            .describe("altitude PID (kp, ki, kd), output a vertical acceleration around hover, f = m (g + u)")
            .shape(&[3])
            .min(0.0),
        parameter(IntegralLimit, "integral_limit")
            .describe("limit (QuadSim's anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs")
            .shape(&[4])
            .min(0.0),
        parameter(MaxTilt, "max_tilt")
            .describe("limit (QuadSim's): largest roll and pitch command, in (0, pi/2)")
            .unit("rad")
            .display("deg")
            .range(0.0, std::f64::consts::FRAC_PI_2),
        parameter(MaxThrust, "max_thrust")
            .describe("limit (QuadSim's): largest thrust command, also the altitude PID's output limit")
            .unit("N")
            .min(0.0),
    ],
    input_descriptions: &[
        (In::Ad, "desired acceleration (not used by the cascade)"),
        (In::Jd, "desired jerk (not used by the cascade)"),
        (In::Sd, "desired snap (not used by the cascade)"),
        (In::B1d, "desired heading direction (its rate gives the yaw-rate command)"),
        (In::D2b1d, "second derivative of b1d (not used by the cascade)"),
    ],
    outputs: &[
        output(F, "f").describe("commanded thrust").unit("N"),
        output(M, "M").describe("commanded body torque").unit("N.m").shape(&[3]),
        output(FAlloc, "f_alloc").describe("thrust the rotor commands produce (f unless the allocation saturated)").unit("N"),
        output(MAlloc, "M_alloc").describe("body torque the rotor commands produce (M unless the allocation saturated)").unit("N.m").shape(&[3]),
        output(RpyCmd, "rpy_cmd").describe("roll, pitch, yaw commands").unit("rad").display("deg").shape(&[3]),
    ],
    saturated: "a tilt or thrust limit was hit, or the rotor limits did not allow f and M (see allocation)",
};
