//! Sensors: the true position, velocity, attitude and body rates plus uniform noise, sampled
//! and held.
//!
//! Noise is uniform in [−a, a] per channel (the thesis' SR test: a = 0.005 on roll, pitch,
//! yaw, rates, position and velocity). Attitude noise is added to roll/pitch/yaw and the
//! measured rotation matrix is rebuilt from the noisy angles, as the thesis does.
//!
//! Sampling: samples are due at t0 + k·period. After each internal step the plant offers the
//! new state; a sample is taken when a due instant has been reached (within 1e-9 of a period,
//! so accumulated rounding of the step times does not skip one), and the values are held
//! until the next. When the internal step does not divide the period, a sample is taken at
//! the first step end at or after its instant. Period 0 samples after every internal step.
//! One sample draws twelve numbers (x, v, rpy, Ω in that order) from the sensor stream even
//! for zero amplitudes, so one channel's noise does not depend on the others' amplitudes.
//! A sample keeps the true state and the drawn noise; the angles and the rotation matrix of
//! the measurement are worked out when it is read, which is far less often than the plant
//! steps (same numbers, without two trigonometric conversions per internal step).

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::params::SensorParams;
use super::rigid_body::BodyState;
use super::rng::Rng;
use crate::so3;

/// One held sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Measurement {
    /// Measured position, m.
    pub x: Vector3<f64>,
    /// Measured velocity, m/s.
    pub v: Vector3<f64>,
    /// Measured roll, pitch, yaw, rad.
    pub rpy: Vector3<f64>,
    /// Rotation matrix of the measured angles.
    pub r: Matrix3<f64>,
    /// Measured body rates, rad/s.
    pub omega: Vector3<f64>,
}

/// Sample-and-hold sensors with their own random stream.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sensors {
    params: SensorParams,
    start_time: f64,
    /// When the next sample is due, in periods since the start: its index less the
    /// tolerance (kept as a float so the per-step test is a single comparison).
    next_due: f64,
    rng: Rng,
    held: Sample,
}

/// A sample as taken: the true state and the noise drawn for it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Sample {
    truth: BodyState,
    /// Noise on x, v, rpy and Ω.
    noise: [Vector3<f64>; 4],
}

impl Sample {
    /// The measurement: truth plus noise, the rotation rebuilt from the noisy angles.
    fn measurement(&self) -> Measurement {
        let [nx, nv, nrpy, nomega] = &self.noise;
        let s = &self.truth;
        let rpy = so3::euler_zyx(&s.rotation()) + nrpy;
        Measurement { x: s.x + nx, v: s.v + nv, rpy, r: so3::from_euler_zyx(&rpy), omega: s.omega + nomega }
    }
}

/// Tolerance, in periods, for deciding that a sample instant has been reached.
const DUE_TOLERANCE: f64 = 1e-9;

fn noise(rng: &mut Rng, amplitude: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(
        rng.uniform_symmetric(amplitude.x),
        rng.uniform_symmetric(amplitude.y),
        rng.uniform_symmetric(amplitude.z),
    )
}

fn sample(params: &SensorParams, rng: &mut Rng, s: &BodyState) -> Sample {
    let x = noise(rng, &params.noise_x);
    let v = noise(rng, &params.noise_v);
    let rpy = noise(rng, &params.noise_rpy);
    let omega = noise(rng, &params.noise_omega);
    Sample { truth: *s, noise: [x, v, rpy, omega] }
}

impl Sensors {
    /// Draws the noise of the samples from now on from `rng`.
    pub fn reseed(&mut self, rng: Rng) {
        self.rng = rng;
    }

    /// Sensors that take their first sample of `state` at `start_time`.
    pub fn new(params: &SensorParams, mut rng: Rng, start_time: f64, state: &BodyState) -> Sensors {
        let held = sample(params, &mut rng, state);
        Sensors { params: params.clone(), start_time, next_due: 1.0 - DUE_TOLERANCE, rng, held }
    }

