//! The geometric tracking controller on SE(3) (Lee, Leok and McClamroch 2010) in the
//! thesis' form (sections 3.4 and 4.10-4.11).
//!
//! Position loop, with ex = x − xd and ev = v − vd (inertial, z down):
//! A = Kx ex + Kv ev + m g e3 − m ad is the thrust vector fc Rc e3; with the thesis'
//! normalised gains Kx = m kx, Kv = m kv, in Lee's units Kx = kx, Kv = kv (per axis).
//! b3c = A/|A|, b2c = normalize(b3c × b1d), b1c = b2c × b3c (see [`super::attitude_command`]).
//! Thrust: f = A · R e3 (projection, Lee) or f = cos α (A · R e3) with α the angle between
//! R e3 and Rc e3 (thesis eq. 3.51).
//!
//! Attitude loop: eR, eΩ, Ψ of [`super::attitude_error`] and the moment
//! - Lee eq. 16: M = −KR eR − KΩ eΩ + Ω × JΩ − J(Ω^ Rᵀ Rc Ωc − Rᵀ Rc dΩc), or
//! - the variant of the authors' lab: M = −KR eR − KΩ eΩ + (Rᵀ Rc Ωc)^ J (Rᵀ Rc Ωc) + J Rᵀ Rc dΩc,
//!
//! with KR eR = J (kR ∘ eR) in the normalised convention and kR ∘ eR in Lee's.
//!
//! Ωc and dΩc are analytic (Lee 2010: the derivatives of A follow from jerk and snap, with the
//! model's own prediction of the acceleration error, a = g e3 − (f/m) R e3, and of its
//! derivative), or obtained from Rc across samples without the reference's jerk and snap:
//! through the attitude command filter of [`super::command_filter`] (a derivative with a stated
//! bandwidth), or by the thesis' raw backward differences with dΩc clipped per axis (kept to
//! show why they fail: the second difference of Rc feeds the vehicle's own motion back one to
//! two samples late, with a gain of up to 4/Ts² at 50 Hz).
//!
//! With every parameter at its default this is the published law and nothing else, for any
//! state however far from the reference: the rotor commands are the thesis' mixer inverse of
//! (f, M), clipped to the rotor limits. Each augmentation is a parameter, off by default, and
//! the recovery runs turn on the first three ([`GeometricParameters::recovery`]):
//!
//! - the recovery shaping ([`super::recovery_shaping`]): far from the reference the velocity
//!   and horizontal acceleration the position loop asks for are bounded smoothly (so that the
//!   approach is slow enough for the attitude loop to follow, without the horizontal limit
//!   cycle the unshaped law flew after a flip), and beyond Ψ = 0.7 the attitude error is
//!   steepened (so that an upside-down start leaves the saddle at 180° in a second, not in
//!   four);
//! - the thrust-vector limits ([`super::position_limits`]: tilt, least and most thrust), so
//!   that the vehicle is never commanded upside down, with which the analytic rates predict
//!   the acceleration from the thrust the rotors can give;
//! - the moment-priority allocation ([`super::allocation`]);
//! - the integral terms below.
//!
//! Inside their bounds, as in all of the thesis' runs, the first two leave the law the thesis'
//! one, bit for bit.
//!
//! Optional integral terms (Goodarzi, Lee and Lee 2013, as in the authors' lab code), off by
//! default: eIx = ∫ (c1 ex + ev) dt adds KIx eIx to A, eIR = ∫ (eΩ + c2 eR) dt adds −KIR eIR
//! to M, each integral clamped per component to ±σ (bounded windup) and frozen while the
//! allocation saturates (what the rotors cannot deliver is not integrated). Allocation
//! ([`super::allocation`]) uses the controller's own vehicle model, a separate set of
//! parameters from the plant's (so a model error is a parameter change).

use super::allocation::{allocate, AllocationMode};
use super::attitude_command::{attitude_command, attitude_from_directions, AttitudeCommand, Jet3};
use super::attitude_error::{angular_velocity_error, attitude_error, attitude_error_function};
use super::command_filter::CommandFilter;
use super::position_limits::{limit_thrust_vector, ThrustLimits};
use super::rate_difference::angular_rate;
use super::recovery_shaping::Shaping;
use super::sampled::{check_sample_period, DiscreteController};
use super::{validate_vehicle, ControllerInput};
use crate::parameter::InvalidParameter;
use crate::so3::hat;
use crate::vehicle::Vehicle;
use nalgebra::{Matrix3, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// How the gains are scaled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum GainConvention {
    /// The thesis' convention: position gains multiplied by m, attitude gains by J.
    Normalised,
    /// Lee's convention: gains in N/m, N s/m, N m/rad, N m s/rad.
    ForceTorque,
}

/// The feed-forward part of the moment law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum MomentLaw {
    /// Lee et al. 2010 eq. 16 (the thesis' eq. 3.39).
    Lee,
    /// The variant used in the authors' lab: feed-forward in the desired rate.
    DesiredRate,
}

