//! `quadfmi study` in worker processes: a segfaulting case is a failed row, Ctrl-C stops the
//! study keeping the finished rows, `--resume` runs the rest (a hanging case then times out),
//! and two shards merged give the same table.

use std::path::Path;
use std::process::{Command, Stdio};

#[path = "../../tests/fmus/misbehaving/pack.rs"]
mod misbehaving;
use misbehaving::misbehaving_fmu;

/// The table's lines without the last field (the wall time).
fn without_wall_time(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines().map(|l| l.rsplit_once(',').unwrap().0.to_string()).collect()
}

fn quadfmi(args: &[&str], dir: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_quadfmi"));
    c.arg("study")
        .args(args)
        .current_dir(dir)
        .env("TMPDIR", dir.join("tmp"))
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    c
}

/// A fresh folder `name` with a system of one misbehaving FMU (`bad`, 2 s at 0.1 s) and its
/// scratch `tmp/`.
fn folder_with_system(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("tmp")).unwrap();
    let fmu = misbehaving_fmu(&dir);
    std::fs::write(
        dir.join("system.toml"),
        format!(
            "record = [\"bad.y\"]\n[master]\nstop = 2.0\n[instances.bad]\nfmu = \"{}\"\nperiod = 0.1\n",
            fmu.display()
        ),
    )
    .unwrap();
    dir
}

#[test]
fn a_segfault_is_a_row_ctrl_c_keeps_the_rows_and_resume_and_shards_finish_the_table() {
    let dir = folder_with_system("quadfmi-study-cli");
    // Case 1 segfaults at t = 1 s, case 3 hangs there; the others run through.
    std::fs::write(
        dir.join("study.toml"),
        "system = \"system.toml\"\n[factors]\nbad.mode = [0, 1, 0, 4, 0, 0]\n[metrics]\ny_end = { final = \"bad.y\" }\n",
    )
    .unwrap();

    let child = quadfmi(&["study.toml", "--workers", "1", "--quiet", "--out", "run"], &dir).spawn().unwrap();
    std::thread::sleep(std::time::Duration::from_secs(3));
    assert!(Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap().success());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("interrupted (signal 2, SIGINT, Ctrl-C): 3 of 6 selected cases have rows"), "{stderr}");
    let kept = without_wall_time(&dir.join("run/results.csv"));
    assert_eq!(kept.len(), 4, "header and cases 0 to 2: {kept:?}");
    assert_eq!(kept[1], "0,0,2.0,ok,");
    assert_eq!(
        kept[2],
        "1,1,,failed,\"instance 'bad' in fmi2DoStep at t = 0.9: the process crashed (signal 11, SIGSEGV, invalid memory access)\""
    );

    let resumed =
        quadfmi(&["study.toml", "--workers", "2", "--quiet", "--out", "run", "--resume", "--timeout", "1"], &dir)
            .output()
            .unwrap();
    assert_eq!(resumed.status.code(), Some(2), "some cases not ok: {}", String::from_utf8_lossy(&resumed.stderr));
    let table = without_wall_time(&dir.join("run/results.csv"));
    assert_eq!(table[..4], kept[..], "the rows of the first run are kept");
    assert_eq!(table.len(), 7);
    assert!(table[4].starts_with("3,4,,timeout,"), "{}", table[4]);
    assert_eq!(table[5..], ["4,0,2.0,ok,", "5,0,2.0,ok,"]);
    assert!(!dir.join("run/results.partial.csv").exists());

    for k in 0..2 {
        let shard = format!("{k}/2");
        let out = format!("shard-{k}");
        let s = quadfmi(&["study.toml", "--shard", &shard, "--quiet", "--out", &out, "--timeout", "1"], &dir)
            .output()
            .unwrap();
        // Shard 0 holds cases 0, 2, 4, all fine; shard 1 the crash and the hang.
        assert_eq!(s.status.code(), Some(if k == 0 { 0 } else { 2 }), "{}", String::from_utf8_lossy(&s.stderr));
    }
    let merged = quadfmi(&["merge", "merged", "shard-0", "shard-1"], &dir).output().unwrap();
    assert!(merged.status.success(), "{}", String::from_utf8_lossy(&merged.stderr));
    assert_eq!(without_wall_time(&dir.join("merged/results.csv")), table, "two shards merged: the same table");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The study file edited while a run goes: the worker started after the edit loads the new
