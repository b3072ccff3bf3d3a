//! What can stop the packing, each naming the file or command it concerns.

use std::fmt;
use std::path::PathBuf;

/// A failure of `quadfmi-fmu-package`.
#[derive(Debug)]
pub enum PackageError {
    /// A cargo command could not run or failed.
    Cargo {
        /// The command, e.g. `cargo metadata`.
        command: &'static str,
        /// What went wrong.
        why: String,
    },
    /// `cargo metadata` gave no such string field.
    MetadataField(&'static str),
    /// A file could not be read, written or created.
    Io {
        /// What was being done, e.g. "reading".
        action: &'static str,
        /// The file or folder.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// An archive could not be written.
    Zip {
        /// The archive.
        path: PathBuf,
        /// Why.
        source: zip::result::ZipError,
    },
    /// A built FMU library is missing, cannot be loaded or gives no description.
    Library {
        /// The library.
        path: PathBuf,
        /// Why.
        why: String,
    },
    /// A model description is unusable for packing.
    Description {
        /// Which one: "FMI 2.0", "FMI 3.0" or "FMI 3.0 scalar".
        flavour: &'static str,
        /// Why.
        why: String,
    },
    /// The descriptions name the model differently.
    Disagree {
        /// The flavour that disagrees with FMI 2.0.
        flavour: &'static str,
        /// FMI 2.0 (modelName, modelIdentifier).
        fmi2: (String, String),
        /// The other one's.
        other: (String, String),
    },
    /// The model's names cannot be used as file names.
    UnsafeName {
        /// `modelName`.
        model_name: String,
        /// `modelIdentifier`.
        model_identifier: String,
    },
    /// Only x86_64 Linux binaries can be packed.
    Platform,
}

impl fmt::Display for PackageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PackageError::Cargo { command, why } => write!(f, "{command}: {why}"),
            PackageError::MetadataField(key) => write!(f, "cargo metadata gave no \"{key}\""),
            PackageError::Io { action, path, source } => write!(f, "{action} {}: {source}", path.display()),
            PackageError::Zip { path, source } => write!(f, "writing {}: {source}", path.display()),
            PackageError::Library { path, why } => write!(f, "{}: {why}", path.display()),
            PackageError::Description { flavour, why } => write!(f, "{flavour} description: {why}"),
            PackageError::Disagree { flavour, fmi2, other } => write!(
                f,
                "the FMI 2.0 ({}, {}) and {flavour} ({}, {}) descriptions disagree",
                fmi2.0, fmi2.1, other.0, other.1
            ),
            PackageError::UnsafeName { model_name, model_identifier } => {
                write!(f, "modelName '{model_name}' / modelIdentifier '{model_identifier}' are not file-name safe")
            }
            PackageError::Platform => write!(f, "only x86_64 Linux binaries can be packed"),
        }
    }
}

impl std::error::Error for PackageError {}
