//! The vehicle: mass properties, rotor coefficients and rotor layout, and the mixer that
//! maps rotor thrusts to total thrust and body torques (thesis eq. 2.22).
//!
//! Frames: inertial frame with z down (gravity is +g e3); body frame x forward, y right,
//! z down. Thrust acts along −b3.
//!
//! Rotor numbering (seen from above, x forward):
//! - `Plus` (the thesis and Lee et al. 2010): rotor 1 on +x, 2 on +y, 3 on −x, 4 on −y.
//! - `X`: the plus layout turned 45° clockwise seen from above: rotor 1 front-right,
//!   2 back-right, 3 back-left, 4 front-left.
//! - `XFrontLeft`: the X layout numbered from the front-left rotor, clockwise seen from
//!   above: rotor 1 front-left, 2 front-right, 3 back-right, 4 back-left. This is RotorPy's
//!   numbering (its Hummingbird and Crazyflie), whose rotor 1 spins like ours: an X vehicle
//!   with every rotor turning the other way round from `X`.
//!
//! Rotors 1 and 3 spin about +b3, rotors 2 and 4 about −b3; the reaction torque of rotor i
//! on the body is −s_i cQ ω_i² b3 with s = (+1, −1, +1, −1), which gives
//! τ3 = (cQ/cT)(−T1 + T2 − T3 + T4).

use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// Revolutions per minute to rad/s.
pub const RPM: f64 = 2.0 * std::f64::consts::PI / 60.0;

/// Thesis thrust coefficient, N/(rad/s)² (1.4865e-7 N/rpm² in the thesis' QuadSim units).
pub const THESIS_CT: f64 = 1.4865e-7 / (RPM * RPM);
/// Thesis reaction-torque coefficient, N m/(rad/s)² (2.925e-9 N m/rpm²).
pub const THESIS_CQ: f64 = 2.925e-9 / (RPM * RPM);

/// Spin direction of rotor i about +b3.
pub const SPIN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

/// Rotor arrangement.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Layout {
    /// Rotor 1 on +x, 2 on +y, 3 on −x, 4 on −y.
    Plus,
    /// Plus turned 45° clockwise seen from above.
    X,
    /// X numbered from the front-left rotor: 1 front-left, 2 front-right, 3 back-right,
    /// 4 back-left (plus turned 45° counter-clockwise seen from above).
    XFrontLeft,
}

impl Layout {
    /// Integer code used by the FMUs: 0 = plus, 1 = X, 2 = X from the front-left rotor.
    pub fn from_code(code: i32) -> Option<Layout> {
        match code {
            0 => Some(Layout::Plus),
            1 => Some(Layout::X),
            2 => Some(Layout::XFrontLeft),
            _ => None,
        }
    }

    /// The inverse of [`Layout::from_code`].
    pub fn code(self) -> i32 {
        match self {
            Layout::Plus => 0,
            Layout::X => 1,
            Layout::XFrontLeft => 2,
        }
    }

    /// Position of rotor `i` (0-based) in the body frame for arm length `d`.
    pub fn rotor_position(self, i: usize, d: f64) -> Vector3<f64> {
        let offset = match self {
            Layout::Plus => 0.0,
            Layout::X => std::f64::consts::FRAC_PI_4,
            Layout::XFrontLeft => -std::f64::consts::FRAC_PI_4,
        };
        let angle = i as f64 * std::f64::consts::FRAC_PI_2 + offset;
        Vector3::new(d * angle.cos(), d * angle.sin(), 0.0)
    }
}

/// Mass properties and rotor model of a quadrotor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    /// Mass, kg.
    pub mass: f64,
    /// Inertia about the centre of mass in body axes, kg m².
    pub inertia: Matrix3<f64>,
    /// Gravitational acceleration, m/s².
    pub gravity: f64,
    /// Arm length from the centre of mass to each rotor, m.
    pub arm: f64,
    /// Thrust coefficient: T = cT ω², N/(rad/s)².
    pub c_t: f64,
    /// Reaction-torque coefficient: Q = cQ ω², N m/(rad/s)².
    pub c_q: f64,
    /// Lowest rotor speed, rad/s.
    pub w_min: f64,
    /// Highest rotor speed, rad/s.
    pub w_max: f64,
    /// Rotor arrangement.
    pub layout: Layout,
}

impl Default for Vehicle {
    /// The thesis vehicle (section 5.1).
    fn default() -> Self {
        Vehicle {
            mass: 1.5,
            inertia: Matrix3::from_diagonal(&Vector3::new(0.082, 0.082, 0.149)),
            gravity: 9.81,
            arm: 0.1857,
            c_t: THESIS_CT,
            c_q: THESIS_CQ,
            w_min: 0.0,
            w_max: 8000.0 * RPM,
            layout: Layout::Plus,
        }
    }
}

