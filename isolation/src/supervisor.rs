//! The parent's side: start the child, drain its messages while it runs, watch its calls
//! against the time limits, and say how it ended — naming the instance, the call and the
//! simulation time when it did not end on its own.

use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, ExitStatus};
use std::sync::atomic::{AtomicI32, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::temp_dir::TempDir;

use super::breadcrumb::{Call, Crumb};
use super::channel::Channel;
use super::ring::Consumer;

/// Time limits on the child; `None` means none.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Limits {
    /// The whole run, set-up included.
    pub run: Option<Duration>,
    /// Any one call into a unit.
    pub call: Option<Duration>,
}

impl Limits {
    /// The longest limit, 1e9 s (about 31 years): a limit is added to the clock's instants,
    /// which hold later ones only on some systems.
    pub const MAX_SECONDS: f64 = 1e9;

    /// A limit of `seconds`, which must be a number > 0 and below [`Limits::MAX_SECONDS`].
    pub fn seconds(seconds: f64) -> std::result::Result<Duration, String> {
        if seconds > 0.0 && seconds < Limits::MAX_SECONDS {
            return Ok(Duration::from_secs_f64(seconds));
        }
        Err(format!("a time limit is a number of seconds > 0 and below 1e9, not {seconds:?}"))
    }
}

/// How the child ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ending {
    /// It ended on its own with this exit code (0: success; otherwise it reported its error).
    Finished {
        /// The exit code.
        code: i32,
    },
    /// It exited from inside a call (an FMU called `exit`), without finishing.
    Exited {
        /// The exit code.
        code: i32,
    },
    /// A signal killed it: a crash (SIGSEGV, SIGABRT...) or an interruption (SIGINT, SIGTERM).
    Signaled {
        /// The signal.
        signal: i32,
    },
    /// The whole run exceeded [`Limits::run`]; it was killed.
    RunTimedOut {
        /// The limit.
        limit: Duration,
    },
    /// One call exceeded [`Limits::call`]; it was killed.
    CallTimedOut {
        /// The limit.
        limit: Duration,
    },
}

/// What the supervisor saw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Report {
    /// How the child ended.
    pub ending: Ending,
    /// The call in progress (or the last one) when it ended.
    pub crumb: Crumb,
}

impl Report {
    /// Whether the child ended on its own (successfully or with an error it reported).
    pub fn finished(&self) -> bool {
        matches!(self.ending, Ending::Finished { .. })
    }

    /// The process exit code that stands for this ending: the child's own when it finished,
    /// 124 for a time limit (as `timeout(1)`), 128 + signal for a signal, 3 for an FMU that
    /// ended the process.
    pub fn exit_code(&self) -> i32 {
        match self.ending {
            Ending::Finished { code } => code,
            Ending::Exited { .. } => 3,
            Ending::Signaled { signal } => 128 + signal,
            Ending::RunTimedOut { .. } | Ending::CallTimedOut { .. } => 124,
        }
    }

    /// A sentence for the user when the child did not end on its own, naming the instance
    /// (from `units`, the names the child announced), the call and the simulation time.
    pub fn describe(&self, units: &[String]) -> Option<String> {
        let c = &self.crumb;
        let instance =
            c.unit.map(|u| units.get(u as usize).map_or_else(|| format!("unit #{u}"), |n| format!("instance '{n}'")));
        let call = c.call.fmi_name(c.version);
        let place = match (&instance, c.inside) {
            _ if c.call == Call::SetUp => "while loading and instantiating the FMUs".to_string(),
            (Some(i), true) => format!("{i} in {call} at t = {}", c.time),
            (Some(i), false) => format!("after {i} returned from {call} at t = {}", c.time),
            (None, _) => "before the run started".to_string(),
        };
        Some(match self.ending {
            Ending::Finished { .. } => return None,
            Ending::Exited { code } => format!("{place}: the FMU ended the process (exit status {code})"),
            Ending::Signaled { signal } if signal == libc::SIGINT || signal == libc::SIGTERM => {
                format!("interrupted ({}): {place}", signal_name(signal))
            }
            Ending::Signaled { signal } => format!("{place}: the process crashed ({})", signal_name(signal)),
            Ending::CallTimedOut { limit } => {
                format!("{place}: the call did not return within {} s (stopped)", limit.as_secs_f64())
            }
            Ending::RunTimedOut { limit } => {
                format!("the run did not finish within {} s (stopped {place})", limit.as_secs_f64())
            }
        })
    }
}

