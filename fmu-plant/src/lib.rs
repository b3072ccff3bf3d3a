//! The QuadrotorPlant FMU (FMI 2.0 and 3.0 co-simulation).
//!
//! This crate holds only the variable table ([`variables`]) and the mapping of those
//! variables onto the pure plant model [`quadfmi_quadrotor::plant::Plant`] ([`plant_fmu`]); the FMI
//! C API comes from `quadfmi_fmi_export::export_fmu!`. Physics, integrator, wind and sensor models
//! are documented in `quadfmi_quadrotor::plant`.
#![deny(missing_docs)]

pub mod plant_fmu;
pub mod variables;

pub use plant_fmu::PlantFmu;

quadfmi_fmi_export::export_fmu!(PlantFmu);

#[cfg(test)]
mod tests;
