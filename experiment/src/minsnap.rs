//! The report's minimum-snap flights: each run of [`MINSNAP_RUNS`] is a system file of the
//! scenarios folder whose reference is `trajectory = "minsnap"`. For each, the path itself
//! (computed by the pure model from the reference's start values, as the FMU computes it): its
//! largest speed, acceleration and jerk and the rotor thrusts that fly it exactly
//! ([`flat_thrusts()`]) against the vehicle's limits; and the flight through the FMUs: its
//! tracking error, largest and RMS. A further run (the same path with other plant parameters,
//! say) is one more entry of [`MINSNAP_RUNS`] and one more system file.

use std::path::Path;

use nalgebra::Vector3;
use quadfmi_quadrotor::control::flat_thrusts;
use quadfmi_quadrotor::reference::{MinSnapTrajectory, SegmentTimes, Waypoints};
use quadfmi_quadrotor::vehicle::Vehicle;

use crate::error::{ExperimentError, Result};
use crate::figures::write_tracking_figures;
use crate::flight::Flight;
use crate::run::{fly, Outcome, RunOptions};
use crate::setup::Setup;

/// One minimum-snap run: a system file of the scenarios folder and its label in the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PathRun {
    /// The system file's stem: `minsnap` for `scenarios/minsnap.toml`.
    pub name: &'static str,
    /// How the report names it.
    pub label: &'static str,
}

/// The minimum-snap runs of the report, in its order.
pub const MINSNAP_RUNS: &[PathRun] = &[
    PathRun { name: "minsnap", label: "thesis vehicle" },
    PathRun { name: "minsnap_aero", label: "thesis vehicle, rotor aerodynamics on" },
];

/// What a planned path asks of the vehicle, sampled every millisecond.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathDemand {
    /// Duration of the path, from its first to its last waypoint, s.
    pub duration: f64,
    /// Largest speed, m/s.
    pub speed: f64,
    /// Largest acceleration, m/s².
    pub acceleration: f64,
    /// Largest jerk, m/s³.
    pub jerk: f64,
    /// Largest collective thrust m |g e3 − a|, N.
    pub collective: f64,
    /// The rotors' largest total thrust 4 cT w_max², N.
    pub collective_limit: f64,
    /// Least and largest thrust of any rotor flying the path exactly, N.
    pub rotor: (f64, f64),
    /// One rotor's thrust range (cT w_min², cT w_max²), N.
    pub rotor_limits: (f64, f64),
}

impl PathDemand {
    /// Whether an exact flight of the path stays within the rotor limits.
    pub fn within_limits(&self) -> bool {
        self.rotor.0 >= self.rotor_limits.0 && self.rotor.1 <= self.rotor_limits.1
    }
}

/// A run's path, its demand and its flight.
#[derive(Clone, Debug)]
pub struct PathFlight {
    /// The run.
    pub run: PathRun,
    /// What the path asks of the vehicle.
    pub demand: PathDemand,
    /// The flight through the FMUs.
    pub flight: Flight,
}

impl PathFlight {
    /// Largest and RMS position error norm over the flight's samples, m.
    pub fn errors(&self) -> (f64, f64) {
        let e = self.flight.errors();
        let squares: Vec<f64> = (0..self.flight.t.len()).map(|k| (0..3).map(|i| e[i][k].powi(2)).sum()).collect();
        let largest = squares.iter().fold(0.0f64, |m, s| m.max(*s)).sqrt();
        (largest, (squares.iter().sum::<f64>() / squares.len().max(1) as f64).sqrt())
    }

    /// The largest rotor thrust of the flight, N.
    pub fn largest_thrust(&self) -> f64 {
        self.flight.thrust.iter().flatten().fold(0.0, |m, t| m.max(*t))
    }
}

