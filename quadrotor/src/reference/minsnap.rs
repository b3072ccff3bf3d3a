//! Minimum-snap piecewise polynomials through the waypoints (Mellinger and Kumar 2011).
//!
//! Each axis and the yaw are, between consecutive waypoints, 7th-order polynomials that pass
//! through both waypoints and together minimise ∫ (d⁴p/dt⁴)² dt over the whole path, with the
//! velocity, acceleration and jerk zero at the first and last waypoints (rest to rest) and
//! velocity, acceleration, jerk and snap continuous at the joins. That problem (the one RotorPy's
//! `MinSnap` poses as a quadratic programme) has a closed-form optimum: its optimality conditions
//! also make the 5th and 6th derivatives continuous, so the optimum is the clamped 7th-order
//! spline, C⁶ at the joins. It is found here by minimising the cost over the unknown velocity,
//! acceleration and jerk at the interior waypoints: a symmetric positive definite block-
//! tridiagonal system (3×3 blocks) solved in O(n) (Richter, Bry and Roy 2013, unconstrained
//! form). The snap at the first and last waypoints is whatever the optimum gives; before the
//! first and after the last waypoint the trajectory stands still.
//!
//! Segment times are the table's, or allocated from a largest speed: durations proportional to
//! the distances between waypoints, then scaled together so that the largest speed along the
//! path is the given one (a uniform time scaling leaves the optimal path's shape unchanged and
//! divides its speed by the scale).

use super::waypoints::{segment_index, Waypoints};
use super::{flat_from_jets, FlatOutput, Jet};
use nalgebra::{Matrix3, Matrix3x4, SMatrix, SVector};
use serde::{Deserialize, Serialize};

/// Polynomial order + 1.
const N: usize = 8;

type Matrix8 = SMatrix<f64, N, N>;
type Vector8 = SVector<f64, N>;

/// How the segment times are chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SegmentTimes {
    /// The table's times.
    Table,
    /// Starting at the table's first time, durations allocated so that the largest speed is
    /// this, m/s.
    MaxSpeed(f64),
}

/// A path that cannot be built, naming the culprit.
#[derive(Clone, Debug, PartialEq)]
pub struct MinSnapError {
    /// The quantity at fault: "waypoints" or "v_max".
    pub culprit: &'static str,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for MinSnapError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.culprit, self.message)
    }
}

impl std::error::Error for MinSnapError {}

fn refuse(culprit: &'static str, message: String) -> MinSnapError {
    MinSnapError { culprit, message }
}

/// k! / (k − m)!: the m-th derivative factor of τ^k.
fn falling(k: usize, m: usize) -> f64 {
    if m > k {
        return 0.0;
    }
    (0..m).map(|j| (k - j) as f64).product()
}

/// The map from the coefficients c of p(τ) = Σ c_k τ^k to [p, p', p'', p'''] at τ = 0 and 1.
fn boundary_matrix() -> Matrix8 {
    Matrix8::from_fn(|row, k| {
        let m = row % 4;
        if row < 4 {
            if k == m {
                falling(k, m)
            } else {
                0.0
            }
        } else {
            falling(k, m)
        }
    })
}

/// ∫₀¹ (d⁴p/dτ⁴)² dτ = cᵀ H c.
fn snap_cost_matrix() -> Matrix8 {
    Matrix8::from_fn(|k, l| if k < 4 || l < 4 { 0.0 } else { falling(k, 4) * falling(l, 4) / (k + l - 7) as f64 })
}

/// The constant matrices of the unit segment.
struct UnitSegment {
    /// Boundary values to coefficients.
    to_coefficients: Matrix8,
    /// The cost as a quadratic form of the boundary values (τ derivatives).
    cost: Matrix8,
}

impl UnitSegment {
    fn new() -> Self {
        // The confluent Vandermonde matrix of two points is invertible.
        let to_coefficients = boundary_matrix().try_inverse().unwrap_or_else(Matrix8::zeros);
        let cost = to_coefficients.transpose() * snap_cost_matrix() * to_coefficients;
        UnitSegment { to_coefficients, cost }
    }
}

/// diag(1, T, T², T³, 1, T, T², T³): time derivatives to τ derivatives.
fn time_scale(duration: f64) -> Vector8 {
    Vector8::from_fn(|i, _| duration.powi((i % 4) as i32))
}

