//! A shard stopped by Ctrl-C (SIGINT sent to this process) is an incomplete shard: `merge`
//! says so and how many of its cases it lacks, not that a case appears twice (its table and
//! its journal both hold the rows it finished); `--resume` completes it and the merge then
//! gives the table of the whole study. Alone in its test binary: the signal is the process's.

mod common;

use std::sync::Mutex;

use common::{shared_fmu, Scratch};
use quadfmi_isolation::supervisor::interruption;
use quadfmi_study::{merge_into, run_into, CaseOptions, Cases, Selection, Study, Table, Workers};

#[test]
fn a_shard_stopped_by_ctrl_c_is_incomplete_until_resumed() {
    let dir = Scratch::new("interrupted");
    let fmu = shared_fmu("fmi3-reference/Dahlquist.fmu");
    dir.write(
        "system.toml",
        &format!(
            "record = [\"a.x\"]\n[master]\nstop = 1.0\n[instances.a]\nfmu = \"{}\"\nperiod = 0.1\n",
            fmu.display()
        ),
    );
    let path = dir.write(
        "study.toml",
        "system = \"system.toml\"\n\n[factors]\na.k = { linspace = [0.1, 2.0, 12] }\n\n[metrics]\nfinal_a = { final = \"a.x\" }\n",
    );
    let study = Study::load(&path).unwrap();
    assert_eq!(study.case_count(), 12);
    let shard = |k| Selection { range: None, shard: Some((k, 2)) }.cases(12).unwrap();
    let shards = [dir.0.join("shard-0"), dir.0.join("shard-1")];
    run_into(&study, shard(0), &Workers::Threads(1), &CaseOptions::default(), &shards[0], false, &|_, _| {}).unwrap();

    // Ctrl-C once the shard has two rows.
    let stopped =
        run_into(&study, shard(1), &Workers::Threads(1), &CaseOptions::default(), &shards[1], false, &|done, _| {
            if done == 2 {
                std::process::Command::new("kill").args(["-INT", &std::process::id().to_string()]).status().unwrap();
                let waited = std::time::Instant::now();
                while interruption().is_none() && waited.elapsed().as_secs() < 10 {
                    std::thread::sleep(std::time::Duration::from_millis(5));
                }
            }
        })
        .unwrap();
    assert_eq!(stopped.interrupted, Some(libc_sigint()));
    assert_eq!(stopped.table.rows.len(), 2);
    // What the stopped run leaves: the two rows in its table and in its journal.
    for name in ["results.csv", "results.partial.csv"] {
        let text = std::fs::read_to_string(shards[1].join(name)).unwrap();
        assert_eq!(text.lines().count(), 3, "{name}");
    }
    let e = merge_into(&dir.0.join("merged"), &shards).unwrap_err().to_string();
    assert_eq!(
        e,
        format!(
            "{}: the shard is incomplete: 4 cases of its 6 have no row (first: 5, 7, 9, 11) (its run was stopped before it ended; `quadfmi study` with its arguments and --resume runs them)",
            shards[1].display()
        )
    );
    assert!(!dir.0.join("merged").exists());

    // The resume keeps the two rows (in both files, taken once) and runs the other four.
    let ran = Mutex::new(0);
    let resumed =
        run_into(&study, shard(1), &Workers::Threads(1), &CaseOptions::default(), &shards[1], true, &|_, _| {
            *ran.lock().unwrap() += 1
        })
        .unwrap();
    assert_eq!((resumed.resumed, *ran.lock().unwrap(), resumed.interrupted), (2, 4, None));
    let merged = merge_into(&dir.0.join("merged"), &shards).unwrap();
    let rows = Mutex::new(Vec::new());
    study
        .run_cases(Cases::all(12), &Workers::Threads(1), &CaseOptions::default(), &|r| rows.lock().unwrap().push(r))
        .unwrap();
    let reference = Table::from_rows(study.columns(), study.hash(), 12, rows.into_inner().unwrap()).unwrap();
    assert_eq!(merged.to_csv_without_wall_time(), reference.to_csv_without_wall_time());

    // A shard given twice: its cases are in both, and the message names the two folders.
    let e = merge_into(&dir.0.join("twice"), &[shards[0].clone(), shards[0].clone()]).unwrap_err().to_string();
    assert!(e.contains("case 0 is in") && e.contains("shard-0 too"), "{e}");
}

fn libc_sigint() -> i32 {
    2
}
