//! The QuadSim PID cascade the thesis compares against (sections 5.1 and 5.4).
//!
//! 1. Position PD in the body-yaw frame: the inertial errors xd − x and vd − v are rotated
//!    by −ψ (measured yaw) into the heading frame; a forward error asks for a nose-down pitch,
//!    a rightward error for a right roll (z down, thrust along −b3):
//!    θcmd = −(kp e_fwd + kd ė_fwd), φcmd = kp e_right + kd ė_right, both clipped to ±max_tilt.
//! 2. Roll, pitch and yaw PIDs on the Euler-angle errors (φcmd − φ, θcmd − θ, wrap(ψd − ψ)).
//!    The error rate is the command's rate minus the measured Euler rate (from Ω, eq. 2.3):
//!    the roll and pitch commands' rates are backward differences across samples (they are
//!    computed, not measured, so no sensor noise is differenced; the first sample takes them
//!    as zero), the yaw command's rate is the reference's own ψ'd = (b1d × ḃ1d) · e3. A
//!    derivative on the measurement alone would make the cascade unstable with the thesis'
//!    gains (the outer loop needs the inner one to follow the command's rate).
//!    QuadSim's attitude PIDs output normalised torque commands; here they are
//!    body angular-acceleration commands α (rad/s²) and the torque is M = J α, the same
//!    normalisation as the geometric controller's.
//! 3. Altitude PID on e_h = z − zd (altitude error, z down), ė_h = v_z − vd_z, giving a
//!    vertical-acceleration correction around hover: f = m (g + u_h), clipped to [0, f_max]
//!    (the PID's output limits, so its integral does not wind up against them).
//! 4. Allocation of (f, M) to rotor speeds by the inverse mixer, each rotor clipped to its
//!    limits (the thesis'), or with the moment first ([`super::allocation`], a parameter).
//!
//! The integrals of every PID are bounded (clamping anti-windup, see [`super::pid`]).

use super::allocation::{allocate, AllocationMode};
use super::pid::{Pid, PidGains};
use super::sampled::{check_sample_period, DiscreteController};
use super::{validate_vehicle, ControllerInput};
use crate::parameter::InvalidParameter;
use crate::so3::euler_zyx;
use crate::vehicle::Vehicle;
use nalgebra::{Matrix3, Vector3, Vector4};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Everything the cascade is configured with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CascadeParameters {
    /// The controller's model of the vehicle.
    pub vehicle: Vehicle,
    /// Position PD proportional gain, rad/m.
    pub position_kp: f64,
    /// Position PD derivative gain, rad s/m.
    pub position_kd: f64,
    /// Roll PID.
    pub roll: PidGains,
    /// Pitch PID.
    pub pitch: PidGains,
    /// Yaw PID.
    pub yaw: PidGains,
    /// Altitude PID.
    pub altitude: PidGains,
    /// Bounds on the integrals of the roll, pitch, yaw (rad s) and altitude (m s) PIDs.
    pub integral_limit: [f64; 4],
    /// Largest roll and pitch command, rad.
    pub max_tilt: f64,
    /// Largest thrust command, N.
    pub max_thrust: f64,
    /// What the allocation gives up when the rotors cannot deliver f and M (the thesis'
    /// clipping by default).
    #[serde(default)]
    pub allocation: AllocationMode,
    /// Sample period, s (the integrals' step).
    pub sample_period: f64,
}

impl Default for CascadeParameters {
    /// The thesis' gains (section 5.4) on the thesis vehicle; tilt limit 30°, thrust limit
    /// the four rotors at w_max.
    fn default() -> Self {
        let vehicle = Vehicle::default();
        let max_thrust = 4.0 * vehicle.c_t * vehicle.w_max * vehicle.w_max;
        CascadeParameters {
            vehicle,
            position_kp: 0.32,
            position_kd: 0.11,
            roll: PidGains::new(6.4, 1.1, 4.4),
            pitch: PidGains::new(6.4, 1.1, 4.6),
            yaw: PidGains::new(4.0, 0.5, 3.5),
            altitude: PidGains::new(6.0, 1.1, 4.8),
            integral_limit: [0.5, 0.5, 0.5, 2.0],
            max_tilt: PI / 6.0,
            max_thrust,
            allocation: AllocationMode::MixerClip,
            sample_period: 0.02,
        }
    }
}

