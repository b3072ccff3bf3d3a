//! What the study tests share: a scratch folder, the third-party FMUs, the misbehaving FMU,
//! and this test binary as a study's worker process.
// Each test binary uses a part of it.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A scratch folder, removed when dropped.
pub struct Scratch(pub PathBuf);

impl Scratch {
    pub fn new(name: &str) -> Scratch {
        let dir = std::env::temp_dir().join(format!("study-test-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }

    /// Writes `text` into `name` in the folder; returns its path.
    pub fn write(&self, name: &str, text: &str) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A third-party FMU below `../shared/fmus/` of the repository.
pub fn shared_fmu(relative: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/fmus").join(relative);
    assert!(p.is_file(), "third-party FMU missing: {}", p.display());
    p
}

#[path = "../../../tests/fmus/misbehaving/pack.rs"]
mod misbehaving;
#[allow(unused_imports)] // Not every test binary builds the FMU.
pub use misbehaving::misbehaving_fmu;

/// The variable that makes this test binary a worker serving the study it names.
pub const WORKER: &str = "STUDY_TEST_WORKER";

/// Serves the study named by [`WORKER`], if set (called by a test named `worker_role`).
pub fn serve_if_worker() {
    let Ok(path) = std::env::var(WORKER) else { return };
    // As `quadfmi study` does: a worker that cannot load what its run loaded refuses.
    let study = match quadfmi_study::Study::load(Path::new(&path)) {
        Ok(s) => s,
        Err(e) => {
            quadfmi_study::run::refuse(&format!("it cannot load the study the run loaded: {e}")).unwrap();
            std::process::exit(0);
        }
    };
    let timeout =
        std::env::var("STUDY_TEST_TIMEOUT").ok().map(|s| std::time::Duration::from_secs_f64(s.parse().unwrap()));
    quadfmi_study::serve(&study, &quadfmi_study::CaseOptions { timeout, series_dir: None }).unwrap();
    std::process::exit(0);
}

/// A command that starts this test binary as a worker for the study at `path`.
pub fn worker_command(path: &Path, test: &str) -> impl Fn() -> Command + Sync {
    let path = path.to_path_buf();
    let test = test.to_string();
    move || {
        let mut c = Command::new(std::env::current_exe().unwrap());
        c.args(["--exact", &test, "--test-threads=1", "--quiet"])
            .env(WORKER, &path)
            .stdout(Stdio::null())
            .stderr(Stdio::null());
        c
    }
}
