//! Any text as a modelDescription.xml: an error or a description, never a panic, and every
//! array size it accepts within the documented limits.
#![no_main]

use libfuzzer_sys::fuzz_target;
use orchestrator::import::description::{ModelDescription, MAX_ELEMENTS_PER_VARIABLE};

fuzz_target!(|data: &[u8]| {
    let Ok(xml) = std::str::from_utf8(data) else { return };
    if let Ok(md) = ModelDescription::parse(xml) {
        for i in 0..md.variables.len() {
            if let Ok(n) = md.element_count(i) {
                assert!(n <= MAX_ELEMENTS_PER_VARIABLE);
            }
        }
        for (output, deps) in &md.outputs {
            assert!(*output < md.variables.len());
            assert!(deps.iter().flatten().all(|&d| d < md.variables.len()));
        }
    }
});