impl CascadeParameters {
    /// Checks every parameter, naming the first bad one.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        validate_vehicle(&self.vehicle)?;
        let gains = [("position_kp", self.position_kp), ("position_kd", self.position_kd)];
        for (name, k) in gains {
            if !(k >= 0.0) {
                return Err(InvalidParameter::new(name, k, "must be >= 0"));
            }
        }
        for (name, g) in
            [("roll_pid", self.roll), ("pitch_pid", self.pitch), ("yaw_pid", self.yaw), ("altitude_pid", self.altitude)]
        {
            if !(g.kp >= 0.0 && g.ki >= 0.0 && g.kd >= 0.0) {
                return Err(InvalidParameter::new(
                    name,
                    format!("({}, {}, {})", g.kp, g.ki, g.kd),
                    "gains must be >= 0",
                ));
            }
        }
        if self.integral_limit.iter().any(|l| !(*l >= 0.0)) {
            return Err(InvalidParameter::new("integral_limit", format!("{:?}", self.integral_limit), "must be >= 0"));
        }
        if !(self.max_tilt > 0.0 && self.max_tilt < PI / 2.0) {
            return Err(InvalidParameter::new("max_tilt", self.max_tilt, "must be in (0, pi/2)"));
        }
        if !(self.max_thrust > 0.0) {
            return Err(InvalidParameter::new("max_thrust", self.max_thrust, "must be > 0"));
        }
        check_sample_period(self.sample_period)?;
        Ok(())
    }
}

/// Everything the cascade computes at a sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CascadeOutput {
    /// Commanded rotor speeds, rad/s.
    pub rotor_speed_cmd: Vector4<f64>,
    /// Commanded thrust, N.
    pub f: f64,
    /// Commanded body torque, N m.
    pub m: Vector3<f64>,
    /// Thrust the rotor commands produce on the controller's model, N (f unless the
    /// allocation saturated).
    pub f_alloc: f64,
    /// Torque the rotor commands produce on the controller's model, N m (M unless the
    /// allocation saturated).
    pub m_alloc: Vector3<f64>,
    /// Roll, pitch, yaw commands, rad.
    pub rpy_cmd: Vector3<f64>,
    /// True if a tilt, thrust or rotor-speed limit was hit.
    pub saturated: bool,
}

/// The PID cascade and its four integrals.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PidCascade {
    params: CascadeParameters,
    /// Roll, pitch, yaw, altitude.
    loops: [Pid; 4],
    /// Roll and pitch commands of the previous sample, rad.
    previous_tilt_cmd: Option<(f64, f64)>,
}

/// Errors and error rates of the four PIDs, and the angle commands.
struct LoopErrors {
    errors: [f64; 4],
    rates: [f64; 4],
    rpy_cmd: Vector3<f64>,
    tilt_clipped: bool,
}

/// Wraps an angle to (−π, π].
fn wrap_angle(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w == -PI {
        PI
    } else {
        w
    }
}

/// ZYX Euler-angle rates from body rates (thesis eq. 2.3); cos θ is kept away from zero.
fn euler_rates(rpy: &Vector3<f64>, omega: &Vector3<f64>) -> Vector3<f64> {
    let (sr, cr) = rpy.x.sin_cos();
    let cp = rpy.y.cos();
    let cp = if cp.abs() < 1e-6 { 1e-6f64.copysign(cp) } else { cp };
    let tp = rpy.y.sin() / cp;
    let (p, q, r) = (omega.x, omega.y, omega.z);
    Vector3::new(p + (sr * q + cr * r) * tp, cr * q - sr * r, (sr * q + cr * r) / cp)
}

impl PidCascade {
    /// A cascade with empty integrals.
    pub fn new(params: CascadeParameters) -> Self {
        let p = &params;
        let (m, g) = (p.vehicle.mass, p.vehicle.gravity);
        let [l_roll, l_pitch, l_yaw, l_alt] = p.integral_limit;
        let loops = [
            Pid::new(p.roll, l_roll),
            Pid::new(p.pitch, l_pitch),
            Pid::new(p.yaw, l_yaw),
            Pid::new(p.altitude, l_alt).with_output_limits(-g, p.max_thrust / m - g),
        ];
        PidCascade { params, loops, previous_tilt_cmd: None }
    }

