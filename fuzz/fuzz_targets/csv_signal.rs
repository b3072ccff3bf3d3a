//! Any text as a CSV source: an error or a signal whose values at any time are finite.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
use quadfmi_fmi_import::Slave;
use quadfmi_master::signal::{CsvSignal, Interpolation};

fuzz_target!(|data: &[u8]| {
    let Some((&flags, rest)) = data.split_first() else { return };
    let Ok(text) = std::str::from_utf8(rest) else { return };
    let interpolation = if flags & 1 == 0 { Interpolation::Linear } else { Interpolation::Hold };
    let time_column = (flags & 2 != 0).then_some("time");
    if let Ok(signal) = CsvSignal::parse("s", Path::new("fuzzed.csv"), text, time_column, interpolation) {
        let columns = signal.description().variables.len();
        for c in 0..columns {
            for t in [-1e300, -1.0, 0.0, 0.5, 1.0, 2.5, 1e300] {
                assert!(signal.value(c, t).is_finite(), "column {c} at {t}");
            }
        }
    }
});
