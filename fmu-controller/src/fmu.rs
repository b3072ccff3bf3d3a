//! The [`Model`] of a sampled controller: parameters are collected as set, put into effect
//! whenever they form a valid set, and checked again on leaving initialisation, where the
//! sample grid starts at the experiment's start time. The outputs feed through directly from
//! the inputs at a sample instant, and are held between samples.

use crate::spec::refused;
use crate::{ControllerSpec, ControllerVar};
use nalgebra::{Matrix3, Vector3};
use quadfmi_fmi_export::block::InOrder;
use quadfmi_fmi_export::{BlockLayout, InstanceContext, Model, ModelError, ModelInfo, ModelResult, Variable};
use quadfmi_quadrotor::control::allocation::AllocationMode;
use quadfmi_quadrotor::control::sampled::{check_sample_period, MAX_SAMPLES_PER_STEP};
use quadfmi_quadrotor::control::signals::RotorCommand;
use quadfmi_quadrotor::control::{ControllerInput, InputSignal, SampleClock, Sampled};
use quadfmi_quadrotor::vehicle::Layout;
use serde::{Deserialize, Serialize};

/// A controller FMU instance: the controller's settings `S` and its law on a sample grid.
#[derive(Clone, Debug, Serialize, Deserialize)]
// Every bound the fields need follows from `S: ControllerSpec`.
#[serde(bound(serialize = "", deserialize = ""))]
pub struct SampledControllerFmu<S: ControllerSpec> {
    settings: S,
    /// Kept as set, so that an invalid code waits for initialisation to be refused.
    layout: i32,
    /// The allocation mode's code, kept as set for the same reason.
    allocation: i32,
    computation_delay: bool,
    start_time: f64,
    sampled: Sampled<S::Law>,
    /// The inputs lent to the layer to write a set call into ([`Model::f64_inputs`]); empty
    /// until filled from the inputs, emptied when an input is set element by element.
    #[serde(skip)]
    input_block: Vec<f64>,
    /// Whether the input signals, as [`Model::f64_inputs_written`] takes them, were found to be
    /// the block's parts.
    #[serde(skip)]
    inputs_in_order: bool,
}

impl<S: ControllerSpec> SampledControllerFmu<S> {
    /// The law the current settings describe, or the first invalid parameter.
    fn law(&self) -> ModelResult<S::Law> {
        let layout = Layout::from_code(self.layout)
            .ok_or_else(|| ModelError::invalid_parameter("layout", self.layout, "must be 0, 1 or 2"))?;
        let allocation = AllocationMode::from_code(self.allocation)
            .ok_or_else(|| ModelError::invalid_parameter("allocation", self.allocation, "must be 0 or 1"))?;
        self.settings.law(layout, allocation)
    }

    /// Puts a valid parameter set into effect (an invalid one waits for initialisation to be refused).
    fn refresh(&mut self) {
        if let Ok(law) = self.law() {
            self.sampled.set_controller(law);
        }
    }
}

/// The values of input `signal`, next in table order in the block of inputs, `len` of them.
#[inline(always)]
fn next_input<'a, V: Copy + PartialEq>(
    parts: &mut InOrder<'a, ControllerVar<V>, &'a [f64]>,
    signal: InputSignal,
    len: usize,
) -> ModelResult<&'a [f64]> {
    parts.take(ControllerVar::Input(signal), len).ok_or_else(|| misplaced(signal))
}

/// [`next_input`] of a vector input.
#[inline(always)]
fn vector<'a, V: Copy + PartialEq>(
    parts: &mut InOrder<'a, ControllerVar<V>, &'a [f64]>,
    signal: InputSignal,
) -> ModelResult<Vector3<f64>> {
    next_input(parts, signal, 3).map(Vector3::from_column_slice)
}

#[cold]
fn misplaced(signal: InputSignal) -> ModelError {
    ModelError::error(format!("{signal:?} is not the input signal in its place"))
}

