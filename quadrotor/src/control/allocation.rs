//! Control allocation: total thrust and body torque to rotor speed commands, by inverting
//! the mixer of [`Vehicle::mixer`] (thesis section 4.4), within the rotors' limits
//! T_i ∈ [cT w_min², cT w_max²].
//!
//! When the exact inverse fits the limits it is the answer, unchanged, in either
//! [`AllocationMode`]. When it does not:
//!
//! - [`AllocationMode::MixerClip`] (the thesis', the default): each squared speed of the exact
//!   inverse is clipped to its limits on its own, so a saturated command changes f and all
//!   three moments, and a negative thrust demand becomes w_min on every rotor;
//! - [`AllocationMode::MomentPriority`]: the moment has priority over the collective thrust, as
//!   in flight stacks (PX4's mixer, Betaflight's "air mode"): the attitude loop is what keeps the
//!   vehicle controllable, and a vehicle that keeps its attitude can correct its thrust later,
//!   while one that loses it cannot. In order:
//!
//! 1. the whole moment M, with the collective closest to f among those that keep every
//!    rotor within its limits;
//! 2. if no collective fits M, the yaw moment is scaled down first (yaw authority comes from
//!    the small reaction torque, so it costs the most rotor range for the least effect), keeping
//!    the largest part of it that fits;
//! 3. if roll and pitch alone do not fit, they are scaled down together (their direction kept)
//!    to the largest part that fits, without yaw.
//!
//! Each step is exact: the rotor thrusts are affine in the collective c and in a scale s of a
//! moment part, so "fits" is a set of linear inequalities whose bounds are computed directly.
//! In particular a negative thrust demand with a moment (a vehicle upside down asked to push
//! itself up) gets the smallest positive collective that still produces the moment, where
//! clipping each rotor to w_min produced no moment at all.

use crate::vehicle::Vehicle;
use nalgebra::{Matrix4, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// What the allocation does when the exact inverse of the mixer leaves the rotor limits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum AllocationMode {
    /// The thesis' mixer inverse, each rotor clipped to its limits on its own.
    #[default]
    MixerClip,
    /// The moment first, then the thrust; yaw gives first (see the module documentation).
    MomentPriority,
}

impl AllocationMode {
    /// The mode of an FMU code: 0 the thesis' clipping, 1 moment priority.
    pub fn from_code(code: i32) -> Option<AllocationMode> {
        match code {
            0 => Some(AllocationMode::MixerClip),
            1 => Some(AllocationMode::MomentPriority),
            _ => None,
        }
    }

    /// The FMU code of the mode.
    pub fn code(self) -> i32 {
        match self {
            AllocationMode::MixerClip => 0,
            AllocationMode::MomentPriority => 1,
        }
    }
}

/// What the allocation had to give up to stay within the rotor limits, mildest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum AllocationLimit {
    /// f and M are produced exactly.
    None,
    /// M is produced exactly; the collective thrust differs from f.
    Thrust,
    /// Roll and pitch moments are exact; the yaw moment is reduced (and the thrust may differ).
    Yaw,
    /// The roll and pitch moments are reduced too, and no yaw moment is produced.
    RollPitch,
    /// Some rotor was clipped to its limits on its own ([`AllocationMode::MixerClip`]): f and
    /// all three moments may differ from the demand.
    Clipped,
}

/// Rotor speed commands and what they produce.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// Commanded rotor speeds, rad/s.
    pub rotor_speed: Vector4<f64>,
    /// What had to give.
    pub limit: AllocationLimit,
    /// Thrust the commanded speeds produce on the controller's model, N (f itself when exact).
    pub thrust: f64,
    /// Torque the commanded speeds produce on the controller's model, N m (M itself when exact).
    pub moment: Vector3<f64>,
}

impl Allocation {
    /// True if anything was given up.
    pub fn saturated(&self) -> bool {
        self.limit != AllocationLimit::None
    }
}

/// Rotor speeds that produce thrust `f` (N) and body torque `m` (N m) on `vehicle`, as far as
/// its speed limits allow, giving way as `mode` says (see the module documentation). A
/// singular mixer (zero arm or coefficients) or a non-finite demand commands w_min.
pub fn allocate(vehicle: &Vehicle, f: f64, m: &Vector3<f64>, mode: AllocationMode) -> Allocation {
    let wrench = Vector4::new(f, m.x, m.y, m.z);
    let (lo, hi) = (vehicle.w_min * vehicle.w_min, vehicle.w_max * vehicle.w_max);
    let idle = || {
        let rotor_speed = Vector4::repeat(vehicle.w_min);
        let (thrust, moment) = vehicle.thrust_and_torque(&rotor_speed.map(|w| vehicle.c_t * w * w));
        Allocation { rotor_speed, limit: AllocationLimit::RollPitch, thrust, moment }
    };
    let Some(inverse) = vehicle.mixer().try_inverse() else {
        return idle();
    };
    if !(f.is_finite() && m.iter().all(|x| x.is_finite())) {
        return idle();
    }
    // The exact inverse, in squared speeds; when it fits, nothing else is computed.
    let squared = (inverse * wrench) / vehicle.c_t;
    if squared.iter().all(|w2| (lo..=hi).contains(w2)) {
        return Allocation { rotor_speed: squared.map(f64::sqrt), limit: AllocationLimit::None, thrust: f, moment: *m };
    }
    match mode {
        AllocationMode::MixerClip => clipped(vehicle, &squared, lo, hi),
        AllocationMode::MomentPriority => prioritised(vehicle, &inverse, f, m, lo, hi),
    }
}

