//! Closed-form trajectories: hover, circle, the helix of Lee et al. 2010, Lissajous curves.
//! Inertial frame, z down; every derivative is written out by hand.

use super::{FlatOutput, Heading};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};

/// d^n/dt^n of A sin(ω t + φ), n = 0..4.
fn sine_jet(amplitude: f64, rate: f64, phase: f64, t: f64) -> [f64; 5] {
    let mut jet = [0.0; 5];
    for (n, out) in jet.iter_mut().enumerate() {
        *out = amplitude * rate.powi(n as i32) * (rate * t + phase + n as f64 * FRAC_PI_2).sin();
    }
    jet
}

/// Standing still at a point with a fixed yaw.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Hover {
    /// Position, m.
    pub position: Vector3<f64>,
    /// Yaw, rad.
    pub yaw: f64,
}

impl Hover {
    /// Flat outputs at time `t` (the same at every time).
    pub fn at(&self, _t: f64) -> FlatOutput {
        FlatOutput::at_rest(self.position, self.yaw)
    }
}

/// A horizontal circle x = c + r (cos θ, sin θ, 0), θ = ω t + θ0, with yaw ψ0 + ψ' t.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Circle {
    /// Centre, m (its z is the circle's height, negative above the origin).
    pub center: Vector3<f64>,
    /// Radius, m.
    pub radius: f64,
    /// Angular rate ω about +e3 (z down, so positive is clockwise seen from above), rad/s.
    pub rate: f64,
    /// Angle θ0 at t = 0, rad.
    pub phase: f64,
    /// Yaw at t = 0, rad.
    pub yaw: f64,
    /// Heading rate ψ', rad/s.
    pub yaw_rate: f64,
}

impl Circle {
    /// Flat outputs at time `t`.
    pub fn at(&self, t: f64) -> FlatOutput {
        let cos = sine_jet(self.radius, self.rate, self.phase + FRAC_PI_2, t);
        let sin = sine_jet(self.radius, self.rate, self.phase, t);
        let mut position = [Vector3::zeros(); 5];
        for (n, p) in position.iter_mut().enumerate() {
            *p = Vector3::new(cos[n], sin[n], 0.0);
        }
        position[0] += self.center;
        FlatOutput::new(position, Heading::from_yaw(self.yaw + self.yaw_rate * t, self.yaw_rate, 0.0))
    }
}

/// The elliptic helix of Lee, Leok and McClamroch 2010 (their frame is z down, as ours):
/// xd = (0.4 t, 0.4 sin πt, 0.6 cos πt), b1d = (cos πt, sin πt, 0).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Helix;

impl Helix {
    /// Flat outputs at time `t`.
    pub fn at(&self, t: f64) -> FlatOutput {
        let y = sine_jet(0.4, PI, 0.0, t);
        let z = sine_jet(0.6, PI, FRAC_PI_2, t);
        let mut position = [Vector3::zeros(); 5];
        for (n, p) in position.iter_mut().enumerate() {
            *p = Vector3::new(0.0, y[n], z[n]);
        }
        position[0].x = 0.4 * t;
        position[1].x = 0.4;
        FlatOutput::new(position, Heading::from_yaw(PI * t, PI, 0.0))
    }
}

/// A Lissajous curve: x_i = c_i + A_i sin(ω_i t + φ_i) per axis, yaw ψ0 + ψ' t.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Lissajous {
    /// Centre, m.
    pub center: Vector3<f64>,
    /// Amplitudes A, m.
    pub amplitude: Vector3<f64>,
    /// Angular frequencies ω, rad/s.
    pub frequency: Vector3<f64>,
    /// Phases φ, rad.
    pub phase: Vector3<f64>,
    /// Yaw at t = 0, rad.
    pub yaw: f64,
    /// Heading rate ψ', rad/s.
    pub yaw_rate: f64,
}

impl Lissajous {
    /// Flat outputs at time `t`.
    pub fn at(&self, t: f64) -> FlatOutput {
        let axes: Vec<[f64; 5]> =
            (0..3).map(|i| sine_jet(self.amplitude[i], self.frequency[i], self.phase[i], t)).collect();
        let mut position = [Vector3::zeros(); 5];
        for (n, p) in position.iter_mut().enumerate() {
            *p = Vector3::new(axes[0][n], axes[1][n], axes[2][n]);
        }
        position[0] += self.center;
        FlatOutput::new(position, Heading::from_yaw(self.yaw + self.yaw_rate * t, self.yaw_rate, 0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::derivative_check::worst_mismatch;

    #[test]
    fn helix_is_lee_2010() {
        let f = Helix.at(0.5);
        assert!((f.x - Vector3::new(0.2, 0.4, 0.0)).norm() < 1e-15);
        assert!((f.b1 - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
        let f = Helix.at(0.0);
        assert!((f.x - Vector3::new(0.0, 0.0, 0.6)).norm() < 1e-15);
        assert!((f.v - Vector3::new(0.4, 0.4 * PI, 0.0)).norm() < 1e-15);
        for t in [0.1, 0.77, 3.2] {
            assert!(worst_mismatch(&|t| Helix.at(t), t, 1e-5) < 1e-7);
        }
    }

    #[test]
    fn circle_radius_speed_and_derivatives() {
        let c = Circle {
            center: Vector3::new(1.0, -2.0, -3.0),
            radius: 2.0,
            rate: 0.5,
            phase: 0.3,
            yaw: 0.1,
            yaw_rate: 0.2,
        };
        for t in [0.0, 1.3, 7.0] {
            let f = c.at(t);
            assert!(((f.x - c.center).norm() - 2.0).abs() < 1e-12);
            assert!((f.v.norm() - 1.0).abs() < 1e-12);
            // Centripetal acceleration r ω² towards the centre.
            assert!((f.a + 0.25 * (f.x - c.center)).norm() < 1e-12);
            assert!((f.yaw - (0.1 + 0.2 * t)).abs() < 1e-15);
            assert!(worst_mismatch(&|t| c.at(t), t, 1e-5) < 1e-7);
        }
    }

    #[test]
    fn lissajous_and_hover_derivatives() {
        let l = Lissajous {
            center: Vector3::new(0.0, 0.0, -2.0),
            amplitude: Vector3::new(1.0, 0.5, 0.2),
            frequency: Vector3::new(0.6, 1.2, 0.3),
            phase: Vector3::new(0.0, 0.5, 1.0),
            yaw: 0.0,
            yaw_rate: -0.1,
        };
        assert!((l.at(0.0).x - Vector3::new(0.0, 0.5 * 0.5f64.sin(), -2.0 + 0.2 * 1.0f64.sin())).norm() < 1e-15);
        for t in [0.0, 2.0, 9.5] {
            assert!(worst_mismatch(&|t| l.at(t), t, 1e-5) < 1e-7);
        }
        let h = Hover { position: Vector3::new(1.0, 2.0, -3.0), yaw: 0.5 };
        assert_eq!(h.at(3.0).x, h.position);
        assert!(worst_mismatch(&|t| h.at(t), 1.0, 1e-5) < 1e-12);
    }
}
