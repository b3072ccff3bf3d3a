//! Every configuration error names the file, the line and the culprit.

use crate::util::{fmu, patched_fmu, system_error, system_file};
use quadfmi_fmi_import::ErrorKind;
use quadfmi_system::System;

const BALL_AND_CHASSIS: &str = r#"CONNECTIONS
[master]
stop = 1.0
base_step = 1e-3

[instances.ball]
fmu = "{fmus}/fmi3-reference/BouncingBall.fmu"

[instances.chassis]
fmu = "{fmus}/fmi2-quarter-truck/Chassis.fmu"
period = 1e-3

[instances.stair]
fmu = "{fmus}/fmi3-reference/Stair.fmu"
"#;

fn with_connections(c: &str) -> String {
    BALL_AND_CHASSIS.replace("CONNECTIONS", c)
}

fn assert_names(e: &quadfmi_fmi_import::Error, line: usize, culprit: &str) {
    let text = e.to_string();
    assert!(text.contains(&format!("system.toml:{line}:")), "line {line} missing in: {text}");
    assert!(text.contains(culprit), "'{culprit}' missing in: {text}");
    assert_eq!(e.line(), Some(line), "{text}");
    assert!(e.file().is_some_and(|f| f.ends_with("system.toml")), "{text}");
}

#[test]
fn unknown_instance() {
    let e = system_error(&with_connections("connections = [\n  [\"ball.h\", \"nobody.force\"],\n]"));
    assert_names(&e, 2, "unknown instance 'nobody'");
}

#[test]
fn unknown_variable() {
    let e = system_error(&with_connections("connections = [\n  [\"ball.height\", \"chassis.force\"],\n]"));
    assert_names(&e, 2, "unknown variable 'height'");
}

#[test]
fn output_to_output() {
    let e = system_error(&with_connections("connections = [[\"ball.h\", \"chassis.velocity\"]]"));
    assert_names(&e, 1, "'velocity' is an output, not an input");
}

#[test]
fn type_mismatch() {
    let e = system_error(&with_connections("\nconnections = [[\"stair.counter\", \"chassis.force\"]]"));
    assert_names(&e, 2, "type mismatch: 'stair.counter' is Int32 but 'chassis.force' is Float64");
}

#[test]
fn unit_mismatch() {
    let file = system_file("");
    let chassis = patched_fmu(&fmu("fmi2-quarter-truck/Chassis.fmu"), file.dir.path(), "ChassisN", |xml| {
        xml.replace(
            "name=\"force\" valueReference=\"4\" variability=\"discrete\" causality=\"input\">\n\t\t\t<Real start",
            "name=\"force\" valueReference=\"4\" variability=\"discrete\" causality=\"input\">\n\t\t\t<Real unit=\"N\" start",
        )
    });
    let text = format!(
        "connections = [[\"ball.h\", \"chassis.force\"]]\n[master]\nstop = 1.0\n[instances.ball]\nfmu = \"{}\"\n[instances.chassis]\nfmu = \"{}\"\nperiod = 1e-3\n",
        fmu("fmi3-reference/BouncingBall.fmu").display(),
        chassis.display()
    );
    std::fs::write(&file.path, text).expect("write");
    let e = System::load(&file.path).err().expect("unit mismatch");
    assert_names(&e, 1, "unit mismatch: 'ball.h' is in m but 'chassis.force' is in N");
}

#[test]
fn period_not_a_multiple_of_the_base_step() {
    let text = BALL_AND_CHASSIS.replace("CONNECTIONS", "").replace("period = 1e-3", "period = 1.5e-3");
    let e = system_error(&text);
    assert_names(&e, 11, "period of instance 'chassis' 0.0015 s is not a positive multiple of the base step 0.001 s");
}

#[test]
fn algebraic_loop() {
    // The quarter truck's outputs declare no dependencies: they depend on every input.
    let text = r#"connections = [
  ["chassis.velocity", "wheel.in_vel"],
  ["wheel.out_spring_damper_f", "chassis.force"],
]
[master]
stop = 1.0
base_step = 1e-4
[instances.chassis]
fmu = "{fmus}/fmi2-quarter-truck/Chassis.fmu"
[instances.wheel]
fmu = "{fmus}/fmi2-quarter-truck/Wheel.fmu"
"#;
    let e = system_error(text);
    assert_eq!(e.kind(), ErrorKind::AlgebraicLoop);
    assert_names(&e, 2, "algebraic loop");
    assert!(e.to_string().contains("chassis.velocity") && e.to_string().contains("lines 2, 3"), "{e}");
}