/// file, refuses its cases naming the file, and the run stops with that error (before, half
/// the rows came from the new file under the old hash). Then a journal cut mid-line by a
/// kill: `--resume` drops the torn line with a note and runs its case again.
#[test]
fn a_study_edited_during_its_run_stops_it_and_a_torn_journal_resumes() {
    let dir = folder_with_system("quadfmi-study-cli-edit");
    // Case 0 hangs until its time limit ends its worker; the next worker loads the edited file.
    let study =
        "system = \"system.toml\"\n[factors]\nbad.mode = [4, 0, 0, 0]\n[metrics]\ny_end = { final = \"bad.y\" }\n";
    std::fs::write(dir.join("study.toml"), study).unwrap();
    let child =
        quadfmi(&["study.toml", "--workers", "1", "--quiet", "--out", "run", "--timeout", "3"], &dir).spawn().unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    std::fs::write(dir.join("study.toml"), format!("{study}# edited\n")).unwrap();
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("a worker process refused its cases: it loaded other inputs than the run that started it: the study file (study.toml) differs"),
        "{stderr}"
    );
    let journal = without_wall_time(&dir.join("run/results.partial.csv"));
    assert_eq!(journal.len(), 2, "the header and case 0 only: {journal:?}");
    assert!(journal[1].starts_with("0,4,,timeout,"), "{journal:?}");
    // Resuming with the edited file is refused too: the rows are of the other one.
    let resumed = quadfmi(&["study.toml", "--quiet", "--out", "run", "--resume"], &dir).output().unwrap();
    let stderr = String::from_utf8_lossy(&resumed.stderr);
    assert!(!resumed.status.success() && stderr.contains("holds results of other inputs: the study file"), "{stderr}");

    std::fs::write(dir.join("ok.toml"), study.replace("[4, 0, 0, 0]", "[0, 0, 0, 0]")).unwrap();
    let whole = quadfmi(&["ok.toml", "--quiet", "--out", "ok"], &dir).output().unwrap();
    assert!(whole.status.success(), "{}", String::from_utf8_lossy(&whole.stderr));
    let table = without_wall_time(&dir.join("ok/results.csv"));
    let text = std::fs::read_to_string(dir.join("ok/results.csv")).unwrap();
    std::fs::remove_file(dir.join("ok/results.csv")).unwrap();
    std::fs::write(dir.join("ok/results.partial.csv"), &text[..text.len() - 4]).unwrap();
    let resumed = quadfmi(&["ok.toml", "--out", "ok", "--resume"], &dir).output().unwrap();
    let stderr = String::from_utf8_lossy(&resumed.stderr);
    assert!(resumed.status.success(), "{stderr}");
    assert!(stderr.contains("note: ok/results.partial.csv: the last line (line 5) was cut short"), "{stderr}");
    assert!(stderr.contains("1 cases in") && stderr.contains("3 resumed"), "{stderr}");
    assert_eq!(without_wall_time(&dir.join("ok/results.csv")), table);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_bench_reports_the_flights_alone_beside_the_cases_and_writes_nothing() {
    let dir = folder_with_system("quadfmi-study-bench");
    std::fs::write(
        dir.join("study.toml"),
        "system = \"system.toml\"\n[factors]\nbad.seed = [1, 2, 3, 4]\n[metrics]\ny_end = { final = \"bad.y\" }\n",
    )
    .unwrap();
    let before: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    let out = quadfmi(&["study.toml", "--bench", "--repeat", "1"], &dir).stdout(Stdio::piped()).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "4 cases of study.toml, worker processes:", "{text}");
    assert!(lines[1].starts_with("  the flights alone (run(), no observer, this thread): "), "{text}");
    assert!(lines[2].starts_with("  1 worker: ") && lines[3].starts_with("  2 workers: "), "{text}");
    assert!(lines[4].starts_with("  a case on 1 worker against its flight alone: "), "{text}");
    assert!(lines[5].starts_with("  speed-up 2 against 1: "), "{text}");
    let after: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(before.len(), after.len(), "a benchmark writes no results: {after:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
