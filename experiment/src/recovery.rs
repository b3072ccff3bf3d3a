//! Recovery from large attitude errors, the case the geometric controller is chosen for (Lee,
//! Leok and McClamroch 2010 recover from a nearly upside-down start): the thesis' vehicle,
//! gains and rotor limits, analytic desired rates, asked to hover at the origin from rest at
//! the origin in a given attitude. Flown in the native closed loop of
//! [`quadfmi_quadrotor::simulation`], whose trajectories equal those of the FMUs under the master's
//! default algorithm, so that a hundred starts take seconds.
//!
//! Measured: the time until the attitude error function Ψ first falls below
//! [`LEVEL_PSI`] (about 8° from the commanded attitude), the time from which the vehicle stays
//! settled in hover (within [`SETTLE_DISTANCE`] of the hover point, slower than
//! [`SETTLE_SPEED`], Ψ < [`LEVEL_PSI`]: the position a hovering vehicle would be asked to hold,
//! at a speed that could not carry it out of that ball within a second, in the attitude the
//! level test uses), the height lost (the largest descent below the start), the fastest rotor
//! speed, and the position error at the end. A start counts as recovered when it is settled
//! [`SETTLE_HOLD`] before the end of the [`DURATION`] run and stays so to the end: levelling
//! alone is not enough (before the recovery shaping of the controller nearly every start
//! levelled and then flew a horizontal limit cycle of ±10 to 24 m).

use nalgebra::{UnitQuaternion, Vector3, Vector4};
use quadfmi_quadrotor::control::GeometricParameters;
use quadfmi_quadrotor::plant::rng::Rng;
use quadfmi_quadrotor::reference::{Hover, Trajectory};
use quadfmi_quadrotor::simulation::{ClosedLoop, ClosedLoopSetup, Schedule};
use quadfmi_quadrotor::so3::euler_zyx;

use crate::error::{ExperimentError, Result};

/// Ψ below which the vehicle counts as upright again (1 − cos 8.1°).
pub const LEVEL_PSI: f64 = 0.01;

/// Length of a recovery run, s.
pub const DURATION: f64 = 30.0;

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

pub use crate::figures::Sample;

/// The thesis' ideal setup (vehicle, gains, 1 kHz plant, 50 Hz controller, real rotor limits
/// 0 to 8000 rpm) with the controller's recovery augmentations on (the recovery shaping, the
/// thrust-vector limits and the moment-priority allocation:
/// [`GeometricParameters::recovery`]), hovering at the origin from rest there in attitude
/// `rpy0`.
pub fn setup(rpy0: Vector3<f64>, duration: f64) -> ClosedLoopSetup {
    let mut setup = ClosedLoopSetup::thesis_ideal();
    let GeometricParameters { shaping, limits, allocation, .. } = GeometricParameters::recovery();
    (setup.controller.shaping, setup.controller.limits, setup.controller.allocation) = (shaping, limits, allocation);
    setup.plant.rpy0 = rpy0;
    setup.reference = Trajectory::Hover(Hover { position: Vector3::zeros(), yaw: 0.0 });
    let ticks = (duration * 1e9 / setup.schedule.base_ns as f64).round() as u64;
    setup.schedule = Schedule { ticks, ..setup.schedule };
    setup
}

/// One controller sample of a recovery as the report records it for its signals file and replay.
#[derive(Clone, Debug, PartialEq)]
pub struct Recorded {
    /// Time, s.
    pub t: f64,
    /// Ψ.
    pub psi: f64,
    /// Position, m (z down).
    pub x: Vector3<f64>,
    /// Velocity, m/s.
    pub v: Vector3<f64>,
    /// Roll, pitch, yaw, rad.
    pub rpy: Vector3<f64>,
    /// Attitude quaternion (w, x, y, z).
    pub q: Vector4<f64>,
    /// Rotor speeds, rad/s.
    pub rotor_speed: Vector4<f64>,
    /// Rotor thrusts, N.
    pub rotor_thrust: Vector4<f64>,
}

/// Flies `setup`, recording every controller sample.
pub fn fly(name: &str, setup: ClosedLoopSetup) -> Result<(Recovery, Vec<Sample>)> {
    fly_recorded(name, setup).map(|(r, samples, _)| (r, samples))
}

