//! `quadfmi study`: a parameter study over any system (see `study/README.md`): all or some of
//! its cases (`--cases`, `--shard`, or the shard of a Slurm or Kubernetes array job) into an
//! output folder, resumable; `quadfmi study merge` joins the folders of the shards.
//!
//! Cases run in worker processes by default: an FMU is machine code in the process that
//! loads it, so only a separate process turns a crash into a failed case rather than the end
//! of the study, and only a process can be stopped in a call that hangs. The cost is one
//! start and one load of the FMUs per worker, not per case. `--threads` runs the cases in
//! threads of this process instead.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use quadfmi_isolation::pool;
use quadfmi_isolation::supervisor::signal_name;
use quadfmi_study::selection::{parse_range, parse_shard, shard_from_env};
use quadfmi_study::{merge_into, run_into, CaseOptions, Cases, Selection, Status, Study, Workers};

use super::CommandResult;
use crate::progress::ProgressBar;

/// Arguments of `quadfmi study`.
#[derive(clap::Args)]
#[command(
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true,
    after_help = "\
Examples:
  quadfmi study scenarios/sr_study.toml                  every case, worker processes
  quadfmi study study.toml --cases 100..200 --out part   cases 100 to 199
  quadfmi study study.toml --shard 3/8 --out shard-3     cases 3, 11, 19, ...
  quadfmi study study.toml --resume                      the cases not yet in the folder
  quadfmi study merge all shard-0 shard-1 shard-2        one table of the shards
  quadfmi study study.toml --bench --cases 0..40         cases per second on 1 and 2 workers

In a Slurm array job (sbatch --array=0-7) give no --shard: the shard is read from
SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT; in a Kubernetes indexed Job from
JOB_COMPLETION_INDEX with --shard-count N.

Workers are processes by default: an FMU that crashes or hangs then costs only its case
(a failed or timeout row), where in a thread it would end the whole study."
)]
pub struct Args {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(clap::Subcommand)]
enum Command {
    /// Merge the output folders of a study's shards into one (no case twice or missing).
    Merge {
        /// The folder for the merged table.
        out: PathBuf,
        /// The shards' output folders.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
    },
}

#[derive(clap::Args)]
struct RunArgs {
    /// The study file.
    #[arg(required = true)]
    study: Option<PathBuf>,
    /// Only cases A..B (B excluded; A..=B includes it).
    #[arg(long, value_name = "A..B", value_parser = parse_range)]
    cases: Option<(u64, u64)>,
    /// Only shard K of N (0 <= K < N): cases K, K+N, K+2N, ... of the selection.
    #[arg(long, value_name = "K/N", value_parser = parse_shard)]
    shard: Option<(u64, u64)>,
    /// The number of shards of an array job whose environment gives only the index
    /// (JOB_COMPLETION_INDEX).
    #[arg(long, value_name = "N")]
    shard_count: Option<u64>,
    /// Keep the rows already in the output folder and run only the other cases.
    #[arg(long)]
    resume: bool,
    /// Workers at once (default: available cores).
    #[arg(long, value_name = "N")]
    workers: Option<usize>,
    /// Run the cases in threads of this process (a crashing FMU ends the study; a time
    /// limit stops a case only between two recorded rows).
    #[arg(long, conflicts_with = "processes")]
    threads: bool,
    /// Run the cases in worker processes (the default).
    #[arg(long)]
    processes: bool,
    /// Stop a case after this many seconds of wall time: a `timeout` row.
    #[arg(long, value_name = "SECONDS", value_parser = super::run::positive_seconds)]
    timeout: Option<f64>,
    /// Output folder (default: <study name>-results).
    #[arg(long)]
    out: Option<PathBuf>,
    /// No progress bar.
    #[arg(short, long)]
    quiet: bool,
    /// Time the selected cases on 1 and on --workers workers (default 2), --repeat times,
    /// and print cases per second; writes no results.
    #[arg(long)]
    bench: bool,
    /// Repetitions of --bench.
    #[arg(long, default_value_t = 3)]
    repeat: usize,
}

