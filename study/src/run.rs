//! Running cases: one case is one execution of its system with the case's start values,
//! its metrics computed as the rows arrive (no series kept but those of `keep_series`). Cases run in threads of this process or in worker
//! processes of `quadfmi_isolation::pool`; a case that errs, crashes or exceeds its
//! time limit is a row saying so, and the others go on.

use std::path::PathBuf;
use std::process::Command;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use quadfmi_fmi_import::{Error, ErrorKind, Result};
use quadfmi_isolation::pool::{self, JobEnd, Pool};
use quadfmi_isolation::rows::announce_units;
use quadfmi_isolation::supervisor::{interruption, CatchInterruptions};
use quadfmi_isolation::{Channel, Limits};
use quadfmi_master::{CsvRecorder, Observer};
use quadfmi_system::BuildOptions;

use crate::streaming::StreamingMetrics;
use crate::study::{first_difference, Input, Study};
use crate::table::{Row, Status};

/// The variable through which a run tells its worker processes the inputs it loaded (a line
/// per input: hash, what, path), so that a worker that loaded other ones (a study file edited
/// during the run) refuses its cases instead of mixing rows of two studies in one table.
pub const INPUTS_ENV: &str = "QUADFMI_STUDY_INPUTS";

/// How a worker's refusal starts, so that the run stops instead of taking it as a failed case.
const REFUSED: &str = "study worker refused: ";

fn inputs_text(inputs: &[Input]) -> String {
    inputs.iter().map(|i| format!("{:016x}\t{}\t{}\n", i.hash, i.what, i.path.display())).collect()
}

fn parse_inputs(text: &str) -> Vec<Input> {
    text.lines()
        .filter_map(|l| {
            let mut parts = l.splitn(3, '\t');
            let hash = u64::from_str_radix(parts.next()?, 16).ok()?;
            Some(Input { hash, what: parts.next()?.to_string(), path: PathBuf::from(parts.next()?) })
        })
        .collect()
}

/// How each case runs.
#[derive(Clone, Debug, Default)]
pub struct CaseOptions {
    /// Stop a case after this much wall time (it is then a `timeout` row).
    pub timeout: Option<Duration>,
    /// Where the series of the cases the study keeps are written (`case-<i>.csv`); none
    /// are kept without it.
    pub series_dir: Option<PathBuf>,
}

/// Where cases run.
pub enum Workers<'a> {
    /// Threads of this process: no start-up cost, but an FMU that crashes ends the process,
    /// and a time limit can stop a case only between two recorded rows.
    Threads(usize),
    /// Worker processes (each `command`, which must end in [`serve`]): an FMU that crashes
    /// or hangs costs only its case.
    Processes {
        /// Worker processes at once.
        workers: usize,
        /// Makes the command that starts one worker.
        command: &'a (dyn Fn() -> Command + Sync),
    },
}

/// Stops a run whose wall time is up, or that Ctrl-C interrupted (in threads), between two rows.
struct Deadline {
    at: Option<Instant>,
    hit: bool,
}

impl Observer for Deadline {
    fn start(&mut self, _columns: &quadfmi_master::ColumnNames) -> Result<()> {
        Ok(())
    }

