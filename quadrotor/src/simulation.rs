//! The closed loop of the thesis — plant, geometric controller, reference — called natively in
//! one Rust loop, with the sampling semantics of the co-simulation master's default algorithm,
//! so that its trajectory equals the one of the same models run as FMUs.
//!
//! Time is an integer number of base steps (ticks, the plant period); the time of tick `k` is
//! computed afresh as `(start + k·base) / 1e9` from integer nanoseconds, and every step size is
//! a difference of two such times, exactly as the master computes them. The controller and the
//! reference step every `control_factor` ticks. At every tick `k`:
//!
//! ```text
//! t_k ──┬─ 1. at a control tick (and at the stop time): the controller reads the plant's
//!       │     measurement and the reference, and its rotor command goes straight to the
//!       │     plant (the sampled controller feeds through: no delay)
//!       ├─ 2. observe (every `record_every` ticks and at the stop time)
//!       └─ 3. the plant steps t_k -> t_{k+1}; at a control tick the controller and the
//!             reference step t_k -> t_{k+f} (the reference then stands at t_k + h)
//! ```
//!
//! Between control ticks the plant holds the last command. Initialisation does what the
//! master's initialisation sweep does: the controller's first command, from the initial
//! measurement and the reference at the start time, is the command the plant starts with (its
//! motors already turning at that speed when they have a lag).

use crate::control::{
    ControllerInput, GeometricController, GeometricOutput, GeometricParameters, SampleClock, Sampled,
};
use crate::parameter::InvalidParameter;
use crate::plant::{Plant, PlantInputs, PlantParams, StepError};
use crate::reference::{FlatOutput, LinearTrajectory, Trajectory, Waypoints};

/// Nanoseconds per second.
const NS: f64 = 1e9;

/// When things happen, in integer nanoseconds and ticks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Schedule {
    /// Start time, ns.
    pub start_ns: i64,
    /// Base step, ns: the plant period.
    pub base_ns: i64,
    /// Period of the controller and the reference, in base steps (> 0).
    pub control_factor: u64,
    /// Length of the run, in base steps (> 0).
    pub ticks: u64,
}

impl Schedule {
    /// The thesis' rates (Table 5.1 flight): 30 s, plant at 1 kHz, controller and reference
    /// at 50 Hz.
    pub const THESIS: Schedule = Schedule { start_ns: 0, base_ns: 1_000_000, control_factor: 20, ticks: 30_000 };

    /// The time of tick `k`, s (one division, no accumulated error).
    pub fn time(&self, tick: u64) -> f64 {
        (self.start_ns + tick as i64 * self.base_ns) as f64 / NS
    }

    /// Simulated seconds of the whole run.
    pub fn duration(&self) -> f64 {
        self.time(self.ticks) - self.time(0)
    }
}

/// Everything a closed-loop run is made of.
#[derive(Clone, Debug)]
pub struct ClosedLoopSetup {
    /// The plant's parameters.
    pub plant: PlantParams,
    /// The controller's parameters (its own vehicle model, gains, sample period).
    pub controller: GeometricParameters,
    /// The reference trajectory.
    pub reference: Trajectory,
    /// Rates and length.
    pub schedule: Schedule,
}

impl ClosedLoopSetup {
    /// The thesis' flight in ideal conditions (section 5.3): the Table 5.1 waypoints joined by
    /// straight lines with corners rounded at 2 m/s² (`linear`), the thesis' controller gains
    /// with analytic desired rates (Lee 2010, the controller's default), noise-free sensors
    /// sampled at 50 Hz (the plant's default, on the controller's instants, so the controller
    /// sees exactly what sampling at every plant step would show it), ideal motors, no wind.
    pub fn thesis_ideal() -> Self {
        let plant = PlantParams::default();
        let schedule = Schedule::THESIS;
        let controller = GeometricParameters {
            sample_period: schedule.control_factor as f64 * schedule.base_ns as f64 / NS,
            ..GeometricParameters::default()
        };
        let reference = Trajectory::Linear(LinearTrajectory::new(&Waypoints::table_5_1(), 2.0, 2.0));
        ClosedLoopSetup { plant, controller, reference, schedule }
    }
}

/// A setup that cannot run.
#[derive(Clone, Debug, PartialEq)]
pub enum SetupError {
    /// A plant parameter is refused.
    Plant(InvalidParameter),
    /// A controller parameter is refused.
    Controller(InvalidParameter),
    /// The schedule has a zero period or length, or a non-positive base step.
    Schedule(&'static str),
}

impl std::fmt::Display for SetupError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SetupError::Plant(e) => write!(f, "plant {e}"),
            SetupError::Controller(e) => write!(f, "controller {e}"),
            SetupError::Schedule(why) => write!(f, "schedule: {why}"),
        }
    }
}

