//! [`PlantFmu`]: the `Model` implementation that maps the variable table onto
//! [`quadfmi_quadrotor::plant::Plant`].
//!
//! Before initialisation ends, the plant is built on demand from the current parameters and
//! inputs whenever an output is read (so outputs read in initialisation mode are those of
//! the initial state), and dropped again when anything is set. A parameter is checked alone
//! as it is set (the set call refuses it); leaving initialisation builds the plant for good,
//! which checks the rules between parameters. Outputs are computed once per state and
//! input set and cached until the next set or step.

use nalgebra::Matrix3;
use quadfmi_fmi_export::block::copy_values;
use quadfmi_fmi_export::{BlockLayout, InstanceContext, Model, ModelError, ModelInfo, ModelResult, Variable};
use quadfmi_quadrotor::plant::dryden::TurbulenceSpec;
use quadfmi_quadrotor::plant::{Plant, PlantInputs, PlantOutputs, PlantParams};
use quadfmi_quadrotor::vehicle::Layout;
use serde::{Deserialize, Serialize};

use crate::variables::{Var, VARIABLES};
use quadfmi_fmi_export::Causality;

static INFO: ModelInfo = ModelInfo {
    model_name: "QuadrotorPlant",
    model_identifier: "QuadrotorPlant",
    instantiation_token: "{5b0f3c1e-8a27-4d6b-9e41-c2a7d9f06e13}",
    description: "Quadrotor plant: 6-DOF rigid body (RK4, unit quaternion), rotors with thrust and \
                  reaction torque, first-order motors, Dryden turbulence with quadratic drag, \
                  optional rotor aerodynamics (RotorPy's rotor drag, translational lift, blade \
                  flapping, parasitic drag) and ground effect, sampled noisy sensors. SI units, \
                  inertial frame z down.",
    default_start: 0.0,
    default_stop: 30.0,
    default_step: 1e-3,
    fixed_internal_step: Some(1e-3),
    provenance: quadfmi_fmi_export::provenance!(),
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
    /// The outputs of the current state and inputs, once computed (cached until the next set
    /// or step).
    #[serde(skip)]
    outputs: Option<PlantOutputs>,
    /// `outputs` laid out as the layer's block ([`Model::f64_outputs`]), if filled since they
    /// were computed.
    #[serde(skip)]
    output_block: Vec<f64>,
    #[serde(skip)]
    output_block_filled: bool,
    /// Whether the outputs, as [`each_output`] lists them, were found to be the block's parts.
    #[serde(skip)]
    outputs_in_order: bool,
    /// Whether the inputs, as [`each_input`] lists them, were found to be the block's parts.
    #[serde(skip)]
    inputs_in_order: bool,
    /// The inputs lent to the layer to write a set call into ([`Model::f64_inputs`]); empty
    /// until filled from the inputs, emptied when an input is set element by element.
    #[serde(skip)]
    input_block: Vec<f64>,
}

fn element_mut<const N: usize>(v: &mut nalgebra::SVector<f64, N>, i: usize) -> ModelResult<&mut f64> {
    v.get_mut(i).ok_or_else(|| out_of_range(i))
}

/// Row-major element `i` of a 3×3 matrix.
fn matrix_element_mut(m: &mut Matrix3<f64>, i: usize) -> ModelResult<&mut f64> {
    m.get_mut((i / 3, i % 3)).ok_or_else(|| out_of_range(i))
}

fn not_of_type(var: Var, ty: &str) -> ModelError {
    ModelError::error(format!("{var:?} is not a {ty} variable"))
}

