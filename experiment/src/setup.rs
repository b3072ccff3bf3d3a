//! Where the scenarios and FMUs are, and loading a scenario with the FMUs of a chosen FMI
//! version from a chosen folder.
//!
//! The scenario files name their FMUs as `../dist/<Model>-fmi3.fmu`, so `quadfmi run` works on
//! them as they are. The experiment rewrites those paths (and only those, line for line, so
//! error line numbers stay right) to the FMU folder and FMI version asked for.

use std::path::{Path, PathBuf};

pub use quadfmi_fmi_import::FmiVersion;
use quadfmi_system::{shipped, System};

use crate::error::{ExperimentError, Result};
use crate::scenario::Scenario;

/// Where the experiment reads its inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    /// The folder with the scenario system files.
    pub scenarios: PathBuf,
    /// The folder with the packed FMUs.
    pub dist: PathBuf,
    /// Which FMUs to use.
    pub fmi: FmiVersion,
}

const PACK_HINT: &str = "run `make fmus` (cargo run --release -p quadfmi-fmu-package -- --out dist) first";

/// The first of `start` and its ancestors that has a `scenarios` folder.
fn root_with_scenarios(start: &Path) -> Option<PathBuf> {
    start.ancestors().find(|d| d.join("scenarios").is_dir()).map(Path::to_path_buf)
}

impl Setup {
    /// Finds the inputs: the given folders, else `scenarios/` and `dist/` in the current folder
    /// or its nearest ancestor that has `scenarios/`, else in the installation's data folder
    /// (`share/quadfmi`, see [`quadfmi_system::shipped`]), else in the workspace this crate was
    /// built from. Fails naming the folder that is missing.
    pub fn locate(scenarios: Option<PathBuf>, dist: Option<PathBuf>, fmi: FmiVersion) -> Result<Setup> {
        let has_scenarios = |r: &PathBuf| r.join("scenarios").is_dir();
        let root = std::env::current_dir()
            .ok()
            .and_then(|d| root_with_scenarios(&d))
            .or_else(|| shipped::installed_folder().filter(has_scenarios))
            .or_else(|| shipped::built_from_workspace().filter(has_scenarios))
            .unwrap_or_else(|| PathBuf::from("."));
        let scenarios = scenarios.unwrap_or_else(|| root.join("scenarios"));
        let dist = dist.unwrap_or_else(|| root.join("dist"));
        // The scenarios name their FMUs by this folder, and a system file's relative paths
        // are its own folder's: a folder given relative to here must reach them as here.
        let dist = std::path::absolute(&dist).unwrap_or(dist);
        if !scenarios.is_dir() {
            return Err(ExperimentError::Missing {
                what: "scenario folder",
                path: scenarios,
                hint: "run from the repository, or pass --scenarios",
            });
        }
        if !dist.is_dir() {
            return Err(ExperimentError::Missing { what: "FMU folder", path: dist, hint: PACK_HINT });
        }
        Ok(Setup { scenarios, dist, fmi })
    }

    /// The system file of a scenario.
    pub fn scenario_path(&self, scenario: &Scenario) -> PathBuf {
        self.scenarios.join(scenario.file_name())
    }

    /// Reads a scenario, points its FMUs at this setup's folder and version, checks that each
    /// FMU exists and loads the system.
    pub fn load(&self, scenario: &Scenario) -> Result<System> {
        self.load_named(scenario.name)
    }

    /// [`Setup::load`] for the system file `<name>.toml` of the scenarios folder.
    pub fn load_named(&self, name: &str) -> Result<System> {
        let path = self.scenarios.join(format!("{name}.toml"));
        if !path.is_file() {
            return Err(ExperimentError::Missing {
                what: "scenario",
                path,
                hint: "the scenarios folder must hold the system files of the report's runs",
            });
        }
        let text = std::fs::read_to_string(&path).map_err(|e| ExperimentError::io(&path, e))?;
        let (text, fmus) = retarget_fmus(&text, &self.dist, self.fmi);
        if let Some(missing) = fmus.into_iter().find(|f| !f.is_file()) {
            return Err(ExperimentError::Missing { what: "FMU", path: missing, hint: PACK_HINT });
        }
        System::parse(&path, text).map_err(|source| ExperimentError::Simulation { run: name.to_string(), source })
    }
}

/// Rewrites every `fmu = "…/<Model>-fmiN.fmu"` line to `fmu = '<dist>/<Model>-fmi<V>.fmu'`
/// (a TOML literal string, so any path needs no escaping). Returns the text and the FMU
/// paths it now names. Other lines, and FMU names without a version suffix, are kept.
pub fn retarget_fmus(text: &str, dist: &Path, fmi: FmiVersion) -> (String, Vec<PathBuf>) {
    let mut out = String::with_capacity(text.len());
    let mut fmus = Vec::new();
    for line in text.split_inclusive('\n') {
        match retarget_line(line, dist, fmi) {
            Some((new_line, fmu)) => {
                out.push_str(&new_line);
                fmus.push(fmu);
            }
            None => out.push_str(line),
        }
    }
    (out, fmus)
}

