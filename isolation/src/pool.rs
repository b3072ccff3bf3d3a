//! Many independent jobs (the cases of a sweep or a study) in a few worker processes, each
//! under its own [`Supervisor`]. A job that crashes, hangs or errors ends as a failed job with
//! a message naming instance, call and time; its worker is replaced and the other jobs go on.
//!
//! A worker is started once and then fed job numbers on its standard input, one a line, the
//! next only when the last one has answered; so the FMUs load once per worker, not per job,
//! and a crash costs exactly the job it happened in. Job `i` is the same computation whatever
//! worker runs it, so results do not depend on the number of workers.
//!
//! The first SIGINT or SIGTERM stops the pool: the running jobs are stopped, no job starts
//! after it, and [`Pool::run`] returns the signal; the jobs that did not end get no answer.

use std::io::BufRead;
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex};

use quadfmi_fmi_import::error::{Error, ErrorKind, Result};

use super::channel::Channel;
use super::ring::Producer;
use super::rows::{decode_names, UNITS};
use super::supervisor::{interruption, CatchInterruptions, Flow, Limits, Supervisor};

/// A job answered: its number, then the job's own bytes.
pub const JOB_DONE: u32 = 8;
/// A job failed: its number, then the message (UTF-8).
pub const JOB_FAILED: u32 = 9;
/// The variable through which a worker learns its channel file.
pub const CHANNEL_ENV: &str = "QUADFMI_WORKER_CHANNEL";

/// How a job ended.
#[derive(Debug, Clone, PartialEq)]
pub enum JobEnd {
    /// It answered with these bytes.
    Done(Vec<u8>),
    /// It failed: an error it reported, or a crash, an exit or a time limit, described.
    Failed(String),
}

/// Worker processes and the limits on each job.
#[derive(Debug, Clone, Copy)]
pub struct Pool {
    /// Worker processes at once.
    pub workers: usize,
    /// Limits on each job ([`Limits::run`] counts from the job's start) and each call.
    pub limits: Limits,
    /// Ring size per worker, bytes (a power of two).
    pub capacity: usize,
}

impl Pool {
    /// Runs `jobs` (taken one by one as workers are free) in worker processes made by
    /// `command` (which must end up calling [`serve`]) and calls `on_end` once per job, from the pool's threads, as each ends.
    /// Returns the signal (SIGINT or SIGTERM) that interrupted the pool, if one did: then
    /// `on_end` was not called for the jobs that were running or had not started. Errs only
    /// when the pool itself cannot work (a worker cannot be started).
    pub fn run(
        &self,
        jobs: impl IntoIterator<Item = usize, IntoIter: Send>,
        command: &(dyn Fn() -> Command + Sync),
        on_end: &(dyn Fn(usize, JobEnd) + Sync),
    ) -> Result<Option<i32>> {
        // Caught for the whole pool, so that a signal between two runs is not lost either.
        let _signals = CatchInterruptions::install();
        let queue = Mutex::new(jobs.into_iter());
        let next = || if interruption().is_some() { None } else { queue.lock().ok().and_then(|mut q| q.next()) };
        let results: Vec<Result<()>> = std::thread::scope(|s| {
            let handles: Vec<_> =
                (0..self.workers.max(1)).map(|_| s.spawn(|| self.work(&next, command, on_end))).collect();
            handles
                .into_iter()
                .map(|h| h.join().unwrap_or_else(|_| Err(Error::new(ErrorKind::Usage, "a pool thread panicked"))))
                .collect()
        });
        results.into_iter().collect::<Result<()>>()?;
        Ok(interruption())
    }

    /// One worker slot: starts a worker, feeds it jobs until none are left, and replaces it
    /// whenever it dies in a job.
    fn work(
        &self,
        next: &(dyn Fn() -> Option<usize> + Sync),
        command: &(dyn Fn() -> Command + Sync),
        on_end: &(dyn Fn(usize, JobEnd) + Sync),
    ) -> Result<()> {
        let mut first = next();
        while let Some(job) = first.take() {
            let supervisor = Supervisor::new(self.capacity)?;
            let mut cmd = command();
            cmd.env(CHANNEL_ENV, supervisor.channel_path()).stdin(Stdio::piped());
            let mut current = Some(job);
            let mut units: Vec<String> = Vec::new();
            let report =
                supervisor.run(&mut cmd, self.limits, format!("{job}\n").as_bytes(), &mut |tag, payload, input| {
                    match tag {
                        UNITS => units = decode_names(payload)?.to_vec(),
                        JOB_DONE | JOB_FAILED => {
                            let (index, rest) =
                                payload.split_first_chunk::<8>().ok_or_else(|| bad_answer("too short"))?;
                            let index = u64::from_le_bytes(*index) as usize;
                            if current != Some(index) {
                                return Err(bad_answer(&format!("job {index} answered while {current:?} was running")));
                            }
                            let end = if tag == JOB_DONE {
                                JobEnd::Done(rest.to_vec())
                            } else {
                                JobEnd::Failed(String::from_utf8_lossy(rest).into_owned())
                            };
                            on_end(index, end);
                            units.clear();
                            current = next();
                            match current {
                                Some(i) => input.send(format!("{i}\n").as_bytes())?,
                                None => input.close(),
                            }
                            return Ok(Flow::RestartClock);
                        }
                        _ => {}
                    }
                    Ok(Flow::Continue)
                })?;
            if let Some(job) = current {
                if interruption().is_some() {
                    break;
                }
                let message = report.describe(&units).unwrap_or_else(|| {
                    format!("the worker process ended (exit code {}) without answering", report.exit_code())
                });
                on_end(job, JobEnd::Failed(message));
                first = next();
            }
        }
        Ok(())
    }
}

