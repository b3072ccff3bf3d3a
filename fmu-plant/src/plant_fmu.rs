//! [`PlantFmu`]: the `Model` implementation that maps the variable table onto
//! [`quadrotor::plant::Plant`].
//!
//! Before initialisation ends, the plant is built on demand from the current parameters and
//! inputs whenever an output is read (so outputs read in initialisation mode are those of
//! the initial state), and dropped again when anything is set. A parameter is checked alone
//! as it is set (the set call refuses it); leaving initialisation builds the plant for good,
//! which checks the rules between parameters. Outputs are computed once per state and
//! input set and cached until the next set or step.

use fmi_export::model::{copy_elements, each, each_mut, get_f64_each};
use fmi_export::{Elements, InstanceContext, Model, ModelError, ModelInfo, ModelResult, Variable};
use nalgebra::Matrix3;
use quadrotor::plant::dryden::TurbulenceSpec;
use quadrotor::plant::{Plant, PlantInputs, PlantOutputs, PlantParams};
use quadrotor::vehicle::Layout;
use serde::{Deserialize, Serialize};

use crate::variables::{Var, VARIABLES};

static INFO: ModelInfo = ModelInfo {
    model_name: "QuadrotorPlant",
    model_identifier: "QuadrotorPlant",
    instantiation_token: "{5b0f3c1e-8a27-4d6b-9e41-c2a7d9f06e13}",
    description: "Quadrotor plant: 6-DOF rigid body (RK4, unit quaternion), rotors with thrust and \
                  reaction torque, first-order motors, Dryden turbulence with quadratic drag, \
                  sampled noisy sensors. SI units, inertial frame z down.",
    default_start: 0.0,
    default_stop: 30.0,
    default_step: 1e-3,
    fixed_internal_step: Some(1e-3),
    provenance: fmi_export::provenance!(),
};

/// The QuadrotorPlant model as the FMI export layer sees it.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PlantFmu {
    params: PlantParams,
    /// `layout` as set (checked when the plant is built).
    layout: i32,
    /// `wind_spec` as set (checked when the plant is built).
    wind_spec: i32,
    inputs: PlantInputs,
    start_time: f64,
    plant: Option<Plant>,
    initialized: bool,
    #[serde(skip)]
    outputs: Option<Outputs>,
    /// The inputs lent to the layer to write a set call into ([`Model::f64_inputs`]).
    #[serde(skip)]
    input_block: [f64; 10],
}

/// How many values the Float64 outputs have together (a test checks it against the table).
const OUTPUT_VALUES: usize = 61;

/// The outputs of the current state and inputs, as the plant gives them and as one block in
/// table order, matrices row-major ([`Model::f64_outputs`]).
#[derive(Clone, Debug)]
struct Outputs {
    values: PlantOutputs,
    block: [f64; OUTPUT_VALUES],
}

impl Outputs {
    /// Lays the values out in the block.
    fn fill_block(&mut self) {
        let (values, block) = (&self.values, &mut self.block);
        let m = &values.measured;
        // nalgebra stores matrices column-major: the transposes are row-major.
        let (r, r_meas) = (values.r.transpose(), m.r.transpose());
        let parts: [&[f64]; 16] = [
            values.x.as_slice(),
            values.v.as_slice(),
            r.as_slice(),
            values.q.as_slice(),
            values.rpy.as_slice(),
            values.omega.as_slice(),
            values.rotor_speed.as_slice(),
            values.rotor_thrust.as_slice(),
            std::slice::from_ref(&values.thrust),
            values.wind.as_slice(),
            values.wind_force.as_slice(),
            m.x.as_slice(),
            m.v.as_slice(),
            r_meas.as_slice(),
            m.rpy.as_slice(),
            m.omega.as_slice(),
        ];
        let mut at = 0;
        for part in parts {
            block[at..at + part.len()].copy_from_slice(part);
            at += part.len();
        }
    }
}

fn element_mut<const N: usize>(v: &mut nalgebra::SVector<f64, N>, i: usize) -> ModelResult<&mut f64> {
    v.get_mut(i).ok_or_else(|| ModelError::error(format!("element {i} out of range")))
}

/// Row-major element `i` of a 3×3 matrix.
fn matrix_element_mut(m: &mut Matrix3<f64>, i: usize) -> ModelResult<&mut f64> {
    m.get_mut((i / 3, i % 3)).ok_or_else(|| ModelError::error(format!("element {i} out of range")))
}

fn not_of_type(var: Var, ty: &str) -> ModelError {
    ModelError::error(format!("{var:?} is not a {ty} variable"))
}