/// As [`fly`], with the attitude and thrusts of every controller sample too.
pub fn fly_recorded(name: &str, setup: ClosedLoopSetup) -> Result<(Recovery, Vec<Sample>, Vec<Recorded>)> {
    let native = |message: String| ExperimentError::Native { run: name.to_string(), message };
    let rpy0 = setup.plant.rpy0;
    let every = setup.schedule.control_factor;
    let z0 = setup.plant.x0.z;
    let closed_loop = ClosedLoop::new(setup).map_err(|e| native(e.to_string()))?;
    let mut samples = Vec::new();
    let mut recorded = Vec::new();
    let mut saturated = 0usize;
    closed_loop
        .run_observing_controller(Some(every), |t, plant, out| {
            let o = plant.outputs();
            saturated += out.saturated as usize;
            samples.push(Sample { t, psi: out.psi, x: o.x, v: o.v, rotor_speed: o.rotor_speed });
            recorded.push(Recorded {
                t,
                psi: out.psi,
                x: o.x,
                v: o.v,
                rpy: o.rpy,
                q: o.q,
                rotor_speed: o.rotor_speed,
                rotor_thrust: o.rotor_thrust,
            });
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
    Ok((recovery, samples, recorded))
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

/// The summary over many starts: median and worst of each measure, and the starts that did not
/// level or did not settle within the run.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    /// Runs.
    pub runs: usize,
    /// Median and largest time to level, s (over the starts that levelled).
    pub time_to_level: (f64, f64),
    /// Median and largest time to settle, s (over the starts that settled).
    pub time_to_settle: (f64, f64),
    /// Median and largest height lost, m.
    pub height_lost: (f64, f64),
    /// Median and largest peak rotor speed, rad/s.
    pub peak_rotor_speed: (f64, f64),
    /// Largest final position error, m.
    pub final_error: f64,
    /// The starts that never levelled.
    pub failed: Vec<Vector3<f64>>,
    /// The starts that were not settled [`SETTLE_HOLD`] before the end and to the end.
    pub unsettled: Vec<Vector3<f64>>,
}

fn median_and_max(mut v: Vec<f64>) -> (f64, f64) {
    if v.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    v.sort_by(f64::total_cmp);
    (v[v.len() / 2], v[v.len() - 1])
}

/// Summarises recoveries of `duration` s.
pub fn summarise(recoveries: &[Recovery], duration: f64) -> Summary {
    Summary {
        runs: recoveries.len(),
        time_to_level: median_and_max(recoveries.iter().filter_map(|r| r.time_to_level).collect()),
        time_to_settle: median_and_max(recoveries.iter().filter_map(|r| r.time_to_settle).collect()),
        height_lost: median_and_max(recoveries.iter().map(|r| r.height_lost).collect()),
        peak_rotor_speed: median_and_max(recoveries.iter().map(|r| r.peak_rotor_speed).collect()),
        final_error: recoveries.iter().map(|r| r.final_error).fold(0.0, f64::max),
        failed: recoveries.iter().filter(|r| r.time_to_level.is_none()).map(|r| r.rpy0).collect(),
        unsettled: recoveries.iter().filter(|r| !r.settled(duration)).map(|r| r.rpy0).collect(),
    }
}

/// The recoveries of [`random_attitudes`]`(n, RANDOM_SEED)`, [`DURATION`] s each.
pub fn random_recoveries(n: usize) -> Result<Vec<Recovery>> {
    random_attitudes(n, RANDOM_SEED)
        .into_iter()
        .enumerate()
        .map(|(k, rpy0)| fly(&format!("random {k}"), setup(rpy0, DURATION)).map(|(r, _)| r))
        .collect()
}

/// The report's recovery section: its Markdown, its table of results (also in the Markdown),
/// the notes below the table, the recorded flips and the figure file.
#[derive(Clone, Debug, PartialEq)]
pub struct Section {
    /// The section as the Markdown report has it.
    pub markdown: String,
    /// The table of results as Markdown (part of `markdown`).
    pub table: String,
    /// The sentences below the table (part of `markdown`).
    pub notes: Vec<String>,
    /// Each flip (its name, e.g. `roll 178 deg`) as recorded at the controller's samples.
    pub flights: Vec<(String, Vec<Recorded>)>,
    /// The figure's caption and file name in the report folder.
    pub figure: Option<(String, String)>,
}

/// The report's section: the two flips, the summary of `random` random starts and the figure
/// of the roll flip (written into `dir`).
pub fn report_section(dir: &std::path::Path, random: usize) -> Result<Section> {
    let rpm = 60.0 / (2.0 * std::f64::consts::PI);
    let time = |t: Option<f64>| t.map(|t| format!("{t:.2}")).unwrap_or_else(|| "never".into());
    let mut s = format!(
        "| start | time to Psi < 0.01 (s) | time to settle (s) | height lost (m) | peak rotor speed (rpm) | saturated samples | distance from the hover point at {DURATION} s (m) |\n|---|---:|---:|---:|---:|---:|---:|\n"
    );
    let mut figure = None;
    let mut flights = Vec::new();
    for (name, rpy0) in flips() {
        let (r, samples, recorded) = fly_recorded(name, setup(rpy0, DURATION))?;
        let settle = if r.settled(DURATION) { time(r.time_to_settle) } else { "not settled".into() };
        s.push_str(&format!(
            "| {name} | {} | {settle} | {:.1} | {:.0} | {:.0} % | {:.3} |\n",
            time(r.time_to_level),
            r.height_lost,
            r.peak_rotor_speed * rpm,
            100.0 * r.saturated_fraction,
            r.final_error
        ));
        figure.get_or_insert(samples);
        flights.push((name.to_string(), recorded));
    }
    let sum = summarise(&random_recoveries(random)?, DURATION);
    s.push_str(&format!(
        "| {} random attitudes (seed {RANDOM_SEED}), median / worst | {:.2} / {:.2} | {:.2} / {:.2} | {:.1} / {:.1} | {:.0} / {:.0} | | worst {:.3} |\n",
        sum.runs,
        sum.time_to_level.0,
        sum.time_to_level.1,
        sum.time_to_settle.0,
        sum.time_to_settle.1,
        sum.height_lost.0,
        sum.height_lost.1,
        sum.peak_rotor_speed.0 * rpm,
        sum.peak_rotor_speed.1 * rpm,
        sum.final_error
    ));
    let table = s.clone();
    let mut notes = vec![format!(
        "Settled: within {SETTLE_DISTANCE} m of the hover point, slower than {SETTLE_SPEED} m/s and Psi < {LEVEL_PSI}, from the time given to the end of the {DURATION} s run, and at least for its last {SETTLE_HOLD} s. {} of the {} random starts settled.",
        sum.runs - sum.unsettled.len(),
        sum.runs
    )];
    if !sum.failed.is_empty() {
        notes.push(format!("Never levelled within {DURATION} s: {:?}", sum.failed));
    }
    if !sum.unsettled.is_empty() {
        notes.push(format!("Not settled within {DURATION} s: {:?}", sum.unsettled));
    }
    for note in &notes {
        s.push_str(&format!("\n{note}\n"));
    }
    let mut figure_file = None;
    if let Some(samples) = figure {
        let (file, caption) = ("flip_recovery.svg", "Recovery from roll 178 deg");
        crate::figures::write_recovery_figure(&dir.join(file), &samples)?;
        s.push_str(&format!("\n**{caption}** ([{file}]({file}))\n\n![{caption}]({file})\n"));
        figure_file = Some((caption.to_string(), file.to_string()));
    }
    Ok(Section { markdown: s, table, notes, flights, figure: figure_file })
}

/// Seed of the random starts.
pub const RANDOM_SEED: i32 = 2010;

#[cfg(test)]
mod tests {
    use super::*;
    use quadfmi_quadrotor::vehicle::Vehicle;

    #[test]
    fn flips_of_178_degrees_come_back_to_hover_and_settle_within_the_rotor_limits() {
        let v = Vehicle::default();
        for (name, rpy0) in flips() {
            let (r, _) = fly(name, setup(rpy0, DURATION)).unwrap();
            println!("{name}: {r:?}");
            // Ψ = 1 − cos 178° at the start.
            assert!((r.psi0 - (1.0 - 178f64.to_radians().cos())).abs() < 1e-9, "{name}: {}", r.psi0);
            // Measured 1.96 s: the steepened attitude error turns the vehicle over in about a second
            // (the thesis' law alone took 4.4 s to leave the saddle at 180°).
            let t = r.time_to_level.unwrap_or_else(|| panic!("{name}: never levelled: {r:?}"));
            assert!(t < 2.5, "{name}: levelled after {t} s");
            // Less than a free fall over the time to level (18.8 m for 1.96 s): the rotors brake
            // the fall from the moment the thrust points up. Measured 14.7 m (109 m unshaped).
            assert!(r.height_lost < 0.5 * v.gravity * t * t, "{name}: lost {} m", r.height_lost);
            // Settled (0.1 m, 0.1 m/s, Ψ < 0.01) for the rest of the run; measured 10.7 s (11.5 s
            // with the attitude knee at Ψ = 1). The climb
            // back at no more than the shaping's vertical speed bound comes after levelling.
            assert!(r.settled(DURATION), "{name}: not settled: {r:?}");
            let settle = r.time_to_settle.unwrap();
            let climb =
                r.height_lost / quadfmi_quadrotor::control::recovery_shaping::Shaping::recovery().max_speed_vertical;
            assert!(settle > t + climb && settle < 11.2, "{name}: settled after {settle} s");
            assert!(r.final_error < SETTLE_DISTANCE);
            // The rotors reach their 8000 rpm limit (turning over takes all of it) and no more.
            assert!(r.peak_rotor_speed <= v.w_max + 1e-9, "{name}: {}", r.peak_rotor_speed);
            assert!(r.peak_rotor_speed > 0.99 * v.w_max, "{name}: {}", r.peak_rotor_speed);
        }
    }

    #[test]
    fn without_the_recovery_shaping_a_flip_levels_but_does_not_settle() {
        // The thesis' law with only the hard thrust-vector bounds: it levels, then swings about
        // the hover point (the limit cycle the shaping removes).
        let (name, rpy0) = flips()[0];
        let mut unshaped = setup(rpy0, DURATION);
        unshaped.controller.shaping.enabled = false;
        let (r, samples) = fly(name, unshaped).unwrap();
        assert!(r.time_to_level.is_some(), "{r:?}");
        assert!(!r.settled(DURATION), "{r:?}");
        let late_swing = samples.iter().filter(|s| s.t > DURATION - 10.0).map(|s| s.x.xy().norm()).fold(0.0, f64::max);
        assert!(late_swing > 1.0, "{late_swing}");
        assert!(r.height_lost > 50.0, "{}", r.height_lost);
    }

    #[test]
    fn a_hundred_random_attitudes_all_recover_and_settle() {
        // 100 x 30 s in the native loop: about 3 s in the test profile.
        let w_max = Vehicle::default().w_max;
        let recoveries = random_recoveries(100).unwrap();
        for r in &recoveries {
            assert!(r.peak_rotor_speed <= w_max + 1e-9, "{r:?}");
        }
        let s = summarise(&recoveries, DURATION);
        println!("{s:?}");
        assert!(s.failed.is_empty(), "never levelled: {:?}", s.failed);
        assert!(s.unsettled.is_empty(), "not settled: {:?}", s.unsettled);
        // Measured: levelled after 2.1 s (median) and 4.4 s (worst), settled after 10.9 and
        // 18.5 s, 4.3 and 18.6 m lost.
        assert!(s.time_to_level.1 < 8.0, "{s:?}");
        assert!(s.time_to_settle.1 < DURATION - SETTLE_HOLD, "{s:?}");
        assert!(s.height_lost.1 < 30.0, "{s:?}");
        assert!(s.final_error < SETTLE_DISTANCE, "{s:?}");
    }

    #[test]
    fn settling_is_the_last_stretch_inside_the_ball() {
        let sample = |t: f64, x: f64, v: f64, psi: f64| Sample {
            t,
            psi,
            x: Vector3::new(x, 0.0, 0.0),
            v: Vector3::new(v, 0.0, 0.0),
            rotor_speed: Vector4::zeros(),
        };
        // Passing through the ball at 1 s does not count; the stretch from 3 s does.
        let samples = [
            sample(0.0, 5.0, 0.0, 0.0),
            sample(1.0, 0.05, 0.05, 0.0),
            sample(2.0, 0.2, 0.0, 0.0),
            sample(3.0, 0.09, 0.09, 0.009),
            sample(4.0, 0.0, 0.0, 0.0),
        ];
        assert_eq!(settle_time(&samples), Some(3.0));
        // Fast, tilted or out of the ball at the end: not settled.
        for last in [sample(5.0, 0.0, 0.2, 0.0), sample(5.0, 0.0, 0.0, 0.02), sample(5.0, 0.11, 0.0, 0.0)] {
            let mut s = samples.to_vec();
            s.push(last);
            assert_eq!(settle_time(&s), None);
        }
    }

    #[test]
    fn random_attitudes_are_uniform_enough() {
        // Uniform on SO(3): the rotation angle θ has density (1 − cos θ)/π, mean π/2 + 2/π.
        let angles: Vec<f64> = random_attitudes(2000, 1)
            .iter()
            .map(|rpy| {
                let r = quadfmi_quadrotor::so3::from_euler_zyx(rpy);
                ((r.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos()
            })
            .collect();
        let mean = angles.iter().sum::<f64>() / angles.len() as f64;
        let expected = std::f64::consts::FRAC_PI_2 + 2.0 / std::f64::consts::PI;
        assert!((mean - expected).abs() < 0.05, "{mean} vs {expected}");
    }
}
