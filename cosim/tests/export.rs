//! `cosim export` on the command line: the archive it writes runs like the TOML it was written
//! from (the same CSV, byte for byte), and a CSV signal source is refused by name.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A folder removed when the test ends.
struct Dir(PathBuf);

impl Dir {
    fn new(name: &str) -> Dir {
        let dir = std::env::temp_dir().join(format!("cosim-export-test-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Dir(dir)
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn truck_fmu(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/fmus/fmi2-quarter-truck").join(name);
    assert!(p.is_file(), "third-party FMU missing: {}", p.display());
    p
}

fn truck() -> String {
    format!(
        r#"connections = [["chassis.velocity", "wheel.in_vel"], ["wheel.out_spring_damper_f", "chassis.force"]]
record = ["chassis.position", "wheel.position"]

[master]
stop = 0.02
base_step = 1e-4
algorithm = "jacobi"

[instances.chassis]
fmu = "{}"
start = {{ mass = 400.0 }}

[instances.wheel]
fmu = "{}"
period = 2e-4
"#,
        truck_fmu("Chassis.fmu").display(),
        truck_fmu("Wheel.fmu").display()
    )
}

fn cosim(args: &[&Path]) -> std::process::Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_cosim"));
    for a in args {
        command.arg(a);
    }
    command.output().expect("cosim runs")
}

#[test]
fn an_exported_archive_runs_like_its_toml() {
    let dir = Dir::new("run");
    let system = dir.0.join("truck.toml");
    std::fs::write(&system, truck()).unwrap();
    let ssp = dir.0.join("truck.ssp");
    let out = cosim(&[Path::new("export"), &system, Path::new("-o"), &ssp, Path::new("--quiet")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let run = |input: &Path, csv: &str| {
        let csv = dir.0.join(csv);
        let out = cosim(&[Path::new("run"), input, Path::new("--output"), &csv, Path::new("--quiet")]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        std::fs::read(csv).unwrap()
    };
    let toml = run(&system, "toml.csv");
    assert_eq!(String::from_utf8_lossy(&toml).lines().count(), 202);
    assert!(toml == run(&ssp, "ssp.csv"), "the archive's CSV differs from the TOML's");
}

#[test]
fn a_csv_signal_source_is_refused_by_name() {
    let dir = Dir::new("signal");
    std::fs::write(dir.0.join("road.csv"), "time,height\n0,0\n1,0.1\n").unwrap();
    let system = dir.0.join("truck.toml");
    std::fs::write(&system, truck() + "\n[signals.road]\nfile = \"road.csv\"\n").unwrap();
    let ssp = dir.0.join("truck.ssp");
    let out = cosim(&[Path::new("export"), &system, Path::new("-o"), &ssp]);
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("truck.toml:"), "{stderr}");
    assert!(stderr.contains("signal 'road': CSV signal sources cannot be written to SSP"), "{stderr}");
    assert!(!ssp.exists());
}