/// The usual name of a signal.
pub fn signal_name(signal: i32) -> String {
    let name = match signal {
        libc::SIGSEGV => "SIGSEGV, invalid memory access",
        libc::SIGABRT => "SIGABRT, aborted",
        libc::SIGBUS => "SIGBUS, bus error",
        libc::SIGFPE => "SIGFPE, arithmetic exception",
        libc::SIGILL => "SIGILL, illegal instruction",
        libc::SIGKILL => "SIGKILL, killed",
        libc::SIGTERM => "SIGTERM",
        libc::SIGINT => "SIGINT, Ctrl-C",
        _ => return format!("signal {signal}"),
    };
    format!("signal {signal}, {name}")
}

/// What a message handler tells the supervisor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    /// Go on.
    Continue,
    /// A new piece of work started: [`Limits::run`] counts from now.
    RestartClock,
}

/// Handles one message (tag, payload) from the child, with the child's standard input.
pub type OnMessage<'a> = dyn FnMut(u32, &[u8], &mut Input) -> Result<Flow> + 'a;

/// The child's standard input, if the command piped it.
pub struct Input(Option<ChildStdin>);

impl Input {
    /// Writes `bytes` to the child (nothing if its input is not piped or already closed).
    pub fn send(&mut self, bytes: &[u8]) -> Result<()> {
        use std::io::Write;
        match &mut self.0 {
            Some(stdin) if !bytes.is_empty() => stdin
                .write_all(bytes)
                .and_then(|()| stdin.flush())
                .map_err(|e| Error::new(ErrorKind::Io, format!("cannot write to the simulation process: {e}"))),
            _ => Ok(()),
        }
    }

    /// Closes the child's input: it reads end of file.
    pub fn close(&mut self) {
        self.0 = None;
    }
}

/// The prefix of the supervisor's temporary folders (see [`super::stale`]).
pub const FOLDER_PREFIX: &str = "quadfmi-run";

/// Owns the child's temporary folder (its `TMPDIR`: the FMUs it unpacks land there) and the
/// channel file in it; both go when the supervisor is dropped, however the child ended.
pub struct Supervisor {
    channel: Channel,
    folder: TempDir,
}

/// The first SIGINT or SIGTERM received while supervising (0: none); passed on to the child.
static INTERRUPTED: AtomicI32 = AtomicI32::new(0);

extern "C" fn note_signal(signal: libc::c_int) {
    let _ = INTERRUPTED.compare_exchange(0, signal, Ordering::Relaxed, Ordering::Relaxed);
}

/// The signal (SIGINT or SIGTERM) received since supervision began, if any: the run (or the
/// pool of runs) was asked to stop.
pub fn interruption() -> Option<i32> {
    match INTERRUPTED.load(Ordering::Relaxed) {
        0 => None,
        signal => Some(signal),
    }
}

/// How long a child has to end after the signal is passed on before it is killed.
const GRACE: Duration = Duration::from_secs(2);

impl Supervisor {
    /// A fresh folder and a channel with a ring of `capacity` bytes (a power of two). Removes
    /// the folders of earlier runs whose process no longer exists.
    pub fn new(capacity: usize) -> Result<Supervisor> {
        super::stale::remove_stale(&std::env::temp_dir(), &[FOLDER_PREFIX, quadfmi_fmi_import::extract::FOLDER_PREFIX]);
        let folder = TempDir::new(FOLDER_PREFIX)?;
        let channel = Channel::create(&folder.path().join("channel"), capacity)?;
        Ok(Supervisor { channel, folder })
    }

    /// The channel file the child must open ([`Channel::open`]).
    pub fn channel_path(&self) -> &Path {
        self.channel.path()
    }