/// How Ωc and dΩc are obtained.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum DesiredRates {
    /// From the reference's jerk and snap and the heading's derivatives (Lee 2010).
    Analytic,
    /// Rc through a critically damped second-order filter on SO(3) of the given bandwidth
    /// (rad/s): the attitude loop tracks the filter's attitude, whose rate and acceleration
    /// are exact ([`CommandFilter`]).
    Filtered {
        /// Natural frequency of the filter, rad/s.
        bandwidth: f64,
    },
    /// The thesis' raw backward differences of Rc and Ωc across samples, |dΩc| clipped per
    /// axis (rad/s²).
    RawDifference {
        /// Clip of each component of dΩc, rad/s².
        angular_accel_limit: f64,
    },
}

/// The integral terms (Goodarzi, Lee and Lee 2013; the authors' lab code), in the gain
/// convention of the other gains: KIx = m kIx and KIR = J kIR when normalised. Zero gains (the
/// default) leave the law exactly the thesis' one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IntegralGains {
    /// Gain on the position integral, per axis.
    pub kix: Vector3<f64>,
    /// Weight of ex in the position integrand c1 ex + ev, 1/s.
    pub c1: f64,
    /// Bound of each component of the position integral, m.
    pub sigma_x: f64,
    /// Gain on the attitude integral, per axis.
    pub kir: Vector3<f64>,
    /// Weight of eR in the attitude integrand eΩ + c2 eR, 1/s.
    pub c2: f64,
    /// Bound of each component of the attitude integral, rad.
    pub sigma_r: f64,
}

impl Default for IntegralGains {
    /// No integral action; the weights and bounds are those [`IntegralGains::tuned`] uses.
    fn default() -> Self {
        IntegralGains { kix: Vector3::zeros(), kir: Vector3::zeros(), ..IntegralGains::tuned() }
    }
}

impl IntegralGains {
    /// Integral action for the thesis' gains (normalised, 50 Hz). Height: with kx = 12.6,
    /// kv = 5.6 the loop s³ + kv s² + (kx + kIx) s + kIx c1 has its slow pole near
    /// −kIx c1/(kx + kIx) = −0.48 /s for kIx = 4, c1 = 2 (a 2 s time constant, well below the
    /// position loop's 3.5 rad/s, so the PD's response is kept); σx = 1 m lets kIx σx cancel an
    /// error of up to 4 m/s² (40 % of g) in the thrust model. Attitude: kIR = 2, c2 = 2 give a
    /// slow pole near −kIR c2/(kR + kIR) = −0.36 /s; σR = 0.5 lets it cancel up to 1 rad/s² of
    /// disturbance torque per unit inertia (the SR torque is 0.2 to 0.4 rad/s²).
    pub fn tuned() -> Self {
        IntegralGains {
            kix: Vector3::repeat(4.0),
            c1: 2.0,
            sigma_x: 1.0,
            kir: Vector3::repeat(2.0),
            c2: 2.0,
            sigma_r: 0.5,
        }
    }

    fn position_active(&self) -> bool {
        self.kix != Vector3::zeros()
    }

    fn attitude_active(&self) -> bool {
        self.kir != Vector3::zeros()
    }
}

/// How the thrust magnitude is taken from the thrust vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ThrustLaw {
    /// f = A · R e3.
    Projection,
    /// f = cos α (A · R e3), α the angle between R e3 and Rc e3 (thesis eq. 3.51).
    CosineScaled,
}

/// Everything the geometric controller is configured with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeometricParameters {
    /// The controller's model of the vehicle.
    pub vehicle: Vehicle,
    /// Position gain per axis.
    pub kx: Vector3<f64>,
    /// Velocity gain per axis.
    pub kv: Vector3<f64>,
    /// Attitude gain per axis.
    pub kr: Vector3<f64>,
    /// Angular-velocity gain per axis.
    pub komega: Vector3<f64>,
    /// Scaling of the gains.
    pub gains: GainConvention,
    /// Moment feed-forward.
    pub moment_law: MomentLaw,
    /// Source of Ωc and dΩc.
    pub rates: DesiredRates,
    /// Thrust magnitude law.
    pub thrust: ThrustLaw,
    /// Integral terms (none by default).
    pub integral: IntegralGains,
    /// Bounds of the position loop's velocity and acceleration demands far from the reference
    /// ([`super::recovery_shaping`]; off by default, inactive within the thesis' tracking
    /// envelope when on).
    #[serde(default)]
    pub shaping: Shaping,
    /// Bounds of the thrust vector ([`super::position_limits`]; off by default).
    #[serde(default)]
    pub limits: ThrustLimits,
    /// What the allocation gives up when the rotors cannot deliver f and M (the thesis'
    /// clipping by default).
    #[serde(default)]
    pub allocation: AllocationMode,
    /// Sample period, s (used by the differences, the filter and the integrals).
    pub sample_period: f64,
}