/// The path of a system file's `ref` instance and the vehicle of its `plant` (the defaults,
/// with any of `m`, `g`, `cT`, `cQ`, `d`, `w_min`, `w_max` it sets).
pub fn planned_path(file: &Path) -> Result<(MinSnapTrajectory, Vehicle)> {
    let refuse = |message: String| ExperimentError::Reference { path: file.to_path_buf(), message };
    let text = std::fs::read_to_string(file).map_err(|e| ExperimentError::io(file, e))?;
    let system: toml::Table = text.parse().map_err(|e: toml::de::Error| refuse(e.to_string()))?;
    let start = |instance: &str| {
        system
            .get("instances")
            .and_then(|i| i.get(instance))
            .and_then(|i| i.get("start"))
            .and_then(|s| s.as_table())
            .cloned()
            .unwrap_or_default()
    };
    let reference = start("ref");
    if reference.get("trajectory").and_then(|t| t.as_str()) != Some("minsnap") {
        return Err(refuse("instances.ref.start.trajectory is not \"minsnap\"".into()));
    }
    let table = reference
        .get("waypoints")
        .and_then(|w| w.as_str())
        .ok_or_else(|| refuse("instances.ref.start.waypoints (a string) is missing".into()))?;
    let waypoints = Waypoints::parse_csv(table).map_err(|e| refuse(e.to_string()))?;
    let times = match reference.get("allocate_times").and_then(|a| a.as_bool()) {
        Some(true) => {
            let v_max = reference
                .get("v_max")
                .and_then(number)
                .ok_or_else(|| refuse("allocate_times is set but v_max (a number) is not".into()))?;
            SegmentTimes::MaxSpeed(v_max)
        }
        _ => SegmentTimes::Table,
    };
    let path = MinSnapTrajectory::new(&waypoints, times).map_err(|e| refuse(e.to_string()))?;
    let plant = start("plant");
    let mut vehicle = Vehicle::default();
    for (name, slot) in [
        ("m", &mut vehicle.mass),
        ("g", &mut vehicle.gravity),
        ("cT", &mut vehicle.c_t),
        ("cQ", &mut vehicle.c_q),
        ("d", &mut vehicle.arm),
        ("w_min", &mut vehicle.w_min),
        ("w_max", &mut vehicle.w_max),
    ] {
        if let Some(value) = plant.get(name).and_then(number) {
            *slot = value;
        }
    }
    Ok((path, vehicle))
}

fn number(v: &toml::Value) -> Option<f64> {
    v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
}

/// What `path` asks of `vehicle`, sampled every millisecond.
pub fn demand(path: &MinSnapTrajectory, vehicle: &Vehicle) -> PathDemand {
    let times = path.times();
    let (start, end) = (times[0], times[times.len() - 1]);
    let steps = ((end - start) / 1e-3).ceil() as usize;
    let (mut collective, mut rotor) = (0.0f64, (f64::INFINITY, f64::NEG_INFINITY));
    for k in 0..=steps {
        let flat = path.at((start + k as f64 * 1e-3).min(end - 1e-9));
        collective = collective.max(vehicle.mass * (vehicle.gravity * Vector3::z() - flat.a).norm());
        if let Some(t) = flat_thrusts(vehicle, &flat) {
            rotor = (rotor.0.min(t.min()), rotor.1.max(t.max()));
        }
    }
    let rotor_limit = |w: f64| vehicle.c_t * w * w;
    PathDemand {
        duration: end - start,
        speed: path.peak(1),
        acceleration: path.peak(2),
        jerk: path.peak(3),
        collective,
        collective_limit: vehicle.max_thrust(),
        rotor,
        rotor_limits: (rotor_limit(vehicle.w_min), rotor_limit(vehicle.w_max)),
    }
}

/// Flies every run of [`MINSNAP_RUNS`] (stopping at `stop` if given). A run that diverges is
/// an error, as the thesis runs are.
pub fn fly_paths(setup: &Setup, stop: Option<f64>) -> Result<Vec<PathFlight>> {
    let options = RunOptions { stop, ..RunOptions::default() };
    MINSNAP_RUNS
        .iter()
        .map(|run| {
            let file = setup.scenarios.join(format!("{}.toml", run.name));
            let system = setup.load_named(run.name)?;
            let (path, vehicle) = planned_path(&file)?;
            match fly(&system, run.name, &options)? {
                Outcome::Flew(flight) => Ok(PathFlight { run: *run, demand: demand(&path, &vehicle), flight: *flight }),
                Outcome::Diverged { reason, time } => {
                    let when = time.map(|t| format!(" at t = {t} s")).unwrap_or_default();
                    Err(ExperimentError::Sweep { message: format!("run '{}' diverged{when}: {reason}", run.name) })
                }
            }
        })
        .collect()
}

/// The report's table of the runs and their figures, written into `dir` (the flights
/// decimated by `stride`): the Markdown.
pub fn report_section(dir: &Path, flights: &[PathFlight], stride: usize) -> Result<String> {
    let mut text = String::from(
        "| run | path | largest speed | acceleration | jerk | collective needed | rotor thrust needed | \
         largest rotor thrust flown | largest position error | RMS position error |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for p in flights {
        let d = &p.demand;
        let (largest, rms) = p.errors();
        text.push_str(&format!(
            "| {} (`scenarios/{}.toml`) | {:.2} s | {:.2} m/s | {:.2} m/s² | {:.2} m/s³ | {:.2} of {:.2} N | \
             {:.2} to {:.2} of {:.2} to {:.2} N{} | {:.2} N | {:.4} m | {:.4} m |\n",
            p.run.label,
            p.run.name,
            d.duration,
            d.speed,
            d.acceleration,
            d.jerk,
            d.collective,
            d.collective_limit,
            d.rotor.0,
            d.rotor.1,
            d.rotor_limits.0,
            d.rotor_limits.1,
            if d.within_limits() { "" } else { " (**beyond the limits**)" },
            p.largest_thrust(),
            largest,
            rms,
        ));
    }
    let mut figures = String::new();
    for p in flights {
        let light = p.flight.decimated(stride);
        for (title, file) in write_tracking_figures(dir, p.run.name, &light)? {
            let name = file_name(&file);
            figures.push_str(&format!("**{}: {title}** ([{name}]({name}))\n\n![{title}]({name})\n\n", p.run.label));
        }
    }
    Ok(format!("{text}\n{figures}"))
}

