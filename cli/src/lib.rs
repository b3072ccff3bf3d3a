//! The library behind the `quadfmi` binary: the benchmarked flights, shared by `quadfmi bench` and
//! `cargo bench -p quadfmi`, and the command-line spelling of the FMI version.
#![deny(missing_docs)]

pub mod fleet_bench;
pub mod flight_bench;
pub mod fmi_version;
