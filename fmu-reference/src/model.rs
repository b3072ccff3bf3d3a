//! The [`Model`] implementation: the trajectory is built from the parameters when first
//! needed (at the latest on leaving initialisation, where a bad parameter is refused by
//! name) and evaluated at the FMU's current time.

use crate::table::{Var, VARIABLES};
use nalgebra::Vector3;
use quadfmi_fmi_export::block::copy_values;
use quadfmi_fmi_export::{BlockLayout, InstanceContext, Model, ModelError, ModelInfo, ModelResult, Variable};
use quadfmi_quadrotor::reference::waypoints::TABLE_5_1_ROWS;
use quadfmi_quadrotor::reference::{
    Circle, FilteredTrajectory, FlatOutput, Helix, Hover, LinearTrajectory, Lissajous, MinSnapTrajectory, SegmentTimes,
    SmoothTrajectory, Trajectory, Waypoints,
};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

static INFO: ModelInfo = ModelInfo {
    model_name: "Reference",
    model_identifier: "Reference",
    instantiation_token: "{9e64b1d3-7f25-4c08-a1e9-52d7c3f80b16}",
    description: "Reference trajectory (flight director): desired position with four derivatives and desired heading with two, analytic in time; the thesis' waypoint table by default",
    default_start: 0.0,
    default_stop: 30.0,
    default_step: 0.02,
    fixed_internal_step: None,
    provenance: quadfmi_fmi_export::provenance!(),
};

/// The Reference FMU instance.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ReferenceFmu {
    trajectory: String,
    waypoints: String,
    waypoints_file: String,
    accel_max: f64,
    yaw_accel_max: f64,
    allocate_times: bool,
    v_max: f64,
    position: Vector3<f64>,
    radius: f64,
    angular_rate: f64,
    phase: f64,
    amplitude: Vector3<f64>,
    frequency: Vector3<f64>,
    lissajous_phase: Vector3<f64>,
    yaw: f64,
    yaw_rate: f64,
    resource_dir: Option<PathBuf>,
    /// The current time, s.
    now: f64,
    /// The trajectory the parameters describe, once built.
    built: Option<Trajectory>,
    /// The outputs at `now`, once evaluated.
    cache: Option<Evaluated>,
    /// `cache` laid out as the layer's block ([`Model::f64_outputs`]), if filled since `cache`
    /// last changed.
    #[serde(skip)]
    output_block: Vec<f64>,
    #[serde(skip)]
    output_block_filled: bool,
    /// Whether the outputs, as [`each_flat_part`] lists them, were found to be the block's
    /// parts.
    #[serde(skip)]
    outputs_in_order: bool,
}

/// The flat outputs at time `at`.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Evaluated {
    at: f64,
    flat: FlatOutput,
}

impl ReferenceFmu {
    /// The waypoint table, from the file if one is named, else from the text.
    fn waypoint_table(&self) -> ModelResult<Waypoints> {
        if self.waypoints_file.is_empty() {
            return Waypoints::parse_csv(&self.waypoints)
                .map_err(|e| ModelError::error(format!("parameter 'waypoints': {e}")));
        }
        let given = PathBuf::from(&self.waypoints_file);
        let path = if given.is_absolute() {
            given
        } else {
            match &self.resource_dir {
                Some(dir) => dir.join(given),
                None => {
                    return Err(ModelError::invalid_parameter(
                        "waypoints_file",
                        &self.waypoints_file,
                        "is relative, but the importer gave no resources folder",
                    ))
                }
            }
        };
        let text = std::fs::read_to_string(&path).map_err(|e| {
            ModelError::invalid_parameter("waypoints_file", path.display(), &format!("cannot be read: {e}"))
        })?;
        Waypoints::parse_csv(&text)
            .map_err(|e| ModelError::error(format!("parameter 'waypoints_file' ({}): {e}", path.display())))
    }

