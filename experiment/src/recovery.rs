//! Recovery from large attitude errors, the case the geometric controller is chosen for (Lee,
//! Leok and McClamroch 2010 recover from a nearly upside-down start): the thesis' vehicle,
//! gains and rotor limits, analytic desired rates, asked to hover at the origin from rest at
//! the origin in a given attitude. Flown in the native closed loop of
//! [`quadrotor::simulation`], whose trajectories equal those of the FMUs under the master's
//! default algorithm, so that a hundred starts take seconds.
//!
//! Measured: the time until the attitude error function Ψ first falls below
//! [`LEVEL_PSI`] (about 8° from the commanded attitude), the height lost (the largest descent
//! below the start), the fastest rotor speed, and the position error at the end.

use nalgebra::{UnitQuaternion, Vector3, Vector4};
use quadrotor::plant::rng::Rng;
use quadrotor::reference::{Hover, Trajectory};
use quadrotor::simulation::{ClosedLoop, ClosedLoopSetup, Schedule};
use quadrotor::so3::euler_zyx;

use crate::error::{ExperimentError, Result};

/// Ψ below which the vehicle counts as upright again (1 − cos 8.1°).
pub const LEVEL_PSI: f64 = 0.01;

/// Length of a recovery run, s.
pub const DURATION: f64 = 40.0;

/// Distance from the hover point within which the vehicle counts as settled, m.
pub const SETTLE_DISTANCE: f64 = 0.1;

/// Speed below which the vehicle counts as settled, m/s.
pub const SETTLE_SPEED: f64 = 0.1;

/// How long a run must end settled to count as settled, s.
pub const SETTLE_HOLD: f64 = 5.0;

/// What one recovery measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Recovery {
    /// The initial roll, pitch, yaw, rad.
    pub rpy0: Vector3<f64>,
    /// Ψ at the start.
    pub psi0: f64,
    /// First time with Ψ < [`LEVEL_PSI`], s (None: never within the run).
    pub time_to_level: Option<f64>,
    /// Largest descent below the start, m (z is down).
    pub height_lost: f64,
    /// Fastest speed of any rotor, rad/s.
    pub peak_rotor_speed: f64,
    /// Fastest speed of each rotor, rad/s.
    pub peak_rotor_speeds: Vector4<f64>,
    /// Fraction of the controller's samples on which the allocation saturated.
    pub saturated_fraction: f64,
    /// |x − xd| at the end, m.
    pub final_error: f64,
    /// Start of the last stretch of the run on which the vehicle stays settled (|x − xd| <
    /// [`SETTLE_DISTANCE`], |v| < [`SETTLE_SPEED`], Ψ < [`LEVEL_PSI`]), s; None if it is not
    /// settled at the end.
    pub time_to_settle: Option<f64>,
}

impl Recovery {
    /// Settled, and held so for at least [`SETTLE_HOLD`] before the end of the run.
    pub fn settled(&self, duration: f64) -> bool {
        self.time_to_settle.is_some_and(|t| t <= duration - SETTLE_HOLD + 1e-9)
    }
}

/// One recorded sample of a recovery, for the figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Ψ.
    pub psi: f64,
    /// Position, m.
    pub x: Vector3<f64>,
    /// Velocity, m/s.
    pub v: Vector3<f64>,
    /// Rotor speeds, rad/s.
    pub rotor_speed: Vector4<f64>,
}

/// The thesis' ideal setup (vehicle, gains, 1 kHz plant, 50 Hz controller, real rotor limits
/// 0 to 8000 rpm), hovering at the origin from rest there in attitude `rpy0`.
pub fn setup(rpy0: Vector3<f64>, duration: f64) -> ClosedLoopSetup {
    let mut setup = ClosedLoopSetup::thesis_ideal();
    setup.plant.rpy0 = rpy0;
    setup.reference = Trajectory::Hover(Hover { position: Vector3::zeros(), yaw: 0.0 });
    let ticks = (duration * 1e9 / setup.schedule.base_ns as f64).round() as u64;
    setup.schedule = Schedule { ticks, ..setup.schedule };
    setup
}

