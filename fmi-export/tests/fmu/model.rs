//! The test model: Dahlquist's equation with an input, dx/dt = -k x + u, advanced with the
//! exact solution for a constant input (or explicit Euler in `substeps` substeps when
//! `exact` is false). It has one variable of every kind the layer handles, keeps its Float64
//! outputs in one block and lends one for its inputs ([`Model::f64_outputs`],
//! [`Model::f64_inputs`]), and has two switches that make `do_step` fail (`max_step`, a
//! Discard) or panic (`panic_after`).

use quadfmi_fmi_export::{
    BlockLayout, Causality, InstanceContext, Model, ModelError, ModelInfo, ModelResult, VarType, Variability, Variable,
};
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Var {
    K,
    X0,
    Gain,
    Substeps,
    Exact,
    Label,
    MaxStep,
    PanicAfter,
    U,
    X,
    Y,
    Mat,
    Tau,
    Steps,
    Hold,
}

pub const TOKEN: &str = "{8c4e810f-3df3-4a00-8276-176fa3c9f000}";

static INFO: ModelInfo = ModelInfo {
    model_name: "Dahlquist",
    model_identifier: "Dahlquist",
    instantiation_token: TOKEN,
    description: "dx/dt = -k x + u <test model & \"quotes\">",
    default_start: 0.0,
    default_stop: 1.0,
    default_step: 0.1,
    fixed_internal_step: None,
    provenance: quadfmi_fmi_export::provenance!(),
};

static VARIABLES: &[Variable<Var>] = &[
    Variable::float64(Var::K, "k", Causality::Parameter).describe("decay rate").unit("1/s").min(0.0),
    Variable::float64(Var::X0, "x0", Causality::Parameter).describe("initial state").unit("m"),
    Variable::float64(Var::Gain, "gain", Causality::Parameter)
        .describe("output gain, tunable")
        .variability(Variability::Tunable),
    Variable::of_type(Var::Substeps, "substeps", VarType::Int32, Causality::Parameter)
        .describe("Euler substeps per step")
        .range(1.0, 1000.0),
    Variable::of_type(Var::Exact, "exact", VarType::Boolean, Causality::Parameter)
        .describe("exact solution instead of Euler"),
    Variable::of_type(Var::Label, "label", VarType::String, Causality::Parameter).describe("free text"),
    Variable::float64(Var::MaxStep, "max_step", Causality::Parameter).describe("longer steps are discarded").unit("s"),
    Variable::float64(Var::PanicAfter, "panic_after", Causality::Parameter)
        .describe("do_step panics past this time")
        .unit("s"),
    Variable::float64(Var::U, "u", Causality::Input).describe("forcing").unit("m/s"),
    Variable::float64(Var::X, "x", Causality::Output).describe("state").unit("m").display("ft"),
    Variable::float64(Var::Y, "y", Causality::Output).describe("(x, gain x, x + u)").shape(&[3]).depends_on(&[Var::U]),
    Variable::float64(Var::Mat, "mat", Causality::Output)
        .describe("((x, k), (u, gain)), row-major")
        .shape(&[2, 2])
        .depends_on(&[Var::U]),
    Variable::float64(Var::Tau, "tau", Causality::CalculatedParameter).describe("time constant 1/k").unit("s"),
    Variable::of_type(Var::Steps, "steps", VarType::Int32, Causality::Output).describe("steps taken"),
    Variable::float64(Var::Hold, "hold", Causality::Input)
        .describe("held as set, outside the dynamics (an array input)")
        .shape(&[2]),
];

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Dahlquist {
    k: f64,
    x0: f64,
    gain: f64,
    substeps: i32,
    exact: bool,
    label: String,
    max_step: f64,
    panic_after: f64,
    u: f64,
    x: f64,
    steps: i32,
    hold: [f64; 2],
    /// The block of Float64 outputs, refreshed when read.
    outputs: Vec<f64>,
    /// The block of Float64 inputs lent to the layer.
    inputs: Vec<f64>,
}

impl Dahlquist {
    /// The solution over one step with constant input.
    pub fn exact_step(k: f64, x: f64, u: f64, h: f64) -> f64 {
        let e = (-k * h).exp();
        x * e + u / k * (1.0 - e)
    }
}