fn bad_answer(why: &str) -> Error {
    Error::new(ErrorKind::Usage, format!("a worker process answered out of turn: {why}"))
}

/// The worker's side: opens the channel named by [`CHANNEL_ENV`], runs `job` for every job
/// number read from standard input and answers each, until the input ends.
pub fn serve(mut job: impl FnMut(usize, &Arc<Channel>) -> std::result::Result<Vec<u8>, String>) -> Result<()> {
    let path = std::env::var_os(CHANNEL_ENV).ok_or_else(|| {
        Error::new(ErrorKind::Usage, format!("a worker needs {CHANNEL_ENV} (it is started by a pool)"))
    })?;
    let channel = Arc::new(Channel::open(std::path::Path::new(&path))?);
    crate::allocator::keep_freed_memory();
    for line in std::io::stdin().lock().lines() {
        let line = line.map_err(|e| Error::new(ErrorKind::Io, format!("cannot read the next job: {e}")))?;
        let index: u64 =
            line.trim().parse().map_err(|_| Error::new(ErrorKind::Usage, format!("'{line}' is not a job number")))?;
        let (tag, answer) = match job(index as usize, &channel) {
            Ok(bytes) => (JOB_DONE, bytes),
            Err(message) => (JOB_FAILED, message.into_bytes()),
        };
        Producer::new(&channel).push(tag, &[&index.to_le_bytes(), &answer])?;
    }
    channel.mark_finished();
    Ok(())
}

#[cfg(test)]
mod tests {
    //! Workers are this test binary itself: the `worker_role` test serves jobs when started
    //! with `POOL_TEST_WORKER` set. Job `i` answers `i²`, except job 3, which does what the
    //! variable says.
    use super::*;
    use crate::breadcrumb::Call;
    use crate::rows::announce_units;
    use std::time::Duration;

    const ROLE: &str = "POOL_TEST_WORKER";

    #[test]
    fn worker_role() {
        let Ok(role) = std::env::var(ROLE) else { return };
        serve(|i, channel| {
            announce_units(channel, &["plant".into(), "ctrl".into()]).map_err(|e| e.to_string())?;
            if i == 3 {
                channel.enter(Some(0), 2, Call::DoStep, 0.5);
                match role.as_str() {
                    // SAFETY: the worker dies by the signal, as with a crashing FMU.
                    "segv" => unsafe {
                        libc::signal(libc::SIGSEGV, libc::SIG_DFL);
                        libc::raise(libc::SIGSEGV);
                    },
                    "hang" => std::thread::sleep(Duration::from_secs(3600)),
                    "error" => return Err("plant.m = -1: must be > 0".into()),
                    _ => {}
                }
                channel.leave();
            }
            Ok(((i * i) as u64).to_le_bytes().to_vec())
        })
        .unwrap();
        std::process::exit(0);
    }

    fn run_pool(role: &str, workers: usize) -> Vec<(usize, JobEnd)> {
        let pool = Pool {
            workers,
            limits: Limits { run: Some(Duration::from_secs(60)), call: Some(Duration::from_millis(500)) },
            capacity: 1 << 16,
        };
        let ends = Mutex::new(Vec::new());
        let command = || {
            let mut c = Command::new(std::env::current_exe().unwrap());
            c.args(["--exact", "pool::tests::worker_role", "--test-threads=1", "--quiet"])
                .env(ROLE, role)
                .stdout(Stdio::null())
                .stderr(Stdio::null());
            c
        };
        assert_eq!(pool.run(0..8, &command, &|i, end| ends.lock().unwrap().push((i, end))).unwrap(), None);
        let mut ends = ends.into_inner().unwrap();
        ends.sort_by_key(|(i, _)| *i);
        ends
    }

    fn square(i: usize) -> JobEnd {
        JobEnd::Done(((i * i) as u64).to_le_bytes().to_vec())
    }

    #[test]
    fn every_job_answers_once_whatever_the_number_of_workers() {
        for workers in [1, 2] {
            let ends = run_pool("ok", workers);
            assert_eq!(ends, (0..8).map(|i| (i, square(i))).collect::<Vec<_>>(), "{workers} workers");
        }
    }

    #[test]
    fn a_crashing_job_fails_alone_and_names_the_call() {
        let ends = run_pool("segv", 2);
        assert_eq!(ends.len(), 8);
        for (i, end) in &ends {
            match (i, end) {
                (3, JobEnd::Failed(m)) => assert_eq!(m, "instance 'plant' in fmi2DoStep at t = 0.5: the process crashed (signal 11, SIGSEGV, invalid memory access)"),
                (3, other) => panic!("job 3 ended {other:?}"),
                (i, end) => assert_eq!(end, &square(*i)),
            }
        }
    }

    #[test]
    fn a_hung_job_is_stopped_and_an_erring_job_keeps_its_message() {
        let hung = run_pool("hang", 1);
        assert_eq!(
            hung[3].1,
            JobEnd::Failed(
                "instance 'plant' in fmi2DoStep at t = 0.5: the call did not return within 0.5 s (stopped)".into()
            )
        );
        assert!(hung.iter().filter(|(i, _)| *i != 3).all(|(i, e)| *e == square(*i)));
        let erring = run_pool("error", 1);
        assert_eq!(erring[3].1, JobEnd::Failed("plant.m = -1: must be > 0".into()));
    }
}