/// The minimum-snap path: knot times and, per channel (x, y, z, yaw) and segment, the
/// coefficients of p(τ) = Σ c_k τ^k with τ = (t − t_i) / (t_{i+1} − t_i).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MinSnapTrajectory {
    times: Vec<f64>,
    channels: [Vec<[f64; N]>; 4],
    /// (x, y, z, ψ) at the first and last waypoints, held outside the knots.
    ends: [[f64; 4]; 2],
}

impl MinSnapTrajectory {
    /// The path through `waypoints` with the segment times `times`.
    pub fn new(waypoints: &Waypoints, times: SegmentTimes) -> Result<Self, MinSnapError> {
        let points = waypoints.points();
        let values: Vec<[f64; 4]> = points.iter().map(|w| [w.x[0], w.x[1], w.x[2], w.yaw]).collect();
        match times {
            SegmentTimes::Table => MinSnapTrajectory::through(&waypoints.times(), &values),
            SegmentTimes::MaxSpeed(v_max) => {
                if !(v_max > 0.0 && v_max.is_finite()) {
                    return Err(refuse("v_max", format!("{v_max} m/s is not a speed > 0")));
                }
                if points.len() < 2 {
                    return Err(too_few(points.len()));
                }
                // Durations proportional to the distances, at 1 m/s on average.
                let mut knots = vec![points[0].t];
                for (i, pair) in points.windows(2).enumerate() {
                    let distance = (pair[1].x - pair[0].x).norm();
                    if distance == 0.0 {
                        return Err(refuse(
                            "waypoints",
                            format!(
                                "waypoints {} and {} are at the same place: times cannot be allocated from v_max",
                                i + 1,
                                i + 2
                            ),
                        ));
                    }
                    knots.push(knots[i] + distance);
                }
                let mut path = MinSnapTrajectory::through(&knots, &values)?;
                let scale = path.peak(1) / v_max;
                let start = path.times[0];
                for t in path.times.iter_mut() {
                    *t = start + (*t - start) * scale;
                }
                Ok(path)
            }
        }
    }

    /// The path through `values[i]` = (x, y, z, ψ) at `times[i]`.
    pub fn through(times: &[f64], values: &[[f64; 4]]) -> Result<Self, MinSnapError> {
        let n = times.len();
        if n < 2 {
            return Err(too_few(n));
        }
        if values.len() != n {
            return Err(refuse("waypoints", format!("{} times but {} positions", n, values.len())));
        }
        if let Some(i) = (0..n).find(|&i| !times[i].is_finite() || values[i].iter().any(|v| !v.is_finite())) {
            return Err(refuse("waypoints", format!("waypoint {} is not finite", i + 1)));
        }
        if let Some(i) = (1..n).find(|&i| times[i] <= times[i - 1]) {
            return Err(refuse(
                "waypoints",
                format!(
                    "segment {i} has duration {} s: times must increase (waypoint {} at t = {}, waypoint {} at t = {})",
                    times[i] - times[i - 1],
                    i,
                    times[i - 1],
                    i + 1,
                    times[i]
                ),
            ));
        }
        let unit = UnitSegment::new();
        let durations: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
        // Each segment's cost as a quadratic form of its time-derivative boundary values.
        let costs: Vec<Matrix8> = durations
            .iter()
            .map(|&d| {
                let s = Matrix8::from_diagonal(&time_scale(d));
                s * unit.cost * s / d.powi(7)
            })
            .collect();
        let derivatives = interior_derivatives(&costs, &durations, values);
        let mut channels: [Vec<[f64; N]>; 4] = Default::default();
        for (c, channel) in channels.iter_mut().enumerate() {
            *channel = (0..n - 1)
                .map(|i| {
                    // The coefficients of the rise from the segment's first value, then the value.
                    let mut q = Vector8::zeros();
                    q[4] = values[i + 1][c] - values[i][c];
                    for m in 0..3 {
                        q[1 + m] = derivatives[i][(m, c)];
                        q[5 + m] = derivatives[i + 1][(m, c)];
                    }
                    let coefficients = unit.to_coefficients * q.component_mul(&time_scale(durations[i]));
                    let mut out = [0.0; N];
                    out.copy_from_slice(coefficients.as_slice());
                    out[0] += values[i][c];
                    out
                })
                .collect();
        }
        Ok(MinSnapTrajectory { times: times.to_vec(), channels, ends: [values[0], values[n - 1]] })
    }