impl std::error::Error for SetupError {}

/// The controller's inputs: the plant's held measurement and the reference.
fn controller_input(plant: &Plant, reference: &FlatOutput) -> ControllerInput {
    let m = plant.outputs().measured;
    ControllerInput { x: m.x, v: m.v, r: m.r, omega: m.omega, reference: reference.clone() }
}

/// The three models in one loop.
#[derive(Clone, Debug)]
pub struct ClosedLoop {
    plant: Plant,
    controller: Sampled<GeometricController>,
    reference: Trajectory,
    /// The reference's flat outputs at its current time.
    desired: FlatOutput,
    schedule: Schedule,
}

impl ClosedLoop {
    /// Builds and initialises the loop at the schedule's start time.
    pub fn new(setup: ClosedLoopSetup) -> Result<Self, SetupError> {
        let ClosedLoopSetup { plant: params, controller, reference, schedule } = setup;
        if schedule.base_ns <= 0 {
            return Err(SetupError::Schedule("the base step must be > 0"));
        }
        if schedule.control_factor == 0 || schedule.ticks == 0 {
            return Err(SetupError::Schedule("the control period and the run length must be > 0 base steps"));
        }
        controller.validate().map_err(SetupError::Controller)?;
        let start = schedule.time(0);
        let clock = SampleClock { start, period: controller.sample_period };
        let mut sampled = Sampled::new(GeometricController::new(controller), ControllerInput::default(), clock, false);
        let desired = reference.at(start);
        // The measurement does not depend on the command: build once to read it, then again
        // with the controller's first command.
        let unforced = Plant::new(params.clone(), PlantInputs::default(), start).map_err(SetupError::Plant)?;
        *sampled.input_mut() = controller_input(&unforced, &desired);
        let inputs = PlantInputs { rotor_speed_cmd: sampled.output().rotor_speed_cmd, ..PlantInputs::default() };
        let plant = Plant::new(params, inputs, start).map_err(SetupError::Plant)?;
        Ok(ClosedLoop { plant, controller: sampled, reference, desired, schedule })
    }