/// Flies `setup`, recording every controller sample.
pub fn fly(name: &str, setup: ClosedLoopSetup) -> Result<(Recovery, Vec<Sample>)> {
    let native = |message: String| ExperimentError::Native { run: name.to_string(), message };
    let rpy0 = setup.plant.rpy0;
    let every = setup.schedule.control_factor;
    let z0 = setup.plant.x0.z;
    let closed_loop = ClosedLoop::new(setup).map_err(|e| native(e.to_string()))?;
    let mut samples = Vec::new();
    let mut saturated = 0usize;
    closed_loop
        .run_observing_controller(Some(every), |t, plant, out| {
            let o = plant.outputs();
            saturated += out.saturated as usize;
            samples.push(Sample { t, psi: out.psi, x: o.x, v: o.v, rotor_speed: o.rotor_speed });
        })
        .map_err(|e| native(e.to_string()))?;
    let peak_rotor_speeds = samples.iter().fold(Vector4::zeros(), |m: Vector4<f64>, s| m.sup(&s.rotor_speed));
    let last = samples.last().map(|s| s.x.norm()).unwrap_or(f64::NAN);
    let recovery = Recovery {
        rpy0,
        psi0: samples.first().map(|s| s.psi).unwrap_or(f64::NAN),
        time_to_level: samples.iter().find(|s| s.psi < LEVEL_PSI).map(|s| s.t),
        height_lost: samples.iter().map(|s| s.x.z - z0).fold(0.0, f64::max),
        peak_rotor_speed: peak_rotor_speeds.max(),
        peak_rotor_speeds,
        saturated_fraction: saturated as f64 / samples.len().max(1) as f64,
        final_error: last,
        time_to_settle: settle_time(&samples),
    };
    Ok((recovery, samples))
}

/// The start of the last stretch on which every sample is settled (the hover point is the
/// origin); None if the last sample is not.
fn settle_time(samples: &[Sample]) -> Option<f64> {
    let settled = |s: &Sample| s.x.norm() < SETTLE_DISTANCE && s.v.norm() < SETTLE_SPEED && s.psi < LEVEL_PSI;
    let first_unsettled_from_end = samples.iter().rposition(|s| !settled(s));
    match first_unsettled_from_end {
        None => samples.first().map(|s| s.t),
        Some(k) => samples.get(k + 1).map(|s| s.t),
    }
}

/// Roll, pitch, yaw of `n` attitudes drawn uniformly on SO(3) (unit quaternions from four
/// normal deviates) with the plant's generator seeded by `seed`.
pub fn random_attitudes(n: usize, seed: i32) -> Vec<Vector3<f64>> {
    let mut rng = Rng::new(seed, 0);
    (0..n)
        .map(|_| {
            let q = nalgebra::Quaternion::new(rng.normal(), rng.normal(), rng.normal(), rng.normal());
            euler_zyx(UnitQuaternion::from_quaternion(q).to_rotation_matrix().matrix())
        })
        .collect()
}

/// The named starts of the report: 178° roll, 178° pitch.
pub fn flips() -> [(&'static str, Vector3<f64>); 2] {
    let a = 178f64.to_radians();
    [("roll 178 deg", Vector3::new(a, 0.0, 0.0)), ("pitch 178 deg", Vector3::new(0.0, a, 0.0))]
}

/// The summary over many starts: the worst time to level, height lost and peak rotor speed,
/// and the starts that did not level within the run.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    /// Runs.
    pub runs: usize,
    /// Median and largest time to level, s.
    pub time_to_level: (f64, f64),
    /// Median and largest height lost, m.
    pub height_lost: (f64, f64),
    /// Largest rotor speed, rad/s.
    pub peak_rotor_speed: f64,
    /// Largest final position error, m.
    pub final_error: f64,
    /// The starts that never levelled.
    pub failed: Vec<Vector3<f64>>,
}

fn median_and_max(mut v: Vec<f64>) -> (f64, f64) {
    if v.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    v.sort_by(f64::total_cmp);
    (v[v.len() / 2], v[v.len() - 1])
}

/// Summarises recoveries.
pub fn summarise(recoveries: &[Recovery]) -> Summary {
    Summary {
        runs: recoveries.len(),
        time_to_level: median_and_max(recoveries.iter().filter_map(|r| r.time_to_level).collect()),
        height_lost: median_and_max(recoveries.iter().map(|r| r.height_lost).collect()),
        peak_rotor_speed: recoveries.iter().map(|r| r.peak_rotor_speed).fold(0.0, f64::max),
        final_error: recoveries.iter().map(|r| r.final_error).fold(0.0, f64::max),
        failed: recoveries.iter().filter(|r| r.time_to_level.is_none()).map(|r| r.rpy0).collect(),
    }
}

