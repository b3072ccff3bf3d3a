//! A system written as an SSP archive runs exactly like the system it was written from: the
//! archive, and the same archive unpacked into a folder, give the same CSV byte for byte.

use std::path::Path;

use crate::util::{fmu, system_file};
use quadfmi_fmi_import::extract::{extract, DEFAULT_SIZE_LIMIT};
use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_master::{CsvRecorder, Observer};
use quadfmi_system::{BuildOptions, System};

/// The quarter truck with start values, a record list, a record interval and a period from
/// the base step; `algorithm` is written to [master] if given. The wheel's force goes back to
/// the chassis with jacobi only: with the default algorithm, that would be an algebraic loop.
fn truck(algorithm: Option<&str>) -> String {
    let feedback = if algorithm == Some("jacobi") { "" } else { "# " };
    let algorithm = algorithm.map(|a| format!("algorithm = \"{a}\"\n")).unwrap_or_default();
    format!(
        r#"connections = [["chassis.velocity", "wheel.in_vel"]]
record = ["chassis.velocity", "chassis.position", "wheel.out_spring_damper_f", "wheel.position"]

{feedback}[[connection]]
{feedback}from = "wheel.out_spring_damper_f"
{feedback}to = "chassis.force"

[master]
stop = 0.05
base_step = 1e-4
record_interval = 2e-4
{algorithm}
[instances.chassis]
fmu = "{chassis}"
start = {{ mass = 400.0, solverType = "Euler", timeStep = 1e-5 }}

[instances.wheel]
fmu = "{wheel}"
period = 2e-4
start = {{ mass = 40, solverType = "Euler", timeStep = 1e-5 }}
"#,
        chassis = fmu("fmi2-quarter-truck/Chassis.fmu").display(),
        wheel = fmu("fmi2-quarter-truck/Wheel.fmu").display(),
    )
}

/// Runs `system` into a CSV file and returns its bytes.
fn csv(system: &System, dir: &Path, name: &str) -> Vec<u8> {
    let path = dir.join(name);
    let exec = system.instantiate(&BuildOptions::default()).expect("build");
    {
        let mut recorder = CsvRecorder::create(&path).expect("csv");
        let mut observers: [&mut dyn Observer; 1] = [&mut recorder];
        exec.run(&mut observers).expect("run");
    }
    std::fs::read(&path).expect("read csv")
}