    /// The knot times, s.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The `order`-th time derivative (0 to 7) of channel `c` (0, 1, 2 = x, y, z; 3 = yaw) at
    /// `t`. Right-continuous, as [`MinSnapTrajectory::at`]: the segment starting at a knot is
    /// used at the knot, and from the last knot on the trajectory stands still.
    pub fn derivative(&self, c: usize, order: usize, t: f64) -> f64 {
        let n = self.times.len();
        if t < self.times[0] || t >= self.times[n - 1] {
            let end = usize::from(t >= self.times[0]);
            return if order == 0 { self.ends[end][c] } else { 0.0 };
        }
        let i = segment_index(&self.times, t);
        let duration = self.times[i + 1] - self.times[i];
        evaluate(&self.channels[c][i], order, (t - self.times[i]) / duration) / duration.powi(order as i32)
    }

    /// Position and first four derivatives of channel `c` at `t`: standing still before the
    /// first knot and from the last one on (the snap jumps there: the optimum's snap at the
    /// ends is not zero).
    fn jet(&self, c: usize, t: f64) -> Jet {
        let n = self.times.len();
        if t < self.times[0] || t >= self.times[n - 1] {
            let end = usize::from(t >= self.times[0]);
            return [self.ends[end][c], 0.0, 0.0, 0.0, 0.0];
        }
        let i = segment_index(&self.times, t);
        let duration = self.times[i + 1] - self.times[i];
        let tau = (t - self.times[i]) / duration;
        let mut jet = [0.0; 5];
        let mut scale = 1.0;
        for (m, out) in jet.iter_mut().enumerate() {
            *out = evaluate(&self.channels[c][i], m, tau) * scale;
            scale /= duration;
        }
        jet
    }

    /// Flat outputs at time `t`.
    pub fn at(&self, t: f64) -> FlatOutput {
        flat_from_jets([self.jet(0, t), self.jet(1, t), self.jet(2, t)], self.jet(3, t))
    }

    /// ∫ ‖snap‖² dt of the position over the whole path, m²/s⁷ (exact, from the coefficients).
    pub fn snap_cost(&self) -> f64 {
        let h = snap_cost_matrix();
        let mut total = 0.0;
        for (i, w) in self.times.windows(2).enumerate() {
            let duration = w[1] - w[0];
            for channel in &self.channels[..3] {
                let c = Vector8::from_column_slice(&channel[i]);
                total += (c.transpose() * h * c)[0] / duration.powi(7);
            }
        }
        total
    }

    /// The largest norm of the position's `order`-th derivative (1 = speed, 2 = acceleration,
    /// 3 = jerk, 4 = snap) over the path: the best of 64 samples per segment, refined by a
    /// golden-section search around it.
    pub fn peak(&self, order: usize) -> f64 {
        let norm = |i: usize, tau: f64| -> f64 {
            (0..3).map(|c| evaluate(&self.channels[c][i], order, tau).powi(2)).sum::<f64>().sqrt()
                / (self.times[i + 1] - self.times[i]).powi(order as i32)
        };
        let samples = 64;
        let mut best: f64 = 0.0;
        for i in 0..self.times.len() - 1 {
            let (mut arg, mut top) = (0, f64::NEG_INFINITY);
            for s in 0..=samples {
                let value = norm(i, s as f64 / samples as f64);
                if value > top {
                    (arg, top) = (s, value);
                }
            }
            let step = 1.0 / samples as f64;
            let (mut lo, mut hi) = (((arg as f64) - 1.0) * step, ((arg as f64) + 1.0) * step);
            (lo, hi) = (lo.max(0.0), hi.min(1.0));
            let golden = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..60 {
                let (a, b) = (hi - golden * (hi - lo), lo + golden * (hi - lo));
                if norm(i, a) > norm(i, b) {
                    hi = b;
                } else {
                    lo = a;
                }
            }
            best = best.max(top).max(norm(i, 0.5 * (lo + hi)));
        }
        best
    }
}

