//! `quadfmi export`: write a system as an SSP 1.0 archive (`SystemStructure.ssd`, the FMUs and
//! the start values under `resources/`) that `quadfmi run` and other SSP importers run.

use std::path::PathBuf;
use std::process::ExitCode;

use quadfmi_system::{is_ssp, SspOptions, System};

use super::CommandResult;

/// Arguments of `quadfmi export`.
#[derive(clap::Args)]
#[command(after_help = "\
Examples:
  quadfmi export scenarios/geometric_ideal.toml -o geometric_ideal.ssp
  quadfmi run geometric_ideal.ssp --output geometric_ideal.csv")]
pub struct Args {
    /// The system description to export: TOML, or SSP (an .ssp archive, an .ssd file or a folder).
    system: PathBuf,
    /// The SSP archive to write.
    #[arg(short, long, value_name = "FILE.ssp")]
    output: PathBuf,
    /// No summary.
    #[arg(short, long)]
    quiet: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CommandResult {
    let system = if is_ssp(&args.system) {
        System::load_ssp(&args.system, &SspOptions::default())?
    } else {
        System::load(&args.system)?
    };
    let summary = system.export_ssp(&args.output)?;
    if !args.quiet {
        eprintln!(
            "wrote {}: {} entries, {} element connections, {} start values",
            args.output.display(),
            summary.entries.len(),
            summary.connections,
            summary.start_values
        );
    }
    Ok(ExitCode::SUCCESS)
}
