//! Controllers: the geometric SE(3) tracking controller of Lee, Leok and McClamroch 2010 in
//! the thesis' form, and the QuadSim cascaded PID of the thesis' comparison, both run on a
//! sample grid with the semantics of [`sampled`].
//!
//! Both read the same inputs ([`ControllerInput`]: the measured state and the full reference)
//! and end in the same allocation ([`allocation`]) from thrust and torque to rotor speeds.

// Parameter checks are written `!(x > 0.0)` on purpose: the negation also refuses NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod allocation;
pub mod attitude_command;
pub mod attitude_error;
pub mod cascade;
pub mod command_filter;
pub mod flat_thrusts;
pub mod geometric;
pub mod pid;
pub mod position_limits;
pub mod rate_difference;
pub mod recovery_shaping;
pub mod sampled;
pub mod signals;

#[cfg(test)]
mod closed_loop_tests;

use crate::parameter::InvalidParameter;
use crate::reference::FlatOutput;
use crate::vehicle::Vehicle;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

pub use allocation::{allocate, Allocation};
pub use cascade::{CascadeOutput, CascadeParameters, PidCascade};
pub use flat_thrusts::flat_thrusts;
pub use geometric::{GeometricController, GeometricOutput, GeometricParameters};
pub use sampled::{DiscreteController, SampleClock, Sampled};
pub use signals::{InputSignal, VehicleParameter};

/// What a controller reads at a sample: the measured state and the reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerInput {
    /// Measured position, m (inertial, z down).
    pub x: Vector3<f64>,
    /// Measured inertial velocity, m/s.
    pub v: Vector3<f64>,
    /// Measured attitude (body to inertial).
    pub r: Matrix3<f64>,
    /// Measured body angular velocity, rad/s.
    pub omega: Vector3<f64>,
    /// The desired flat outputs.
    pub reference: FlatOutput,
}

impl Default for ControllerInput {
    /// At rest at the origin, level, asked to stay there.
    fn default() -> Self {
        ControllerInput {
            x: Vector3::zeros(),
            v: Vector3::zeros(),
            r: Matrix3::identity(),
            omega: Vector3::zeros(),
            reference: FlatOutput::default(),
        }
    }
}

/// Checks a controller's vehicle model: positive mass, arm and rotor coefficients, a
/// symmetric positive-definite inertia, and 0 <= w_min < w_max.
pub fn validate_vehicle(v: &Vehicle) -> Result<(), InvalidParameter> {
    let positive = |name: &'static str, x: f64| {
        if x > 0.0 {
            Ok(())
        } else {
            Err(InvalidParameter::new(name, x, "must be > 0"))
        }
    };
    positive("m", v.mass)?;
    positive("d", v.arm)?;
    positive("cT", v.c_t)?;
    positive("cQ", v.c_q)?;
    if !(v.gravity >= 0.0) {
        return Err(InvalidParameter::new("g", v.gravity, "must be >= 0"));
    }
    let j = &v.inertia;
    let symmetric = (j - j.transpose()).amax() <= 1e-12 * j.amax();
    if !symmetric || j.cholesky().is_none() {
        return Err(InvalidParameter::new("J", format!("{:?}", j.as_slice()), "must be symmetric positive definite"));
    }
    if !(v.w_min >= 0.0) {
        return Err(InvalidParameter::new("w_min", v.w_min, "must be >= 0"));
    }
    if !(v.w_max > v.w_min) {
        return Err(InvalidParameter::new("w_max", v.w_max, "must be > w_min"));
    }
    Ok(())
}
