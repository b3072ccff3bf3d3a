//! An FMU is a value and instances come from it: one archive is unpacked once per process and
//! its library loaded once, however many instances use it; the folder goes with the last user.

use std::sync::Arc;

use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_fmi_import::{ErrorKind, Fmu, InstanceOptions};
use quadfmi_system::System;

use crate::util::{fmu, patched_fmu, system_file};

#[test]
fn one_archive_is_unpacked_once_while_it_is_used() {
    // A private copy, so that no other test holds the archive unpacked.
    let dir = TempDir::new("unpacked-once").expect("dir");
    let path = patched_fmu(&fmu("fmi2-reference/Dahlquist.fmu"), dir.path(), "Private", str::to_string);
    let first = Fmu::load(&path).expect("load");
    let second = Fmu::load(&path).expect("load again");
    assert!(Arc::ptr_eq(&first, &second), "a second load unpacks again");
    let folder = first.library_path().expect("library");
    let instance = first.instantiate("a", &InstanceOptions::default()).expect("instance");
    drop((first, second));
    assert!(folder.is_file(), "the folder went while an instance uses it");
    drop(instance);
    assert!(!folder.exists(), "the folder outlives its last user");
    let again = Fmu::load(&path).expect("load after the last user went");
    assert!(again.library_path().expect("library").is_file());
}

#[test]
fn instances_of_one_fmu_in_a_system_share_it() {
    let file = system_file(
        "[master]\nstop = 1.0\n\n[instances.a]\nfmu = \"{fmus}/fmi3-reference/Dahlquist.fmu\"\n\n[instances.b]\nfmu = \"{fmus}/fmi3-reference/Dahlquist.fmu\"\n",
    );
    let system = System::load(&file.path).expect("system");
    assert!(Arc::ptr_eq(&system.fmus()["a"], &system.fmus()["b"]));
}

#[test]
fn an_fmu_instantiable_once_per_process_refuses_a_second_instance() {
    let dir = TempDir::new("once-per-process").expect("dir");
    let once = patched_fmu(&fmu("fmi2-reference/Dahlquist.fmu"), dir.path(), "Once", |md| {
        md.replacen("<CoSimulation", "<CoSimulation canBeInstantiatedOnlyOncePerProcess=\"true\"", 1)
    });
    let fmu = Fmu::load(&once).expect("load");
    let options = InstanceOptions::default();
    let first = fmu.instantiate("first", &options).expect("first instance");
    let e = fmu.instantiate("second", &options).err().expect("a second instance while the first lives");
    assert_eq!(e.kind(), ErrorKind::Usage);
    let text = e.to_string();
    assert!(
        text.contains("canBeInstantiatedOnlyOncePerProcess") && text.contains("second") && text.contains("Once.fmu"),
        "{text}"
    );
    drop(first);
    fmu.instantiate("third", &options).expect("an instance once the first is gone");
}
