//! `quadfmi run`: load a system, run it, stream the CSV, print a summary. By default the run
//! happens in a supervised child process (see `crate::supervised`), so that an FMU that
//! crashes or hangs costs no recorded row; `--in-process` runs it here.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use quadfmi_fmi_import::log::{stderr_sink, LogStatus};
use quadfmi_isolation::rows::{announce_units, RingObserver};
use quadfmi_isolation::{Call, Channel, Limits};
use quadfmi_master::{Algorithm, CsvRecorder, Limit, Observer, Profile, StatePoints};
use quadfmi_system::{is_ssp, BuildOptions, SspOptions, System};

use super::CommandResult;
use crate::progress::ProgressBar;
use crate::supervised;

/// Arguments of `quadfmi run`.
#[derive(clap::Args)]
#[command(after_help = "\
Examples:
  quadfmi run examples/bouncing_ball.toml
  quadfmi run truck.toml --algorithm jacobi --output truck.csv
  quadfmi run system.toml --stop 10 --quiet --timeout 60
  quadfmi run scenarios/geometric_sr.toml --limit plant.x=100 --limit plant.omega=0,1000
  quadfmi run demo.ssp --ssd SystemStructure2 --parameter-set initialValues
  quadfmi run scenarios/geometric_sr.toml --save-state-at 5 --state-out at5.state
  quadfmi run scenarios/geometric_sr.toml --from-state at5.state --output from5.csv")]
pub struct Args {
    /// The system description: TOML, or SSP (an .ssp archive, an .ssd file or a folder holding one).
    system: PathBuf,
    /// The SSD to run in an SSP archive or folder holding several (default: SystemStructure.ssd).
    #[arg(long, value_name = "NAME")]
    ssd: Option<String>,
    /// Apply only the SSP parameter sets of this name (default: every parameter binding).
    #[arg(long, value_name = "NAME")]
    parameter_set: Option<String>,
    /// Results file (CSV); default: the system's `output`, else `<system name>.csv` here.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Master algorithm, overriding the system file.
    #[arg(long, value_parser = ["default", "jacobi"])]
    algorithm: Option<String>,
    /// Stop time in seconds, overriding the system file.
    #[arg(long)]
    stop: Option<f64>,
    /// Threads to step the system's independent parts on, overriding the file's `threads`
    /// (default: one per core; results do not depend on it). A supervised run uses one.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=4096))]
    threads: Option<u32>,
    /// Step the whole system tick by tick, every unit visited at every tick, rather than its
    /// independent parts apart (the same results, more slowly; for comparing the two).
    #[arg(long)]
    tick_by_tick: bool,
    /// End the run with an error at the first recorded row where a variable is outside a range:
    /// `PATH=BOUND` for [-BOUND, BOUND], `PATH=MIN,MAX` otherwise; in place of the file's limit on PATH.
    #[arg(long = "limit", value_name = "PATH=RANGE", value_parser = parse_limit)]
    limits: Vec<(String, Limit)>,
    /// No progress bar and no summary.
    #[arg(short, long)]
    quiet: bool,
    /// Ask FMUs for debug logging and print all their messages.
    #[arg(short, long)]
    verbose: bool,
    /// Stop the run after this many seconds of wall time (set-up included).
    #[arg(long, value_name = "SECONDS", value_parser = positive_seconds)]
    timeout: Option<f64>,
    /// Take an FMU call that has not returned after this many seconds as hung and stop.
    #[arg(long, value_name = "SECONDS", default_value_t = 300.0, value_parser = positive_seconds)]
    call_timeout: f64,
    /// Run in this process instead of a supervised child: a crashing FMU then ends `quadfmi`
    /// without a word and loses the rows not yet written; no time limits.
    #[arg(long, conflicts_with = "timeout")]
    in_process: bool,
    /// Print where the run's time went: per unit and FMI function the calls, their total and
    /// mean time, and the master's own share (each call is then timed).
    #[arg(long)]
    profile: bool,
    /// Also write that profile as CSV to FILE (implies --profile).
    #[arg(long, value_name = "FILE")]
    profile_csv: Option<PathBuf>,
    /// Also write the results as an HTML page (3D replay and plots, `quadfmi view`), after
    /// the run, also when it failed (the page shows the rows recorded).
    #[arg(long, value_name = "FILE.html")]
    view: Option<PathBuf>,
    /// Save the state of the whole system (every unit's FMU state and the master's) at this
    /// time into `--state-out`, then go on; `--from-state` starts a run there.
    #[arg(long, value_name = "T", requires = "state_out")]
    save_state_at: Option<f64>,
    /// The file `--save-state-at` writes.
    #[arg(long, value_name = "FILE", requires = "save_state_at")]
    state_out: Option<PathBuf>,
    /// Start from a state saved by `--save-state-at` from a run of the same system, recording
    /// from its time on: the rows equal those of the run that saved it, bit for bit.
    #[arg(long, value_name = "FILE")]
    from_state: Option<PathBuf>,
}

