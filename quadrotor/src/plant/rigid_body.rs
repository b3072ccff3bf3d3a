//! The 6-DOF rigid body (thesis eq. 2.14) and its integrator.
//!
//! dx/dt = v, m dv/dt = m g e3 + F, dq/dt = ½ q ⊗ (0, Ω), J dΩ/dt = −Ω × JΩ + τ, with F the
//! non-gravitational force in inertial axes and τ the torque in body axes.
//!
//! Integrator: classical RK4 on (x, v, q, Ω) with the quaternion renormalised after each step.
//! Why: RK4 is exact for constant acceleration (free fall, hover), its error on the attitude
//! is O(dt⁴), and renormalising keeps R(q) orthogonal to rounding (‖RᵀR − I‖ ~ 1e-16) for
//! any duration, which a matrix-valued RK4 would not. Stage rotations use the formula valid
//! for non-unit quaternions (scale 2/|q|²), so every stage sees an exact rotation.

use nalgebra::{Matrix3, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// Position, velocity, attitude quaternion (w, x, y, z) and body rates.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BodyState {
    /// Position, inertial, m.
    pub x: Vector3<f64>,
    /// Velocity, inertial, m/s.
    pub v: Vector3<f64>,
    /// Attitude quaternion, scalar first; R(q) maps body to inertial.
    pub q: Vector4<f64>,
    /// Body angular velocity, rad/s.
    pub omega: Vector3<f64>,
}

/// Largest position component, m: 1000 km from the origin is no flight of a quadrotor.
pub const POSITION_BOUND: f64 = 1e6;
/// Largest velocity component, m/s: about 30 times the speed of sound.
pub const SPEED_BOUND: f64 = 1e4;
/// Largest body rate, rad/s: some 1600 turns a second, far past what a frame survives.
pub const BODY_RATE_BOUND: f64 = 1e4;

/// A state component beyond its physical bound: the state has diverged.
#[derive(Clone, Debug, PartialEq)]
pub struct Diverged {
    /// The plant output it is seen on (`x`, `v`, `Omega`).
    pub name: &'static str,
    /// Its value.
    pub value: Vector3<f64>,
    /// The bound one of its components passed.
    pub bound: f64,
}

impl std::fmt::Display for Diverged {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = &self.value;
        write!(
            f,
            "the plant state diverged: {} = [{:e}, {:e}, {:e}] is beyond ±{:e}",
            self.name, v.x, v.y, v.z, self.bound
        )
    }
}

impl BodyState {
    /// `self + k * d`, component-wise (d a time derivative).
    fn add_scaled(&self, k: f64, d: &BodyState) -> BodyState {
        BodyState { x: self.x + d.x * k, v: self.v + d.v * k, q: self.q + d.q * k, omega: self.omega + d.omega * k }
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        // 0 e is 0 for a finite e and NaN otherwise, so one sum checks all thirteen
        // without a branch per component.
        let zeros = self.x * 0.0 + self.v * 0.0 + self.omega * 0.0;
        zeros.sum() + (self.q * 0.0).sum() == 0.0
    }

    /// The first of position, velocity and body rates (for a finite state) with a component
    /// beyond its bound ([`POSITION_BOUND`], [`SPEED_BOUND`], [`BODY_RATE_BOUND`]).
    #[inline]
    pub fn diverged(&self) -> Option<Diverged> {
        if self.x.amax() <= POSITION_BOUND && self.v.amax() <= SPEED_BOUND && self.omega.amax() <= BODY_RATE_BOUND {
            return None;
        }
        self.which_diverged()
    }

    #[cold]
    fn which_diverged(&self) -> Option<Diverged> {
        [("x", self.x, POSITION_BOUND), ("v", self.v, SPEED_BOUND), ("Omega", self.omega, BODY_RATE_BOUND)]
            .into_iter()
            .find(|(_, value, bound)| value.amax().is_nan() || value.amax() > *bound)
            .map(|(name, value, bound)| Diverged { name, value, bound })
    }

