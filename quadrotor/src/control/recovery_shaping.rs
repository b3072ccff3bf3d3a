//! Shaping of the geometric controller's position loop far from the reference, so that a
//! vehicle recovering from a large attitude error comes back to hover instead of swinging
//! about it. An augmentation of the published law, off by default ([`Shaping::enabled`]);
//! [`Shaping::recovery`] is the tuned set the recovery runs use.
//!
//! The thesis' law asks for the thrust vector A = Kx ex + Kv ev + m g e3 − m ad. Written as a
//! velocity loop, Kx ex + Kv ev = Kv (ev − vc) with the velocity command vc = −Kv⁻¹ Kx ex: the
//! position error asks for a speed kx/kv = 2.25 /s times its length, the velocity error for an
//! acceleration kv = 5.6 /s times its length (the thesis' normalised gains). Both grow
//! without bound, while the vehicle can tilt only so far (60°, see [`super::position_limits`]):
//! at the thesis' gains kx e of a 1 m error already reaches the tilt limit (g tan 60° / kx =
//! 1.06 m). Bounding the position error at 5 m (the previous shaping) still let the vehicle
//! approach at kx 5 / kv ≈ 11 to 14 m/s; it could brake only at the tilt limit, where the
//! thrust vector is clipped and its derivatives (the feed-forward of the attitude loop) are
//! lost, and the attitude loop (√kR ≈ 3 rad/s, slower than the position loop's 3.5 rad/s)
//! lagged every reversal into the next saturated swing: after levelling, nearly every start
//! flew a horizontal limit cycle of ±10 to 24 m that did not decay within 30 s.
//!
//! The shaping bounds the demands smoothly instead, as a cascaded flight stack bounds its
//! velocity and acceleration set-points:
//!
//! 1. the velocity command vc (horizontal part by its length, vertical part by its size) to
//!    [`Shaping::max_speed_horizontal`] and [`Shaping::max_speed_vertical`];
//! 2. the horizontal part of the demand Kv (ev − vc) to m [`Shaping::max_accel_horizontal`],
//!    below the tilt limit, so that the thrust vector stays inside the hard bounds of
//!    [`super::position_limits`] while the vehicle flies level.
//!
//! Each bound is a smooth radial saturation (identity up to a knee, then a tanh that reaches the
//! bound asymptotically, continuous to the second derivative), so that the analytic desired
//! rates keep their exact feed-forward, and the horizontal and vertical parts are bounded
//! separately, so that a vehicle far below its reference still brakes and returns sideways.
//!
//! Inside the knees, the law is the thesis' one bit for bit: the caller then evaluates the
//! unshaped expression. With the tuned bounds the knees are at a velocity command of 2.1 m/s
//! (0.93 m of error at the thesis' gains, sideways or vertically), a horizontal demand of
//! 8.4 m/s² (0.86 g) and Ψ = 0.7 (72.5°). The thesis' flights never reach them: ideal, errors of a
//! millimetre; SR (seed 1, native loop) at most 0.30 m, 0.56 m/s of velocity command, 4.0 m/s²
//! of horizontal demand and Ψ = 0.22. A 1 m step from rest (12.6 m/s² at the thesis' gains) is
//! shaped.
//!
//! The tuned bounds, measured in the native loop on the recovery runs of the experiment (two 178°
//! flips and 100 random attitudes, seed 2010, 30 s, the thesis' vehicle and rotor limits;
//! settled = within 0.1 m and 0.1 m/s of hover with Ψ < 0.01 over the last 5 s at least):
//!
//! - with these bounds all 102 settle: the flips after 10.7 s (level after 1.96 s, 14.7 m
//!   lost), the random starts after 10.9 s (median) and 18.5 s (worst), levelled after 2.1 s
//!   and 4.4 s, with 4.3 m and 18.6 m lost;
//! - the attitude knee: at Ψ = 1 (90°, the earlier default) the flips settle after 11.5 s
//!   (level after 2.1 s, 17.3 m lost), the random starts after 11.3 s and 19.3 s (levelled
//!   after 2.2 s and 4.4 s, 5.1 m and 21.2 m lost). A lower knee turns the vehicle over
//!   sooner and loses less height: 0.5, 0.4, 0.3 and 0.25 settle the flips after 10.2, 9.9,
//!   9.6 and 9.5 s and the last random start after 17.8, 17.4, 17.0 and 16.8 s, but some
//!   random start then takes longer to level (6.6, 5.3, 8.4 and 5.0 s at worst). 0.7 is the
//!   lowest knee measured that is no worse than 1 on any of these numbers. What is left of the
//!   10.7 s is the fall while the thrust still points down (14.7 m at the thesis' kR, kΩ and
//!   thrust-to-weight of 2.6) and the climb back at the 3 m/s bound; a faster climb (4 to
//!   8 m/s) overshoots the hover point at the thesis' kx, kv and settles later;
//! - the horizontal speed bound: 2 m/s leaves one start unsettled (the return from 20 to 30 m
//!   away is too slow), 2.5 to 6 m/s settle all, 8 m/s leaves one in the limit cycle. 3 m/s is
//!   kept because a gust upset in the SR condition (the seeds of the robustness sweep on which
//!   the rotors saturate) is brought back within 3.6 m with it and drifts beyond 10 m on two
//!   seeds with 4 m/s. The vertical bound matters little (2 to 5 m/s settle all, 3 m/s
//!   fastest); the horizontal demand may lie between 8 and 13.5 m/s² (at 15 m/s², 55° in
//!   hover, one start levels only after 18 s and does not settle), the knee between 0.5 and
//!   0.7 of the bounds. 12 m/s² is 51° of tilt in hover, 9° inside the hard 60° limit, where
//!   the thrust vector would be clipped and lose its derivatives;
//! - without the steepened attitude error the flips lose 109 m instead of 17 m and 14 starts do
//!   not settle; without any shaping (the hard bounds of [`super::position_limits`] only)
//!   97 do not; with the former 5 m bound on the position error instead of this shaping every
//!   start levelled but nearly all flew the limit cycle (up to 22 m from the hover point at
//!   30 s).

