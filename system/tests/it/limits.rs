//! Limits on variables: the run ends with an error at the first recorded row where a limited
//! value is outside its limit, naming the element, its value, the limit and the time, with
//! every row up to it kept; the limited variable need not be recorded.

use crate::util::{system_error, system_file};
use quadfmi_fmi_import::extract::{extract, DEFAULT_SIZE_LIMIT};
use quadfmi_fmi_import::ErrorKind;
use quadfmi_master::{Limit, MemoryObserver, Observer};
use quadfmi_system::{BuildOptions, System};

const BALL: &str = r#"record = ["ball.h", "ball.v"]

[master]
stop = 1.0
base_step = 1e-3

[instances.ball]
fmu = "{fmus}/fmi3-reference/BouncingBall.fmu"
LIMITS"#;

fn ball(limits: &str) -> String {
    BALL.replace("LIMITS", limits)
}

/// Runs `text` with `options`: the rows recorded and the error it ended with, if any.
fn run(text: &str, options: &BuildOptions) -> (MemoryObserver, Option<quadfmi_fmi_import::Error>) {
    let file = system_file(text);
    let system = System::load(&file.path).expect("load");
    let exec = system.instantiate(options).expect("instantiate");
    let mut memory = MemoryObserver::default();
    let result = {
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        exec.run(&mut observers)
    };
    (memory, result.err())
}

#[test]
fn a_run_stops_at_the_first_row_outside_a_limit_and_keeps_every_row() {
    // The ball falls from h = 1 m: it passes 0.5 m after about sqrt(1 / 9.81) = 0.32 s.
    let (free, err) = run(&ball(""), &BuildOptions::default());
    assert!(err.is_none());
    let h = free.series("ball.h").expect("h");
    let first_below = h.iter().position(|&h| h < 0.5).expect("the ball falls below 0.5 m");
    assert!((free.times[first_below] - (1.0f64 / 9.81).sqrt()).abs() < 0.02, "t = {}", free.times[first_below]);

    let (limited, err) = run(&ball("\n[limits]\n\"ball.h\" = [0.5, 2]\n"), &BuildOptions::default());
    let err = err.expect("the limit ends the run");
    assert_eq!(err.kind(), ErrorKind::Limit);
    assert_eq!(err.instance(), Some("ball"));
    assert_eq!(err.time(), Some(free.times[first_below]));
    let message = format!("'ball.h' = {:?} left its limit [0.5, 2.0]", h[first_below]);
    assert!(err.to_string().contains(&message), "{err}");
    // Every row up to and including the one outside the limit, equal to the free run's.
    assert_eq!(limited.rows.len(), first_below + 1);
    assert_eq!(limited.rows[..], free.rows[..=first_below]);
}

#[test]
fn a_limit_of_the_options_takes_the_place_of_the_files_and_one_number_bounds_the_magnitude() {
    let text = ball("\n[limits]\n\"ball.h\" = [0.5, 2]\n\"ball.v\" = 100\n");
    let options =
        BuildOptions { limits: vec![("ball.h".into(), Limit::new(-1.0, 2.0).unwrap())], ..Default::default() };
    let (rows, err) = run(&text, &options);
    assert!(err.is_none(), "{err:?}");
    assert_eq!(rows.times.last(), Some(&1.0));
    // |v| stays below 4.5 m/s: a bound of 2 m/s is passed on the way down.
    let v = rows.series("ball.v").expect("v");
    let options =
        BuildOptions { limits: vec![("ball.v".into(), Limit::symmetric(2.0).unwrap())], ..Default::default() };
    let (limited, err) = run(&text, &options);
    let err = err.expect("|v| > 2");
    let first = v.iter().position(|v| v.abs() > 2.0).expect("faster than 2 m/s");
    assert_eq!(limited.rows.len(), first + 1, "{err}");
    assert!(err.to_string().contains("'ball.v' = -2.0"), "{err}");
}

