//! `quadfmi`: the command line of the co-simulation master. It only parses arguments and wires
//! the library together; each subcommand lives in its own module under `commands/`.
#![deny(missing_docs)]

mod commands;
mod progress;
mod supervised;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Co-simulation of FMI 2.0 / 3.0 FMUs.
#[derive(Parser)]
#[command(
    name = "quadfmi",
    version,
    about,
    after_help = "\
Examples:
  quadfmi run system.toml                   run a system, write <system>.csv
  quadfmi run system.toml --output out.csv  choose the results file
  quadfmi run system.toml --algorithm jacobi --stop 2.5 --quiet
  quadfmi export system.toml -o system.ssp  write the system as an SSP archive
  quadfmi inspect BouncingBall.fmu          FMI version, capabilities, variables
  quadfmi study scenarios/sr_study.toml     a parameter study: a table of metrics per case
  quadfmi view out.csv -o flight.html       watch a flight: 3D replay and plots in a browser
  quadfmi fmus --out my-fmus                copies of the twelve shipped FMUs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a system described by a TOML file.
    Run(commands::run::Args),
    /// Write a system as an SSP 1.0 archive (SSD, FMUs, start values as an .ssv).
    Export(commands::export::Args),
    /// Show an FMU's version, capabilities and variables.
    Inspect(commands::inspect::Args),
    /// The thesis' Table 5.2 from its four runs, with a report folder.
    Thesis(commands::thesis::Args),
    /// The SR runs over many seeds (and model errors), with statistics.
    Sweep(commands::sweep::Args),
    /// A parameter study over any system: factors, cases, a table of metrics (study/README.md).
    Study(commands::study::Args),
    /// Time the thesis flight through the FMUs against the same models called natively.
    Bench(commands::bench::Args),
    /// A results CSV as one HTML page: 3D replay of every vehicle and linked plots, offline.
    View(commands::view::Args),
    /// Where the shipped FMUs are; copies of them with --out.
    Fmus(commands::fmus::Args),
}

fn main() -> ExitCode {
    quadfmi_isolation::allocator::keep_freed_memory();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run(args) => commands::run::run(&args),
        Command::Export(args) => commands::export::run(&args),
        Command::Inspect(args) => commands::inspect::run(&args),
        Command::Thesis(args) => commands::thesis::run(&args),
        Command::Sweep(args) => commands::sweep::run(&args),
        Command::Study(args) => commands::study::run(&args),
        Command::Bench(args) => commands::bench::run(&args),
        Command::View(args) => commands::view::run(&args),
        Command::Fmus(args) => commands::fmus::run(&args),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