use super::attitude_command::Jet3;
use crate::parameter::InvalidParameter;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The bounds of the shaping.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Shaping {
    /// On: the demands are bounded as the module documentation says. Off (the default): the
    /// published law everywhere (measured: with only the hard bounds of
    /// [`super::position_limits`], a 178° flip then levels but is 92 m from the hover point
    /// after 30 s).
    pub enabled: bool,
    /// Bound of the horizontal speed the position error asks for, m/s.
    pub max_speed_horizontal: f64,
    /// Bound of the vertical speed the position error asks for, m/s.
    pub max_speed_vertical: f64,
    /// Bound of the horizontal acceleration the position loop asks for, m/s².
    pub max_accel_horizontal: f64,
    /// Fraction of each bound up to which the saturation is the identity (0 < knee < 1).
    pub knee: f64,
    /// Ψ beyond which the attitude error is steepened ([`Shaping::attitude_gain`]).
    pub attitude_knee_psi: f64,
}

impl Default for Shaping {
    /// Off, with the bounds [`Shaping::recovery`] uses.
    fn default() -> Self {
        Shaping {
            enabled: false,
            max_speed_horizontal: 3.0,
            max_speed_vertical: 3.0,
            max_accel_horizontal: 12.0,
            knee: 0.7,
            attitude_knee_psi: 0.7,
        }
    }
}

impl Shaping {
    /// On, with the tuned bounds of the module documentation.
    pub fn recovery() -> Self {
        Shaping { enabled: true, ..Shaping::default() }
    }