impl Default for GeometricParameters {
    /// The thesis' controller: normalised gains kx = 12.6, kv = 5.6, kR = 9.2, kΩ = 5.6 at 50 Hz.
    fn default() -> Self {
        GeometricParameters {
            vehicle: Vehicle::default(),
            kx: Vector3::repeat(12.6),
            kv: Vector3::repeat(5.6),
            kr: Vector3::repeat(9.2),
            komega: Vector3::repeat(5.6),
            gains: GainConvention::Normalised,
            moment_law: MomentLaw::Lee,
            rates: DesiredRates::Analytic,
            thrust: ThrustLaw::Projection,
            integral: IntegralGains::default(),
            shaping: Shaping::default(),
            limits: ThrustLimits::default(),
            allocation: AllocationMode::MixerClip,
            sample_period: 0.02,
        }
    }
}

impl GeometricParameters {
    /// The thesis' controller with the augmentations that bring a vehicle back from any
    /// attitude (the recovery runs'): the recovery shaping, the thrust-vector limits and the
    /// moment-priority allocation, each with its tuned bounds.
    pub fn recovery() -> Self {
        GeometricParameters {
            shaping: Shaping::recovery(),
            limits: ThrustLimits::recovery(),
            allocation: AllocationMode::MomentPriority,
            ..GeometricParameters::default()
        }
    }

    /// Checks every parameter, naming the first bad one.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        validate_vehicle(&self.vehicle)?;
        for (name, gain) in [("kx", &self.kx), ("kv", &self.kv), ("kR", &self.kr), ("kOmega", &self.komega)] {
            if gain.iter().any(|k| !(*k >= 0.0)) {
                return Err(InvalidParameter::new(name, format!("{:?}", gain.as_slice()), "gains must be >= 0"));
            }
        }
        check_sample_period(self.sample_period)?;
        match self.rates {
            DesiredRates::Analytic => {}
            DesiredRates::Filtered { bandwidth } => {
                // Critically damped, the explicit update stays stable below ωn Ts = 1 with margin.
                if !(bandwidth > 0.0 && bandwidth * self.sample_period <= 1.0) {
                    return Err(InvalidParameter::new(
                        "rate_bandwidth",
                        bandwidth,
                        "must be > 0 and at most 1/sample_period",
                    ));
                }
            }
            DesiredRates::RawDifference { angular_accel_limit } => {
                if !(angular_accel_limit > 0.0) {
                    return Err(InvalidParameter::new("dOmega_max", angular_accel_limit, "must be > 0"));
                }
            }
        }
        self.shaping.validate()?;
        self.limits.validate()?;
        let i = &self.integral;
        for (name, gain) in [("kIx", &i.kix), ("kIR", &i.kir)] {
            if gain.iter().any(|k| !(*k >= 0.0)) {
                return Err(InvalidParameter::new(name, format!("{:?}", gain.as_slice()), "gains must be >= 0"));
            }
        }
        for (name, value) in [("c1", i.c1), ("sigma_x", i.sigma_x), ("c2", i.c2), ("sigma_R", i.sigma_r)] {
            if !(value >= 0.0 && value.is_finite()) {
                return Err(InvalidParameter::new(name, value, "must be >= 0"));
            }
        }
        Ok(())
    }
}

/// Everything the controller computes at a sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeometricOutput {
    /// Commanded rotor speeds, rad/s.
    pub rotor_speed_cmd: Vector4<f64>,
    /// Commanded thrust (before rotor limits), N.
    pub f: f64,
    /// Commanded body torque (before rotor limits), N m.
    pub m: Vector3<f64>,
    /// Thrust the rotor commands produce on the controller's model, N (f unless saturated).
    pub f_alloc: f64,
    /// Torque the rotor commands produce on the controller's model, N m (M unless saturated).
    pub m_alloc: Vector3<f64>,
    /// Commanded attitude.
    pub rc: Matrix3<f64>,
    /// Commanded angular velocity, rad/s.
    pub omega_c: Vector3<f64>,
    /// Commanded angular acceleration, rad/s².
    pub omega_c_dot: Vector3<f64>,
    /// Attitude error.
    pub e_r: Vector3<f64>,
    /// Angular-velocity error, rad/s.
    pub e_omega: Vector3<f64>,
    /// Position error x − xd, m.
    pub e_x: Vector3<f64>,
    /// Velocity error v − vd, m/s.
    pub e_v: Vector3<f64>,
    /// Attitude error function Ψ.
    pub psi: f64,
    /// Position integral eIx (zero without integral action), m.
    pub e_ix: Vector3<f64>,
    /// Attitude integral eIR (zero without integral action), rad.
    pub e_ir: Vector3<f64>,
    /// True if the allocation could not produce f and M within the rotor limits.
    pub saturated: bool,
    /// True if the recovery shaping acted on this sample (bounded the position loop's demand or
    /// steepened the attitude error).
    pub shaped: bool,
}

/// What the differenced modes remember from the previous sample: the command and its rate
/// (for the filter, its state).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct PreviousCommand {
    rc: Matrix3<f64>,
    omega_c: Vector3<f64>,
}

/// The geometric controller: parameters and the state carried between samples.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeometricController {
    params: GeometricParameters,
    previous: Option<PreviousCommand>,
    /// The integrals, as of the last committed sample.
    e_ix: Vector3<f64>,
    e_ir: Vector3<f64>,
}

impl GeometricController {
    /// A controller that has not run yet.
    pub fn new(params: GeometricParameters) -> Self {
        GeometricController { params, previous: None, e_ix: Vector3::zeros(), e_ir: Vector3::zeros() }
    }