/// Runs the command (or, started as a worker of a study, serves its cases).
pub fn run(args: &Args) -> CommandResult {
    if let Some(Command::Merge { out, shards }) = &args.command {
        let table = merge_into(out, shards)?;
        eprintln!("merged {} cases from {} shards into {}", table.rows.len(), shards.len(), out.display());
        return Ok(ExitCode::SUCCESS);
    }
    let a = &args.run;
    let path = a.study.clone().expect("required by clap");
    let worker = std::env::var_os(pool::CHANNEL_ENV).is_some();
    let study = match Study::load(&path) {
        Ok(s) => s,
        // The run that started this worker loaded the study: a file changed since.
        Err(e) if worker => {
            quadfmi_study::run::refuse(&format!("it cannot load the study the run loaded: {e}"))?;
            return Ok(ExitCode::SUCCESS);
        }
        Err(e) => return Err(e.into()),
    };
    let timeout = a.timeout.map(Duration::from_secs_f64);
    let out = a.out.clone().unwrap_or_else(|| {
        PathBuf::from(format!("{}-results", path.file_stem().unwrap_or_default().to_string_lossy()))
    });
    // A benchmark keeps no series; its workers must not write into a results folder either.
    let options = CaseOptions { timeout, series_dir: (!a.bench).then(|| out.join("series")) };
    if worker {
        quadfmi_study::serve(&study, &options)?;
        return Ok(ExitCode::SUCCESS);
    }
    let shard = match a.shard {
        Some(s) => Some(s),
        None => shard_from_env(|k| std::env::var(k).ok(), a.shard_count)?,
    };
    let cases = Selection { range: a.cases, shard }
        .cases(study.case_count())
        .map_err(|m| format!("{}: {m}", path.display()))?;
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    let exe = std::env::current_exe()?;
    let command = || {
        let mut c = std::process::Command::new(&exe);
        c.args(std::env::args_os().skip(1));
        c
    };
    let workers =
        |n: usize| if a.threads { Workers::Threads(n) } else { Workers::Processes { workers: n, command: &command } };
    if a.bench {
        return bench(&study, cases, a, &workers);
    }
    let bar = Mutex::new(ProgressBar::new(!a.quiet && std::io::stderr().is_terminal()));
    let started = Instant::now();
    let finished = run_into(
        &study,
        cases,
        &workers(a.workers.unwrap_or(cores).max(1)),
        &options,
        &out,
        a.resume,
        &|done, total| {
            if let Ok(mut b) = bar.lock() {
                b.count(done as u64, total as u64, "cases");
            }
        },
    )?;
    if let Ok(mut b) = bar.lock() {
        b.clear();
    }
    for note in &finished.notes {
        eprintln!("note: {note}");
    }
    let rows = &finished.table.rows;
    let bad = rows.iter().filter(|r| r.status != Status::Ok).count();
    if let Some(signal) = finished.interrupted {
        eprintln!(
            "interrupted ({}): {} of {} selected cases have rows in {} (`--resume` runs the others)",
            signal_name(signal),
            rows.len(),
            cases.len(),
            out.display()
        );
        return Ok(ExitCode::from((128 + signal).clamp(0, 255) as u8));
    }
    if !a.quiet {
        let ran = rows.len() - finished.resumed;
        eprintln!(
            "{ran} cases in {:.1} s ({:.1} cases/s), {} resumed, {bad} not ok; wrote {}",
            started.elapsed().as_secs_f64(),
            ran as f64 / started.elapsed().as_secs_f64(),
            finished.resumed,
            out.join(quadfmi_study::output::RESULTS_CSV).display()
        );
    }
    Ok(if bad == 0 { ExitCode::SUCCESS } else { ExitCode::from(2) })
}

/// The median of `rates` and the rates as listed.
fn median_of(rates: &[f64]) -> (f64, String) {
    let mut sorted = rates.to_vec();
    sorted.sort_by(f64::total_cmp);
    let listed: Vec<String> = rates.iter().map(|r| format!("{r:.1}")).collect();
    (sorted[sorted.len() / 2], listed.join(", "))
}

/// `--bench`: first the selected cases' flights alone (each system run with the case's start
/// values and no observer, in this thread), then the cases on 1 and on N workers, each
/// `--repeat` times, rows kept in memory only (no files: the time is that of the cases, their
/// workers and their metrics); prints the flights and cases per second of each run and the
/// median, and what a case costs against its flight.
fn bench<'a>(study: &Study, cases: Cases, a: &RunArgs, workers: &dyn Fn(usize) -> Workers<'a>) -> CommandResult {
    let options = CaseOptions::default();
    let n = a.workers.unwrap_or(2).max(1);
    let kind = if a.threads { "threads" } else { "worker processes" };
    println!("{} cases of {}, {kind}:", cases.len(), study.path().display());
    let mut rates = Vec::new();
    for _ in 0..a.repeat.max(1) {
        let started = Instant::now();
        for case in cases {
            study.fly_case(case)?;
        }
        rates.push(cases.len() as f64 / started.elapsed().as_secs_f64());
    }
    let (flights, listed) = median_of(&rates);
    println!(
        "  the flights alone (run(), no observer, this thread): {flights:.1} flights/s, {:.2} ms each (median; runs: {listed})",
        1e3 / flights
    );
    let mut medians = Vec::new();
    for w in [1, n] {
        let mut rates = Vec::new();
        for _ in 0..a.repeat.max(1) {
            let bad = std::sync::atomic::AtomicUsize::new(0);
            let started = Instant::now();
            study.run_cases(cases, &workers(w), &options, &|row| {
                if row.status != Status::Ok {
                    bad.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                }
            })?;
            rates.push(cases.len() as f64 / started.elapsed().as_secs_f64());
            if bad.into_inner() > 0 {
                eprintln!("warning: some cases did not end ok");
            }
        }
        let (median, listed) = median_of(&rates);
        println!(
            "  {w} worker{}: {median:.1} cases/s, {:.2} ms a case (median; runs: {listed})",
            if w == 1 { "" } else { "s" },
            1e3 / median
        );
        medians.push(median);
    }
    if let Some(one) = medians.first() {
        println!("  a case on 1 worker against its flight alone: {:.2}x the time", flights / one);
    }
    if let [one, many] = medians[..] {
        println!("  speed-up {n} against 1: {:.2}x", many / one);
    }
    Ok(ExitCode::SUCCESS)
}
