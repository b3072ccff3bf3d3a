//! A study's identity is every file a case reads (the study file, the system file, each FMU
//! archive, each CSV signal file): shards or journals made from other files do not merge or
//! resume, and a worker process that loaded other files than its run refuses its cases. A
//! journal or table cut short while it was written resumes; one edited does not.

mod common;

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use common::{serve_if_worker, shared_fmu, worker_command, Scratch};
use quadfmi_study::{merge_into, run_into, CaseOptions, Cases, Selection, Study, Table, Workers};

#[test]
fn worker_role() {
    serve_if_worker();
}

const STUDY: &str = "system = \"system.toml\"\nseed = 7\nsamples = 2\n\n[factors]\na.k = [0.5, 1.0, 2.0]\n\"b.k\" = { uniform = [0.1, 3.0] }\n\n[metrics]\nfinal_a = { final = \"a.x\" }\nmean_b = { mean = \"b.x\" }\nfinal_b = { final = \"b.x\" }\n";

/// The Dahlquist study of `identity.rs` over copies of its inputs in `dir`: the FMU
/// (`dahlquist.fmu`, for instances a and b), a signal file (`wind.csv`) and b's parameter
/// file (`b.ssv`): 6 cases.
fn study(dir: &Path) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::copy(shared_fmu("fmi3-reference/Dahlquist.fmu"), dir.join("dahlquist.fmu")).unwrap();
    std::fs::write(dir.join("wind.csv"), "time,u\n0,0.5\n1,1.5\n").unwrap();
    std::fs::write(
        dir.join("b.ssv"),
        "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"b\"><ssv:Parameters><ssv:Parameter name=\"k\"><ssv:Real value=\"1.5\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("system.toml"),
        "record = [\"a.x\", \"b.x\"]\n[master]\nstop = 1.0\n[instances.a]\nfmu = \"dahlquist.fmu\"\nperiod = 0.1\n[instances.b]\nfmu = \"dahlquist.fmu\"\nperiod = 0.1\nparameters = \"b.ssv\"\n[signals.wind]\nfile = \"wind.csv\"\nperiod = 0.1\n",
    )
    .unwrap();
    std::fs::write(dir.join("study.toml"), STUDY).unwrap();
    dir.join("study.toml")
}

/// One byte of the FMU changed (the modification time of its first entry, so that it still
/// loads and runs the same), a digit of the signal file or of the parameter file, or a space
/// added to the system file.
const CHANGES: [(&str, &str); 4] = [
    ("dahlquist.fmu", "FMU of instance 'a' of system 1"),
    ("wind.csv", "signal file of 'wind'"),
    ("b.ssv", "parameter file 1 of instance 'b'"),
    ("system.toml", "system file 1"),
];

fn change(dir: &Path, file: &str) {
    let path = dir.join(file);
    let mut bytes = std::fs::read(&path).unwrap();
    match file {
        "dahlquist.fmu" => bytes[10] ^= 1,
        "wind.csv" | "b.ssv" => *bytes.iter_mut().rev().find(|b| **b == b'5').unwrap() = b'6',
        _ => bytes.extend_from_slice(b"\n"),
    }
    std::fs::write(&path, bytes).unwrap();
}

fn into(study: &Study, cases: Cases, out: &Path, resume: bool) -> quadfmi_study::Finished {
    run_into(study, cases, &Workers::Threads(1), &CaseOptions::default(), out, resume, &|_, _| {}).unwrap()
}

fn shard(k: u64, n: u64, count: u64) -> Cases {
    Selection { range: None, shard: Some((k, n)) }.cases(count).unwrap()
}

fn range(a: u64, b: u64, count: u64) -> Cases {
    Selection { range: Some((a, b)), shard: None }.cases(count).unwrap()
}

fn reference(path: &Path) -> String {
    let study = Study::load(path).unwrap();
    let rows = Mutex::new(Vec::new());
    study
        .run_cases(0..study.case_count(), &Workers::Threads(1), &CaseOptions::default(), &|r| {
            rows.lock().unwrap().push(r)
        })
        .unwrap();
    Table::from_rows(study.columns(), study.hash(), study.case_count(), rows.into_inner().unwrap())
        .unwrap()
        .to_csv_without_wall_time()
}

#[test]
fn the_identity_covers_every_file_a_case_reads_and_no_path() {
    let dir = Scratch::new("inputs-identity");
    let path = study(&dir.0.join("one"));
    let study0 = Study::load(&path).unwrap();
    let whats: Vec<&str> = study0.inputs().iter().map(|i| i.what.as_str()).collect();
    assert_eq!(
        whats,
        [
            "study file",
            "system file 1",
            "FMU of instance 'a' of system 1",
            "FMU of instance 'b' of system 1",
            "signal file of 'wind' of system 1",
            "parameter file 1 of instance 'b' of system 1"
        ]
    );
    // The same files in another folder are the same study.
    let moved = study(&dir.0.join("two"));
    assert_eq!(Study::load(&moved).unwrap().hash(), study0.hash());
    for (file, what) in CHANGES {
        let path = study(&dir.0.join(format!("changed-{file}")));
        change(path.parent().unwrap(), file);
        let changed = Study::load(&path).unwrap();
        assert_ne!(changed.hash(), study0.hash(), "{file}");
        let differs = quadfmi_study::study::first_difference(changed.inputs(), study0.inputs()).unwrap();
        assert!(differs.contains(what) && differs.contains(file), "{file}: {differs}");
    }
}