fn too_few(found: usize) -> MinSnapError {
    refuse("waypoints", format!("a minimum-snap path needs at least 2 waypoints, found {found}"))
}

/// d^m p / dτ^m at τ (Horner).
fn evaluate(c: &[f64; N], m: usize, tau: f64) -> f64 {
    let mut acc = 0.0;
    for k in (m..N).rev() {
        acc = acc * tau + c[k] * falling(k, m);
    }
    acc
}

/// Velocity, acceleration and jerk (rows) of each channel (columns) at every knot: zero at the
/// ends, and at the interior knots those that minimise Σ qᵀ K_i q, by block elimination of the
/// symmetric positive definite block-tridiagonal normal equations. The unknowns of knot k are
/// scaled by its shorter neighbouring duration τ_k (v τ, a τ², j τ³) so the blocks are of one
/// magnitude whatever the durations.
fn interior_derivatives(costs: &[Matrix8], durations: &[f64], values: &[[f64; 4]]) -> Vec<Matrix3x4<f64>> {
    let n = values.len();
    let mut out = vec![Matrix3x4::zeros(); n];
    let unknown = n - 2;
    if unknown == 0 {
        return out;
    }
    let block = |k: &Matrix8, r: usize, c: usize| k.fixed_view::<3, 3>(r, c).into_owned();
    let scale = |k: usize| {
        let tau = durations[k - 1].min(durations[k]);
        Matrix3::from_diagonal(&nalgebra::Vector3::new(tau, tau * tau, tau * tau * tau))
    };
    // Knot k (1..n-1) is unknown index k - 1.
    let mut diagonal = Vec::with_capacity(unknown);
    let mut upper = Vec::with_capacity(unknown);
    let mut rhs = Vec::with_capacity(unknown);
    for k in 1..n - 1 {
        let (before, after) = (&costs[k - 1], &costs[k]);
        let s = scale(k).try_inverse().unwrap_or_else(Matrix3::identity);
        diagonal.push(s * (block(before, 5, 5) + block(after, 1, 1)) * s);
        if k + 1 < n - 1 {
            let s_next = scale(k + 1).try_inverse().unwrap_or_else(Matrix3::identity);
            upper.push(s * block(after, 1, 5) * s_next);
        }
        // Known boundary values: the positions (the end derivatives are zero).
        let mut b = Matrix3x4::zeros();
        for c in 0..4 {
            for r in 0..3 {
                // A constant offset costs nothing (K[·][0] = −K[·][4]): only the rises enter,
                // which keeps the digits of waypoints far from the origin.
                b[(r, c)] = -(before[(5 + r, 4)] * (values[k][c] - values[k - 1][c])
                    + after[(1 + r, 4)] * (values[k + 1][c] - values[k][c]));
            }
        }
        rhs.push(s * b);
    }
    let system = BlockTridiagonal::factor(diagonal, upper);
    // One step of iterative refinement: the blocks of durations far apart are ill-conditioned.
    let mut solution = system.solve(&rhs);
    let residual: Vec<Matrix3x4<f64>> =
        system.multiply(&solution).iter().zip(&rhs).map(|(product, b)| b - product).collect();
    for (x, dx) in solution.iter_mut().zip(system.solve(&residual)) {
        *x += dx;
    }
    for (k, d) in solution.into_iter().enumerate() {
        let s = scale(k + 1).try_inverse().unwrap_or_else(Matrix3::identity);
        out[k + 1] = s * d;
    }
    out
}

/// A symmetric block-tridiagonal matrix of 3×3 blocks and its block LDLᵀ factors.
struct BlockTridiagonal {
    diagonal: Vec<Matrix3<f64>>,
    upper: Vec<Matrix3<f64>>,
    /// The eliminated diagonal blocks, inverted.
    pivots: Vec<Matrix3<f64>>,
}

