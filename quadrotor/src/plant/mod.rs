//! The quadrotor plant: rigid body, rotors, motors, wind and sensors.
//!
//! [`Plant`] composes the parts, each in its own module:
//! - [`rigid_body`]: thesis eq. (2.14), RK4 on (x, v, q, Ω) with the quaternion renormalised;
//! - [`rotors`]: T_i = cT ω_i², reaction torque −s_i cQ ω_i² b3, both through
//!   [`Vehicle::mixer`](crate::vehicle::Vehicle::mixer); gyroscopic torque (thesis eq. 2.12
//!   with the spin directions) τ_G = −Jr (Ω × e3) Σ s_i ω_i, the rotors' angular momentum
//!   Jr s_i ω_i b3 carried by the rotating body (the torque of rotor acceleration, Jr s_i
//!   dω_i/dt, is neglected as in the thesis);
//! - [`motors`]: speed limits and the exact first-order lag;
//! - [`dryden`]: turbulence, exactly discretised at the internal step; [`drag`]: eq. (5.6);
//! - [`aero`]: RotorPy's lumped rotor aerodynamics (rotor drag, translational lift, blade
//!   flapping, parasitic drag per body axis) and ground effect, both off by default. With
//!   every coefficient 0 and no ground effect the plant skips them entirely (the step is the
//!   thesis' bit for bit); on, each RK4 stage works them out from the hub airspeeds, or, with
//!   `aero_hold`, the step's start does and the stages add that wrench, held like the wind
//!   (first order in it, a quarter fewer instructions per flight). Eq. (5.6)'s drag on `chi` (with the wind on) adds to them: both describe the
//!   airframe's drag, so a vehicle given `drag_body` should have `chi` = 0 or the wind off;
//! - [`sensors`]: uniform noise, sample and hold; [`rng`]: the deterministic random streams.
//!
//! Time: the plant advances by a fixed internal step `dt`; a communication step of any
//! length is whole internal steps plus one shorter final step, so it lands exactly on t + h.
//! Within an internal step the rotor command, the wind velocity and the external inputs are
//! held; the motor speeds follow their exact solution at the RK4 stage times.
//!
//! Wind (only when enabled): wind = mean + turbulence, the turbulence axes being u along the
//! horizontal direction of the mean wind (inertial x when there is no horizontal mean wind),
//! v horizontal to its right (e3 × u) and w along e3 (down). The Dryden filters see the
//! airspeed V = max(|v − mean wind|, V_min): for a hovering vehicle that is the mean wind
//! speed, as the Dryden frozen-field picture wants; the floor (1 m/s by default) keeps the
//! field moving in calm air, where L/V would otherwise grow without bound.
//!
//! Random streams: stream 1 of the seed drives the wind, stream 2 the sensors, so turning
//! noise on does not change the wind and vice versa. [`Plant::reseed`] starts both again from
//! another seed between steps.
//!
//! Failure: a state that becomes non-finite (e.g. an input force of 1e308) or diverges past a
//! physical bound (position beyond [`rigid_body::POSITION_BOUND`], speed beyond
//! [`rigid_body::SPEED_BOUND`], body rates beyond [`rigid_body::BODY_RATE_BOUND`]) ends the
//! step with a [`StepError`], and so does a step that would take more than
//! [`MAX_INTERNAL_STEPS`] internal steps; the plant is left exactly as before the step.

pub mod aero;
pub mod drag;
pub mod dryden;
pub mod motors;
pub mod params;
pub mod rigid_body;
pub mod rng;
pub mod rotors;
pub mod sensors;

use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};
use serde::{Deserialize, Serialize};

pub use params::{PlantParams, SensorParams, WindParams};

use crate::parameter::InvalidParameter;
use aero::{AeroLoad, AeroModel, BodyWrench};
use dryden::{Dryden, DrydenScales};
use motors::Motors;
use rigid_body::{BodyState, RigidBody, Stage, Wrench};
use rng::Rng;
use rotors::RotorLoad;
use sensors::{Measurement, Sensors};

use crate::so3;

/// Random stream of the wind.
const WIND_STREAM: u64 = 1;
/// Random stream of the sensors.
const SENSOR_STREAM: u64 = 2;

/// The plant's inputs, held over each step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantInputs {
    /// Commanded rotor speeds, rad/s (clamped to the motor limits).
    pub rotor_speed_cmd: Vector4<f64>,
    /// External force, inertial axes, N.
    pub force_ext: Vector3<f64>,
    /// External torque, body axes, N m.
    pub torque_ext: Vector3<f64>,
}