/// The thesis' allocation when the exact inverse leaves the limits: each squared speed clipped
/// to [lo, hi] on its own.
fn clipped(vehicle: &Vehicle, squared: &Vector4<f64>, lo: f64, hi: f64) -> Allocation {
    let squared = squared.map(|w2| w2.clamp(lo, hi));
    let (thrust, moment) = vehicle.thrust_and_torque(&squared.map(|w2| vehicle.c_t * w2));
    Allocation { rotor_speed: squared.map(f64::sqrt), limit: AllocationLimit::Clipped, thrust, moment }
}

/// The allocation when the exact inverse leaves the limits [lo, hi] (squared speeds).
fn prioritised(vehicle: &Vehicle, inverse: &Matrix4<f64>, f: f64, m: &Vector3<f64>, lo: f64, hi: f64) -> Allocation {
    // w² = c u + B M: u the squared speeds per newton of collective, B per newton metre.
    let per_newton = inverse / vehicle.c_t;
    let u: Vector4<f64> = per_newton.column(0).into_owned();
    let roll_pitch: Vector4<f64> = per_newton.fixed_view::<4, 2>(0, 1) * m.xy();
    let yaw: Vector4<f64> = per_newton.column(3) * m.z;
    let fits = |part: &Vector4<f64>| {
        let (c_lo, c_hi) = collective_bounds(&u, part, lo, hi);
        c_lo <= c_hi
    };

    let (part, limit) = if fits(&(roll_pitch + yaw)) {
        (roll_pitch + yaw, AllocationLimit::Thrust)
    } else if fits(&roll_pitch) {
        let s = largest_scale(&u, &roll_pitch, &yaw, lo, hi);
        (roll_pitch + yaw * s, AllocationLimit::Yaw)
    } else {
        let s = largest_scale(&u, &Vector4::zeros(), &roll_pitch, lo, hi);
        (roll_pitch * s, AllocationLimit::RollPitch)
    };
    // A moment scaled to the largest part that fits leaves a single collective, which
    // rounding may turn into an empty range by an ulp: then its middle is that collective.
    let (c_lo, c_hi) = collective_bounds(&u, &part, lo, hi);
    let collective = if c_lo <= c_hi { f.clamp(c_lo, c_hi) } else { 0.5 * (c_lo + c_hi) };
    let squared = (u * collective + part).map(|w2| w2.clamp(lo, hi));
    let rotor_speed = squared.map(f64::sqrt);
    let (thrust, moment) = vehicle.thrust_and_torque(&squared.map(|w2| vehicle.c_t * w2));
    let limit = if limit == AllocationLimit::Thrust && collective == f { AllocationLimit::None } else { limit };
    Allocation { rotor_speed, limit, thrust, moment }
}

/// The bounds of the collectives c (N) with lo <= c u_i + part_i <= hi for every rotor
/// (u_i > 0); none exists when the lower bound exceeds the upper.
fn collective_bounds(u: &Vector4<f64>, part: &Vector4<f64>, lo: f64, hi: f64) -> (f64, f64) {
    let mut range = (f64::NEG_INFINITY, f64::INFINITY);
    for i in 0..4 {
        range.0 = range.0.max((lo - part[i]) / u[i]);
        range.1 = range.1.min((hi - part[i]) / u[i]);
    }
    range
}