/// A time limit in seconds: a number > 0 and below 1e9 ([`Limits::seconds`]).
pub fn positive_seconds(text: &str) -> Result<f64, String> {
    let seconds = text.trim().parse::<f64>().map_err(|_| format!("'{text}' is not a number of seconds"))?;
    Limits::seconds(seconds).map(|_| seconds)
}

/// `instance.variable=BOUND` or `instance.variable=MIN,MAX`.
fn parse_limit(text: &str) -> Result<(String, Limit), String> {
    let (path, range) = text.split_once('=').ok_or_else(|| format!("'{text}' is not PATH=BOUND or PATH=MIN,MAX"))?;
    let number = |s: &str| s.trim().parse::<f64>().map_err(|_| format!("'{s}' in '{text}' is not a number"));
    let limit = match range.split_once(',') {
        Some((min, max)) => Limit::new(number(min)?, number(max)?),
        None => Limit::symmetric(number(range)?),
    };
    Ok((path.trim().to_string(), limit.map_err(|m| format!("'{text}': {m}"))?))
}

/// Results larger than this (1 GiB) are announced with a warning before the run.
const LARGE_OUTPUT_BYTES: u64 = 1 << 30;

/// Runs the command.
pub fn run(args: &Args) -> CommandResult {
    match supervised::child_channel() {
        Some(channel) => {
            let channel = channel?;
            let result = run_here(args, Some(&channel));
            channel.mark_finished();
            result
        }
        None if args.in_process => run_here(args, None),
        None => {
            if args.threads.is_some_and(|n| n > 1) {
                eprintln!(
                    "warning: a supervised run steps on one thread, so that a crash is named by the one call in progress; --threads applies with --in-process"
                );
            }
            let limits = supervised::limits(args.timeout, Some(args.call_timeout));
            let (code, output) = supervised::supervise(limits)?;
            if let (Some(view), Some(output)) = (&args.view, output) {
                write_view(args, &output, view)?;
            }
            Ok(code)
        }
    }
}

/// The page of the run's results, with what the system file says of its vehicles.
fn write_view(args: &Args, output: &std::path::Path, view: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let toml = args.system.extension().is_some_and(|e| e == "toml");
    super::view::write_view(output, toml.then_some(args.system.as_path()), view)
}