    /// Offers the state reached at time `t`; samples it if a sample is due.
    pub fn update(&mut self, t: f64, state: &BodyState) {
        if self.params.period > 0.0 {
            let periods = (t - self.start_time) / self.params.period;
            if periods < self.next_due {
                return;
            }
            self.next_due = (periods + DUE_TOLERANCE).floor() + 1.0 - DUE_TOLERANCE;
        }
        self.held = sample(&self.params, &mut self.rng, state);
    }

    /// The held sample.
    pub fn measurement(&self) -> Measurement {
        self.held.measurement()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::rigid_body::quaternion_from_rpy;

    fn state(t: f64) -> BodyState {
        BodyState {
            x: Vector3::new(t, 2.0 * t, -t),
            v: Vector3::new(1.0, 2.0, -1.0),
            q: quaternion_from_rpy(&Vector3::new(0.1 * t, -0.05 * t, 0.2 * t)),
            omega: Vector3::new(0.1, -0.05, 0.2),
        }
    }

    fn params(a: f64, period: f64) -> SensorParams {
        SensorParams {
            noise_x: Vector3::repeat(a),
            noise_v: Vector3::repeat(2.0 * a),
            noise_rpy: Vector3::repeat(a),
            noise_omega: Vector3::repeat(3.0 * a),
            period,
        }
    }

    #[test]
    fn noise_is_bounded_by_the_amplitude_and_fills_it() {
        let p = params(0.005, 0.0);
        let mut s = Sensors::new(&p, Rng::new(3, 2), 0.0, &state(0.0));
        let mut largest = 0.0f64;
        for k in 1..5000 {
            let t = k as f64 * 1e-3;
            let truth = state(t);
            s.update(t, &truth);
            let m = s.measurement();
            let rpy = so3::euler_zyx(&truth.rotation());
            let e = [
                (m.x - truth.x) / 0.005,
                (m.v - truth.v) / 0.01,
                (m.rpy - rpy) / 0.005,
                (m.omega - truth.omega) / 0.015,
            ];
            for ei in e {
                largest = largest.max(ei.amax());
                assert!(ei.amax() <= 1.0 + 1e-9, "noise beyond its amplitude: {ei}");
            }
            // R_meas is the rotation of the noisy angles.
            assert!((m.r - so3::from_euler_zyx(&m.rpy)).norm() < 1e-15);
        }
        // 60000 draws: the largest is within 1e-3 of the bound with overwhelming probability.
        assert!(largest > 0.999);
    }

    #[test]
    fn samples_are_held_between_instants() {
        let p = params(0.01, 0.02);
        let mut s = Sensors::new(&p, Rng::new(1, 2), 0.0, &state(0.0));
        let mut changes = Vec::new();
        let mut previous = s.measurement();
        for k in 1..=100 {
            // Steps of 1 ms accumulated in floating point, as the plant does.
            let t = k as f64 * 1e-3;
            s.update(t, &state(t));
            if s.measurement() != previous {
                changes.push(k);
                previous = s.measurement();
            }
        }
        // New samples at 20, 40, 60, 80, 100 ms, none in between.
        assert_eq!(changes, vec![20, 40, 60, 80, 100]);
    }

    #[test]
    fn same_seed_is_bit_identical_and_another_seed_differs() {
        let run = |seed| {
            let p = params(0.005, 0.0);
            let mut s = Sensors::new(&p, Rng::new(seed, 2), 0.0, &state(0.0));
            let mut out = Vec::new();
            for k in 1..100 {
                s.update(k as f64 * 1e-3, &state(k as f64 * 1e-3));
                out.push(s.measurement().x.x.to_bits());
            }
            out
        };
        assert_eq!(run(11), run(11));
        assert_ne!(run(11), run(12));
    }

    #[test]
    fn zero_amplitude_measures_the_truth() {
        let p = params(0.0, 0.02);
        let truth = state(0.3);
        let s = Sensors::new(&p, Rng::new(1, 2), 0.0, &truth);
        assert_eq!(s.measurement().x, truth.x);
        assert_eq!(s.measurement().omega, truth.omega);
    }
}
