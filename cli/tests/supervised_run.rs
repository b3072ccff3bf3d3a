//! `quadfmi run` against an FMU that crashes, aborts, exits, hangs or logs a bad format at
//! t = 1 s: the run ends with a message naming instance, call and time, a non-zero exit
//! status, every row recorded before the failing call on disk, and no temporary folder left.
//! And `quadfmi sweep` over such cases, interrupted: it stops at once and still reports.

use std::path::PathBuf;
use std::process::{Command, Output};

#[path = "../../tests/fmus/misbehaving/pack.rs"]
mod misbehaving;
use misbehaving::misbehaving_fmu;

struct Case {
    dir: PathBuf,
    tmp: PathBuf,
}

impl Case {
    fn new(name: &str) -> Case {
        let dir = std::env::temp_dir().join(format!("quadfmi-supervised-test-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let tmp = dir.join("tmp");
        std::fs::create_dir_all(&tmp).unwrap();
        Case { dir, tmp }
    }

    /// `quadfmi run` of one misbehaving instance in `mode`, stepping every 0.1 s to 2 s.
    fn run(&self, mode: i32, extra: &[&str]) -> Output {
        let fmu = misbehaving_fmu(&self.dir);
        let system = self.dir.join("system.toml");
        std::fs::write(
            &system,
            format!(
                "record = [\"bad.y\"]\n\n[master]\nstop = 2.0\n\n[instances.bad]\nfmu = \"{}\"\nperiod = 0.1\nstart = {{ mode = {mode}, at = 1.0 }}\n",
                fmu.display()
            ),
        )
        .unwrap();
        Command::new(env!("CARGO_BIN_EXE_quadfmi"))
            .arg("run")
            .arg(&system)
            .arg("--output")
            .arg(self.csv())
            .arg("--quiet")
            .args(extra)
            .env("TMPDIR", &self.tmp)
            .output()
            .unwrap()
    }

    fn csv(&self) -> PathBuf {
        self.dir.join("out.csv")
    }

    fn rows(&self) -> Vec<(f64, f64)> {
        let text = std::fs::read_to_string(self.csv()).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("time,bad.y"));
        lines.map(|l| l.split_once(',').map(|(t, y)| (t.parse().unwrap(), y.parse().unwrap())).unwrap()).collect()
    }

    /// Nothing is left in the temporary folder the run was given.
    fn assert_clean(&self) {
        let left: Vec<_> = std::fs::read_dir(&self.tmp).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert!(left.is_empty(), "left behind: {left:?}");
    }
}

impl Drop for Case {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The rows before the failing step (0 to 0.9 s), each with the time as output.
fn assert_rows_up_to_the_failure(case: &Case) {
    let rows = case.rows();
    assert_eq!(rows.len(), 10, "{rows:?}");
    for (k, (t, y)) in rows.iter().enumerate() {
        assert_eq!(*t, k as f64 / 10.0);
        assert_eq!(*y, *t);
    }
}

#[test]
fn a_segfault_names_instance_call_and_time_and_keeps_the_rows() {
    let case = Case::new("segv");
    let out = case.run(1, &[]);
    assert_eq!(out.status.code(), Some(139), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("error: instance 'bad' in fmi2DoStep at t = 0.9: the process crashed (signal 11, SIGSEGV, invalid memory access)"),
        "{}",
        stderr(&out)
    );
    assert!(stderr(&out).contains("(10 rows, up to t = 0.9)"), "{}", stderr(&out));
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}

#[test]
fn an_abort_is_reported_as_such() {
    let case = Case::new("abort");
    let out = case.run(2, &[]);
    assert_eq!(out.status.code(), Some(134), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("in fmi2DoStep at t = 0.9: the process crashed (signal 6, SIGABRT, aborted)"),
        "{}",
        stderr(&out)
    );
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}

#[test]
fn an_fmu_calling_exit_zero_is_a_failure() {
    let case = Case::new("exit");
    let out = case.run(3, &[]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("instance 'bad' in fmi2DoStep at t = 0.9: the FMU ended the process (exit status 0)"),
        "{}",
        stderr(&out)
    );
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}

#[test]
fn a_hanging_call_is_stopped_at_the_call_limit() {
    let case = Case::new("hang");
    let out = case.run(4, &["--call-timeout", "1"]);
    assert_eq!(out.status.code(), Some(124), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("instance 'bad' in fmi2DoStep at t = 0.9: the call did not return within 1 s (stopped)"),
        "{}",
        stderr(&out)
    );
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}

#[test]
fn a_run_past_its_time_limit_is_stopped() {
    let case = Case::new("timeout");
    let out = case.run(4, &["--timeout", "1"]);
    assert_eq!(out.status.code(), Some(124), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("the run did not finish within 1 s (stopped instance 'bad' in fmi2DoStep at t = 0.9)"),
        "{}",
        stderr(&out)
    );
    case.assert_clean();
}

#[test]
fn a_well_behaved_run_is_unchanged_by_supervision() {
    let case = Case::new("ok");
    let supervised = case.run(0, &[]);
    assert!(supervised.status.success(), "{}", stderr(&supervised));
    let rows = std::fs::read(case.csv()).unwrap();
    let here = case.run(0, &["--in-process"]);
    assert!(here.status.success(), "{}", stderr(&here));
    assert_eq!(std::fs::read(case.csv()).unwrap(), rows, "the same bytes either way");
    assert_eq!(case.rows().len(), 21);
    case.assert_clean();
}

#[test]
fn a_profiled_run_prints_and_writes_every_call_and_the_same_rows() {
    let case = Case::new("profile");
    let plain = case.run(0, &["--in-process"]);
    assert!(plain.status.success(), "{}", stderr(&plain));
    let rows = std::fs::read(case.csv()).unwrap();
    let profile_csv = case.dir.join("profile.csv");
    for extra in [&["--in-process"][..], &[]] {
        let mut args = vec!["--profile-csv", profile_csv.to_str().unwrap()];
        args.extend(extra);
        let out = case.run(0, &args);
        assert!(out.status.success(), "{}", stderr(&out));
        assert_eq!(std::fs::read(case.csv()).unwrap(), rows, "profiling changes no row ({extra:?})");
        let table = stderr(&out);
        assert!(
            table.lines().any(|l| l.starts_with("bad ") && l.contains(" DoStep ") && l.contains(" 20 ")),
            "{table}"
        );
        let csv = std::fs::read_to_string(&profile_csv).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "unit,function,calls,total_s,mean_s,share");
        // 2 s at 0.1 s: 20 steps; y read for each of the 21 rows; the master's two lines last.
        assert!(lines.iter().any(|l| l.starts_with("bad,DoStep,20,")), "{csv}");
        assert!(lines.iter().any(|l| l.starts_with("bad,GetFloat64,")), "{csv}");
        assert!(lines[lines.len() - 2].starts_with("master,recording (observers),21,"), "{csv}");
        assert!(lines[lines.len() - 1].starts_with("master,scheduling and copying,0,"), "{csv}");
    }
    case.assert_clean();
}

#[test]
fn a_value_past_its_limit_ends_the_run_with_every_row_up_to_it() {
    // y = t: the first row beyond 0.45 is t = 0.5, the sixth.
    for extra in [&["--limit", "bad.y=0.45"][..], &["--limit", "bad.y=-1,0.45", "--in-process"]] {
        let case = Case::new("limit");
        let out = case.run(0, extra);
        assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
        let lines: Vec<String> = stderr(&out).lines().map(str::to_string).collect();
        assert!(lines[0].starts_with("error: instance 'bad' at t = 0.5: 'bad.y' = 0.5 left its limit ["), "{lines:?}");
        assert!(lines[1].ends_with("out.csv (6 rows, up to t = 0.5)"), "{lines:?}");
        let rows = case.rows();
        assert_eq!(rows.len(), 6, "{rows:?}");
        assert_eq!(rows.last(), Some(&(0.5, 0.5)));
        case.assert_clean();
    }
    let case = Case::new("bad-limit");
    let out = case.run(0, &["--limit", "bad.y=0"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("a limit given as one number is a bound on the magnitude, > 0, got 0.0"));
}

#[test]
fn folders_of_killed_runs_are_removed_by_the_next_run() {
    let case = Case::new("stale");
    let mut gone = Command::new("true").spawn().unwrap();
    let dead = gone.id();
    gone.wait().unwrap();
    let stale = case.tmp.join(format!("quadfmi-fmu-{dead}-0badf00d-0"));
    std::fs::create_dir_all(stale.join("binaries")).unwrap();
    let out = case.run(0, &[]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(!stale.exists());
    case.assert_clean();
}

#[test]
fn a_log_format_with_a_write_conversion_is_shown_unformatted() {
    // "%n" with no argument would make the master's formatter write through whatever the
    // FMU left on its stack; the message is passed on as it is instead.
    let case = Case::new("log");
    let out = case.run(5, &["--verbose"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stderr(&out).contains("done%n"), "{}", stderr(&out));
    assert_eq!(case.rows().len(), 21);
    case.assert_clean();
}

#[test]
fn a_huge_log_message_is_cut_where_it_is_printed_and_where_it_is_quoted() {
    let case = Case::new("huge-log");
    let out = case.run(6, &[]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let text = stderr(&out);
    assert!(text.len() < 10_000, "{} bytes of messages", text.len());
    let cut = format!("refused: {}… (9998009 bytes more)", "x".repeat(1991));
    assert_eq!(text.matches(&cut).count(), 2, "cut in the live print and in the error's log: {text}");
    assert!(text.contains("returned Error"), "{text}");
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}

#[test]
fn a_failed_set_up_prints_the_error_then_a_results_file_of_only_a_header() {
    let case = Case::new("setup");
    for extra in [&[][..], &["--in-process"]] {
        let out = case.run(7, extra);
        assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
        let text = stderr(&out);
        let error = text.find("error: ").unwrap_or_else(|| panic!("no error in: {text}"));
        let results = format!("results so far: {} (header only, no rows)", case.csv().display());
        let said = text.find(&results).unwrap_or_else(|| panic!("'{results}' missing in: {text}"));
        assert!(error < said, "the error comes first: {text}");
        assert_eq!(text.matches("results so far").count(), 1, "{text}");
        assert!(case.rows().is_empty());
    }
    case.assert_clean();
}

#[test]
fn ctrl_c_stops_the_run_and_keeps_the_rows() {
    let case = Case::new("sigint");
    let fmu = misbehaving_fmu(&case.dir);
    let system = case.dir.join("system.toml");
    std::fs::write(
        &system,
        format!("record = [\"bad.y\"]\n\n[master]\nstop = 2.0\n\n[instances.bad]\nfmu = \"{}\"\nperiod = 0.1\nstart = {{ mode = 4, at = 1.0 }}\n", fmu.display()),
    )
    .unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_quadfmi"))
        .arg("run")
        .arg(&system)
        .arg("--output")
        .arg(case.csv())
        .arg("--quiet")
        .env("TMPDIR", &case.tmp)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The run reaches its hanging step at t = 0.9 s within milliseconds; the rows before it
    // are with the parent (written out when the run ends).
    std::thread::sleep(std::time::Duration::from_secs(3));
    let sent = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(sent.success());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(130), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("error: interrupted (signal 2, SIGINT, Ctrl-C): instance 'bad' in fmi2DoStep at t = 0.9"),
        "{}",
        stderr(&out)
    );
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}

/// Waits up to `limit` for `child`; kills it (and fails) if it is still running then.
fn wait_within(mut child: std::process::Child, limit: std::time::Duration) -> Output {
    let started = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > limit {
            let _ = child.kill();
            let out = child.wait_with_output().unwrap();
            panic!("still running after {limit:?}; stderr: {}", stderr(&out));
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    child.wait_with_output().unwrap()
}

#[test]
fn one_ctrl_c_stops_a_sweep_and_the_report_names_the_cases_that_did_not_run() {
    // The geometric cases end at once (failed: the misbehaving FMU is no quadrotor); every
    // PID case hangs in its step at t = 0.9 s, one at a time.
    let case = Case::new("sweep-sigint");
    let fmu = misbehaving_fmu(&case.dir);
    let (scenarios, dist, report) = (case.dir.join("scenarios"), case.dir.join("dist"), case.dir.join("report"));
    std::fs::create_dir_all(&scenarios).unwrap();
    std::fs::create_dir_all(&dist).unwrap();
    for (name, mode) in [("geometric_sr", 0), ("pid_sr", 4)] {
        std::fs::write(
            scenarios.join(format!("{name}.toml")),
            format!("record = [\"plant.y\"]\n\n[master]\nstop = 2.0\n\n[instances.plant]\nfmu = \"{}\"\nperiod = 0.1\nstart = {{ mode = {mode}, at = 1.0 }}\n", fmu.display()),
        )
        .unwrap();
    }
    let child = Command::new(env!("CARGO_BIN_EXE_quadfmi"))
        .args(["sweep", "--seeds", "3", "--threads", "1", "--quiet", "--scenarios"])
        .arg(&scenarios)
        .arg("--dist")
        .arg(&dist)
        .arg("--out")
        .arg(&report)
        .env("TMPDIR", &case.tmp)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_secs(3));
    let sent = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(sent.success());
    let out = wait_within(child, std::time::Duration::from_secs(10));
    assert_eq!(out.status.code(), Some(130), "{}", stderr(&out));
    assert!(stderr(&out).contains("interrupted (signal 2, SIGINT, Ctrl-C)"), "{}", stderr(&out));
    let markdown = std::fs::read_to_string(report.join("sweep.md")).unwrap();
    assert!(
        markdown.contains("3 runs, 0 diverged, 3 failed (seeds 1, 2, 3)"),
        "the finished cases are reported: {markdown}"
    );
    assert!(markdown.contains("**Interrupted** (signal 2, SIGINT, Ctrl-C) with 3 of 6 cases finished"), "{markdown}");
    assert!(
        markdown.contains("Cases that did not run (stopped, or never started): PID, SR seeds 1, 2, 3."),
        "{markdown}"
    );
    assert!(!markdown.contains("PID, SR\n\n"), "no statistics of cases that did not run: {markdown}");
    assert!(report.join("sweep.csv").is_file());
    case.assert_clean();
}