    /// Checks the bounds and knees, naming the first bad one.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        for (name, value) in [
            ("max_speed_horizontal", self.max_speed_horizontal),
            ("max_speed_vertical", self.max_speed_vertical),
            ("max_accel_horizontal", self.max_accel_horizontal),
        ] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(InvalidParameter::new(name, value, "must be > 0"));
            }
        }
        if !(self.knee > 0.0 && self.knee < 1.0) {
            return Err(InvalidParameter::new("shaping_knee", self.knee, "must be in (0, 1)"));
        }
        // Ψ = 1 − cos θ lies in [0, 2].
        if !(self.attitude_knee_psi > 0.0 && self.attitude_knee_psi < 2.0) {
            return Err(InvalidParameter::new("shaping_knee_psi", self.attitude_knee_psi, "must be in (0, 2)"));
        }
        Ok(())
    }
}

impl Shaping {
    /// The PD part Kx ex + Kv ev of the thrust vector and its two time derivatives, shaped, from
    /// the position error and its first three derivatives (ev, ea, ej); `None` when no bound
    /// is reached (the caller then evaluates the thesis' law) or the shaping is off or
    /// undefined (a zero velocity gain).
    ///
    /// `kx`, `kv` are the gains in force units (N/m, N s/m), `m` the controller's mass.
    pub fn pd_term(&self, kx: &Vector3<f64>, kv: &Vector3<f64>, m: f64, e: &[Vector3<f64>; 4]) -> Option<Jet3> {
        if !self.enabled || kv.iter().any(|k| !(*k > 0.0)) {
            return None;
        }
        let ratio = kx.component_div(kv);
        // −vc = Kv⁻¹ Kx ex with its derivatives.
        let w = Jet3::new(ratio.component_mul(&e[0]), ratio.component_mul(&e[1]), ratio.component_mul(&e[2]));
        let (wh, wz) = split(&w);
        let wh_s = soft_limit(&wh, self.max_speed_horizontal, self.knee);
        let wz_s = soft_limit(&wz, self.max_speed_vertical, self.knee);
        let w_shaped = join(wh_s.as_ref().unwrap_or(&wh), wz_s.as_ref().unwrap_or(&wz));
        let pd = Jet3::new(
            kv.component_mul(&(e[1] + w_shaped.value)),
            kv.component_mul(&(e[2] + w_shaped.d1)),
            kv.component_mul(&(e[3] + w_shaped.d2)),
        );
        let (ph, pz) = split(&pd);
        let ph_s = soft_limit(&ph, m * self.max_accel_horizontal, self.knee);
        if wh_s.is_none() && wz_s.is_none() && ph_s.is_none() {
            return None;
        }
        Some(join(ph_s.as_ref().unwrap_or(&ph), &pz))
    }
}

impl Shaping {
    /// The factor on eR for an attitude error Ψ = 1 − cos θ (θ the angle of Rcᵀ R): 1 up to
    /// [`Shaping::attitude_knee_psi`] (Ψk = 1 − cos θk), cos(θk/2) / cos(θ/2) beyond, so that
    /// |eR| = sin θ becomes 2 cos(θk/2) sin(θ/2), which grows up to θ = π instead of vanishing
    /// there; `None` within the knee or with the shaping off.
    ///
    /// Why: near an upside-down start eR = sin θ is small (0.035 at 178°), the geometric law's
    /// attitude error has a saddle at θ = π, and at the thesis' kR = 9.2, kΩ = 5.6 the vehicle
    /// leaves it at only (−kΩ + √(kΩ² + 4 kR))/2 = 1.3 /s: 2.5 s to turn from 178° to 120°,
    /// falling with its thrust pointing down (109 m lost from roll 178°). The steepened error is
    /// still a gradient (of G(Ψ) with dG/dΨ the factor, as eR is of Ψ), so the attitude loop
    /// stays a damped mechanical system with the same equilibria, as with the attitude error of
    /// Lee, Leok and McClamroch 2011 (eR / √(1 + tr Rcᵀ R), here only beyond the knee).
    pub fn attitude_gain(&self, psi: f64) -> Option<f64> {
        if !self.enabled || !(psi > self.attitude_knee_psi) {
            return None;
        }
        let half_cos_sq = |psi: f64| (1.0 - 0.5 * psi).max(1e-12);
        Some((half_cos_sq(self.attitude_knee_psi) / half_cos_sq(psi)).sqrt())
    }
}

