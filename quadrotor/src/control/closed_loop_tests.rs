//! Closed-loop sanity checks: each controller, sampled at 50 Hz, flies a rigid body
//! integrated here (ideal motors, 1 ms steps) with the dynamics of the vehicle module's
//! frames: m v' = m g e3 − f R e3, R' = R Ω^, J Ω' = M − Ω × J Ω.

use super::{CascadeParameters, SampleClock, Sampled};
use super::{ControllerInput, DiscreteController, GeometricController, GeometricParameters, PidCascade};
use crate::reference::{FlatOutput, Trajectory};
use crate::vehicle::Vehicle;
use nalgebra::{Matrix3, Rotation3, Vector3, Vector4};

struct RigidBody {
    vehicle: Vehicle,
    x: Vector3<f64>,
    v: Vector3<f64>,
    r: Matrix3<f64>,
    omega: Vector3<f64>,
}

impl RigidBody {
    fn at_rest(vehicle: Vehicle) -> Self {
        RigidBody { vehicle, x: Vector3::zeros(), v: Vector3::zeros(), r: Matrix3::identity(), omega: Vector3::zeros() }
    }

    /// Semi-implicit Euler with an exact rotation update.
    fn step(&mut self, rotor_speed: &Vector4<f64>, dt: f64) {
        let veh = &self.vehicle;
        let (f, m) = veh.thrust_and_torque(&rotor_speed.map(|w| veh.c_t * w * w));
        let j = veh.inertia;
        let acc = veh.gravity * Vector3::z() - (f / veh.mass) * (self.r * Vector3::z());
        let omega_dot = j.try_inverse().unwrap_or_else(Matrix3::zeros) * (m - self.omega.cross(&(j * self.omega)));
        self.v += acc * dt;
        self.x += self.v * dt;
        self.omega += omega_dot * dt;
        self.r *= Rotation3::new(self.omega * dt).into_inner();
    }

    fn measured(&self, reference: FlatOutput) -> ControllerInput {
        ControllerInput { x: self.x, v: self.v, r: self.r, omega: self.omega, reference }
    }
}

/// Flies `controller` after `trajectory` for `duration` s; returns the body and the position
/// errors seen at every sample.
fn fly<C>(
    controller: C,
    rotor_speed: fn(&C::Output) -> Vector4<f64>,
    trajectory: &Trajectory,
    duration: f64,
) -> (RigidBody, Vec<Vector3<f64>>)
where
    C: DiscreteController<Input = ControllerInput>,
{
    fly_from(RigidBody::at_rest(Vehicle::default()), controller, rotor_speed, trajectory, duration)
}

/// As [`fly`], from a given initial state.
fn fly_from<C>(
    mut body: RigidBody,
    controller: C,
    rotor_speed: fn(&C::Output) -> Vector4<f64>,
    trajectory: &Trajectory,
    duration: f64,
) -> (RigidBody, Vec<Vector3<f64>>)
where
    C: DiscreteController<Input = ControllerInput>,
{
    let ts = 0.02;
    let substeps = 20;
    let mut sampled =
        Sampled::new(controller, body.measured(trajectory.at(0.0)), SampleClock { start: 0.0, period: ts }, false);
    let mut errors = Vec::new();
    let samples = (duration / ts).round() as usize;
    for k in 0..samples {
        let t = k as f64 * ts;
        let reference = trajectory.at(t);
        errors.push(body.x - reference.x);
        *sampled.input_mut() = body.measured(reference);
        let w = rotor_speed(sampled.output());
        for _ in 0..substeps {
            body.step(&w, ts / substeps as f64);
        }
        sampled.step(ts);
    }
    (body, errors)
}

fn hover_at(x: Vector3<f64>) -> Trajectory {
    Trajectory::Hover(crate::reference::Hover { position: x, yaw: 0.0 })
}

#[test]
fn geometric_controller_holds_hover() {
    let c = GeometricController::new(GeometricParameters::default());
    let (body, _) = fly(c, |o| o.rotor_speed_cmd, &hover_at(Vector3::zeros()), 10.0);
    assert!(body.x.norm() < 1e-9, "drifted to {}", body.x);
    assert!(body.omega.norm() < 1e-9);
}

