//! The GeometricController FMU: the geometric SE(3) tracking controller of
//! [`quadfmi_quadrotor::control::geometric`] on its own sample grid ([`quadfmi_quadrotor::control::sampled`]).
//!
//! This crate only holds the controller's own variables and maps them onto the pure model;
//! the variables and FMU behaviour both controllers share come from [`quadfmi_fmu_controller`]. The
//! outputs feed through directly from the inputs at a sample instant (declared in
//! ModelStructure), and are held between samples.
#![deny(missing_docs)]

mod model;
mod table;

pub use model::{GeometricControllerFmu, GeometricSettings};
pub use table::{GeometricVar, Var};

quadfmi_fmi_export::export_fmu!(GeometricControllerFmu);
