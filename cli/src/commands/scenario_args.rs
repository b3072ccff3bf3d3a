//! The options of the commands that run the thesis scenarios (`quadfmi thesis`, `quadfmi sweep`).

use std::path::PathBuf;

use quadfmi_experiment::Setup;

use quadfmi::fmi_version::FmiVersion;

/// Where the scenarios and FMUs are, which FMI version, how long each run.
#[derive(clap::Args)]
pub struct ScenarioArgs {
    /// Duration of each run in seconds (default: the scenarios' 30 s).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Folder with the scenario system files (default: scenarios/ of the repository).
    #[arg(long)]
    pub scenarios: Option<PathBuf>,
    /// Folder with the packed FMUs (default: dist/ next to the scenarios folder).
    #[arg(long)]
    pub dist: Option<PathBuf>,
    /// FMI version of the FMUs to run.
    #[arg(long, value_parser = quadfmi::fmi_version::parser(), default_value = "3")]
    pub fmi: FmiVersion,
    /// Worker threads (default: available cores).
    #[arg(long)]
    pub threads: Option<usize>,
}

impl ScenarioArgs {
    /// The scenario folder and FMUs these options name.
    pub fn setup(&self) -> quadfmi_experiment::Result<Setup> {
        Setup::locate(self.scenarios.clone(), self.dist.clone(), self.fmi)
    }

    /// Worker threads: the given number, else the available cores.
    pub fn threads(&self) -> usize {
        self.threads.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)).max(1)
    }
}
