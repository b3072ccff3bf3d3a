//! `cosim run`: load a system, run it, stream the CSV, print a summary.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

use orchestrator::log::{stderr_sink, LogStatus};
use orchestrator::system::{BuildOptions, System};
use orchestrator::{Algorithm, CsvRecorder, Observer};

use super::CommandResult;
use crate::progress::ProgressBar;

/// Arguments of `cosim run`.
#[derive(clap::Args)]
#[command(after_help = "\
Examples:
  cosim run examples/bouncing_ball.toml
  cosim run truck.toml --algorithm jacobi --output truck.csv
  cosim run system.toml --stop 10 --quiet")]
pub struct Args {
    /// The system description (TOML).
    system: PathBuf,
    /// Results file (CSV); default: the system's `output`, else `<system name>.csv` here.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Master algorithm, overriding the system file.
    #[arg(long, value_parser = ["default", "jacobi"])]
    algorithm: Option<String>,
    /// Stop time in seconds, overriding the system file.
    #[arg(long)]
    stop: Option<f64>,
    /// No progress bar and no summary.
    #[arg(short, long)]
    quiet: bool,
    /// Ask FMUs for debug logging and print all their messages.
    #[arg(short, long)]
    verbose: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CommandResult {
    let system = System::load(&args.system)?;
    let output = match (&args.output, system.output()) {
        (Some(o), _) => o.clone(),
        (None, Some(o)) => o,
        (None, None) => {
            let stem = args.system.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "results".into());
            PathBuf::from(format!("{stem}.csv"))
        }
    };
    let options = BuildOptions {
        algorithm: args.algorithm.as_deref().and_then(Algorithm::parse),
        stop: args.stop,
        starts: Vec::new(),
        log_sink: Some(stderr_sink(if args.verbose { LogStatus::Ok } else { LogStatus::Warning })),
        debug_logging: args.verbose,
    };
    let execution = system.instantiate(&options)?;
    let mut csv = CsvRecorder::create(&output)?;
    let show_progress = !args.quiet && std::io::stderr().is_terminal();
    let mut bar = ProgressBar::new(show_progress);
    let result = {
        let mut observers: Vec<&mut dyn Observer> = vec![&mut csv];
        if show_progress {
            observers.push(&mut bar);
        }
        execution.run(&mut observers)
    };
    bar.clear();
    match result {
        Ok(summary) => {
            if !args.quiet {
                eprint!("{summary}");
                eprintln!("results: {}", output.display());
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => {
            eprintln!("results so far: {}", output.display());
            Err(Box::new(e))
        }
    }
}
