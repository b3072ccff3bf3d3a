//! The plant's parameters, their defaults (the thesis vehicle with ideal motors, no wind,
//! no noise) and their validation.
//!
//! Validation names the offending parameter with the name the `QuadrotorPlant` FMU gives it
//! (`m`, `J`, `tau_m`, `chi[3]`, …; vector elements 1-based), so an importer's user reads the
//! same name in the error as in the variable list.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::aero::{GroundEffect, RotorAero};
use super::dryden::TurbulenceSpec;
use super::rigid_body::{BODY_RATE_BOUND, POSITION_BOUND, SPEED_BOUND};
use crate::parameter::{InvalidParameter, Number};
use crate::vehicle::Vehicle;

/// Highest altitude of the low-altitude Dryden model (1000 ft), m.
pub const LOW_ALTITUDE_LIMIT: f64 = 1000.0 * 0.3048;

/// Shortest internal step `dt`, s. A microsecond is three orders of magnitude below the
/// fastest dynamics the plant models (motor time constants of milliseconds, body rates of
/// tens of rad/s), and a 30 s flight at it is already 3·10⁷ internal steps (about a minute of
/// computing): anything shorter only stalls the simulation.
pub const MIN_DT: f64 = 1e-6;

/// Physical range of the mass `m`, kg: from a 0.1 g insect-scale vehicle to a 100 t one.
/// Outside it the model is no quadrotor any more (m = 1e-300 kg accelerates to 1e297 m).
pub const MASS_RANGE: (f64, f64) = (1e-4, 1e5);

/// Physical range of the principal moments of inertia (the diagonal of `J`), kg m²: a 0.1 g
/// vehicle of 1 cm has about 1e-9, a 100 t one of 30 m about 1e7.
pub const INERTIA_RANGE: (f64, f64) = (1e-12, 1e8);

/// Motor time constant of the QuadSim toolkit the thesis' coefficients come from, s.
/// The thesis itself flew ideal motors (time constant 0, the default here).
pub const QUADSIM_MOTOR_TIME_CONSTANT: f64 = 0.076;

/// Wind drag coefficients of thesis eq. (5.6), N s²/m² (body x, y, z).
pub const THESIS_CHI: [f64; 3] = [6.1e-3, 6.1e-3, 25e-3];

/// Wind: Dryden turbulence on top of a mean wind, acting through quadratic drag.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindParams {
    /// Master switch: when false there is no wind and no drag force at all.
    pub enable: bool,
    /// Which standard's scale lengths the turbulence uses.
    pub spec: TurbulenceSpec,
    /// Wind speed at 20 ft (6.1 m), m/s; sets the turbulence intensities. 0 = no turbulence.
    pub w20: f64,
    /// Altitude used for the turbulence scale lengths and intensities, m (0 < h ≤ 1000 ft).
    pub altitude: f64,
    /// Mean wind, inertial frame, m/s.
    pub mean: Vector3<f64>,
    /// Lowest airspeed used in the Dryden filters, m/s (a hovering vehicle in calm air
    /// would otherwise freeze the turbulence field: L/V → ∞).
    pub airspeed_floor: f64,
    /// Drag coefficients in body axes, N s²/m².
    pub chi: Vector3<f64>,
    /// Gain on the drag force (the thesis' SR test used 10).
    pub gain: f64,
}

impl Default for WindParams {
    fn default() -> Self {
        WindParams {
            enable: false,
            spec: TurbulenceSpec::MilF8785C,
            w20: 0.0,
            // 10 ft: the lowest altitude of the low-altitude model as the MATLAB Dryden block
            // evaluates it, and about where the thesis' flight (0 to 6 m) happens.
            altitude: 10.0 * 0.3048,
            mean: Vector3::zeros(),
            airspeed_floor: 1.0,
            chi: Vector3::from(THESIS_CHI),
            gain: 1.0,
        }
    }
}

/// Sensor noise amplitudes (uniform in [−a, a] per channel) and sampling period.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorParams {
    /// Position noise amplitude, m.
    pub noise_x: Vector3<f64>,
    /// Velocity noise amplitude, m/s.
    pub noise_v: Vector3<f64>,
    /// Roll/pitch/yaw noise amplitude, rad.
    pub noise_rpy: Vector3<f64>,
    /// Body-rate noise amplitude, rad/s.
    pub noise_omega: Vector3<f64>,
    /// Sample-and-hold period, s; 0 samples after every internal step.
    pub period: f64,
}