/// Where output `var` is stored (nalgebra's column-major order for the 3×3 matrices, flagged
/// by `true`); `None` if `var` is not an output.
fn output_storage(o: &PlantOutputs, var: Var) -> Option<(&[f64], bool)> {
    use Var::*;
    let m = &o.measured;
    Some(match var {
        X => (o.x.as_slice(), false),
        V => (o.v.as_slice(), false),
        R => (o.r.as_slice(), true),
        Q => (o.q.as_slice(), false),
        Rpy => (o.rpy.as_slice(), false),
        Omega => (o.omega.as_slice(), false),
        RotorSpeed => (o.rotor_speed.as_slice(), false),
        RotorThrust => (o.rotor_thrust.as_slice(), false),
        Thrust => (std::slice::from_ref(&o.thrust), false),
        Wind => (o.wind.as_slice(), false),
        WindForce => (o.wind_force.as_slice(), false),
        XMeas => (m.x.as_slice(), false),
        VMeas => (m.v.as_slice(), false),
        RMeas => (m.r.as_slice(), true),
        RpyMeas => (m.rpy.as_slice(), false),
        OmegaMeas => (m.omega.as_slice(), false),
        _ => return None,
    })
}

/// Reads elements `first..first + values.len()` (row-major for matrices) of output `var`.
fn read_output(o: &PlantOutputs, var: Var, first: usize, values: &mut [f64]) -> ModelResult<()> {
    let (storage, matrix) = output_storage(o, var).ok_or_else(|| not_of_type(var, "Float64"))?;
    if !matrix {
        return copy_elements(storage, first, values);
    }
    // Row-major from nalgebra's column-major storage; the whole matrix, as a master reads it,
    // in one unrolled pass.
    if let (0, Ok(whole), Ok(columns)) = (first, <&mut [f64; 9]>::try_from(&mut *values), <&[f64; 9]>::try_from(storage)) {
        for (k, value) in whole.iter_mut().enumerate() {
            *value = columns[(k % 3) * 3 + k / 3];
        }
        return Ok(());
    }
    for (k, value) in values.iter_mut().enumerate() {
        let i = first + k;
        let at = (i < 9).then(|| (i % 3) * 3 + i / 3);
        *value = *at
            .and_then(|at| storage.get(at))
            .ok_or_else(|| ModelError::error(format!("element {i} out of range")))?;
    }
    Ok(())
}

/// The Float64 parameter or input `var` as a mutable scalar, element `i`.
fn float_slot<'a>(
    params: &'a mut PlantParams,
    inputs: &'a mut PlantInputs,
    var: Var,
    i: usize,
) -> ModelResult<&'a mut f64> {
    use Var::*;
    let v = &mut params.vehicle;
    let w = &mut params.wind;
    let s = &mut params.sensors;
    match var {
        RotorSpeedCmd => element_mut::<4>(&mut inputs.rotor_speed_cmd, i),
        ForceExt => element_mut(&mut inputs.force_ext, i),
        TorqueExt => element_mut(&mut inputs.torque_ext, i),
        M => Ok(&mut v.mass),
        J => matrix_element_mut(&mut v.inertia, i),
        G => Ok(&mut v.gravity),
        D => Ok(&mut v.arm),
        CT => Ok(&mut v.c_t),
        CQ => Ok(&mut v.c_q),
        WMin => Ok(&mut v.w_min),
        WMax => Ok(&mut v.w_max),
        TauM => Ok(&mut params.motor_time_constant),
        JR => Ok(&mut params.rotor_inertia),
        X0 => element_mut(&mut params.x0, i),
        V0 => element_mut(&mut params.v0, i),
        Rpy0 => element_mut(&mut params.rpy0, i),
        Omega0 => element_mut(&mut params.omega0, i),
        Dt => Ok(&mut params.dt),
        W20 => Ok(&mut w.w20),
        Altitude => Ok(&mut w.altitude),
        WindMean => element_mut(&mut w.mean, i),
        VMin => Ok(&mut w.airspeed_floor),
        Chi => element_mut(&mut w.chi, i),
        WindGain => Ok(&mut w.gain),
        TorqueDist => element_mut(&mut params.torque_dist, i),
        NoiseX => element_mut(&mut s.noise_x, i),
        NoiseV => element_mut(&mut s.noise_v, i),
        NoiseRpy => element_mut(&mut s.noise_rpy, i),
        NoiseOmega => element_mut(&mut s.noise_omega, i),
        SensorPeriod => Ok(&mut s.period),
        _ => Err(not_of_type(var, "settable Float64")),
    }
}

impl PlantFmu {
    /// A plant built from the current parameters and inputs; unless `complete`, one that shows
    /// their initial state without checking the rules between parameters (those are for
    /// leaving initialisation to refuse, naming them).
    fn build(&self, complete: bool) -> ModelResult<Plant> {
        let mut params = self.params.clone();
        (params.vehicle.layout, params.wind.spec) = self.codes()?;
        let build = if complete { Plant::new } else { Plant::preview };
        build(params, self.inputs.clone(), self.start_time)
            .map_err(|e| ModelError::invalid_parameter(&e.name, &e.value, e.why))
    }

