//! `quadfmi sweep`: the SR runs repeated over wind/noise seeds (and optionally a range of
//! controller model error), with mean, standard deviation and 5/50/95 percentiles of every
//! index and the number of diverged and failed runs.
//!
//! By default the cases run in worker processes (`quadfmi_isolation::pool`): a case
//! whose FMU crashes or hangs past `--timeout` is a failed case with its message, and the
//! others finish. `--in-process` runs them in threads of this process instead (a crash then
//! ends the sweep).
//!
//! Ctrl-C (SIGINT) or SIGTERM stops a sweep in worker processes: the running cases are
//! stopped, no other starts, and the report of the finished cases is written, naming the
//! cases that did not run; the exit status is then 128 + the signal.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Mutex;

use quadfmi_experiment::sweep::{
    cases, fly_case, run_sweep, sr_scenarios, summarise, to_csv, to_markdown, CaseResult, SweepCase, SweepGroup,
    SweepPlan,
};
use quadfmi_experiment::Scenario;
use quadfmi_isolation::pool::{self, JobEnd, Pool};
use quadfmi_isolation::rows::announce_units;
use quadfmi_isolation::supervisor::signal_name;
use quadfmi_master::Observer;
use quadfmi_system::System;

use super::scenario_args::ScenarioArgs;
use super::{print_out, CommandResult};
use crate::progress::ProgressBar;

/// Arguments of `quadfmi sweep`.
#[derive(clap::Args)]
#[command(after_help = "\
Examples:
  quadfmi sweep                                 20 seeds of both SR runs
  quadfmi sweep --seeds 100 --threads 8
  quadfmi sweep --seeds 10 --model-scale 1.0:1.6:4  controller model at 1.0, 1.2, 1.4, 1.6x")]
pub struct Args {
    /// Number of seeds.
    #[arg(long, default_value_t = 20)]
    seeds: u32,
    /// First seed.
    #[arg(long, default_value_t = 1)]
    first_seed: i64,
    /// Controller mass and inertia scale as LOW:HIGH:COUNT (default: the scenarios' 1.2).
    #[arg(long, value_parser = parse_range)]
    model_scale: Option<(f64, f64, usize)>,
    /// Folder for sweep.md and sweep.csv.
    #[arg(long, default_value = "report")]
    out: PathBuf,
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// No progress bar.
    #[arg(short, long)]
    quiet: bool,
    /// Stop a case after this many seconds of wall time; it then counts as failed.
    #[arg(long, value_name = "SECONDS", value_parser = super::run::positive_seconds)]
    timeout: Option<f64>,
    /// Take an FMU call that has not returned after this many seconds as hung.
    #[arg(long, value_name = "SECONDS", default_value_t = 300.0, value_parser = super::run::positive_seconds)]
    call_timeout: f64,
    /// Run the cases in threads of this process instead of worker processes: a crashing
    /// FMU then ends the sweep; no time limits.
    #[arg(long, conflicts_with = "timeout")]
    in_process: bool,
}

/// Why a `LOW:HIGH:COUNT` range is refused.
#[derive(Debug, PartialEq)]
enum RangeError {
    /// Not three parts separated by `:`.
    Shape,
    /// A bound is not a number.
    Bound(String),
    /// The count is not a whole number.
    Count(String),
    /// The numbers are out of order, not positive, or the count is zero.
    Values,
}

impl std::fmt::Display for RangeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RangeError::Shape => write!(f, "expected LOW:HIGH:COUNT, e.g. 1.0:1.6:4"),
            RangeError::Bound(text) => write!(f, "'{text}' is not a number"),
            RangeError::Count(text) => write!(f, "'{text}' is not a count"),
            RangeError::Values => write!(f, "need 0 < LOW <= HIGH and COUNT >= 1"),
        }
    }
}

impl std::error::Error for RangeError {}

