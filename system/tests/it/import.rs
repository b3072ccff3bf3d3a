//! Import errors: missing FMU, corrupt zip, escaping archive entries, size limit.

use std::io::Write;

use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_fmi_import::{ErrorKind, Fmu};

use crate::util::{fmu, system_error};

#[test]
fn every_shared_fmu_unpacks_and_describes_itself() {
    for (path, version, outputs) in [
        ("fmi2-reference/Dahlquist.fmu", "2.0", 1),
        ("fmi2-quarter-truck/Chassis.fmu", "2.0", 3),
        ("fmi2-quarter-truck/Wheel.fmu", "2.0", 5),
        ("fmi3-reference/BouncingBall.fmu", "3.0", 2),
        ("fmi3-reference/Dahlquist.fmu", "3.0", 1),
        ("fmi3-reference/Stair.fmu", "3.0", 1),
        ("fmi3-reference/VanDerPol.fmu", "3.0", 2),
    ] {
        let f = Fmu::load(&fmu(path)).expect(path);
        let md = f.description();
        assert_eq!(md.fmi_version.to_string(), version, "{path}");
        assert_eq!(md.outputs.len(), outputs, "{path}");
        assert!(f.library_path().expect(path).is_file(), "{path}");
    }
}

#[test]
fn missing_fmu_names_the_file_and_line() {
    let e = system_error("[master]\nstop = 1.0\n\n[instances.m]\nfmu = \"nowhere/Missing.fmu\"\n");
    let text = e.to_string();
    assert!(text.contains("system.toml:5"), "{text}");
    assert!(text.contains("Missing.fmu"), "{text}");
    assert!(text.contains("not found"), "{text}");
}

#[test]
fn corrupt_zip_is_refused() {
    let dir = TempDir::new("corrupt").expect("dir");
    let path = dir.path().join("Corrupt.fmu");
    std::fs::write(&path, b"PK\x03\x04 this is not really a zip archive").expect("write");
    let e = Fmu::load(&path).expect_err("corrupt");
    assert_eq!(e.kind(), ErrorKind::Archive);
    assert!(e.to_string().contains("not a valid zip"), "{e}");
}

fn zip_with(entries: &[(&str, &[u8])]) -> (TempDir, std::path::PathBuf) {
    let dir = TempDir::new("evil").expect("dir");
    let path = dir.path().join("inner").join("Evil.fmu");
    std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
    let file = std::fs::File::create(&path).expect("create");
    let mut zip = zip::ZipWriter::new(file);
    let options: zip::write::SimpleFileOptions = zip::write::SimpleFileOptions::default();
    for (name, data) in entries {
        zip.start_file(*name, options).expect("entry");
        zip.write_all(data).expect("data");
    }
    zip.finish().expect("finish");
    (dir, path)
}

#[test]
fn entries_leaving_the_folder_are_refused_and_nothing_is_written_outside() {
    let (dir, path) =
        zip_with(&[("modelDescription.xml", b"<x/>"), ("../evil", b"gotcha"), ("../../evil2", b"gotcha")]);
    let e = Fmu::load(&path).expect_err("evil");
    assert_eq!(e.kind(), ErrorKind::Archive);
    assert!(e.to_string().contains("../evil"), "{e}");
    // `../evil` relative to any extraction folder under the temp dir, or to the archive.
    assert!(!std::env::temp_dir().join("evil").exists());
    assert!(!dir.path().join("evil").exists());
    assert!(!dir.path().join("inner").join("evil").exists());
}

#[test]
fn absolute_entries_are_refused() {
    let (_dir, path) = zip_with(&[("/tmp/quadfmi-absolute-entry", b"x")]);
    assert!(Fmu::load(&path).is_err());
    assert!(!std::path::Path::new("/tmp/quadfmi-absolute-entry").exists());
}

#[test]
fn archives_over_the_size_limit_are_refused() {
    let big = vec![0u8; 10_000];
    let (_dir, path) = zip_with(&[("modelDescription.xml", &big)]);
    let e = Fmu::load_with_limit(&path, 1000).expect_err("too big");
    assert!(e.to_string().contains("exceeds the limit"), "{e}");
}

fn description_named(model: &str) -> String {
    format!(
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{model}" guid="g"><ModelVariables>
        <ScalarVariable name="y" valueReference="1" causality="output"><Real/></ScalarVariable>
        </ModelVariables></fmiModelDescription>"#
    )
}

#[test]
fn a_description_read_without_unpacking_is_the_one_unpacking_reads() {
    let (first, last) = (description_named("First"), description_named("Last"));
    // Of two entries of one path the last is unpacked over the first.
    let (_dir, path) =
        zip_with(&[("./modelDescription.xml", first.as_bytes()), ("modelDescription.xml", last.as_bytes())]);
    let read = Fmu::read_description(&path).expect("read");
    assert_eq!(read.model_name, "Last");
    assert_eq!(Fmu::load(&path).expect("load").description().model_name, read.model_name);
    assert_eq!(read.variable("y").map(|(i, _)| i), Some(0));
    // No description, or one over the size limit, is an error as when unpacking.
    let (_dir, path) = zip_with(&[("a.txt", b"x")]);
    let e = Fmu::read_description(&path).expect_err("none");
    assert!(e.to_string().contains("no readable modelDescription.xml"), "{e}");
    let e = Fmu::load(&path).expect_err("none");
    assert!(e.to_string().contains("no readable modelDescription.xml"), "{e}");
}

#[test]
fn temporary_folders_are_removed_on_error() {
    let before = count_fmu_dirs();
    let (_dir, path) = zip_with(&[("a.txt", b"x"), ("../evil", b"x")]);
    for _ in 0..3 {
        assert!(Fmu::load(&path).is_err());
    }
    // Other tests may unpack concurrently; ours must not leave three behind.
    assert!(count_fmu_dirs() < before + 3);
}

fn count_fmu_dirs() -> usize {
    std::fs::read_dir(std::env::temp_dir())
        .map(|d| {
            d.filter_map(|e| e.ok())
                .filter(|e| {
                    e.file_name().to_string_lossy().starts_with(&format!("quadfmi-fmu-{}-", std::process::id()))
                })
                .count()
        })
        .unwrap_or(0)
}

#[test]
fn fmu_state_save_and_restore_repeats_a_step_exactly() {
    for path in ["fmi3-reference/BouncingBall.fmu", "fmi2-reference/Dahlquist.fmu"] {
        let f = Fmu::load(&fmu(path)).expect(path);
        let mut s = f.instantiate("m", &quadfmi_fmi_import::InstanceOptions::default()).expect("instantiate");
        s.enter_initialization(0.0, Some(1.0), None).expect("enter");
        s.exit_initialization().expect("exit");
        let vr = [1u32];
        let h = if path.contains("Ball") { 1e-3 } else { 0.1 };
        s.do_step(0.0, h).expect("step");
        let state = s.save_state().expect("save");
        let mut first = [0.0];
        s.do_step(h, h).expect("step");
        s.get_f64(&vr, &mut first).expect("get");
        s.restore_state(state).expect("restore");
        let mut second = [0.0];
        s.do_step(h, h).expect("step again");
        s.get_f64(&vr, &mut second).expect("get");
        assert_eq!(first, second, "{path}");
        s.release_state(state).expect("release");
        assert!(s.restore_state(state).is_err(), "{path}: a released state cannot be restored");
        s.terminate().expect("terminate");
    }
}