#[test]
fn geometric_controller_settles_a_one_metre_step() {
    let c = GeometricController::new(GeometricParameters::default());
    let target = Vector3::new(1.0, 0.0, 0.0);
    let (body, errors) = fly(c, |o| o.rotor_speed_cmd, &hover_at(target), 6.0);
    // ωn = √12.6 = 3.55 rad/s, ζ = 5.6 / (2 ωn) = 0.79: overshoot ~2 %, settled well within 6 s.
    let overshoot = errors.iter().map(|e| e.x).fold(f64::NEG_INFINITY, f64::max);
    assert!(overshoot < 0.05, "overshoot {overshoot}");
    assert!((body.x - target).norm() < 1e-3, "ended at {}", body.x);
    // Accelerating at kx * 1 m = 12.6 m/s² tilts the thrust by 52° and saturates rotors for
    // a moment: the altitude dips by a few centimetres, no more.
    let dip = errors.iter().map(|e| e.z.abs()).fold(0.0, f64::max);
    assert!(dip < 0.1, "altitude dip {dip}");
}

/// Integral of |ex| summed over the axes (thesis IAES), rectangle rule at the sample period.
fn iaes(errors: &[Vector3<f64>], ts: f64) -> f64 {
    errors.iter().map(|e| e.abs().sum() * ts).sum()
}

#[test]
fn geometric_controller_tracks_the_flight_path_of_table_5_1() {
    let waypoints = crate::reference::Waypoints::table_5_1();
    let flights = [
        ("smooth", Trajectory::Smooth(crate::reference::SmoothTrajectory::new(&waypoints))),
        ("linear", Trajectory::Linear(crate::reference::LinearTrajectory::new(&waypoints, 2.0, 2.0))),
        ("filtered", Trajectory::Filtered(crate::reference::FilteredTrajectory::new(&waypoints))),
    ];
    for (name, trajectory) in flights {
        let c = GeometricController::new(GeometricParameters::default());
        let (_, errors) = fly(c, |o| o.rotor_speed_cmd, &trajectory, 30.0);
        let index = iaes(&errors, 0.02);
        let worst = errors.iter().map(|e| e.amax()).fold(0.0, f64::max);
        // The thesis' geometric controller on its sharper linear path: IAES 0.813 m s, MAE 0.14 m.
        assert!(index < 0.813, "{name}: IAES {index}");
        assert!(worst < 0.14, "{name}: MAE {worst}");
    }
}

#[test]
fn pid_cascade_settles_a_one_metre_step() {
    let c = PidCascade::new(CascadeParameters::default());
    let target = Vector3::new(1.0, 0.0, -1.0);
    let (body, errors) = fly(c, |o| o.rotor_speed_cmd, &hover_at(target), 25.0);
    assert!((body.x - target).norm() < 0.02, "ended at {}", body.x);
    // Never further than the initial √2 m from the target.
    assert!(errors.iter().all(|e| e.norm() <= 2f64.sqrt() + 1e-12));
}

#[test]
fn pid_cascade_tracks_table_5_1_worse_than_the_geometric_controller() {
    let waypoints = crate::reference::Waypoints::table_5_1();
    let trajectory = Trajectory::Linear(crate::reference::LinearTrajectory::new(&waypoints, 2.0, 2.0));
    let (_, pid) = fly(PidCascade::new(CascadeParameters::default()), |o| o.rotor_speed_cmd, &trajectory, 30.0);
    let (_, geometric) =
        fly(GeometricController::new(GeometricParameters::default()), |o| o.rotor_speed_cmd, &trajectory, 30.0);
    let (pid, geometric) = (iaes(&pid, 0.02), iaes(&geometric, 0.02));
    // The thesis' ordering (Table 5.2, ideal conditions): geometric 0.813 m s, PID 8.98 m s.
    assert!(geometric < pid, "geometric {geometric}, PID {pid}");
    assert!(pid < 8.9833, "PID {pid}");
}
