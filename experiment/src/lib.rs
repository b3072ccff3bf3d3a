//! The thesis experiment: the four runs of Table 5.2 through the FMUs, the indices computed
//! from the recorded signals, the table side by side with the thesis' numbers, a Markdown
//! report with figures, a robustness sweep over seeds and model error, and the thesis' open
//! questions measured.
//!
//! The library knows the scenario files' names and the FMUs' variable names; the
//! co-simulation itself is `quadfmi-master`'s (built from `quadfmi-system`), the indices are `quadfmi_quadrotor::metrics`'. The
//! `quadfmi thesis` and `quadfmi sweep` commands only parse arguments and call into here.
//!
//! - [`setup`]: finding `scenarios/` and `dist/`, choosing the FMI version;
//! - [`scenario`]: the four runs; [`run`]: running one, divergence;
//! - [`flight`]: recorded columns to signals and indices; [`thesis`]: the published numbers;
//! - [`table`]: the side-by-side table; [`figures`]: SVG plots; [`report`]: the report folder;
//!   [`report_page`]: its `index.html`, Table 5.2 and each run's 3D replay and plots;
//! - [`reproduction`]: the four runs and their shape checks;
//! - [`sweep`] and [`stats`]: the robustness sweep; [`questions`]: the open questions;
//! - [`recovery`]: recovery from large attitude errors (native closed loop);
//! - [`minsnap`]: the minimum-snap flights, what their paths ask of the rotors and how they
//!   are tracked.
#![deny(missing_docs)]

pub mod error;
pub mod figures;
pub mod flight;
pub mod minsnap;
pub mod questions;
pub mod recovery;
pub mod report;
pub mod report_page;
pub mod reproduction;
pub mod run;
pub mod scenario;
pub mod setup;
pub mod stats;
pub mod sweep;
pub mod table;
pub mod thesis;

pub use error::{ExperimentError, Result};
pub use scenario::{Augmentation, Condition, Controller, Scenario, EXTRA_RUNS, THESIS_RUNS};
pub use setup::{FmiVersion, Setup};