    /// Runs `command` as the child and hands each message it sends to `on_message` (in order,
    /// as they come) until it ends; a failing `on_message` stops the child. If `command` pipes
    /// the child's standard input, `input` is written to it first and `on_message` may send
    /// more (or close it). SIGINT and SIGTERM received meanwhile are passed on to the child,
    /// whose ending then says so (it is killed if it has not ended two seconds later).
    pub fn run(
        &self,
        command: &mut Command,
        limits: Limits,
        input: &[u8],
        on_message: &mut OnMessage<'_>,
    ) -> Result<Report> {
        command.env("TMPDIR", self.folder.path());
        // SAFETY: the closure runs in the forked child before exec and only calls prctl, which
        // is async-signal-safe; it makes the child die with the parent instead of running on
        // with nobody draining its channel.
        #[cfg(target_os = "linux")]
        unsafe {
            command.pre_exec(|| {
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL);
                Ok(())
            });
        }
        let _signals = CatchInterruptions::install();
        let mut child = command
            .spawn()
            .map_err(|e| Error::new(ErrorKind::Io, format!("cannot start the simulation process: {e}")))?;
        let mut stdin = Input(child.stdin.take());
        let outcome = stdin.send(input).and_then(|()| self.watch(&mut child, limits, &mut stdin, on_message));
        if outcome.is_err() {
            let _ = child.kill();
            let _ = child.wait();
        }
        outcome
    }

    fn watch(
        &self,
        child: &mut Child,
        limits: Limits,
        input: &mut Input,
        on_message: &mut OnMessage<'_>,
    ) -> Result<Report> {
        let mut started = Instant::now();
        let mut consumer = Consumer::new(&self.channel);
        let mut payload = Vec::new();
        let mut drain = |consumer: &mut Consumer, started: &mut Instant| -> Result<bool> {
            let mut any = false;
            while let Some(tag) = consumer.pop(&mut payload)? {
                if on_message(tag, &payload, input)? == Flow::RestartClock {
                    *started = Instant::now();
                }
                any = true;
            }
            Ok(any)
        };
        let mut last_seq = self.channel.crumb().seq;
        let mut call_since = Instant::now();
        let mut passed_on: Option<Instant> = None;
        loop {
            let busy = drain(&mut consumer, &mut started)?;
            if let Some(status) = child
                .try_wait()
                .map_err(|e| Error::new(ErrorKind::Io, format!("cannot watch the simulation process: {e}")))?
            {
                drain(&mut consumer, &mut started)?;
                return Ok(Report { ending: self.ending(status), crumb: self.channel.crumb() });
            }
            if let Some(signal) = interruption() {
                match passed_on {
                    None => {
                        // SAFETY: signalling our own child, whose pid stays reserved until we reap it.
                        unsafe { libc::kill(child.id() as libc::pid_t, signal) };
                        passed_on = Some(Instant::now());
                    }
                    Some(since) if since.elapsed() > GRACE => {
                        let _ = child.kill();
                        let _ = child.wait();
                        drain(&mut consumer, &mut started)?;
                        return Ok(Report { ending: Ending::Signaled { signal }, crumb: self.channel.crumb() });
                    }
                    Some(_) => {}
                }
            }
            let crumb = self.channel.crumb();
            if crumb.seq != last_seq {
                last_seq = crumb.seq;
                call_since = Instant::now();
            }
            let timed_out = match (limits.run, limits.call) {
                (Some(limit), _) if started.elapsed() > limit => Some(Ending::RunTimedOut { limit }),
                (_, Some(limit)) if crumb.inside && call_since.elapsed() > limit => {
                    Some(Ending::CallTimedOut { limit })
                }
                _ => None,
            };
            if let Some(ending) = timed_out {
                let _ = child.kill();
                let _ = child.wait();
                drain(&mut consumer, &mut started)?;
                return Ok(Report { ending, crumb });
            }
            if !busy {
                std::thread::sleep(Duration::from_micros(500));
            }
        }
    }

    fn ending(&self, status: ExitStatus) -> Ending {
        match (status.code(), status.signal()) {
            (Some(code), _) if self.channel.finished() => Ending::Finished { code },
            (Some(code), _) => Ending::Exited { code },
            (None, Some(signal)) => Ending::Signaled { signal },
            (None, None) => Ending::Exited { code: -1 },
        }
    }
}

