//! The variable table of the GeometricController FMU: its gains and law choices, and the
//! commanded attitude and tracking errors it reports besides the shared entries.

use quadfmi_fmi_export::{VarType, Variable};
use quadfmi_fmu_controller::table::{
    assemble_array, inputs_named, output, parameter, parameter_of_type, table_len, OwnVariables,
};
use quadfmi_fmu_controller::ControllerVar;
use quadfmi_quadrotor::control::InputSignal as In;
use std::sync::OnceLock;
use GeometricVar::*;

/// The FMU's variables.
pub type Var = ControllerVar<GeometricVar>;

/// The variables only the geometric controller has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GeometricVar {
    /// Position gain.
    Kx,
    /// Velocity gain.
    Kv,
    /// Attitude gain.
    KR,
    /// Angular-velocity gain.
    KOmega,
    /// Gain convention code.
    GainConvention,
    /// Moment law code.
    MomentLaw,
    /// Desired-rate mode name.
    DesiredRates,
    /// Clip of the differenced dΩc.
    DOmegaMax,
    /// Bandwidth of the attitude command filter.
    RateBandwidth,
    /// Thrust law code.
    ThrustLaw,
    /// Position integral gain.
    KIx,
    /// Weight of ex in the position integrand.
    C1,
    /// Bound of the position integral.
    SigmaX,
    /// Attitude integral gain.
    KIR,
    /// Weight of eR in the attitude integrand.
    C2,
    /// Bound of the attitude integral.
    SigmaR,
    /// Recovery shaping on or off.
    RecoveryShaping,
    /// Bound of the horizontal velocity command.
    MaxSpeedHorizontal,
    /// Bound of the vertical velocity command.
    MaxSpeedVertical,
    /// Bound of the horizontal acceleration demand.
    MaxAccelHorizontal,
    /// Knee of the shaping's saturations.
    ShapingKnee,
    /// Ψ beyond which the attitude error is steepened.
    ShapingKneePsi,
    /// Thrust-vector limits on or off.
    ThrustLimits,
    /// Tilt limit of the thrust vector.
    MaxTilt,
    /// Least vertical thrust, as a fraction of the weight.
    MinThrustFraction,
    /// Thrust command.
    F,
    /// Torque command.
    M,
    /// Thrust the allocation produces.
    FAlloc,
    /// Torque the allocation produces.
    MAlloc,
    /// Commanded attitude.
    Rc,
    /// Commanded angular velocity.
    Omegac,
    /// Commanded angular acceleration.
    DOmegac,
    /// Attitude error.
    ER,
    /// Angular-velocity error.
    EOmega,
    /// Position error.
    Ex,
    /// Velocity error.
    Ev,
    /// Attitude error function.
    Psi,
}

/// The table, in modelDescription order.
pub fn variables() -> &'static [Variable<Var>] {
    static TABLE: OnceLock<[Variable<Var>; table_len(&OWN)]> = OnceLock::new();
    TABLE.get_or_init(|| assemble_array(&OWN))
}