impl BlockTridiagonal {
    fn factor(diagonal: Vec<Matrix3<f64>>, upper: Vec<Matrix3<f64>>) -> Self {
        let mut pivots: Vec<Matrix3<f64>> = Vec::with_capacity(diagonal.len());
        for k in 0..diagonal.len() {
            let mut pivot = diagonal[k];
            if k > 0 {
                pivot -= upper[k - 1].transpose() * pivots[k - 1] * upper[k - 1];
            }
            // Positive definite: the Schur complements are invertible.
            pivots.push(pivot.try_inverse().unwrap_or_else(Matrix3::zeros));
        }
        BlockTridiagonal { diagonal, upper, pivots }
    }

    fn solve(&self, rhs: &[Matrix3x4<f64>]) -> Vec<Matrix3x4<f64>> {
        let n = rhs.len();
        let mut forward = rhs.to_vec();
        for k in 1..n {
            let previous = forward[k - 1];
            forward[k] -= self.upper[k - 1].transpose() * self.pivots[k - 1] * previous;
        }
        let mut x = vec![Matrix3x4::zeros(); n];
        for k in (0..n).rev() {
            let mut b = forward[k];
            if k + 1 < n {
                b -= self.upper[k] * x[k + 1];
            }
            x[k] = self.pivots[k] * b;
        }
        x
    }