/// The largest s in [0, 1] for which `base + s extra` fits with some collective, given that
/// `base` fits. Fitting means (lo − p_i)/u_i <= (hi − p_j)/u_j for every pair of rotors,
/// each an inequality linear in s.
fn largest_scale(u: &Vector4<f64>, base: &Vector4<f64>, extra: &Vector4<f64>, lo: f64, hi: f64) -> f64 {
    let mut s: f64 = 1.0;
    for i in 0..4 {
        for j in 0..4 {
            // s (extra_j/u_j − extra_i/u_i) <= (hi − base_j)/u_j − (lo − base_i)/u_i
            let slope = extra[j] / u[j] - extra[i] / u[i];
            let room = (hi - base[j]) / u[j] - (lo - base[i]) / u[i];
            if slope > 0.0 {
                s = s.min(room / slope);
            }
        }
    }
    s.max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::Layout;

    const PRIORITY: AllocationMode = AllocationMode::MomentPriority;
    const MODES: [AllocationMode; 2] = [AllocationMode::MixerClip, AllocationMode::MomentPriority];

    fn achieved(vehicle: &Vehicle, a: &Allocation) -> (f64, Vector3<f64>) {
        vehicle.thrust_and_torque(&a.rotor_speed.map(|w| vehicle.c_t * w * w))
    }

    fn within_limits(vehicle: &Vehicle, a: &Allocation) -> bool {
        a.rotor_speed.iter().all(|w| *w >= vehicle.w_min && *w <= vehicle.w_max)
    }

    /// The thesis vehicle in both layouts, with and without an idle speed.
    fn vehicles() -> Vec<Vehicle> {
        let mut out = Vec::new();
        for layout in [Layout::Plus, Layout::X] {
            for w_min in [0.0, 150.0] {
                out.push(Vehicle { layout, w_min, ..Vehicle::default() });
            }
        }
        out
    }

    #[test]
    fn feasible_commands_reproduce_f_and_m() {
        for (vehicle, mode) in vehicles().into_iter().flat_map(|v| MODES.map(|m| (v.clone(), m))) {
            for (f, m) in [(16.0, Vector3::new(0.3, -0.2, 0.05)), (25.0, Vector3::new(-0.3, 0.2, -0.05))] {
                let a = allocate(&vehicle, f, &m, mode);
                assert_eq!(a.limit, AllocationLimit::None);
                assert!(!a.saturated());
                assert_eq!((a.thrust, a.moment), (f, m));
                let (f2, m2) = achieved(&vehicle, &a);
                assert!((f2 - f).abs() < 1e-10 && (m2 - m).norm() < 1e-12, "{f2} {m2}");
            }
        }
    }

    #[test]
    fn the_exact_inverse_is_the_one_of_the_mixer() {
        // Bit for bit what inverting the mixer gives, so flights that never saturate are unchanged.
        let v = Vehicle::default();
        let (f, m) = (15.2, Vector3::new(0.01, -0.02, 0.003));
        let a = allocate(&v, f, &m, AllocationMode::MixerClip);
        let expected = ((v.mixer().try_inverse().unwrap() * Vector4::new(f, m.x, m.y, m.z)) / v.c_t).map(f64::sqrt);
        assert_eq!(a.rotor_speed, expected);
        assert_eq!(allocate(&v, f, &m, AllocationMode::MomentPriority), a);
        let hover = allocate(&v, v.mass * v.gravity, &Vector3::zeros(), AllocationMode::MixerClip);
        assert!((hover.rotor_speed - Vector4::repeat(v.hover_speed())).norm() < 1e-9);
    }

    #[test]
    fn a_negative_thrust_demand_keeps_the_moment_with_the_least_collective() {
        for vehicle in vehicles() {
            // Upside down: f < 0, a roll moment to turn over.
            let m = Vector3::new(0.4, -0.1, 0.02);
            let a = allocate(&vehicle, -14.7, &m, PRIORITY);
            assert_eq!(a.limit, AllocationLimit::Thrust);
            assert!(within_limits(&vehicle, &a));
            let (f2, m2) = achieved(&vehicle, &a);
            assert!((m2 - m).norm() < 1e-9, "{m2}");
            assert!((a.moment - m2).norm() < 1e-12 && (a.thrust - f2).abs() < 1e-12);
            // The least collective: some rotor sits at w_min.
            assert!(a.rotor_speed.iter().any(|w| (w - vehicle.w_min).abs() < 1e-6), "{}", a.rotor_speed);
        }
    }

    #[test]
    fn too_much_thrust_keeps_the_moment_and_lowers_the_collective() {
        for vehicle in vehicles() {
            let m = Vector3::new(-0.5, 0.3, 0.05);
            let a = allocate(&vehicle, 100.0, &m, PRIORITY);
            assert_eq!(a.limit, AllocationLimit::Thrust);
            assert!(within_limits(&vehicle, &a));
            let (f2, m2) = achieved(&vehicle, &a);
            assert!((m2 - m).norm() < 1e-9);
            // The most collective that keeps M: some rotor at w_max, and less than 4 Tmax.
            assert!(a.rotor_speed.iter().any(|w| (w - vehicle.w_max).abs() < 1e-6));
            assert!(f2 < 4.0 * vehicle.c_t * vehicle.w_max * vehicle.w_max);
        }
    }

    #[test]
    fn yaw_gives_first_then_roll_and_pitch_keep_their_direction() {
        for vehicle in vehicles() {
            let tmax = vehicle.c_t * vehicle.w_max * vehicle.w_max;
            let k = vehicle.c_q / vehicle.c_t;
            // Roll and pitch fit, the full yaw moment (more than 4 Tmax k / 2) cannot.
            let m = Vector3::new(0.5, -0.3, 3.0 * tmax * k);
            let a = allocate(&vehicle, 19.0, &m, PRIORITY);
            assert_eq!(a.limit, AllocationLimit::Yaw);
            assert!(within_limits(&vehicle, &a));
            let (_, m2) = achieved(&vehicle, &a);
            assert!((m2.xy() - m.xy()).norm() < 1e-9, "{m2}");
            assert!(m2.z > 0.0 && m2.z < m.z);
            // The largest yaw that fits: a bit more would leave the limits.
            let more = allocate(&vehicle, a.thrust, &Vector3::new(m.x, m.y, m2.z * 1.001), PRIORITY);
            assert_ne!(more.limit, AllocationLimit::None);
            // Roll beyond what the arm can give: scaled along its direction, yaw dropped.
            let m = Vector3::new(4.0 * tmax * vehicle.arm, 2.0 * tmax * vehicle.arm, 0.1);
            let a = allocate(&vehicle, 19.0, &m, PRIORITY);
            assert_eq!(a.limit, AllocationLimit::RollPitch);
            assert!(within_limits(&vehicle, &a));
            let (_, m2) = achieved(&vehicle, &a);
            assert!(m2.z.abs() < 1e-9);
            assert!((m2.x * m.y - m2.y * m.x).abs() < 1e-9 && m2.x > 0.0 && m2.x < m.x, "{m2}");
        }
    }

    #[test]
    fn never_leaves_the_limits() {
        let mut rng = crate::plant::rng::Rng::new(7, 0);
        for vehicle in vehicles() {
            for _ in 0..2000 {
                let mut r = || rng.uniform() * 2.0 - 1.0;
                let f = 60.0 * r();
                let m = Vector3::new(4.0 * r(), 4.0 * r(), 1.0 * r());
                let a = allocate(&vehicle, f, &m, PRIORITY);
                assert!(within_limits(&vehicle, &a), "{f} {m} -> {}", a.rotor_speed);
                let (f2, m2) = achieved(&vehicle, &a);
                assert!((a.thrust - f2).abs() < 1e-9 && (a.moment - m2).norm() < 1e-9);
                if a.limit <= AllocationLimit::Thrust {
                    assert!((m2 - m).norm() < 1e-9);
                }
            }
        }
        let v = Vehicle::default();
        for mode in MODES {
            assert_eq!(allocate(&v, f64::NAN, &Vector3::zeros(), mode).rotor_speed, Vector4::repeat(v.w_min));
        }
    }

    #[test]
    fn the_thesis_allocation_clips_each_rotor_on_its_own() {
        for vehicle in vehicles() {
            let (lo, hi) = (vehicle.w_min * vehicle.w_min, vehicle.w_max * vehicle.w_max);
            let inverse = vehicle.mixer().try_inverse().unwrap();
            // Too much roll for hover thrust, a negative demand with a moment, too much thrust.
            for (f, m) in [
                (14.7, Vector3::new(2.0, -0.3, 0.1)),
                (-14.7, Vector3::new(0.4, -0.1, 0.02)),
                (100.0, Vector3::new(-0.5, 0.3, 0.05)),
            ] {
                let a = allocate(&vehicle, f, &m, AllocationMode::MixerClip);
                assert_eq!(a.limit, AllocationLimit::Clipped);
                assert!(a.saturated());
                let exact = (inverse * Vector4::new(f, m.x, m.y, m.z)) / vehicle.c_t;
                assert_eq!(a.rotor_speed, exact.map(|w2| w2.clamp(lo, hi).sqrt()));
                let (f2, m2) = achieved(&vehicle, &a);
                assert!((a.thrust - f2).abs() < 1e-12 && (a.moment - m2).norm() < 1e-12);
            }
            // Upside down the thesis' clipping gives no moment at all, the priority keeps it.
            let m = Vector3::new(0.4, -0.1, 0.02);
            let clip = allocate(&vehicle, -14.7, &m, AllocationMode::MixerClip);
            assert_eq!(clip.rotor_speed, Vector4::repeat(vehicle.w_min));
            assert!(clip.moment.norm() < 1e-12);
            assert!((allocate(&vehicle, -14.7, &m, PRIORITY).moment - m).norm() < 1e-9);
        }
    }

    #[test]
    fn modes_have_codes() {
        for mode in MODES {
            assert_eq!(AllocationMode::from_code(mode.code()), Some(mode));
        }
        assert_eq!(AllocationMode::from_code(2), None);
        assert_eq!(AllocationMode::default(), AllocationMode::MixerClip);
    }
}
