//! The thesis' desired angular rate by differencing: Ωc from two successive commanded
//! attitudes, taken on SO(3) (Ωc = vee(log(Rc,k−1ᵀ Rc,k)) / Ts) rather than through Euler
//! angles, so it has no gimbal singularity.

use crate::so3::vee;
use nalgebra::{Matrix3, Vector3};

/// The rotation vector θ K of a rotation matrix (the vee of its matrix logarithm), accurate
/// for small angles where the textbook formula K = vee(R − Rᵀ) / (2 sin θ) loses precision.
pub fn log_so3(r: &Matrix3<f64>) -> Vector3<f64> {
    let skew = 0.5 * vee(&(r - r.transpose()));
    let sin = skew.norm();
    let cos = 0.5 * (r.trace() - 1.0);
    let theta = sin.atan2(cos);
    if sin < 1e-6 && cos > 0.0 {
        // θ / sin θ ≈ 1 + θ²/6.
        return skew * (1.0 + theta * theta / 6.0);
    }
    if sin < 1e-6 {
        // Near π: the axis is the dominant column of R + I.
        let b = r + Matrix3::identity();
        let (j, _) =
            (0..3).map(|j| (j, b.column(j).norm())).fold((0, -1.0), |acc, x| if x.1 > acc.1 { x } else { acc });
        let axis = b.column(j).normalize();
        // The skew part, however small, still tells the axis' sign.
        let sign = if axis.dot(&skew) < 0.0 { -1.0 } else { 1.0 };
        return axis * (sign * theta);
    }
    skew * (theta / sin)
}

/// Body angular velocity that takes `previous` to `current` in `period` seconds.
pub fn angular_rate(previous: &Matrix3<f64>, current: &Matrix3<f64>, period: f64) -> Vector3<f64> {
    log_so3(&(previous.transpose() * current)) / period
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};

    #[test]
    fn log_inverts_the_exponential_at_all_angles() {
        let axis = Unit::new_normalize(Vector3::new(0.3, -0.5, 0.8));
        for theta in [1e-9, 1e-4, 0.02, 1.0, 3.0, std::f64::consts::PI - 1e-9] {
            let r = Rotation3::from_axis_angle(&axis, theta).into_inner();
            let v = log_so3(&r);
            assert!((v - axis.into_inner() * theta).norm() < 1e-8 * theta.max(1e-3), "θ = {theta}");
        }
    }

    #[test]
    fn constant_rate_is_recovered_exactly() {
        let w = Vector3::new(0.4, -1.2, 2.0);
        let r0 = Rotation3::from_euler_angles(0.1, 0.2, 0.3).into_inner();
        let ts = 0.02;
        let r1 = r0 * Rotation3::new(w * ts).into_inner();
        assert!((angular_rate(&r0, &r1, ts) - w).norm() < 1e-10);
    }
}
