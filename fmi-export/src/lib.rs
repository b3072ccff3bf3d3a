//! The FMI export layer: every FMU of the project is a [`Model`] exposed through this crate.
//!
//! A model crate implements [`Model`] (variable table, getters/setters, initialisation and
//! `do_step`, all in plain Rust) and invokes [`export_fmu!`] once; the layer provides the
//! complete FMI 2.0 and FMI 3.0 co-simulation C API from the same shared library, and
//! [`description`] generates both modelDescription.xml files from the same table.
//!
//! Layout, after the Modelica Reference FMUs: one version-neutral core ([`instance`]: model,
//! state machine, time, logger, status handling) under thin per-version C-ABI files
//! ([`fmi2`], [`fmi3`]); the legal call order is data ([`state`]); value references are
//! derived from the table ([`value_refs`]) and resolved once per list ([`resolved`]); FMU
//! state is a clone of the core ([`fmu_state`]).
#![deny(missing_docs)]

pub mod block;
pub mod c_args;
pub mod description;
mod export;
pub mod failure;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
pub mod instance;
pub mod logger;
pub mod model;
mod registry;
pub mod resolved;
pub mod resource;
pub mod rules;
pub mod state;
pub mod units;
pub mod value_refs;
pub mod variable;

pub use block::BlockLayout;
pub use model::{Elements, InstanceContext, Model, ModelError, ModelInfo, ModelResult, Provenance};
pub use variable::{Causality, Initial, VarType, Variability, Variable};
