//! Lumped rotor aerodynamics (Svacha et al. 2017, Faessler et al. 2018) as RotorPy's
//! `Multirotor` with `aero=True` defines them, and ground effect (Cheeseman and Bennett 1955).
//!
//! All in body axes (x forward, y right, z down), with v_air = Rᵀ(v − wind) the body's
//! airspeed and v_i = v_air + Ω × r_i the airspeed at the hub of rotor i (at r_i):
//! - parasitic drag at the centre of mass, D = −|v_air| diag(c_Dx, c_Dy, c_Dz) v_air;
//! - rotor drag ("H force") at each hub, H_i = −ω_i diag(k_d, k_d, k_z) v_i;
//! - translational lift, T_i = cT ω_i² + k_h (v_ix² + v_iy²), along −b3;
//! - blade-flapping moment M_flap,i = k_flap ω_i (v_i × e3). RotorPy writes
//!   −k_flap ω_i (v_i × e3) with e3 pointing up (its body frame is x forward, y left, z up);
//!   that frame is ours turned by π about x, a rotation, under which cross products keep
//!   their form, and its e3 is our −e3: hence the sign (flying forward with k_flap > 0, the
//!   moment pitches the nose down, as in RotorPy);
//! - the moments Σ r_i × (−T_i e3 + H_i) of the rotor forces about the centre of mass, and
//!   the reaction torques −s_i cQ ω_i² e3 (of cT ω_i² alone, as in RotorPy).
//!
//! Ground effect scales each rotor's thrust (with its translational lift) by
//! T_IGE/T_OGE = 1/(1 − (ρ/(4h))²), ρ the rotor radius and h the height of the rotor's hub
//! above the ground plane z = ground_z (inertial z is down: h = ground_z − z_hub). The formula
//! is singular at h = ρ/4; h is clamped at [`MIN_HEIGHT_RATIO`] ρ, where the ratio is 4/3 and
//! below which the model no longer describes a real rotor (a hub at or under the ground plane
//! gets the same bounded ratio).

use nalgebra::{Matrix3, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use crate::vehicle::SPIN;

/// Lowest hub height the ground-effect formula sees, in rotor radii: at h = ρ/2 the thrust
/// ratio is 1/(1 − 1/4) = 4/3.
pub const MIN_HEIGHT_RATIO: f64 = 0.5;

/// The aerodynamic coefficients; all 0 (the default) is no aerodynamics at all.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RotorAero {
    /// Parasitic drag per body axis c_Dx, c_Dy, c_Dz, N s²/m².
    pub drag_body: Vector3<f64>,
    /// In-plane rotor drag k_d, N s/(rad m) (kg/rad).
    pub rotor_drag_xy: f64,
    /// Axial rotor drag (induced inflow) k_z, N s/(rad m).
    pub rotor_drag_z: f64,
    /// Translational lift k_h, N s²/m².
    pub translational_lift: f64,
    /// Blade-flapping moment k_flap, N s/rad (N m per (rad/s · m/s)).
    pub flap_moment: f64,
}

impl RotorAero {
    /// True when every coefficient is zero.
    pub fn is_off(&self) -> bool {
        self.drag_body == Vector3::zeros()
            && self.rotor_drag_xy == 0.0
            && self.rotor_drag_z == 0.0
            && self.translational_lift == 0.0
            && self.flap_moment == 0.0
    }
}

/// Ground effect on the rotor thrust (off by default).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GroundEffect {
    /// On or off.
    pub enable: bool,
    /// Inertial z of the ground plane, m (z down: the ground is at z = ground_z, the vehicle
    /// above it at z < ground_z).
    pub ground_z: f64,
    /// Rotor radius ρ, m.
    pub rotor_radius: f64,
}

impl Default for GroundEffect {
    fn default() -> Self {
        // RotorPy's Hummingbird's rotor radius; the ground plane at the origin's altitude.
        GroundEffect { enable: false, ground_z: 0.0, rotor_radius: 0.1 }
    }
}

impl GroundEffect {
    /// T_IGE/T_OGE at hub height `h` above the ground plane (see the module docs), m.
    pub fn thrust_ratio(&self, h: f64) -> f64 {
        let h = h.max(MIN_HEIGHT_RATIO * self.rotor_radius);
        let k = self.rotor_radius / (4.0 * h);
        1.0 / (1.0 - k * k)
    }
}

