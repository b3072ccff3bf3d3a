//! The Reference FMU: the desired flat outputs (position and four derivatives, heading b1d
//! and two derivatives, yaw) of one of the trajectories of [`quadfmi_quadrotor::reference`], as
//! functions of the FMU's current time (no sample grid, no inputs).
//!
//! This crate only holds the variable table and maps variables onto the pure model.
#![deny(missing_docs)]

mod model;
mod table;

pub use model::ReferenceFmu;
pub use table::Var;

quadfmi_fmi_export::export_fmu!(ReferenceFmu);
