//! One module per subcommand.

pub mod bench;
pub mod export;
pub mod inspect;
pub mod run;
mod scenario_args;
pub mod study;
pub mod sweep;
pub mod thesis;

/// What a subcommand returns: an exit code, or an error to print.
pub type CommandResult = Result<std::process::ExitCode, Box<dyn std::error::Error>>;
