//! Where cargo puts things, and the release build of the FMU crates.

use std::path::PathBuf;
use std::process::Command;

use crate::error::PackageError;

/// The workspace root and the target directory, as `cargo metadata` reports them (so
/// `CARGO_TARGET_DIR` and `.cargo/config` are honoured).
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// The workspace root.
    pub workspace_root: PathBuf,
    /// The target directory.
    pub target_directory: PathBuf,
}

fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

impl Layout {
    /// Asks `cargo metadata`.
    pub fn from_metadata() -> Result<Layout, PackageError> {
        let output = cargo()
            .args(["metadata", "--format-version", "1", "--no-deps"])
            .output()
            .map_err(|e| PackageError::Cargo { command: "cargo metadata", why: e.to_string() })?;
        if !output.status.success() {
            let why = format!("failed: {}", String::from_utf8_lossy(&output.stderr).trim());
            return Err(PackageError::Cargo { command: "cargo metadata", why });
        }
        let json = String::from_utf8_lossy(&output.stdout);
        Layout::from_json(&json)
    }

    /// Reads the two paths from `cargo metadata` JSON.
    pub fn from_json(json: &str) -> Result<Layout, PackageError> {
        let field =
            |key: &'static str| json_string(json, key).map(PathBuf::from).ok_or(PackageError::MetadataField(key));
        Ok(Layout { workspace_root: field("workspace_root")?, target_directory: field("target_directory")? })
    }

    /// The shared library cargo builds for `crate_name` in the release profile.
    pub fn release_library(&self, crate_name: &str, glibc: Option<&Glibc>) -> PathBuf {
        let file = format!("lib{}.so", crate_name.replace('-', "_"));
        match glibc {
            None => self.target_directory.join("release").join(file),
            Some(_) => self.target_directory.join(Glibc::TRIPLE).join("release").join(file),
        }
    }
}

/// The oldest glibc the libraries are to load on, when it is not this machine's: they are then
/// linked by `cargo zigbuild` against that version's symbols (`x86_64-unknown-linux-gnu.2.17`).
/// Only the linking differs; rustc compiles the same code for the same target.
#[derive(Debug, Clone, PartialEq)]
pub struct Glibc(String);

impl Glibc {
    /// The target the libraries are built for.
    pub const TRIPLE: &'static str = "x86_64-unknown-linux-gnu";

    /// A version such as `2.17`.
    pub fn parse(version: &str) -> Result<Glibc, String> {
        let parts: Vec<&str> = version.split('.').collect();
        let numeric = |p: &&str| !p.is_empty() && p.chars().all(|c| c.is_ascii_digit());
        if parts.len() == 2 && parts.iter().all(numeric) && parts[0] == "2" {
            Ok(Glibc(version.to_string()))
        } else {
            Err(format!("'{version}' is not a glibc version such as 2.17"))
        }
    }

    fn zig_target(&self) -> String {
        format!("{}.{}", Glibc::TRIPLE, self.0)
    }
}

/// The value of the first top-level string field `key` in a JSON text (enough for the two
/// path fields of `cargo metadata`, which appear once).
fn json_string(json: &str, key: &str) -> Option<String> {
    let pattern = format!("\"{key}\":");
    let start = json.find(&pattern)? + pattern.len();
    let rest = json[start..].trim_start().strip_prefix('"')?;
    let mut value = String::new();
    let mut chars = rest.chars();
    loop {
        match chars.next()? {
            '"' => return Some(value),
            '\\' => match chars.next()? {
                'n' => value.push('\n'),
                't' => value.push('\t'),
                'u' => {
                    let hex: String = chars.by_ref().take(4).collect();
                    value.push(char::from_u32(u32::from_str_radix(&hex, 16).ok()?)?);
                }
                other => value.push(other),
            },
            c => value.push(c),
        }
    }
}

/// `cargo build --release -p <crate> ...`, or `cargo zigbuild` for an older glibc, inheriting
/// the environment.
pub fn build_release(crates: &[&str], glibc: Option<&Glibc>) -> Result<(), PackageError> {
    let mut command = cargo();
    let name = match glibc {
        None => {
            command.args(["build", "--release"]);
            "cargo build --release"
        }
        Some(glibc) => {
            command.args(["zigbuild", "--release", "--target", &glibc.zig_target()]);
            "cargo zigbuild --release (needs cargo-zigbuild and zig, e.g. `pip install cargo-zigbuild ziglang`)"
        }
    };
    for name in crates {
        command.args(["-p", name]);
    }
    let status = command.status().map_err(|e| PackageError::Cargo { command: name, why: e.to_string() })?;
    if status.success() {
        Ok(())
    } else {
        Err(PackageError::Cargo { command: name, why: format!("failed ({status})") })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_from_metadata_json() {
        let json = r#"{"packages":[],"target_directory":"/w/target dir","version":1,"workspace_root":"/w/a\"b\\c"}"#;
        let layout = Layout::from_json(json).unwrap();
        assert_eq!(layout.workspace_root, PathBuf::from("/w/a\"b\\c"));
        assert_eq!(layout.target_directory, PathBuf::from("/w/target dir"));
        assert_eq!(
            layout.release_library("quadfmi-fmu-plant", None),
            PathBuf::from("/w/target dir/release/libquadfmi_fmu_plant.so")
        );
        let old = Glibc::parse("2.17").unwrap();
        assert_eq!(
            layout.release_library("quadfmi-fmu-plant", Some(&old)),
            PathBuf::from("/w/target dir/x86_64-unknown-linux-gnu/release/libquadfmi_fmu_plant.so")
        );
        assert_eq!(old.zig_target(), "x86_64-unknown-linux-gnu.2.17");
        assert!(Layout::from_json("{}").is_err());
    }

    #[test]
    fn glibc_versions() {
        assert!(Glibc::parse("2.28").is_ok());
        for bad in ["", "2", "2.", "3.1", "2.17.1", "2.x", "2.17;rm"] {
            assert!(Glibc::parse(bad).is_err(), "{bad}");
        }
    }
}
