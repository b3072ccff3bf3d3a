//! FMUs named `quadfmi:<file>` in a system file, found in the folder `QUADFMI_FMUS` names (as
//! an installation's `share/quadfmi/dist` would be), and `quadfmi fmus`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn reference_fmu(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/fmus/fmi3-reference").join(name);
    assert!(p.is_file(), "third-party FMU missing: {}", p.display());
    p
}

fn quadfmi(folder: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quadfmi"))
        .args(args)
        .env("QUADFMI_FMUS", folder)
        .current_dir(folder.parent().expect("parent"))
        .output()
        .expect("quadfmi runs")
}

/// A folder of "shipped" FMUs holding a copy of the Reference FMUs' BouncingBall, and a
/// system naming it once by path and once as a shipped FMU.
fn setup() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("dir");
    let fmus = dir.path().join("fmus");
    std::fs::create_dir(&fmus).expect("fmus");
    std::fs::copy(reference_fmu("BouncingBall.fmu"), fmus.join("BouncingBall-fmi3.fmu")).expect("copy");
    let system = |fmu: &str| format!("[master]\nstop = 1.0\n\n[instances.ball]\nfmu = \"{fmu}\"\nperiod = 0.01\n");
    std::fs::write(dir.path().join("by_path.toml"), system(&reference_fmu("BouncingBall.fmu").display().to_string()))
        .expect("write");
    std::fs::write(dir.path().join("shipped.toml"), system("quadfmi:BouncingBall-fmi3.fmu")).expect("write");
    (dir, fmus)
}

#[test]
fn a_shipped_name_runs_the_fmu_of_the_folder() {
    let (dir, fmus) = setup();
    for (system, csv) in [("by_path.toml", "by_path.csv"), ("shipped.toml", "shipped.csv")] {
        let out = quadfmi(&fmus, &["run", system, "--output", csv, "--quiet"]);
        assert!(out.status.success(), "{system}: {}", String::from_utf8_lossy(&out.stderr));
    }
    let by_path = std::fs::read(dir.path().join("by_path.csv")).expect("csv");
    assert_eq!(by_path.iter().filter(|b| **b == b'\n').count(), 102, "a header and 101 rows: 1 s at 10 ms");
    assert_eq!(by_path, std::fs::read(dir.path().join("shipped.csv")).expect("csv"));
}

#[test]
fn a_missing_shipped_fmu_names_the_file_the_line_and_the_folder() {
    let (dir, fmus) = setup();
    std::fs::write(
        dir.path().join("missing.toml"),
        "[master]\nstop = 1.0\n\n[instances.x]\nfmu = \"quadfmi:Nope.fmu\"\n",
    )
    .expect("write");
    let out = quadfmi(&fmus, &["run", "missing.toml"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(err.contains("missing.toml:5: instance 'x'"), "{err}");
    assert!(err.contains("'Nope.fmu' not found") && err.contains(&fmus.display().to_string()), "{err}");
    std::fs::write(dir.path().join("escape.toml"), "[instances.x]\nfmu = \"quadfmi:../by_path.toml\"\n")
        .expect("write");
    let err = String::from_utf8_lossy(&quadfmi(&fmus, &["run", "escape.toml"]).stderr).to_string();
    assert!(err.contains("must name an FMU file"), "{err}");
}

#[test]
fn the_fmus_command_lists_and_copies_the_folder() {
    let (dir, fmus) = setup();
    let out = quadfmi(&fmus, &["fmus"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(String::from_utf8_lossy(&out.stdout), format!("{}\n  BouncingBall-fmi3.fmu\n", fmus.display()));
    let out = quadfmi(&fmus, &["fmus", "--out", "copies"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let copied = std::fs::read(dir.path().join("copies/BouncingBall-fmi3.fmu")).expect("copied");
    assert_eq!(copied, std::fs::read(fmus.join("BouncingBall-fmi3.fmu")).expect("fmu"));
    // Copying a folder onto itself is refused before anything is written.
    let out = quadfmi(&fmus, &["fmus", "--out", "fmus"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("is the folder of the shipped FMUs"));
}