impl Model for Dahlquist {
    type Var = Var;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable<Var>] {
        VARIABLES
    }

    fn new(ctx: &InstanceContext) -> ModelResult<Self> {
        // The label shows the resource folder the layer parsed, so tests can see it.
        let label = match &ctx.resource_dir {
            Some(dir) => dir.display().to_string(),
            None => "a 100% <label>".to_string(),
        };
        Ok(Dahlquist {
            k: 1.0,
            x0: 1.0,
            gain: 2.0,
            substeps: 1,
            exact: true,
            label,
            max_step: 1e300,
            panic_after: 1e300,
            u: 0.0,
            x: 1.0,
            steps: 0,
            hold: [0.5, -0.5],
            outputs: Vec::new(),
            inputs: Vec::new(),
        })
    }

    fn get_f64(&mut self, var: Var, index: usize) -> ModelResult<f64> {
        Ok(match var {
            Var::K => self.k,
            Var::X0 => self.x0,
            Var::Gain => self.gain,
            Var::MaxStep => self.max_step,
            Var::PanicAfter => self.panic_after,
            Var::U => self.u,
            Var::X => self.x,
            Var::Y => [self.x, self.gain * self.x, self.x + self.u][index],
            Var::Mat => [self.x, self.k, self.u, self.gain][index],
            Var::Tau => 1.0 / self.k,
            Var::Hold => self.hold[index],
            other => return Err(ModelError::error(format!("{other:?} is not Float64"))),
        })
    }

    fn f64_outputs(&mut self, layout: &BlockLayout<Var>) -> ModelResult<Option<&[f64]>> {
        let mut block = std::mem::take(&mut self.outputs);
        for (var, values) in layout.parts_mut(layout.sized(&mut block)) {
            for (i, value) in values.iter_mut().enumerate() {
                *value = self.get_f64(var, i)?;
            }
        }
        self.outputs = block;
        Ok(Some(&self.outputs))
    }

    fn f64_inputs(&mut self, layout: &BlockLayout<Var>) -> Option<&mut [f64]> {
        let mut block = std::mem::take(&mut self.inputs);
        for (var, values) in layout.parts_mut(layout.sized(&mut block)) {
            for (i, value) in values.iter_mut().enumerate() {
                *value = self.get_f64(var, i).ok()?;
            }
        }
        self.inputs = block;
        Some(&mut self.inputs)
    }

    fn f64_inputs_written(&mut self, layout: &BlockLayout<Var>) -> ModelResult<()> {
        let block = std::mem::take(&mut self.inputs);
        for (var, values) in layout.parts(&block) {
            for (i, &value) in values.iter().enumerate() {
                self.set_f64(var, i, value)?;
            }
        }
        self.inputs = block;
        Ok(())
    }

    fn set_f64(&mut self, var: Var, index: usize, value: f64) -> ModelResult<()> {
        match var {
            Var::K if value == 0.0 => return Err(ModelError::invalid_parameter("k", value, "must be > 0")),
            Var::K => self.k = value,
            Var::X0 => {
                self.x0 = value;
                self.x = value;
            }
            Var::Gain => self.gain = value,
            Var::MaxStep => self.max_step = value,
            Var::PanicAfter => self.panic_after = value,
            Var::U => self.u = value,
            Var::Hold => self.hold[index] = value,
            other => return Err(ModelError::error(format!("{other:?} cannot be set"))),
        }
        Ok(())
    }

    fn get_i32(&mut self, var: Var, _index: usize) -> ModelResult<i32> {
        match var {
            Var::Substeps => Ok(self.substeps),
            Var::Steps => Ok(self.steps),
            other => Err(ModelError::error(format!("{other:?} is not Int32"))),
        }
    }

    fn set_i32(&mut self, var: Var, _index: usize, value: i32) -> ModelResult<()> {
        match var {
            Var::Substeps => self.substeps = value,
            other => return Err(ModelError::error(format!("{other:?} cannot be set"))),
        }
        Ok(())
    }

    fn get_bool(&mut self, var: Var, _index: usize) -> ModelResult<bool> {
        match var {
            Var::Exact => Ok(self.exact),
            other => Err(ModelError::error(format!("{other:?} is not Boolean"))),
        }
    }

    fn set_bool(&mut self, var: Var, _index: usize, value: bool) -> ModelResult<()> {
        match var {
            Var::Exact => self.exact = value,
            other => return Err(ModelError::error(format!("{other:?} cannot be set"))),
        }
        Ok(())
    }

    fn get_string(&mut self, var: Var, _index: usize) -> ModelResult<String> {
        match var {
            Var::Label => Ok(self.label.clone()),
            other => Err(ModelError::error(format!("{other:?} is not a String"))),
        }
    }

    fn set_string(&mut self, var: Var, _index: usize, value: &str) -> ModelResult<()> {
        match var {
            Var::Label => self.label = value.to_string(),
            other => return Err(ModelError::error(format!("{other:?} cannot be set"))),
        }
        Ok(())
    }

    fn enter_initialization(&mut self, _start: f64, _stop: Option<f64>) -> ModelResult<()> {
        Ok(())
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        if self.k.is_nan() || self.k <= 0.0 {
            return Err(ModelError::invalid_parameter("k", self.k, "must be > 0"));
        }
        self.x = self.x0;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        if t + h > self.panic_after {
            panic!("deliberate panic at t = {t} (100% on purpose)");
        }
        if h > self.max_step {
            return Err(ModelError::discard(format!("h = {h} > max_step = {}", self.max_step)));
        }
        if self.exact {
            self.x = Self::exact_step(self.k, self.x, self.u, h);
        } else {
            let dt = h / f64::from(self.substeps);
            for _ in 0..self.substeps {
                self.x += dt * (-self.k * self.x + self.u);
            }
        }
        self.steps += 1;
        Ok(())
    }
}
