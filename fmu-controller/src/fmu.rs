//! The [`Model`] of a sampled controller: parameters are collected as set, put into effect
//! whenever they form a valid set, and checked again on leaving initialisation, where the
//! sample grid starts at the experiment's start time. The outputs feed through directly from
//! the inputs at a sample instant, and are held between samples.

use crate::spec::refused;
use crate::{ControllerSpec, ControllerVar};
use fmi_export::{BlockLayout, InstanceContext, Model, ModelError, ModelInfo, ModelResult, Variable};
use nalgebra::{Matrix3, Vector3};
use quadrotor::control::sampled::{check_sample_period, MAX_SAMPLES_PER_STEP};
use quadrotor::control::signals::RotorCommand;
use quadrotor::control::{ControllerInput, InputSignal, SampleClock, Sampled};
use quadrotor::vehicle::Layout;
use serde::{Deserialize, Serialize};

/// A controller FMU instance: the controller's settings `S` and its law on a sample grid.
#[derive(Clone, Debug, Serialize, Deserialize)]
// Every bound the fields need follows from `S: ControllerSpec`.
#[serde(bound(serialize = "", deserialize = ""))]
pub struct SampledControllerFmu<S: ControllerSpec> {
    settings: S,
    /// Kept as set, so that an invalid code waits for initialisation to be refused.
    layout: i32,
    computation_delay: bool,
    start_time: f64,
    sampled: Sampled<S::Law>,
    /// The inputs lent to the layer to write a set call into ([`Model::f64_inputs`]); empty
    /// until filled from the inputs, emptied when an input is set element by element.
    #[serde(skip)]
    input_block: Vec<f64>,
}

impl<S: ControllerSpec> SampledControllerFmu<S> {
    /// The law the current settings describe, or the first invalid parameter.
    fn law(&self) -> ModelResult<S::Law> {
        let layout = Layout::from_code(self.layout)
            .ok_or_else(|| ModelError::invalid_parameter("layout", self.layout, "must be 0 or 1"))?;
        self.settings.law(layout)
    }

    /// Puts a valid parameter set into effect (an invalid one waits for initialisation to be refused).
    fn refresh(&mut self) {
        if let Ok(law) = self.law() {
            self.sampled.set_controller(law);
        }
    }
}

/// Where [`ControllerInput`] keeps one input signal.
enum Place<'a> {
    Vector(&'a mut Vector3<f64>),
    Matrix(&'a mut Matrix3<f64>),
    Scalar(&'a mut f64),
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
        let sampled = Sampled::new(settings.law(layout)?, ControllerInput::default(), clock, false);
        Ok(SampledControllerFmu {
            settings,
            layout: layout.code(),
            computation_delay: false,
            start_time: 0.0,
            sampled,
            input_block: Vec::new(),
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
        let input = self.sampled.input_mut();
        let ControllerInput { x, v, r, omega, reference: f } = input;
        // Every input in table order with its place (a test checks it): the inputs are taken
        // over in one pass, without looking each one up, whose dispatch the processor failed
        // to predict.
        let places: [(InputSignal, Place); 13] = [
            (InputSignal::X, Place::Vector(x)),
            (InputSignal::V, Place::Vector(v)),
            (InputSignal::R, Place::Matrix(r)),
            (InputSignal::Omega, Place::Vector(omega)),
            (InputSignal::Xd, Place::Vector(&mut f.x)),
            (InputSignal::Vd, Place::Vector(&mut f.v)),
            (InputSignal::Ad, Place::Vector(&mut f.a)),
            (InputSignal::Jd, Place::Vector(&mut f.j)),
            (InputSignal::Sd, Place::Vector(&mut f.s)),
            (InputSignal::B1d, Place::Vector(&mut f.b1)),
            (InputSignal::Db1d, Place::Vector(&mut f.db1)),
            (InputSignal::D2b1d, Place::Vector(&mut f.d2b1)),
            (InputSignal::Yawd, Place::Scalar(&mut f.yaw)),
        ];
        let mut parts = layout.parts(&self.input_block);
        for (signal, place) in places {
            let Some((ControllerVar::Input(var), values)) = parts.next() else {
                return Err(ModelError::error(format!("{signal:?} is not the input signal in its place")));
            };
            match (var == signal, place, values) {
                (true, Place::Vector(to), &[x, y, z]) => *to = [x, y, z].into(),
                (true, Place::Matrix(to), values) if values.len() == 9 => *to = Matrix3::from_row_slice(values),
                (true, Place::Scalar(to), &[value]) => *to = value,
                _ => return Err(ModelError::error(format!("{var:?} is not the input signal in its place"))),
            }
        }
        match parts.next() {
            None => Ok(()),
            Some((var, _)) => Err(ModelError::error(format!("{var:?} is not an input signal"))),
        }
    }

    fn get_i32(&mut self, var: Self::Var, _i: usize) -> ModelResult<i32> {
        match var {
            ControllerVar::Layout => Ok(self.layout),
            ControllerVar::Own(own) => self.settings.get_i32(own),
            other => Err(ModelError::error(format!("{other:?} is not an Int32 variable"))),
        }
    }

    fn set_i32(&mut self, var: Self::Var, _i: usize, value: i32) -> ModelResult<()> {
        match var {
            ControllerVar::Layout => self.layout = value,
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
            other => Err(ModelError::error(format!("{other:?} is not a Boolean variable"))),
        }
    }

    fn set_bool(&mut self, var: Self::Var, _i: usize, value: bool) -> ModelResult<()> {
        match var {
            // Takes effect when initialisation restarts the grid.
            ControllerVar::ComputationDelay => self.computation_delay = value,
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