    fn record(&mut self, _time: f64, _values: &[f64]) -> Result<()> {
        if self.at.is_some_and(|at| Instant::now() > at) {
            self.hit = true;
            return Err(Error::new(ErrorKind::Usage, "the time limit of the case is up"));
        }
        if interruption().is_some() {
            return Err(Error::new(ErrorKind::Usage, "interrupted"));
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

impl Study {
    /// Runs case `index` in this process and returns its row; never errs (a failure is the
    /// row's status). `watch` is the channel of a supervised worker.
    pub fn run_case(&self, index: u64, options: &CaseOptions, watch: Option<Arc<Channel>>) -> Row {
        let started = Instant::now();
        let case = match self.case(index) {
            Ok(c) => c,
            Err(e) => return Row::failed(index, Vec::new(), Status::Failed, e.to_string(), None),
        };
        let build = BuildOptions {
            stop: self.stop(),
            starts: case.starts.clone(),
            watch,
            threads: Some(1),
            ..BuildOptions::default()
        };
        let mut metrics = StreamingMetrics::new(self.metrics());
        let mut deadline = Deadline { at: options.timeout.map(|t| started + t), hit: false };
        let series = match (&options.series_dir, self.keeps_series(index)) {
            (Some(dir), true) => {
                let created = std::fs::create_dir_all(dir)
                    .map_err(|e| Error::io(dir, "cannot create", e))
                    .and_then(|()| CsvRecorder::create(&dir.join(format!("case-{index}.csv"))));
                match created {
                    Ok(csv) => Some(csv),
                    Err(e) => return Row::failed(index, case.values, Status::Failed, e.to_string(), None),
                }
            }
            _ => None,
        };
        let system = &self.systems()[case.system];
        let mut series = series;
        let mut observers: Vec<&mut dyn Observer> = vec![&mut metrics, &mut deadline];
        if let Some(csv) = series.as_mut() {
            observers.push(csv);
        }
        let result = match self.warm_starts() {
            Some(warm) => {
                let build = BuildOptions { starts: Vec::new(), ..build };
                warm.run_case(case.system, system, &case.starts, &build, &mut observers)
            }
            None => system.instantiate(&build).and_then(|execution| execution.run(&mut observers).map(|_| ())),
        };
        drop(observers);
        let wall = Some(started.elapsed().as_secs_f64());
        if let Err(e) = result {
            let status = match (deadline.hit, e.kind()) {
                (true, _) => Status::Timeout,
                (false, ErrorKind::Limit) => Status::Limit,
                (false, _) => Status::Failed,
            };
            let message = if deadline.hit {
                format!(
                    "the case did not finish within {} s (stopped at t = {})",
                    options.timeout.unwrap_or_default().as_secs_f64(),
                    metrics.last_time().unwrap_or(0.0)
                )
            } else {
                e.to_string()
            };
            return Row::failed(index, case.values, status, message, wall);
        }
        match metrics.values() {
            Ok(metrics) => Row {
                case: index,
                parameters: case.values,
                metrics,
                status: Status::Ok,
                message: String::new(),
                wall_time: Some(started.elapsed().as_secs_f64()),
            },
            Err(m) => Row::failed(index, case.values, Status::Failed, m, wall),
        }
    }

    /// The flight of case `index` alone, for benchmarks: its system built with the case's
    /// start values and run to the end with no observer (no metric, no deadline, no series).
    pub fn fly_case(&self, index: u64) -> Result<()> {
        let case = self.case(index)?;
        let build = BuildOptions { stop: self.stop(), starts: case.starts, ..BuildOptions::default() };
        self.systems()[case.system].instantiate(&build)?.run(&mut []).map(|_| ())
    }

    /// Runs `cases` (taken one by one as workers are free) on `workers` and calls `on_row` with each row as it ends (from the
    /// workers' threads, in any order). Returns the signal (SIGINT, SIGTERM) that stopped
    /// the run, if one did: the cases that had not ended then get no row. Errs only when the
    /// workers cannot work at all (a worker process cannot be started).
    pub fn run_cases(
        &self,
        cases: impl Iterator<Item = u64> + Send,
        workers: &Workers,
        options: &CaseOptions,
        on_row: &(dyn Fn(Row) + Sync),
    ) -> Result<Option<i32>> {
        match workers {
            Workers::Threads(n) => Ok(self.run_in_threads(cases, *n, options, on_row)),
            Workers::Processes { workers, command } => {
                let pool = Pool {
                    workers: *workers,
                    limits: Limits { run: options.timeout, call: options.timeout },
                    capacity: 1 << 16,
                };
                let columns = self.columns();
                let inputs = inputs_text(self.inputs());
                let command = || {
                    let mut c = command();
                    c.env(INPUTS_ENV, &inputs);
                    c
                };
                // A worker that refuses stops the run: no more cases start, the error is the run's.
                let refused: Mutex<Option<String>> = Mutex::new(None);
                let stop = AtomicBool::new(false);
                let cases = cases.take_while(|_| !stop.load(Ordering::Relaxed));
                let signal = pool.run(cases.map(|c| c as usize), &command, &|i, end| {
                    let case = i as u64;
                    if let JobEnd::Failed(m) = &end {
                        if let Some(why) = m.strip_prefix(REFUSED) {
                            stop.store(true, Ordering::Relaxed);
                            if let Ok(mut r) = refused.lock() {
                                r.get_or_insert_with(|| why.to_string());
                            }
                            return;
                        }
                    }
                    let row = match end {
                        JobEnd::Done(bytes) => Row::from_csv(&String::from_utf8_lossy(&bytes), &columns)
                            .unwrap_or_else(|m| {
                                self.failed_row(case, Status::Failed, format!("a worker answered a malformed row: {m}"))
                            }),
                        // The pool's words for its time limits (see the supervisor's report).
                        JobEnd::Failed(m)
                            if m.contains("did not finish within") || m.contains("did not return within") =>
                        {
                            self.failed_row(case, Status::Timeout, m)
                        }
                        JobEnd::Failed(m) => self.failed_row(case, Status::Failed, m),
                    };
                    on_row(row);
                })?;
                match refused.into_inner().ok().flatten() {
                    Some(why) => {
                        Err(Error::new(ErrorKind::Usage, format!("a worker process refused its cases: {why}")))
                    }
                    None => Ok(signal),
                }
            }
        }
    }

    /// A row for a case that ended without its own answer (its worker died or was stopped).
    fn failed_row(&self, case: u64, status: Status, message: String) -> Row {
        let parameters = self.case(case).map(|c| c.values).unwrap_or_default();
        Row::failed(case, parameters, status, message, None)
    }

    fn run_in_threads(
        &self,
        cases: impl Iterator<Item = u64> + Send,
        threads: usize,
        options: &CaseOptions,
        on_row: &(dyn Fn(Row) + Sync),
    ) -> Option<i32> {
        let _signals = CatchInterruptions::install();
        let left = cases.size_hint().1.unwrap_or(usize::MAX);
        let queue = Mutex::new(cases);
        let panicked = AtomicBool::new(false);
        std::thread::scope(|s| {
            for _ in 0..threads.clamp(1, left.max(1)) {
                s.spawn(|| loop {
                    if interruption().is_some() {
                        break;
                    }
                    let Some(case) = queue.lock().ok().and_then(|mut q| q.next()) else { break };
                    let row =
                        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.run_case(case, options, None)))
                            .unwrap_or_else(|_| {
                                panicked.store(true, Ordering::Relaxed);
                                self.failed_row(case, Status::Failed, format!("case {case} panicked"))
                            });
                    // A case stopped by the signal is not finished: it gets no row.
                    if interruption().is_some() && row.status != Status::Ok {
                        break;
                    }
                    on_row(row);
                });
            }
        });
        interruption()
    }
}

/// A worker process's side of [`Workers::Processes`]: runs the case numbers read from
/// standard input and answers each with its row as CSV, until the input ends. A worker whose
/// inputs are not those of the run that started it ([`INPUTS_ENV`]: a file changed between the
/// two loads) refuses every case, naming the file, and the run stops with that error.
pub fn serve(study: &Study, options: &CaseOptions) -> Result<()> {
    if let Some(theirs) = std::env::var_os(INPUTS_ENV) {
        let theirs = parse_inputs(&theirs.to_string_lossy());
        if let Some(difference) = first_difference(study.inputs(), &theirs) {
            return refuse(&format!(
                "it loaded other inputs than the run that started it: {difference}; was a file edited during the run?"
            ));
        }
    }
    pool::serve(|i, channel| {
        let case = study.case(i as u64).map_err(|e| e.to_string())?;
        announce_units(channel, &study.systems()[case.system].unit_names()).map_err(|e| e.to_string())?;
        Ok(study.run_case(i as u64, options, Some(channel.clone())).to_csv(&study.columns()).into_bytes())
    })
}

/// A worker process that cannot serve the run that started it (it could not load the study,
/// or loaded other inputs): answers every case with `why`, which stops the run with it.
pub fn refuse(why: &str) -> Result<()> {
    pool::serve(|_, _| Err(format!("{REFUSED}{why}")))
}