    /// The trajectory the parameters describe.
    fn build(&self) -> ModelResult<Trajectory> {
        let positive = |name: &str, x: f64| {
            if x > 0.0 {
                Ok(())
            } else {
                Err(ModelError::invalid_parameter(name, x, "must be > 0"))
            }
        };
        Ok(match self.trajectory.as_str() {
            "linear" => {
                positive("a_max", self.accel_max)?;
                positive("yaw_accel_max", self.yaw_accel_max)?;
                Trajectory::Linear(LinearTrajectory::new(&self.waypoint_table()?, self.accel_max, self.yaw_accel_max))
            }
            "filtered" => Trajectory::Filtered(FilteredTrajectory::new(&self.waypoint_table()?)),
            "smooth" => Trajectory::Smooth(SmoothTrajectory::new(&self.waypoint_table()?)),
            "minsnap" => {
                let times = if self.allocate_times {
                    positive("v_max", self.v_max)?;
                    SegmentTimes::MaxSpeed(self.v_max)
                } else {
                    SegmentTimes::Table
                };
                let table = if self.waypoints_file.is_empty() { "waypoints" } else { "waypoints_file" };
                Trajectory::MinSnap(MinSnapTrajectory::new(&self.waypoint_table()?, times).map_err(|e| {
                    let culprit = if e.culprit == "waypoints" { table } else { e.culprit };
                    ModelError::error(format!("parameter '{culprit}': minsnap: {}", e.message))
                })?)
            }
            "hover" => Trajectory::Hover(Hover { position: self.position, yaw: self.yaw }),
            "circle" => {
                if self.radius.is_nan() || self.radius < 0.0 {
                    return Err(ModelError::invalid_parameter("radius", self.radius, "must be >= 0"));
                }
                Trajectory::Circle(Circle {
                    center: self.position,
                    radius: self.radius,
                    rate: self.angular_rate,
                    phase: self.phase,
                    yaw: self.yaw,
                    yaw_rate: self.yaw_rate,
                })
            }
            "helix" => Trajectory::Helix(Helix),
            "lissajous" => Trajectory::Lissajous(Lissajous {
                center: self.position,
                amplitude: self.amplitude,
                frequency: self.frequency,
                phase: self.lissajous_phase,
                yaw: self.yaw,
                yaw_rate: self.yaw_rate,
            }),
            other => {
                return Err(ModelError::invalid_parameter(
                    "trajectory",
                    format!("'{other}'"),
                    &format!("must be one of {}", Trajectory::NAMES.join(", ")),
                ))
            }
        })
    }

    /// Forgets the trajectory after a parameter change.
    fn invalidate(&mut self) {
        self.built = None;
        self.forget_outputs();
    }

    /// Forgets the evaluated outputs.
    fn forget_outputs(&mut self) {
        self.cache = None;
        self.output_block_filled = false;
    }

    /// The flat outputs at the current time.
    fn flat(&mut self) -> ModelResult<&FlatOutput> {
        self.evaluated().map(|e| &e.flat)
    }

    /// The outputs at the current time (evaluated once per time).
    fn evaluated(&mut self) -> ModelResult<&Evaluated> {
        if self.built.is_none() {
            self.built = Some(self.build()?);
        }
        let now = self.now;
        let fresh = matches!(&self.cache, Some(e) if e.at == now);
        if !fresh {
            if let Some(trajectory) = &self.built {
                self.cache = Some(Evaluated { at: now, flat: trajectory.at(now) });
                self.output_block_filled = false;
            }
        }
        self.cache.as_ref().ok_or_else(|| ModelError::error("the trajectory could not be evaluated"))
    }
}