const OWN: OwnVariables<GeometricVar> = OwnVariables {
    // Every input but `yawd`: the heading comes from b1d.
    feedthrough: &inputs_named([
        In::X, In::V, In::R, In::Omega, In::Xd, In::Vd, In::Ad, In::Jd, In::Sd, In::B1d, In::Db1d, In::D2b1d,
    ]),
    parameters: &[
        parameter(Kx, "kx").describe("position gain per axis (units per gain_convention)").shape(&[3]).min(0.0),
        parameter(Kv, "kv").describe("velocity gain per axis (units per gain_convention)").shape(&[3]).min(0.0),
        parameter(KR, "kR").describe("attitude gain per axis (units per gain_convention)").shape(&[3]).min(0.0),
        parameter(KOmega, "kOmega")
            .describe("angular-velocity gain per axis (units per gain_convention)")
            .shape(&[3])
            .min(0.0),
        parameter_of_type(GainConvention, "gain_convention", VarType::Int32)
            .describe("0 = normalised (thesis: position gains times m, attitude gains times J, 1/s2 and 1/s); 1 = Lee 2010 units (N/m, N.s/m, N.m/rad, N.m.s/rad)")
            .range(0.0, 1.0),
        parameter_of_type(MomentLaw, "moment_law", VarType::Int32)
            .describe("0 = Lee 2010 eq. 16; 1 = feed-forward in the desired rate (R^T Rc Omegac)^ J (R^T Rc Omegac) + J R^T Rc dOmegac")
            .range(0.0, 1.0),
        parameter_of_type(DesiredRates, "desired_rates", VarType::String)
            .describe("'analytic' (from jerk, snap and the heading's derivatives), 'finite_difference' (Rc through a critically damped filter on SO(3) of bandwidth rate_bandwidth; its rate and acceleration) or 'raw_difference' (the thesis' backward differences of Rc across samples)"),
        parameter(DOmegaMax, "dOmega_max")
            .describe("clip of each component of the differenced dOmegac (raw_difference only)")
            .unit("rad/s2")
            .min(0.0),
        parameter(RateBandwidth, "rate_bandwidth")
            .describe("natural frequency of the attitude command filter (finite_difference only), at most 1/sample_period")
            .unit("rad/s")
            .min(0.0),
        parameter_of_type(ThrustLaw, "thrust_law", VarType::Int32)
            .describe("0 = projection f = A . R e3; 1 = thesis eq. 3.51, f = cos(alpha) A . R e3")
            .range(0.0, 1.0),
        parameter(KIx, "kIx").describe("augmentation, off at 0: position integral gain per axis, on eIx = int(c1 ex + ev) (units per gain_convention)").shape(&[3]).min(0.0),
        parameter(C1, "c1").describe("weight of ex in the position integrand").unit("1/s").min(0.0),
        parameter(SigmaX, "sigma_x").describe("bound of each component of the position integral").unit("m").min(0.0),
        parameter(KIR, "kIR").describe("augmentation, off at 0: attitude integral gain per axis, on eIR = int(eOmega + c2 eR) (units per gain_convention)").shape(&[3]).min(0.0),
        parameter(C2, "c2").describe("weight of eR in the attitude integrand").unit("1/s").min(0.0),
        parameter(SigmaR, "sigma_R").describe("bound of each component of the attitude integral").unit("rad").min(0.0),
        parameter_of_type(RecoveryShaping, "recovery_shaping", VarType::Boolean)
            .describe("augmentation, off by default: far from the reference, bound the velocity command and the horizontal acceleration demand smoothly (tanh beyond shaping_knee of each bound) and steepen the attitude error beyond shaping_knee_psi"),
        parameter(MaxSpeedHorizontal, "max_speed_horizontal")
            .describe("recovery shaping: bound of the horizontal speed the position error asks for")
            .unit("m/s")
            .min(0.0),
        parameter(MaxSpeedVertical, "max_speed_vertical")
            .describe("recovery shaping: bound of the vertical speed the position error asks for")
            .unit("m/s")
            .min(0.0),
        parameter(MaxAccelHorizontal, "max_accel_horizontal")
            .describe("recovery shaping: bound of the horizontal acceleration the position loop asks for")
            .unit("m/s2")
            .min(0.0),
        parameter(ShapingKnee, "shaping_knee")
            .describe("recovery shaping: fraction of each bound up to which the demand is unchanged, in (0, 1)")
            .range(0.0, 1.0),
        parameter(ShapingKneePsi, "shaping_knee_psi")
            .describe("recovery shaping: attitude error function Psi beyond which eR is steepened, in (0, 2)")
            .range(0.0, 2.0),
        parameter_of_type(ThrustLimits, "thrust_limits", VarType::Boolean)
            .describe("augmentation, off by default: bound the thrust vector (vertical part between min_thrust_fraction of the weight and the rotors' total thrust, tilt at most max_tilt, length at most the rotors' total thrust) and predict the acceleration in the analytic rates from the thrust the rotors can give"),
        parameter(MaxTilt, "max_tilt")
            .describe("thrust limits: largest angle between the thrust direction and the vertical, in (0, pi/2)")
            .unit("rad")
            .display("deg")
            .range(0.0, std::f64::consts::FRAC_PI_2),
        parameter(MinThrustFraction, "min_thrust_fraction")
            .describe("thrust limits: least vertical part of the thrust vector, as a fraction of the weight m g")
            .range(0.0, 1.0),
    ],
    input_descriptions: &[(In::Yawd, "desired yaw (not used: the heading comes from b1d)")],
    outputs: &[
        output(F, "f").describe("commanded thrust, before rotor limits").unit("N"),
        output(M, "M").describe("commanded body torque, before rotor limits").unit("N.m").shape(&[3]),
        output(FAlloc, "f_alloc").describe("thrust the rotor commands produce (f unless saturated)").unit("N"),
        output(MAlloc, "M_alloc").describe("body torque the rotor commands produce (M unless saturated)").unit("N.m").shape(&[3]),
        output(Rc, "Rc").describe("commanded attitude, row-major").shape(&[3, 3]),
        output(Omegac, "Omegac").describe("commanded angular velocity").unit("rad/s").shape(&[3]),
        output(DOmegac, "dOmegac").describe("commanded angular acceleration").unit("rad/s2").shape(&[3]),
        output(ER, "eR").describe("attitude error").shape(&[3]),
        output(EOmega, "eOmega").describe("angular-velocity error").unit("rad/s").shape(&[3]),
        output(Ex, "ex").describe("position error x - xd").unit("m").shape(&[3]),
        output(Ev, "ev").describe("velocity error v - vd").unit("m/s").shape(&[3]),
        output(Psi, "Psi").describe("attitude error function 0.5 tr(I - Rc^T R)"),
    ],
    saturated: "the rotor limits did not allow f and M (see allocation)",
};
