//! An FMU that returns Error stops the run cleanly: the rows recorded so far are on disk and
//! the message names the instance, the time, the call and the FMU's own log lines.

use quadfmi_fmi_import::ErrorKind;
use quadfmi_master::{CsvRecorder, Observer};
use quadfmi_system::{BuildOptions, System};

use crate::util::{fmu, patched_fmu, system_file};

#[test]
fn fmu_error_keeps_the_partial_csv_and_quotes_the_fmu_log() {
    let file = system_file("");
    // The Reference BouncingBall accepts h only before and during initialisation; declared as an
    // input, the first value set while stepping makes fmi3SetFloat64 return Error. The master
    // sets an input only when its value changes: the first time at t = 0.001, where the height
    // signal starts to fall.
    let ball = patched_fmu(&fmu("fmi3-reference/BouncingBall.fmu"), file.dir.path(), "FaultyBall", |xml| {
        xml.replace(
            "name=\"h\" valueReference=\"1\" causality=\"output\"",
            "name=\"h\" valueReference=\"1\" causality=\"input\"",
        )
    });
    std::fs::write(file.dir.path().join("height.csv"), "time,h\n0,1\n1,0.5\n").expect("csv");
    let text = format!(
        "connections = [[\"height.h\", \"ball.h\"]]\nrecord = [\"ball.v\", \"height.h\"]\n[master]\nstop = 1.0\nalgorithm = \"jacobi\"\n[instances.ball]\nfmu = \"{}\"\n[signals.height]\nfile = \"height.csv\"\n",
        ball.display()
    );
    std::fs::write(&file.path, text).expect("system");
    let system = System::load(&file.path).expect("load");
    let exec = system.instantiate(&BuildOptions::default()).expect("instantiate");
    let csv_path = file.dir.path().join("out.csv");
    let mut csv = CsvRecorder::create(&csv_path).expect("csv");
    let e = {
        let mut observers: [&mut dyn Observer; 1] = [&mut csv];
        exec.run(&mut observers).expect_err("the FMU fails")
    };
    assert_eq!(e.kind(), ErrorKind::Fmu);
    assert_eq!(e.instance(), Some("ball"));
    assert_eq!(e.call(), Some("fmi3SetFloat64"));
    assert_eq!(e.time(), Some(0.001));
    let text = e.to_string();
    assert!(text.contains("returned Error"), "{text}");
    assert!(text.contains("Variable \"h\" can only be set"), "FMU log missing: {text}");
    // Initialisation passed and the rows up to the failing call were recorded.
    let written = std::fs::read_to_string(&csv_path).expect("read csv");
    let lines: Vec<&str> = written.lines().collect();
    assert_eq!(lines.len(), 3, "{lines:?}");
    assert_eq!(lines[..2], ["time,ball.v,height.h", "0,0,1"]);
    assert!(lines[2].starts_with("0.001,") && lines[2].ends_with(",0.9995"), "{lines:?}");
}
