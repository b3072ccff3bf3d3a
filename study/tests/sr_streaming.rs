//! The simulated-reality study (`scenarios/sr_study.toml`, 40 flights of 30 s, every Table 5.2
//! index): each case's metrics computed as its rows arrive equal to the bit those of its whole
//! recorded flight. It flies the packed FMUs of `dist/`, so it runs on demand, after
//! `make fmus`: `cargo test --release -p quadfmi-study --test sr_streaming -- --ignored`.

use std::path::Path;
use std::sync::Mutex;

use quadfmi_experiment::flight::Record;
use quadfmi_master::Observer;
use quadfmi_study::{CaseOptions, Status, Study, Workers};
use quadfmi_system::BuildOptions;

#[test]
#[ignore = "flies the FMUs of dist/ (make fmus)"]
fn the_sr_study_streamed_equals_its_recorded_flights_bit_for_bit() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/sr_study.toml");
    let study = Study::load(&path).unwrap();
    let rows = Mutex::new(Vec::new());
    let cases = 0..study.case_count();
    study
        .run_cases(cases.clone(), &Workers::Threads(2), &CaseOptions::default(), &|r| rows.lock().unwrap().push(r))
        .unwrap();
    let mut rows = rows.into_inner().unwrap();
    rows.sort_by_key(|r| r.case);
    assert_eq!(rows.len(), 40);
    for (index, row) in cases.zip(&rows) {
        assert_eq!(row.status, Status::Ok, "{}", row.message);
        let case = study.case(index).unwrap();
        let build = BuildOptions { stop: study.stop(), starts: case.starts, ..BuildOptions::default() };
        let mut record = Record::default();
        let mut observers: [&mut dyn Observer; 1] = [&mut record];
        study.systems()[case.system].instantiate(&build).unwrap().run(&mut observers).unwrap();
        assert_eq!(record.times.len(), 30001);
        let mut thesis = quadfmi_study::thesis::Cache::default();
        let recorded: Vec<f64> = study.metrics().iter().map(|m| m.of(&record, &mut thesis).unwrap()).collect();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&row.metrics), bits(&recorded), "case {index}");
    }
}