    /// Its parameters.
    pub fn parameters(&self) -> &CascadeParameters {
        &self.params
    }

    /// The integrals of the roll, pitch, yaw and altitude PIDs.
    pub fn integrals(&self) -> [f64; 4] {
        [0, 1, 2, 3].map(|i| self.loops[i].integral())
    }

    fn loop_errors(&self, input: &ControllerInput) -> LoopErrors {
        let p = &self.params;
        let reference = &input.reference;
        let rpy = euler_zyx(&input.r);
        let rates = euler_rates(&rpy, &input.omega);
        let yaw_frame = Matrix3::new(rpy.z.cos(), -rpy.z.sin(), 0.0, rpy.z.sin(), rpy.z.cos(), 0.0, 0.0, 0.0, 1.0);
        let e = yaw_frame.transpose() * (reference.x - input.x);
        let de = yaw_frame.transpose() * (reference.v - input.v);
        let pitch_raw = -(p.position_kp * e.x + p.position_kd * de.x);
        let roll_raw = p.position_kp * e.y + p.position_kd * de.y;
        let pitch_cmd = pitch_raw.clamp(-p.max_tilt, p.max_tilt);
        let roll_cmd = roll_raw.clamp(-p.max_tilt, p.max_tilt);
        let yaw_cmd = reference.yaw;
        let (roll_cmd_rate, pitch_cmd_rate) = match self.previous_tilt_cmd {
            Some((roll, pitch)) => ((roll_cmd - roll) / p.sample_period, (pitch_cmd - pitch) / p.sample_period),
            None => (0.0, 0.0),
        };
        let yaw_cmd_rate = reference.b1.cross(&reference.db1).z;
        LoopErrors {
            errors: [roll_cmd - rpy.x, pitch_cmd - rpy.y, wrap_angle(yaw_cmd - rpy.z), input.x.z - reference.x.z],
            rates: [
                roll_cmd_rate - rates.x,
                pitch_cmd_rate - rates.y,
                yaw_cmd_rate - rates.z,
                input.v.z - reference.v.z,
            ],
            rpy_cmd: Vector3::new(roll_cmd, pitch_cmd, yaw_cmd),
            tilt_clipped: pitch_cmd != pitch_raw || roll_cmd != roll_raw,
        }
    }
}

impl DiscreteController for PidCascade {
    type Input = ControllerInput;
    type Output = CascadeOutput;

    fn output(&self, input: &ControllerInput) -> CascadeOutput {
        let p = &self.params;
        let le = self.loop_errors(input);
        let u: [(f64, bool); 4] = std::array::from_fn(|i| self.loops[i].output(le.errors[i], le.rates[i]));
        let alpha = Vector3::new(u[0].0, u[1].0, u[2].0);
        let m = p.vehicle.inertia * alpha;
        let f = (p.vehicle.mass * (p.vehicle.gravity + u[3].0)).clamp(0.0, p.max_thrust);
        let allocation = allocate(&p.vehicle, f, &m, p.allocation);
        CascadeOutput {
            rotor_speed_cmd: allocation.rotor_speed,
            f,
            m,
            f_alloc: allocation.thrust,
            m_alloc: allocation.moment,
            rpy_cmd: le.rpy_cmd,
            saturated: le.tilt_clipped || u[3].1 || allocation.saturated(),
        }
    }