/// Hands every Float64 output in table order to `each`, with where `o` keeps it (nalgebra's
/// column-major order for the 3×3 matrices, flagged by `true`); a test checks it against the
/// table. Straight-line, so that each part's length is known where it is copied.
#[inline(always)]
fn each_output<'o>(
    o: &'o PlantOutputs,
    mut each: impl FnMut(Var, &'o [f64], bool) -> ModelResult<()>,
) -> ModelResult<()> {
    use Var::*;
    let m = &o.measured;
    each(X, o.x.as_slice(), false)?;
    each(V, o.v.as_slice(), false)?;
    each(R, o.r.as_slice(), true)?;
    each(Q, o.q.as_slice(), false)?;
    each(Rpy, o.rpy.as_slice(), false)?;
    each(Omega, o.omega.as_slice(), false)?;
    each(RotorSpeed, o.rotor_speed.as_slice(), false)?;
    each(RotorThrust, o.rotor_thrust.as_slice(), false)?;
    each(Thrust, std::slice::from_ref(&o.thrust), false)?;
    each(Wind, o.wind.as_slice(), false)?;
    each(WindForce, o.wind_force.as_slice(), false)?;
    each(XMeas, m.x.as_slice(), false)?;
    each(VMeas, m.v.as_slice(), false)?;
    each(RMeas, m.r.as_slice(), true)?;
    each(RpyMeas, m.rpy.as_slice(), false)?;
    each(OmegaMeas, m.omega.as_slice(), false)?;
    each(ForceBody, o.force_body.as_slice(), false)?;
    each(MomentBody, o.moment_body.as_slice(), false)
}

/// Where `outputs` keeps output `var` (see [`each_output`]); `None` if `var` is not a Float64
/// output.
fn output_part(o: &PlantOutputs, var: Var) -> Option<(&[f64], bool)> {
    let mut found = None;
    let _ = each_output(o, |id, storage, matrix| {
        if id == var {
            found = Some((storage, matrix));
        }
        Ok(())
    });
    found
}

/// Whether `var` is an output, as the table says (a search, for the element path only).
fn is_output(var: Var) -> bool {
    VARIABLES.iter().any(|v| v.id == var && v.causality == Causality::Output)
}

/// Hands every Float64 input in table order to `each`, with where the plant's inputs keep it
/// (a test checks it against the table).
#[inline(always)]
fn each_input<'i>(
    i: &'i mut PlantInputs,
    mut each: impl FnMut(Var, &'i mut [f64]) -> ModelResult<()>,
) -> ModelResult<()> {
    each(Var::RotorSpeedCmd, i.rotor_speed_cmd.as_mut_slice())?;
    each(Var::ForceExt, i.force_ext.as_mut_slice())?;
    each(Var::TorqueExt, i.torque_ext.as_mut_slice())
}

/// Where the plant's inputs keep input `var` (see [`each_input`]); `None` if `var` is not an
/// input.
fn input_values(i: &mut PlantInputs, var: Var) -> Option<&mut [f64]> {
    let mut found = None;
    let _ = each_input(i, |id, values| {
        if id == var {
            found = Some(values);
        }
        Ok(())
    });
    found
}

/// Whether `var` is an input, as the table says (a search, for the element path only).
fn is_input(var: Var) -> bool {
    VARIABLES.iter().any(|v| v.id == var && v.causality == Causality::Input)
}

/// Reads elements `first..first + values.len()` (row-major for matrices) of an output kept as
/// `(storage, matrix)` (see [`output_part`]).
#[inline(always)]
fn read_output((storage, matrix): (&[f64], bool), first: usize, values: &mut [f64]) -> ModelResult<()> {
    if !matrix {
        let from = storage.get(first..first + values.len()).ok_or_else(|| out_of_range(first + values.len() - 1))?;
        copy_values(from, values);
        return Ok(());
    }
    // Row-major from nalgebra's column-major storage; the whole matrix, as the block holds it,
    // in one unrolled pass.
    if let (0, Ok(whole), Ok(columns)) =
        (first, <&mut [f64; 9]>::try_from(&mut *values), <&[f64; 9]>::try_from(storage))
    {
        for (k, value) in whole.iter_mut().enumerate() {
            *value = columns[(k % 3) * 3 + k / 3];
        }
        return Ok(());
    }
    for (k, value) in values.iter_mut().enumerate() {
        let i = first + k;
        let at = (i < 9).then(|| (i % 3) * 3 + i / 3);
        *value = *at.and_then(|at| storage.get(at)).ok_or_else(|| out_of_range(i))?;
    }
    Ok(())
}