    fn multiply(&self, x: &[Matrix3x4<f64>]) -> Vec<Matrix3x4<f64>> {
        (0..x.len())
            .map(|k| {
                let mut y = self.diagonal[k] * x[k];
                if k > 0 {
                    y += self.upper[k - 1].transpose() * x[k - 1];
                }
                if k + 1 < x.len() {
                    y += self.upper[k] * x[k + 1];
                }
                y
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::derivative_check::worst_mismatch;
    use nalgebra::{DMatrix, DVector, Vector3};

    /// Five waypoints of uneven spacing, with a yaw turn.
    const PATH: &str = "0,0,0,0,0\n1.5,2,1,-1,0.5\n2.5,2,3,-1.5,1.2\n4.5,-1,2,-2,0.3\n5.2,0,0,-2,0\n";

    fn path() -> MinSnapTrajectory {
        MinSnapTrajectory::new(&Waypoints::parse_csv(PATH).unwrap(), SegmentTimes::Table).unwrap()
    }

    /// d^m/dt^m of channel c on segment i at τ.
    fn on_segment(tr: &MinSnapTrajectory, c: usize, i: usize, m: usize, tau: f64) -> f64 {
        evaluate(&tr.channels[c][i], m, tau) / (tr.times[i + 1] - tr.times[i]).powi(m as i32)
    }

    #[test]
    fn passes_through_every_waypoint_and_is_c6_at_the_joins() {
        let w = Waypoints::parse_csv(PATH).unwrap();
        let tr = path();
        for (i, p) in w.points().iter().enumerate() {
            let f = tr.at(p.t);
            assert!((f.x - p.x).norm() < 1e-12, "waypoint {i}: {} vs {}", f.x, p.x);
            assert!((f.yaw - p.yaw).abs() < 1e-12, "waypoint {i}");
        }
        for i in 1..tr.times.len() - 1 {
            for c in 0..4 {
                for m in 0..=6 {
                    let (left, right) = (on_segment(&tr, c, i - 1, m, 1.0), on_segment(&tr, c, i, m, 0.0));
                    assert!((left - right).abs() < 1e-9 * (1.0 + left.abs()), "knot {i} channel {c} order {m}");
                }
                // The 7th derivative jumps: the spline is C⁶, no more.
                let (left, right) = (on_segment(&tr, c, i - 1, 7, 1.0), on_segment(&tr, c, i, 7, 0.0));
                assert!((left - right).abs() > 1e-3, "knot {i} channel {c}: 7th derivative continuous");
            }
        }
    }

    #[test]
    fn rest_to_rest() {
        let tr = path();
        let (first, last) = (tr.times[0], *tr.times.last().unwrap());
        for t in [first, last] {
            for c in 0..4 {
                for m in 1..=3 {
                    assert!(tr.derivative(c, m, t).abs() < 1e-9, "t = {t} channel {c} order {m}");
                    assert!(
                        on_segment(&tr, c, if t == first { 0 } else { 3 }, m, if t == first { 0.0 } else { 1.0 }).abs()
                            < 1e-9
                    );
                }
            }
        }
        // The snap of the optimum is not zero at the ends: the path starts with it at the first
        // knot and drops it at the last, from where it stands still.
        assert!(tr.at(first).s.norm() > 1.0 && on_segment(&tr, 0, 3, 4, 1.0).abs() > 1.0);
        assert!((tr.at(first).s - Vector3::from_fn(|c, _| on_segment(&tr, c, 0, 4, 0.0))).norm() < 1e-12);
        assert_eq!(tr.at(last).s, Vector3::zeros());
        // Standing still outside the knots, at the end waypoints.
        assert_eq!(tr.at(-1.0).x, Vector3::zeros());
        assert_eq!(tr.at(9.0).x, Vector3::new(0.0, 0.0, -2.0));
        assert_eq!(tr.at(9.0).v, Vector3::zeros());
    }

    #[test]
    fn one_segment_is_the_rest_to_rest_septic() {
        // p = p0 + Δ (35τ⁴ − 84τ⁵ + 70τ⁶ − 20τ⁷), the unique 7th-order rest-to-rest polynomial.
        let tr = MinSnapTrajectory::through(&[1.0, 3.0], &[[0.0, 1.0, 2.0, 0.0], [2.0, -1.0, 2.0, 1.0]]).unwrap();
        for t in [1.3, 2.0, 2.9] {
            let tau: f64 = (t - 1.0) / 2.0;
            let shape = 35.0 * tau.powi(4) - 84.0 * tau.powi(5) + 70.0 * tau.powi(6) - 20.0 * tau.powi(7);
            let f = tr.at(t);
            let error = (f.x - Vector3::new(2.0 * shape, 1.0 - 2.0 * shape, 2.0)).norm();
            assert!(error < 1e-12, "t = {t}: {error}");
            assert!((f.yaw - shape).abs() < 1e-12, "t = {t}: {}", f.yaw - shape);
        }
        // Its largest speed is 35/16 of the mean.
        assert!((tr.peak(1) - 35.0 / 16.0 * 8f64.sqrt() / 2.0).abs() < 1e-12);
    }

    #[test]
    fn derivatives_equal_differences_of_the_position() {
        let tr = path();
        let h = 1e-4;
        for k in 1..200 {
            let t = 5.2 * k as f64 / 200.0;
            // Away from the knots, where a difference straddles a jump of the 7th derivative.
            if tr.times.iter().any(|&knot| (t - knot).abs() < 2.0 * h) {
                continue;
            }
            // Central differences err by h² f'''/6; the path's derivatives are below 1e3 here.
            let m = worst_mismatch(&|t| tr.at(t), t, h);
            assert!(m < 1e3 * h * h, "t = {t}: mismatch {m}");
        }
    }

    /// RotorPy's constraint set on the coefficients of every segment (τ form, one channel):
    /// positions at both ends of each segment, velocity to snap continuous at the joins,
    /// velocity, acceleration and jerk zero at the ends.
    fn constraints(times: &[f64], values: &[f64]) -> (DMatrix<f64>, DVector<f64>) {
        let segments = times.len() - 1;
        let duration = |i: usize| times[i + 1] - times[i];
        let mut rows: Vec<(Vec<f64>, f64)> = Vec::new();
        let row = |i: usize, m: usize, tau: f64, sign: f64, r: &mut Vec<f64>| {
            for k in 0..N {
                r[N * i + k] +=
                    sign * falling(k, m) * tau.powi((k as i32 - m as i32).max(0)) / duration(i).powi(m as i32);
            }
        };
        for i in 0..segments {
            for (tau, value) in [(0.0, values[i]), (1.0, values[i + 1])] {
                let mut r = vec![0.0; N * segments];
                row(i, 0, tau, 1.0, &mut r);
                rows.push((r, value));
            }
            if i + 1 < segments {
                for m in 1..=4 {
                    let mut r = vec![0.0; N * segments];
                    row(i, m, 1.0, 1.0, &mut r);
                    row(i + 1, m, 0.0, -1.0, &mut r);
                    rows.push((r, 0.0));
                }
            }
        }
        for m in 1..=3 {
            for (i, tau) in [(0, 0.0), (segments - 1, 1.0)] {
                let mut r = vec![0.0; N * segments];
                row(i, m, tau, 1.0, &mut r);
                rows.push((r, 0.0));
            }
        }
        let a = DMatrix::from_fn(rows.len(), N * segments, |i, j| rows[i].0[j]);
        (a, DVector::from_iterator(rows.len(), rows.iter().map(|r| r.1)))
    }

    #[test]
    fn no_feasible_perturbation_lowers_the_cost() {
        let tr = path();
        let w = Waypoints::parse_csv(PATH).unwrap();
        let segments = tr.times.len() - 1;
        let unit = snap_cost_matrix();
        let hessian = DMatrix::from_fn(N * segments, N * segments, |r, c| {
            let (i, j) = (r / N, c / N);
            if i == j {
                unit[(r % N, c % N)] / (tr.times[i + 1] - tr.times[i]).powi(7)
            } else {
                0.0
            }
        });
        for c in 0..4 {
            let (a, b) = constraints(&tr.times, &w.channel(c));
            let x = DVector::from_iterator(N * segments, tr.channels[c].iter().flatten().copied());
            assert!((&a * &x - &b).amax() < 1e-10, "channel {c}: constraints violated");
            // The feasible directions: the null space of the constraints (2 per interior knot).
            let eigen = (a.transpose() * &a).symmetric_eigen();
            let directions: Vec<DVector<f64>> = (0..N * segments)
                .filter(|&k| eigen.eigenvalues[k].abs() < 1e-10 * eigen.eigenvalues.amax())
                .map(|k| eigen.eigenvectors.column(k).into_owned())
                .collect();
            let mut sorted: Vec<f64> = eigen.eigenvalues.iter().copied().collect();
            sorted.sort_by(f64::total_cmp);
            assert_eq!(directions.len(), 2 * (segments - 1), "{sorted:?}");
            let cost = |x: &DVector<f64>| (x.transpose() * &hessian * x)[0];
            let base = cost(&x);
            let gradient = 2.0 * &hessian * &x;
            for (k, d) in directions.iter().enumerate() {
                // Stationary along every feasible direction, and the cost rises on both sides.
                assert!(gradient.dot(d).abs() < 1e-9 * gradient.norm(), "channel {c} direction {k}");
                for step in [1e-3, -1e-3, 0.1, -0.1] {
                    let moved = cost(&(&x + step * d));
                    assert!(moved > base, "channel {c} direction {k} step {step}: {moved} <= {base}");
                }
            }
            let mixed: DVector<f64> = directions.iter().enumerate().map(|(k, d)| (k as f64 - 1.7) * d).sum();
            assert!(cost(&(&x + 0.01 * &mixed)) > base);
        }
        // The position's cost is the sum of the three axes' quadratic forms.
        let axes: f64 = (0..3)
            .map(|c| {
                let x = DVector::from_iterator(N * segments, tr.channels[c].iter().flatten().copied());
                (x.transpose() * &hessian * &x)[0]
            })
            .sum();
        assert!((tr.snap_cost() - axes).abs() < 1e-12 * axes);
    }

    #[test]
    fn snap_cost_is_the_integral_of_the_squared_snap() {
        let tr = path();
        // Composite Simpson on each segment (error h⁴ f⁗ / 180 of the degree-6 integrand).
        let mut integral = 0.0;
        for w in tr.times.windows(2) {
            let n = 400;
            let h = (w[1] - w[0]) / n as f64;
            for k in 0..=n {
                let t = (w[0] + k as f64 * h).min(w[1] - 1e-15 * w[1].abs().max(1.0));
                let weight = if k == 0 || k == n {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                let s = Vector3::from_fn(|c, _| tr.derivative(c, 4, t));
                integral += weight * h / 3.0 * s.norm_squared();
            }
        }
        assert!((integral - tr.snap_cost()).abs() < 1e-9 * integral, "{integral} vs {}", tr.snap_cost());
    }

    #[test]
    fn times_allocated_from_a_largest_speed() {
        let w = Waypoints::parse_csv(PATH).unwrap();
        let tr = MinSnapTrajectory::new(&w, SegmentTimes::MaxSpeed(3.0)).unwrap();
        assert_eq!(tr.times[0], 0.0);
        assert!((tr.peak(1) - 3.0).abs() < 1e-9, "peak speed {}", tr.peak(1));
        // Dense sampling finds nothing faster.
        let end = *tr.times.last().unwrap();
        let sampled = (0..=20000).map(|k| tr.at(end * k as f64 / 20000.0).v.norm()).fold(0.0, f64::max);
        assert!(sampled <= 3.0 * (1.0 + 1e-12) && sampled > 3.0 * (1.0 - 1e-4), "sampled {sampled}");
        // Durations are proportional to the distances.
        let points = w.points();
        let ratio = |i: usize| (tr.times[i + 1] - tr.times[i]) / (points[i + 1].x - points[i].x).norm();
        for i in 1..points.len() - 1 {
            assert!((ratio(i) - ratio(0)).abs() < 1e-12 * ratio(0));
        }
        // Twice the speed: the same path in half the time.
        let fast = MinSnapTrajectory::new(&w, SegmentTimes::MaxSpeed(6.0)).unwrap();
        for t in [0.4, 1.7, 2.9] {
            let (slow, quick) = (tr.at(t), fast.at(t / 2.0));
            assert!((slow.x - quick.x).norm() < 1e-12 && (2.0 * slow.v - quick.v).norm() < 1e-11);
        }
    }

    #[test]
    fn uneven_durations_keep_the_joins_continuous() {
        // Short hops between long legs, 20 times as long, far from the origin.
        let times = [0.0, 0.5, 10.0, 10.5, 20.0];
        let values = [
            [100.0; 4],
            [100.2, 100.0, 100.0, 100.0],
            [105.0, 101.0, 98.0, 101.0],
            [105.3, 101.0, 98.0, 101.0],
            [100.0; 4],
        ];
        let tr = MinSnapTrajectory::through(&times, &values).unwrap();
        for i in 1..4 {
            for c in 0..4 {
                for m in 0..=6 {
                    let (left, right) = (on_segment(&tr, c, i - 1, m, 1.0), on_segment(&tr, c, i, m, 0.0));
                    let size = (0..=1).map(|s| on_segment(&tr, c, i - s, m, 1.0 - s as f64).abs()).fold(1.0, f64::max);
                    // The 6th derivative of the short hop, 1/T⁶ its τ form, keeps 8 digits.
                    assert!((left - right).abs() < 1e-7 * size, "knot {i} channel {c} order {m}: {left} vs {right}");
                }
            }
        }
    }

    #[test]
    fn bad_input_is_refused_by_name() {
        let one = Waypoints::parse_csv("0,0,0,0,0\n").unwrap();
        let e = MinSnapTrajectory::new(&one, SegmentTimes::Table).unwrap_err();
        assert_eq!(e.to_string(), "waypoints: a minimum-snap path needs at least 2 waypoints, found 1");
        assert_eq!(MinSnapTrajectory::new(&one, SegmentTimes::MaxSpeed(1.0)).unwrap_err().culprit, "waypoints");
        let e = MinSnapTrajectory::through(&[0.0, 1.0, 1.0], &[[0.0; 4]; 3]).unwrap_err();
        assert!(e.message.starts_with("segment 2 has duration 0 s"), "{e}");
        let e = MinSnapTrajectory::through(&[0.0, 2.0, 1.0], &[[0.0; 4]; 3]).unwrap_err();
        assert!(e.message.starts_with("segment 2 has duration -1 s"), "{e}");
        let e = MinSnapTrajectory::through(&[0.0, 1.0], &[[0.0; 4], [f64::NAN, 0.0, 0.0, 0.0]]).unwrap_err();
        assert_eq!(e.to_string(), "waypoints: waypoint 2 is not finite");
        let w = Waypoints::parse_csv(PATH).unwrap();
        for v in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = MinSnapTrajectory::new(&w, SegmentTimes::MaxSpeed(v)).unwrap_err();
            assert_eq!(e.culprit, "v_max", "{v}");
        }
        let still = Waypoints::parse_csv("0,0,0,0,0\n1,1,0,0,0\n2,1,0,0,1\n").unwrap();
        let e = MinSnapTrajectory::new(&still, SegmentTimes::MaxSpeed(1.0)).unwrap_err();
        assert!(e.message.starts_with("waypoints 2 and 3 are at the same place"), "{e}");
        assert!(MinSnapTrajectory::new(&still, SegmentTimes::Table).is_ok());
    }
}
