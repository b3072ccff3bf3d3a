//! The hard bounds of the geometric controller's thrust vector A (z down: A ≈ m g e3 in hover,
//! thrust along −b3c, b3c = A/|A|).
//!
//! The geometric law asks for A = Kx ex + Kv ev + m g e3 − m ad without bound. Far from the
//! reference (a vehicle that has just fallen 50 m turning over) that is many times what the
//! rotors can give, and whenever it asks to accelerate down by more than g, A points up and
//! b3c commands the vehicle upside down: the law flips the vehicle to push itself down, and a
//! recovery from a flip ends in the next flip. Two layers keep it flyable:
//!
//! - before A is formed, the velocity and horizontal acceleration the position loop asks for
//!   are bounded smoothly, with their derivatives ([`super::recovery_shaping`]: a velocity
//!   command of at most 3 m/s sideways and 3 m/s up or down, a horizontal demand below
//!   12 m/s², 51° of tilt in hover). This replaced a bound of 5 m on the position error, with
//!   which the vehicle approached at kx 5 / kv ≈ 11 to 14 m/s and fell into a horizontal limit
//!   cycle of ±10 to 24 m after levelling;
//! - the thrust vector itself (PX4's tilt limit and vertical-priority thrust saturation), here,
//!   in order:
//!
//! 1. the vertical part is kept between a tenth of the weight (upright, near free fall, when
//!    the law asks to fall faster than g) and the rotors' total thrust;
//! 2. the horizontal part is bounded by the tilt limit, |A_h| <= A_z tan(θmax);
//! 3. the horizontal part is shortened further if |A| would exceed the rotors' total thrust,
//!    so that the vertical part (the height) has priority.
//!
//! The bounds are an augmentation of the published law and off by default
//! ([`ThrustLimits::enabled`]); the recovery runs turn them on. With them on, the analytic
//! desired rates also predict the vehicle's acceleration from the thrust the rotors can give
//! (see [`super::geometric`]). Within these bounds A is returned unchanged, bit for bit, so
//! flights that stay inside them (all of the thesis' runs) are the thesis' law exactly. While A is clipped here its
//! derivatives are not known and the analytic desired rates lose their feed-forward; the
//! shaping keeps A inside these bounds except while the vertical demand is clipped (braking a
//! fall at full thrust, or asking to fall faster than g).

use crate::parameter::InvalidParameter;
use crate::vehicle::Vehicle;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The default largest angle between b3c and the vertical, rad (60°: beyond the 52° of a
/// one-metre step at the thesis' gains, well short of the 90° where thrust stops holding the
/// height).
pub const MAX_TILT: f64 = std::f64::consts::FRAC_PI_3;

/// The default least vertical part of A, as a fraction of the weight.
pub const MIN_VERTICAL: f64 = 0.1;

/// The bounds of the thrust vector.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ThrustLimits {
    /// On: A is bounded as the module documentation says. Off (the default): the published law.
    pub enabled: bool,
    /// Largest angle between b3c and the vertical, rad, in (0, π/2).
    pub max_tilt: f64,
    /// Least vertical part of A, as a fraction of the controller's weight m g, in [0, 1].
    pub min_vertical: f64,
}

impl Default for ThrustLimits {
    /// Off, with the bounds [`ThrustLimits::recovery`] uses.
    fn default() -> Self {
        ThrustLimits { enabled: false, max_tilt: MAX_TILT, min_vertical: MIN_VERTICAL }
    }
}

impl ThrustLimits {
    /// On, at 60° of tilt and a tenth of the weight (the recovery runs').
    pub fn recovery() -> Self {
        ThrustLimits { enabled: true, ..ThrustLimits::default() }
    }

    /// Checks the bounds, naming the first bad one.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        if !(self.max_tilt > 0.0 && self.max_tilt < std::f64::consts::FRAC_PI_2) {
            return Err(InvalidParameter::new("max_tilt", self.max_tilt, "must be in (0, pi/2)"));
        }
        if !(0.0..=1.0).contains(&self.min_vertical) {
            return Err(InvalidParameter::new("min_thrust_fraction", self.min_vertical, "must be in [0, 1]"));
        }
        Ok(())
    }
}