#[cold]
fn out_of_range(i: usize) -> ModelError {
    ModelError::error(format!("element {i} out of range"))
}

/// The Float64 parameter or input `var` as a mutable scalar, element `i`.
fn float_slot<'a>(
    params: &'a mut PlantParams,
    inputs: &'a mut PlantInputs,
    var: Var,
    i: usize,
) -> ModelResult<&'a mut f64> {
    use Var::*;
    if let Some(values) = input_values(inputs, var) {
        return values.get_mut(i).ok_or_else(|| out_of_range(i));
    }
    let v = &mut params.vehicle;
    let w = &mut params.wind;
    let s = &mut params.sensors;
    match var {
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
        DragBody => element_mut(&mut params.aero.drag_body, i),
        RotorDragXy => Ok(&mut params.aero.rotor_drag_xy),
        RotorDragZ => Ok(&mut params.aero.rotor_drag_z),
        TranslationalLift => Ok(&mut params.aero.translational_lift),
        FlapMoment => Ok(&mut params.aero.flap_moment),
        GroundZ => Ok(&mut params.ground.ground_z),
        RotorRadius => Ok(&mut params.ground.rotor_radius),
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
    fn outputs(&mut self) -> ModelResult<&PlantOutputs> {
        if self.outputs.is_none() {
            let values = self.plant()?.outputs();
            self.outputs = Some(values);
        }
        self.outputs.as_ref().ok_or_else(|| ModelError::error("the outputs could not be computed"))
    }

    /// Forgets the outputs after a set or a step.
    fn forget_outputs(&mut self) {
        self.outputs = None;
        self.output_block_filled = false;
    }

    /// Lays the current outputs out in the block of outputs as `layout` says.
    fn fill_outputs(&mut self, layout: &BlockLayout<Var>) -> ModelResult<()> {
        self.outputs()?;
        let (Some(values), block) = (&self.outputs, &mut self.output_block) else {
            return Err(ModelError::error("the outputs could not be computed"));
        };
        let block = layout.sized(block);
        // Checked once: the layout of the table never changes, and checking each part at every
        // fill cost more than the copies.
        if !self.outputs_in_order {
            let mut parts = layout.in_order(block);
            each_output(values, |var, storage, _| {
                parts
                    .next_is(var, storage.len())
                    .then_some(())
                    .ok_or_else(|| not_of_type(var, "Float64 output in table order"))
            })?;
            if !parts.is_done() {
                return Err(ModelError::error("the Float64 outputs differ from those of the table"));
            }
            self.outputs_in_order = true;
        }
        let mut rest = block;
        each_output(
            values,
            #[inline(always)]
            |_, storage, matrix| {
                let (slot, tail) = std::mem::take(&mut rest).split_at_mut(storage.len());
                rest = tail;
                read_output((storage, matrix), 0, slot)
            },
        )?;
        Ok(())
    }

    /// The rules a parameter just set must meet on its own, so that the set call can refuse
    /// it; the rules between parameters wait for the end of initialisation. Every value set
    /// before passed, so a refusal names the one just set.
    fn check_alone(&self, var: Var) -> ModelResult<()> {
        let refused = |e: quadfmi_quadrotor::InvalidParameter| ModelError::invalid_parameter(&e.name, &e.value, e.why);
        match var {
            Var::RotorSpeedCmd | Var::ForceExt | Var::TorqueExt => Ok(()),
            Var::Layout | Var::WindSpec => self.codes().map(|_| ()),
            _ => self.params.validate_each().map_err(refused),
        }
    }

    /// The rotor layout and turbulence spec the codes stand for.
    fn codes(&self) -> ModelResult<(Layout, TurbulenceSpec)> {
        let layout = Layout::from_code(self.layout).ok_or_else(|| {
            ModelError::invalid_parameter(
                "layout",
                self.layout,
                "must be 0 (plus), 1 (X) or 2 (X from the front-left rotor)",
            )
        })?;
        let spec = TurbulenceSpec::from_code(self.wind_spec).ok_or_else(|| {
            ModelError::invalid_parameter("wind_spec", self.wind_spec, "must be 0 (MIL-F-8785C) or 1 (MIL-HDBK-1797)")
        })?;
        Ok((layout, spec))
    }

    /// Forgets the outputs, and hands out the running plant for a change to go straight to
    /// it; `None` before initialisation ends, when the plant is dropped to be rebuilt on the
    /// next read.
    fn running_plant(&mut self) -> ModelResult<Option<&mut Plant>> {
        self.forget_outputs();
        if !self.initialized {
            self.plant = None;
            return Ok(None);
        }
        self.plant.as_mut().map(Some).ok_or_else(|| ModelError::error("the plant is missing after initialisation"))
    }

    /// [`PlantFmu::changed`] for the inputs, all at once.
    fn inputs_changed(&mut self) -> ModelResult<()> {
        let inputs = self.inputs.clone();
        if let Some(plant) = self.running_plant()? {
            plant.inputs = inputs;
        }
        Ok(())
    }

    /// Something was set: before initialisation ends the plant is rebuilt on the next read;
    /// afterwards inputs and tunable parameters go straight to the running plant.
    fn changed(&mut self, var: Var) -> ModelResult<()> {
        if is_input(var) {
            return self.inputs_changed();
        }
        let (wind_gain, torque_dist, seed) = (self.params.wind.gain, self.params.torque_dist, self.params.seed);
        let Some(plant) = self.running_plant()? else {
            return self.check_alone(var);
        };
        match var {
            Var::WindGain => {
                plant.set_wind_gain(wind_gain).map_err(|e| ModelError::invalid_parameter(&e.name, &e.value, e.why))?
            }
            Var::TorqueDist => plant
                .set_torque_dist(torque_dist)
                .map_err(|e| ModelError::invalid_parameter(&e.name, &e.value, e.why))?,
            Var::Seed => plant.reseed(seed),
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
            output_block: Vec::new(),
            output_block_filled: false,
            outputs_in_order: false,
            inputs_in_order: false,
            input_block: Vec::new(),
        })
    }

    fn get_f64(&mut self, var: Var, index: usize) -> ModelResult<f64> {
        if matches!(var, Var::Layout | Var::WindSpec | Var::Seed | Var::WindEnable | Var::GroundEffect | Var::AeroHold)
        {
            return Err(not_of_type(var, "Float64"));
        }
        if is_output(var) {
            let mut value = 0.0;
            let part = output_part(self.outputs()?, var).ok_or_else(|| not_of_type(var, "Float64"))?;
            read_output(part, index, std::slice::from_mut(&mut value))?;
            return Ok(value);
        }
        float_slot(&mut self.params, &mut self.inputs, var, index).map(|v| *v)
    }

    fn set_f64(&mut self, var: Var, index: usize, value: f64) -> ModelResult<()> {
        let slot = float_slot(&mut self.params, &mut self.inputs, var, index)?;
        let old = std::mem::replace(slot, value);
        self.input_block.clear();
        let result = self.changed(var);
        if result.is_err() {
            // A refused tunable value leaves the previous one in place.
            *float_slot(&mut self.params, &mut self.inputs, var, index)? = old;
        }
        result
    }

    fn f64_outputs(&mut self, layout: &BlockLayout<Var>) -> ModelResult<Option<&[f64]>> {
        if !self.output_block_filled {
            self.fill_outputs(layout)?;
            self.output_block_filled = true;
        }
        Ok(Some(&self.output_block))
    }

    fn f64_inputs(&mut self, layout: &BlockLayout<Var>) -> Option<&mut [f64]> {
        // Kept equal to the inputs once filled (emptied when one is set element by element): a
        // set call then copies only the values it writes, not every input twice.
        if self.input_block.is_empty() {
            let mut block = std::mem::take(&mut self.input_block);
            let mut parts = layout.in_order_mut(layout.sized(&mut block));
            let filled = each_input(&mut self.inputs, |var, values| {
                copy_values(values, parts.take(var, values.len()).ok_or_else(|| not_of_type(var, "Float64 input"))?);
                Ok(())
            });
            (filled.is_ok() && parts.is_done()).then_some(())?;
            self.input_block = block;
        }
        Some(&mut self.input_block)
    }

    fn f64_inputs_written(&mut self, layout: &BlockLayout<Var>) -> ModelResult<()> {
        // Taken in table order in straight-line code, checked at the first call only: looking
        // each input up cost an indirect call per input, checking each at every call more than
        // the copies.
        let mut parts = match self.inputs_in_order {
            true => layout.in_order_known(&self.input_block),
            false => layout.in_order(&self.input_block),
        };
        each_input(&mut self.inputs, |var, values| {
            copy_values(parts.take(var, values.len()).ok_or_else(|| not_of_type(var, "Float64 input"))?, values);
            Ok(())
        })?;
        if !parts.is_done() {
            return Err(ModelError::error("the Float64 inputs differ from those of the table"));
        }
        self.inputs_in_order = true;
        // Every input goes to the plant the same way: one pass for them all.
        self.inputs_changed()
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
            Var::GroundEffect => Ok(self.params.ground.enable),
            Var::AeroHold => Ok(self.params.aero_hold),
            _ => Err(not_of_type(var, "Boolean")),
        }
    }

    fn set_bool(&mut self, var: Var, _index: usize, value: bool) -> ModelResult<()> {
        match var {
            Var::WindEnable => self.params.wind.enable = value,
            Var::GroundEffect => self.params.ground.enable = value,
            Var::AeroHold => self.params.aero_hold = value,
            _ => return Err(not_of_type(var, "Boolean")),
        }
        self.changed(var)
    }

    fn enter_initialization(&mut self, start_time: f64, _stop_time: Option<f64>) -> ModelResult<()> {
        self.start_time = start_time;
        self.plant = None;
        self.forget_outputs();
        Ok(())
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        let plant = self.build(true)?;
        self.plant = Some(plant);
        self.forget_outputs();
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> ModelResult<()> {
        let plant = self.plant.as_mut().ok_or_else(|| ModelError::error("do_step before initialisation"))?;
        plant.step(h).map_err(|e| ModelError::error(e.to_string()))?;
        self.forget_outputs();
        Ok(())
    }
}

