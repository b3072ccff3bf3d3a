//! Any text as a system file, placed in tests/systems/ so that the seeds reach the packed FMUs
//! in dist/: an error or a system that builds an execution, never a panic.
#![no_main]

use std::path::PathBuf;

use libfuzzer_sys::fuzz_target;
use quadfmi_system::{BuildOptions, System};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/systems/fuzzed.toml");
    if let Ok(system) = System::parse(&path, text.to_string()) {
        let _ = system.instantiate(&BuildOptions::default());
    }
});
