//! `cosim run` against an FMU that crashes, aborts, exits, hangs or logs a bad format at
//! t = 1 s: the run ends with a message naming instance, call and time, a non-zero exit
//! status, every row recorded before the failing call on disk, and no temporary folder left.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Builds the misbehaving FMI 2.0 FMU (`tests/fmus/misbehaving`) into `dir`.
fn misbehaving_fmu(dir: &Path) -> PathBuf {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fmus/misbehaving");
    let library = dir.join("misbehaving.so");
    let status = Command::new("cc")
        .args(["-shared", "-fPIC", "-O1", "-o"])
        .arg(&library)
        .arg(source.join("misbehaving.c"))
        .status()
        .expect("a C compiler (cc)");
    assert!(status.success(), "cc failed");
    let fmu = dir.join("misbehaving.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    std::io::copy(&mut std::fs::File::open(source.join("modelDescription.xml")).unwrap(), &mut zip).unwrap();
    zip.start_file("binaries/linux64/misbehaving.so", options).unwrap();
    std::io::copy(&mut std::fs::File::open(&library).unwrap(), &mut zip).unwrap();
    zip.finish().unwrap();
    fmu
}

struct Case {
    dir: PathBuf,
    tmp: PathBuf,
}

impl Case {
    fn new(name: &str) -> Case {
        let dir = std::env::temp_dir().join(format!("cosim-supervised-test-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let tmp = dir.join("tmp");
        std::fs::create_dir_all(&tmp).unwrap();
        Case { dir, tmp }
    }

    /// `cosim run` of one misbehaving instance in `mode`, stepping every 0.1 s to 2 s.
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
        Command::new(env!("CARGO_BIN_EXE_cosim"))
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
    assert!(stderr(&out).contains("in fmi2DoStep at t = 0.9: the process crashed (signal 6, SIGABRT, aborted)"), "{}", stderr(&out));
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}

#[test]
fn an_fmu_calling_exit_zero_is_a_failure() {
    let case = Case::new("exit");
    let out = case.run(3, &[]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(stderr(&out).contains("instance 'bad' in fmi2DoStep at t = 0.9: the FMU ended the process (exit status 0)"), "{}", stderr(&out));
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}

#[test]
fn a_hanging_call_is_stopped_at_the_call_limit() {
    let case = Case::new("hang");
    let out = case.run(4, &["--call-timeout", "1"]);
    assert_eq!(out.status.code(), Some(124), "{}", stderr(&out));
    assert!(stderr(&out).contains("instance 'bad' in fmi2DoStep at t = 0.9: the call did not return within 1 s (stopped)"), "{}", stderr(&out));
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}

#[test]
fn a_run_past_its_time_limit_is_stopped() {
    let case = Case::new("timeout");
    let out = case.run(4, &["--timeout", "1"]);
    assert_eq!(out.status.code(), Some(124), "{}", stderr(&out));
    assert!(stderr(&out).contains("the run did not finish within 1 s (stopped instance 'bad' in fmi2DoStep at t = 0.9)"), "{}", stderr(&out));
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
fn folders_of_killed_runs_are_removed_by_the_next_run() {
    let case = Case::new("stale");
    let mut gone = Command::new("true").spawn().unwrap();
    let dead = gone.id();
    gone.wait().unwrap();
    let stale = case.tmp.join(format!("orchestrator-fmu-{dead}-0badf00d-0"));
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
fn ctrl_c_stops_the_run_and_keeps_the_rows() {
    let case = Case::new("sigint");
    let fmu = misbehaving_fmu(&case.dir);
    let system = case.dir.join("system.toml");
    std::fs::write(
        &system,
        format!("record = [\"bad.y\"]\n\n[master]\nstop = 2.0\n\n[instances.bad]\nfmu = \"{}\"\nperiod = 0.1\nstart = {{ mode = 4, at = 1.0 }}\n", fmu.display()),
    )
    .unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_cosim"))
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
        stderr(&out).contains("error: interrupted (signal 2, SIGINT, Ctrl-C) instance 'bad' in fmi2DoStep at t = 0.9"),
        "{}",
        stderr(&out)
    );
    assert_rows_up_to_the_failure(&case);
    case.assert_clean();
}