    /// The plant, built first if initialisation is still going on.
    fn plant(&mut self) -> ModelResult<&mut Plant> {
        if self.plant.is_none() {
            self.plant = Some(self.build(self.initialized)?);
        }
        self.plant.as_mut().ok_or_else(|| ModelError::error("the plant could not be built"))
    }

    /// The outputs of the current state and inputs (cached).
    fn outputs(&mut self) -> ModelResult<&Outputs> {
        if self.outputs.is_none() {
            let values = self.plant()?.outputs();
            // Built where it is kept: the outputs are large.
            self.outputs.insert(Outputs { values, block: [0.0; OUTPUT_VALUES] }).fill_block();
        }
        self.outputs.as_ref().ok_or_else(|| ModelError::error("the outputs could not be computed"))
    }

    /// The rules a parameter just set must meet on its own, so that the set call can refuse
    /// it; the rules between parameters wait for the end of initialisation. Every value set
    /// before passed, so a refusal names the one just set.
    fn check_alone(&self, var: Var) -> ModelResult<()> {
        let refused = |e: quadrotor::InvalidParameter| ModelError::invalid_parameter(&e.name, &e.value, e.why);
        match var {
            Var::RotorSpeedCmd | Var::ForceExt | Var::TorqueExt => Ok(()),
            Var::Layout | Var::WindSpec => self.codes().map(|_| ()),
            _ => self.params.validate_each().map_err(refused),
        }
    }

    /// The rotor layout and turbulence spec the codes stand for.
    fn codes(&self) -> ModelResult<(Layout, TurbulenceSpec)> {
        let layout = Layout::from_code(self.layout)
            .ok_or_else(|| ModelError::invalid_parameter("layout", self.layout, "must be 0 (plus) or 1 (X)"))?;
        let spec = TurbulenceSpec::from_code(self.wind_spec).ok_or_else(|| {
            ModelError::invalid_parameter("wind_spec", self.wind_spec, "must be 0 (MIL-F-8785C) or 1 (MIL-HDBK-1797)")
        })?;
        Ok((layout, spec))
    }

    /// Something was set: before initialisation ends the plant is rebuilt on the next read;
    /// afterwards inputs and tunable parameters go straight to the running plant.
    fn changed(&mut self, var: Var) -> ModelResult<()> {
        self.outputs = None;
        if !self.initialized {
            self.plant = None;
            return self.check_alone(var);
        }
        let Some(plant) = self.plant.as_mut() else {
            return Err(ModelError::error("the plant is missing after initialisation"));
        };
        match var {
            Var::RotorSpeedCmd | Var::ForceExt | Var::TorqueExt => plant.inputs = self.inputs.clone(),
            Var::WindGain => plant
                .set_wind_gain(self.params.wind.gain)
                .map_err(|e| ModelError::invalid_parameter(&e.name, &e.value, e.why))?,
            Var::TorqueDist => plant
                .set_torque_dist(self.params.torque_dist)
                .map_err(|e| ModelError::invalid_parameter(&e.name, &e.value, e.why))?,
            other => return Err(ModelError::error(format!("{other:?} cannot change after initialisation"))),
        }
        Ok(())
    }
}