#[cfg(test)]
mod part_tests {
    use super::*;
    use quadfmi_fmi_export::VarType;

    #[test]
    fn the_parts_are_the_float64_outputs_and_inputs_of_the_table() {
        for v in VARIABLES {
            let float = v.ty == VarType::Float64;
            let outputs = PlantFmu::new(&InstanceContext::default()).and_then(|mut m| m.outputs().cloned());
            let part = outputs.as_ref().ok().and_then(|o| output_part(o, v.id)).map(|(part, _)| part.len());
            assert_eq!(part, (float && v.causality == Causality::Output).then(|| v.len()), "{:?}", v.id);
            assert_eq!(is_output(v.id), v.causality == Causality::Output, "{:?}", v.id);
            let mut inputs = PlantInputs::default();
            let part = input_values(&mut inputs, v.id).map(|part| part.len());
            assert_eq!(part, (float && v.causality == Causality::Input).then(|| v.len()), "{:?}", v.id);
            assert_eq!(is_input(v.id), v.causality == Causality::Input, "{:?}", v.id);
        }
        // The block is filled in table order.
        let outputs = PlantFmu::new(&InstanceContext::default()).and_then(|mut m| m.outputs().cloned()).unwrap();
        let mut listed = Vec::new();
        each_output(&outputs, |id, _, _| {
            listed.push(id);
            Ok(())
        })
        .unwrap();
        let layout = BlockLayout::new(VARIABLES, Causality::Output);
        let table: Vec<Var> = layout.parts(&vec![0.0; layout.len()]).map(|(var, _)| var).collect();
        assert_eq!(listed, table);
        let mut listed = Vec::new();
        each_input(&mut PlantInputs::default(), |id, _| {
            listed.push(id);
            Ok(())
        })
        .unwrap();
        let layout = BlockLayout::new(VARIABLES, Causality::Input);
        let table: Vec<Var> = layout.parts(&vec![0.0; layout.len()]).map(|(var, _)| var).collect();
        assert_eq!(listed, table);
    }
}