/// Parses `LOW:HIGH:COUNT`.
fn parse_range(text: &str) -> Result<(f64, f64, usize), RangeError> {
    let parts: Vec<&str> = text.split(':').collect();
    let [lo, hi, n] = parts.as_slice() else { return Err(RangeError::Shape) };
    let lo: f64 = lo.trim().parse().map_err(|_| RangeError::Bound(lo.to_string()))?;
    let hi: f64 = hi.trim().parse().map_err(|_| RangeError::Bound(hi.to_string()))?;
    let n: usize = n.trim().parse().map_err(|_| RangeError::Count(n.to_string()))?;
    if n == 0 || !(lo > 0.0 && hi >= lo && hi.is_finite()) {
        return Err(RangeError::Values);
    }
    Ok((lo, hi, n))
}

/// Runs the command (or, started by the pool of a sweep, serves its cases).
pub fn run(args: &Args) -> CommandResult {
    let setup = args.scenario.setup()?;
    let systems = sr_scenarios().iter().map(|s| setup.load(s).map(|sys| (*s, sys))).collect::<Result<Vec<_>, _>>()?;
    let plan = plan(args);
    if std::env::var_os(pool::CHANNEL_ENV).is_some() {
        return serve_cases(&systems, &plan);
    }
    let bar = Mutex::new(ProgressBar::new(!args.quiet && std::io::stderr().is_terminal()));
    let progress = |done: usize, total: usize| {
        if let Ok(mut b) = bar.lock() {
            b.progress(done as u64, total as u64);
        }
    };
    let started = std::time::Instant::now();
    let Finished { groups, interrupted } = if args.in_process {
        Finished { groups: run_sweep(&systems, &plan, &progress)?, interrupted: None }
    } else {
        run_in_workers(args, &plan, &progress)?
    };
    if let Ok(mut b) = bar.lock() {
        b.clear();
    }
    let markdown = to_markdown(&groups);
    print_out(&markdown)?;
    std::fs::create_dir_all(&args.out)?;
    let header = format!(
        "# Robustness sweep\n\nThe SR runs over seeds {}..={} ({} {}, {:.1} s). Divergence: an FMU error (e.g. a non-finite state), a non-finite signal, or a position error above {} m. Failed: a run that could not be flown (an FMU crashed or hung, or the run could not be set up).\n\n",
        plan.seeds.first().copied().unwrap_or(0),
        plan.seeds.last().copied().unwrap_or(0),
        plan.threads,
        if args.in_process { "threads" } else { "worker processes" },
        started.elapsed().as_secs_f64(),
        quadfmi_experiment::run::DIVERGENCE_ERROR
    );
    let note = interrupted.as_ref().map(|i| i.note()).unwrap_or_default();
    std::fs::write(args.out.join("sweep.md"), header + &note + &markdown)?;
    std::fs::write(args.out.join("sweep.csv"), to_csv(&groups))?;
    if let Some(i) = &interrupted {
        eprintln!(
            "interrupted ({}): {} of {} cases did not run; wrote the finished ones to {}",
            signal_name(i.signal),
            i.unfinished.len(),
            i.total,
            args.out.join("sweep.md").display()
        );
        return Ok(ExitCode::from((128 + i.signal).clamp(0, 255) as u8));
    }
    let failed: usize = groups.iter().map(|g| g.failed.len()).sum();
    if !args.quiet {
        eprintln!(
            "{} runs in {:.1} s, {failed} failed; wrote {}",
            groups.iter().map(|g| g.runs).sum::<usize>(),
            started.elapsed().as_secs_f64(),
            args.out.join("sweep.md").display()
        );
    }
    Ok(if failed == 0 { ExitCode::SUCCESS } else { ExitCode::from(2) })
}

/// The plan the arguments describe.
fn plan(args: &Args) -> SweepPlan {
    let model_scales = match args.model_scale {
        None => Vec::new(),
        Some((lo, _, 1)) => vec![lo],
        Some((lo, hi, n)) => (0..n).map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64).collect(),
    };
    SweepPlan {
        seeds: (0..args.seeds as i64).map(|i| args.first_seed + i).collect(),
        model_scales,
        stop: args.scenario.duration,
        threads: args.scenario.threads(),
    }
}

/// The summary of the cases that ran, and what stopped the others, if anything did.
struct Finished {
    groups: Vec<SweepGroup>,
    interrupted: Option<Interrupted>,
}