#[test]
fn unknown_key_and_bad_toml() {
    let e = system_error("[master]\nstop = 1.0\nstep = 2\n");
    assert_names(&e, 3, "step");
    let e = system_error("[master]\nstop = = 1.0\n");
    assert_eq!(e.line(), Some(2), "{e}");
}

#[test]
fn start_value_of_the_wrong_type() {
    let text = BALL_AND_CHASSIS
        .replace("CONNECTIONS", "")
        .replace("fmi3-reference/BouncingBall.fmu\"", "fmi3-reference/BouncingBall.fmu\"\nstart = { e = \"high\" }");
    let e = system_error(&text);
    assert_names(&e, 8, "type mismatch: 'ball.e' is Float64 but the value \"high\" is a string");
}

fn start_error(value: &str) -> quadfmi_fmi_import::Error {
    let start = format!("fmi3-reference/BouncingBall.fmu\"\nstart = {{ e = {value} }}");
    system_error(&BALL_AND_CHASSIS.replace("CONNECTIONS", "").replace("fmi3-reference/BouncingBall.fmu\"", &start))
}

#[test]
fn a_start_value_that_is_not_finite_is_called_so() {
    assert_names(&start_error("nan"), 8, "type mismatch: 'ball.e' is Float64 but the value NaN is not finite");
}

#[test]
fn a_long_string_start_value_is_shown_cut_once() {
    let long = "x".repeat(1_000_000);
    let e = start_error(&format!("\"{long}\""));
    let text = e.to_string();
    assert_names(&e, 8, "is a string");
    assert!(text.contains("(1000000 bytes)"), "{}", &text[..text.len().min(300)]);
    assert!(text.len() < 1_000, "the message echoes the value: {} bytes", text.len());
}

#[test]
fn connecting_an_input_twice() {
    let e = system_error(&with_connections(
        "connections = [[\"ball.h\", \"chassis.force\"],\n [\"ball.v\", \"chassis.force\"]]",
    ));
    assert_names(&e, 2, "already connected");
}

#[test]
fn a_connection_of_three_names_is_refused_not_cut() {
    let e = system_error(&with_connections("connections = [\n  [\"ball.h\", \"chassis.force\", \"ball.v\"],\n]"));
    assert_names(&e, 2, "a connection is [output, input], but [\"ball.h\", \"chassis.force\", \"ball.v\"] has 3 names");
}

#[test]
fn a_connection_of_one_name_says_name() {
    let e = system_error(&with_connections("connections = [[\"ball.h\"]]"));
    assert_names(&e, 1, "but [\"ball.h\"] has 1 name");
    assert!(!e.to_string().contains("1 names"), "{e}");
}

#[test]
fn a_float_start_value_is_shown_as_written() {
    let text = with_connections("")
        .replace("fmi3-reference/Stair.fmu\"", "fmi3-reference/Stair.fmu\"\nstart = { counter = 1.5 }");
    let e = system_error(&text);
    assert!(e.to_string().contains("the value 1.5 is a float"), "{e}");
}

#[test]
fn tiny_and_huge_times_are_reported_in_a_few_digits() {
    let e = system_error(&with_connections("").replace("base_step = 1e-3", "base_step = 1e-308"));
    let text = e.to_string();
    assert!(text.contains("base step must be at least 1 ns, got 1e-308 s"), "{text}");
    let e = system_error(&with_connections("").replace("stop = 1.0", "stop = 1e308"));
    let text = e.to_string();
    assert!(text.contains("1e308 s is out of range") && text.len() < 200, "{text}");
}

#[test]
fn a_self_loop_names_the_line_of_its_connection() {
    let text = r#"connections = [
  ["chassis.velocity", "chassis.force"],
]
[master]
stop = 1.0
base_step = 1e-4
[instances.chassis]
fmu = "{fmus}/fmi2-quarter-truck/Chassis.fmu"
"#;
    let e = system_error(text);
    assert_eq!(e.kind(), ErrorKind::AlgebraicLoop);
    assert_names(&e, 2, "chassis.velocity -> chassis.force -> chassis.velocity");
    assert!(e.to_string().contains("(connection on line 2)"), "{e}");
}