/// The rotor side of a vehicle the aerodynamics need: rotor positions and coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AeroModel {
    /// The coefficients.
    pub aero: RotorAero,
    /// Ground effect.
    pub ground: GroundEffect,
    /// Hub positions r_i, body axes, m.
    pub rotors: [Vector3<f64>; 4],
    /// Thrust coefficient cT, N/(rad/s)².
    pub c_t: f64,
    /// Reaction-torque coefficient cQ, N m/(rad/s)².
    pub c_q: f64,
}

/// Force and moment in body axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyWrench {
    /// Force, body axes, N.
    pub force: Vector3<f64>,
    /// Moment about the centre of mass, body axes, N m.
    pub moment: Vector3<f64>,
}

impl AeroModel {
    /// The rotors' and the airframe's wrench: thrusts (with translational lift and ground
    /// effect), reaction torques, rotor drag, flapping moments and parasitic drag, at rotor
    /// speeds `w` (rad/s), body airspeed `v_air` (m/s), body rates `omega` (rad/s), attitude
    /// `r` (body → inertial) and position `x` (inertial, m; for the ground effect only).
    pub fn wrench(
        &self,
        w: &Vector4<f64>,
        v_air: &Vector3<f64>,
        omega: &Vector3<f64>,
        r: &Matrix3<f64>,
        x: &Vector3<f64>,
    ) -> BodyWrench {
        let a = &self.aero;
        let mut force = -v_air.norm() * a.drag_body.component_mul(v_air);
        let mut moment = Vector3::zeros();
        for i in 0..4 {
            let ri = &self.rotors[i];
            let vi = v_air + omega.cross(ri);
            let mut thrust = self.c_t * w[i] * w[i] + a.translational_lift * (vi.x * vi.x + vi.y * vi.y);
            if self.ground.enable {
                let hub_z = x.z + r.row(2).dot(&ri.transpose());
                thrust *= self.ground.thrust_ratio(self.ground.ground_z - hub_z);
            }
            let h = -w[i] * Vector3::new(a.rotor_drag_xy * vi.x, a.rotor_drag_xy * vi.y, a.rotor_drag_z * vi.z);
            let fi = Vector3::new(h.x, h.y, h.z - thrust);
            force += fi;
            // v_i × e3 = (v_iy, −v_ix, 0)
            let flap = a.flap_moment * w[i] * Vector3::new(vi.y, -vi.x, 0.0);
            let reaction = Vector3::new(0.0, 0.0, -SPIN[i] * self.c_q * w[i] * w[i]);
            moment += ri.cross(&fi) + flap + reaction;
        }
        BodyWrench { force, moment }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::{Layout, Vehicle};

    fn model(aero: RotorAero) -> AeroModel {
        let v = Vehicle::default();
        AeroModel {
            aero,
            ground: GroundEffect::default(),
            rotors: std::array::from_fn(|i| Layout::Plus.rotor_position(i, v.arm)),
            c_t: v.c_t,
            c_q: v.c_q,
        }
    }

    #[test]
    fn without_coefficients_it_is_the_mixer() {
        let v = Vehicle::default();
        let m = model(RotorAero::default());
        let w = Vector4::new(500.0, 510.0, 520.0, 530.0);
        let b = m.wrench(
            &w,
            &Vector3::new(3.0, -1.0, 0.5),
            &Vector3::new(0.4, -0.3, 0.2),
            &Matrix3::identity(),
            &Vector3::zeros(),
        );
        let (f, tau) = v.thrust_and_torque(&w.component_mul(&w).map(|s| s * v.c_t));
        assert!((b.force - Vector3::new(0.0, 0.0, -f)).norm() < 1e-12 * f);
        assert!((b.moment - tau).norm() < 1e-12 * f);
    }

    #[test]
    fn rotor_drag_opposes_the_hub_airspeed_and_grows_with_rotor_speed() {
        let m = model(RotorAero { rotor_drag_xy: 1e-4, rotor_drag_z: 2e-4, ..RotorAero::default() });
        let w = Vector4::repeat(400.0);
        let hover = m.wrench(&w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        // Flying 2 m/s forward: each hub sees 2 m/s, H = −400 · 1e-4 · 2 = −0.08 N each.
        let b = m.wrench(&w, &Vector3::new(2.0, 0.0, 0.0), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        assert!((b.force - hover.force - Vector3::new(-0.32, 0.0, 0.0)).norm() < 1e-14);
        // Hub forces in the rotor plane, all equal: no moment about the centre of mass.
        assert!((b.moment - hover.moment).norm() < 1e-15);
        // Yawing at 1 rad/s: hub i moves at Ω × r_i, tangentially; the H forces oppose it and
        // brake the yaw: moment −4 ω k_d d² about z.
        let d = Vehicle::default().arm;
        let b = m.wrench(&w, &Vector3::zeros(), &Vector3::new(0.0, 0.0, 1.0), &Matrix3::identity(), &Vector3::zeros());
        assert!((b.moment.z - hover.moment.z + 4.0 * 400.0 * 1e-4 * d * d).abs() < 1e-15);
        assert!((b.force - hover.force).norm() < 1e-15);
    }

    #[test]
    fn flapping_moment_has_rotorpy_sign() {
        // RotorPy: −k ω (v × e3_up) in its x-forward-y-left-z-up frame. Flying forward at
        // v = (3, 0, 0): v × e3_up = (0, −3, 0), a moment +3 k ω about its y (left), which is
        // about our −y: with k_flap > 0 the nose pitches down.
        let m = model(RotorAero { flap_moment: 1e-6, ..RotorAero::default() });
        let w = Vector4::repeat(400.0);
        let hover = m.wrench(&w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        let b = m.wrench(&w, &Vector3::new(3.0, 0.0, 0.0), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        assert!((b.moment - hover.moment - Vector3::new(0.0, -4.0 * 1e-6 * 400.0 * 3.0, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn translational_lift_and_parasitic_drag() {
        let m = model(RotorAero {
            translational_lift: 3e-3,
            drag_body: Vector3::new(5e-3, 5e-3, 1e-2),
            ..RotorAero::default()
        });
        let w = Vector4::repeat(400.0);
        let hover = m.wrench(&w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        // v_air = (3, 4, 0), |v| = 5: lift 4 · 3e-3 · 25 = 0.3 N up (−z); drag −5 (0.015, 0.02, 0).
        let b = m.wrench(&w, &Vector3::new(3.0, 4.0, 0.0), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        assert!((b.force - hover.force - Vector3::new(-0.075, -0.1, -0.3)).norm() < 1e-14);
    }

    #[test]
    fn ground_effect_is_cheeseman_bennett_clamped_at_half_a_radius() {
        let g = GroundEffect { enable: true, ground_z: 0.0, rotor_radius: 0.1 };
        for h in [0.05, 0.1, 0.2, 0.5, 1.0, 10.0] {
            let expected = 1.0 / (1.0 - (0.1 / (4.0 * h)) * (0.1 / (4.0 * h)));
            assert!((g.thrust_ratio(h) - expected).abs() < 1e-15, "h = {h}");
        }
        // h = ρ: 1/(1 − 1/16) = 16/15.
        assert!((g.thrust_ratio(0.1) - 16.0 / 15.0).abs() < 1e-15);
        // Below ρ/2, on the ground and under it: the ratio at ρ/2, 4/3.
        for h in [0.04, 0.025, 0.0, -1.0] {
            assert!((g.thrust_ratio(h) - 4.0 / 3.0).abs() < 1e-15, "h = {h}");
        }
        // Far above the ground it fades as (ρ/4h)²: 1e-4 at 2.5 m.
        assert!((g.thrust_ratio(2.5) - 1.0 - 1e-4).abs() < 2e-8);

        // In the wrench: level at 0.3 m above a ground plane at z = 0 (z = −0.3), each rotor
        // hub 0.3 m up.
        let mut m = model(RotorAero::default());
        m.ground = GroundEffect { enable: false, ..g };
        let w = Vector4::repeat(400.0);
        let x = Vector3::new(0.0, 0.0, -0.3);
        let free = m.wrench(&w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &x).force.z;
        m.ground.enable = true;
        let near = m.wrench(&w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &x).force.z;
        assert!((near / free - g.thrust_ratio(0.3)).abs() < 1e-14);
        // Rolled right by 0.2 rad: rotor 2 (+y) dips towards the ground, rotor 4 rises; the
        // lower rotor pushes harder and rolls the vehicle back (negative roll moment).
        let r = crate::so3::from_euler_zyx(&Vector3::new(0.2, 0.0, 0.0));
        let b = m.wrench(&w, &Vector3::zeros(), &Vector3::zeros(), &r, &x);
        let d = Vehicle::default().arm;
        let t = m.c_t * 400.0 * 400.0;
        let (h2, h4) = (0.3 - d * 0.2f64.sin(), 0.3 + d * 0.2f64.sin());
        let expected = d * t * (g.thrust_ratio(h4) - g.thrust_ratio(h2));
        assert!((b.moment.x - expected).abs() < 1e-14, "{} vs {expected}", b.moment.x);
        assert!(b.moment.x < 0.0);
    }
}