/// While one lives, SIGINT and SIGTERM are noted ([`interruption`]) instead of ending this
/// process. Nested guards (a pool's, then each of its runs') share one installation: the
/// outermost clears the note and installs the handler, and the handler goes with it.
pub struct CatchInterruptions(());

const CAUGHT: [libc::c_int; 2] = [libc::SIGINT, libc::SIGTERM];

/// How many guards live, and the actions the outermost one replaced.
struct Guards {
    live: usize,
    replaced: Option<[libc::sigaction; 2]>,
}

static GUARDS: Mutex<Guards> = Mutex::new(Guards { live: 0, replaced: None });

impl CatchInterruptions {
    /// Notes SIGINT and SIGTERM until the guard is dropped.
    pub fn install() -> CatchInterruptions {
        let mut guards = GUARDS.lock().unwrap_or_else(|e| e.into_inner());
        if guards.live == 0 {
            INTERRUPTED.store(0, Ordering::Relaxed);
            // SAFETY: sigaction with a handler that only stores to an atomic (async-signal-safe);
            // the previous actions are kept and restored by the last guard. Zeroed sigaction
            // structs are valid.
            unsafe {
                let mut previous: [libc::sigaction; 2] = std::mem::zeroed();
                for (signal, old) in CAUGHT.iter().zip(previous.iter_mut()) {
                    let mut action: libc::sigaction = std::mem::zeroed();
                    action.sa_sigaction = note_signal as extern "C" fn(libc::c_int) as usize;
                    libc::sigemptyset(&mut action.sa_mask);
                    libc::sigaction(*signal, &action, old);
                }
                guards.replaced = Some(previous);
            }
        }
        guards.live += 1;
        CatchInterruptions(())
    }
}