impl Model for ReferenceFmu {
    type Var = Var;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable<Var>] {
        VARIABLES
    }

    fn new(ctx: &InstanceContext) -> ModelResult<Self> {
        Ok(ReferenceFmu {
            trajectory: "linear".into(),
            waypoints: TABLE_5_1_ROWS.into(),
            waypoints_file: String::new(),
            accel_max: 2.0,
            yaw_accel_max: 2.0,
            allocate_times: false,
            v_max: 2.0,
            position: Vector3::zeros(),
            radius: 1.0,
            angular_rate: 0.5,
            phase: 0.0,
            amplitude: Vector3::new(1.0, 1.0, 0.0),
            frequency: Vector3::new(0.5, 1.0, 0.0),
            lissajous_phase: Vector3::zeros(),
            yaw: 0.0,
            yaw_rate: 0.0,
            resource_dir: ctx.resource_dir.clone(),
            now: INFO.default_start,
            built: None,
            cache: None,
            output_block: Vec::new(),
            output_block_filled: false,
            outputs_in_order: false,
        })
    }

    fn get_f64(&mut self, var: Var, i: usize) -> ModelResult<f64> {
        let k = i.min(2);
        Ok(match var {
            Var::AccelMax => self.accel_max,
            Var::YawAccelMax => self.yaw_accel_max,
            Var::VMax => self.v_max,
            Var::Position => self.position[k],
            Var::Radius => self.radius,
            Var::AngularRate => self.angular_rate,
            Var::Phase => self.phase,
            Var::Amplitude => self.amplitude[k],
            Var::Frequency => self.frequency[k],
            Var::LissajousPhase => self.lissajous_phase[k],
            Var::Yaw => self.yaw,
            Var::YawRate => self.yaw_rate,
            output if is_output(output) => *flat_part(self.flat()?, output)
                .and_then(|part| part.get(i))
                .ok_or_else(|| ModelError::error(format!("element {i} of {output:?} out of range")))?,
            other => return Err(ModelError::error(format!("{other:?} is not a Float64 variable"))),
        })
    }

    fn f64_outputs(&mut self, layout: &BlockLayout<Var>) -> ModelResult<Option<&[f64]>> {
        // A new time calls for a new block.
        self.evaluated()?;
        if let (false, Some(Evaluated { flat, .. })) = (self.output_block_filled, &self.cache) {
            let block = layout.sized(&mut self.output_block);
            // Checked once: the layout of the table never changes, and checking each part at
            // every fill cost more than the copies.
            if !self.outputs_in_order {
                let mut parts = layout.in_order(block);
                each_flat_part(flat, |var, part| {
                    parts
                        .next_is(var, part.len())
                        .then_some(())
                        .ok_or_else(|| ModelError::error(format!("{var:?} is not the flat output in its place")))
                })?;
                if !parts.is_done() {
                    return Err(ModelError::error("the outputs differ from those of the table"));
                }
                self.outputs_in_order = true;
            }
            let mut rest = block;
            each_flat_part(
                flat,
                #[inline(always)]
                |_, part| {
                    let (values, tail) = std::mem::take(&mut rest).split_at_mut(part.len());
                    rest = tail;
                    copy_values(part, values);
                    Ok(())
                },
            )?;
            self.output_block_filled = true;
        }
        Ok(Some(&self.output_block))
    }

    fn set_f64(&mut self, var: Var, i: usize, value: f64) -> ModelResult<()> {
        let k = i.min(2);
        // Bounds that hold whatever the trajectory, refused as they are set.
        match var {
            Var::AccelMax if value.is_nan() || value <= 0.0 => {
                return Err(ModelError::invalid_parameter("a_max", value, "must be > 0"))
            }
            Var::YawAccelMax if value.is_nan() || value <= 0.0 => {
                return Err(ModelError::invalid_parameter("yaw_accel_max", value, "must be > 0"))
            }
            Var::VMax if value.is_nan() || value <= 0.0 => {
                return Err(ModelError::invalid_parameter("v_max", value, "must be > 0"))
            }
            Var::Radius if value.is_nan() || value < 0.0 => {
                return Err(ModelError::invalid_parameter("radius", value, "must be >= 0"))
            }
            _ => {}
        }
        match var {
            Var::AccelMax => self.accel_max = value,
            Var::YawAccelMax => self.yaw_accel_max = value,
            Var::VMax => self.v_max = value,
            Var::Position => self.position[k] = value,
            Var::Radius => self.radius = value,
            Var::AngularRate => self.angular_rate = value,
            Var::Phase => self.phase = value,
            Var::Amplitude => self.amplitude[k] = value,
            Var::Frequency => self.frequency[k] = value,
            Var::LissajousPhase => self.lissajous_phase[k] = value,
            Var::Yaw => self.yaw = value,
            Var::YawRate => self.yaw_rate = value,
            other => return Err(ModelError::error(format!("{other:?} cannot be set as Float64"))),
        }
        self.invalidate();
        Ok(())
    }

    fn get_bool(&mut self, var: Var, _i: usize) -> ModelResult<bool> {
        match var {
            Var::AllocateTimes => Ok(self.allocate_times),
            other => Err(ModelError::error(format!("{other:?} is not a Boolean variable"))),
        }
    }

    fn set_bool(&mut self, var: Var, _i: usize, value: bool) -> ModelResult<()> {
        match var {
            Var::AllocateTimes => self.allocate_times = value,
            other => return Err(ModelError::error(format!("{other:?} is not a Boolean variable"))),
        }
        self.invalidate();
        Ok(())
    }

    fn get_string(&mut self, var: Var, _i: usize) -> ModelResult<String> {
        match var {
            Var::Trajectory => Ok(self.trajectory.clone()),
            Var::Waypoints => Ok(self.waypoints.clone()),
            Var::WaypointsFile => Ok(self.waypoints_file.clone()),
            other => Err(ModelError::error(format!("{other:?} is not a String variable"))),
        }
    }

    fn set_string(&mut self, var: Var, _i: usize, value: &str) -> ModelResult<()> {
        match var {
            Var::Trajectory => self.trajectory = value.to_string(),
            Var::Waypoints => self.waypoints = value.to_string(),
            Var::WaypointsFile => self.waypoints_file = value.to_string(),
            other => return Err(ModelError::error(format!("{other:?} is not a String variable"))),
        }
        self.invalidate();
        Ok(())
    }

    fn enter_initialization(&mut self, start_time: f64, _stop_time: Option<f64>) -> ModelResult<()> {
        self.now = start_time;
        self.forget_outputs();
        Ok(())
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        self.built = Some(self.build()?);
        self.forget_outputs();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        self.now = t + h;
        Ok(())
    }
}