#[test]
fn a_bad_limit_is_an_error_naming_file_line_and_variable() {
    for (limit, message) in [
        ("\"ball.h\" = [2, 1]", "limit on 'ball.h': a limit is [min, max] with min <= max, got [2.0, 1.0]"),
        (
            "\"ball.h\" = -1",
            "limit on 'ball.h': a limit given as one number is a bound on the magnitude, > 0, got -1.0",
        ),
        ("\"ball.h\" = \"high\"", "limit on 'ball.h': a limit is one number or [min, max], got \"high\""),
        ("\"ball.h\" = [0, 1, 2]", "limit on 'ball.h': a limit is one number or [min, max], got a list of 3"),
        ("\"ball.height\" = 1", "unknown variable 'height' in instance 'ball'"),
        ("\"nobody.h\" = 1", "unknown instance 'nobody' in 'nobody.h'"),
    ] {
        let e = system_error(&ball(&format!("\n[limits]\n{limit}\n")));
        let text = e.to_string();
        assert!(text.contains("system.toml:11: ") && text.contains(message), "{limit}: {text}");
    }
}

#[test]
fn limits_are_carried_by_an_exported_ssp_archive() {
    let file = system_file(&ball("\n[limits]\n\"ball.h\" = [0.5, 2]\n\"ball.v\" = [-inf, 100]\n"));
    let toml = System::load(&file.path).expect("toml");
    let ssp = file.path.with_file_name("ball.ssp");
    toml.export_ssp(&ssp).expect("export");
    let unpacked = extract(&ssp, DEFAULT_SIZE_LIMIT).expect("unpack");
    let ssd = std::fs::read_to_string(unpacked.path().join("SystemStructure.ssd")).expect("ssd");
    assert!(ssd.contains(r#"<quadfmi:Limit name="ball.h" min="0.5" max="2.0"/>"#), "{ssd}");
    assert!(ssd.contains(r#"<quadfmi:Limit name="ball.v" max="100.0"/>"#), "{ssd}");
    let ended = |system: &System| {
        let mut memory = MemoryObserver::default();
        let exec = system.instantiate(&BuildOptions::default()).expect("instantiate");
        let err = exec.run(&mut [&mut memory as &mut dyn Observer]).expect_err("the limit ends the run");
        (memory.rows.len(), err.kind(), err.time())
    };
    let from_toml = ended(&toml);
    assert_eq!(from_toml.1, ErrorKind::Limit);
    assert_eq!(ended(&System::load(&ssp).expect("ssp")), from_toml);
}

#[test]
fn a_limit_on_a_variable_that_is_not_recorded_stops_the_run_at_the_same_row() {
    let options = |limit| BuildOptions { limits: vec![("ball.v".into(), limit)], ..Default::default() };
    let bound = Limit::symmetric(2.0).unwrap();
    let (recorded, err) = run(&ball(""), &options(bound));
    let err = err.expect("|v| > 2");
    let (unrecorded, other) =
        run(&ball("").replace(r#"record = ["ball.h", "ball.v"]"#, r#"record = ["ball.h"]"#), &options(bound));
    let other = other.expect("|v| > 2 unrecorded");
    assert_eq!((other.to_string(), other.kind()), (err.to_string(), ErrorKind::Limit));
    assert_eq!(unrecorded.columns, ["ball.h"]);
    assert_eq!(unrecorded.series("ball.h"), recorded.series("ball.h"));
    // A parameter can be bounded too: g = -9.81 is outside [-9, 0] from the first row.
    let g = BuildOptions { limits: vec![("ball.g".into(), Limit::new(-9.0, 0.0).unwrap())], ..Default::default() };
    let (rows, err) = run(&ball(""), &g);
    assert_eq!(rows.rows.len(), 1);
    assert!(err.expect("g").to_string().contains("at t = 0: 'ball.g' = -9.81 left its limit [-9.0, 0.0]"));
}

#[test]
fn a_run_advanced_in_pieces_stands_where_its_limit_stopped_it() {
    let file = system_file(&ball("\n[limits]\n\"ball.h\" = [0.5, 2]\n"));
    let system = System::load(&file.path).expect("load");
    let mut exec = system.instantiate(&BuildOptions::default()).expect("instantiate");
    let mut memory = MemoryObserver::default();
    let observers: &mut [&mut dyn Observer] = &mut [&mut memory];
    exec.start(observers).expect("start");
    exec.advance_to(0.2, observers).expect("to 0.2 s, above 0.5 m");
    let err = exec.advance_to(0.5, observers).expect_err("below 0.5 m on the way");
    assert_eq!(err.kind(), ErrorKind::Limit);
    assert_eq!(Some(exec.time()), err.time(), "the time reached is where it failed");
    assert!(exec.time() > 0.2 && exec.time() < 0.5);
}
