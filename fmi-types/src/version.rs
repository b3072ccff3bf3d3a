//! The FMI major version.

/// Which standard an FMU, an instance or a description follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    /// FMI 2.0.
    Fmi2,
    /// FMI 3.0.
    Fmi3,
}

impl FmiVersion {
    /// The major version number: 2 or 3.
    pub fn major(self) -> u8 {
        match self {
            FmiVersion::Fmi2 => 2,
            FmiVersion::Fmi3 => 3,
        }
    }

    /// The version with major number `major`, if it is 2 or 3.
    pub fn from_major(major: u8) -> Option<FmiVersion> {
        [FmiVersion::Fmi2, FmiVersion::Fmi3].into_iter().find(|v| v.major() == major)
    }
}

impl std::fmt::Display for FmiVersion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FmiVersion::Fmi2 => "2.0",
            FmiVersion::Fmi3 => "3.0",
        })
    }
}
