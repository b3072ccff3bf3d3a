//! Builds the misbehaving FMI 2.0 FMU of this folder, for the tests of the crates that run it
//! (each includes this file with `#[path]`; its manifest folder must sit in the repository root).

use std::path::{Path, PathBuf};
use std::process::Command;

/// Compiles `misbehaving.c` and packs it with `modelDescription.xml` into `dir/misbehaving.fmu`.
pub fn misbehaving_fmu(dir: &Path) -> PathBuf {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fmus/misbehaving");
    let library = dir.join("misbehaving.so");
    let status = Command::new("cc")
        .args(["-shared", "-fPIC", "-O1", "-o"])
        .arg(&library)
        .arg(source.join("misbehaving.c"))
        .status()
        .expect("a C compiler (cc)");
    assert!(status.success(), "cc failed");
    let fmu = dir.join("misbehaving.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    std::io::copy(&mut std::fs::File::open(source.join("modelDescription.xml")).unwrap(), &mut zip).unwrap();
    zip.start_file("binaries/linux64/misbehaving.so", options).unwrap();
    std::io::copy(&mut std::fs::File::open(&library).unwrap(), &mut zip).unwrap();
    zip.finish().unwrap();
    fmu
}