    /// Its parameters.
    pub fn parameters(&self) -> &GeometricParameters {
        &self.params
    }

    /// The integral terms KIx eIx (N) and KIR eIR (N m) of the committed integrals.
    fn integral_terms(&self) -> (Vector3<f64>, Vector3<f64>) {
        let p = &self.params;
        let i = &p.integral;
        let (position, attitude) = (i.kix.component_mul(&self.e_ix), i.kir.component_mul(&self.e_ir));
        match p.gains {
            GainConvention::Normalised => (position * p.vehicle.mass, p.vehicle.inertia * attitude),
            GainConvention::ForceTorque => (position, attitude),
        }
    }

    fn position_gains(&self) -> (Vector3<f64>, Vector3<f64>) {
        let p = &self.params;
        match p.gains {
            GainConvention::Normalised => (p.kx * p.vehicle.mass, p.kv * p.vehicle.mass),
            GainConvention::ForceTorque => (p.kx, p.kv),
        }
    }

    /// The attitude command when the construction is degenerate (no thrust, or thrust along
    /// the heading): keep the current thrust axis, then the current attitude.
    fn fallback_attitude(a: &Vector3<f64>, b1: &Vector3<f64>, r: &Matrix3<f64>) -> Matrix3<f64> {
        let b3 = r.column(2).into_owned();
        attitude_from_directions(a, &r.column(0).into_owned())
            .or_else(|| attitude_from_directions(&b3, b1))
            .unwrap_or(*r)
    }
}

impl DiscreteController for GeometricController {
    type Input = ControllerInput;
    type Output = GeometricOutput;

