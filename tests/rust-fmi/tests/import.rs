//! Every packed FMU, FMI 2.0 and 3.0, imported, initialised and stepped by the `fmi` crate's
//! importer (rust-fmi 0.8), with one physical check per model:
//!
//! - QuadrotorPlant: rotors stopped, the vehicle falls freely: z = g t²/2 after 1 s (z down),
//!   no horizontal motion;
//! - GeometricController and PidController: at hover (zero errors, identity attitude) every rotor
//!   command is the hover speed sqrt(m g / (4 cT)) of the controller's own vehicle parameters;
//! - Reference: set to the `smooth` path (a String parameter), it passes the second waypoint of
//!   Table 5.1, (1, 1, -1) m, at t = 5 s.
//!
//! This importer hands FMI 3.0 FMUs a resource path without the trailing slash and a null
//! instance environment, and its instances are not `Send`: each test makes its own.
//!
//! The FMUs are taken from `FMU_DIST` (default: `dist/` at the repository root).

use std::ffi::CString;
use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport as _;

fn fmu(name: &str) -> PathBuf {
    let dist = std::env::var_os("FMU_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../dist"));
    let path = dist.join(name);
    assert!(
        path.is_file(),
        "{} not found: pack the FMUs first (cargo run --release -p quadfmi-fmu-package)",
        path.display()
    );
    path
}

/// An FMI 2.0 co-simulation instance with value lookup by name.
struct Fmi2 {
    import: Fmi2Import,
}

impl Fmi2 {
    fn load(name: &str) -> Self {
        Fmi2 { import: fmi::import::from_path(fmu(name)).expect("import") }
    }

    fn vr(&self, name: &str) -> u32 {
        self.import.model_description().model_variable_by_name(name).expect(name).value_reference
    }

    /// Value references of `name[1]`, `name[2]`, ... (or `name[1,1]`, ... row-major).
    fn vrs(&self, name: &str, elements: &[&str]) -> Vec<u32> {
        elements.iter().map(|e| self.vr(&format!("{name}[{e}]"))).collect()
    }
}

/// An FMI 3.0 import with value lookup by name.
struct Fmi3 {
    import: Fmi3Import,
}

impl Fmi3 {
    fn load(name: &str) -> Self {
        Fmi3 { import: fmi::import::from_path(fmu(name)).expect("import") }
    }

    fn vr(&self, name: &str) -> u32 {
        self.import.model_description().model_variables.find_by_name(name).expect(name).value_reference()
    }
}

const VECTOR: [&str; 3] = ["1", "2", "3"];
const ROTORS: [&str; 4] = ["1", "2", "3", "4"];

/// Runs `steps` steps of `h` from 0.
fn run_fmi2(instance: &mut fmi::fmi2::instance::InstanceCS, steps: usize, h: f64) {
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance.enter_initialization_mode().expect("enter initialisation");
    instance.exit_initialization_mode().expect("exit initialisation");
    for k in 0..steps {
        instance.do_step(k as f64 * h, h, true).expect("step");
    }
}

fn run_fmi3(instance: &mut fmi::fmi3::instance::InstanceCS, steps: usize, h: f64) {
    instance.enter_initialization_mode(None, 0.0, None).expect("enter initialisation");
    instance.exit_initialization_mode().expect("exit initialisation");
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    for k in 0..steps {
        instance.do_step(k as f64 * h, h, true, &mut event, &mut terminate, &mut early, &mut last).expect("step");
        assert!(!terminate && !early, "the FMU neither terminates nor returns early");
    }
}

fn assert_free_fall(x: &[f64], g: f64, t: f64) {
    let expected = 0.5 * g * t * t;
    assert!(x[0].abs() < 1e-12 && x[1].abs() < 1e-12, "no horizontal motion: {x:?}");
    assert!((x[2] - expected).abs() < 1e-9 * expected, "z = {} after {t} s, expected g t^2/2 = {expected}", x[2]);
}

#[test]
fn plant_fmi2_falls_freely_with_stopped_rotors() {
    let fmu = Fmi2::load("QuadrotorPlant-fmi2.fmu");
    let mut instance = fmu.import.instantiate_cs("plant", false, false).expect("instantiate");
    instance.set_real(&fmu.vrs("rotor_speed_cmd", &ROTORS), &[0.0; 4]).expect("set");
    run_fmi2(&mut instance, 1000, 1e-3);
    let mut x = [0.0; 3];
    instance.get_real(&fmu.vrs("x", &VECTOR), &mut x).expect("get x");
    let mut g = [0.0];
    instance.get_real(&[fmu.vr("g")], &mut g).expect("get g");
    assert_free_fall(&x, g[0], 1.0);
    instance.terminate().expect("terminate");
}

