//! The commanded attitude Rc and its angular velocity Ωc and acceleration dΩc, from the
//! thrust vector A = fc Rc e3 and the desired heading b1d, each with two time derivatives.
//!
//! Construction (Lee et al. 2010): b3c = A/|A| (down the body z axis, thrust acting along
//! −b3), b2c = normalize(b3c × b1d), b1c = b2c × b3c, Rc = [b1c b2c b3c]. The derivatives are
//! those of the construction, so Ωc = vee(Rcᵀ Ṙc) and dΩc = vee(Rcᵀ R̈c − Ωc^²) are exact.

use crate::so3::{hat, vee};
use nalgebra::{Matrix3, Vector3};

/// A vector with its first two time derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet3 {
    /// Value.
    pub value: Vector3<f64>,
    /// First derivative.
    pub d1: Vector3<f64>,
    /// Second derivative.
    pub d2: Vector3<f64>,
}

impl Jet3 {
    /// A vector with its derivatives.
    pub fn new(value: Vector3<f64>, d1: Vector3<f64>, d2: Vector3<f64>) -> Self {
        Jet3 { value, d1, d2 }
    }

    /// The cross product, differentiated twice.
    fn cross(&self, other: &Jet3) -> Jet3 {
        Jet3 {
            value: self.value.cross(&other.value),
            d1: self.d1.cross(&other.value) + self.value.cross(&other.d1),
            d2: self.d2.cross(&other.value) + 2.0 * self.d1.cross(&other.d1) + self.value.cross(&other.d2),
        }
    }

    /// The unit vector u = a/|a|, differentiated twice; `None` when |a| is below `min_norm`.
    pub fn normalized(&self, min_norm: f64) -> Option<Jet3> {
        let a = self.value;
        let n = a.norm();
        if !(n > min_norm) {
            return None;
        }
        let (da, d2a) = (self.d1, self.d2);
        let a_da = a.dot(&da);
        let n3 = n * n * n;
        let d1 = da / n - a * (a_da / n3);
        let d2 = d2a / n - da * (2.0 * a_da / n3) - a * ((da.norm_squared() + a.dot(&d2a)) / n3)
            + a * (3.0 * a_da * a_da / (n3 * n * n));
        Some(Jet3 { value: a / n, d1, d2 })
    }
}

/// The commanded attitude and its rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeCommand {
    /// Rc (body to inertial).
    pub rc: Matrix3<f64>,
    /// Ωc, body frame of Rc, rad/s.
    pub omega: Vector3<f64>,
    /// dΩc/dt, rad/s².
    pub omega_dot: Vector3<f64>,
}

/// Below this norm a direction is undefined (thrust vector or b3c × b1d).
const MIN_NORM: f64 = 1e-9;

/// Rc, Ωc, dΩc from the thrust vector `a` and heading `b1` with their derivatives.
/// `None` when the thrust vector vanishes or is parallel to b1d.
pub fn attitude_command(a: &Jet3, b1: &Jet3) -> Option<AttitudeCommand> {
    let b3 = a.normalized(MIN_NORM)?;
    let b2 = b3.cross(b1).normalized(MIN_NORM)?;
    let b1c = b2.cross(&b3);
    let columns = |f: fn(&Jet3) -> Vector3<f64>| Matrix3::from_columns(&[f(&b1c), f(&b2), f(&b3)]);
    let rc = columns(|j| j.value);
    let rc_dot = columns(|j| j.d1);
    let rc_ddot = columns(|j| j.d2);
    let omega = vee(&(rc.transpose() * rc_dot));
    let omega_dot = vee(&(rc.transpose() * rc_ddot - hat(&omega) * hat(&omega)));
    Some(AttitudeCommand { rc, omega, omega_dot })
}

/// Rc alone, from the thrust direction and the heading (no derivatives); `None` as above.
pub fn attitude_from_directions(a: &Vector3<f64>, b1: &Vector3<f64>) -> Option<Matrix3<f64>> {
    let zero = Vector3::zeros();
    attitude_command(&Jet3::new(*a, zero, zero), &Jet3::new(*b1, zero, zero)).map(|c| c.rc)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::{analytic::Helix, FlatOutput};
    use crate::so3::orthogonality_error;

    /// The thrust vector of exact tracking (no errors): A = m (g e3 − a_d), Ȧ = −m j_d,
    /// Ä = −m s_d, with the heading from the same reference.
    fn flat_command(f: &FlatOutput) -> (Jet3, Jet3) {
        let (m, g) = (1.5, 9.81);
        let a = Jet3::new(m * (g * Vector3::z() - f.a), -m * f.j, -m * f.s);
        (a, Jet3::new(f.b1, f.db1, f.d2b1))
    }

    fn command_at(t: f64) -> AttitudeCommand {
        let (a, b1) = flat_command(&Helix.at(t));
        attitude_command(&a, &b1).unwrap()
    }

    #[test]
    fn rc_is_a_rotation_with_b3_along_the_thrust_and_b1_towards_the_heading() {
        let c = command_at(0.3);
        assert!(orthogonality_error(&c.rc) < 1e-14);
        assert!((c.rc.determinant() - 1.0).abs() < 1e-14);
        let (a, b1) = flat_command(&Helix.at(0.3));
        assert!((c.rc.column(2) - a.value.normalize()).norm() < 1e-14);
        // b1c is the projection of b1d onto the plane normal to b3c.
        let b3 = a.value.normalize();
        let projected = (b1.value - b3 * b3.dot(&b1.value)).normalize();
        assert!((c.rc.column(0) - projected).norm() < 1e-14);
    }

    #[test]
    fn analytic_rates_match_central_differences_of_rc() {
        let h = 2e-5;
        for t in [0.1, 0.45, 1.3, 2.8] {
            let (before, now, after) = (command_at(t - h), command_at(t), command_at(t + h));
            // Ṙc ≈ (Rc(t+h) − Rc(t−h)) / 2h, R̈c ≈ (Rc(t+h) − 2 Rc(t) + Rc(t−h)) / h².
            let rc_dot = (after.rc - before.rc) / (2.0 * h);
            let omega = vee(&(now.rc.transpose() * rc_dot));
            assert!((omega - now.omega).norm() < 1e-6, "t = {t}: {omega} vs {}", now.omega);
            let omega_dot = (after.omega - before.omega) / (2.0 * h);
            assert!((omega_dot - now.omega_dot).norm() < 1e-6, "t = {t}: {omega_dot} vs {}", now.omega_dot);
            let rc_ddot = (after.rc - 2.0 * now.rc + before.rc) / (h * h);
            let from_rc = vee(&(now.rc.transpose() * rc_ddot - hat(&now.omega) * hat(&now.omega)));
            assert!((from_rc - now.omega_dot).norm() < 1e-4, "t = {t}");
        }
    }

    #[test]
    fn hover_command_is_level_and_still() {
        let (a, b1) = flat_command(&FlatOutput::at_rest(Vector3::zeros(), 0.0));
        let c = attitude_command(&a, &b1).unwrap();
        assert!((c.rc - Matrix3::identity()).norm() < 1e-15);
        assert_eq!(c.omega, Vector3::zeros());
        assert_eq!(c.omega_dot, Vector3::zeros());
    }

    #[test]
    fn degenerate_directions_are_refused() {
        let z = Vector3::zeros();
        assert!(attitude_from_directions(&z, &Vector3::x()).is_none());
        assert!(attitude_from_directions(&Vector3::x(), &Vector3::x()).is_none());
        assert!(attitude_from_directions(&Vector3::new(f64::NAN, 0.0, 1.0), &Vector3::x()).is_none());
    }
}
