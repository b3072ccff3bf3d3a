//! A study's metrics, computed as each case's rows arrive, equal to the bit those computed
//! afterwards from the case's whole recorded series (as studies computed them before): the
//! same study run both ways, on the Van der Pol oscillator over a grid of its damping.

mod common;

use std::sync::Mutex;

use common::{shared_fmu, Scratch};
use quadfmi_experiment::flight::Record;
use quadfmi_master::Observer;
use quadfmi_study::{CaseOptions, Status, Study, Workers};
use quadfmi_system::BuildOptions;

fn study(dir: &Scratch) -> std::path::PathBuf {
    let fmu = shared_fmu("fmi3-reference/VanDerPol.fmu");
    dir.write(
        "system.toml",
        &format!(
            "record = [\"osc.x0\", \"osc.x1\"]\n[master]\nstop = 20.0\nrecord_interval = 0.01\n[instances.osc]\nfmu = \"{}\"\nperiod = 0.01\n",
            fmu.display()
        ),
    );
    dir.write(
        "study.toml",
        "system = \"system.toml\"\nstop = 12.5\n\n[factors]\nosc.mu = [0.1, 0.5, 1.0, 2.0, 4.0]\n\n[metrics]\n\
         final_x0 = { final = \"osc.x0\" }\nmin_x0 = { min = \"osc.x0\" }\nmax_x1 = { max = \"osc.x1\" }\n\
         mean_x0 = { mean = \"osc.x0\" }\nrms_x1 = { rms = \"osc.x1\" }\nabs_x1 = { integral_abs = \"osc.x1\" }\n\
         first_negative = { first_time = \"osc.x0 < -1\" }\nrms_x0 = { rms = \"osc.x0\" }\n",
    )
}

#[test]
fn metrics_as_the_rows_arrive_equal_those_of_the_whole_series_bit_for_bit() {
    let dir = Scratch::new("streaming");
    let study = Study::load(&study(&dir)).unwrap();
    let rows = Mutex::new(Vec::new());
    let cases = 0..study.case_count();
    study
        .run_cases(cases.clone(), &Workers::Threads(1), &CaseOptions::default(), &|r| rows.lock().unwrap().push(r))
        .unwrap();
    let mut rows = rows.into_inner().unwrap();
    rows.sort_by_key(|r| r.case);
    assert_eq!(rows.len(), 5);
    for (index, row) in cases.zip(&rows) {
        assert_eq!(row.status, Status::Ok, "{}", row.message);
        // The same case recorded whole, its metrics computed from the series.
        let case = study.case(index).unwrap();
        let build = BuildOptions { stop: study.stop(), starts: case.starts, ..BuildOptions::default() };
        let mut record = Record::default();
        let mut observers: [&mut dyn Observer; 1] = [&mut record];
        study.systems()[case.system].instantiate(&build).unwrap().run(&mut observers).unwrap();
        assert_eq!(record.times.len(), 1251, "12.5 s at 10 ms");
        let mut thesis = quadfmi_study::thesis::Cache::default();
        let recorded: Vec<f64> = study.metrics().iter().map(|m| m.of(&record, &mut thesis).unwrap()).collect();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&row.metrics), bits(&recorded), "case {index}: {:?} against {recorded:?}", row.metrics);
        // And they are numbers of this flight: the oscillator leaves x0 = 2 and crosses -1.
        assert!(row.metrics[1] < -1.0 && row.metrics[6] > 0.0 && row.metrics[6] < 12.5, "{:?}", row.metrics);
    }
}