/// Runs the system in this process; in a supervised child, rows go to the parent through
/// `channel` and every call into a unit is noted there.
fn run_here(args: &Args, channel: Option<&Arc<Channel>>) -> CommandResult {
    if let Some(channel) = channel {
        channel.enter(None, 0, Call::SetUp, 0.0);
    }
    let system = if is_ssp(&args.system) {
        System::load_ssp(
            &args.system,
            &SspOptions { ssd: args.ssd.clone(), parameter_set: args.parameter_set.clone() },
        )?
    } else if args.ssd.is_some() || args.parameter_set.is_some() {
        return Err(format!("{}: --ssd and --parameter-set apply to SSP files only", args.system.display()).into());
    } else {
        System::load(&args.system)?
    };
    let output = match (&args.output, system.output()) {
        (Some(o), _) => o.clone(),
        (None, Some(o)) => o,
        (None, None) => {
            let stem =
                args.system.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "results".into());
            PathBuf::from(format!("{stem}.csv"))
        }
    };
    let options = BuildOptions {
        algorithm: args.algorithm.as_deref().and_then(Algorithm::parse),
        stop: args.stop,
        starts: Vec::new(),
        limits: args.limits.clone(),
        log_sink: Some(stderr_sink(if args.verbose { LogStatus::Ok } else { LogStatus::Warning })),
        debug_logging: args.verbose,
        watch: channel.cloned(),
        threads: args.threads.map(|n| n as usize),
        tick_by_tick: args.tick_by_tick,
        profile: (args.profile || args.profile_csv.is_some()).then(Profile::new),
        ..BuildOptions::default()
    };
    let from_state = match &args.from_state {
        Some(path) => Some(std::fs::read(path).map_err(|e| format!("{}: cannot read the state: {e}", path.display()))?),
        None => None,
    };
    let execution = system.instantiate(&options)?;
    let size = execution.output_size();
    if size.bytes() > LARGE_OUTPUT_BYTES {
        eprintln!("warning: the results in {} will be large: {size}", output.display());
    }
    let results: Box<dyn Observer> = match channel {
        Some(channel) => {
            channel.leave();
            supervised::announce_output(channel, &output)?;
            announce_units(channel, &execution.unit_names())?;
            Box::new(RingObserver::new(channel))
        }
        None => Box::new(CsvRecorder::create(&output)?),
    };
    let show_progress = !args.quiet && std::io::stderr().is_terminal();
    let mut bar = ProgressBar::new(show_progress);
    let mut count = supervised::RowCount::default();
    let mut results = Noted { inner: results, failed: false };
    let profile = options.profile.clone();
    let started = std::time::Instant::now();
    let result = {
        let mut profiled;
        let recording: &mut dyn Observer = match &profile {
            Some(p) => {
                profiled = p.observe(&mut results);
                &mut profiled
            }
            None => &mut results,
        };
        let mut observers: Vec<&mut dyn Observer> = vec![recording, &mut count];
        if show_progress {
            observers.push(&mut bar);
        }
        let mut save = |bytes: &[u8]| save_state(args, &output, bytes);
        let points = StatePoints {
            from: from_state.as_deref(),
            save_at: args.save_state_at.map(|t| (t, &mut save as &mut dyn FnMut(&[u8]) -> _)),
        };
        execution.run_with_states(&mut observers, points)
    };
    let wall = started.elapsed();
    bar.clear();
    if let Some(profile) = &profile {
        let report = profile.report(wall);
        eprint!("{report}");
        if let Some(path) = &args.profile_csv {
            std::fs::write(path, report.to_csv())
                .map_err(|e| format!("{}: cannot write the profile: {e}", path.display()))?;
        }
    }
    let code: CommandResult = match result {
        Ok(summary) => {
            if !args.quiet {
                eprint!("{summary}");
                eprintln!("results: {}", output.display());
            }
            Ok(ExitCode::SUCCESS)
        }
        // In a supervised child the parent, which holds the rows, says what was written.
        Err(e) if channel.is_some() => Err(Box::new(e)),
        Err(e) => {
            eprintln!("error: {e}");
            // Rows handed to a results file that could not be written did not all reach it.
            if results.failed {
                eprintln!("results so far: {} is incomplete (writing it failed)", output.display());
            } else {
                eprintln!("{}", supervised::results_so_far(&output, count.started, count.rows, count.last_time));
            }
            Ok(ExitCode::FAILURE)
        }
    };
    if let (Some(view), None) = (&args.view, channel) {
        drop(results);
        if count.started {
            write_view(args, &output, view)?;
        }
    }
    code
}

/// Writes the state `bytes` into `--state-out`, through a partial file renamed at the end, so
/// that a failed write leaves no half state; refused onto the system or the results file.
fn save_state(args: &Args, output: &std::path::Path, bytes: &[u8]) -> quadfmi_fmi_import::Result<()> {
    use quadfmi_fmi_import::{Error, ErrorKind};
    let path = args.state_out.as_deref().expect("clap requires --state-out");
    let same = |other: &std::path::Path| {
        path == other || path.canonicalize().ok().is_some_and(|p| other.canonicalize().is_ok_and(|o| o == p))
    };
    if same(&args.system) || same(output) || args.from_state.as_deref().is_some_and(same) {
        let message = format!("{}: refusing to write the state over an input or the results", path.display());
        return Err(Error::new(ErrorKind::Usage, message));
    }
    let io = |e: std::io::Error| Error::new(ErrorKind::Io, format!("{}: cannot write the state: {e}", path.display()));
    let mut partial = path.as_os_str().to_owned();
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    let written = std::fs::write(&partial, bytes).and_then(|()| std::fs::rename(&partial, path));
    if let Err(e) = written {
        let _ = std::fs::remove_file(&partial);
        return Err(io(e));
    }
    Ok(())
}

/// The results observer, noting whether a call to it failed: the rows counted then did not
/// all reach the file.
struct Noted<'a> {
    inner: Box<dyn Observer + 'a>,
    failed: bool,
}

impl Noted<'_> {
    fn note<T>(&mut self, result: quadfmi_fmi_import::Result<T>) -> quadfmi_fmi_import::Result<T> {
        self.failed |= result.is_err();
        result
    }
}

impl Observer for Noted<'_> {
    fn start(&mut self, columns: &quadfmi_master::ColumnNames) -> quadfmi_fmi_import::Result<()> {
        let result = self.inner.start(columns);
        self.note(result)
    }

    fn record(&mut self, time: f64, values: &[f64]) -> quadfmi_fmi_import::Result<()> {
        let result = self.inner.record(time, values);
        self.note(result)
    }

    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        let result = self.inner.finish();
        self.note(result)
    }
}
