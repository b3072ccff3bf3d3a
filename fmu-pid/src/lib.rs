//! The PidController FMU: the QuadSim PID cascade of [`quadrotor::control::cascade`] on its
//! own sample grid ([`quadrotor::control::sampled`]), with the same inputs and vehicle-model
//! parameters as the GeometricController FMU (both from [`fmu_controller`]).
//!
//! This crate only holds the cascade's own variables and maps them onto the pure model.
#![deny(missing_docs)]

mod model;
mod table;

pub use model::{PidControllerFmu, PidSettings};
pub use table::{PidVar, Var};

fmi_export::export_fmu!(PidControllerFmu);