impl Default for PlantInputs {
    fn default() -> Self {
        PlantInputs { rotor_speed_cmd: Vector4::zeros(), force_ext: Vector3::zeros(), torque_ext: Vector3::zeros() }
    }
}

/// Everything the plant reports at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantOutputs {
    /// Position, inertial, m.
    pub x: Vector3<f64>,
    /// Velocity, inertial, m/s.
    pub v: Vector3<f64>,
    /// Rotation body → inertial.
    pub r: Matrix3<f64>,
    /// Attitude quaternion (w, x, y, z).
    pub q: Vector4<f64>,
    /// Roll, pitch, yaw (ZYX), rad.
    pub rpy: Vector3<f64>,
    /// Body rates, rad/s.
    pub omega: Vector3<f64>,
    /// Rotor speeds, rad/s.
    pub rotor_speed: Vector4<f64>,
    /// Rotor thrusts, N.
    pub rotor_thrust: Vector4<f64>,
    /// Total thrust, N.
    pub thrust: f64,
    /// Wind velocity, inertial, m/s.
    pub wind: Vector3<f64>,
    /// Wind drag force, body axes, N.
    pub wind_force: Vector3<f64>,
    /// Every force on the body but gravity (rotors, aerodynamics, drag, external), body
    /// axes, N.
    pub force_body: Vector3<f64>,
    /// Every moment on the body about its centre of mass (rotors, aerodynamics, gyroscopic,
    /// disturbance, external), body axes, N m.
    pub moment_body: Vector3<f64>,
    /// The held sensor sample.
    pub measured: Measurement,
}

/// Most internal steps one call of [`Plant::step`] may take. An internal step costs some
/// 1.4·10³ instructions, so 10⁶ of them are about a second of computing: a call that needs
/// more (dt = 1e-9 s under a 1 ms communication step) would look like a hang to an importer.
pub const MAX_INTERNAL_STEPS: u64 = 1_000_000;

/// A step that could not be completed; the plant is unchanged.
#[derive(Clone, Debug, PartialEq)]
pub struct StepError {
    /// End time of the internal step that failed, or the start of a step refused before any
    /// internal step, s.
    pub time: f64,
    /// What went wrong.
    pub message: String,
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} (at t = {} s)", self.message, self.time)
    }
}

impl std::error::Error for StepError {}

/// What changes from step to step (saved before a step and restored if it fails).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Dynamic {
    time: f64,
    body: BodyState,
    rotor_speed: Vector4<f64>,
    dryden: Dryden,
    wind_rng: Rng,
    sensors: Sensors,
}

/// The quadrotor plant.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    params: PlantParams,
    body: RigidBody,
    mixer: Matrix4<f64>,
    motors: Motors,
    /// Columns: the turbulence axes u, v, w in inertial coordinates.
    wind_axes: Matrix3<f64>,
    /// Motor decay over half and over a whole nominal internal step.
    decay: (f64, f64),
    /// The rotor aerodynamics and ground effect, when any is on.
    aero: Option<AeroModel>,
    dynamic: Dynamic,
    /// Inputs, held over the next step.
    pub inputs: PlantInputs,
}

