//! `quadfmi export` on the command line: the archive it writes runs like the TOML it was written
//! from (the same CSV, byte for byte), for the quarter truck and for every Reference FMU system
//! that `orchestrator/tests/it/reference_fmus.rs` runs, and a CSV signal source is refused by name.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A folder removed when the test ends.
struct Dir(PathBuf);

impl Dir {
    fn new(name: &str) -> Dir {
        let dir = std::env::temp_dir().join(format!("quadfmi-export-test-{name}-{}", std::process::id()));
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

fn shared_fmu(relative: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/fmus").join(relative);
    assert!(p.is_file(), "third-party FMU missing: {}", p.display());
    p
}

fn truck_fmu(name: &str) -> PathBuf {
    shared_fmu(&format!("fmi2-quarter-truck/{name}"))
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

fn quadfmi(args: &[&Path]) -> std::process::Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_quadfmi"));
    for a in args {
        command.arg(a);
    }
    command.output().expect("quadfmi runs")
}

#[test]
fn an_exported_archive_runs_like_its_toml() {
    let dir = Dir::new("run");
    let system = dir.0.join("truck.toml");
    std::fs::write(&system, truck()).unwrap();
    let ssp = dir.0.join("truck.ssp");
    let out = quadfmi(&[Path::new("export"), &system, Path::new("-o"), &ssp, Path::new("--quiet")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let run = |input: &Path, csv: &str| {
        let csv = dir.0.join(csv);
        let out = quadfmi(&[Path::new("run"), input, Path::new("--output"), &csv, Path::new("--quiet")]);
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
    let out = quadfmi(&[Path::new("export"), &system, Path::new("-o"), &ssp]);
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("truck.toml:"), "{stderr}");
    assert!(stderr.contains("signal 'road': CSV signal sources cannot be written to SSP"), "{stderr}");
    assert!(!ssp.exists());
}

/// `quadfmi export` of `system` (written to `dir` as `name.toml`), then `quadfmi run` of the TOML
/// and of the archive; returns both CSVs.
fn toml_and_archive_csv(dir: &Dir, name: &str, system: &str) -> (String, String) {
    let toml = dir.0.join(format!("{name}.toml"));
    std::fs::write(&toml, system).unwrap();
    let ssp = dir.0.join(format!("{name}.ssp"));
    let out = quadfmi(&[Path::new("export"), &toml, Path::new("-o"), &ssp, Path::new("--quiet")]);
    assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
    let run = |input: &Path, csv: String| {
        let csv = dir.0.join(csv);
        let out = quadfmi(&[Path::new("run"), input, Path::new("--output"), &csv, Path::new("--quiet")]);
        assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(std::fs::read(csv).unwrap()).unwrap()
    };
    (run(&toml, format!("{name}-toml.csv")), run(&ssp, format!("{name}-ssp.csv")))
}

/// The last row of `csv` as (column, value) pairs.
fn last_row(csv: &str) -> Vec<(String, f64)> {
    let mut lines = csv.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(str::to_owned).collect();
    let last = lines.last().unwrap();
    header.into_iter().zip(last.split(',').map(|x| x.parse::<f64>().unwrap())).collect()
}

fn value(row: &[(String, f64)], column: &str) -> f64 {
    row.iter().find(|(c, _)| c == column).unwrap_or_else(|| panic!("no column {column} in {row:?}")).1
}

#[test]
fn the_reference_fmu_systems_run_from_their_archive_like_from_their_toml() {
    // The systems of orchestrator/tests/it/reference_fmus.rs, with the results fmpy 0.3.32 gives.
    let single = |fmu: &str, stop: f64| {
        format!("[master]\nstop = {stop}\n\n[instances.m]\nfmu = \"{}\"\n", shared_fmu(fmu).display())
    };
    let dir = Dir::new("reference");
    type Case<'a> = (&'a str, String, usize, &'a [(&'a str, f64)]);
    let cases: [Case; 5] = [
        ("dahlquist3", single("fmi3-reference/Dahlquist.fmu", 1.0), 11, &[("m.x", 0.3486784401)]),
        ("dahlquist2", single("fmi2-reference/Dahlquist.fmu", 1.0), 11, &[("m.x", 0.3486784401)]),
        (
            "bouncing_ball",
            single("fmi3-reference/BouncingBall.fmu", 1.0),
            1001,
            &[("m.h", 0.23664368699999475), ("m.v", -2.255319000000016)],
        ),
        (
            "van_der_pol",
            single("fmi3-reference/VanDerPol.fmu", 1.0),
            101,
            &[("m.x0", 1.509668337511498), ("m.x1", -0.7809002675117097)],
        ),
        // Steps of 0.2 s; the FMU asks to terminate at t = 9, when its counter reaches 10.
        ("stair", single("fmi3-reference/Stair.fmu", 10.0), 46, &[("time", 9.0), ("m.counter", 10.0)]),
    ];
    for (name, system, rows, last) in cases {
        let (toml, ssp) = toml_and_archive_csv(&dir, name, &system);
        assert_eq!(toml.lines().count(), 1 + rows, "{name}: rows");
        let row = last_row(&toml);
        for &(column, want) in last {
            assert_eq!(value(&row, column), want, "{name}: {column} at the end");
        }
        assert!(toml == ssp, "{name}: the archive's CSV differs from the TOML's");
    }
}

#[test]
fn the_quarter_truck_of_the_reference_tests_runs_from_its_archive_like_from_its_toml() {
    let system = format!(
        r#"connections = [
  ["chassis.velocity", "wheel.in_vel"],
  ["wheel.out_spring_damper_f", "chassis.force"],
]

[master]
stop = 0.5
base_step = 1e-4
algorithm = "jacobi"

[instances.chassis]
fmu = "{}"
period = 1e-4
start = {{ mass = 400.0, solverType = "Euler", timeStep = 1e-5 }}

[instances.wheel]
fmu = "{}"
period = 1e-4
start = {{ mass = 40.0, solverType = "Euler", timeStep = 1e-5 }}
"#,
        truck_fmu("Chassis.fmu").display(),
        truck_fmu("Wheel.fmu").display()
    );
    let dir = Dir::new("reference-truck");
    let (toml, ssp) = toml_and_archive_csv(&dir, "truck", &system);
    assert_eq!(toml.lines().count(), 1 + 5001);
    // The wheel starts below the ground (groundPos 0.1): the tyre pushes it up.
    assert!(value(&last_row(&toml), "wheel.position") != 0.0);
    assert!(toml == ssp, "the archive's CSV differs from the TOML's");
}