/// The refusal of a step that would commit more than [`MAX_SAMPLES_PER_STEP`] samples.
#[cold]
fn too_many_samples(h: f64, period: f64, samples: u64) -> ModelError {
    ModelError::error(format!(
        "a communication step of {h} s holds {samples} samples of sample_period = {period} s, more than the \
         {MAX_SAMPLES_PER_STEP} one step may take (raise sample_period or shorten the communication step)"
    ))
}

impl<S: ControllerSpec> Model for SampledControllerFmu<S> {
    type Var = ControllerVar<S::Var>;

    fn info() -> &'static ModelInfo {
        S::INFO
    }

    fn variables() -> &'static [Variable<Self::Var>] {
        S::variables()
    }

    fn new(_ctx: &InstanceContext) -> ModelResult<Self> {
        let mut settings = S::default();
        let layout = settings.vehicle_mut().layout;
        let clock = SampleClock { start: 0.0, period: *settings.sample_period_mut() };
        let allocation = AllocationMode::default();
        let sampled = Sampled::new(settings.law(layout, allocation)?, ControllerInput::default(), clock, false);
        Ok(SampledControllerFmu {
            settings,
            layout: layout.code(),
            allocation: allocation.code(),
            computation_delay: false,
            start_time: 0.0,
            sampled,
            input_block: Vec::new(),
            inputs_in_order: false,
        })
    }

    fn get_f64(&mut self, var: Self::Var, i: usize) -> ModelResult<f64> {
        Ok(match var {
            ControllerVar::Vehicle(p) => p.get(self.settings.vehicle_mut(), i),
            ControllerVar::SamplePeriod => *self.settings.sample_period_mut(),
            ControllerVar::Input(signal) => signal.get(self.sampled.input(), i),
            ControllerVar::RotorSpeedCmd => self.sampled.output().rotor_speed_cmd()[i.min(3)],
            ControllerVar::Own(own) => return self.settings.get_f64(own, i, &mut self.sampled),
            other => return Err(ModelError::error(format!("{other:?} is not a Float64 variable"))),
        })
    }

    fn set_f64(&mut self, var: Self::Var, i: usize, value: f64) -> ModelResult<()> {
        match var {
            // Inputs change the output, not the law.
            ControllerVar::Input(signal) => {
                signal.set(self.sampled.input_mut(), i, value);
                self.input_block.clear();
                return Ok(());
            }
            ControllerVar::Vehicle(p) => p.set(self.settings.vehicle_mut(), i, value),
            ControllerVar::SamplePeriod => {
                // Refused as it is set, where the importer can be told which value.
                check_sample_period(value).map_err(refused)?;
                *self.settings.sample_period_mut() = value
            }
            ControllerVar::Own(own) => self.settings.set_f64(own, i, value)?,
            other => return Err(ModelError::error(format!("{other:?} cannot be set as Float64"))),
        }
        self.refresh();
        Ok(())
    }

    fn f64_inputs(&mut self, layout: &BlockLayout<Self::Var>) -> Option<&mut [f64]> {
        // Kept equal to the inputs once filled (emptied when one is set element by element): a
        // set call then copies only the values it writes, not every input twice.
        if self.input_block.is_empty() {
            let input = self.sampled.input();
            let mut block = std::mem::take(&mut self.input_block);
            for (var, values) in layout.parts_mut(layout.sized(&mut block)) {
                let ControllerVar::Input(signal) = var else { return None };
                signal.get_elements(input, 0, values);
            }
            self.input_block = block;
        }
        Some(&mut self.input_block)
    }

    fn f64_inputs_written(&mut self, layout: &BlockLayout<Self::Var>) -> ModelResult<()> {
        let ControllerInput { x, v, r, omega, reference: f } = self.sampled.input_mut();
        // Checked at the first call only: the layout of the table never changes, and checking
        // each part at every set call cost more than the copies.
        let mut parts = match self.inputs_in_order {
            true => layout.in_order_known(&self.input_block),
            false => layout.in_order(&self.input_block),
        };
        let p = &mut parts;
        // Every input in table order (a test checks it), taken over in straight-line code: a loop
        // over a list of their places cost several times the copies.
        *x = vector(p, InputSignal::X)?;
        *v = vector(p, InputSignal::V)?;
        *r = next_input(p, InputSignal::R, 9).map(Matrix3::from_row_slice)?;
        *omega = vector(p, InputSignal::Omega)?;
        f.x = vector(p, InputSignal::Xd)?;
        f.v = vector(p, InputSignal::Vd)?;
        f.a = vector(p, InputSignal::Ad)?;
        f.j = vector(p, InputSignal::Jd)?;
        f.s = vector(p, InputSignal::Sd)?;
        f.b1 = vector(p, InputSignal::B1d)?;
        f.db1 = vector(p, InputSignal::Db1d)?;
        f.d2b1 = vector(p, InputSignal::D2b1d)?;
        f.yaw = next_input(p, InputSignal::Yawd, 1)?[0];
        if !parts.is_done() {
            return Err(ModelError::error("the block of inputs holds more than the input signals"));
        }
        self.inputs_in_order = true;
        Ok(())
    }

    fn get_i32(&mut self, var: Self::Var, _i: usize) -> ModelResult<i32> {
        match var {
            ControllerVar::Layout => Ok(self.layout),
            ControllerVar::Allocation => Ok(self.allocation),
            ControllerVar::Own(own) => self.settings.get_i32(own),
            other => Err(ModelError::error(format!("{other:?} is not an Int32 variable"))),
        }
    }

    fn set_i32(&mut self, var: Self::Var, _i: usize, value: i32) -> ModelResult<()> {
        match var {
            ControllerVar::Layout => self.layout = value,
            ControllerVar::Allocation => self.allocation = value,
            ControllerVar::Own(own) => self.settings.set_i32(own, value)?,
            other => return Err(ModelError::error(format!("{other:?} is not an Int32 variable"))),
        }
        self.refresh();
        Ok(())
    }

    fn get_bool(&mut self, var: Self::Var, _i: usize) -> ModelResult<bool> {
        match var {
            ControllerVar::ComputationDelay => Ok(self.computation_delay),
            ControllerVar::Saturated => Ok(self.sampled.output().saturated()),
            ControllerVar::Own(own) => self.settings.get_bool(own),
            other => Err(ModelError::error(format!("{other:?} is not a Boolean variable"))),
        }
    }

    fn set_bool(&mut self, var: Self::Var, _i: usize, value: bool) -> ModelResult<()> {
        match var {
            // Takes effect when initialisation restarts the grid.
            ControllerVar::ComputationDelay => self.computation_delay = value,
            ControllerVar::Own(own) => {
                self.settings.set_bool(own, value)?;
                self.refresh();
            }
            other => return Err(ModelError::error(format!("{other:?} cannot be set as Boolean"))),
        }
        Ok(())
    }

    fn get_string(&mut self, var: Self::Var, _i: usize) -> ModelResult<String> {
        match var {
            ControllerVar::Own(own) => self.settings.get_string(own),
            other => Err(ModelError::error(format!("{other:?} is not a String variable"))),
        }
    }

    fn set_string(&mut self, var: Self::Var, _i: usize, value: &str) -> ModelResult<()> {
        match var {
            ControllerVar::Own(own) => self.settings.set_string(own, value)?,
            other => return Err(ModelError::error(format!("{other:?} is not a String variable"))),
        }
        self.refresh();
        Ok(())
    }

    fn enter_initialization(&mut self, start_time: f64, _stop_time: Option<f64>) -> ModelResult<()> {
        self.start_time = start_time;
        let clock = SampleClock { start: start_time, period: self.sampled.clock().period };
        self.sampled.restart(clock, self.computation_delay);
        Ok(())
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        let law = self.law()?;
        let clock = SampleClock { start: self.start_time, period: *self.settings.sample_period_mut() };
        self.sampled.set_controller(law);
        self.sampled.restart(clock, self.computation_delay);
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> ModelResult<()> {
        let samples = self.sampled.samples_in(h);
        if samples > MAX_SAMPLES_PER_STEP {
            return Err(too_many_samples(h, self.sampled.clock().period, samples));
        }
        self.sampled.step(h);
        Ok(())
    }
}