/// Hands every output to `each` with the part of the flat output `f` it reads, in table order
/// (a test checks it against the table); straight-line, so that each part's length is known
/// where it is copied.
#[inline(always)]
fn each_flat_part<'f>(f: &'f FlatOutput, mut each: impl FnMut(Var, &'f [f64]) -> ModelResult<()>) -> ModelResult<()> {
    each(Var::Xd, f.x.as_slice())?;
    each(Var::Vd, f.v.as_slice())?;
    each(Var::Ad, f.a.as_slice())?;
    each(Var::Jd, f.j.as_slice())?;
    each(Var::Sd, f.s.as_slice())?;
    each(Var::B1d, f.b1.as_slice())?;
    each(Var::Db1d, f.db1.as_slice())?;
    each(Var::D2b1d, f.d2b1.as_slice())?;
    each(Var::Yawd, std::slice::from_ref(&f.yaw))
}

/// The part of the flat output `f` that `var` reads, if it is one of the outputs.
fn flat_part(f: &FlatOutput, var: Var) -> Option<&[f64]> {
    let mut found = None;
    let _ = each_flat_part(f, |id, part| {
        if id == var {
            found = Some(part);
        }
        Ok(())
    });
    found
}

/// Whether `var` is an output, as the table says (a search, for the element path only).
fn is_output(var: Var) -> bool {
    VARIABLES.iter().any(|v| v.id == var && v.causality == quadfmi_fmi_export::Causality::Output)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn committed_model_description_is_current() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/Reference");
        quadfmi_fmi_export::description::check_committed::<ReferenceFmu>(&dir).unwrap();
    }

    fn vector(fmu: &mut ReferenceFmu, var: Var) -> Vector3<f64> {
        Vector3::new(fmu.get_f64(var, 0).unwrap(), fmu.get_f64(var, 1).unwrap(), fmu.get_f64(var, 2).unwrap())
    }

    #[test]
    fn outputs_follow_the_fmu_time() {
        let mut fmu = ReferenceFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_string(Var::Trajectory, 0, "smooth").unwrap();
        fmu.enter_initialization(1.0, None).unwrap();
        fmu.exit_initialization().unwrap();
        let smooth = SmoothTrajectory::new(&Waypoints::table_5_1());
        assert_eq!(vector(&mut fmu, Var::Xd), smooth.at(1.0).x);
        fmu.do_step(1.0, 4.0).unwrap();
        // At t = 5 s the smooth path is on the second waypoint of Table 5.1.
        assert!((vector(&mut fmu, Var::Xd) - Vector3::new(1.0, 1.0, -1.0)).norm() < 1e-12);
        assert_eq!(vector(&mut fmu, Var::Jd), smooth.at(5.0).j);
        assert_eq!(fmu.get_f64(Var::Yawd, 0).unwrap(), 0.0);
    }

    #[test]
    fn the_block_of_outputs_is_every_output_of_the_table_in_order() {
        let layout = BlockLayout::new(VARIABLES, quadfmi_fmi_export::Causality::Output);
        let mut fmu = ReferenceFmu::new(&InstanceContext::default()).unwrap();
        fmu.enter_initialization(0.0, None).unwrap();
        fmu.exit_initialization().unwrap();
        for t in [0.0, 6.3] {
            fmu.do_step(fmu.now, t - fmu.now + 1e-3).unwrap();
            let one_by_one: Vec<f64> = VARIABLES
                .iter()
                .filter(|v| v.causality == quadfmi_fmi_export::Causality::Output)
                .flat_map(|v| (0..v.len()).map(|i| fmu.get_f64(v.id, i).unwrap()).collect::<Vec<_>>())
                .collect();
            assert_eq!(fmu.f64_outputs(&layout).unwrap(), Some(one_by_one.as_slice()), "t = {t}");
            assert_eq!(vector(&mut fmu, Var::Vd), fmu.flat().unwrap().v);
        }
        assert!(fmu.get_f64(Var::Xd, 3).is_err());
        let flat = fmu.flat().unwrap().clone();
        for v in VARIABLES {
            assert_eq!(flat_part(&flat, v.id).map(<[f64]>::len), is_output(v.id).then(|| v.len()), "{}", v.name);
        }
    }

    #[test]
    fn default_is_the_thesis_table_linearly() {
        let mut fmu = ReferenceFmu::new(&InstanceContext::default()).unwrap();
        fmu.enter_initialization(0.0, None).unwrap();
        fmu.exit_initialization().unwrap();
        fmu.do_step(0.0, 27.5).unwrap();
        // Mid-segment between (25: -1, -1, -5) and (30: 0, 0, -6).
        assert!((vector(&mut fmu, Var::Xd) - Vector3::new(-0.5, -0.5, -5.5)).norm() < 1e-12);
        assert!((vector(&mut fmu, Var::Vd) - Vector3::new(0.2, 0.2, -0.2)).norm() < 1e-12);
        assert_eq!(vector(&mut fmu, Var::B1d), Vector3::x());
    }

    #[test]
    fn analytic_trajectories_take_their_parameters() {
        let mut fmu = ReferenceFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_string(Var::Trajectory, 0, "circle").unwrap();
        fmu.set_f64(Var::Radius, 0, 2.0).unwrap();
        fmu.set_f64(Var::Position, 2, -3.0).unwrap();
        fmu.set_f64(Var::YawRate, 0, 0.1).unwrap();
        fmu.exit_initialization().unwrap();
        fmu.do_step(0.0, 1.0).unwrap();
        let x = vector(&mut fmu, Var::Xd);
        assert!(((x - Vector3::new(0.0, 0.0, -3.0)).norm() - 2.0).abs() < 1e-12);
        assert!((fmu.get_f64(Var::Yawd, 0).unwrap() - 0.1).abs() < 1e-15);
        fmu.set_string(Var::Trajectory, 0, "helix").unwrap();
        assert!((vector(&mut fmu, Var::Xd) - Helix.at(1.0).x).norm() < 1e-15);
    }

    #[test]
    fn waypoints_file_is_resolved_against_the_resources_folder() {
        let dir = std::env::temp_dir().join(format!("reference-fmu-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("path.csv"), "t,x,y,z,psi\n0,0,0,0,0\n2,2,0,-2,0.5\n").unwrap();
        let ctx = InstanceContext { instance_name: "ref".into(), resource_dir: Some(dir.clone()) };
        let mut fmu = ReferenceFmu::new(&ctx).unwrap();
        fmu.set_string(Var::WaypointsFile, 0, "path.csv").unwrap();
        fmu.set_string(Var::Trajectory, 0, "smooth").unwrap();
        fmu.exit_initialization().unwrap();
        fmu.do_step(0.0, 3.0).unwrap();
        assert_eq!(vector(&mut fmu, Var::Xd), Vector3::new(2.0, 0.0, -2.0));
        assert_eq!(fmu.get_f64(Var::Yawd, 0).unwrap(), 0.5);
        // Absolute paths are taken as they are.
        let mut other = ReferenceFmu::new(&InstanceContext::default()).unwrap();
        other.set_string(Var::WaypointsFile, 0, &dir.join("path.csv").display().to_string()).unwrap();
        assert!(other.exit_initialization().is_ok());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn bad_parameters_are_refused_by_name() {
        let refuse = |var: Var, value: &str| {
            let mut fmu = ReferenceFmu::new(&InstanceContext::default()).unwrap();
            fmu.set_string(var, 0, value).unwrap();
            fmu.exit_initialization().unwrap_err().message
        };
        assert!(refuse(Var::Trajectory, "spiral").starts_with("parameter 'trajectory' = 'spiral'"));
        let e = refuse(Var::Waypoints, "0,0,0,0,0\n1,0,0\n");
        assert!(e.starts_with("parameter 'waypoints': waypoints line 2"), "{e}");
        assert!(refuse(Var::WaypointsFile, "missing.csv").contains("'waypoints_file'"));
        // Reading an output with bad parameters reports the same error instead of a value.
        let mut fmu = ReferenceFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_string(Var::Trajectory, 0, "spiral").unwrap();
        assert!(fmu.get_f64(Var::Xd, 0).is_err());
    }

    #[test]
    fn minsnap_takes_the_table_or_allocates_times_from_v_max() {
        let table = "0,0,0,0,0; 2,1,1,-1,0.5; 4,2,0,-1,0";
        let waypoints = Waypoints::parse_csv(table).unwrap();
        let mut fmu = ReferenceFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_string(Var::Trajectory, 0, "minsnap").unwrap();
        fmu.set_string(Var::Waypoints, 0, table).unwrap();
        fmu.exit_initialization().unwrap();
        fmu.do_step(0.0, 1.3).unwrap();
        let path = MinSnapTrajectory::new(&waypoints, SegmentTimes::Table).unwrap();
        assert_eq!(vector(&mut fmu, Var::Sd), path.at(1.3).s);
        fmu.do_step(1.3, 0.7).unwrap();
        assert!((vector(&mut fmu, Var::Xd) - Vector3::new(1.0, 1.0, -1.0)).norm() < 1e-12);
        fmu.set_bool(Var::AllocateTimes, 0, true).unwrap();
        fmu.set_f64(Var::VMax, 0, 1.5).unwrap();
        let fast = MinSnapTrajectory::new(&waypoints, SegmentTimes::MaxSpeed(1.5)).unwrap();
        assert!((fast.peak(1) - 1.5).abs() < 1e-9);
        assert_eq!(vector(&mut fmu, Var::Vd), fast.at(2.0).v);
        assert!(fmu.get_bool(Var::AllocateTimes, 0).unwrap());
    }

    #[test]
    fn minsnap_refuses_bad_input_by_name() {
        let mut fmu = ReferenceFmu::new(&InstanceContext::default()).unwrap();
        assert_eq!(fmu.set_f64(Var::VMax, 0, 0.0).unwrap_err().message, "parameter 'v_max' = 0: must be > 0");
        assert_eq!(fmu.set_f64(Var::VMax, 0, f64::NAN).unwrap_err().message, "parameter 'v_max' = NaN: must be > 0");
        fmu.set_string(Var::Trajectory, 0, "minsnap").unwrap();
        fmu.set_string(Var::Waypoints, 0, "0,1,2,3,0").unwrap();
        let e = fmu.exit_initialization().unwrap_err().message;
        assert_eq!(e, "parameter 'waypoints': minsnap: a minimum-snap path needs at least 2 waypoints, found 1");
        fmu.set_string(Var::Waypoints, 0, "0,1,2,3,0; 1,1,2,3,1").unwrap();
        fmu.exit_initialization().unwrap();
        fmu.set_bool(Var::AllocateTimes, 0, true).unwrap();
        let e = fmu.exit_initialization().unwrap_err().message;
        assert!(e.starts_with("parameter 'waypoints': minsnap: waypoints 1 and 2 are at the same place"), "{e}");
    }

    #[test]
    fn bounds_that_hold_for_every_trajectory_are_refused_when_set() {
        let mut fmu = ReferenceFmu::new(&InstanceContext::default()).unwrap();
        for (var, value, message) in [
            (Var::AccelMax, 0.0, "parameter 'a_max' = 0: must be > 0"),
            (Var::YawAccelMax, -2.0, "parameter 'yaw_accel_max' = -2: must be > 0"),
            (Var::Radius, -1.0, "parameter 'radius' = -1: must be >= 0"),
        ] {
            let before = fmu.get_f64(var, 0).unwrap();
            assert_eq!(fmu.set_f64(var, 0, value).unwrap_err().message, message);
            assert_eq!(fmu.get_f64(var, 0).unwrap(), before);
        }
        fmu.set_f64(Var::Radius, 0, 0.0).unwrap();
        fmu.exit_initialization().unwrap();
    }
}
