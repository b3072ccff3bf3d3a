//! `quadfmi run` of an FMU with 10^5 outputs: set-up is linear in the number of variables, so
//! recording every output (no `record` list) and recording a structured vector by its base
//! name both finish, with one column per output, in document order, each holding the time;
//! and `quadfmi inspect` of such an FMU piped into a reader that stops early ends quietly.

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A folder removed when the test ends.
struct Dir(PathBuf);

impl Dir {
    fn new(name: &str) -> Dir {
        let dir = std::env::temp_dir().join(format!("quadfmi-wide-test-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Dir(dir)
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// An FMI 2.0 FMU over the library of `tests/fmus/misbehaving` (whose `fmi2GetReal` returns
/// the time for every value reference but 0) with `n` Real outputs named by `name(i)`, value
/// references 1..=n.
fn wide_fmu(dir: &Path, n: usize, name: impl Fn(usize) -> String) -> PathBuf {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fmus/misbehaving/misbehaving.c");
    let library = dir.join("misbehaving.so");
    let status = Command::new("cc")
        .args(["-shared", "-fPIC", "-O1", "-o"])
        .arg(&library)
        .arg(source)
        .status()
        .expect("a C compiler (cc)");
    assert!(status.success(), "cc failed");
    let mut xml = String::from(
        "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"Wide\" guid=\"{wide}\">\n\
         <CoSimulation modelIdentifier=\"misbehaving\" canHandleVariableCommunicationStepSize=\"true\"/>\n<ModelVariables>\n\
         <ScalarVariable name=\"at\" valueReference=\"0\" causality=\"parameter\" variability=\"fixed\"><Real start=\"1e300\"/></ScalarVariable>\n\
         <ScalarVariable name=\"mode\" valueReference=\"0\" causality=\"parameter\" variability=\"fixed\"><Integer start=\"0\"/></ScalarVariable>\n",
    );
    for i in 1..=n {
        xml.push_str(&format!(
            "<ScalarVariable name=\"{}\" valueReference=\"{i}\" causality=\"output\"><Real/></ScalarVariable>\n",
            name(i)
        ));
    }
    xml.push_str("</ModelVariables>\n<ModelStructure><Outputs>\n");
    for i in 1..=n {
        xml.push_str(&format!("<Unknown index=\"{}\" dependencies=\"\"/>\n", i + 2));
    }
    xml.push_str("</Outputs></ModelStructure>\n</fmiModelDescription>\n");
    let fmu = dir.join("wide.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    zip.write_all(xml.as_bytes()).unwrap();
    zip.start_file("binaries/linux64/misbehaving.so", options).unwrap();
    std::io::copy(&mut std::fs::File::open(&library).unwrap(), &mut zip).unwrap();
    zip.finish().unwrap();
    fmu
}

/// Runs instance `w` of `fmu` from 0 to 0.3 s every 0.1 s with the `record` line `record`
/// (empty for none); returns the CSV.
fn run(dir: &Path, fmu: &Path, record: &str) -> String {
    let system = dir.join("system.toml");
    let csv = dir.join("out.csv");
    std::fs::write(
        &system,
        format!("{record}\n[master]\nstop = 0.3\n\n[instances.w]\nfmu = \"{}\"\nperiod = 0.1\n", fmu.display()),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_quadfmi"))
        .arg("run")
        .arg(&system)
        .arg("--output")
        .arg(&csv)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    std::fs::read_to_string(csv).unwrap()
}

/// The CSV has the header `time,<columns>` and rows at 0, 0.1, 0.2, 0.3 s with every value
/// the time.
fn assert_every_column_holds_the_time(csv: &str, columns: &[String]) {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time");
    assert_eq!(header.len(), columns.len() + 1);
    assert!(header[1..].iter().zip(columns).all(|(h, c)| h == c), "header differs from {:?}...", &columns[..3]);
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 4);
    for (k, row) in rows.iter().enumerate() {
        let values: Vec<f64> = row.split(',').map(|v| v.parse().unwrap()).collect();
        let t = k as f64 / 10.0;
        assert_eq!(values.len(), columns.len() + 1);
        assert!(values.iter().all(|&v| v == t), "row {k}: {:?}...", &values[..3]);
    }
}

const OUTPUTS: usize = 100_000;

#[test]
fn every_output_of_a_model_with_100000_outputs_is_recorded() {
    let dir = Dir::new("all");
    let fmu = wide_fmu(&dir.0, OUTPUTS, |i| format!("y{i}"));
    let csv = run(&dir.0, &fmu, "");
    let columns: Vec<String> = (1..=OUTPUTS).map(|i| format!("w.y{i}")).collect();
    assert_every_column_holds_the_time(&csv, &columns);
}

#[test]
fn a_structured_vector_of_100000_elements_is_recorded_by_its_name() {
    let dir = Dir::new("vector");
    let fmu = wide_fmu(&dir.0, OUTPUTS, |i| format!("y[{i}]"));
    let csv = run(&dir.0, &fmu, "record = [\"w.y\"]");
    let columns: Vec<String> = (1..=OUTPUTS).map(|i| format!("w.y[{i}]")).collect();
    assert_every_column_holds_the_time(&csv, &columns);
}

#[test]
fn inspect_piped_into_a_reader_that_stops_early_ends_quietly() {
    let dir = Dir::new("inspect-head");
    // A listing of 10^4 variables: far more than a pipe holds, so `quadfmi` is still writing
    // when the reader goes.
    let fmu = wide_fmu(&dir.0, 10_000, |i| format!("y{i}"));
    let mut inspect = Command::new(env!("CARGO_BIN_EXE_quadfmi"))
        .arg("inspect")
        .arg(&fmu)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(inspect.stdout.take().unwrap()).read_line(&mut first).unwrap();
    let out = inspect.wait_with_output().unwrap();
    assert!(first.starts_with("model:"), "{first}");
    assert!(out.status.success(), "{:?}: {}", out.status, String::from_utf8_lossy(&out.stderr));
    assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
}
