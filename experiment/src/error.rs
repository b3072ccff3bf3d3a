//! The experiment's error: a missing input file, a failed simulation, a record that lacks a
//! column, or an output that cannot be written. Each names the file or run concerned.

use std::fmt;
use std::path::PathBuf;

/// What went wrong while preparing, running or reporting the experiment.
#[derive(Debug)]
pub enum ExperimentError {
    /// An input file or folder does not exist.
    Missing {
        /// What was looked for ("scenario", "FMU", ...).
        what: &'static str,
        /// Where.
        path: PathBuf,
        /// How to get it.
        hint: &'static str,
    },
    /// The system was refused the system or the run failed.
    Simulation {
        /// The run.
        run: String,
        /// The master's error.
        source: quadfmi_fmi_import::Error,
    },
    /// A recorded column the analysis needs is absent.
    MissingColumn {
        /// The run.
        run: String,
        /// The column, e.g. `plant.x[1]`.
        column: String,
    },
    /// Reading or writing a file failed.
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A sweep job could not be set up (not a divergence).
    Sweep {
        /// What failed.
        message: String,
    },
    /// A native closed-loop run (no FMUs) was refused or failed.
    Native {
        /// The run.
        run: String,
        /// The model's message.
        message: String,
    },
    /// The reference path a system file describes cannot be computed.
    Reference {
        /// The system file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// Drawing a figure failed.
    Figure {
        /// The figure file.
        path: PathBuf,
        /// The plotting library's message.
        message: String,
    },
}

impl ExperimentError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        ExperimentError::Io { path: path.into(), source }
    }
}

impl fmt::Display for ExperimentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExperimentError::Missing { what, path, hint } => {
                write!(f, "{what} not found: {} ({hint})", path.display())
            }
            ExperimentError::Simulation { run, source } => write!(f, "run '{run}': {source}"),
            ExperimentError::MissingColumn { run, column } => {
                write!(f, "run '{run}' did not record the column '{column}' (add it to the system's `record` list)")
            }
            ExperimentError::Io { path, source } => write!(f, "{}: {source}", path.display()),
            ExperimentError::Sweep { message } => write!(f, "sweep: {message}"),
            ExperimentError::Native { run, message } => write!(f, "native run '{run}': {message}"),
            ExperimentError::Reference { path, message } => write!(f, "{}: reference path: {message}", path.display()),
            ExperimentError::Figure { path, message } => write!(f, "figure {}: {message}", path.display()),
        }
    }
}

impl std::error::Error for ExperimentError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ExperimentError::Simulation { source, .. } => Some(source),
            ExperimentError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// The experiment's result type.
pub type Result<T> = std::result::Result<T, ExperimentError>;
