//! The FMI version of the packed FMUs a command uses, as the command line spells it ("2" or
//! "3"), and the archive `quadfmi-fmu-package` writes for a model in that version.

use std::path::{Path, PathBuf};

use clap::builder::TypedValueParser;

pub use quadfmi_fmi_import::FmiVersion;

/// Parses `--fmi 2` / `--fmi 3` (clap lists the two values in the help).
pub fn parser() -> impl TypedValueParser<Value = FmiVersion> {
    clap::builder::PossibleValuesParser::new(["2", "3"])
        .map(|s| if s == "2" { FmiVersion::Fmi2 } else { FmiVersion::Fmi3 })
}

/// The file `quadfmi-fmu-package` writes in `dir` for `model` in `version`.
pub fn archive(dir: &Path, model: &str, version: FmiVersion) -> PathBuf {
    dir.join(format!("{model}-fmi{}.fmu", version.major()))
}
