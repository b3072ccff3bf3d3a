//! `quadfmi thesis`: the four runs of the thesis' Table 5.2, the table side by side with the
//! thesis' numbers, and the report folder (Markdown, CSV, SVG figures).

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use quadfmi_experiment::minsnap::fly_paths;
use quadfmi_experiment::questions;
use quadfmi_experiment::report::{write_report, ReportContext};
use quadfmi_experiment::reproduction::{load_all, reproduce, shape};

use super::scenario_args::ScenarioArgs;
use super::CommandResult;

/// Arguments of `quadfmi thesis`.
#[derive(clap::Args)]
#[command(after_help = "\
Examples:
  quadfmi thesis                        the 30 s runs, report in report/
  quadfmi thesis --questions            also the reference, desired-rate and noise questions
  quadfmi thesis --duration 5 --out /tmp/short --fmi 2")]
pub struct Args {
    /// Report folder.
    #[arg(long, default_value = "report")]
    out: PathBuf,
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Also measure the thesis' open questions (about 40 more runs, on the worker threads).
    #[arg(long)]
    questions: bool,
    /// Print only the table.
    #[arg(short, long)]
    quiet: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CommandResult {
    let started = Instant::now();
    let setup = args.scenario.setup()?;
    let systems = load_all(&setup)?;
    let rep = reproduce(&systems, args.scenario.duration)?;
    let duration = rep.runs.first().and_then(|(_, f, _)| f.t.last().copied()).unwrap_or(0.0);
    println!("Table 5.2 (ours | thesis | ratio ours/thesis), {duration} s runs, FMI {}:\n", args.scenario.fmi);
    print!("{}", rep.comparison.to_text());
    let answers = if args.questions {
        if !args.quiet && std::io::stderr().is_terminal() {
            eprintln!("measuring the open questions...");
        }
        Some(questions::answer(&systems, questions::variants(args.scenario.duration), args.scenario.threads())?)
    } else {
        None
    };
    // The command as a user types it: the binary's name, not its path.
    let words: Vec<String> = std::iter::once("quadfmi".to_string())
        .chain(std::env::args().skip(1))
        .map(|a| if a.contains(' ') { format!("'{a}'") } else { a })
        .collect();
    let context = ReportContext { command: words.join(" "), fmi: args.scenario.fmi.to_string(), duration };
    let paths = fly_paths(&setup, args.scenario.duration)?;
    let readme = write_report(&args.out, &rep, &paths, &context, answers.as_deref())?;
    if !args.quiet {
        let rows: Vec<_> = rep.runs.iter().map(|(s, _, r)| (*s, *r)).collect();
        println!("\nShape of the results:");
        for c in shape(&rows) {
            println!("  {} {}", if c.holds { "yes" } else { "NO " }, c.claim);
        }
        let outliers = rep.comparison.outliers(2.0);
        println!("\n{} cells differ from the thesis by more than 2x (explained in the report).", outliers.len());
        if let Some(a) = &answers {
            println!("\nFirst position/velocity noise level that diverged:");
            for (label, level) in questions::first_divergence(a) {
                println!("  {label}: {}", level.map(|l| l.to_string()).unwrap_or_else(|| "none".into()));
            }
        }
        println!(
            "\nreport: {} (four runs {:.2} s, everything {:.2} s)",
            readme.display(),
            rep.wall_time.as_secs_f64(),
            started.elapsed().as_secs_f64()
        );
    }
    Ok(ExitCode::SUCCESS)
}
