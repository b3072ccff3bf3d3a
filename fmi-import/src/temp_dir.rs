//! A temporary folder removed when its guard is dropped, also when an error unwinds the caller
//! (a `tempfile` folder, named so that a folder left behind can be traced to its process).

use std::path::Path;

use crate::error::{Error, Result};

/// Owns a fresh folder under the system's temporary directory and deletes it on drop.
#[derive(Debug)]
pub struct TempDir {
    dir: tempfile::TempDir,
}

impl TempDir {
    /// Creates a new empty folder named `<prefix>-<pid>-<random>`: the id of the process that
    /// owns it tells a later run whether the folder was left behind by a killed one.
    pub fn new(prefix: &str) -> Result<Self> {
        let base = std::env::temp_dir();
        let named = format!("{prefix}-{}-", std::process::id());
        let mut builder = tempfile::Builder::new();
        builder.prefix(&named);
        // Only this user may enter it (an unpacked description is read through a mapping of
        // its file).
        #[cfg(unix)]
        builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o700));
        let dir = builder.tempdir_in(&base).map_err(|e| Error::io(&base, "cannot create a temporary folder in", e))?;
        Ok(TempDir { dir })
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        self.dir.path()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folder_exists_while_guard_lives_and_is_removed_after() {
        let dir = TempDir::new("quadfmi-test").expect("temp dir");
        let path = dir.path().to_path_buf();
        std::fs::write(path.join("f.txt"), b"x").expect("write");
        assert!(path.is_dir());
        drop(dir);
        assert!(!path.exists());
    }

    #[test]
    fn the_name_carries_the_prefix_and_the_process_id() {
        let dir = TempDir::new("quadfmi-test").expect("temp dir");
        let name = dir.path().file_name().and_then(|n| n.to_str()).expect("name").to_string();
        let rest = name.strip_prefix(&format!("quadfmi-test-{}-", std::process::id())).expect("prefix and pid");
        assert!(!rest.is_empty(), "{name}");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(dir.path()).expect("metadata").permissions().mode();
            assert_eq!(mode & 0o777, 0o700);
        }
    }
}