    /// The rotation matrix body → inertial.
    pub fn rotation(&self) -> Matrix3<f64> {
        rotation(&self.q)
    }
}

/// Rotation matrix of a quaternion (w, x, y, z), exact for any non-zero norm.
pub fn rotation(q: &Vector4<f64>) -> Matrix3<f64> {
    let (w, x, y, z) = (q[0], q[1], q[2], q[3]);
    let s = 2.0 / (w * w + x * x + y * y + z * z);
    let (xx, yy, zz) = (s * x * x, s * y * y, s * z * z);
    let (xy, xz, yz) = (s * x * y, s * x * z, s * y * z);
    let (wx, wy, wz) = (s * w * x, s * w * y, s * w * z);
    #[rustfmt::skip]
    let r = Matrix3::new(
        1.0 - yy - zz, xy - wz, xz + wy,
        xy + wz, 1.0 - xx - zz, yz - wx,
        xz - wy, yz + wx, 1.0 - xx - yy,
    );
    r
}

/// The third column b3 of [`rotation`]`(q)`, the body z axis in inertial axes, computed the
/// same way (bit for bit) without the other six entries.
pub fn body_z_axis(q: &Vector4<f64>) -> Vector3<f64> {
    let (w, x, y, z) = (q[0], q[1], q[2], q[3]);
    let s = 2.0 / (w * w + x * x + y * y + z * z);
    let (xx, yy) = (s * x * x, s * y * y);
    let (xz, yz) = (s * x * z, s * y * z);
    let (wx, wy) = (s * w * x, s * w * y);
    Vector3::new(xz + wy, yz - wx, 1.0 - xx - yy)
}

/// The quaternion (w, x, y, z) of ZYX roll, pitch, yaw (same convention as [`crate::so3`]).
pub fn quaternion_from_rpy(rpy: &Vector3<f64>) -> Vector4<f64> {
    let q = UnitQuaternion::from_euler_angles(rpy.x, rpy.y, rpy.z);
    Vector4::new(q.w, q.i, q.j, q.k)
}

/// Non-gravitational force (inertial axes, N) and torque (body axes, N m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wrench {
    /// Force, inertial, N.
    pub force: Vector3<f64>,
    /// Torque, body, N m.
    pub torque: Vector3<f64>,
}

/// Where in an RK4 step a stage sits: t, t + dt/2 (two stages) or t + dt.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// At t.
    Start,
    /// At t + dt/2.
    Middle,
    /// At t + dt.
    End,
}

/// Mass properties and gravity.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigidBody {
    mass: f64,
    inertia: Matrix3<f64>,
    inertia_inv: Matrix3<f64>,
    /// With the body axes along the principal axes: the diagonals of `inertia` and of
    /// `inertia_inv`, all that is left of the two matrices.
    principal: Option<(Vector3<f64>, Vector3<f64>)>,
    gravity: f64,
}

impl RigidBody {
    /// A body of mass `mass` (kg), inertia `inertia` (kg m², symmetric positive definite)
    /// under gravity `gravity` (m/s², along +e3); `None` if the inertia is singular.
    pub fn new(mass: f64, inertia: Matrix3<f64>, gravity: f64) -> Option<RigidBody> {
        let inertia = (inertia + inertia.transpose()) * 0.5;
        let inertia_inv = inertia.try_inverse()?;
        let diagonal = (0..3).all(|i| (0..3).all(|j| i == j || inertia[(i, j)] == 0.0));
        let principal = diagonal.then(|| (inertia.diagonal(), inertia_inv.diagonal()));
        Some(RigidBody { mass, inertia, inertia_inv, principal, gravity })
    }

    /// The symmetrised inertia used.
    pub fn inertia(&self) -> &Matrix3<f64> {
        &self.inertia
    }

