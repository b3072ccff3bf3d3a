//! Reference trajectories: desired position and its first four derivatives, and the
//! desired heading b1d with its first two derivatives (the "flight director" trajectory part
//! of the thesis).
//!
//! Everything is analytic in time: derivatives come from the trajectory's own definition
//! (polynomial pieces, the filter state, closed-form curves), never from numerical
//! differentiation. The heading is b1d = (cos ψ, sin ψ, 0) with ψ the desired yaw.

pub mod analytic;
pub mod filtered;
pub mod linear;
pub mod minsnap;
pub mod smooth;
pub mod waypoints;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

pub use analytic::{Circle, Helix, Hover, Lissajous};
pub use filtered::FilteredTrajectory;
pub use linear::LinearTrajectory;
pub use minsnap::{MinSnapError, MinSnapTrajectory, SegmentTimes};
pub use smooth::SmoothTrajectory;
pub use waypoints::{Waypoint, WaypointError, Waypoints};

/// The desired flat outputs at one instant (inertial frame, z down, SI units).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlatOutput {
    /// Position xd, m.
    pub x: Vector3<f64>,
    /// Velocity, m/s.
    pub v: Vector3<f64>,
    /// Acceleration, m/s².
    pub a: Vector3<f64>,
    /// Jerk, m/s³.
    pub j: Vector3<f64>,
    /// Snap, m/s⁴.
    pub s: Vector3<f64>,
    /// Desired heading direction b1d (unit, horizontal).
    pub b1: Vector3<f64>,
    /// First time derivative of b1d, 1/s.
    pub db1: Vector3<f64>,
    /// Second time derivative of b1d, 1/s².
    pub d2b1: Vector3<f64>,
    /// Desired yaw ψ, rad.
    pub yaw: f64,
}

impl Default for FlatOutput {
    /// At rest at the origin, heading along the inertial x axis.
    fn default() -> Self {
        FlatOutput::at_rest(Vector3::zeros(), 0.0)
    }
}

impl FlatOutput {
    /// Standing still at `x` with yaw `yaw`.
    pub fn at_rest(x: Vector3<f64>, yaw: f64) -> Self {
        let z = Vector3::zeros();
        FlatOutput::new([x, z, z, z, z], Heading::from_yaw(yaw, 0.0, 0.0))
    }

    /// Assembles a flat output from position derivatives `[x, v, a, j, s]` and a heading.
    pub fn new(position: [Vector3<f64>; 5], heading: Heading) -> Self {
        let [x, v, a, j, s] = position;
        FlatOutput { x, v, a, j, s, b1: heading.b1, db1: heading.db1, d2b1: heading.d2b1, yaw: heading.yaw }
    }
}

/// A desired heading b1d with its derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Heading {
    /// Yaw ψ, rad.
    pub yaw: f64,
    /// b1d.
    pub b1: Vector3<f64>,
    /// d b1d / dt.
    pub db1: Vector3<f64>,
    /// d² b1d / dt².
    pub d2b1: Vector3<f64>,
}

impl Heading {
    /// b1d = (cos ψ, sin ψ, 0) and its derivatives from ψ, ψ' and ψ''.
    pub fn from_yaw(yaw: f64, yaw_rate: f64, yaw_accel: f64) -> Self {
        let (s, c) = yaw.sin_cos();
        let along = Vector3::new(c, s, 0.0);
        let across = Vector3::new(-s, c, 0.0);
        Heading { yaw, b1: along, db1: yaw_rate * across, d2b1: yaw_accel * across - yaw_rate * yaw_rate * along }
    }
}

/// A scalar signal with its first four time derivatives, `[p, p', p'', p''', p'''']`.
pub type Jet = [f64; 5];

/// Combines per-axis jets of x, y, z and yaw into a flat output.
pub(crate) fn flat_from_jets(axes: [Jet; 3], yaw: Jet) -> FlatOutput {
    let mut position = [Vector3::zeros(); 5];
    for (order, p) in position.iter_mut().enumerate() {
        *p = Vector3::new(axes[0][order], axes[1][order], axes[2][order]);
    }
    FlatOutput::new(position, Heading::from_yaw(yaw[0], yaw[1], yaw[2]))
}

