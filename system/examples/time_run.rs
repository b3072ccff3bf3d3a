//! Runs a system file through the library, rows into memory, and prints the wall time of
//! each run (instantiation included), one per line in seconds: the Rust side of the Python
//! package's benchmark (`python/bench.py`), and the shortest complete use of the API.
//!
//!     cargo run --release -p quadfmi-system --example time_run -- tests/systems/closed_loop.toml 20

use std::path::PathBuf;
use std::time::Instant;

use quadfmi_master::{MemoryObserver, Observer};
use quadfmi_system::BuildOptions;
use quadfmi_system::System;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = PathBuf::from(args.next().ok_or("usage: time_run SYSTEM.toml [RUNS]")?);
    let runs: usize = args.next().map_or(Ok(10), |n| n.parse())?;
    let system = System::load(&path)?;
    for _ in 0..runs {
        let started = Instant::now();
        let execution = system.instantiate(&BuildOptions::default())?;
        let mut memory = MemoryObserver::default();
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        execution.run(&mut observers)?;
        println!("{}", started.elapsed().as_secs_f64());
    }
    Ok(())
}
