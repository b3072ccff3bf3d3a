//! A closure-driven unit for testing the algorithms without FMUs. Variables are Float64
//! scalars with value references 0..n; `on_step` advances the values, `on_get` may compute
//! outputs from inputs (direct feedthrough). Every call is logged.

use std::sync::{Arc, Mutex};

use quadfmi_fmi_import::description::{
    Causality, CoSimulation, DefaultExperiment, FmiVersion, ModelDescription, VarType, Variability, Variable,
};
use quadfmi_fmi_import::{Result, Slave, StepOutcome};

pub type StepFn = Box<dyn FnMut(f64, f64, &mut [f64]) -> Result<()> + Send>;
pub type GetFn = Box<dyn FnMut(&mut [f64]) + Send>;

pub struct MockSlave {
    name: String,
    md: ModelDescription,
    values: Vec<f64>,
    on_step: StepFn,
    on_get: GetFn,
    pub calls: Arc<Mutex<Vec<String>>>,
    log_calls: bool,
    ends_run_at: Option<f64>,
}

/// One variable of a mock: name, causality and, for outputs, the inputs it depends on directly.
pub struct Var<'a> {
    pub name: &'a str,
    pub causality: Causality,
    pub depends_on: &'a [&'a str],
    pub start: f64,
}

pub fn input(name: &str) -> Var<'_> {
    Var { name, causality: Causality::Input, depends_on: &[], start: 0.0 }
}

pub fn output<'a>(name: &'a str, depends_on: &'a [&'a str]) -> Var<'a> {
    Var { name, causality: Causality::Output, depends_on, start: 0.0 }
}

impl MockSlave {
    pub fn new(name: &str, vars: &[Var<'_>], on_step: StepFn, on_get: GetFn) -> MockSlave {
        let variables: Vec<Variable> = vars
            .iter()
            .enumerate()
            .map(|(i, v)| {
                Variable::new(v.name, i as u32, VarType::Float64, v.causality, Variability::Continuous)
                    .with_start([v.start.to_string()])
            })
            .collect();
        let outputs = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, v)| {
                (
                    i,
                    Some(
                        v.depends_on
                            .iter()
                            .map(|d| vars.iter().position(|x| x.name == *d).expect("dependency"))
                            .collect(),
                    ),
                )
            })
            .collect();
        let md = ModelDescription {
            fmi_version: FmiVersion::Fmi3,
            model_name: name.to_string(),
            token: String::new(),
            description: None,
            generation_tool: None,
            co_simulation: Some(CoSimulation { can_handle_variable_step_size: true, ..CoSimulation::default() }),
            default_experiment: DefaultExperiment::default(),
            log_categories: Vec::new(),
            variables,
            outputs,
            index: Default::default(),
        };
        let values = vars.iter().map(|v| v.start).collect();
        MockSlave {
            name: name.to_string(),
            md,
            values,
            on_step,
            on_get,
            calls: Arc::new(Mutex::new(Vec::new())),
            log_calls: true,
            ends_run_at: None,
        }
    }

    /// The same mock without its call log (which allocates on every call).
    pub fn without_call_log(mut self) -> MockSlave {
        self.log_calls = false;
        self
    }

    /// The same mock under another instance name.
    pub fn renamed(mut self, name: &str) -> MockSlave {
        self.name = name.to_string();
        self
    }

    /// The same mock asking to end the run (FMI terminateSimulation) with the step that
    /// reaches `t`.
    pub fn ending_the_run_at(mut self, t: f64) -> MockSlave {
        self.ends_run_at = Some(t);
        self
    }

    /// The same mock declaring `canBeInstantiatedOnlyOncePerProcess`.
    pub fn only_once_per_process(mut self) -> MockSlave {
        if let Some(cs) = self.md.co_simulation.as_mut() {
            cs.only_one_instance_per_process = true;
        }
        self
    }

    fn log(&self, s: impl FnOnce() -> String) {
        if self.log_calls {
            self.calls.lock().expect("lock").push(s());
        }
    }
}

impl MockSlave {
    fn names(&self, vrs: &[u32]) -> String {
        vrs.iter().map(|v| self.md.variables[*v as usize].name.as_str()).collect::<Vec<_>>().join(",")
    }
}

impl Slave for MockSlave {
    fn name(&self) -> &str {
        &self.name
    }
    fn description(&self) -> &ModelDescription {
        &self.md
    }
    fn enter_initialization(&mut self, _: f64, _: Option<f64>, _: Option<f64>) -> Result<()> {
        self.log(|| "enter".into());
        Ok(())
    }
    fn exit_initialization(&mut self) -> Result<()> {
        self.log(|| "exit".into());
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome> {
        self.log(|| format!("step {t}"));
        (self.on_step)(t, h, &mut self.values)?;
        match self.ends_run_at {
            Some(end) if t + h >= end - 1e-12 => Ok(StepOutcome::Terminated { reached: t + h }),
            _ => Ok(StepOutcome::Complete),
        }
    }
    fn terminate(&mut self) -> Result<()> {
        Ok(())
    }
    fn get_f64(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        (self.on_get)(&mut self.values);
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.values[*vr as usize];
        }
        self.log(|| format!("get {}", self.names(vrs)));
        Ok(())
    }
    fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        for (vr, v) in vrs.iter().zip(values) {
            self.values[*vr as usize] = *v;
        }
        self.log(|| format!("set {}", self.names(vrs)));
        Ok(())
    }
}

/// A sampled loop of two mocks: a plant (input `u`, output `y` starting at 1, no feedthrough),
/// stepped by `plant_step(h, u, y)` → the next y, every base step, and a controller (input
/// `x`, feedthrough output `u = law(x)`) every `ctrl_steps` base steps. `ctrl.u` feeds
/// `plant.u`, and `plant.y` feeds `ctrl.x` unless `open`. The caller records and builds.
pub fn sampled_loop(
    timing: quadfmi_master::Timing,
    algorithm: quadfmi_master::Algorithm,
    ctrl_steps: f64,
    plant_step: fn(f64, f64, f64) -> f64,
    law: fn(f64) -> f64,
    open: bool,
) -> quadfmi_master::ExecutionBuilder {
    let plant_vars = [input("u"), Var { name: "y", causality: Causality::Output, depends_on: &[], start: 1.0 }];
    let plant = MockSlave::new(
        "plant",
        &plant_vars,
        Box::new(move |_t, h, v| {
            v[1] = plant_step(h, v[0], v[1]);
            Ok(())
        }),
        Box::new(|_| {}),
    )
    .without_call_log();
    let ctrl = MockSlave::new(
        "ctrl",
        &[input("x"), output("u", &["x"])],
        Box::new(|_, _, _| Ok(())),
        Box::new(move |v| v[1] = law(v[0])),
    )
    .without_call_log();
    let h = timing.base_step;
    let mut b = quadfmi_master::ExecutionBuilder::new(timing, algorithm).expect("builder");
    b.add_slave(Box::new(plant), h).expect("plant");
    b.add_slave(Box::new(ctrl), ctrl_steps * h).expect("ctrl");
    if !open {
        b.connect("plant.y", "ctrl.x").expect("connect");
    }
    b.connect("ctrl.u", "plant.u").expect("connect");
    b
}