/// The horizontal part (z = 0) and the vertical part (x = y = 0) of a jet.
fn split(u: &Jet3) -> (Jet3, Jet3) {
    let h = |v: &Vector3<f64>| Vector3::new(v.x, v.y, 0.0);
    let z = |v: &Vector3<f64>| Vector3::new(0.0, 0.0, v.z);
    (Jet3::new(h(&u.value), h(&u.d1), h(&u.d2)), Jet3::new(z(&u.value), z(&u.d1), z(&u.d2)))
}

fn join(h: &Jet3, z: &Jet3) -> Jet3 {
    Jet3::new(h.value + z.value, h.d1 + z.d1, h.d2 + z.d2)
}

/// The smooth radial saturation of `u` with its two derivatives: its direction kept, its length
/// n mapped by φ(n) = n up to a = knee · limit and φ(n) = a + b tanh((n − a)/b), b = limit − a,
/// beyond (φ(a) = a, φ'(a) = 1, φ''(a) = 0, φ < limit). `None` when n is within the knee.
pub fn soft_limit(u: &Jet3, limit: f64, knee: f64) -> Option<Jet3> {
    let a = knee * limit;
    let b = limit - a;
    let n = u.value.norm();
    if !(n > a) || !(b > 0.0) {
        return None;
    }
    let unit = u.normalized(0.0)?;
    let dn = unit.value.dot(&u.d1);
    let d2n = (u.d1.norm_squared() + u.value.dot(&u.d2) - dn * dn) / n;
    let t = ((n - a) / b).tanh();
    let phi = a + b * t;
    let dphi = 1.0 - t * t;
    let d2phi = -2.0 * t * dphi / b;
    // d/dt φ(n) = φ' ṅ, d²/dt² φ(n) = φ'' ṅ² + φ' n̈.
    let (p1, p2) = (dphi * dn, d2phi * dn * dn + dphi * d2n);
    Some(Jet3::new(
        unit.value * phi,
        unit.d1 * phi + unit.value * p1,
        unit.d2 * phi + unit.d1 * (2.0 * p1) + unit.value * p2,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// u(t) along a curve, with its derivatives, for finite-difference checks.
    fn curve(t: f64) -> Jet3 {
        let v = Vector3::new(3.0 + 2.0 * t + t * t, -1.0 + 0.5 * t * t * t, 0.7 * t);
        let d1 = Vector3::new(2.0 + 2.0 * t, 1.5 * t * t, 0.7);
        let d2 = Vector3::new(2.0, 3.0 * t, 0.0);
        Jet3::new(v, d1, d2)
    }

    #[test]
    fn within_the_knee_nothing_is_shaped() {
        let u = Jet3::new(Vector3::new(0.9, -1.0, 0.5), Vector3::new(1.0, 2.0, 3.0), Vector3::zeros());
        assert!(soft_limit(&u, 3.0, 0.5).is_none());
        assert!(soft_limit(&u, 2.0, 0.5).is_some());
    }

    #[test]
    fn beyond_the_knee_the_length_is_bounded_and_the_direction_kept() {
        for n in [1.6, 2.0, 5.0, 50.0, 1e6] {
            let u = Jet3::new(Vector3::new(0.6, 0.8, 0.0) * n, Vector3::zeros(), Vector3::zeros());
            let s = soft_limit(&u, 3.0, 0.5).unwrap();
            assert!(s.value.norm() <= 3.0 && s.value.norm() > 1.5 && s.value.norm() < n);
            if n < 10.0 {
                assert!(s.value.norm() < 3.0);
            }
            assert!((s.value.normalize() - Vector3::new(0.6, 0.8, 0.0)).norm() < 1e-12);
        }
        // Continuous with the identity at the knee, with slope 1.
        let at = |n: f64| soft_limit(&Jet3::new(Vector3::x() * n, Vector3::zeros(), Vector3::zeros()), 3.0, 0.5);
        let s = at(1.5 + 1e-6).unwrap();
        assert!((s.value.x - (1.5 + 1e-6)).abs() < 1e-12);
    }

    #[test]
    fn derivatives_match_central_differences() {
        let h = 1e-5;
        for t in [0.0, 0.4, 1.3] {
            let [before, now, after] = [t - h, t, t + h].map(|s| soft_limit(&curve(s), 3.0, 0.5).unwrap());
            let d1 = (after.value - before.value) / (2.0 * h);
            assert!((d1 - now.d1).norm() < 1e-6, "t = {t}: {d1} vs {}", now.d1);
            let d2 = (after.d1 - before.d1) / (2.0 * h);
            assert!((d2 - now.d2).norm() < 1e-6, "t = {t}: {d2} vs {}", now.d2);
        }
    }

    fn thesis_gains() -> (Vector3<f64>, Vector3<f64>, f64) {
        let m = 1.5;
        (Vector3::repeat(12.6 * m), Vector3::repeat(5.6 * m), m)
    }

    #[test]
    fn the_pd_term_is_left_to_the_thesis_law_inside_the_envelope() {
        let (kx, kv, m) = thesis_gains();
        let s = Shaping::recovery();
        // 0.25 m and 0.5 m/s off sideways: a velocity command of 0.56 m/s, a horizontal demand of
        // 12.6 · 0.25 + 5.6 · 0.5 = 5.95 m/s²; vertically 0.9 m low (2.03 m/s of command).
        let e = [Vector3::new(0.15, -0.2, 0.9), Vector3::new(0.3, -0.4, 0.2), Vector3::zeros(), Vector3::zeros()];
        assert!(s.pd_term(&kx, &kv, m, &e).is_none());
        // Past a knee: 0.5 m/s more sideways (8.75 m/s²), or 1 m low (2.25 m/s).
        let faster = [e[0], Vector3::new(0.6, -0.8, 0.2), e[2], e[3]];
        assert!(s.pd_term(&kx, &kv, m, &faster).is_some());
        let lower = [Vector3::new(0.15, -0.2, 1.0), e[1], e[2], e[3]];
        assert!(s.pd_term(&kx, &kv, m, &lower).is_some());
        let off = Shaping::default();
        let far = [Vector3::new(30.0, 0.0, 100.0), Vector3::zeros(), Vector3::zeros(), Vector3::zeros()];
        assert!(off.pd_term(&kx, &kv, m, &far).is_none());
    }

    #[test]
    fn far_away_the_demand_is_a_bounded_velocity_and_a_bounded_tilt() {
        let (kx, kv, m) = thesis_gains();
        let s = Shaping::recovery();
        // 30 m to the side and 100 m low, at rest: the unshaped law asks for 378 m/s² sideways.
        let e = [Vector3::new(30.0, 0.0, 100.0), Vector3::zeros(), Vector3::zeros(), Vector3::zeros()];
        let p = s.pd_term(&kx, &kv, m, &e).unwrap();
        assert!(p.value.xy().norm() < m * s.max_accel_horizontal);
        // The vertical demand is kv times a bounded climb rate: below kv · 3 m/s, well above its knee.
        assert!(p.value.z <= kv.z * s.max_speed_vertical && p.value.z > kv.z * 0.9 * s.max_speed_vertical);
        // 5 m off (11 m/s unshaped) and moving towards the target: the demand changes sign just
        // below the speed bound, which the velocity command approaches from below.
        let cruise = |speed: f64| {
            let e = [Vector3::new(5.0, 0.0, 0.0), Vector3::new(-speed, 0.0, 0.0), Vector3::zeros(), Vector3::zeros()];
            s.pd_term(&kx, &kv, m, &e).unwrap().value.x
        };
        assert!(cruise(s.max_speed_horizontal) < 0.0 && cruise(0.99 * s.max_speed_horizontal) > 0.0);
    }
}