impl Drop for CatchInterruptions {
    fn drop(&mut self) {
        let mut guards = GUARDS.lock().unwrap_or_else(|e| e.into_inner());
        guards.live -= 1;
        if guards.live == 0 {
            if let Some(previous) = guards.replaced.take() {
                // SAFETY: restores the actions saved by the outermost guard.
                unsafe {
                    for (signal, old) in CAUGHT.iter().zip(previous.iter()) {
                        libc::sigaction(*signal, old, std::ptr::null_mut());
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    //! The child is this test binary itself, started with `ISOLATION_TEST_ROLE` set so that
    //! the `child_role` test plays the part asked for.
    use super::*;
    use crate::rows::{RingObserver, RowReader};
    use quadfmi_master::observer::{MemoryObserver, Observer};

    #[test]
    fn a_time_limit_is_positive_and_below_a_billion_seconds() {
        assert_eq!(Limits::seconds(60.0), Ok(Duration::from_secs(60)));
        for bad in [0.0, -1.0, 1e9, 1e308, f64::INFINITY, f64::NAN] {
            let e = Limits::seconds(bad).unwrap_err();
            assert!(e.starts_with("a time limit is a number of seconds > 0 and below 1e9, not "), "{e}");
        }
        assert!(Limits::seconds(1e308).unwrap_err().ends_with("not 1e308"));
    }

    const ROLE: &str = "ISOLATION_TEST_ROLE";
    const CHANNEL: &str = "ISOLATION_TEST_CHANNEL";

    #[test]
    fn child_role() {
        let Ok(role) = std::env::var(ROLE) else { return };
        let channel = Channel::open(Path::new(&std::env::var(CHANNEL).unwrap())).unwrap();
        let mut rows = RingObserver::new(&channel);
        rows.announce_units(&["plant".into(), "ctrl".into()]).unwrap();
        rows.start(&["y"].into_iter().collect()).unwrap();
        for k in 0..10 {
            channel.enter(Some(1), 3, Call::DoStep, k as f64 * 0.1);
            channel.leave();
            rows.record(k as f64 * 0.1, &[k as f64]).unwrap();
        }
        channel.enter(Some(1), 3, Call::DoStep, 1.0);
        match role.as_str() {
            // SAFETY: the test's own process ends by the signal, as a crashing FMU would (the
            // default action first: Rust's own handler only reports stack overflows).
            "segv" => unsafe {
                libc::signal(libc::SIGSEGV, libc::SIG_DFL);
                libc::raise(libc::SIGSEGV);
            },
            "exit0" => std::process::exit(0),
            "hang" => loop {
                std::thread::sleep(Duration::from_secs(1));
            },
            "busy" => {
                channel.leave();
                loop {
                    std::thread::sleep(Duration::from_secs(1));
                }
            }
            "error" => {
                channel.leave();
                channel.mark_finished();
                std::process::exit(1);
            }
            _ => {
                channel.leave();
                channel.mark_finished();
                std::process::exit(0);
            }
        }
    }

    fn supervise(role: &str, limits: Limits) -> (Report, MemoryObserver, Vec<String>) {
        let supervisor = Supervisor::new(1 << 16).unwrap();
        let mut command = Command::new(std::env::current_exe().unwrap());
        command
            .args(["--exact", "supervisor::tests::child_role", "--test-threads=1", "--quiet"])
            .env(ROLE, role)
            .env(CHANNEL, supervisor.channel_path())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null());
        let mut reader = RowReader::new(MemoryObserver::default());
        let report = supervisor
            .run(&mut command, limits, &[], &mut |tag, payload, _| reader.take(tag, payload).map(|_| Flow::Continue))
            .unwrap();
        let units = reader.units.clone();
        let memory = reader.into_observer();
        let folder = supervisor.folder.path().to_path_buf();
        drop(supervisor);
        assert!(!folder.exists(), "the child's folder is removed");
        (report, memory, units)
    }

    #[test]
    fn a_crash_keeps_every_row_and_names_instance_call_and_time() {
        let (report, rows, units) = supervise("segv", Limits::default());
        assert_eq!(report.ending, Ending::Signaled { signal: libc::SIGSEGV });
        assert_eq!(rows.times.len(), 10);
        assert_eq!(rows.last("y"), Some(9.0));
        assert_eq!(
            report.describe(&units).unwrap(),
            "instance 'ctrl' in fmi3DoStep at t = 1: the process crashed (signal 11, SIGSEGV, invalid memory access)"
        );
        assert_eq!(report.exit_code(), 139);
    }

    #[test]
    fn an_fmu_that_exits_is_not_a_success() {
        let (report, rows, units) = supervise("exit0", Limits::default());
        assert_eq!(report.ending, Ending::Exited { code: 0 });
        assert_ne!(report.exit_code(), 0);
        assert_eq!(rows.times.len(), 10);
        assert!(report.describe(&units).unwrap().contains("ended the process (exit status 0)"));
    }

    #[test]
    fn a_hung_call_is_stopped_at_its_limit_and_named() {
        let limits = Limits { run: Some(Duration::from_secs(60)), call: Some(Duration::from_millis(300)) };
        let (report, rows, units) = supervise("hang", limits);
        assert_eq!(report.ending, Ending::CallTimedOut { limit: Duration::from_millis(300) });
        assert_eq!((rows.times.len(), report.exit_code()), (10, 124));
        assert_eq!(
            report.describe(&units).unwrap(),
            "instance 'ctrl' in fmi3DoStep at t = 1: the call did not return within 0.3 s (stopped)"
        );
    }

    #[test]
    fn a_run_past_its_limit_is_stopped_even_between_calls() {
        let limits = Limits { run: Some(Duration::from_millis(300)), call: Some(Duration::from_millis(100)) };
        let (report, _, units) = supervise("busy", limits);
        assert_eq!(report.ending, Ending::RunTimedOut { limit: Duration::from_millis(300) });
        assert!(report.describe(&units).unwrap().starts_with("the run did not finish within 0.3 s"));
    }

    #[test]
    fn a_child_that_ends_on_its_own_keeps_its_exit_code() {
        let (ok, rows, units) = supervise("finish", Limits::default());
        assert_eq!((ok.ending, ok.describe(&units), rows.times.len()), (Ending::Finished { code: 0 }, None, 10));
        let (failed, _, _) = supervise("error", Limits::default());
        assert_eq!((failed.ending, failed.exit_code()), (Ending::Finished { code: 1 }, 1));
    }
}
