//! What the rotors at one set of speeds put on the body: total thrust, the mixer torque and
//! the rotors' angular momentum behind the gyroscopic torque (see the plant's module docs).
//!
//! None of it depends on the body state, only on the speeds, and an RK4 step sees at most
//! three speed sets (start, middle, end; one with ideal motors). So a load is worked out
//! once per speed set and each stage only applies it.

use nalgebra::{Matrix4, Vector3, Vector4};

use crate::vehicle::SPIN;

/// The rotors' load at one set of speeds, with the state-independent torques added.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorLoad {
    /// Total thrust Σ T_i along −b3, N.
    pub thrust: f64,
    /// Mixer torque plus the constant torques, body axes, N m.
    pub torque: Vector3<f64>,
    /// Rotor angular momentum along b3, Jr Σ s_i ω_i, N m s (0 without rotor inertia).
    pub momentum: f64,
}

impl RotorLoad {
    /// The load of speeds `w` (rad/s) through `mixer`, with thrust coefficient `c_t`, rotor
    /// inertia `j_r`, and the constant torques `torque_dist` and `torque_ext` added.
    pub fn new(
        mixer: &Matrix4<f64>,
        c_t: f64,
        j_r: f64,
        w: &Vector4<f64>,
        torque_dist: &Vector3<f64>,
        torque_ext: &Vector3<f64>,
    ) -> RotorLoad {
        let thrusts = w.component_mul(w) * c_t;
        let ft = mixer * thrusts;
        let momentum = if j_r > 0.0 { j_r * (0..4).map(|i| SPIN[i] * w[i]).sum::<f64>() } else { 0.0 };
        RotorLoad { thrust: ft[0], torque: Vector3::new(ft[1], ft[2], ft[3]) + torque_dist + torque_ext, momentum }
    }

    /// The torque on a body turning at `omega`: the load's torque plus the gyroscopic
    /// torque −h (Ω × e3) of the rotor momentum h.
    pub fn torque(&self, omega: &Vector3<f64>) -> Vector3<f64> {
        // Without rotor momentum there is nothing to add (the common case: Jr = 0).
        if self.momentum == 0.0 {
            return self.torque;
        }
        // Ω × e3 = (Ω_y, −Ω_x, 0)
        self.torque - self.momentum * Vector3::new(omega.y, -omega.x, 0.0)
    }

    /// The gyroscopic torque alone, −h (Ω × e3).
    pub fn gyroscopic(&self, omega: &Vector3<f64>) -> Vector3<f64> {
        -self.momentum * Vector3::new(omega.y, -omega.x, 0.0)
    }
}
