//! The project's own FMUs named without a path: `fmu = "quadfmi:QuadrotorPlant-fmi3.fmu"`.
//!
//! An installation keeps its data in one folder, `share/quadfmi/` beside the `bin/` folder of
//! the command (where a wheel's data lands, for a virtual environment, a user or a system
//! install alike), holding `dist/` (the FMUs) and `scenarios/` (the thesis' system files),
//! laid out as in the repository, so that the scenarios' `../dist/` paths hold there too.
//!
//! A `quadfmi:` name is looked up, in this order, in the folder `QUADFMI_FMUS` names, in the
//! installation's `dist/`, and in the `dist/` of the workspace this crate was built from.

use std::path::{Path, PathBuf};

/// The prefix of a shipped FMU's name in a system file.
pub const SCHEME: &str = "quadfmi:";

/// The environment variable naming a folder of shipped FMUs, searched first.
pub const FOLDER_VARIABLE: &str = "QUADFMI_FMUS";

/// The installation's data folder, `<prefix>/share/quadfmi`, found from the running program
/// (`<prefix>/bin/quadfmi`, or the Python of an environment the package is installed in), if
/// it exists.
pub fn installed_folder() -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    let folder = exe.parent()?.parent()?.join("share").join("quadfmi");
    folder.is_dir().then_some(folder)
}

/// The workspace this crate was built from, if it is still there.
pub fn built_from_workspace() -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent()?;
    root.join("Cargo.toml").is_file().then(|| root.to_path_buf())
}

/// The folders a `quadfmi:` name is looked up in, in order; only those that exist.
pub fn fmu_folders() -> Vec<PathBuf> {
    let named = std::env::var_os(FOLDER_VARIABLE).filter(|v| !v.is_empty()).map(PathBuf::from);
    let installed = installed_folder().map(|f| f.join("dist"));
    let workspace = built_from_workspace().map(|w| w.join("dist"));
    let mut folders: Vec<PathBuf> = Vec::new();
    for folder in [named, installed, workspace].into_iter().flatten() {
        if folder.is_dir() && !folders.contains(&folder) {
            folders.push(folder);
        }
    }
    folders
}

/// The file a `quadfmi:<file>` name stands for, or `None` if `name` is an ordinary path.
/// An error says which folders were searched.
pub fn resolve(name: &str) -> Option<Result<PathBuf, String>> {
    let file = name.strip_prefix(SCHEME)?;
    Some(resolve_in(file, &fmu_folders()))
}

fn resolve_in(file: &str, folders: &[PathBuf]) -> Result<PathBuf, String> {
    // A shipped FMU is a file name, never a path into or out of a folder.
    if file.is_empty() || file.contains(['/', '\\']) || file == "." || file == ".." {
        return Err(format!("'{SCHEME}{file}' must name an FMU file, such as {SCHEME}QuadrotorPlant-fmi3.fmu"));
    }
    if let Some(found) = folders.iter().map(|f| f.join(file)).find(|p| p.is_file()) {
        return Ok(found);
    }
    let searched = if folders.is_empty() {
        "no folder of shipped FMUs exists".to_string()
    } else {
        let list: Vec<String> = folders.iter().map(|f| f.display().to_string()).collect();
        format!("searched {}", list.join(", "))
    };
    Err(format!(
        "shipped FMU '{file}' not found ({searched}); set {FOLDER_VARIABLE} to a folder of FMUs, \
         install the quadfmi wheel, or pack them with `cargo run --release -p quadfmi-fmu-package`"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_ordinary_path_is_not_a_shipped_name() {
        assert!(resolve("../dist/QuadrotorPlant-fmi3.fmu").is_none());
        assert!(resolve("quadfmi-local.fmu").is_none());
    }

    #[test]
    fn a_shipped_name_is_found_in_the_first_folder_that_has_it() {
        let a = tempfile::tempdir().expect("dir");
        let b = tempfile::tempdir().expect("dir");
        std::fs::write(b.path().join("Plant-fmi3.fmu"), b"x").expect("write");
        std::fs::write(a.path().join("Other-fmi3.fmu"), b"x").expect("write");
        let folders = [a.path().to_path_buf(), b.path().to_path_buf()];
        assert_eq!(resolve_in("Plant-fmi3.fmu", &folders), Ok(b.path().join("Plant-fmi3.fmu")));
        assert_eq!(resolve_in("Other-fmi3.fmu", &folders), Ok(a.path().join("Other-fmi3.fmu")));
    }

    #[test]
    fn a_missing_name_says_where_it_was_looked_for() {
        let a = tempfile::tempdir().expect("dir");
        let err = resolve_in("Plant-fmi3.fmu", &[a.path().to_path_buf()]).expect_err("missing");
        assert!(err.contains("Plant-fmi3.fmu") && err.contains(&a.path().display().to_string()), "{err}");
        assert!(err.contains(FOLDER_VARIABLE), "{err}");
        let none = resolve_in("Plant-fmi3.fmu", &[]).expect_err("missing");
        assert!(none.contains("no folder of shipped FMUs"), "{none}");
    }

    #[test]
    fn a_shipped_name_cannot_reach_outside_its_folder() {
        let a = tempfile::tempdir().expect("dir");
        for bad in ["", "..", "../etc/passwd", "sub/Plant.fmu", "a\\b.fmu"] {
            let err = resolve_in(bad, &[a.path().to_path_buf()]).expect_err(bad);
            assert!(err.contains("must name an FMU file"), "{bad}: {err}");
        }
    }
}
