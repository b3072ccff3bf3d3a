//! Rotation helpers on SO(3): hat/vee, quaternions, ZYX Euler angles.
//!
//! Conventions (used everywhere in the project): R maps body to inertial coordinates;
//! unit quaternions are `[w, x, y, z]` (scalar first) with R = R(q); Euler angles are
//! roll φ, pitch θ, yaw ψ in the ZYX (yaw–pitch–roll) order, R = Rz(ψ) Ry(θ) Rx(φ).

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

/// The skew-symmetric matrix with `hat(a) * b == a.cross(&b)`.
pub fn hat(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// The inverse of [`hat`] on skew-symmetric matrices (reads the skew part's entries).
pub fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(m[(2, 1)], m[(0, 2)], m[(1, 0)])
}

/// Roll, pitch, yaw (ZYX) of a rotation matrix, rad; pitch in [-π/2, π/2].
pub fn euler_zyx(r: &Matrix3<f64>) -> Vector3<f64> {
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let pitch = (-r[(2, 0)]).clamp(-1.0, 1.0).asin();
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    Vector3::new(roll, pitch, yaw)
}

/// The rotation matrix of ZYX Euler angles (roll, pitch, yaw), rad.
pub fn from_euler_zyx(rpy: &Vector3<f64>) -> Matrix3<f64> {
    UnitQuaternion::from_euler_angles(rpy.x, rpy.y, rpy.z).to_rotation_matrix().into_inner()
}

/// Orthogonality error ‖RᵀR − I‖ (Frobenius).
pub fn orthogonality_error(r: &Matrix3<f64>) -> f64 {
    (r.transpose() * r - Matrix3::identity()).norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hat_is_the_cross_product_and_vee_inverts_it() {
        let a = Vector3::new(0.3, -1.2, 2.5);
        let b = Vector3::new(-0.7, 0.4, 1.1);
        assert!((hat(&a) * b - a.cross(&b)).norm() < 1e-15);
        assert_eq!(vee(&hat(&a)), a);
    }

    #[test]
    fn euler_round_trip_and_order() {
        let rpy = Vector3::new(0.2, -0.4, 1.3);
        let r = from_euler_zyx(&rpy);
        assert!((euler_zyx(&r) - rpy).norm() < 1e-14);
        // R = Rz(yaw) Ry(pitch) Rx(roll)
        let rz = Matrix3::new(1.3f64.cos(), -1.3f64.sin(), 0.0, 1.3f64.sin(), 1.3f64.cos(), 0.0, 0.0, 0.0, 1.0);
        let ry =
            Matrix3::new((-0.4f64).cos(), 0.0, (-0.4f64).sin(), 0.0, 1.0, 0.0, -(-0.4f64).sin(), 0.0, (-0.4f64).cos());
        let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.2f64.cos(), -0.2f64.sin(), 0.0, 0.2f64.sin(), 0.2f64.cos());
        assert!((rz * ry * rx - r).norm() < 1e-14);
    }
}
