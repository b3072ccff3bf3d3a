//! Reads a CSV signal file as `CsvSignal::load` does and prints its size: a yardstick for the
//! reader (`cargo run -p quadfmi-master --example signal_parse -- FILE`).

use std::path::Path;

use quadfmi_master::signal::{CsvSignal, Interpolation};

fn main() {
    let path = std::env::args().nth(1).expect("a CSV signal file");
    let signal = CsvSignal::load("signal", Path::new(&path), None, Interpolation::Linear).expect("a signal");
    println!(
        "{} columns, value at 1 s: {}",
        quadfmi_fmi_import::Slave::description(&signal).variables.len(),
        signal.value(0, 1.0)
    );
}
