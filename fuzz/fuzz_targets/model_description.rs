//! Any text as a modelDescription.xml: an error or a description, never a panic, every array
//! size it accepts within the documented limits, and the same result when its lists are read
//! on two threads from the middle one of its elements on.
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadfmi_fmi_import::description::{ModelDescription, MAX_ELEMENTS_PER_VARIABLE};

fuzz_target!(|data: &[u8]| {
    let Ok(xml) = std::str::from_utf8(data) else { return };
    let parsed = ModelDescription::parse(xml);
    let elements: Vec<usize> = xml.match_indices('<').map(|(at, _)| at).collect();
    if let Some(&middle) = elements.get(elements.len() / 2) {
        let split = ModelDescription::parse_split_at(xml, middle);
        assert_eq!(
            ModelDescription::reading_text(&split),
            ModelDescription::reading_text(&parsed),
            "split at byte {middle}"
        );
    }
    if let Ok(md) = parsed {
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