impl Vehicle {
    /// The matrix A with (f, τ1, τ2, τ3) = A (T1, T2, T3, T4).
    pub fn mixer(&self) -> Matrix4<f64> {
        let k = self.c_q / self.c_t;
        let mut a = Matrix4::zeros();
        for i in 0..4 {
            let r = self.layout.rotor_position(i, self.arm);
            // τ = r × (−T e3) = T (−r_y, r_x, 0), plus the reaction torque −s_i k T e3.
            a[(0, i)] = 1.0;
            a[(1, i)] = -r.y;
            a[(2, i)] = r.x;
            a[(3, i)] = -SPIN[i] * k;
        }
        a
    }

    /// Total thrust and body torque from rotor thrusts.
    pub fn thrust_and_torque(&self, thrusts: &Vector4<f64>) -> (f64, Vector3<f64>) {
        let w = self.mixer() * thrusts;
        (w[0], Vector3::new(w[1], w[2], w[3]))
    }

    /// Least total thrust of the four rotors, N (all at w_min).
    pub fn min_thrust(&self) -> f64 {
        4.0 * self.c_t * self.w_min * self.w_min
    }

    /// Largest total thrust of the four rotors, N (all at w_max).
    pub fn max_thrust(&self) -> f64 {
        4.0 * self.c_t * self.w_max * self.w_max
    }

    /// Rotor speed at which the four rotors together carry the weight, rad/s.
    pub fn hover_speed(&self) -> f64 {
        (self.mass * self.gravity / (4.0 * self.c_t)).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_coefficients_in_si() {
        assert!((THESIS_CT - 1.3555e-5).abs() < 1e-8);
        assert!((THESIS_CQ - 2.667e-7).abs() < 1e-9);
        let v = Vehicle::default();
        // NOTES.md: hover at about 4975 rpm, Tmax = 9.51 N at 8000 rpm.
        assert!((v.hover_speed() / RPM - 4975.0).abs() < 5.0);
        assert!((v.c_t * v.w_max * v.w_max - 9.51).abs() < 0.01);
    }

    #[test]
    fn plus_mixer_is_eq_2_22() {
        let v = Vehicle::default();
        let t = Vector4::new(1.0, 2.0, 3.0, 5.0);
        let (f, tau) = v.thrust_and_torque(&t);
        let d = v.arm;
        let k = v.c_q / v.c_t;
        assert!((f - 11.0).abs() < 1e-12);
        assert!((tau.x - d * (t[3] - t[1])).abs() < 1e-12);
        assert!((tau.y - d * (t[0] - t[2])).abs() < 1e-12);
        assert!((tau.z - k * (-t[0] + t[1] - t[2] + t[3])).abs() < 1e-12);
    }

    #[test]
    fn x_layout_rotor_1_is_front_right() {
        let r = Layout::X.rotor_position(0, 1.0);
        assert!(r.x > 0.0 && r.y > 0.0);
        let r = Layout::X.rotor_position(1, 1.0);
        assert!(r.x < 0.0 && r.y > 0.0);
    }

    #[test]
    fn x_front_left_is_rotorpys_numbering() {
        // RotorPy's Hummingbird, x forward, y left: r1 = d (1, 1)/√2, r2 = d (1, −1)/√2,
        // r3 = d (−1, −1)/√2, r4 = d (−1, 1)/√2; in our y-right frame y changes sign.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let rotorpy = [(h, h), (h, -h), (-h, -h), (-h, h)];
        for (i, (x, y_left)) in rotorpy.into_iter().enumerate() {
            let r = Layout::XFrontLeft.rotor_position(i, 1.0);
            assert!((r - Vector3::new(x, -y_left, 0.0)).norm() < 1e-15, "rotor {}", i + 1);
        }
        // Its rotor_directions (1, −1, 1, −1) put +k_m ω² on its up axis: ours −s_i cQ ω² on
        // the down axis, the same torque.
        let v = Vehicle { layout: Layout::XFrontLeft, ..Vehicle::default() };
        let (_, tau) = v.thrust_and_torque(&Vector4::new(1.0, 0.0, 0.0, 0.0));
        assert!((tau.z + v.c_q / v.c_t).abs() < 1e-15);
        assert_eq!(Layout::from_code(2), Some(Layout::XFrontLeft));
        assert_eq!(Layout::XFrontLeft.code(), 2);
        assert_eq!(Layout::from_code(3), None);
    }
}
