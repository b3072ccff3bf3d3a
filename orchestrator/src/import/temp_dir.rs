//! A temporary folder removed when its guard is dropped, also when an error unwinds the caller.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::{Error, Result};

/// Owns a fresh folder under the system's temporary directory and deletes it on drop.
#[derive(Debug)]
pub struct TempDir {
    path: PathBuf,
}

static COUNTER: AtomicU64 = AtomicU64::new(0);

impl TempDir {
    /// Creates a new empty folder whose name starts with `prefix`.
    pub fn new(prefix: &str) -> Result<Self> {
        let base = std::env::temp_dir();
        let nanos =
            std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.subsec_nanos()).unwrap_or(0);
        for _ in 0..100 {
            let n = COUNTER.fetch_add(1, Ordering::Relaxed);
            let path = base.join(format!("{prefix}-{}-{nanos:08x}-{n}", std::process::id()));
            // Only this user may enter it (an unpacked description is read through a mapping
            // of its file).
            let mut folder = std::fs::DirBuilder::new();
            #[cfg(unix)]
            std::os::unix::fs::DirBuilderExt::mode(&mut folder, 0o700);
            match folder.create(&path) {
                Ok(()) => return Ok(TempDir { path }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(Error::io(&path, "cannot create temporary folder", e)),
            }
        }
        Err(Error::io(
            &base,
            "cannot create a unique temporary folder in",
            std::io::Error::other("too many name collisions"),
        ))
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        // Nothing useful can be done about a failure here; the folder is in the temp area.
        let _ = std::fs::remove_dir_all(&self.path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folder_exists_while_guard_lives_and_is_removed_after() {
        let dir = TempDir::new("orchestrator-test").expect("temp dir");
        let path = dir.path().to_path_buf();
        std::fs::write(path.join("f.txt"), b"x").expect("write");
        assert!(path.is_dir());
        drop(dir);
        assert!(!path.exists());
    }
}