/// One of the reference trajectories, chosen by name (the `trajectory` parameter of the
/// Reference FMU).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Trajectory {
    /// Waypoints joined by straight lines, with corners rounded at a bounded acceleration.
    Linear(LinearTrajectory),
    /// Waypoints' linear interpolation through the thesis' third-order filter.
    Filtered(FilteredTrajectory),
    /// C⁴ piecewise 9th-order polynomials through the waypoints.
    Smooth(SmoothTrajectory),
    /// Minimum-snap 7th-order polynomials through the waypoints, rest to rest.
    MinSnap(MinSnapTrajectory),
    /// Standing still.
    Hover(Hover),
    /// A horizontal circle.
    Circle(Circle),
    /// The elliptic helix of Lee, Leok and McClamroch 2010.
    Helix(Helix),
    /// A Lissajous curve, one sine per axis.
    Lissajous(Lissajous),
}

impl Trajectory {
    /// The names the `trajectory` parameter accepts.
    pub const NAMES: [&'static str; 8] =
        ["linear", "filtered", "smooth", "minsnap", "hover", "circle", "helix", "lissajous"];

    /// Desired flat outputs at time `t`, s.
    pub fn at(&self, t: f64) -> FlatOutput {
        match self {
            Trajectory::Linear(tr) => tr.at(t),
            Trajectory::Filtered(tr) => tr.at(t),
            Trajectory::Smooth(tr) => tr.at(t),
            Trajectory::MinSnap(tr) => tr.at(t),
            Trajectory::Hover(tr) => tr.at(t),
            Trajectory::Circle(tr) => tr.at(t),
            Trajectory::Helix(tr) => tr.at(t),
            Trajectory::Lissajous(tr) => tr.at(t),
        }
    }
}

#[cfg(test)]
pub(crate) mod derivative_check {
    //! Checks that a trajectory's derivatives are the derivatives of its position, by central
    //! differences of each order against the next one.
    use super::FlatOutput;
    use nalgebra::Vector3;

    /// Largest mismatch, relative to `1 + |analytic|`, between each analytic derivative and
    /// the central difference (step `h`) of the order below it, at time `t`.
    pub fn worst_mismatch(at: &dyn Fn(f64) -> FlatOutput, t: f64, h: f64) -> f64 {
        let (before, now, after) = (at(t - h), at(t), at(t + h));
        let d = |f: fn(&FlatOutput) -> Vector3<f64>| (f(&after) - f(&before)) / (2.0 * h);
        let pairs: [(Vector3<f64>, Vector3<f64>); 6] = [
            (d(|f| f.x), now.v),
            (d(|f| f.v), now.a),
            (d(|f| f.a), now.j),
            (d(|f| f.j), now.s),
            (d(|f| f.b1), now.db1),
            (d(|f| f.db1), now.d2b1),
        ];
        pairs.iter().map(|(num, ana)| (num - ana).norm() / (1.0 + ana.norm())).fold(0.0, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heading_derivatives_match_differences() {
        let yaw = |t: f64| (0.3 * t.sin() + 0.2 * t * t, 0.3 * t.cos() + 0.4 * t, -0.3 * t.sin() + 0.4);
        let at = |t: f64| {
            let (p, d, dd) = yaw(t);
            FlatOutput::new([Vector3::zeros(); 5], Heading::from_yaw(p, d, dd))
        };
        for t in [0.0, 0.7, 2.3] {
            assert!(derivative_check::worst_mismatch(&at, t, 1e-5) < 1e-8);
        }
        let h = Heading::from_yaw(0.4, 1.0, 0.0);
        assert!((h.b1.norm() - 1.0).abs() < 1e-15);
        assert!(h.b1.dot(&h.db1).abs() < 1e-15);
    }
}
