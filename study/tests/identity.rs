//! The same study gives the same table bit for bit (all but the wall time) on 1 thread, on 2
//! threads, on 2 worker processes, as 4 shards merged, and resumed after an interruption; and
//! its metrics are those of the FMU's known solution.

mod common;

use std::sync::Mutex;

use common::{serve_if_worker, shared_fmu, worker_command, Scratch};
use quadfmi_study::{merge_into, run_into, CaseOptions, Selection, Status, Study, Table, Workers};

#[test]
fn worker_role() {
    serve_if_worker();
}

/// Two Dahlquist FMUs (x' = -k x, x(0) = 1, explicit Euler with h = 0.1) over 1 s: a.k on a
/// grid, b.k drawn uniformly, 4 samples: 12 cases.
fn study(dir: &Scratch) -> std::path::PathBuf {
    let fmu = shared_fmu("fmi3-reference/Dahlquist.fmu");
    dir.write(
        "system.toml",
        &format!(
            "record = [\"a.x\", \"b.x\"]\n[master]\nstop = 1.0\n[instances.a]\nfmu = \"{0}\"\nperiod = 0.1\n[instances.b]\nfmu = \"{0}\"\nperiod = 0.1\n",
            fmu.display()
        ),
    );
    dir.write(
        "study.toml",
        "system = \"system.toml\"\nseed = 2024\nsamples = 4\n\n[factors]\na.k = [0.5, 1.0, 2.0]\n\"b.k\" = { uniform = [0.1, 3.0] }\n\n[metrics]\nfinal_a = { final = \"a.x\" }\nintegral_a = { integral_abs = \"a.x\" }\nhalf_b = { first_time = \"b.x < 0.5\" }\nmean_b = { mean = \"b.x\" }\n",
    )
}

fn run(study: &Study, cases: &[u64], workers: &Workers) -> Table {
    let rows = Mutex::new(Vec::new());
    let signal = study
        .run_cases(cases.iter().copied(), workers, &CaseOptions::default(), &|r| rows.lock().unwrap().push(r))
        .unwrap();
    assert_eq!(signal, None);
    Table::from_rows(study.columns(), study.hash(), study.case_count(), rows.into_inner().unwrap()).unwrap()
}

#[test]
fn metrics_are_those_of_explicit_euler() {
    let dir = Scratch::new("euler");
    let study = Study::load(&study(&dir)).unwrap();
    assert_eq!(study.case_count(), 12);
    let table = run(&study, &(0..12).collect::<Vec<_>>(), &Workers::Threads(1));
    for row in &table.rows {
        assert_eq!(row.status, Status::Ok, "{}", row.message);
        let k = row.parameters[0].as_f64().unwrap();
        // x_n = r^n with r = 1 - 0.1 k; the trapezoid rule over the 11 samples is
        // 0.1 (Σ r^n - (1 + r^10) / 2).
        let r = 1.0 - 0.1 * k;
        assert!((row.metrics[0] - r.powi(10)).abs() < 1e-12, "final x for k = {k}");
        let sum: f64 = (0..=10).map(|n| r.powi(n)).sum();
        assert!((row.metrics[1] - 0.1 * (sum - 0.5 * (1.0 + r.powi(10)))).abs() < 1e-12);
        // b: the first n with (1 - 0.1 k_b)^n < 0.5, at t = 0.1 n; NaN if none up to n = 10.
        let kb = row.parameters[1].as_f64().unwrap();
        let rb = 1.0 - 0.1 * kb;
        let expected = (0..=10).find(|&n| rb.powi(n) < 0.5).map_or(f64::NAN, |n| n as f64 / 10.0);
        let got = row.metrics[2];
        assert!(
            got == expected || (got.is_nan() && expected.is_nan()) || (got - expected).abs() < 1e-12,
            "{got} {expected}"
        );
    }
    // The draws are the same at every grid point (common random numbers).
    assert_eq!(table.rows[1].parameters[1], table.rows[5].parameters[1]);
}

#[test]
fn one_thread_two_workers_four_shards_and_a_resume_give_one_table() {
    let dir = Scratch::new("identity");
    let path = study(&dir);
    let study = Study::load(&path).unwrap();
    let all: Vec<u64> = (0..study.case_count()).collect();
    let reference = run(&study, &all, &Workers::Threads(1)).to_csv_without_wall_time();
    assert_eq!(reference.lines().count(), 13);

    assert_eq!(run(&study, &all, &Workers::Threads(2)).to_csv_without_wall_time(), reference, "2 threads");
    let command = worker_command(&path, "worker_role");
    let processes = Workers::Processes { workers: 2, command: &command };
    assert_eq!(run(&study, &all, &processes).to_csv_without_wall_time(), reference, "2 worker processes");

    // Four shards, each into its own folder, merged.
    let shards: Vec<_> = (0..4).map(|k| dir.0.join(format!("shard-{k}"))).collect();
    for (k, out) in shards.iter().enumerate() {
        let cases = Selection { range: None, shard: Some((k as u64, 4)) }.cases(study.case_count()).unwrap();
        run_into(&study, cases, &Workers::Threads(1), &CaseOptions::default(), out, false, &|_, _| {}).unwrap();
    }
    let merged = merge_into(&dir.0.join("merged"), &shards).unwrap();
    assert_eq!(merged.to_csv_without_wall_time(), reference, "4 shards merged");
    let written = std::fs::read_to_string(dir.0.join("merged/results.csv")).unwrap();
    assert_eq!(
        Table { rows: Table::read_rows(&path, &written, &study.columns()).unwrap(), ..merged.clone() }
            .to_csv_without_wall_time(),
        reference
    );
    // A shard missing makes the merge fail, naming what is missing.
    let e = merge_into(&dir.0.join("partial"), &shards[..3]).unwrap_err().to_string();
    assert!(e.contains("3 of 12 cases are missing (first: 3, 7, 11)"), "{e}");

    // An interrupted run leaves only its journal: five rows. A resume runs the other seven.
    let out = dir.0.join("resumed");
    run_into(
        &study,
        Selection { range: Some((0, 5)), shard: None }.cases(12).unwrap(),
        &Workers::Threads(1),
        &CaseOptions::default(),
        &out,
        false,
        &|_, _| {},
    )
    .unwrap();
    std::fs::rename(out.join("results.csv"), out.join("results.partial.csv")).unwrap();
    let ran = Mutex::new(0);
    let finished = run_into(
        &study,
        quadfmi_study::Cases::all(12),
        &Workers::Threads(2),
        &CaseOptions::default(),
        &out,
        true,
        &|_, _| *ran.lock().unwrap() += 1,
    )
    .unwrap();
    assert_eq!((finished.resumed, *ran.lock().unwrap()), (5, 7));
    assert_eq!(finished.table.to_csv_without_wall_time(), reference, "resumed");
    assert!(!out.join("results.partial.csv").exists(), "the journal goes when the run ends");
    for name in ["results.parquet", "summary.md", "figures/final_a-vs-a.k.svg", "figures/mean_b-vs-b.k.svg"] {
        assert!(out.join(name).is_file(), "{name} written");
    }
}
