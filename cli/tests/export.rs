//! `quadfmi export` on the command line: the archive it writes runs like the TOML it was written
//! from (the same CSV, byte for byte), for the quarter truck and for every Reference FMU system
//! that `system/tests/it/reference_fmus.rs` runs, and a CSV signal source is refused by name.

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

/// Runs `input` into the CSV `csv` of `dir` and returns its bytes; the run must succeed.
fn run_to_csv(dir: &Dir, input: &Path, csv: &str) -> Vec<u8> {
    let csv = dir.0.join(csv);
    let out = quadfmi(&[Path::new("run"), input, Path::new("--output"), &csv, Path::new("--quiet")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    std::fs::read(csv).unwrap()
}

#[test]
fn an_exported_archive_runs_like_its_toml() {
    let dir = Dir::new("run");
    let system = dir.0.join("truck.toml");
    std::fs::write(&system, truck()).unwrap();
    let ssp = dir.0.join("truck.ssp");
    let out = quadfmi(&[Path::new("export"), &system, Path::new("-o"), &ssp, Path::new("--quiet")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let run = |input: &Path, csv: &str| run_to_csv(&dir, input, csv);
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
    // The systems of system/tests/it/reference_fmus.rs, with the results fmpy 0.3.32 gives.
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

#[test]
fn an_ssp_folder_an_ssd_and_an_archive_given_by_relative_paths_run_alike() {
    let dir = Dir::new("relative");
    let system = dir.0.join("truck.toml");
    std::fs::write(&system, truck()).unwrap();
    let out = quadfmi(&[Path::new("export"), &system, Path::new("-o"), &dir.0.join("truck.ssp"), Path::new("--quiet")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let unpacked = dir.0.join("unpacked");
    let archive = std::fs::File::open(dir.0.join("truck.ssp")).unwrap();
    zip::ZipArchive::new(archive).unwrap().extract(&unpacked).unwrap();
    std::fs::create_dir_all(dir.0.join("tmp")).unwrap();
    // Each input relative to the working folder (and, for the archive, a relative TMPDIR).
    let run = |input: &str, csv: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_quadfmi"))
            .current_dir(&dir.0)
            .env("TMPDIR", "tmp")
            .args(["run", input, "--output", csv, "--quiet"])
            .output()
            .expect("quadfmi runs");
        assert!(out.status.success(), "{input}: {}", String::from_utf8_lossy(&out.stderr));
        std::fs::read(dir.0.join(csv)).unwrap()
    };
    let archive = run("truck.ssp", "archive.csv");
    assert_eq!(String::from_utf8_lossy(&archive).lines().count(), 202);
    assert!(archive == run("unpacked", "folder.csv"), "the folder's CSV differs");
    assert!(archive == run("unpacked/SystemStructure.ssd", "ssd.csv"), "the SSD's CSV differs");
    let out = quadfmi(&[Path::new("run"), &dir.0.join("missing.ssp")]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && stderr.contains("SSP not found"), "{stderr}");
}

#[test]
fn an_output_that_is_an_input_a_folder_or_a_device_is_refused_before_anything_is_written() {
    let dir = Dir::new("outputs");
    let system = dir.0.join("truck.toml");
    let text = truck().replace(&truck_fmu("Chassis.fmu").display().to_string(), "Chassis.fmu");
    std::fs::write(&system, &text).unwrap();
    std::fs::copy(truck_fmu("Chassis.fmu"), dir.0.join("Chassis.fmu")).unwrap();
    let chassis = std::fs::read(dir.0.join("Chassis.fmu")).unwrap();
    std::fs::create_dir_all(dir.0.join("folder/inside")).unwrap();
    let ssp = dir.0.join("truck.ssp");
    let out = quadfmi(&[Path::new("export"), &system, Path::new("-o"), &ssp, Path::new("--quiet")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let archive = std::fs::read(&ssp).unwrap();
    let cases: [(&Path, &Path, &str); 6] = [
        (&system, &system, "an input of the system"),
        (&system, &dir.0.join("Chassis.fmu"), "an input of the system"),
        (&system, &dir.0.join("./Chassis.fmu"), "an input of the system"),
        (&ssp, &ssp, "an input of the system"),
        (&system, &dir.0.join("folder"), "it is a folder"),
        (&system, Path::new("/dev/null"), "not a regular file"),
    ];
    for (input, output, expected) in cases {
        let out = quadfmi(&[Path::new("export"), input, Path::new("-o"), output]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{}", output.display());
        assert!(stderr.contains(expected), "{}: {stderr}", output.display());
    }
    // Nothing was touched, and no partial file is left beside the outputs.
    assert_eq!(std::fs::read_to_string(&system).unwrap(), text);
    assert_eq!(std::fs::read(dir.0.join("Chassis.fmu")).unwrap(), chassis);
    assert_eq!(std::fs::read(&ssp).unwrap(), archive);
    assert!(dir.0.join("folder/inside").is_dir());
    assert!(Path::new("/dev/null").exists());
    let names: Vec<String> =
        std::fs::read_dir(&dir.0).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert!(names.iter().all(|n| !n.contains("partial")), "{names:?}");
}

#[test]
fn an_archive_of_any_name_runs_and_a_results_file_that_cannot_be_written_is_named_incomplete() {
    let dir = Dir::new("failed");
    let system = dir.0.join("truck.toml");
    std::fs::copy(truck_fmu("Chassis.fmu"), dir.0.join("Chassis.fmu")).unwrap();
    std::fs::write(&system, truck().replace(&truck_fmu("Chassis.fmu").display().to_string(), "Chassis.fmu")).unwrap();
    // An archive named .zip reads back as SSP by its content.
    let zip = dir.0.join("truck.zip");
    let out = quadfmi(&[Path::new("export"), &system, Path::new("-o"), &zip, Path::new("--quiet")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let run = |input: &Path, csv: &str| run_to_csv(&dir, input, csv);
    assert!(run(&system, "toml.csv") == run(&zip, "zip.csv"), "the .zip archive runs differently");
    // A results file that cannot be written is not said to hold the rows handed to it.
    let full =
        quadfmi(&[Path::new("run"), &system, Path::new("--in-process"), Path::new("--output"), Path::new("/dev/full")]);
    let stderr = String::from_utf8_lossy(&full.stderr);
    assert!(!full.status.success(), "{stderr}");
    assert!(stderr.contains("is incomplete (writing it failed)") && !stderr.contains("rows, up to"), "{stderr}");
    let full = quadfmi(&[Path::new("run"), &system, Path::new("--output"), Path::new("/dev/full")]);
    let stderr = String::from_utf8_lossy(&full.stderr);
    assert!(!full.status.success(), "{stderr}");
    assert!(!stderr.contains("rows, up to"), "{stderr}");
}
