//! Co-simulation systems: which FMUs, how they connect, what is recorded and how the master
//! steps them, in one model ([`System`]) read from a TOML system file or an SSP 1.0/2.0
//! system structure ([`ssp`]), written back as SSP, and built into executions of
//! `quadfmi-master`, in this process or watched from a supervising one (`quadfmi-isolation`).
//!
//! Every error names the file, the line and, for an SSD, the element.
#![deny(missing_docs)]

mod model;
pub mod shipped;
pub mod ssp;
pub mod system;

pub use model::{line_of, to_values};
pub use ssp::export::ExportSummary;
pub use ssp::{is_ssp, SspOptions};
pub use system::{BuildOptions, ExtraUnit, System};
