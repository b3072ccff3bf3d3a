//! A command run in a supervised child process: the same `quadfmi` with the same arguments,
//! told by [`CHANNEL_ENV`] that it is the child. The parent keeps the results file and, when
//! the child dies in an FMU call (a crash, `exit`, a hang past its limit, Ctrl-C), says which
//! instance, call and time, keeps every row recorded before it and exits non-zero. See
//! `quadfmi_isolation` for the design and its cost.

use std::ffi::OsStr;
use std::os::unix::ffi::OsStrExt;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::sync::Arc;
use std::time::Duration;

use quadfmi_isolation::rows::{RowReader, FIRST_USER_TAG};
use quadfmi_isolation::{Channel, Flow, Limits, Supervisor};
use quadfmi_master::{CsvRecorder, Observer};

/// Set in the child's environment: the channel file it reports through.
pub const CHANNEL_ENV: &str = "QUADFMI_SUPERVISED_CHANNEL";

/// The child's first message: the results file it chose (its system's `output` or the
/// command line's), which the parent creates when the columns arrive.
const OUTPUT: u32 = FIRST_USER_TAG;

/// Room for recorded rows between the two processes: 4 MiB, a few thousand wide rows.
const RING_BYTES: usize = 1 << 22;

/// The channel, when this process is the supervised child.
pub fn child_channel() -> Option<std::result::Result<Arc<Channel>, quadfmi_fmi_import::Error>> {
    let path = std::env::var_os(CHANNEL_ENV)?;
    Some(Channel::open(Path::new(&path)).map(Arc::new))
}

/// Time limits from the command line, in seconds (`None`: no limit).
pub fn limits(run: Option<f64>, call: Option<f64>) -> Limits {
    Limits { run: run.map(Duration::from_secs_f64), call: call.map(Duration::from_secs_f64) }
}

/// Tells the parent which results file to write.
pub fn announce_output(channel: &Channel, path: &Path) -> quadfmi_fmi_import::Result<()> {
    quadfmi_isolation::ring::Producer::new(channel).push(OUTPUT, &[path.as_os_str().as_bytes()])
}

/// The results file, created when the child announces its columns.
#[derive(Default)]
struct ResultsFile {
    path: Option<PathBuf>,
    csv: Option<CsvRecorder>,
}

impl Observer for ResultsFile {
    fn start(&mut self, columns: &quadfmi_master::ColumnNames) -> quadfmi_fmi_import::Result<()> {
        let path = self.path.clone().unwrap_or_else(|| PathBuf::from("results.csv"));
        let mut csv = CsvRecorder::create(&path)?;
        csv.start(columns)?;
        self.csv = Some(csv);
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> quadfmi_fmi_import::Result<()> {
        match &mut self.csv {
            Some(csv) => csv.record(time, values),
            None => Ok(()),
        }
    }

    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        self.csv.as_mut().map_or(Ok(()), |csv| csv.finish())
    }
}

/// Runs this very command again as a supervised child and waits for it; returns its exit code
/// and the results file the child chose, once written.
pub fn supervise(limits: Limits) -> Result<(ExitCode, Option<PathBuf>), Box<dyn std::error::Error>> {
    let supervisor = Supervisor::new(RING_BYTES)?;
    let mut command = Command::new(std::env::current_exe()?);
    command.args(std::env::args_os().skip(1)).env(CHANNEL_ENV, supervisor.channel_path());
    let mut reader = RowReader::new(ResultsFile::default());
    let report = supervisor.run(&mut command, limits, &[], &mut |tag, payload, _| {
        if tag == OUTPUT {
            reader.observer().path = Some(PathBuf::from(OsStr::from_bytes(payload)));
        } else {
            reader.take(tag, payload)?;
        }
        Ok(Flow::Continue)
    });
    let (rows, last_time, units) = (reader.rows, reader.last_time, reader.units.clone());
    let mut results = reader.into_observer();
    let flushed = results.finish();
    let report = report?;
    flushed?;
    let problem = report.describe(&units);
    if let Some(problem) = &problem {
        eprintln!("error: {problem}");
    }
    // The child printed its own error (it ended on its own, failing); the rows are with us.
    if problem.is_some() || report.exit_code() != 0 {
        if let Some(path) = &results.path {
            eprintln!("{}", results_so_far(path, results.csv.is_some(), rows, last_time));
        }
    }
    let written = results.csv.is_some().then(|| results.path.clone()).flatten();
    Ok((ExitCode::from(report.exit_code().clamp(0, 255) as u8), written))
}

/// The line after an error saying what the results file holds: `started` if its header was
/// written, then `rows` rows up to `last_time`.
pub fn results_so_far(path: &Path, started: bool, rows: u64, last_time: Option<f64>) -> String {
    let shown = path.display();
    match (started, last_time) {
        (_, Some(t)) => {
            format!("results so far: {shown} ({rows} row{}, up to t = {t})", if rows == 1 { "" } else { "s" })
        }
        (true, None) => format!("results so far: {shown} (header only, no rows)"),
        (false, None) => format!("results so far: none ({shown} was not started)"),
    }
}

/// Counts the rows of a run in this process, for [`results_so_far`].
#[derive(Default)]
pub struct RowCount {
    /// Whether the columns were announced (the header written).
    pub started: bool,
    /// Rows recorded.
    pub rows: u64,
    /// Time of the last row.
    pub last_time: Option<f64>,
}

impl Observer for RowCount {
    fn start(&mut self, _columns: &quadfmi_master::ColumnNames) -> quadfmi_fmi_import::Result<()> {
        self.started = true;
        Ok(())
    }

    fn record(&mut self, time: f64, _values: &[f64]) -> quadfmi_fmi_import::Result<()> {
        self.rows += 1;
        self.last_time = Some(time);
        Ok(())
    }

    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
}