impl Default for SensorParams {
    fn default() -> Self {
        SensorParams {
            noise_x: Vector3::zeros(),
            noise_v: Vector3::zeros(),
            noise_rpy: Vector3::zeros(),
            noise_omega: Vector3::zeros(),
            // 50 Hz, the thesis' controller and noise rate.
            period: 0.02,
        }
    }
}

/// Every parameter of the plant.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantParams {
    /// Mass properties, rotor coefficients, speed limits and layout.
    pub vehicle: Vehicle,
    /// Motor time constant τm, s; 0 = ideal motor (speed follows the command at once).
    pub motor_time_constant: f64,
    /// Rotor moment of inertia about its spin axis Jr, kg m² (gyroscopic torque); 0 = none.
    pub rotor_inertia: f64,
    /// Initial position, inertial, m.
    pub x0: Vector3<f64>,
    /// Initial velocity, inertial, m/s.
    pub v0: Vector3<f64>,
    /// Initial roll, pitch, yaw, rad.
    pub rpy0: Vector3<f64>,
    /// Initial body rates, rad/s.
    pub omega0: Vector3<f64>,
    /// Internal integration step, s.
    pub dt: f64,
    /// Wind and drag.
    pub wind: WindParams,
    /// Rotor aerodynamics and parasitic drag on the airspeed (all 0: none).
    pub aero: RotorAero,
    /// Work the aerodynamic wrench (of `aero` and `ground`) out once per internal step, at
    /// its start, and hold it over the RK4 stages as the wind is held: cheaper, and first
    /// order in that wrench. False (the default): at every stage, fourth order throughout.
    pub aero_hold: bool,
    /// Ground effect on the rotor thrust.
    pub ground: GroundEffect,
    /// Constant disturbance torque, body frame, N m.
    pub torque_dist: Vector3<f64>,
    /// Sensor model.
    pub sensors: SensorParams,
    /// Seed of the wind and sensor random streams.
    pub seed: i32,
}

impl Default for PlantParams {
    fn default() -> Self {
        PlantParams {
            vehicle: Vehicle::default(),
            motor_time_constant: 0.0,
            rotor_inertia: 0.0,
            x0: Vector3::zeros(),
            v0: Vector3::zeros(),
            rpy0: Vector3::zeros(),
            omega0: Vector3::zeros(),
            dt: 1e-3,
            wind: WindParams::default(),
            aero: RotorAero::default(),
            aero_hold: false,
            ground: GroundEffect::default(),
            torque_dist: Vector3::zeros(),
            sensors: SensorParams::default(),
            seed: 1,
        }
    }
}

fn refuse(name: impl Into<String>, value: impl std::fmt::Display, why: &'static str) -> InvalidParameter {
    InvalidParameter::new(name, value, why)
}

fn positive(name: &str, value: f64) -> Result<(), InvalidParameter> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(refuse(name, Number(value), "must be > 0"))
    }
}

fn non_negative(name: &str, value: f64) -> Result<(), InvalidParameter> {
    if value >= 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(refuse(name, Number(value), "must be >= 0"))
    }
}

fn within(name: &str, value: f64, (low, high): (f64, f64), why: &'static str) -> Result<(), InvalidParameter> {
    if value >= low && value <= high {
        Ok(())
    } else {
        Err(refuse(name, Number(value), why))
    }
}

fn finite_vector(name: &str, value: &Vector3<f64>) -> Result<(), InvalidParameter> {
    match value.iter().position(|e| !e.is_finite()) {
        Some(i) => Err(refuse(format!("{name}[{}]", i + 1), value[i], "must be finite")),
        None => Ok(()),
    }
}

fn bounded_vector(name: &str, value: &Vector3<f64>, bound: f64, why: &'static str) -> Result<(), InvalidParameter> {
    for (i, e) in value.iter().enumerate() {
        within(&format!("{name}[{}]", i + 1), *e, (-bound, bound), why)?;
    }
    Ok(())
}

fn non_negative_vector(name: &str, value: &Vector3<f64>) -> Result<(), InvalidParameter> {
    for (i, e) in value.iter().enumerate() {
        non_negative(&format!("{name}[{}]", i + 1), *e)?;
    }
    Ok(())
}