/// The report's section: the two flips, the summary of `random` random starts and the figure
/// of the roll flip (written into `dir`).
pub fn report_section(dir: &std::path::Path, random: usize) -> Result<String> {
    let rpm = 60.0 / (2.0 * std::f64::consts::PI);
    let mut s = String::from(
        "| start | time to Psi < 0.01 (s) | height lost (m) | peak rotor speed (rpm) | saturated samples | |x - xd| at 30 s (m) |\n|---|---:|---:|---:|---:|---:|\n",
    );
    let mut figure = None;
    for (name, rpy0) in flips() {
        let (r, samples) = fly(name, setup(rpy0, DURATION))?;
        let level = r.time_to_level.map(|t| format!("{t:.2}")).unwrap_or_else(|| "never".into());
        s.push_str(&format!(
            "| {name} | {level} | {:.1} | {:.0} | {:.0} % | {:.2} |\n",
            r.height_lost,
            r.peak_rotor_speed * rpm,
            100.0 * r.saturated_fraction,
            r.final_error
        ));
        figure.get_or_insert(samples);
    }
    let recoveries: Vec<Recovery> = random_attitudes(random, RANDOM_SEED)
        .into_iter()
        .enumerate()
        .map(|(k, rpy0)| fly(&format!("random {k}"), setup(rpy0, DURATION)).map(|(r, _)| r))
        .collect::<Result<_>>()?;
    let sum = summarise(&recoveries);
    s.push_str(&format!(
        "| {} random attitudes (seed {RANDOM_SEED}), median / worst | {:.2} / {:.2} | {:.1} / {:.1} | {:.0} | | worst {:.2} |\n",
        sum.runs, sum.time_to_level.0, sum.time_to_level.1, sum.height_lost.0, sum.height_lost.1, sum.peak_rotor_speed * rpm, sum.final_error
    ));
    if !sum.failed.is_empty() {
        s.push_str(&format!("\nNever levelled within {DURATION} s: {:?}\n", sum.failed));
    }
    if let Some(samples) = figure {
        let file = "flip_recovery.svg";
        crate::figures::write_recovery_figure(&dir.join(file), &samples)?;
        s.push_str(&format!(
            "\n**Recovery from roll 178 deg** ([{file}]({file}))\n\n![Recovery from roll 178 deg]({file})\n"
        ));
    }
    Ok(s)
}

/// Seed of the random starts.
pub const RANDOM_SEED: i32 = 2010;

#[cfg(test)]
mod tests {
    use super::*;
    use quadrotor::vehicle::Vehicle;

    #[test]
    fn flips_of_178_degrees_come_back_to_hover_within_the_rotor_limits() {
        let w_max = Vehicle::default().w_max;
        for (name, rpy0) in flips() {
            let (r, _) = fly(name, setup(rpy0, DURATION)).unwrap();
            // Ψ = 1 − cos 178° at the start.
            assert!((r.psi0 - (1.0 - 178f64.to_radians().cos())).abs() < 1e-9, "{name}: {}", r.psi0);
            let t = r.time_to_level.unwrap_or_else(|| panic!("{name}: never levelled: {r:?}"));
            assert!(t < 6.0, "{name}: levelled after {t} s");
            assert!(r.peak_rotor_speed <= w_max + 1e-9, "{name}: {}", r.peak_rotor_speed);
            println!("{name}: {r:?}");
        }
    }

    #[test]
    fn a_hundred_random_attitudes_all_recover() {
        let w_max = Vehicle::default().w_max;
        let mut recoveries = Vec::new();
        for (k, rpy0) in random_attitudes(100, RANDOM_SEED).into_iter().enumerate() {
            let (r, _) = fly(&format!("random {k}"), setup(rpy0, DURATION)).unwrap();
            assert!(r.peak_rotor_speed <= w_max + 1e-9);
            recoveries.push(r);
        }
        let s = summarise(&recoveries);
        println!("{s:?}");
        assert!(s.failed.is_empty(), "{:?}", s.failed);
    }

    #[test]
    fn random_attitudes_are_uniform_enough() {
        // Uniform on SO(3): the rotation angle θ has density (1 − cos θ)/π, mean π/2 + 2/π.
        let angles: Vec<f64> = random_attitudes(2000, 1)
            .iter()
            .map(|rpy| {
                let r = quadrotor::so3::from_euler_zyx(rpy);
                ((r.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos()
            })
            .collect();
        let mean = angles.iter().sum::<f64>() / angles.len() as f64;
        let expected = std::f64::consts::FRAC_PI_2 + 2.0 / std::f64::consts::PI;
        assert!((mean - expected).abs() < 0.05, "{mean} vs {expected}");
    }
}