#[test]
fn shards_and_journals_of_other_inputs_neither_merge_nor_resume() {
    let dir = Scratch::new("inputs-merge");
    for (file, what) in CHANGES {
        let base = dir.0.join(file);
        let path = study(&base);
        let first = Study::load(&path).unwrap();
        let count = first.case_count();
        into(&first, shard(0, 2, count), &base.join("shard-0"), false);
        into(&first, range(0, 3, count), &base.join("resumed"), false);
        change(&base, file);
        let second = Study::load(&path).unwrap();
        into(&second, shard(1, 2, count), &base.join("shard-1"), false);
        let shards = [base.join("shard-0"), base.join("shard-1")];
        let e = merge_into(&base.join("merged"), &shards).unwrap_err().to_string();
        assert!(
            e.starts_with(&format!(
                "{}: it was made from other inputs than {}",
                shards[1].display(),
                shards[0].display()
            )) && e.contains(what),
            "{file}: {e}"
        );
        assert!(!base.join("merged").exists(), "{file}: nothing written");
        let e = run_into(
            &second,
            Cases::all(count),
            &Workers::Threads(1),
            &CaseOptions::default(),
            &base.join("resumed"),
            true,
            &|_, _| {},
        )
        .err()
        .unwrap()
        .to_string();
        assert!(e.contains("holds results of other inputs") && e.contains(what), "{file}: {e}");
    }
}

/// Cases 0..4 run, then the run "killed": its rows only in the journal.
fn killed_after_four(study: &Study, out: &Path) -> String {
    into(study, range(0, 4, study.case_count()), out, false);
    std::fs::rename(out.join("results.csv"), out.join("results.partial.csv")).unwrap();
    std::fs::read_to_string(out.join("results.partial.csv")).unwrap()
}

#[test]
fn a_journal_or_table_cut_short_resumes_to_the_same_table() {
    let dir = Scratch::new("inputs-torn");
    let path = study(&dir.0.join("s"));
    let reference = reference(&path);
    let study = Study::load(&path).unwrap();
    let out = dir.0.join("out");
    let journal = killed_after_four(&study, &out);
    let last = journal[..journal.len() - 1].rfind('\n').unwrap() + 1;
    let cuts: Vec<(&str, String, usize)> = vec![
        ("cut mid-line", journal[..journal.len() - 7].to_string(), 3),
        ("cut after a comma", journal[..last + 2].to_string(), 3),
        ("only the line break lost", journal[..journal.len() - 1].to_string(), 3),
        ("too few fields, then a line break", format!("{}3,0.5\n", &journal[..last]), 3),
        ("cut inside the header", "case,a.".to_string(), 0),
    ];
    for (how, text, kept) in cuts {
        std::fs::write(out.join("results.partial.csv"), &text).unwrap();
        let _ = std::fs::remove_file(out.join("results.csv"));
        let finished = into(&study, Cases::all(6), &out, true);
        assert_eq!(finished.resumed, kept, "{how}");
        assert_eq!(finished.table.to_csv_without_wall_time(), reference, "{how}");
        assert!(
            finished.notes.len() == 1 && finished.notes[0].contains("was cut short"),
            "{how}: {:?}",
            finished.notes
        );
        assert!(finished.notes[0].contains("results.partial.csv"), "{how}");
        // And again from there: the journal was rewritten, so it is whole.
        std::fs::rename(out.join("results.csv"), out.join("results.partial.csv")).unwrap();
        let again = into(&study, Cases::all(6), &out, true);
        assert_eq!((again.resumed, again.notes.len()), (6, 0), "{how}");
    }
    // A table cut short (the write of results.csv did not end): its lost rows run again.
    let table = std::fs::read_to_string(out.join("results.csv")).unwrap();
    for cut in [table.len() - 3, table.len() / 2] {
        std::fs::write(out.join("results.csv"), &table[..cut]).unwrap();
        let finished = into(&study, Cases::all(6), &out, true);
        assert!(finished.resumed < 6, "cut at {cut}");
        assert_eq!(finished.table.to_csv_without_wall_time(), reference, "cut at {cut}");
        assert!(finished.notes[0].contains("results.csv"), "{:?}", finished.notes);
    }
}

