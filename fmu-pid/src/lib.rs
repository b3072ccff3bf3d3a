//! The PidController FMU: the QuadSim PID cascade of [`quadfmi_quadrotor::control::cascade`] on its
//! own sample grid ([`quadfmi_quadrotor::control::sampled`]), with the same inputs and vehicle-model
//! parameters as the GeometricController FMU (both from [`quadfmi_fmu_controller`]).
//!
//! This crate only holds the cascade's own variables and maps them onto the pure model.
#![deny(missing_docs)]

mod model;
mod table;

pub use model::{PidControllerFmu, PidSettings};
pub use table::{PidVar, Var};

quadfmi_fmi_export::export_fmu!(PidControllerFmu);