#[test]
fn every_master_key_names_its_own_line() {
    // The [master] table on line 2, its keys on lines 3 to 6.
    let table = |start: &str, stop: &str, record_interval: &str| {
        format!(
            "\n[master]\nstart = {start}\nstop = {stop}\nbase_step = 1e-3\nrecord_interval = {record_interval}\n\n[instances.ball]\nfmu = \"{{fmus}}/fmi3-reference/BouncingBall.fmu\"\n"
        )
    };
    assert_names(&system_error(&table("1e308", "1.0", "1e-3")), 3, "start time = 1e308 s is out of range");
    assert_names(&system_error(&table("0.0", "1e308", "1e-3")), 4, "stop time = 1e308 s is out of range");
    assert_names(&system_error(&table("2.0", "1.0", "1e-3")), 4, "stop time 1 must be after start time 2");
    assert_names(
        &system_error(&table("0.0", "1.0", "1e-308")),
        6,
        "record interval 1e-308 s is not a positive multiple",
    );
    assert_names(
        &system_error(&table("0.0", "1.0", "1.5e-3")),
        6,
        "record interval 0.0015 s is not a positive multiple",
    );
    assert_names(&system_error(&table("0.0", "1.0", "1e308")), 6, "record interval = 1e308 s is out of range");
}

#[test]
fn a_tolerance_that_is_not_a_positive_number_names_its_line() {
    for bad in ["nan", "-1e-6", "0.0", "inf"] {
        let text =
            with_connections("").replacen("base_step = 1e-3\n", &format!("base_step = 1e-3\ntolerance = {bad}\n"), 1);
        let e = system_error(&text);
        assert_names(&e, 5, "must be a number > 0");
    }
}

#[test]
fn threads_that_are_not_a_whole_number_from_1_to_4096_name_their_line() {
    for bad in ["0", "-2", "5000"] {
        let text =
            with_connections("").replacen("base_step = 1e-3\n", &format!("base_step = 1e-3\nthreads = {bad}\n"), 1);
        let e = system_error(&text);
        assert_names(&e, 5, &format!("threads = {bad} must be a whole number from 1 to 4096"));
    }
    let text = with_connections("").replacen("base_step = 1e-3\n", "base_step = 1e-3\nthreads = 2.5\n", 1);
    assert!(system_error(&text).to_string().contains("system.toml:5:"));
    let text = with_connections("").replacen("base_step = 1e-3\n", "base_step = 1e-3\nthreads = 3\n", 1);
    let file = system_file(&text);
    assert!(System::load(&file.path).is_ok());
}

/// A stop time or record interval given in place of the file's (`--stop`, a study's `stop`,
/// Python's `stop=` and `record_interval=`) is named in its errors, not a line of the file.
#[test]
fn an_error_of_an_override_names_the_override_not_a_line_of_the_file() {
    use quadfmi_system::BuildOptions;
    let file = system_file(&with_connections(""));
    let system = System::load(&file.path).expect("load");
    let cases = [
        (BuildOptions { stop: Some(0.0005), ..BuildOptions::default() }, "with stop = 0.0005 given in place of the system's: the span from start 0 to stop 0.0005 is not a multiple of the base step 0.001"),
        (BuildOptions { stop: Some(f64::NAN), ..BuildOptions::default() }, "with stop = NaN given in place of the system's: stop time"),
        (BuildOptions { record_interval: Some(0.0015), ..BuildOptions::default() }, "with record_interval = 0.0015 given in place of the system's: record interval 0.0015 s is not a positive multiple of the base step 0.001 s"),
    ];
    for (options, expected) in cases {
        let e = system.instantiate(&options).err().expect("refused");
        assert!(e.message().starts_with(expected), "got {e}\nexpected {expected}");
        assert_eq!(e.line(), None, "{e}");
        assert!(e.file().is_some_and(|f| f.ends_with("system.toml")), "{e}");
        let checked = system.check_options(&options).expect_err("checked");
        assert!(checked.message().ends_with(e.message().split_once("system's: ").expect("prefix").1), "{checked}");
    }
}