    /// Time derivative of the state under a wrench.
    // Always inlined into the RK4 stages: a call would make every live vector register be
    // saved around it (x86-64 has no callee-saved XMM registers).
    #[inline(always)]
    pub fn derivative(&self, s: &BodyState, wrench: &Wrench) -> BodyState {
        let (w, x, y, z) = (s.q[0], s.q[1], s.q[2], s.q[3]);
        let (p, q, r) = (s.omega.x, s.omega.y, s.omega.z);
        // ½ q ⊗ (0, Ω)
        let dq = 0.5
            * Vector4::new(-x * p - y * q - z * r, w * p + y * r - z * q, w * q + z * p - x * r, w * r + x * q - y * p);
        // J⁻¹ (τ − Ω × JΩ); on principal axes the diagonal products alone, which are what
        // the full products add up to when the rest of the matrices are zeros.
        let omega_dot = match &self.principal {
            Some((j, j_inv)) => j_inv.component_mul(&(wrench.torque - s.omega.cross(&j.component_mul(&s.omega)))),
            None => self.inertia_inv * (wrench.torque - s.omega.cross(&(self.inertia * s.omega))),
        };
        // g e3 + F/m, adding g only to the one component it changes.
        let mut v_dot = wrench.force / self.mass;
        v_dot.z += self.gravity;
        BodyState { x: s.v, v: v_dot, q: dq, omega: omega_dot }
    }

    /// One RK4 step of length `dt`. `wrench(state, stage)` gives the wrench on a stage state
    /// at the stage's time (best an `#[inline(always)]` closure, as for [`Self::derivative`]).
    pub fn rk4_step(&self, s: &BodyState, dt: f64, mut wrench: impl FnMut(&BodyState, Stage) -> Wrench) -> BodyState {
        let half = 0.5 * dt;
        let k1 = self.derivative(s, &wrench(s, Stage::Start));
        let s2 = s.add_scaled(half, &k1);
        let k2 = self.derivative(&s2, &wrench(&s2, Stage::Middle));
        let s3 = s.add_scaled(half, &k2);
        let k3 = self.derivative(&s3, &wrench(&s3, Stage::Middle));
        let s4 = s.add_scaled(dt, &k3);
        let k4 = self.derivative(&s4, &wrench(&s4, Stage::End));
        let sixth = dt / 6.0;
        let mut next = BodyState {
            x: s.x + (k1.x + (k2.x + k3.x) * 2.0 + k4.x) * sixth,
            v: s.v + (k1.v + (k2.v + k3.v) * 2.0 + k4.v) * sixth,
            q: s.q + (k1.q + (k2.q + k3.q) * 2.0 + k4.q) * sixth,
            omega: s.omega + (k1.omega + (k2.omega + k3.omega) * 2.0 + k4.omega) * sixth,
        };
        next.q /= next.q.norm();
        next
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::so3;

    fn at_rest() -> BodyState {
        BodyState {
            x: Vector3::zeros(),
            v: Vector3::zeros(),
            q: Vector4::new(1.0, 0.0, 0.0, 0.0),
            omega: Vector3::zeros(),
        }
    }

    #[test]
    fn quaternion_rotation_matches_the_euler_convention() {
        let rpy = Vector3::new(0.3, -0.7, 2.1);
        let q = quaternion_from_rpy(&rpy);
        assert!((rotation(&q) - so3::from_euler_zyx(&rpy)).norm() < 1e-15);
        // Scaling the quaternion does not change the rotation.
        assert!((rotation(&(q * 3.0)) - rotation(&q)).norm() < 1e-15);
        // The body z axis alone is the third column, bit for bit, also off the unit sphere.
        for q in [q, q * 0.7] {
            assert_eq!(body_z_axis(&q), rotation(&q).column(2).into_owned());
        }
    }

    #[test]
    fn principal_axes_give_the_full_products_bit_for_bit() {
        let body = RigidBody::new(1.5, Matrix3::from_diagonal(&Vector3::new(0.082, 0.0845, 0.1377)), 9.81)
            .expect("invertible");
        assert!(body.principal.is_some());
        let full = RigidBody { principal: None, ..body };
        let s = BodyState {
            x: Vector3::new(1.0, -2.0, 3.0),
            v: Vector3::new(0.3, 0.1, -0.2),
            q: quaternion_from_rpy(&Vector3::new(0.1, -0.2, 0.3)),
            omega: Vector3::new(1.2, -0.8, 1.5),
        };
        let wrench = Wrench { force: Vector3::new(0.5, -0.2, -14.0), torque: Vector3::new(0.01, -0.03, 0.002) };
        assert_eq!(body.derivative(&s, &wrench), full.derivative(&s, &wrench));
        // A full inertia is not taken for principal axes.
        let j = Matrix3::new(0.082, 0.004, -0.002, 0.004, 0.11, 0.003, -0.002, 0.003, 0.149);
        assert!(RigidBody::new(1.5, j, 9.81).expect("invertible").principal.is_none());
    }

    #[test]
    fn finiteness_looks_at_every_component() {
        assert!(at_rest().is_finite());
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..13 {
                let mut s = at_rest();
                match i {
                    0..=2 => s.x[i] = bad,
                    3..=5 => s.v[i - 3] = bad,
                    6..=9 => s.q[i - 6] = bad,
                    _ => s.omega[i - 10] = bad,
                }
                assert!(!s.is_finite(), "component {i} = {bad}");
            }
        }
        // The largest finite values are finite: nothing in the check overflows.
        let big = Vector3::repeat(f64::MAX);
        assert!(BodyState { x: big, v: -big, q: Vector4::repeat(f64::MAX), omega: big }.is_finite());
    }

