//! What the controller FMUs share: the variables every controller has (its vehicle model,
//! sampling, the measured state and reference inputs, the rotor speed commands) and the
//! [`quadfmi_fmi_export::Model`] for a [`quadfmi_quadrotor::control::Sampled`] law, [`SampledControllerFmu`].
//!
//! A controller FMU crate implements [`ControllerSpec`] for its own settings: its variable
//! ids, its part of the table ([`table::OwnVariables`]), how its settings become a law, and
//! access to its own parameters and outputs. This crate exports no C symbols, so both
//! controller FMU crates can depend on it.
#![deny(missing_docs)]

mod fmu;
mod info;
mod spec;
pub mod table;
mod var;

pub use fmu::SampledControllerFmu;
pub use info::controller_info;
pub use spec::{refused, ControllerSpec};
pub use var::ControllerVar;
