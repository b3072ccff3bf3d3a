//! The FMI version of the packed FMUs a command uses, as the command line spells it.

/// FMI 2.0 or FMI 3.0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FmiVersion {
    /// FMI 2.0.
    #[value(name = "2")]
    Fmi2,
    /// FMI 3.0.
    #[value(name = "3")]
    Fmi3,
}

impl FmiVersion {
    /// The major version number: 2 or 3.
    pub fn number(self) -> u8 {
        match self {
            FmiVersion::Fmi2 => 2,
            FmiVersion::Fmi3 => 3,
        }
    }

    /// The file `fmu-package` writes for `model` in this version.
    pub fn file_name(self, model: &str) -> String {
        format!("{model}-fmi{}.fmu", self.number())
    }
}

impl From<FmiVersion> for experiment::FmiVersion {
    fn from(v: FmiVersion) -> Self {
        match v {
            FmiVersion::Fmi2 => experiment::FmiVersion::Fmi2,
            FmiVersion::Fmi3 => experiment::FmiVersion::Fmi3,
        }
    }
}

impl std::fmt::Display for FmiVersion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.0", self.number())
    }
}