    fn output(&self, input: &ControllerInput) -> GeometricOutput {
        let p = &self.params;
        let vehicle = &p.vehicle;
        let (m, g, j) = (vehicle.mass, vehicle.gravity, vehicle.inertia);
        let reference = &input.reference;
        let r = &input.r;
        let omega = &input.omega;
        let e3 = Vector3::z();

        let e_x = input.x - reference.x;
        let e_v = input.v - reference.v;
        let (kx, kv) = self.position_gains();
        let (position_integral, attitude_integral) = self.integral_terms();
        // Far from the reference the velocity and acceleration demands are bounded (see
        // recovery_shaping); inside its knees (all of the thesis' flights) the thesis' law below.
        let shaped = p.shaping.pd_term(&kx, &kv, m, &[e_x, e_v, Vector3::zeros(), Vector3::zeros()]);
        let pd = match &shaped {
            Some(jet) => jet.value,
            None => kx.component_mul(&e_x) + kv.component_mul(&e_v),
        };
        let mut a = pd + m * g * e3 - m * reference.a;
        // Only when active, so that the law without integral action is the thesis' to the bit.
        if p.integral.position_active() {
            a += position_integral;
        }
        // The thrust vector the rotors can follow without turning over (see position_limits);
        // while it is limited, A is held on the bound and has no derivatives of its own.
        let (a, a_limited) = limit_thrust_vector(&a, vehicle, &p.limits);

        let b3 = r * e3;
        let projection = a.dot(&b3);
        let f = match p.thrust {
            ThrustLaw::Projection => projection,
            ThrustLaw::CosineScaled => {
                let norm = a.norm();
                let cos_alpha = if norm > 0.0 { projection / norm } else { 1.0 };
                cos_alpha * projection
            }
        };

        let command = match p.rates {
            DesiredRates::Analytic => {
                // Predicted acceleration error and its derivative from the model (Lee 2010).
                // With the thrust limits on, from the thrust the rotors can produce: Lee's
                // rotors could push both ways, ours cannot. Upside down f = A · R e3 is
                // negative; predicting that push made Rc turn with the vehicle and held it
                // inverted (an equilibrium of the coupled loop at roll 178°). Within the
                // limits, as in the thesis' flights, the clamp changes nothing.
                let f_model = match p.limits.enabled {
                    true => f.clamp(vehicle.min_thrust(), vehicle.max_thrust()),
                    false => f,
                };
                let e_a = g * e3 - (f_model / m) * b3 - reference.a;
                // The shaped demand has derivatives of its own; without them the slow attitude
                // loop (√kR = 3 rad/s against the position loop's 3.5) loses its feed-forward.
                let pd_d1 = match &shaped {
                    Some(_) => p.shaping.pd_term(&kx, &kv, m, &[e_x, e_v, e_a, Vector3::zeros()]).map(|j| j.d1),
                    None => None,
                };
                let da = match pd_d1 {
                    Some(d1) => d1 - m * reference.j,
                    None => kx.component_mul(&e_v) + kv.component_mul(&e_a) - m * reference.j,
                };
                let db3 = r * hat(omega) * e3;
                let df = if f_model == f { da.dot(&b3) + a.dot(&db3) } else { 0.0 };
                let e_j = -(df / m) * b3 - (f_model / m) * db3 - reference.j;
                let pd_d2 = match &shaped {
                    Some(_) => p.shaping.pd_term(&kx, &kv, m, &[e_x, e_v, e_a, e_j]).map(|j| j.d2),
                    None => None,
                };
                let d2a = match pd_d2 {
                    Some(d2) => d2 - m * reference.s,
                    None => kx.component_mul(&e_a) + kv.component_mul(&e_j) - m * reference.s,
                };
                let (da, d2a) = if a_limited { (Vector3::zeros(), Vector3::zeros()) } else { (da, d2a) };
                attitude_command(&Jet3::new(a, da, d2a), &Jet3::new(reference.b1, reference.db1, reference.d2b1))
                    .unwrap_or_else(|| AttitudeCommand {
                        rc: Self::fallback_attitude(&a, &reference.b1, r),
                        omega: Vector3::zeros(),
                        omega_dot: Vector3::zeros(),
                    })
            }
            DesiredRates::Filtered { bandwidth } => {
                let rc = attitude_from_directions(&a, &reference.b1)
                    .unwrap_or_else(|| Self::fallback_attitude(&a, &reference.b1, r));
                let filter = CommandFilter { bandwidth, period: p.sample_period };
                match &self.previous {
                    Some(prev) => filter.advance(&prev.rc, &prev.omega_c, &rc),
                    // The first sample starts the filter at rest on the command.
                    None => AttitudeCommand { rc, omega: Vector3::zeros(), omega_dot: Vector3::zeros() },
                }
            }
            DesiredRates::RawDifference { angular_accel_limit } => {
                let rc = attitude_from_directions(&a, &reference.b1)
                    .unwrap_or_else(|| Self::fallback_attitude(&a, &reference.b1, r));
                let ts = p.sample_period;
                let (omega_c, omega_dot) = match &self.previous {
                    Some(prev) => {
                        let w = angular_rate(&prev.rc, &rc, ts);
                        let dw = ((w - prev.omega_c) / ts).map(|c| c.clamp(-angular_accel_limit, angular_accel_limit));
                        (w, dw)
                    }
                    // The first sample starts from rest, as the thesis initialises its differences.
                    None => (Vector3::zeros(), Vector3::zeros()),
                };
                AttitudeCommand { rc, omega: omega_c, omega_dot }
            }
        };

        let rc = command.rc;
        let e_r = attitude_error(r, &rc);
        let e_omega = angular_velocity_error(r, omega, &rc, &command.omega);
        let psi = attitude_error_function(r, &rc);

        // Far from Rc the attitude error is steepened (see recovery_shaping); e_r is reported as
        // the geometric law defines it.
        let e_r_loop = match p.shaping.attitude_gain(psi) {
            Some(gain) => e_r * gain,
            None => e_r,
        };
        let (kr_er, ko_eo) = match p.gains {
            GainConvention::Normalised => (j * p.kr.component_mul(&e_r_loop), j * p.komega.component_mul(&e_omega)),
            GainConvention::ForceTorque => (p.kr.component_mul(&e_r_loop), p.komega.component_mul(&e_omega)),
        };
        let rtrc = r.transpose() * rc;
        let feed_forward = match p.moment_law {
            MomentLaw::Lee => {
                omega.cross(&(j * omega)) - j * (hat(omega) * rtrc * command.omega - rtrc * command.omega_dot)
            }
            MomentLaw::DesiredRate => {
                let w = rtrc * command.omega;
                w.cross(&(j * w)) + j * rtrc * command.omega_dot
            }
        };
        let mut moment = -kr_er - ko_eo + feed_forward;
        if p.integral.attitude_active() {
            moment -= attitude_integral;
        }

        let allocation = allocate(vehicle, f, &moment, p.allocation);
        GeometricOutput {
            rotor_speed_cmd: allocation.rotor_speed,
            f,
            m: moment,
            f_alloc: allocation.thrust,
            m_alloc: allocation.moment,
            rc,
            omega_c: command.omega,
            omega_c_dot: command.omega_dot,
            e_r,
            e_omega,
            e_x,
            e_v,
            psi,
            e_ix: self.e_ix,
            e_ir: self.e_ir,
            saturated: allocation.saturated(),
            shaped: shaped.is_some() || p.shaping.attitude_gain(psi).is_some(),
        }
    }