fn format_matrix(m: &Matrix3<f64>) -> String {
    let row = |i: usize| format!("[{}, {}, {}]", m[(i, 0)], m[(i, 1)], m[(i, 2)]);
    format!("[{}, {}, {}]", row(0), row(1), row(2))
}

/// Checks that an inertia matrix is symmetric (to 1e-9 of its norm) and positive definite.
pub fn validate_inertia(j: &Matrix3<f64>) -> Result<(), InvalidParameter> {
    if j.iter().any(|e| !e.is_finite()) {
        return Err(refuse("J", format_matrix(j), "must be finite"));
    }
    if (j - j.transpose()).norm() > 1e-9 * j.norm() {
        return Err(refuse("J", format_matrix(j), "must be symmetric"));
    }
    // Cholesky of the symmetric part succeeds exactly when it is positive definite.
    let sym = (j + j.transpose()) * 0.5;
    if sym.cholesky().is_none() {
        return Err(refuse("J", format_matrix(j), "must be positive definite"));
    }
    Ok(())
}

impl PlantParams {
    /// Checks every parameter: first each value alone ([`PlantParams::validate_each`]), then
    /// the rules that tie several together ([`PlantParams::validate_together`]).
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        self.validate_each()?;
        self.validate_together()
    }

    /// Checks the rules every parameter value must meet on its own (what an importer can be
    /// told as it sets the value); the error names the first one that is refused.
    pub fn validate_each(&self) -> Result<(), InvalidParameter> {
        let v = &self.vehicle;
        positive("m", v.mass)?;
        within("m", v.mass, MASS_RANGE, "must be in [1e-4, 1e5] kg")?;
        for (i, e) in v.inertia.transpose().iter().enumerate() {
            let name = format!("J[{},{}]", i / 3 + 1, i % 3 + 1);
            if i % 4 == 0 {
                within(&name, *e, INERTIA_RANGE, "a principal moment must be in [1e-12, 1e8] kg m²")?;
            } else if !e.is_finite() {
                return Err(refuse(name, e, "must be finite"));
            }
        }
        non_negative("g", v.gravity)?;
        positive("d", v.arm)?;
        positive("cT", v.c_t)?;
        non_negative("cQ", v.c_q)?;
        non_negative("w_min", v.w_min)?;
        positive("w_max", v.w_max)?;
        non_negative("tau_m", self.motor_time_constant)?;
        non_negative("J_r", self.rotor_inertia)?;
        bounded_vector("x0", &self.x0, POSITION_BOUND, "must be within ±1e6 m (the plant's position bound)")?;
        bounded_vector("v0", &self.v0, SPEED_BOUND, "must be within ±1e4 m/s (the plant's speed bound)")?;
        finite_vector("rpy0", &self.rpy0)?;
        bounded_vector(
            "Omega0",
            &self.omega0,
            BODY_RATE_BOUND,
            "must be within ±1e4 rad/s (the plant's body-rate bound)",
        )?;
        positive("dt", self.dt)?;
        if self.dt < MIN_DT {
            return Err(refuse(
                "dt",
                Number(self.dt),
                "must be >= 1e-6 s (a shorter internal step only stalls the simulation)",
            ));
        }

        let w = &self.wind;
        non_negative("W20", w.w20)?;
        if !(w.altitude > 0.0 && w.altitude <= LOW_ALTITUDE_LIMIT) {
            return Err(refuse(
                "altitude",
                w.altitude,
                "must be in (0, 304.8] m (the low-altitude Dryden model, up to 1000 ft)",
            ));
        }
        finite_vector("wind_mean", &w.mean)?;
        positive("V_min", w.airspeed_floor)?;
        non_negative_vector("chi", &w.chi)?;
        non_negative("wind_gain", w.gain)?;

        let a = &self.aero;
        non_negative_vector("drag_body", &a.drag_body)?;
        non_negative("rotor_drag_xy", a.rotor_drag_xy)?;
        non_negative("rotor_drag_z", a.rotor_drag_z)?;
        non_negative("translational_lift", a.translational_lift)?;
        if !a.flap_moment.is_finite() {
            return Err(refuse("flap_moment", Number(a.flap_moment), "must be finite"));
        }
        within(
            "ground_z",
            self.ground.ground_z,
            (-POSITION_BOUND, POSITION_BOUND),
            "must be within ±1e6 m (the plant's position bound)",
        )?;
        positive("rotor_radius", self.ground.rotor_radius)?;

        finite_vector("torque_dist", &self.torque_dist)?;

        let s = &self.sensors;
        non_negative_vector("noise_x", &s.noise_x)?;
        non_negative_vector("noise_v", &s.noise_v)?;
        non_negative_vector("noise_rpy", &s.noise_rpy)?;
        non_negative_vector("noise_Omega", &s.noise_omega)?;
        non_negative("sensor_period", s.period)?;
        Ok(())
    }

    /// Checks that the motor speed range is not empty (`w_max > w_min`), without which no
    /// rotor speed can be computed.
    pub fn validate_speed_range(&self) -> Result<(), InvalidParameter> {
        let v = &self.vehicle;
        if v.w_max > v.w_min {
            Ok(())
        } else {
            Err(refuse("w_max", v.w_max, "must be > w_min"))
        }
    }

    /// Checks the rules that tie several parameters together (what an importer can only be
    /// told once it has set them all, on leaving initialisation).
    pub fn validate_together(&self) -> Result<(), InvalidParameter> {
        validate_inertia(&self.vehicle.inertia)?;
        self.validate_speed_range()?;
        let s = &self.sensors;
        // The sensors sample after internal steps: a shorter period would only ask for samples
        // that cannot be taken (0 is the explicit "after every internal step").
        if s.period > 0.0 && s.period < self.dt {
            return Err(refuse(
                "sensor_period",
                format!("{} (dt = {})", s.period, self.dt),
                "must be 0 (every internal step) or >= dt",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refused_name(change: impl FnOnce(&mut PlantParams)) -> String {
        let mut p = PlantParams::default();
        change(&mut p);
        match p.validate() {
            Err(e) => e.name,
            Ok(()) => String::from("(accepted)"),
        }
    }

    #[test]
    fn defaults_are_valid() {
        assert_eq!(PlantParams::default().validate(), Ok(()));
    }

    #[test]
    fn each_invalid_parameter_is_named() {
        assert_eq!(refused_name(|p| p.vehicle.mass = 0.0), "m");
        assert_eq!(refused_name(|p| p.vehicle.mass = -1.5), "m");
        assert_eq!(refused_name(|p| p.vehicle.inertia[(0, 1)] = 0.01), "J");
        assert_eq!(refused_name(|p| p.vehicle.inertia[(2, 2)] = -0.1), "J[3,3]");
        assert_eq!(refused_name(|p| p.vehicle.gravity = -9.81), "g");
        assert_eq!(refused_name(|p| p.vehicle.arm = 0.0), "d");
        assert_eq!(refused_name(|p| p.vehicle.c_t = 0.0), "cT");
        assert_eq!(refused_name(|p| p.vehicle.c_q = -1e-7), "cQ");
        assert_eq!(refused_name(|p| p.vehicle.w_min = -1.0), "w_min");
        assert_eq!(refused_name(|p| p.vehicle.w_max = p.vehicle.w_min), "w_max");
        assert_eq!(refused_name(|p| p.motor_time_constant = -0.076), "tau_m");
        assert_eq!(refused_name(|p| p.rotor_inertia = -1e-5), "J_r");
        assert_eq!(refused_name(|p| p.dt = 0.0), "dt");
        assert_eq!(refused_name(|p| p.wind.w20 = -1.0), "W20");
        assert_eq!(refused_name(|p| p.wind.altitude = 0.0), "altitude");
        assert_eq!(refused_name(|p| p.wind.altitude = 400.0), "altitude");
        assert_eq!(refused_name(|p| p.wind.airspeed_floor = 0.0), "V_min");
        assert_eq!(refused_name(|p| p.wind.chi.z = -0.025), "chi[3]");
        assert_eq!(refused_name(|p| p.wind.gain = -10.0), "wind_gain");
        assert_eq!(refused_name(|p| p.aero.drag_body.y = -5e-3), "drag_body[2]");
        assert_eq!(refused_name(|p| p.aero.rotor_drag_xy = -1e-4), "rotor_drag_xy");
        assert_eq!(refused_name(|p| p.aero.rotor_drag_z = f64::NAN), "rotor_drag_z");
        assert_eq!(refused_name(|p| p.aero.translational_lift = -1.0), "translational_lift");
        assert_eq!(refused_name(|p| p.aero.flap_moment = f64::INFINITY), "flap_moment");
        assert_eq!(refused_name(|p| p.ground.ground_z = f64::NAN), "ground_z");
        assert_eq!(refused_name(|p| p.ground.rotor_radius = 0.0), "rotor_radius");
        assert_eq!(refused_name(|p| p.sensors.noise_rpy.y = -0.005), "noise_rpy[2]");
        assert_eq!(refused_name(|p| p.sensors.noise_omega.x = -0.005), "noise_Omega[1]");
        assert_eq!(refused_name(|p| p.sensors.period = -0.02), "sensor_period");
    }

    #[test]
    fn values_outside_the_physical_range_are_refused_alone() {
        let refused_alone = |change: fn(&mut PlantParams)| {
            let mut p = PlantParams::default();
            change(&mut p);
            p.validate_each().map_err(|e| e.to_string()).err().unwrap_or_default()
        };
        assert_eq!(refused_alone(|p| p.vehicle.mass = 1e-300), "parameter 'm' = 1e-300: must be in [1e-4, 1e5] kg");
        assert!(refused_alone(|p| p.vehicle.mass = 2e5).starts_with("parameter 'm' = 200000: must be in"));
        assert!(refused_alone(|p| p.vehicle.inertia[(1, 1)] = 1e-20).starts_with("parameter 'J[2,2]' = 1e-20"));
        assert!(refused_alone(|p| p.vehicle.inertia[(2, 1)] = f64::NAN).starts_with("parameter 'J[3,2]' = NaN"));
        assert_eq!(
            refused_alone(|p| p.dt = 1e-9),
            "parameter 'dt' = 1e-9: must be >= 1e-6 s (a shorter internal step only stalls the simulation)"
        );
        assert_eq!(refused_alone(|p| p.dt = 1e-6), "");
        assert_eq!(
            refused_alone(|p| p.x0.y = -2e6),
            "parameter 'x0[2]' = -2000000: must be within ±1e6 m (the plant's position bound)"
        );
        assert!(refused_alone(|p| p.v0.z = 1e5).starts_with("parameter 'v0[3]' = 100000"));
        assert!(refused_alone(|p| p.omega0.x = f64::INFINITY).starts_with("parameter 'Omega0[1]' = inf"));
        // The rules between parameters wait for the whole set.
        assert_eq!(refused_alone(|p| p.vehicle.w_min = p.vehicle.w_max), "");
        assert_eq!(refused_alone(|p| p.vehicle.inertia[(0, 1)] = 0.01), "");
        assert_eq!(refused_alone(|p| p.sensors.period = 1e-4), "");
    }

    #[test]
    fn a_sensor_period_below_the_internal_step_is_refused_with_both() {
        let mut p = PlantParams::default();
        p.sensors.period = 1e-4;
        let e = p.validate().map_err(|e| e.to_string());
        assert_eq!(
            e,
            Err("parameter 'sensor_period' = 0.0001 (dt = 0.001): must be 0 (every internal step) or >= dt".into())
        );
        p.sensors.period = 0.0;
        assert_eq!(p.validate(), Ok(()));
        p.sensors.period = 1e-3;
        assert_eq!(p.validate(), Ok(()));
    }

    #[test]
    fn a_full_symmetric_positive_definite_inertia_is_accepted() {
        let j = Matrix3::new(0.082, 0.003, -0.002, 0.003, 0.09, 0.001, -0.002, 0.001, 0.149);
        assert_eq!(validate_inertia(&j), Ok(()));
        // Symmetric but indefinite: eigenvalues of [[1, 2], [2, 1]] are 3 and -1.
        let j = Matrix3::new(1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0);
        assert_eq!(validate_inertia(&j).map_err(|e| e.why), Err("must be positive definite"));
    }

    #[test]
    fn the_message_carries_name_value_and_rule() {
        let mut p = PlantParams::default();
        p.vehicle.mass = -1.0;
        let e = p.validate().err().map(|e| e.to_string());
        assert_eq!(e.as_deref(), Some("parameter 'm' = -1: must be > 0"));
    }
}