/// A sweep stopped by a signal.
struct Interrupted {
    signal: i32,
    /// The cases that were stopped or never started, in plan order.
    unfinished: Vec<SweepCase>,
    /// All cases of the plan.
    total: usize,
}

impl Interrupted {
    /// The paragraph of `sweep.md` that says so.
    fn note(&self) -> String {
        let mut groups: Vec<(String, Vec<String>)> = Vec::new();
        for case in &self.unfinished {
            let scale = case.model_scale.map(|k| format!(" (controller model at {k:.3}x)")).unwrap_or_default();
            let name = format!("{}{scale}", case.scenario.label());
            match groups.iter_mut().find(|(n, _)| *n == name) {
                Some((_, seeds)) => seeds.push(case.seed.to_string()),
                None => groups.push((name, vec![case.seed.to_string()])),
            }
        }
        let list: Vec<String> =
            groups.iter().map(|(name, seeds)| format!("{name} seeds {}", seeds.join(", "))).collect();
        format!(
            "**Interrupted** ({}) with {} of {} cases finished; the figures below are of those. Cases that did not run (stopped, or never started): {}.\n\n",
            signal_name(self.signal),
            self.total - self.unfinished.len(),
            self.total,
            list.join("; ")
        )
    }
}

/// The cases in worker processes, each this command again (see [`serve_cases`]).
fn run_in_workers(
    args: &Args,
    plan: &SweepPlan,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Finished, Box<dyn std::error::Error>> {
    let all = cases(plan);
    let results: Mutex<Vec<Option<CaseResult>>> = Mutex::new(vec![None; all.len()]);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let workers = Pool {
        workers: plan.threads,
        limits: crate::supervised::limits(args.timeout, Some(args.call_timeout)),
        capacity: 1 << 16,
    };
    let exe = std::env::current_exe()?;
    let command = || {
        let mut c = std::process::Command::new(&exe);
        c.args(std::env::args_os().skip(1));
        c
    };
    let signal = workers.run(0..all.len(), &command, &|i, end| {
        let result = match end {
            JobEnd::Done(bytes) => CaseResult::decode(&bytes),
            JobEnd::Failed(message) => CaseResult::Failed(message),
        };
        if let Ok(mut r) = results.lock() {
            r[i] = Some(result);
        }
        progress(done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1, all.len());
    })?;
    let results = results.into_inner().unwrap_or_default();
    let (mut ran, mut outcomes, mut unfinished) = (Vec::new(), Vec::new(), Vec::new());
    for (case, result) in all.iter().zip(results) {
        match (result, signal) {
            (None, Some(_)) => unfinished.push(*case),
            // Without an interruption the pool answers every case.
            (result, _) => {
                ran.push(*case);
                outcomes.push(result.unwrap_or_else(|| CaseResult::Failed("the case was never run".into())));
            }
        }
    }
    let interrupted = signal.map(|signal| Interrupted { signal, unfinished, total: all.len() });
    Ok(Finished { groups: summarise(&ran, &outcomes), interrupted })
}

/// A worker of [`run_in_workers`]: flies the cases it is handed, noting its calls.
fn serve_cases(systems: &[(Scenario, System)], plan: &SweepPlan) -> CommandResult {
    let all = cases(plan);
    pool::serve(|i, channel| {
        let case = all.get(i).ok_or_else(|| format!("case {i} does not exist"))?;
        if let Some((_, system)) = systems.iter().find(|(s, _)| *s == case.scenario) {
            announce_units(channel, &system.unit_names()).map_err(|e| e.to_string())?;
        }
        Ok(fly_case(systems, plan, case, Some(channel.clone())).encode())
    })?;
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_parse_and_bad_ones_are_refused() {
        assert_eq!(parse_range("1.0:1.6:4"), Ok((1.0, 1.6, 4)));
        assert_eq!(parse_range("1.0:1.6"), Err(RangeError::Shape));
        assert_eq!(parse_range("1.6:1.0:3"), Err(RangeError::Values));
        assert_eq!(parse_range("1:2:0"), Err(RangeError::Values));
        assert_eq!(parse_range("a:2:3"), Err(RangeError::Bound("a".into())));
        assert_eq!(parse_range("1:2:x"), Err(RangeError::Count("x".into())));
    }
}
