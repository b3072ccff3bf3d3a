//! The library behind the `cosim` binary: the benchmarked flights, shared by `cosim bench` and
//! `cargo bench -p cosim`, and the command-line spelling of the FMI version.
#![deny(missing_docs)]

pub mod fleet_bench;
pub mod flight_bench;
pub mod fmi_version;
