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

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3, Vector4};
use serde::{Deserialize, Serialize};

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

/// The rotor side of a vehicle the aerodynamics need, with the sums over its rotors that the
/// closed forms below use. The hubs lie in the body's x-y plane (every layout puts them there).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AeroModel {
    /// The coefficients.
    pub aero: RotorAero,
    /// Ground effect.
    pub ground: GroundEffect,
    /// Hub positions r_i, body axes, m (z = 0).
    pub rotors: [Vector3<f64>; 4],
    /// Thrust coefficient cT, N/(rad/s)².
    pub c_t: f64,
    /// Σ r_i, m.
    r_sum: Vector3<f64>,
    /// Σ r_i r_iᵀ of the in-plane parts, m².
    second: Matrix2<f64>,
    /// Σ |r_i|² r_i, m³.
    third: Vector3<f64>,
}

/// What one set of rotor speeds gives the aerodynamics, worked out once per speed set like
/// [`super::rotors::RotorLoad`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroLoad {
    /// The speeds ω_i, rad/s.
    pub w: Vector4<f64>,
    /// Σ ω_i, rad/s.
    s0: f64,
    /// Σ ω_i r_i, m rad/s.
    s1: Vector3<f64>,
    /// Σ ω_i [r_i]× diag(k_d, k_d, k_z) [r_i]×: the H forces' moment per body rate. With
    /// r_i = (x, y, 0) each term is [[−k_z y², k_z x y, 0], [k_z x y, −k_z x², 0], [0, 0, −k_d (x² + y²)]];
    /// kept as its entries (g_xx, g_xy, g_yy, g_zz), the others being 0 or repeated.
    g: [f64; 4],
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
    /// The model of `aero` and `ground` for hubs at `rotors` (z = 0) with thrust coefficient `c_t`.
    pub fn new(aero: RotorAero, ground: GroundEffect, rotors: [Vector3<f64>; 4], c_t: f64) -> AeroModel {
        let r_sum = rotors.iter().sum();
        let second = rotors.iter().map(|r| Matrix2::new(r.x * r.x, r.x * r.y, r.y * r.x, r.y * r.y)).sum();
        let third = rotors.iter().map(|r| r * r.norm_squared()).sum();
        AeroModel { aero, ground, rotors, c_t, r_sum, second, third }
    }

    /// The sums of speeds `w` (rad/s).
    pub fn load(&self, w: &Vector4<f64>) -> AeroLoad {
        let a = &self.aero;
        let (mut s1, mut xx, mut xy, mut yy) = (Vector3::zeros(), 0.0, 0.0, 0.0);
        for (ri, wi) in self.rotors.iter().zip(w.iter()) {
            s1 += ri * *wi;
            xx += wi * ri.x * ri.x;
            xy += wi * ri.x * ri.y;
            yy += wi * ri.y * ri.y;
        }
        let (kd, kz) = (a.rotor_drag_xy, a.rotor_drag_z);
        let g = [-kz * yy, kz * xy, -kz * xx, -kd * (xx + yy)];
        AeroLoad { w: *w, s0: w.sum(), s1, g }
    }

    /// What the aerodynamics add to the rotors' thrusts cT ω_i² and the mixer's moments: rotor
    /// drag, flapping moments, translational lift, parasitic drag and ground effect, at the
    /// speeds of `load`, body airspeed `v` (m/s), body rates `omega` (rad/s), attitude `r`
    /// (body → inertial) and position `x` (inertial, m; for the ground effect only).
    ///
    /// Sums over the rotors in closed form: with c = Σ ω_i v_i = S0 v + Ω × S1, the H forces are
    /// −D c and their moments −S1 × (D v) + G Ω, the flapping moments k_flap (c × e3); with the
    /// hubs in the x-y plane the lift sums Σ q_i and Σ q_i r_i of q_i = v_ix² + v_iy² take Σ r_i,
    /// Σ r_i r_iᵀ and Σ |r_i|² r_i. The ground effect, a ratio per hub, goes rotor by rotor.
    // Inlined into the RK4 stages, like the rest of the wrench.
    #[inline(always)]
    pub fn wrench(
        &self,
        load: &AeroLoad,
        v: &Vector3<f64>,
        omega: &Vector3<f64>,
        r: &Matrix3<f64>,
        x: &Vector3<f64>,
    ) -> BodyWrench {
        let a = &self.aero;
        let dv = Vector3::new(a.rotor_drag_xy * v.x, a.rotor_drag_xy * v.y, a.rotor_drag_z * v.z);
        let c = v * load.s0 + omega.cross(&load.s1);
        let h = -Vector3::new(a.rotor_drag_xy * c.x, a.rotor_drag_xy * c.y, a.rotor_drag_z * c.z);
        let mut force = h - v.norm() * a.drag_body.component_mul(v);
        let [g_xx, g_xy, g_yy, g_zz] = load.g;
        let g_omega = Vector3::new(g_xx * omega.x + g_xy * omega.y, g_xy * omega.x + g_yy * omega.y, g_zz * omega.z);
        let mut moment = g_omega - load.s1.cross(&dv) + a.flap_moment * Vector3::new(c.y, -c.x, 0.0);
        if a.translational_lift != 0.0 {
            // a = (v_x, v_y), b_i = Ω_z (−r_iy, r_ix): Σ q_i = 4|a|² + 2 a · Σ b_i + Ω_z² Σ |r_i|²,
            // Σ q_i r_i = |a|² Σ r_i + 2 Ω_z (Σ r_i r_iᵀ) (a_y, −a_x) + Ω_z² Σ |r_i|² r_i.
            let (wz, a2) = (omega.z, v.x * v.x + v.y * v.y);
            let sum_b = Vector2::new(-self.r_sum.y, self.r_sum.x) * wz;
            let q = 4.0 * a2 + 2.0 * (v.x * sum_b.x + v.y * sum_b.y) + wz * wz * self.second.trace();
            let n_a = self.second * Vector2::new(v.y, -v.x);
            let qr = Vector2::new(self.r_sum.x, self.r_sum.y) * a2
                + n_a * (2.0 * wz)
                + Vector2::new(self.third.x, self.third.y) * (wz * wz);
            let k = a.translational_lift;
            force.z -= k * q;
            // Σ r_i × (−ΔT_i e3) = −k (Σ q_i r_i) × e3
            moment -= k * Vector3::new(qr.y, -qr.x, 0.0);
        }
        if self.ground.enable {
            for (ri, wi) in self.rotors.iter().zip(load.w.iter()) {
                let vi = v + omega.cross(ri);
                let thrust = self.c_t * wi * wi + a.translational_lift * (vi.x * vi.x + vi.y * vi.y);
                let hub_z = x.z + r.row(2).dot(&ri.transpose());
                let extra = (self.ground.thrust_ratio(self.ground.ground_z - hub_z) - 1.0) * thrust;
                force.z -= extra;
                moment += extra * Vector3::new(-ri.y, ri.x, 0.0);
            }
        }
        BodyWrench { force, moment }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::{Layout, Vehicle, SPIN};

    fn model(aero: RotorAero) -> AeroModel {
        model_of(aero, Layout::Plus)
    }

    fn model_of(aero: RotorAero, layout: Layout) -> AeroModel {
        let v = Vehicle::default();
        AeroModel::new(aero, GroundEffect::default(), std::array::from_fn(|i| layout.rotor_position(i, v.arm)), v.c_t)
    }

    /// The rotors' whole wrench, the mixer's part and the aerodynamics' (what the plant adds).
    fn total(
        m: &AeroModel,
        w: &Vector4<f64>,
        v: &Vector3<f64>,
        omega: &Vector3<f64>,
        r: &Matrix3<f64>,
        x: &Vector3<f64>,
    ) -> BodyWrench {
        let vehicle = Vehicle::default();
        let (f, tau) = vehicle_thrust_and_torque(m, &vehicle, w);
        let b = m.wrench(&m.load(w), v, omega, r, x);
        BodyWrench { force: b.force + Vector3::new(0.0, 0.0, -f), moment: b.moment + tau }
    }

    fn vehicle_thrust_and_torque(m: &AeroModel, v: &Vehicle, w: &Vector4<f64>) -> (f64, Vector3<f64>) {
        let mut f = 0.0;
        let mut tau = Vector3::zeros();
        for i in 0..4 {
            let t = m.c_t * w[i] * w[i];
            f += t;
            tau +=
                m.rotors[i].cross(&Vector3::new(0.0, 0.0, -t)) + Vector3::new(0.0, 0.0, -SPIN[i] * v.c_q * w[i] * w[i]);
        }
        (f, tau)
    }

    /// The wrench rotor by rotor, as RotorPy writes it (the closed forms' reference).
    fn per_rotor(
        m: &AeroModel,
        w: &Vector4<f64>,
        v_air: &Vector3<f64>,
        omega: &Vector3<f64>,
        r: &Matrix3<f64>,
        x: &Vector3<f64>,
    ) -> BodyWrench {
        let a = &m.aero;
        let c_q = Vehicle::default().c_q;
        let mut force = -v_air.norm() * a.drag_body.component_mul(v_air);
        let mut moment = Vector3::zeros();
        for i in 0..4 {
            let ri = &m.rotors[i];
            let vi = v_air + omega.cross(ri);
            let mut thrust = m.c_t * w[i] * w[i] + a.translational_lift * (vi.x * vi.x + vi.y * vi.y);
            if m.ground.enable {
                let hub_z = x.z + r.row(2).dot(&ri.transpose());
                thrust *= m.ground.thrust_ratio(m.ground.ground_z - hub_z);
            }
            let h = -w[i] * Vector3::new(a.rotor_drag_xy * vi.x, a.rotor_drag_xy * vi.y, a.rotor_drag_z * vi.z);
            let fi = Vector3::new(h.x, h.y, h.z - thrust);
            force += fi;
            let flap = a.flap_moment * w[i] * vi.cross(&Vector3::z());
            moment += ri.cross(&fi) + flap + Vector3::new(0.0, 0.0, -SPIN[i] * c_q * w[i] * w[i]);
        }
        BodyWrench { force, moment }
    }

    #[test]
    fn the_closed_forms_are_the_sums_rotor_by_rotor() {
        let aero = RotorAero {
            drag_body: Vector3::new(5e-3, 6e-3, 1e-2),
            rotor_drag_xy: 1.19e-4,
            rotor_drag_z: 2.32e-4,
            translational_lift: 3.39e-3,
            flap_moment: 2e-6,
        };
        let mut seed = 7u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for layout in [Layout::Plus, Layout::X, Layout::XFrontLeft] {
            for ground in [false, true] {
                let mut m = model_of(aero, layout);
                m.ground = GroundEffect { enable: ground, ground_z: 0.3, rotor_radius: 0.12 };
                for _ in 0..200 {
                    let w = Vector4::new(next(), next(), next(), next()).map(|u| 600.0 + 400.0 * u);
                    let v = Vector3::new(next(), next(), next()) * 6.0;
                    let omega = Vector3::new(next(), next(), next()) * 4.0;
                    let r = crate::so3::from_euler_zyx(&Vector3::new(next(), next(), 3.0 * next()));
                    let x = Vector3::new(next(), next(), 0.2 * next());
                    let (fast, slow) = (total(&m, &w, &v, &omega, &r, &x), per_rotor(&m, &w, &v, &omega, &r, &x));
                    assert!((fast.force - slow.force).norm() <= 1e-13 * slow.force.norm(), "{layout:?}");
                    assert!((fast.moment - slow.moment).norm() <= 1e-12 * slow.moment.norm(), "{layout:?}");
                }
            }
        }
    }

    #[test]
    fn without_coefficients_it_is_the_mixer() {
        let v = Vehicle::default();
        let m = model(RotorAero::default());
        let w = Vector4::new(500.0, 510.0, 520.0, 530.0);
        let b = total(
            &m,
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
        let hover = total(&m, &w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        // Flying 2 m/s forward: each hub sees 2 m/s, H = −400 · 1e-4 · 2 = −0.08 N each.
        let b = total(&m, &w, &Vector3::new(2.0, 0.0, 0.0), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        assert!((b.force - hover.force - Vector3::new(-0.32, 0.0, 0.0)).norm() < 1e-14);
        // Hub forces in the rotor plane, all equal: no moment about the centre of mass.
        assert!((b.moment - hover.moment).norm() < 1e-15);
        // Yawing at 1 rad/s: hub i moves at Ω × r_i, tangentially; the H forces oppose it and
        // brake the yaw: moment −4 ω k_d d² about z.
        let d = Vehicle::default().arm;
        let b = total(&m, &w, &Vector3::zeros(), &Vector3::new(0.0, 0.0, 1.0), &Matrix3::identity(), &Vector3::zeros());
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
        let hover = total(&m, &w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        let b = total(&m, &w, &Vector3::new(3.0, 0.0, 0.0), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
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
        let hover = total(&m, &w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
        // v_air = (3, 4, 0), |v| = 5: lift 4 · 3e-3 · 25 = 0.3 N up (−z); drag −5 (0.015, 0.02, 0).
        let b = total(&m, &w, &Vector3::new(3.0, 4.0, 0.0), &Vector3::zeros(), &Matrix3::identity(), &Vector3::zeros());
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
        let free = total(&m, &w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &x).force.z;
        m.ground.enable = true;
        let near = total(&m, &w, &Vector3::zeros(), &Vector3::zeros(), &Matrix3::identity(), &x).force.z;
        assert!((near / free - g.thrust_ratio(0.3)).abs() < 1e-14);
        // Rolled right by 0.2 rad: rotor 2 (+y) dips towards the ground, rotor 4 rises; the
        // lower rotor pushes harder and rolls the vehicle back (negative roll moment).
        let r = crate::so3::from_euler_zyx(&Vector3::new(0.2, 0.0, 0.0));
        let b = total(&m, &w, &Vector3::zeros(), &Vector3::zeros(), &r, &x);
        let d = Vehicle::default().arm;
        let t = m.c_t * 400.0 * 400.0;
        let (h2, h4) = (0.3 - d * 0.2f64.sin(), 0.3 + d * 0.2f64.sin());
        let expected = d * t * (g.thrust_ratio(h4) - g.thrust_ratio(h2));
        assert!((b.moment.x - expected).abs() < 1e-14, "{} vs {expected}", b.moment.x);
        assert!(b.moment.x < 0.0);
    }
}