    #[test]
    fn free_fall_is_exact() {
        let body = RigidBody::new(1.5, Matrix3::identity() * 0.1, 9.81).expect("invertible");
        let mut s = at_rest();
        let no_wrench = |_: &BodyState, _: Stage| Wrench { force: Vector3::zeros(), torque: Vector3::zeros() };
        for _ in 0..3000 {
            s = body.rk4_step(&s, 1e-3, no_wrench);
        }
        // t = 3 s: z = g t²/2 = 44.145 m, v = g t = 29.43 m/s, up to rounding of 3000 additions.
        assert!((s.x.z - 0.5 * 9.81 * 9.0).abs() < 1e-10, "{}", s.x.z);
        assert!((s.v.z - 9.81 * 3.0).abs() < 1e-11);
        assert_eq!(s.x.x, 0.0);
    }

    #[test]
    fn torque_free_tumbling_conserves_energy_and_momentum() {
        // Asymmetric full inertia and a rate that excites all axes. RK4's global error is
        // ~T (Ω dt)⁴ Ω; with |Ω| ≈ 2 rad/s and dt = 1e-3 s over 100 s that is ~1e-11, well
        // below the 1e-9 required.
        let j = Matrix3::new(0.082, 0.004, -0.002, 0.004, 0.11, 0.003, -0.002, 0.003, 0.149);
        let body = RigidBody::new(1.5, j, 9.81).expect("invertible");
        let mut s = at_rest();
        s.omega = Vector3::new(1.2, -0.8, 1.5);
        let energy = |s: &BodyState| 0.5 * s.omega.dot(&(j * s.omega));
        let momentum = |s: &BodyState| s.rotation() * (j * s.omega);
        let (e0, h0) = (energy(&s), momentum(&s));
        let no_wrench = |_: &BodyState, _: Stage| Wrench { force: Vector3::zeros(), torque: Vector3::zeros() };
        for _ in 0..100_000 {
            s = body.rk4_step(&s, 1e-3, no_wrench);
        }
        assert!(((energy(&s) - e0) / e0).abs() < 1e-9, "energy drift {}", (energy(&s) - e0) / e0);
        assert!(
            (momentum(&s) - h0).norm() / h0.norm() < 1e-9,
            "momentum drift {}",
            (momentum(&s) - h0).norm() / h0.norm()
        );
        // The motion really is a tumble, not a steady spin about a principal axis.
        assert!((s.omega - Vector3::new(1.2, -0.8, 1.5)).norm() > 0.1);
    }
}
