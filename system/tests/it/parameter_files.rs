//! An instance's `parameters`: SSV parameter files read into its start values before its start
//! table, which wins; a later file's value replaces an earlier one's.

use crate::util::quarter_truck;
use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_master::{MemoryObserver, Observer};
use quadfmi_system::{BuildOptions, System};

fn ssv(mass: f64, all: bool) -> String {
    let rest = if all {
        r#"<ssv:Parameter name="solverType"><ssv:String value="Euler"/></ssv:Parameter>
    <ssv:Parameter name="timeStep"><ssv:Real value="1e-5"/></ssv:Parameter>"#
    } else {
        ""
    };
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet version="1.0" name="chassis" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters>
    <ssv:Parameter name="mass"><ssv:Real value="{mass:?}"/></ssv:Parameter>
    {rest}
  </ssv:Parameters>
</ssv:ParameterSet>
"#
    )
}

/// Runs `system` from a folder that also holds the files `files` (name, text).
fn run(system: &str, files: &[(&str, String)]) -> quadfmi_fmi_import::Result<MemoryObserver> {
    let dir = TempDir::new("quadfmi-it").expect("temp dir");
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).expect("write ssv");
    }
    let path = dir.path().join("system.toml");
    std::fs::write(&path, system).expect("write system");
    let system = System::load(&path)?;
    let exec = system.instantiate(&BuildOptions::default())?;
    let mut memory = MemoryObserver::default();
    let mut observers: [&mut dyn Observer; 1] = [&mut memory];
    exec.run(&mut observers)?;
    Ok(memory)
}

fn chassis_position(m: &MemoryObserver) -> Vec<f64> {
    m.series("chassis.position").expect("recorded").to_vec()
}

#[test]
fn parameter_files_set_start_values_and_the_start_table_wins() {
    let inline = |mass: f64| {
        let start = format!("mass = {mass:?}, solverType = \"Euler\", timeStep = 1e-5");
        chassis_position(&run(&quarter_truck("", &start), &[]).expect("inline run"))
    };
    let (light, heavy) = (inline(300.0), inline(450.0));
    assert_ne!(light, heavy, "the mass shows in the motion");
    let files = [("a.ssv", ssv(500.0, true)), ("b.ssv", ssv(450.0, false))];
    // One file: all its values.
    let one = run(&quarter_truck("parameters = \"a.ssv\"", "mass = 300.0"), &files).expect("run");
    assert_eq!(chassis_position(&one), light);
    // Two files: the later one's mass replaces the earlier one's.
    let two = run(&quarter_truck("parameters = [\"a.ssv\", \"b.ssv\"]", ""), &files).expect("run");
    assert_eq!(chassis_position(&two), heavy);
    // The start table wins over both.
    let both = run(&quarter_truck("parameters = [\"a.ssv\", \"b.ssv\"]", "mass = 300.0"), &files).expect("run");
    assert_eq!(chassis_position(&both), light);
}

#[test]
fn start_values_show_the_files_under_the_start_table() {
    let dir = TempDir::new("quadfmi-it").expect("temp dir");
    std::fs::write(dir.path().join("a.ssv"), ssv(500.0, true)).expect("write ssv");
    let path = dir.path().join("system.toml");
    std::fs::write(&path, quarter_truck("parameters = \"a.ssv\"", "timeStep = 2e-5")).expect("write system");
    let system = System::load(&path).expect("load");
    let chassis = system.start_values("chassis").expect("an instance");
    assert_eq!(chassis.get("mass").and_then(toml::Value::as_float), Some(500.0));
    assert_eq!(chassis.get("solverType").and_then(toml::Value::as_str), Some("Euler"));
    assert_eq!(chassis.get("timeStep").and_then(toml::Value::as_float), Some(2e-5));
    assert_eq!(
        system.start_values("wheel").expect("an instance").get("mass").and_then(toml::Value::as_float),
        Some(40.0)
    );
    assert!(system.start_values("truck").is_none());
}

fn refusal(result: quadfmi_fmi_import::Result<MemoryObserver>) -> String {
    match result {
        Ok(_) => panic!("the system was expected to be refused"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_missing_or_bad_parameter_file_is_an_error_naming_it_and_the_line() {
    let e = refusal(run(&quarter_truck("parameters = \"missing.ssv\"", "mass = 300.0"), &[]));
    assert!(e.contains("system.toml:9") && e.contains("instance 'chassis'") && e.contains("missing.ssv"), "{e}");
    let bad = ssv(500.0, true).replace("value=\"500.0\"", "value=\"heavy\"");
    let e = refusal(run(&quarter_truck("parameters = \"a.ssv\"", ""), &[("a.ssv", bad)]));
    assert!(e.contains("a.ssv:4") && e.contains("\"heavy\" is not a valid Real"), "{e}");
    let e = refusal(run(&quarter_truck("parameters = 3", ""), &[]));
    assert!(e.contains("parameters must be a file or a list of files"), "{e}");
}
