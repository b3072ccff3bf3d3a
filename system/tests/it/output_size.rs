//! The size of a run's results is known when it is built (rows × columns, about 20 bytes a
//! value), and a run asking for more than 10^12 rows is refused with the numbers.

use quadfmi_fmi_import::ErrorKind;
use quadfmi_master::OutputSize;
use quadfmi_system::{BuildOptions, System};

use crate::util::{system_error, system_file};

const DAHLQUIST: &str =
    "[master]\nstop = 2.0\nbase_step = 1e-3\nRECORD\n\n[instances.d]\nfmu = \"{fmus}/fmi3-reference/Dahlquist.fmu\"\n";

fn size_of(master_line: &str) -> OutputSize {
    let file = system_file(&DAHLQUIST.replace("RECORD", master_line));
    let system = System::load(&file.path).expect("load");
    system.instantiate(&BuildOptions::default()).expect("build").output_size()
}

#[test]
fn the_output_size_counts_rows_and_columns() {
    // Every base step from 0 to 2 s: 2001 rows of time and Dahlquist's one output `x`.
    let every_step = size_of("");
    assert_eq!(every_step, OutputSize { rows: 2001, columns: 2 });
    assert_eq!(every_step.bytes(), 2001 * 2 * 20);
    // Every 0.3 s: 0, 0.3, ..., 1.8 and the stop at 2 s.
    assert_eq!(size_of("record_interval = 0.3"), OutputSize { rows: 8, columns: 2 });
}

#[test]
fn a_run_of_more_than_a_trillion_rows_is_refused_with_the_numbers() {
    let text = DAHLQUIST
        .replace("stop = 2.0\nbase_step = 1e-3\nRECORD", "stop = 1e9\nbase_step = 1e-9\nrecord_interval = 1e-9");
    let e = system_error(&text);
    assert_eq!(e.kind(), ErrorKind::Config, "{e}");
    let message = e.to_string();
    assert!(message.contains("system.toml:1:"), "{message}");
    assert!(message.contains("would record 1000000000000000001 rows"), "{message}");
    assert!(message.contains("limit of 1000000000000"), "{message}");
}
