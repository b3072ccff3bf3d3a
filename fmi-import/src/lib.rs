//! Importing FMI 2.0 and 3.0 co-simulation FMUs, and the one unit interface a master steps.
//!
//! - [`description`]: the model-description model (variables, types, units, dependencies)
//!   and its reader, lenient towards what real exporters write and strict where a value
//!   would be wrong;
//! - [`fmu`]: an [`Fmu`] is a value, unpacked safely once per process ([`extract`]), its
//!   shared library loaded once (thin `libloading` bindings, C ABI types from
//!   `quadfmi-fmi-types`); instances come from it;
//! - [`slave`]: the object-safe [`Slave`] trait its instances implement, whatever the FMI
//!   version (signal sources, test mocks and Python units implement it too);
//! - [`variables`]: naming variables and their elements as a system file does, and typed values;
//! - [`error`], [`log`], [`time`]: the errors every layer above shares, FMU log messages, and
//!   the master's tick clock that [`Slave::do_steps`] steps by.
#![deny(missing_docs)]
#![deny(clippy::undocumented_unsafe_blocks)]

pub mod description;
mod early_return;
pub mod error;
pub mod extract;
mod fmi2;
mod fmi2_api;
mod fmi3;
mod fmi3_api;
pub mod fmu;
mod huge_pages;
mod instantiate;
mod library;
pub mod log;
mod mapped_file;
mod name_index;
pub mod slave;
pub mod temp_dir;
pub mod time;
pub mod variables;

pub use error::{Error, ErrorKind, Result};
pub use fmu::{Fmu, InstanceOptions};
pub use quadfmi_fmi_types::FmiVersion;
pub use slave::{Slave, StateId, StepOutcome};
