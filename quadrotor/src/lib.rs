//! Pure quadrotor models: the plant, the controllers, the reference trajectories and the
//! benchmark metrics. No FMI, no FFI: everything here is plain Rust, unit-tested on its own,
//! and wrapped into FMUs by the `fmu-*` crates.
//!
//! Frames, rotor numbering and units are defined once, in [`vehicle`] and [`so3`].
#![deny(missing_docs)]

pub mod control;
pub mod metrics;
pub mod parameter;
pub mod plant;
pub mod reference;
pub mod simulation;
pub mod so3;
pub mod vehicle;

pub use parameter::InvalidParameter;