    fn commit(&mut self, input: &ControllerInput, _output: &CascadeOutput) {
        let le = self.loop_errors(input);
        let dt = self.params.sample_period;
        for (i, pid) in self.loops.iter_mut().enumerate() {
            pid.commit(le.errors[i], le.rates[i], dt);
        }
        self.previous_tilt_cmd = Some((le.rpy_cmd.x, le.rpy_cmd.y));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::FlatOutput;
    use crate::so3::from_euler_zyx;

    #[test]
    fn hover_on_target_commands_weight() {
        let c = PidCascade::new(CascadeParameters::default());
        let out = c.output(&ControllerInput::default());
        let v = Vehicle::default();
        assert!((out.f - v.mass * v.gravity).abs() < 1e-12);
        assert!(out.m.norm() < 1e-15);
        assert!((out.rotor_speed_cmd - Vector4::repeat(v.hover_speed())).norm() < 1e-9);
        assert!(!out.saturated);
    }

    #[test]
    fn position_errors_give_the_signs_of_a_z_down_frame() {
        let c = PidCascade::new(CascadeParameters::default());
        // Target 0.5 m ahead: nose down by kp * 0.5 = 0.16 rad.
        let ahead =
            ControllerInput { reference: FlatOutput::at_rest(Vector3::new(0.5, 0.0, 0.0), 0.0), ..Default::default() };
        let out = c.output(&ahead);
        assert!((out.rpy_cmd.y + 0.16).abs() < 1e-15);
        assert!(out.m.y < 0.0);
        // Same target seen from a vehicle yawed by +90°: the target is to its left (−y body),
        // so it rolls left.
        let yawed = ControllerInput {
            r: from_euler_zyx(&Vector3::new(0.0, 0.0, PI / 2.0)),
            reference: FlatOutput::at_rest(Vector3::new(0.5, 0.0, 0.0), PI / 2.0),
            ..Default::default()
        };
        let out = c.output(&yawed);
        assert!((out.rpy_cmd.x + 0.16).abs() < 1e-12);
        assert!(out.rpy_cmd.y.abs() < 1e-12);
        // Target 1 m above (z = −1): more thrust, by m * kp_h * 1.
        let above =
            ControllerInput { reference: FlatOutput::at_rest(Vector3::new(0.0, 0.0, -1.0), 0.0), ..Default::default() };
        let v = Vehicle::default();
        assert!((c.output(&above).f - v.mass * (v.gravity + 6.0)).abs() < 1e-12);
    }

    #[test]
    fn tilt_and_thrust_commands_are_limited() {
        let c = PidCascade::new(CascadeParameters::default());
        let far = ControllerInput {
            reference: FlatOutput::at_rest(Vector3::new(100.0, -100.0, -100.0), 0.0),
            ..Default::default()
        };
        let out = c.output(&far);
        assert!((out.rpy_cmd.y + PI / 6.0).abs() < 1e-15 && (out.rpy_cmd.x + PI / 6.0).abs() < 1e-15);
        assert!((out.f - CascadeParameters::default().max_thrust).abs() < 1e-12);
        assert!(out.saturated);
    }

    #[test]
    fn integrals_stay_bounded_under_a_persistent_error() {
        let params = CascadeParameters::default();
        let mut c = PidCascade::new(params.clone());
        let far = ControllerInput {
            r: from_euler_zyx(&Vector3::new(0.2, -0.3, 1.0)),
            reference: FlatOutput::at_rest(Vector3::new(3.0, 2.0, -50.0), -2.0),
            ..Default::default()
        };
        for _ in 0..100_000 {
            c.commit(&far, &c.output(&far));
        }
        for (i, integral) in c.integrals().iter().enumerate() {
            assert!(integral.abs() <= params.integral_limit[i], "loop {i}: {integral}");
        }
        // The altitude PID is saturated at f_max: its integral did not wind up at all.
        assert_eq!(c.integrals()[3], 0.0);
    }

    #[test]
    fn yaw_error_takes_the_short_way_round() {
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert_eq!(wrap_angle(-PI), PI);
        assert!((wrap_angle(0.3) - 0.3).abs() < 1e-15);
    }

    #[test]
    fn euler_rates_invert_the_body_rates_at_level_attitude_and_in_general() {
        let rpy = Vector3::new(0.3, -0.4, 1.0);
        let omega = Vector3::new(0.2, -0.1, 0.5);
        // Check against d/dt of R(rpy(t)) = R hat(Ω).
        let rates = euler_rates(&rpy, &omega);
        let h = 1e-6;
        let r0 = from_euler_zyx(&rpy);
        let r1 = from_euler_zyx(&(rpy + rates * h));
        let omega_num = crate::so3::vee(&(r0.transpose() * (r1 - r0) / h));
        assert!((omega_num - omega).norm() < 1e-5);
    }
}