    /// The schedule.
    pub fn schedule(&self) -> Schedule {
        self.schedule
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// Runs from start to stop. `observe(t, plant)` is called at tick 0, every `record_every`
    /// ticks (never when `None`) and at the stop time, after the command of that instant has
    /// reached the plant and before it steps. Returns the plant at the stop time.
    pub fn run(self, record_every: Option<u64>, mut observe: impl FnMut(f64, &Plant)) -> Result<Plant, StepError> {
        self.run_observing_controller(record_every, |t, plant, _| observe(t, plant))
    }

    /// As [`ClosedLoop::run`], with the controller's output of that instant (held between
    /// samples) shown to `observe` too.
    pub fn run_observing_controller(
        mut self,
        record_every: Option<u64>,
        mut observe: impl FnMut(f64, &Plant, &GeometricOutput),
    ) -> Result<Plant, StepError> {
        let s = self.schedule;
        let n = s.ticks;
        let f = s.control_factor;
        for k in 0..=n {
            let t = s.time(k);
            let control_tick = k % f == 0;
            if control_tick || k == n {
                *self.controller.input_mut() = controller_input(&self.plant, &self.desired);
                self.plant.inputs.rotor_speed_cmd = self.controller.output().rotor_speed_cmd;
            }
            if k == n || record_every.is_some_and(|r| r > 0 && k % r == 0) {
                observe(t, &self.plant, self.controller.output());
            }
            if k == n {
                break;
            }
            self.plant.step(s.time(k + 1) - t)?;
            if control_tick {
                let h = s.time((k + f).min(n)) - t;
                self.controller.step(h);
                self.desired = self.reference.at(t + h);
            }
        }
        Ok(self.plant)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn thesis_flight_tracks_the_waypoints() {
        let setup = ClosedLoopSetup::thesis_ideal();
        let reference = setup.reference.clone();
        let mut worst: f64 = 0.0;
        let mut rows = 0;
        let plant = ClosedLoop::new(setup)
            .unwrap()
            .run(Some(20), |t, p| {
                worst = worst.max((p.state().x - reference.at(t).x).norm());
                rows += 1;
            })
            .unwrap();
        // 30 s at 50 rows per second plus the row at t = 0.
        assert_eq!(rows, 1501);
        assert_eq!(plant.time(), 30.0);
        // The last waypoint of Table 5.1 is (0, 0, -6); the vehicle ends within a centimetre.
        assert!((plant.state().x - Vector3::new(0.0, 0.0, -6.0)).norm() < 0.01, "{:?}", plant.state().x);
        // Along the way the error stays below the thesis' largest error on this path (0.14 m).
        assert!(worst < 0.14, "worst tracking error {worst} m");
    }

    /// The thesis' SR condition of section 5.5 (the scenario `geometric_sr.toml`) in the native
    /// loop: Dryden turbulence (W20 = 15 m/s at 10 ft, through 10x the drag), the disturbance
    /// torque, noise of 0.005 sampled at 50 Hz and the controller's model 1.2x heavy.
    fn thesis_sr(seed: i32) -> ClosedLoopSetup {
        let mut s = ClosedLoopSetup::thesis_ideal();
        s.plant.wind.enable = true;
        s.plant.wind.w20 = 15.0;
        s.plant.wind.altitude = 3.048;
        s.plant.wind.gain = 10.0;
        s.plant.torque_dist = Vector3::new(0.02, 0.03, 0.04);
        let noise = Vector3::repeat(0.005);
        (s.plant.sensors.noise_x, s.plant.sensors.noise_v) = (noise, noise);
        (s.plant.sensors.noise_rpy, s.plant.sensors.noise_omega) = (noise, noise);
        s.plant.sensors.period = 0.02;
        s.plant.seed = seed;
        s.controller.vehicle.mass *= 1.2;
        s.controller.vehicle.inertia *= 1.2;
        s
    }

    #[test]
    fn the_thesis_flights_never_reach_the_recovery_shaping() {
        // Turned on, the shaping of the geometric law far from the reference must leave the
        // thesis' runs to the thesis' law: not one sample shaped, in ideal conditions or in SR
        // (seed 1, the Table 5.2 run), with or without integral action.
        use crate::control::geometric::IntegralGains;
        use crate::control::recovery_shaping::Shaping;
        for (name, mut setup) in [("ideal", ClosedLoopSetup::thesis_ideal()), ("SR", thesis_sr(1))] {
            setup.controller.shaping = Shaping::recovery();
            for integral in [IntegralGains::default(), IntegralGains::tuned()] {
                setup.controller.integral = integral;
                let reference = setup.reference.clone();
                let (mut shaped, mut worst) = (0, 0.0f64);
                ClosedLoop::new(setup.clone())
                    .unwrap()
                    .run_observing_controller(Some(20), |t, p, out| {
                        shaped += out.shaped as usize;
                        worst = worst.max((p.state().x - reference.at(t).x).norm());
                    })
                    .unwrap();
                assert_eq!(shaped, 0, "{name}: {shaped} samples shaped");
                // The SR run is far from the reference by the measure of the thesis (0.3 m).
                assert!(worst > 0.01 && (name == "ideal" || worst > 0.1), "{name}: {worst}");
            }
        }
    }

    #[test]
    fn the_command_is_held_between_samples_and_applied_at_once() {
        let setup = ClosedLoopSetup::thesis_ideal();
        let mut commands = Vec::new();
        ClosedLoop::new(ClosedLoopSetup { schedule: Schedule { ticks: 100, ..setup.schedule }, ..setup })
            .unwrap()
            .run(Some(1), |_, p| commands.push(p.inputs.rotor_speed_cmd))
            .unwrap();
        assert_eq!(commands.len(), 101);
        for (k, c) in commands.iter().enumerate() {
            let sample = k - k % 20;
            assert_eq!(*c, commands[sample], "tick {k}");
        }
        // The loop acts: the command changes from sample to sample as the reference moves.
        assert_ne!(commands[0], commands[20]);
    }

    #[test]
    fn the_first_command_hovers_the_vehicle_at_the_start() {
        // Asked to stay where it rests, the vehicle gets the hover speed on every rotor
        // (m g = 4 cT w²) from the very first instant.
        let setup = ClosedLoopSetup::thesis_ideal();
        let hover = setup.plant.vehicle.hover_speed();
        let reference = Trajectory::Hover(crate::reference::Hover { position: Vector3::zeros(), yaw: 0.0 });
        let mut first = None;
        ClosedLoop::new(ClosedLoopSetup { schedule: Schedule { ticks: 1, ..setup.schedule }, reference, ..setup })
            .unwrap()
            .run(Some(1), |t, p| {
                if t == 0.0 {
                    first = Some(p.inputs.rotor_speed_cmd);
                }
            })
            .unwrap();
        let first = first.unwrap();
        assert!(first.iter().all(|w| (w - hover).abs() < 1e-9 * hover), "{first:?} vs {hover}");
    }

    #[test]
    fn noise_free_sensors_at_50_hz_show_the_controller_what_sampling_every_step_shows() {
        let fly = |sensor_period: f64| {
            let mut setup = ClosedLoopSetup::thesis_ideal();
            setup.plant.sensors.period = sensor_period;
            setup.schedule.ticks = 5_000;
            let mut positions = Vec::new();
            ClosedLoop::new(setup).unwrap().run(Some(20), |_, p| positions.push(p.state().x)).unwrap();
            positions
        };
        assert_eq!(fly(0.02), fly(0.0));
    }

    /// The thesis' vehicle hovering at the origin for 30 s under a controller whose model is
    /// 1.2x heavy (mass and inertia), no wind or noise; the final position.
    fn hover_with_heavy_model(integral: crate::control::geometric::IntegralGains) -> Vector3<f64> {
        let mut setup = ClosedLoopSetup::thesis_ideal();
        setup.reference = Trajectory::Hover(crate::reference::Hover { position: Vector3::zeros(), yaw: 0.0 });
        setup.controller.vehicle.mass *= 1.2;
        setup.controller.vehicle.inertia *= 1.2;
        setup.controller.integral = integral;
        ClosedLoop::new(setup).unwrap().run(None, |_, _| {}).unwrap().state().x
    }

    #[test]
    fn integral_action_removes_the_offset_of_a_heavy_model() {
        use crate::control::geometric::IntegralGains;
        // Without integral action the law settles where Kx ez cancels the excess thrust:
        // ez = −g (1 − m/m̂) / kx (above the target, z down).
        let plain = hover_with_heavy_model(IntegralGains::default());
        let predicted = -9.81 * (1.0 - 1.0 / 1.2) / 12.6;
        assert!((plain.z - predicted).abs() < 1e-3 * predicted.abs(), "{} vs {predicted}", plain.z);
        let integral = hover_with_heavy_model(IntegralGains::tuned());
        assert!(integral.norm() < 1e-3, "{integral}");
        // Zero gains switch the terms off whatever the weights and bounds: the same bits.
        let zero = IntegralGains { c1: 7.0, sigma_x: 0.1, c2: 3.0, sigma_r: 0.2, ..IntegralGains::default() };
        assert_eq!(hover_with_heavy_model(zero), plain);
    }

    /// IAES (m s) of the thesis' ideal flight with the given desired rates.
    fn ideal_iaes(rates: crate::control::geometric::DesiredRates) -> f64 {
        let mut setup = ClosedLoopSetup::thesis_ideal();
        setup.controller.rates = rates;
        let reference = setup.reference.clone();
        let mut iaes = 0.0;
        ClosedLoop::new(setup)
            .unwrap()
            .run(Some(20), |t, p| iaes += (p.state().x - reference.at(t).x).abs().sum() * 0.02)
            .unwrap();
        iaes
    }

    #[test]
    fn filtered_differences_fly_the_thesis_path_close_to_the_analytic_rates() {
        use crate::control::command_filter::DEFAULT_BANDWIDTH;
        use crate::control::geometric::DesiredRates;
        let analytic = ideal_iaes(DesiredRates::Analytic);
        let filtered = ideal_iaes(DesiredRates::Filtered { bandwidth: DEFAULT_BANDWIDTH });
        assert!(filtered < 2.0 * analytic, "filtered {filtered}, analytic {analytic}");
        // The thesis' raw differences at the default clip diverge on the same path.
        let raw = ideal_iaes(DesiredRates::RawDifference { angular_accel_limit: 50.0 });
        assert!(raw.is_nan() || raw >= 10.0 * analytic, "raw {raw}");
    }

    #[test]
    fn bad_setups_are_refused() {
        let mut setup = ClosedLoopSetup::thesis_ideal();
        setup.schedule.control_factor = 0;
        assert!(matches!(ClosedLoop::new(setup), Err(SetupError::Schedule(_))));
        let mut setup = ClosedLoopSetup::thesis_ideal();
        setup.plant.vehicle.mass = -1.0;
        assert!(matches!(ClosedLoop::new(setup), Err(SetupError::Plant(_))));
        let mut setup = ClosedLoopSetup::thesis_ideal();
        setup.controller.sample_period = 0.0;
        assert!(matches!(ClosedLoop::new(setup), Err(SetupError::Controller(_))));
    }
}