fn retarget_line(line: &str, dist: &Path, fmi: FmiVersion) -> Option<(String, PathBuf)> {
    let indent_len = line.len() - line.trim_start().len();
    let rest = line.trim_start().strip_prefix("fmu")?.trim_start().strip_prefix('=')?.trim_start();
    let quote = rest.chars().next().filter(|c| *c == '"' || *c == '\'')?;
    let body = &rest[1..];
    let end = body.find(quote)?;
    let (value, after) = (&body[..end], &body[end + 1..]);
    let file = value.rsplit(['/', '\\']).next()?;
    let model = file.strip_suffix("-fmi2.fmu").or_else(|| file.strip_suffix("-fmi3.fmu"))?;
    let fmu = dist.join(format!("{model}-fmi{}.fmu", fmi.major()));
    let shown = fmu.to_string_lossy();
    if shown.contains('\'') || shown.contains('\n') {
        return None;
    }
    Some((format!("{}fmu = '{}'{}", &line[..indent_len], shown, after), fmu))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_relative_fmu_folder_is_taken_from_the_working_folder() {
        // Tests run in the crate's folder, which holds src/.
        let setup =
            Setup::locate(Some(PathBuf::from("src")), Some(PathBuf::from("src")), FmiVersion::Fmi3).expect("folders");
        assert_eq!(setup.dist, std::env::current_dir().expect("cwd").join("src"));
        let (text, fmus) = retarget_fmus("fmu = \"../dist/Reference-fmi3.fmu\"\n", &setup.dist, FmiVersion::Fmi3);
        assert!(fmus[0].is_absolute() && text.contains(&*fmus[0].to_string_lossy()), "{text}");
    }

    #[test]
    fn fmu_lines_are_rewritten_in_place() {
        let text = "[instances.plant]\nfmu = \"../dist/QuadrotorPlant-fmi3.fmu\"   # the plant\nperiod = 0.001\n  fmu='x/Reference-fmi2.fmu'\nfmu = \"other.fmu\"\n";
        let (out, fmus) = retarget_fmus(text, Path::new("/opt/fmus"), FmiVersion::Fmi2);
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), 5);
        assert_eq!(lines[1], "fmu = '/opt/fmus/QuadrotorPlant-fmi2.fmu'   # the plant");
        assert_eq!(lines[3], "  fmu = '/opt/fmus/Reference-fmi2.fmu'");
        assert_eq!(lines[4], "fmu = \"other.fmu\"");
        assert_eq!(
            fmus,
            vec![PathBuf::from("/opt/fmus/QuadrotorPlant-fmi2.fmu"), PathBuf::from("/opt/fmus/Reference-fmi2.fmu")]
        );
        let (same, _) = retarget_fmus(text, Path::new("/opt/fmus"), FmiVersion::Fmi3);
        assert!(same.contains("'/opt/fmus/QuadrotorPlant-fmi3.fmu'"));
    }

    #[test]
    fn a_missing_fmu_folder_is_named() {
        let here = std::env::temp_dir();
        let err = Setup::locate(Some(here.clone()), Some(here.join("no-such-dist-folder")), FmiVersion::Fmi3)
            .expect_err("missing dist");
        let text = err.to_string();
        assert!(text.contains("no-such-dist-folder") && text.contains("make fmus"), "{text}");
    }

    #[test]
    fn a_missing_fmu_file_is_named() {
        let dir = std::env::temp_dir().join(format!("experiment-setup-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("scenarios")).expect("dir");
        std::fs::create_dir_all(dir.join("dist")).expect("dir");
        std::fs::write(
            dir.join("scenarios/pid_ideal.toml"),
            "[instances.plant]\nfmu = \"../dist/QuadrotorPlant-fmi3.fmu\"\n",
        )
        .expect("write");
        let setup =
            Setup::locate(Some(dir.join("scenarios")), Some(dir.join("dist")), FmiVersion::Fmi3).expect("setup");
        let err = setup.load(&crate::scenario::THESIS_RUNS[1]).err().expect("missing FMU");
        assert!(err.to_string().contains("QuadrotorPlant-fmi3.fmu"), "{err}");
        let err = setup.load(&crate::scenario::THESIS_RUNS[0]).err().expect("missing scenario");
        assert!(err.to_string().contains("geometric_ideal.toml"), "{err}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