fn file_name(path: &Path) -> String {
    path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn scenario() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/minsnap.toml")
    }

    #[test]
    fn the_scenario_path_is_aggressive_and_within_the_rotor_limits() {
        let (path, vehicle) = planned_path(&scenario()).unwrap();
        assert_eq!(vehicle, Vehicle::default());
        let d = demand(&path, &vehicle);
        // Times allocated from v_max = 5 m/s.
        assert!((d.speed - 5.0).abs() < 1e-9, "{d:?}");
        assert!(d.acceleration > 5.0 && d.jerk > 10.0, "{d:?}");
        assert!(d.within_limits(), "{d:?}");
        // The collective alone (m |g e3 - a| against 4 cT w_max²) says much less than the rotors:
        // the yaw turns take differential thrust.
        assert!(d.collective < 0.5 * d.collective_limit && d.rotor.1 > 0.8 * d.rotor_limits.1, "{d:?}");
        // The scenario's stop covers the path and 2 s more.
        let text = std::fs::read_to_string(scenario()).unwrap();
        assert!(text.contains(&format!("stop = {:.1}", (d.duration + 2.0).ceil())), "{}", d.duration);
    }

    #[test]
    fn a_path_file_is_refused_naming_what_is_wrong() {
        let dir = std::env::temp_dir().join(format!("minsnap-path-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("bad.toml");
        let write = |start: &str| std::fs::write(&file, format!("[instances.ref.start]\n{start}\n")).unwrap();
        write("trajectory = \"linear\"");
        assert!(planned_path(&file).unwrap_err().to_string().contains("is not \"minsnap\""));
        write("trajectory = \"minsnap\"\nwaypoints = \"0,0,0,0,0\"");
        let e = planned_path(&file).unwrap_err().to_string();
        assert!(e.contains("bad.toml: reference path: waypoints: a minimum-snap path needs at least 2"), "{e}");
        write("trajectory = \"minsnap\"\nwaypoints = \"0,0,0,0,0; 1,1,0,0,0\"\nallocate_times = true");
        assert!(planned_path(&file).unwrap_err().to_string().contains("v_max (a number) is not"));
        write("trajectory = \"minsnap\"\nwaypoints = \"0,0,0,0,0; 1,1,0,0,0\"\nallocate_times = true\nv_max = -1");
        assert!(planned_path(&file).unwrap_err().to_string().contains("v_max: -1 m/s is not a speed > 0"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_section_lists_every_run_with_its_errors() {
        let (path, vehicle) = planned_path(&scenario()).unwrap();
        let t: Vec<f64> = (0..5).map(|k| k as f64).collect();
        let xd: [Vec<f64>; 3] = [0, 1, 2].map(|i| t.iter().map(|&s| path.at(s).x[i]).collect());
        // Flown 3 cm off in x: largest and RMS error 0.03 m.
        let mut x = xd.clone();
        x[0].iter_mut().for_each(|v| *v += 0.03);
        let zeros = vec![0.0; t.len()];
        let flight = Flight {
            t: t.clone(),
            x,
            xd,
            rpy: [zeros.clone(), zeros.clone(), zeros.clone()],
            rpy_cmd: [zeros.clone(), zeros.clone(), zeros.clone()],
            psi: zeros.clone(),
            thrust: [vec![3.0; 5], vec![4.0; 5], vec![5.0; 5], vec![6.0; 5]],
        };
        let p = PathFlight { run: MINSNAP_RUNS[0], demand: demand(&path, &vehicle), flight };
        let (largest, rms) = p.errors();
        assert!((largest - 0.03).abs() < 1e-12 && (rms - 0.03).abs() < 1e-12);
        let dir = std::env::temp_dir().join(format!("minsnap-section-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let text = report_section(&dir, &[p.clone(), p], 1).unwrap();
        assert_eq!(text.matches("| thesis vehicle (`scenarios/minsnap.toml`) |").count(), 2);
        assert!(text.contains("| 6.00 N | 0.0300 m | 0.0300 m |"), "{text}");
        assert!(dir.join("minsnap_error.svg").is_file() && dir.join("minsnap_path.svg").is_file());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