#[test]
fn an_exported_archive_and_its_unpacked_folder_run_like_the_toml() {
    for algorithm in [None, Some("jacobi")] {
        let file = system_file(&truck(algorithm));
        let out = TempDir::new("quadfmi-it").expect("temp dir");
        let system = System::load(&file.path).expect("toml");
        let toml = csv(&system, out.path(), "toml.csv");
        let ssp = out.path().join("truck.ssp");
        let summary = system.export_ssp(&ssp).expect("export");
        assert_eq!(
            summary.entries,
            [
                "SystemStructure.ssd",
                "resources/Chassis.fmu",
                "resources/Wheel.fmu",
                "resources/chassis.ssv",
                "resources/wheel.ssv"
            ]
        );
        let connections = if algorithm.is_some() { 2 } else { 1 };
        assert_eq!((summary.connections, summary.start_values), (connections, 6));

        let from_ssp = csv(&System::load(&ssp).expect("ssp"), out.path(), "ssp.csv");
        let rows = String::from_utf8(toml.clone()).expect("utf8").lines().count();
        assert_eq!(rows, 1 + 251, "header and one row per record interval");
        assert!(toml == from_ssp, "{algorithm:?}: the archive's CSV differs from the TOML's");

        let unpacked = extract(&ssp, DEFAULT_SIZE_LIMIT).expect("unpack");
        let ssd = std::fs::read_to_string(unpacked.path().join("SystemStructure.ssd")).expect("ssd");
        assert!(ssd.contains(r#"<osp:StepSizeHint value="0.0001"/>"#), "{ssd}");
        assert!(ssd.contains(r#"<osp:FixedStepAlgorithm baseStepSize="0.0001"/>"#), "{ssd}");
        // The truck's FMUs declare no units.
        let tight = ssd.split('\n').map(str::trim).collect::<String>();
        assert!(tight.contains(r#"<ssd:Connector name="velocity" kind="output"><ssc:Real/>"#), "{ssd}");
        assert_eq!(ssd.contains(r#"algorithm="default""#), algorithm.is_none(), "{ssd}");
        let wheel = std::fs::read_to_string(unpacked.path().join("resources/wheel.ssv")).expect("ssv");
        let tight = wheel.split('\n').map(str::trim).collect::<String>();
        assert!(tight.contains(r#"<ssv:Parameter name="mass"><ssv:Real value="40.0"/>"#), "{wheel}");
        let from_folder = csv(&System::load(unpacked.path()).expect("folder"), out.path(), "folder.csv");
        assert!(toml == from_folder, "{algorithm:?}: the unpacked folder's CSV differs from the TOML's");
    }
}

#[test]
fn csv_signal_sources_are_refused_by_name() {
    let dir = TempDir::new("quadfmi-it").expect("temp dir");
    std::fs::write(dir.path().join("road.csv"), "time,height\n0,0\n1,0.1\n").expect("csv");
    let text = truck(Some("jacobi")) + "\n[signals.road]\nfile = \"road.csv\"\n";
    let path = dir.path().join("system.toml");
    std::fs::write(&path, &text).expect("toml");
    let system = System::load(&path).expect("toml");
    let ssp = dir.path().join("out.ssp");
    let e = system.export_ssp(&ssp).expect_err("refused");
    assert!(e.to_string().contains("signal 'road': CSV signal sources cannot be written to SSP"), "{e}");
    let line = text.lines().position(|l| l.starts_with("[signals.road]")).expect("line") + 1;
    assert_eq!(e.line(), Some(line));
    assert!(!ssp.exists());
}

#[test]
fn a_connection_with_a_factor_and_an_offset_is_exported_as_a_linear_transformation() {
    let text = truck(Some("jacobi")).replacen(
        "to = \"chassis.force\"\n",
        "to = \"chassis.force\"\nfactor = 0.5\noffset = -1.25\n",
        1,
    );
    let file = system_file(&text);
    let out = TempDir::new("quadfmi-it").expect("temp dir");
    let system = System::load(&file.path).expect("toml");
    let toml = csv(&system, out.path(), "toml.csv");
    let plain = csv(&System::load(&system_file(&truck(Some("jacobi"))).path).expect("toml"), out.path(), "plain.csv");
    assert!(toml != plain, "the transform should change the run");
    let ssp = out.path().join("truck.ssp");
    system.export_ssp(&ssp).expect("export");
    let unpacked = extract(&ssp, DEFAULT_SIZE_LIMIT).expect("unpack");
    let ssd = std::fs::read_to_string(unpacked.path().join("SystemStructure.ssd")).expect("ssd");
    assert!(ssd.contains(r#"<ssc:LinearTransformation factor="0.5" offset="-1.25"/>"#), "{ssd}");
    assert_eq!(ssd.matches("LinearTransformation").count(), 1, "{ssd}");
    let from_ssp = csv(&System::load(&ssp).expect("ssp"), out.path(), "ssp.csv");
    assert!(toml == from_ssp, "the archive's CSV differs from the TOML's");
}

#[test]
fn a_failed_export_leaves_what_was_at_the_output_and_no_partial_file() {
    let dir = TempDir::new("quadfmi-it").expect("temp dir");
    let fmu_copy = dir.path().join("Chassis.fmu");
    std::fs::copy(fmu("fmi2-quarter-truck/Chassis.fmu"), &fmu_copy).expect("copy");
    let toml =
        format!("[master]\nstop = 0.01\nbase_step = 1e-3\n[instances.chassis]\nfmu = \"{}\"\n", fmu_copy.display());
    let path = dir.path().join("one.toml");
    std::fs::write(&path, toml).expect("write");
    let system = System::load(&path).expect("load");
    let out = dir.path().join("kept.ssp");
    std::fs::write(&out, "what was here").expect("write");
    // The FMU goes after loading: the export fails while writing the archive.
    std::fs::remove_file(&fmu_copy).expect("remove");
    let e = system.export_ssp(&out).expect_err("the export fails");
    assert!(e.to_string().contains("Chassis.fmu"), "{e}");
    assert_eq!(std::fs::read_to_string(&out).expect("read"), "what was here");
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .expect("list")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.contains("partial")), "{names:?}");
    // Exporting afresh replaces it whole.
    std::fs::copy(fmu("fmi2-quarter-truck/Chassis.fmu"), &fmu_copy).expect("copy");
    system.export_ssp(&out).expect("export");
    assert!(System::load(&out).is_ok());
}