    fn commit(&mut self, _input: &ControllerInput, out: &GeometricOutput) {
        self.previous = Some(PreviousCommand { rc: out.rc, omega_c: out.omega_c });
        let i = &self.params.integral;
        // Conditional integration: nothing is integrated while the rotors cannot deliver.
        if !out.saturated {
            let ts = self.params.sample_period;
            let clamp = |v: Vector3<f64>, bound: f64| v.map(|c| c.clamp(-bound, bound));
            if i.position_active() {
                self.e_ix = clamp(self.e_ix + (out.e_x * i.c1 + out.e_v) * ts, i.sigma_x);
            }
            if i.attitude_active() {
                self.e_ir = clamp(self.e_ir + (out.e_omega + out.e_r * i.c2) * ts, i.sigma_r);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::position_limits::MAX_TILT;
    use crate::reference::FlatOutput;
    use crate::so3::from_euler_zyx;

    #[test]
    fn hover_on_target_commands_weight_and_no_torque() {
        let c = GeometricController::new(GeometricParameters::default());
        let out = c.output(&ControllerInput::default());
        let v = Vehicle::default();
        assert!((out.f - v.mass * v.gravity).abs() < 1e-12);
        assert!(out.m.norm() < 1e-12);
        assert!((out.rotor_speed_cmd - Vector4::repeat(v.hover_speed())).norm() < 1e-9);
        assert!(out.e_r.norm() < 1e-15 && out.psi.abs() < 1e-15);
        assert!(!out.saturated);
    }

    #[test]
    fn position_error_tilts_thrust_towards_the_target() {
        // The published law (a 1 m step from rest is beyond the recovery shaping's knees).
        let c = GeometricController::new(GeometricParameters::default());
        // Target 1 m ahead (+x): thrust (along −b3c) must lean forward, i.e. b3c gets −x.
        let input =
            ControllerInput { reference: FlatOutput::at_rest(Vector3::new(1.0, 0.0, 0.0), 0.0), ..Default::default() };
        let out = c.output(&input);
        let v = Vehicle::default();
        let b3c = out.rc.column(2);
        let expected = Vector3::new(-12.6, 0.0, v.gravity).normalize();
        assert!((b3c - expected).norm() < 1e-12);
        // Tilting b3 towards −x is a nose-down pitch: a negative moment about b2.
        assert!(out.m.y < 0.0);
        assert!(out.e_x.x == -1.0);
    }

    #[test]
    fn by_default_far_from_the_reference_the_law_is_the_published_one() {
        // 40 m off, 20 m/s, tilted 150° and spinning: nothing bounds A, f = A · R e3, and the
        // rotor commands are the mixer inverse of (f, M), each clipped to its limits.
        let v = Vehicle::default();
        let input = ControllerInput {
            x: Vector3::new(30.0, -20.0, 18.0),
            v: Vector3::new(-12.0, 15.0, 5.0),
            r: from_euler_zyx(&Vector3::new(150f64.to_radians(), -0.4, 2.0)),
            omega: Vector3::new(3.0, -2.0, 1.0),
            reference: crate::reference::analytic::Helix.at(1.3),
        };
        let out = GeometricController::new(GeometricParameters::default()).output(&input);
        let (e_x, e_v) = (input.x - input.reference.x, input.v - input.reference.v);
        let a = (e_x * 12.6 + e_v * 5.6 + Vector3::z() * v.gravity - input.reference.a) * v.mass;
        assert_eq!(out.f, a.dot(&(input.r * Vector3::z())));
        assert!(!out.shaped && out.saturated);
        assert!((out.rc.column(2) - a.normalize()).norm() < 1e-15);
        let exact = (v.mixer().try_inverse().unwrap() * Vector4::new(out.f, out.m.x, out.m.y, out.m.z)) / v.c_t;
        let (lo, hi) = (v.w_min * v.w_min, v.w_max * v.w_max);
        assert_eq!(out.rotor_speed_cmd, exact.map(|w2| w2.clamp(lo, hi).sqrt()));
    }

    /// Inputs near the reference (errors of the thesis' flights and a few times more) on
    /// consecutive samples along the helix, with tilts and rates.
    fn inputs_within_the_envelope() -> Vec<ControllerInput> {
        let helix = crate::reference::analytic::Helix;
        (0..150)
            .map(|k| {
                let t = 0.02 * k as f64;
                let reference = helix.at(t);
                let s = (3.0 * t).sin();
                ControllerInput {
                    x: reference.x + Vector3::new(0.1 * s, -0.05, 0.2 * s),
                    v: reference.v + Vector3::new(-0.3 * s, 0.1, 0.4),
                    r: from_euler_zyx(&Vector3::new(0.2 * s, -0.1, reference.yaw + 0.1 * s)),
                    omega: Vector3::new(0.5 * s, -0.2, 0.1),
                    reference,
                }
            })
            .collect()
    }

    /// The recovery set without its shaping (the thrust limits and moment priority only).
    fn shaping_off() -> GeometricParameters {
        GeometricParameters { shaping: Shaping::default(), ..GeometricParameters::recovery() }
    }

    #[test]
    fn within_the_envelope_the_shaping_and_thrust_limits_leave_the_published_law_bit_for_bit() {
        for rates in [
            DesiredRates::Analytic,
            DesiredRates::Filtered { bandwidth: 10.0 },
            DesiredRates::RawDifference { angular_accel_limit: 50.0 },
        ] {
            // The allocation mode is the same on both sides: it acts when the rotors saturate,
            // which some of these samples do (its own tests check it).
            let mut on = GeometricController::new(GeometricParameters { rates, ..GeometricParameters::recovery() });
            let mut off = GeometricController::new(GeometricParameters {
                rates,
                allocation: AllocationMode::MomentPriority,
                ..Default::default()
            });
            for input in inputs_within_the_envelope() {
                let (a, b) = (on.output(&input), off.output(&input));
                assert!(!a.shaped && !b.shaped, "{rates:?}: {input:?}");
                assert_eq!(a, b, "{rates:?}");
                on.commit(&input, &a);
                off.commit(&input, &b);
            }
        }
    }

    #[test]
    fn far_from_the_reference_the_tilt_demand_is_bounded() {
        // 30 m off sideways, level and at rest: the thesis' law asks for 12.6 · 30.4 = 383 m/s²
        // sideways and is held at the 60° tilt limit; the shaping asks for kv · 3 m/s = 16.8
        // m/s², brought below 12 m/s²: a tilt below atan(12 / 9.81) = 50.7°.
        let input = ControllerInput { x: Vector3::new(30.0, 5.0, 0.0), ..Default::default() };
        let tilt = |out: &GeometricOutput| {
            let b3c = out.rc.column(2);
            b3c.xy().norm().atan2(b3c.z)
        };
        let on = GeometricController::new(GeometricParameters::recovery()).output(&input);
        let off = GeometricController::new(shaping_off()).output(&input);
        assert!(on.shaped && !off.shaped);
        assert!((tilt(&off) - MAX_TILT).abs() < 1e-9, "{}", tilt(&off).to_degrees());
        assert!(tilt(&on) < (12.0f64 / 9.81).atan() && tilt(&on) > 45f64.to_radians(), "{}", tilt(&on).to_degrees());
        // Leaning back towards the target: thrust (−b3c) towards −x, −y.
        assert!(on.rc[(0, 2)] > 0.0 && on.rc[(1, 2)] > 0.0);
        assert!((on.rc.column(2).y / on.rc.column(2).x - 5.0 / 30.0).abs() < 1e-12);
    }

    #[test]
    fn shaped_analytic_rates_are_the_rate_of_the_command() {
        // 1.5 m off, moving at (−1, 0.5, 0) m/s, level: the velocity command (3.4 m/s) and the
        // horizontal demand (about 11 m/s²) are both past their knees, the thrust vector inside the
        // hard bounds. Along x(t) = x + v t + ea t²/2 with the model's predicted acceleration ea,
        // Ωc is the rate of Rc.
        let c = GeometricController::new(GeometricParameters::recovery());
        let start =
            ControllerInput { x: Vector3::new(1.5, 0.0, 0.0), v: Vector3::new(-1.0, 0.5, 0.0), ..Default::default() };
        let out = c.output(&start);
        assert!(out.shaped && !out.saturated);
        let v = Vehicle::default();
        let ea = Vector3::z() * (v.gravity - out.f / v.mass);
        let at = |t: f64| ControllerInput {
            x: start.x + start.v * t + ea * (t * t / 2.0),
            v: start.v + ea * t,
            ..start.clone()
        };
        let h = 1e-5;
        let (before, after) = (c.output(&at(-h)), c.output(&at(h)));
        let omega = crate::so3::vee(&(out.rc.transpose() * (after.rc - before.rc) / (2.0 * h)));
        assert!(out.omega_c.norm() > 0.05, "{}", out.omega_c);
        assert!((omega - out.omega_c).norm() < 1e-6, "{omega} vs {}", out.omega_c);
        let omega_dot = (after.omega_c - before.omega_c) / (2.0 * h);
        assert!((omega_dot - out.omega_c_dot).norm() < 1e-4, "{omega_dot} vs {}", out.omega_c_dot);
    }

    #[test]
    fn upside_down_the_steepened_attitude_error_turns_the_vehicle_harder() {
        // Roll 178° in hover: eR = sin 178° = 0.035; steepened by cos(θk/2) / cos 89° = 46.0 with
        // the knee at Ψk = 1 − cos θk = 0.7.
        let input =
            ControllerInput { r: from_euler_zyx(&Vector3::new(178f64.to_radians(), 0.0, 0.0)), ..Default::default() };
        let on = GeometricController::new(GeometricParameters::recovery()).output(&input);
        let off = GeometricController::new(shaping_off()).output(&input);
        assert_eq!(on.e_r, off.e_r);
        let knee = (1.0f64 - 0.7).acos();
        let gain = (knee / 2.0).cos() / 89f64.to_radians().cos();
        let j = Vehicle::default().inertia;
        let kr_er = |e: &Vector3<f64>| j * (e * 9.2);
        assert!(((on.m - off.m) - (-kr_er(&(off.e_r * (gain - 1.0))))).norm() < 1e-12);
        assert!(on.m.x.abs() > 40.0 * off.m.x.abs());
        // Below Ψ = 0.7 (a 60° roll, Ψ = 0.5) nothing changes.
        let tilted =
            ControllerInput { r: from_euler_zyx(&Vector3::new(60f64.to_radians(), 0.0, 0.0)), ..Default::default() };
        let (a, b) = (
            GeometricController::new(GeometricParameters::recovery()).output(&tilted),
            GeometricController::new(shaping_off()).output(&tilted),
        );
        assert_eq!(a.m, b.m);
    }

    #[test]
    fn gain_conventions_agree_when_lee_gains_are_scaled() {
        let v = Vehicle::default();
        let normalised = GeometricParameters::default();
        let lee = GeometricParameters {
            gains: GainConvention::ForceTorque,
            kx: normalised.kx * v.mass,
            kv: normalised.kv * v.mass,
            // Diagonal J: J (k ∘ e) = (diag(J) ∘ k) ∘ e.
            kr: v.inertia.diagonal().component_mul(&normalised.kr),
            komega: v.inertia.diagonal().component_mul(&normalised.komega),
            ..normalised.clone()
        };
        let input = ControllerInput {
            x: Vector3::new(0.1, -0.2, 0.3),
            v: Vector3::new(0.5, 0.1, -0.1),
            r: from_euler_zyx(&Vector3::new(0.1, -0.05, 0.3)),
            omega: Vector3::new(0.2, -0.1, 0.05),
            reference: crate::reference::analytic::Helix.at(0.7),
        };
        let a = GeometricController::new(normalised).output(&input);
        let b = GeometricController::new(lee).output(&input);
        assert!((a.f - b.f).abs() < 1e-12);
        assert!((a.m - b.m).norm() < 1e-12);
    }

    #[test]
    fn cosine_thrust_law_scales_by_cos_alpha() {
        let tilted = from_euler_zyx(&Vector3::new(0.3, 0.0, 0.0));
        let input = ControllerInput { r: tilted, ..Default::default() };
        let proj = GeometricController::new(GeometricParameters::default()).output(&input);
        let cos =
            GeometricController::new(GeometricParameters { thrust: ThrustLaw::CosineScaled, ..Default::default() })
                .output(&input);
        let v = Vehicle::default();
        // Rc = I (hover command), so α = 0.3 rad and A · R e3 = m g cos α.
        assert!((proj.f - v.mass * v.gravity * 0.3f64.cos()).abs() < 1e-12);
        assert!((cos.f - v.mass * v.gravity * 0.3f64.cos().powi(2)).abs() < 1e-12);
    }

    #[test]
    fn raw_differences_start_from_rest_and_follow_rc() {
        let params = GeometricParameters {
            rates: DesiredRates::RawDifference { angular_accel_limit: 1e6 },
            ..Default::default()
        };
        let mut c = GeometricController::new(params);
        let helix = crate::reference::analytic::Helix;
        let at = |t: f64| ControllerInput { reference: helix.at(t), ..Default::default() };
        let first = c.output(&at(0.0));
        assert_eq!(first.omega_c, Vector3::zeros());
        c.commit(&at(0.0), &first);
        let second = c.output(&at(0.02));
        assert!((second.omega_c - angular_rate(&first.rc, &second.rc, 0.02)).norm() < 1e-15);
        assert!((second.omega_c_dot - second.omega_c / 0.02).norm() < 1e-12);
        // A tight clip bounds dΩc.
        let mut clipped = GeometricController::new(GeometricParameters {
            rates: DesiredRates::RawDifference { angular_accel_limit: 0.5 },
            ..Default::default()
        });
        clipped.commit(&at(0.0), &clipped.output(&at(0.0)));
        assert!(clipped.output(&at(0.02)).omega_c_dot.amax() <= 0.5);
    }

    #[test]
    fn lab_moment_law_matches_lee_at_zero_error() {
        // On the reference with R = Rc and Ω = Ωc, both feed-forwards equal Ωc × JΩc + J dΩc.
        // Rc does not depend on (R, Ω), Ωc only through R, dΩc through both: three passes
        // reach the consistent state.
        let reference = crate::reference::analytic::Helix.at(0.4);
        let lee = GeometricController::new(GeometricParameters::default());
        let mut input = ControllerInput { x: reference.x, v: reference.v, reference, ..Default::default() };
        for _ in 0..3 {
            let cmd = lee.output(&input);
            input.r = cmd.rc;
            input.omega = cmd.omega_c;
        }
        let out = lee.output(&input);
        assert!(out.e_r.norm() < 1e-12 && out.e_omega.norm() < 1e-12);
        let lab =
            GeometricController::new(GeometricParameters { moment_law: MomentLaw::DesiredRate, ..Default::default() })
                .output(&input);
        let j = Vehicle::default().inertia;
        let expected = out.omega_c.cross(&(j * out.omega_c)) + j * out.omega_c_dot;
        assert!((out.m - expected).norm() < 1e-12);
        assert!((lab.m - expected).norm() < 1e-12);
    }

    #[test]
    fn validation_names_the_parameter() {
        let mut p = GeometricParameters::default();
        p.vehicle.mass = -1.0;
        assert_eq!(p.validate().unwrap_err().name, "m");
        let p = GeometricParameters { kv: Vector3::new(1.0, -1.0, 1.0), ..Default::default() };
        assert_eq!(p.validate().unwrap_err().name, "kv");
        let p = GeometricParameters { sample_period: 0.0, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().name, "sample_period");
        let mut p = GeometricParameters::default();
        p.shaping.max_speed_horizontal = 0.0;
        assert_eq!(p.validate().unwrap_err().name, "max_speed_horizontal");
        let mut p = GeometricParameters::default();
        p.shaping.knee = 1.0;
        assert_eq!(p.validate().unwrap_err().name, "shaping_knee");
        let mut p = GeometricParameters::default();
        p.limits.max_tilt = 0.0;
        assert_eq!(p.validate().unwrap_err().name, "max_tilt");
        assert!(GeometricParameters::default().validate().is_ok());
    }
}