/// Turbulence axes (columns u, v, w) for a mean wind.
fn turbulence_axes(mean: &Vector3<f64>) -> Matrix3<f64> {
    let horizontal = (mean.x * mean.x + mean.y * mean.y).sqrt();
    let (c, s) = if horizontal > 0.0 { (mean.x / horizontal, mean.y / horizontal) } else { (1.0, 0.0) };
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

impl Plant {
    /// A plant at `start_time` in the initial state of `params`, with the motors already
    /// turning at the (clamped) commanded speeds of `inputs`.
    pub fn new(params: PlantParams, inputs: PlantInputs, start_time: f64) -> Result<Plant, InvalidParameter> {
        params.validate_together()?;
        Self::preview(params, inputs, start_time)
    }

    /// [`Plant::new`] checking only the rules each parameter meets alone and the motor speed
    /// range: the initial state of a parameter set not yet complete, whose other rules between
    /// parameters are checked later.
    pub fn preview(params: PlantParams, inputs: PlantInputs, start_time: f64) -> Result<Plant, InvalidParameter> {
        params.validate_each()?;
        params.validate_speed_range()?;
        let v = &params.vehicle;
        let body = RigidBody::new(v.mass, v.inertia, v.gravity)
            .ok_or_else(|| InvalidParameter::new("J", format!("{:?}", v.inertia), "must be invertible"))?;
        let motors = Motors { time_constant: params.motor_time_constant, w_min: v.w_min, w_max: v.w_max };
        let state = BodyState {
            x: params.x0,
            v: params.v0,
            q: rigid_body::quaternion_from_rpy(&params.rpy0),
            omega: params.omega0,
        };
        let mut wind_rng = Rng::new(params.seed, WIND_STREAM);
        let w = &params.wind;
        let scales = DrydenScales::low_altitude(w.spec, w.w20, w.altitude);
        let dryden = Dryden::new(scales, &mut wind_rng);
        let sensors = Sensors::new(&params.sensors, Rng::new(params.seed, SENSOR_STREAM), start_time, &state);
        let decay = (motors.decay(0.5 * params.dt), motors.decay(params.dt));
        let dynamic = Dynamic {
            time: start_time,
            body: state,
            rotor_speed: motors.clamp(&inputs.rotor_speed_cmd),
            dryden,
            wind_rng,
            sensors,
        };
        let aero = (!params.aero.is_off() || params.ground.enable).then(|| {
            AeroModel::new(
                params.aero,
                params.ground,
                std::array::from_fn(|i| v.layout.rotor_position(i, v.arm)),
                v.c_t,
            )
        });
        Ok(Plant {
            mixer: v.mixer(),
            aero,
            wind_axes: turbulence_axes(&w.mean),
            body,
            motors,
            decay,
            dynamic,
            inputs,
            params,
        })
    }

    /// The parameters in use.
    pub fn params(&self) -> &PlantParams {
        &self.params
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.dynamic.time
    }

    /// The true rigid-body state.
    pub fn state(&self) -> &BodyState {
        &self.dynamic.body
    }

    /// The Dryden turbulence scales in use.
    pub fn turbulence_scales(&self) -> &DrydenScales {
        self.dynamic.dryden.scales()
    }

    /// Changes the wind drag gain (tunable between steps).
    pub fn set_wind_gain(&mut self, gain: f64) -> Result<(), InvalidParameter> {
        if !(gain >= 0.0 && gain.is_finite()) {
            return Err(InvalidParameter::new("wind_gain", gain, "must be >= 0"));
        }
        self.params.wind.gain = gain;
        Ok(())
    }

    /// Changes the constant disturbance torque (tunable between steps).
    pub fn set_torque_dist(&mut self, torque: Vector3<f64>) -> Result<(), InvalidParameter> {
        if let Some(i) = torque.iter().position(|e| !e.is_finite()) {
            return Err(InvalidParameter::new(format!("torque_dist[{}]", i + 1), torque[i], "must be finite"));
        }
        self.params.torque_dist = torque;
        Ok(())
    }

    /// Changes the seed between steps: both random streams (wind and sensors) start again from
    /// the new seed's streams; the turbulence filter and the held measurement keep their state.
    pub fn reseed(&mut self, seed: i32) {
        self.params.seed = seed;
        self.dynamic.wind_rng = Rng::new(seed, WIND_STREAM);
        self.dynamic.sensors.reseed(Rng::new(seed, SENSOR_STREAM));
    }

    /// Rotor speeds now: the clamped command for ideal motors, else the motor state.
    fn rotor_speed(&self) -> Vector4<f64> {
        if self.motors.time_constant > 0.0 {
            self.dynamic.rotor_speed
        } else {
            self.motors.clamp(&self.inputs.rotor_speed_cmd)
        }
    }

    /// Wind velocity now, inertial.
    fn wind(&self) -> Vector3<f64> {
        if self.params.wind.enable {
            self.params.wind.mean + self.wind_axes * self.dynamic.dryden.velocity()
        } else {
            Vector3::zeros()
        }
    }

    /// Drag force in body axes for a state and a wind.
    fn drag_body(&self, s: &BodyState, r: &Matrix3<f64>, wind: &Vector3<f64>) -> Vector3<f64> {
        if self.params.wind.enable {
            let w = &self.params.wind;
            drag::wind_drag_body(&w.chi, w.gain, r, &s.v, wind)
        } else {
            Vector3::zeros()
        }
    }

    /// The rotors' load at speeds `w`, with the disturbance and input torques.
    fn rotor_load(&self, w: &Vector4<f64>) -> RotorLoad {
        let p = &self.params;
        RotorLoad::new(&self.mixer, p.vehicle.c_t, p.rotor_inertia, w, &p.torque_dist, &self.inputs.torque_ext)
    }

    /// Non-gravitational force and torque on a state under a rotor load.
    // Always inlined into the RK4 stages, like `RigidBody::derivative`.
    #[inline(always)]
    fn wrench(&self, s: &BodyState, load: &RotorLoad, wind: &Vector3<f64>) -> Wrench {
        let force = if self.params.wind.enable {
            let r = s.rotation();
            -load.thrust * r.column(2) + r * self.drag_body(s, &r, wind) + self.inputs.force_ext
        } else {
            // No drag: of R(q) only the thrust axis b3 is needed.
            -load.thrust * rigid_body::body_z_axis(&s.q) + self.inputs.force_ext
        };
        Wrench { force, torque: load.torque(&s.omega) }
    }

    /// With the aerodynamics on: the force on a state (body axes, without the external
    /// force) and every moment, under a rotor load and its aerodynamic load.
    #[inline(always)]
    fn aero_wrench(
        &self,
        model: &AeroModel,
        s: &BodyState,
        r: &Matrix3<f64>,
        load: &RotorLoad,
        aero: &AeroLoad,
        wind: &Vector3<f64>,
    ) -> BodyWrench {
        let v_air = r.transpose() * (s.v - wind);
        let added = model.wrench(aero, &v_air, &s.omega, r, &s.x);
        let mut force = added.force + self.drag_body(s, r, wind);
        force.z -= load.thrust;
        BodyWrench { force, moment: added.moment + load.torque(&s.omega) }
    }

    /// The rotor speeds at an internal step's start, middle and end (motor decays `decay` to
    /// the middle and the end), with their rotor loads. Ideal motors turn at the command
    /// throughout: one speed set, one load.
    #[inline(always)]
    fn stage_speeds(&self, decay: (f64, f64)) -> ([Vector4<f64>; 3], [RotorLoad; 3]) {
        let target = self.motors.clamp(&self.inputs.rotor_speed_cmd);
        if self.motors.time_constant > 0.0 {
            let w0 = self.dynamic.rotor_speed;
            let speeds = [w0, self.motors.advance(&w0, &target, decay.0), self.motors.advance(&w0, &target, decay.1)];
            (speeds, speeds.map(|w| self.rotor_load(&w)))
        } else {
            ([target; 3], [self.rotor_load(&target); 3])
        }
    }

    /// One internal step of length `dt`, with motor decays (`dt`/2, `dt`), ending at `t_end`.
    /// Without aerodynamics only: [`Plant::any_internal_step`] chooses.
    fn internal_step(&mut self, dt: f64, decay: (f64, f64), t_end: f64) -> Result<(), StepError> {
        let target = self.motors.clamp(&self.inputs.rotor_speed_cmd);
        // Ideal motors turn at the command throughout: one speed set, one rotor load.
        let (w_end, loads) = if self.motors.time_constant > 0.0 {
            let w0 = self.dynamic.rotor_speed;
            let w_mid = self.motors.advance(&w0, &target, decay.0);
            let w_end = self.motors.advance(&w0, &target, decay.1);
            (w_end, [self.rotor_load(&w0), self.rotor_load(&w_mid), self.rotor_load(&w_end)])
        } else {
            (target, [self.rotor_load(&target); 3])
        };
        let wind = self.wind();
        let start = &self.dynamic.body;
        // Inlined into the stages like the wrench itself.
        let next = self.body.rk4_step(
            start,
            dt,
            #[inline(always)]
            |s, stage| {
                let load = match stage {
                    Stage::Start => &loads[0],
                    Stage::Middle => &loads[1],
                    Stage::End => &loads[2],
                };
                self.wrench(s, load, &wind)
            },
        );
        self.finish_step(next, w_end, dt, t_end)
    }

    /// An internal step, with the aerodynamics if they are on.
    #[inline(always)]
    fn any_internal_step(&mut self, dt: f64, decay: (f64, f64), t_end: f64) -> Result<(), StepError> {
        match (&self.aero, self.params.aero_hold) {
            (None, _) => self.internal_step(dt, decay, t_end),
            (Some(_), false) => self.internal_step_aero(dt, decay, t_end),
            (Some(_), true) => self.internal_step_aero_held(dt, decay, t_end),
        }
    }

    /// [`Plant::internal_step`] with the aerodynamics: each stage works the rotors out at its
    /// speeds, state and airspeeds.
    #[inline(never)]
    fn internal_step_aero(&mut self, dt: f64, decay: (f64, f64), t_end: f64) -> Result<(), StepError> {
        let Some(model) = &self.aero else { return self.internal_step(dt, decay, t_end) };
        let (speeds, loads) = self.stage_speeds(decay);
        let aero_loads =
            if self.motors.time_constant > 0.0 { speeds.map(|w| model.load(&w)) } else { [model.load(&speeds[0]); 3] };
        let wind = self.wind();
        let next = self.body.rk4_step(
            &self.dynamic.body,
            dt,
            #[inline(always)]
            |s, stage| {
                let (load, aero_load) = match stage {
                    Stage::Start => (&loads[0], &aero_loads[0]),
                    Stage::Middle => (&loads[1], &aero_loads[1]),
                    Stage::End => (&loads[2], &aero_loads[2]),
                };
                let r = s.rotation();
                let b = self.aero_wrench(model, s, &r, load, aero_load, &wind);
                Wrench { force: r * b.force + self.inputs.force_ext, torque: b.moment }
            },
        );
        self.finish_step(next, speeds[2], dt, t_end)
    }

    /// [`Plant::internal_step`] with the aerodynamics of the start state held over the stages
    /// (`aero_hold`): the thesis' wrench at every stage, the aerodynamics once per step.
    // Written out beside `internal_step`: one generic step for both cost the thesis flight
    // 0.4 % and this one 3.5 % more instructions (callgrind, `quadfmi bench`).
    #[inline(never)]
    fn internal_step_aero_held(&mut self, dt: f64, decay: (f64, f64), t_end: f64) -> Result<(), StepError> {
        let Some(model) = &self.aero else { return self.internal_step(dt, decay, t_end) };
        let (speeds, loads) = self.stage_speeds(decay);
        let wind = self.wind();
        let start = &self.dynamic.body;
        let r = start.rotation();
        let v_air = r.transpose() * (start.v - wind);
        let held = model.wrench(&model.load(&speeds[0]), &v_air, &start.omega, &r, &start.x);
        // In inertial axes, as the stages add it (held in body axes, turned with each stage's
        // attitude, it costs a rotation per stage and is no more accurate).
        let held_force = r * held.force;
        let next = self.body.rk4_step(
            start,
            dt,
            #[inline(always)]
            |s, stage| {
                let load = match stage {
                    Stage::Start => &loads[0],
                    Stage::Middle => &loads[1],
                    Stage::End => &loads[2],
                };
                let w = self.wrench(s, load, &wind);
                Wrench { force: w.force + held_force, torque: w.torque + held.moment }
            },
        );
        self.finish_step(next, speeds[2], dt, t_end)
    }

    /// Ends an internal step from the state `start` to `next` with rotor speeds `w_end`: checks
    /// the new state, steps the turbulence and takes them, or leaves the plant as it was.
    #[inline(always)]
    fn finish_step(&mut self, next: BodyState, w_end: Vector4<f64>, dt: f64, t_end: f64) -> Result<(), StepError> {
        let start = &self.dynamic.body;
        // Nothing is written before the new state is known to be finite, so a failed internal
        // step leaves the plant as it was.
        let failed = || StepError { time: t_end, message: "the plant state became non-finite".into() };
        if !next.is_finite() {
            return Err(failed());
        }
        if let Some(diverged) = next.diverged() {
            return Err(StepError { time: t_end, message: diverged.to_string() });
        }
        let wp = &self.params.wind;
        if wp.enable && wp.w20 > 0.0 {
            let airspeed = (start.v - wp.mean).norm().max(wp.airspeed_floor);
            let d = &mut self.dynamic;
            let before = (d.dryden.clone(), d.wind_rng.clone());
            d.dryden.step(airspeed, dt, &mut d.wind_rng);
            if !self.wind().iter().all(|e| e.is_finite()) {
                (self.dynamic.dryden, self.dynamic.wind_rng) = before;
                return Err(failed());
            }
        } else if wp.enable && !self.wind().iter().all(|e| e.is_finite()) {
            return Err(failed());
        }
        let d = &mut self.dynamic;
        d.body = next;
        d.rotor_speed = w_end;
        d.time = t_end;
        d.sensors.update(t_end, &next);
        Ok(())
    }

    /// Advances by `h` > 0 seconds: whole internal steps, then one shorter step so that the
    /// plant lands exactly on t + h. On error the plant is left as before the call.
    #[inline]
    pub fn step(&mut self, h: f64) -> Result<(), StepError> {
        let dt = self.params.dt;
        // The usual step, one internal step up to rounding (so h is valid), needs neither the
        // check of h nor `round` and `floor`.
        if (h / dt - 1.0).abs() <= 1e-9 {
            return self.any_internal_step(dt, self.decay, self.dynamic.time + h);
        }
        self.step_in_parts(h)
    }

    /// [`Plant::step`] for any `h`, split into internal steps.
    // Kept out of line so that the usual step needs no stack frame of its own.
    #[inline(never)]
    fn step_in_parts(&mut self, h: f64) -> Result<(), StepError> {
        let t0 = self.dynamic.time;
        let t_end = t0 + h;
        let dt = self.params.dt;
        let ratio = h / dt;
        if !(h > 0.0 && h.is_finite()) {
            return Err(StepError { time: t0, message: format!("step size {h} must be > 0") });
        }
        let nearest = ratio.round();
        // A step that is a whole number of internal steps up to rounding takes no sliver.
        let (whole, rest) = if nearest >= 1.0 && (ratio - nearest).abs() <= 1e-9 * nearest {
            (nearest as u64, 0.0)
        } else {
            let whole = ratio.floor();
            (whole as u64, h - whole * dt)
        };
        if whole > MAX_INTERNAL_STEPS {
            return Err(StepError {
                time: t0,
                message: format!(
                    "a communication step of {h} s needs {ratio:.3e} internal steps of dt = {dt} s, more than the \
                     {MAX_INTERNAL_STEPS} one step may take (raise dt or shorten the communication step); nothing was computed"
                ),
            });
        }
        // A single internal step undoes itself when it fails; several need a copy to go back to.
        if whole + u64::from(rest > 0.0) == 1 {
            return if whole == 1 {
                self.any_internal_step(dt, self.decay, t_end)
            } else {
                let decay = (self.motors.decay(0.5 * rest), self.motors.decay(rest));
                self.any_internal_step(rest, decay, t_end)
            };
        }
        let backup = self.dynamic.clone();
        let result = (|| {
            for k in 1..=whole {
                let t = if k == whole && rest == 0.0 { t_end } else { t0 + k as f64 * dt };
                self.any_internal_step(dt, self.decay, t)?;
            }
            if rest > 0.0 {
                let decay = (self.motors.decay(0.5 * rest), self.motors.decay(rest));
                self.any_internal_step(rest, decay, t_end)?;
            }
            Ok(())
        })();
        if result.is_err() {
            self.dynamic = backup;
        }
        result
    }

    /// Every output at the current time, from the state and the current inputs.
    pub fn outputs(&self) -> PlantOutputs {
        let s = &self.dynamic.body;
        let r = s.rotation();
        let rotor_speed = self.rotor_speed();
        let rotor_thrust = rotor_speed.component_mul(&rotor_speed) * self.params.vehicle.c_t;
        let wind = self.wind();
        let wrench = match &self.aero {
            Some(model) => {
                self.aero_wrench(model, s, &r, &self.rotor_load(&rotor_speed), &model.load(&rotor_speed), &wind)
            }
            None => {
                // The mixer on the thrusts at hand; the rotor momentum only when there is one.
                let ft = self.mixer * rotor_thrust;
                let p = &self.params;
                let mut moment = Vector3::new(ft[1], ft[2], ft[3]) + p.torque_dist + self.inputs.torque_ext;
                if p.rotor_inertia > 0.0 {
                    moment += self.rotor_load(&rotor_speed).gyroscopic(&s.omega);
                }
                BodyWrench { force: Vector3::new(0.0, 0.0, -ft[0]) + self.drag_body(s, &r, &wind), moment }
            }
        };
        PlantOutputs {
            x: s.x,
            v: s.v,
            r,
            q: s.q,
            rpy: so3::euler_zyx(&r),
            omega: s.omega,
            rotor_speed,
            rotor_thrust,
            thrust: rotor_thrust.sum(),
            wind,
            wind_force: self.drag_body(s, &r, &wind),
            force_body: wrench.force + r.transpose() * self.inputs.force_ext,
            moment_body: wrench.moment,
            measured: self.dynamic.sensors.measurement(),
        }
    }
}

#[cfg(test)]
mod tests;