#[test]
fn plant_fmi3_falls_freely_with_stopped_rotors() {
    let fmu = Fmi3::load("QuadrotorPlant-fmi3.fmu");
    let mut instance = fmu.import.instantiate_cs("plant", false, false, false, false, &[]).expect("instantiate");
    instance.set_float64(&[fmu.vr("rotor_speed_cmd")], &[0.0; 4]).expect("set");
    run_fmi3(&mut instance, 1000, 1e-3);
    let mut x = [0.0; 3];
    instance.get_float64(&[fmu.vr("x")], &mut x).expect("get x");
    let mut g = [0.0];
    instance.get_float64(&[fmu.vr("g")], &mut g).expect("get g");
    assert_free_fall(&x, g[0], 1.0);
    instance.terminate().expect("terminate");
}

fn assert_hover(commands: &[f64], m: f64, g: f64, ct: f64) {
    let hover = (m * g / (4.0 * ct)).sqrt();
    for w in commands {
        assert!((w - hover).abs() < 1e-9 * hover, "command {w} rad/s, hover speed {hover} rad/s");
    }
}

fn controller_fmi2(name: &str) {
    let fmu = Fmi2::load(name);
    let mut instance = fmu.import.instantiate_cs("ctrl", false, false).expect("instantiate");
    run_fmi2(&mut instance, 50, 0.02);
    let mut w = [0.0; 4];
    instance.get_real(&fmu.vrs("rotor_speed_cmd", &ROTORS), &mut w).expect("get commands");
    let mut p = [0.0; 3];
    instance.get_real(&[fmu.vr("m"), fmu.vr("g"), fmu.vr("cT")], &mut p).expect("get parameters");
    assert_hover(&w, p[0], p[1], p[2]);
    instance.terminate().expect("terminate");
}

fn controller_fmi3(name: &str) {
    let fmu = Fmi3::load(name);
    let mut instance = fmu.import.instantiate_cs("ctrl", false, false, false, false, &[]).expect("instantiate");
    run_fmi3(&mut instance, 50, 0.02);
    let mut w = [0.0; 4];
    instance.get_float64(&[fmu.vr("rotor_speed_cmd")], &mut w).expect("get commands");
    let mut p = [0.0; 3];
    instance.get_float64(&[fmu.vr("m"), fmu.vr("g"), fmu.vr("cT")], &mut p).expect("get parameters");
    assert_hover(&w, p[0], p[1], p[2]);
    instance.terminate().expect("terminate");
}

#[test]
fn geometric_controller_fmi2_commands_hover() {
    controller_fmi2("GeometricController-fmi2.fmu");
}

#[test]
fn geometric_controller_fmi3_commands_hover() {
    controller_fmi3("GeometricController-fmi3.fmu");
}

#[test]
fn pid_controller_fmi2_commands_hover() {
    controller_fmi2("PidController-fmi2.fmu");
}

#[test]
fn pid_controller_fmi3_commands_hover() {
    controller_fmi3("PidController-fmi3.fmu");
}

fn assert_second_waypoint(xd: &[f64]) {
    let waypoint = [1.0, 1.0, -1.0];
    for (got, want) in xd.iter().zip(waypoint) {
        assert!((got - want).abs() < 1e-9, "xd(5 s) = {xd:?}, waypoint {waypoint:?}");
    }
}

#[test]
fn reference_fmi2_passes_the_second_waypoint() {
    let fmu = Fmi2::load("Reference-fmi2.fmu");
    let mut instance = fmu.import.instantiate_cs("ref", false, false).expect("instantiate");
    let smooth = CString::new("smooth").expect("no NUL");
    instance.set_string(&[fmu.vr("trajectory")], &[smooth]).expect("set trajectory");
    run_fmi2(&mut instance, 250, 0.02);
    let mut xd = [0.0; 3];
    instance.get_real(&fmu.vrs("xd", &VECTOR), &mut xd).expect("get xd");
    assert_second_waypoint(&xd);
    instance.terminate().expect("terminate");
}

#[test]
fn reference_fmi3_passes_the_second_waypoint() {
    let fmu = Fmi3::load("Reference-fmi3.fmu");
    let mut instance = fmu.import.instantiate_cs("ref", false, false, false, false, &[]).expect("instantiate");
    let smooth = CString::new("smooth").expect("no NUL");
    instance.set_string(&[fmu.vr("trajectory")], &[smooth]).expect("set trajectory");
    run_fmi3(&mut instance, 250, 0.02);
    let mut xd = [0.0; 3];
    instance.get_float64(&[fmu.vr("xd")], &mut xd).expect("get xd");
    assert_second_waypoint(&xd);
    instance.terminate().expect("terminate");
}
