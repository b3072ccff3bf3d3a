//! Temporary folders left behind by runs that were killed before they could clean up (SIGKILL,
//! a power cut): their names carry the owning process id, so a folder whose process no longer
//! exists is removed by the next run.

use std::path::{Path, PathBuf};

/// Removes the folders in `dir` named `<prefix>-<pid>-…` for one of `prefixes` whose process
/// `pid` no longer exists; returns the ones removed. Folders of live processes, and anything
/// that is not such a folder, are left alone.
pub fn remove_stale(dir: &Path, prefixes: &[&str]) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut removed = Vec::new();
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(name) = name.to_str() else { continue };
        let Some(pid) = prefixes.iter().find_map(|p| owner(name, p)) else { continue };
        let is_dir = entry.file_type().map(|t| t.is_dir()).unwrap_or(false);
        if is_dir && !process_exists(pid) && std::fs::remove_dir_all(entry.path()).is_ok() {
            removed.push(entry.path());
        }
    }
    removed
}

/// The process id in a folder name `<prefix>-<pid>-<rest>`.
fn owner(name: &str, prefix: &str) -> Option<i32> {
    let rest = name.strip_prefix(prefix)?.strip_prefix('-')?;
    let (pid, tail) = rest.split_once('-')?;
    if tail.is_empty() {
        return None;
    }
    pid.parse().ok().filter(|&p: &i32| p > 0)
}

fn process_exists(pid: i32) -> bool {
    // SAFETY: signal 0 only asks whether `pid` exists (and may be signalled); nothing is sent.
    let alive = unsafe { libc::kill(pid, 0) } == 0;
    alive || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
}

#[cfg(test)]
mod tests {
    use super::*;
    use quadfmi_fmi_import::temp_dir::TempDir;

    #[test]
    fn only_folders_of_dead_processes_are_removed() {
        let dir = TempDir::new("stale-test").unwrap();
        let mine = std::process::id();
        // A process that has exited: its id is free until the system reuses it.
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let dead = child.id();
        child.wait().unwrap();
        let make = |name: &str| {
            let p = dir.path().join(name);
            std::fs::create_dir(&p).unwrap();
            p
        };
        let stale = make(&format!("quadfmi-fmu-{dead}-0001-0"));
        let live = make(&format!("quadfmi-fmu-{mine}-0001-0"));
        let other = make(&format!("somebody-else-{dead}-0001-0"));
        let unnamed = make("quadfmi-fmu-notapid-0");
        let file = dir.path().join(format!("quadfmi-fmu-{dead}-0002-0"));
        std::fs::write(&file, b"x").unwrap();
        let removed = remove_stale(dir.path(), &["quadfmi-fmu", "quadfmi-run"]);
        if !process_exists(dead as i32) {
            assert_eq!(removed, vec![stale.clone()]);
            assert!(!stale.exists());
        }
        assert!(live.exists() && other.exists() && unnamed.exists() && file.exists());
    }

    #[test]
    fn the_owner_is_read_from_the_name() {
        assert_eq!(owner("quadfmi-run-123-abc-0", "quadfmi-run"), Some(123));
        assert_eq!(owner("quadfmi-run-123", "quadfmi-run"), None);
        assert_eq!(owner("quadfmi-runner-123-a", "quadfmi-run"), None);
        assert_eq!(owner("quadfmi-run--5-a", "quadfmi-run"), None);
    }
}