/// A within `limits` (see the module documentation), and whether it had to be changed; A
/// itself when the limits are off.
pub fn limit_thrust_vector(a: &Vector3<f64>, vehicle: &Vehicle, limits: &ThrustLimits) -> (Vector3<f64>, bool) {
    if !limits.enabled {
        return (*a, false);
    }
    let tan_tilt = limits.max_tilt.tan();
    let f_max = vehicle.max_thrust();
    let z_min = (limits.min_vertical * vehicle.mass * vehicle.gravity).min(f_max);
    let horizontal = a.xy().norm();
    let within = a.z >= z_min && a.z <= f_max && horizontal <= a.z * tan_tilt && a.norm() <= f_max;
    if within || !a.iter().all(|x| x.is_finite()) {
        return (*a, false);
    }
    let z = a.z.clamp(z_min, f_max);
    let room = (f_max * f_max - z * z).max(0.0).sqrt();
    let h_max = (z * tan_tilt).min(room);
    let scale = if horizontal > h_max { h_max / horizontal } else { 1.0 };
    (Vector3::new(a.x * scale, a.y * scale, z), true)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn on() -> ThrustLimits {
        ThrustLimits::recovery()
    }

    #[test]
    fn off_the_vector_is_the_published_laws() {
        let v = Vehicle::default();
        for a in [Vector3::new(2.0, 0.0, -40.0), Vector3::new(0.0, 300.0, 30.0), Vector3::new(20.0, 0.0, 5.0)] {
            assert_eq!(limit_thrust_vector(&a, &v, &ThrustLimits::default()), (a, false));
        }
    }

    #[test]
    fn the_tilt_and_least_thrust_are_parameters() {
        let v = Vehicle::default();
        let limits = ThrustLimits { enabled: true, max_tilt: 30f64.to_radians(), min_vertical: 0.5 };
        let (a, _) = limit_thrust_vector(&Vector3::new(20.0, 0.0, 15.0), &v, &limits);
        assert!((a.x / a.z - 30f64.to_radians().tan()).abs() < 1e-12);
        let (a, _) = limit_thrust_vector(&Vector3::new(0.0, 0.0, -40.0), &v, &limits);
        assert!((a.z - 0.5 * v.mass * v.gravity).abs() < 1e-12);
        assert_eq!(ThrustLimits { max_tilt: 1.6, ..limits.clone() }.validate().unwrap_err().name, "max_tilt");
        assert_eq!(ThrustLimits { min_vertical: -0.1, ..limits }.validate().unwrap_err().name, "min_thrust_fraction");
    }

    #[test]
    fn within_the_bounds_nothing_changes() {
        let v = Vehicle::default();
        for a in [Vector3::new(0.0, 0.0, 14.7), Vector3::new(-18.9, 0.0, 14.7), Vector3::new(3.0, -2.0, 30.0)] {
            assert_eq!(limit_thrust_vector(&a, &v, &on()), (a, false));
        }
    }

    #[test]
    fn a_vector_pointing_up_becomes_upright_at_the_least_thrust() {
        let v = Vehicle::default();
        let (a, limited) = limit_thrust_vector(&Vector3::new(2.0, 0.0, -40.0), &v, &on());
        assert!(limited);
        assert!((a.z - 0.1 * v.mass * v.gravity).abs() < 1e-12);
        assert!(a.xy().norm() <= a.z * MAX_TILT.tan() + 1e-12);
        assert!(a.x > 0.0);
    }

    #[test]
    fn too_much_thrust_keeps_the_vertical_part_first() {
        let v = Vehicle::default();
        let f_max = v.max_thrust();
        // Vertical alone within f_max: the horizontal part takes what is left.
        let (a, limited) = limit_thrust_vector(&Vector3::new(0.0, 300.0, 30.0), &v, &on());
        assert!(limited);
        assert_eq!(a.z, 30.0);
        assert!((a.norm() - f_max).abs() < 1e-9 && a.y > 0.0 && a.x == 0.0);
        // Vertical beyond f_max: straight up at f_max.
        let (a, _) = limit_thrust_vector(&Vector3::new(1.0, 1.0, 1000.0), &v, &on());
        assert_eq!(a.z, f_max);
        assert!(a.xy().norm() < 1e-6);
        // Too steep a tilt: brought to θmax.
        let (a, _) = limit_thrust_vector(&Vector3::new(20.0, 0.0, 5.0), &v, &on());
        assert!((a.x / a.z - MAX_TILT.tan()).abs() < 1e-12);
    }
}