#[test]
fn an_edited_row_or_a_line_torn_in_the_middle_is_refused_naming_file_and_line() {
    let dir = Scratch::new("inputs-edited");
    let path = study(&dir.0.join("s"));
    let study = Study::load(&path).unwrap();
    let out = dir.0.join("out");
    let journal = killed_after_four(&study, &out);
    let lines: Vec<&str> = journal.lines().collect();
    // Line 3 is case 1: a.k = 0.5 and a b.k drawn.
    let with_line_3 = |line: &str| {
        let mut l = lines.clone();
        l[2] = line;
        l.join("\n") + "\n"
    };
    let case1: Vec<&str> = lines[2].split(',').collect();
    let edits = |changes: &[(usize, &'static str)]| {
        let mut f = case1.clone();
        for (k, v) in changes {
            f[*k] = v;
        }
        f.join(",")
    };
    let edit = |k: usize, v: &'static str| edits(&[(k, v)]);
    let cases = [
        ("a factor edited", with_line_3(&edit(1, "1.0")), "case 1 has a.k = 1.0, but the study's case 1 has a.k = 0.5"),
        ("a drawn factor edited", with_line_3(&edit(2, "0.25")), "case 1 has b.k = 0.25"),
        (
            "the metrics removed",
            with_line_3(&edits(&[(3, ""), (4, ""), (5, "")])),
            "case 1 is ok but lacks its metrics",
        ),
        ("a metric not a number", with_line_3(&edit(4, "x")), "metric 'x' is not a number"),
        ("a status changed", with_line_3(&edit(6, "failed")), "case 1 is failed but has metrics"),
        ("torn in the middle", with_line_3(&case1[..6].join(",")), "a row has 6 fields, not 9"),
        ("a case number past the end", with_line_3(&edit(0, "99")), "case 99 does not exist"),
    ];
    for (how, text, says) in cases {
        std::fs::write(out.join("results.partial.csv"), &text).unwrap();
        let e = run_into(&study, Cases::all(6), &Workers::Threads(1), &CaseOptions::default(), &out, true, &|_, _| {})
            .err()
            .unwrap_or_else(|| panic!("{how}: resumed"))
            .to_string();
        let at = format!("{}:3: ", out.join("results.partial.csv").display());
        assert!(e.contains(&at) && e.contains(says), "{how}: {e}");
    }
    // The same case in the table and in the journal with another metric.
    std::fs::write(out.join("results.partial.csv"), &journal).unwrap();
    std::fs::write(out.join("results.csv"), with_line_3(&edit(3, "0.125"))).unwrap();
    let e = run_into(&study, Cases::all(6), &Workers::Threads(1), &CaseOptions::default(), &out, true, &|_, _| {})
        .err()
        .unwrap()
        .to_string();
    let at = format!("{}:3: ", out.join("results.partial.csv").display());
    assert!(e.contains(&at) && e.contains("case 1 has another row in") && e.contains("results.csv (line 3)"), "{e}");
}

#[test]
fn a_worker_that_loaded_other_files_refuses_and_the_run_stops() {
    let dir = Scratch::new("inputs-worker");
    type Edit = fn(&Path);
    let edits: [(&str, Edit); 4] = [
        ("the study file edited", |d| {
            std::fs::write(d.join("study.toml"), STUDY.replace("0.5, 1.0", "0.5, 1.5")).unwrap()
        }),
        ("the study file broken", |d| std::fs::write(d.join("study.toml"), "samples = \n").unwrap()),
        ("the FMU changed", |d| change(d, "dahlquist.fmu")),
        ("the signal file changed", |d| change(d, "wind.csv")),
    ];
    for (how, edit) in edits {
        let base = dir.0.join(how.replace(' ', "-"));
        let path = study(&base);
        let study = Study::load(&path).unwrap();
        edit(&base);
        let command = worker_command(&path, "worker_role");
        let rows = Mutex::new(0);
        let e = study
            .run_cases(0..6, &Workers::Processes { workers: 2, command: &command }, &CaseOptions::default(), &|_| {
                *rows.lock().unwrap() += 1
            })
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("a worker process refused its cases"), "{how}: {e}");
        let names = match how {
            "the study file broken" => "cannot load the study",
            "the study file edited" => "the study file",
            "the FMU changed" => "the FMU of instance 'a'",
            _ => "the signal file of 'wind'",
        };
        assert!(e.contains(names), "{how}: {e}");
        assert_eq!(*rows.lock().unwrap(), 0, "{how}: no row of the other files");
    }
    // Unchanged files: the workers serve.
    let path = study(&dir.0.join("unchanged"));
    let study = Study::load(&path).unwrap();
    let command = worker_command(&path, "worker_role");
    let rows = Mutex::new(0);
    study
        .run_cases(0..6, &Workers::Processes { workers: 2, command: &command }, &CaseOptions::default(), &|_| {
            *rows.lock().unwrap() += 1
        })
        .unwrap();
    assert_eq!(*rows.lock().unwrap(), 6);
}
