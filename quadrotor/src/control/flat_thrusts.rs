//! The rotor thrusts that fly a reference exactly (differential flatness, Mellinger and Kumar
//! 2011): the thrust vector m(g e3 − a) and its two derivatives (from the jerk and the snap)
//! give the attitude Rc, its rate Ωc and acceleration dΩc ([`attitude_command`]), the moment
//! J dΩc + Ωc × J Ωc, and with the collective |m(g e3 − a)| the four thrusts by the inverse of
//! the mixer. A reference is flyable within the rotor limits when these stay between
//! cT w_min² and cT w_max² (with no margin left for tracking errors).

use super::attitude_command::{attitude_command, Jet3};
use crate::reference::FlatOutput;
use crate::vehicle::Vehicle;
use nalgebra::{Vector3, Vector4};

/// The four rotor thrusts, N, that fly `flat` with zero tracking error; `None` where the
/// thrust vector vanishes (free fall) or points along the heading.
pub fn flat_thrusts(vehicle: &Vehicle, flat: &FlatOutput) -> Option<Vector4<f64>> {
    let m = vehicle.mass;
    let thrust = Jet3::new(m * (vehicle.gravity * Vector3::z() - flat.a), -m * flat.j, -m * flat.s);
    let heading = Jet3::new(flat.b1, flat.db1, flat.d2b1);
    let command = attitude_command(&thrust, &heading)?;
    let j = vehicle.inertia;
    let moment = j * command.omega_dot + command.omega.cross(&(j * command.omega));
    let wrench = Vector4::new(thrust.value.norm(), moment.x, moment.y, moment.z);
    // Solved, not inverted: a second caller of the 4×4 `try_inverse` made the allocation's
    // copy of it a function call, 0.9 % more instructions per flight.
    vehicle.mixer().lu().solve(&wrench)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::{Circle, Hover};

    #[test]
    fn hover_needs_a_quarter_of_the_weight_on_each_rotor() {
        let v = Vehicle::default();
        let t = flat_thrusts(&v, &Hover { position: Vector3::new(1.0, 2.0, -3.0), yaw: 0.7 }.at(4.0)).unwrap();
        for i in 0..4 {
            assert!((t[i] - v.mass * v.gravity / 4.0).abs() < 1e-12, "{t}");
        }
    }

    #[test]
    fn a_level_circle_needs_the_centripetal_force_and_the_yaw_torque() {
        // Radius r at rate ω: |m(g e3 − a)| = m √(g² + (r ω²)²), constant; with the heading
        // turning at the circle's rate the attitude turns rigidly at ω about the vertical, so
        // dΩ = 0 and the moment is the gyroscopic Ω × J Ω alone.
        let v = Vehicle::default();
        let (r, w) = (2.0, 1.5);
        let circle = Circle { center: Vector3::zeros(), radius: r, rate: w, phase: 0.0, yaw: 0.0, yaw_rate: w };
        for t in [0.0, 1.3, 2.9] {
            let f = circle.at(t);
            let thrusts = flat_thrusts(&v, &f).unwrap();
            let total: f64 = thrusts.sum();
            let expected = v.mass * (v.gravity.powi(2) + (r * w * w).powi(2)).sqrt();
            assert!((total - expected).abs() < 1e-9 * expected, "t = {t}: {total} vs {expected}");
            // The body rate is ω about the inertial vertical: its body components are Rcᵀ ω e3.
            let (total_back, moment) = v.thrust_and_torque(&thrusts);
            assert!((total_back - expected).abs() < 1e-9 * expected);
            let a = v.mass * (v.gravity * Vector3::z() - f.a);
            let b3 = a / a.norm();
            let b2 = b3.cross(&f.b1).normalize();
            let rc = nalgebra::Matrix3::from_columns(&[b2.cross(&b3), b2, b3]);
            let omega = rc.transpose() * Vector3::new(0.0, 0.0, w);
            let gyroscopic = omega.cross(&(v.inertia * omega));
            assert!((moment - gyroscopic).norm() < 1e-9, "t = {t}: {moment} vs {gyroscopic}");
        }
    }
}
