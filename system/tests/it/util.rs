//! Helpers shared by the integration tests: where the third-party FMUs are, temporary system
//! files, running a system into memory.

use std::path::{Path, PathBuf};

use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_fmi_import::Result;
use quadfmi_master::{MemoryObserver, Observer, RunSummary};
use quadfmi_system::{BuildOptions, System};

/// `../shared/fmus/` relative to the repository root.
pub fn shared_fmus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join("..").join("shared").join("fmus")
}

/// A shared FMU by its path below `shared/fmus/`.
pub fn fmu(relative: &str) -> PathBuf {
    let p = shared_fmus().join(relative);
    assert!(p.is_file(), "third-party FMU missing: {}", p.display());
    p
}

/// The OSP quarter truck as a TOML system (jacobi, 0.05 s), with `chassis_lines` (a
/// `parameters` line, say) and the start table `chassis_start` for the chassis.
pub fn quarter_truck(chassis_lines: &str, chassis_start: &str) -> String {
    format!(
        r#"connections = [["chassis.velocity", "wheel.in_vel"], ["wheel.out_spring_damper_f", "chassis.force"]]
[master]
stop = 0.05
base_step = 1e-4
algorithm = "jacobi"
[instances.chassis]
fmu = "{chassis}"
period = 1e-4
{chassis_lines}
start = {{ {chassis_start} }}
[instances.wheel]
fmu = "{wheel}"
period = 2e-4
start = {{ mass = 40.0, solverType = "Euler", timeStep = 1e-5 }}
"#,
        chassis = fmu("fmi2-quarter-truck/Chassis.fmu").display(),
        wheel = fmu("fmi2-quarter-truck/Wheel.fmu").display(),
    )
}

/// A temporary folder holding a system file with `text` (`{fmus}` is replaced by the path of
/// the shared FMUs).
pub struct SystemFile {
    #[allow(dead_code)] // Kept alive: dropping it removes the folder.
    pub dir: TempDir,
    pub path: PathBuf,
}

pub fn system_file(text: &str) -> SystemFile {
    let dir = TempDir::new("quadfmi-it").expect("temp dir");
    let path = dir.path().join("system.toml");
    let text = text.replace("{fmus}", &shared_fmus().to_string_lossy());
    std::fs::write(&path, text).expect("write system");
    SystemFile { dir, path }
}

/// Loads and runs a system, keeping every recorded row.
pub fn run_system(text: &str) -> Result<(MemoryObserver, RunSummary)> {
    let file = system_file(text);
    let system = System::load(&file.path)?;
    let exec = system.instantiate(&BuildOptions::default())?;
    let mut memory = MemoryObserver::default();
    let summary = {
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        exec.run(&mut observers)?
    };
    Ok((memory, summary))
}

/// The error of loading (or building and running) a system.
pub fn system_error(text: &str) -> quadfmi_fmi_import::Error {
    match run_system(text) {
        Ok(_) => panic!("system was expected to fail:\n{text}"),
        Err(e) => e,
    }
}

/// Copies the FMU at `src` to `dir/<name>.fmu`, passing its modelDescription.xml through `patch`.
pub fn patched_fmu(src: &Path, dir: &Path, name: &str, patch: impl Fn(&str) -> String) -> PathBuf {
    use std::io::{Read, Write};
    let out_path = dir.join(format!("{name}.fmu"));
    let mut input = zip::ZipArchive::new(std::fs::File::open(src).expect("open")).expect("zip");
    let mut out = zip::ZipWriter::new(std::fs::File::create(&out_path).expect("create"));
    for i in 0..input.len() {
        let mut entry = input.by_index(i).expect("entry");
        let entry_name = entry.name().expect("name").to_string();
        if entry.is_dir() {
            continue;
        }
        let mut data = Vec::new();
        entry.read_to_end(&mut data).expect("read");
        if entry_name == "modelDescription.xml" {
            data = patch(&String::from_utf8(data).expect("utf8")).into_bytes();
        }
        out.start_file(entry_name, zip::write::SimpleFileOptions::default()).expect("start");
        out.write_all(&data).expect("write");
    }
    out.finish().expect("finish");
    out_path
}