impl Model for PlantFmu {
    type Var = Var;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable<Var>] {
        VARIABLES
    }

    fn new(_ctx: &InstanceContext) -> ModelResult<Self> {
        let params = PlantParams::default();
        Ok(PlantFmu {
            layout: params.vehicle.layout.code(),
            wind_spec: params.wind.spec.code(),
            params,
            inputs: PlantInputs::default(),
            start_time: 0.0,
            plant: None,
            initialized: false,
            outputs: None,
            input_block: [0.0; 10],
        })
    }

    fn get_f64(&mut self, var: Var, index: usize) -> ModelResult<f64> {
        if matches!(var, Var::Layout | Var::WindSpec | Var::Seed | Var::WindEnable) {
            return Err(not_of_type(var, "Float64"));
        }
        if is_output(var) {
            let mut value = 0.0;
            read_output(&self.outputs()?.values, var, index, std::slice::from_mut(&mut value))?;
            return Ok(value);
        }
        float_slot(&mut self.params, &mut self.inputs, var, index).map(|v| *v)
    }

    fn set_f64(&mut self, var: Var, index: usize, value: f64) -> ModelResult<()> {
        let slot = float_slot(&mut self.params, &mut self.inputs, var, index)?;
        let old = std::mem::replace(slot, value);
        let result = self.changed(var);
        if result.is_err() {
            // A refused tunable value leaves the previous one in place.
            *float_slot(&mut self.params, &mut self.inputs, var, index)? = old;
        }
        result
    }

    fn get_f64s(&mut self, list: &[Elements<Var>], values: &mut [f64]) -> ModelResult<()> {
        for (e, values) in each_mut(list, values) {
            if is_output(e.var) {
                // One look at the cached outputs for the whole array.
                read_output(&self.outputs()?.values, e.var, e.first, values)?;
            } else {
                get_f64_each(self, e, values)?;
            }
        }
        Ok(())
    }

    fn set_f64s(&mut self, list: &[Elements<Var>], values: &[f64]) -> ModelResult<()> {
        // Inputs only (the layer's contract): write every element, then pass each array on once.
        for (e, values) in each(list, values) {
            for (k, &value) in values.iter().enumerate() {
                *float_slot(&mut self.params, &mut self.inputs, e.var, e.first + k)? = value;
            }
            self.changed(e.var)?;
        }
        Ok(())
    }

    fn f64_outputs(&mut self) -> ModelResult<Option<&[f64]>> {
        Ok(Some(&self.outputs()?.block))
    }

    fn f64_inputs(&mut self) -> Option<&mut [f64]> {
        // rotor_speed_cmd[4], force_ext[3], torque_ext[3]: the inputs in table order (a test
        // checks it).
        let i = &self.inputs;
        let parts = [i.rotor_speed_cmd.as_slice(), i.force_ext.as_slice(), i.torque_ext.as_slice()];
        for (at, part) in [0, 4, 7].into_iter().zip(parts) {
            self.input_block[at..at + part.len()].copy_from_slice(part);
        }
        Some(&mut self.input_block)
    }

    fn f64_inputs_written(&mut self) -> ModelResult<()> {
        let (i, b) = (&mut self.inputs, &self.input_block);
        i.rotor_speed_cmd = nalgebra::Vector4::new(b[0], b[1], b[2], b[3]);
        i.force_ext = nalgebra::Vector3::new(b[4], b[5], b[6]);
        i.torque_ext = nalgebra::Vector3::new(b[7], b[8], b[9]);
        self.changed(Var::RotorSpeedCmd)
    }

    fn get_i32(&mut self, var: Var, _index: usize) -> ModelResult<i32> {
        match var {
            Var::Layout => Ok(self.layout),
            Var::WindSpec => Ok(self.wind_spec),
            Var::Seed => Ok(self.params.seed),
            _ => Err(not_of_type(var, "Int32")),
        }
    }

    fn set_i32(&mut self, var: Var, _index: usize, value: i32) -> ModelResult<()> {
        let before = (self.layout, self.wind_spec, self.params.seed);
        match var {
            Var::Layout => self.layout = value,
            Var::WindSpec => self.wind_spec = value,
            Var::Seed => self.params.seed = value,
            _ => return Err(not_of_type(var, "Int32")),
        }
        let result = self.changed(var);
        if result.is_err() {
            // A refused code leaves the previous one in place.
            (self.layout, self.wind_spec, self.params.seed) = before;
        }
        result
    }

    fn get_bool(&mut self, var: Var, _index: usize) -> ModelResult<bool> {
        match var {
            Var::WindEnable => Ok(self.params.wind.enable),
            _ => Err(not_of_type(var, "Boolean")),
        }
    }

    fn set_bool(&mut self, var: Var, _index: usize, value: bool) -> ModelResult<()> {
        match var {
            Var::WindEnable => self.params.wind.enable = value,
            _ => return Err(not_of_type(var, "Boolean")),
        }
        self.changed(var)
    }

    fn enter_initialization(&mut self, start_time: f64, _stop_time: Option<f64>) -> ModelResult<()> {
        self.start_time = start_time;
        self.plant = None;
        self.outputs = None;
        Ok(())
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        let plant = self.build(true)?;
        self.plant = Some(plant);
        self.outputs = None;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> ModelResult<()> {
        let plant = self.plant.as_mut().ok_or_else(|| ModelError::error("do_step before initialisation"))?;
        plant.step(h).map_err(|e| ModelError::error(e.to_string()))?;
        self.outputs = None;
        Ok(())
    }
}

/// True for the output variables (a match, not a search of the table: it runs for every
/// element read; a test checks it against the table).
fn is_output(var: Var) -> bool {
    use Var::*;
    matches!(
        var,
        X | V | R | Q | Rpy | Omega | RotorSpeed | RotorThrust | Thrust | Wind | WindForce | XMeas | VMeas | RMeas | RpyMeas | OmegaMeas
    )
}

#[cfg(test)]
mod output_list_tests {
    use super::*;
    use fmi_export::Causality;

    #[test]
    fn is_output_agrees_with_the_variable_table() {
        for v in VARIABLES {
            assert_eq!(is_output(v.id), v.causality == Causality::Output, "{:?}", v.id);
        }
    }
}
