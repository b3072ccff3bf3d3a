//! Any bytes as an FMU archive: an error or an unpacked FMU within a small size limit, never a
//! panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_fmi_import::Fmu;

fuzz_target!(|data: &[u8]| {
    let dir = TempDir::new("fuzz-archive").expect("temp dir");
    let path = dir.path().join("fuzzed.fmu");
    std::fs::write(&path, data).expect("write");
    if let Ok(fmu) = Fmu::load_with_limit(&path, 1 << 20) {
        let _ = fmu.library_path();
    }
});
