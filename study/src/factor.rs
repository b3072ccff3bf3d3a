//! Factors: what a study varies. A factor has levels (grid values, or a distribution to draw
//! from) and a target: one variable of the system, several variables scaled together (a
//! model error that multiplies a mass and an inertia), or the system file itself.

use quadfmi_fmi_import::description::{Causality, VarType, Variability};
use quadfmi_fmi_import::variables::{resolve, Value};
use quadfmi_system::System;

use crate::distribution::Distribution;

/// The values a factor takes.
#[derive(Clone, Debug, PartialEq)]
pub enum Levels {
    /// Every value, crossed with the other grid factors.
    Grid(Vec<Value>),
    /// One draw per sample.
    Random(Distribution),
}

/// What a factor's value is given to.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// The start value of `instance.variable` (one element).
    Variable(String),
    /// Each variable set to the factor's value times its base values (one per element).
    Scaled(Vec<(String, Vec<f64>)>),
    /// The value is the system file to run (the study's `system` list).
    System,
}

/// One factor of a study.
#[derive(Clone, Debug, PartialEq)]
pub struct Factor {
    /// Its column in the results: the variable, or the name given in the study file.
    pub name: String,
    /// Its values.
    pub levels: Levels,
    /// What it sets.
    pub target: Target,
    /// Its line in the study file.
    pub line: usize,
}

impl Factor {
    /// The start values that `value` of this factor makes.
    pub fn starts(&self, value: &Value) -> Vec<(String, Vec<Value>)> {
        match &self.target {
            Target::Variable(path) => vec![(path.clone(), vec![value.clone()])],
            Target::Scaled(bases) => {
                let k = value.as_f64().unwrap_or(f64::NAN);
                bases
                    .iter()
                    .map(|(path, base)| (path.clone(), base.iter().map(|b| Value::Float(b * k)).collect()))
                    .collect()
            }
            Target::System => Vec::new(),
        }
    }

    /// Why this factor cannot be applied to `system`, if it cannot.
    pub fn check_against(&self, system: &System) -> Result<(), String> {
        match &self.target {
            Target::System => Ok(()),
            Target::Variable(path) => {
                let ty = settable(system, path, Some(1))?;
                let sample = match &self.levels {
                    Levels::Grid(values) => values.clone(),
                    Levels::Random(Distribution::Integers { low, .. }) => vec![Value::Int(*low)],
                    Levels::Random(_) => vec![Value::Float(0.5)],
                };
                for v in &sample {
                    if let Some(why) = v.misfit(ty) {
                        return Err(format!("'{path}' is {ty} but {why}"));
                    }
                }
                Ok(())
            }
            Target::Scaled(bases) => {
                if let Levels::Grid(values) = &self.levels {
                    if let Some(v) = values.iter().find(|v| v.as_f64().is_none()) {
                        return Err(format!("a scaling factor takes numbers, not {}", v.brief()));
                    }
                }
                for (path, base) in bases {
                    let ty = settable(system, path, Some(base.len()))?;
                    if ty != VarType::Float64 {
                        return Err(format!("'{path}' is {ty}; only Float64 variables can be scaled"));
                    }
                }
                Ok(())
            }
        }
    }
}

/// The type of `instance.variable` in `system` if a study may set it (a parameter or an
/// input, of `elements` elements when given).
pub fn settable(system: &System, path: &str, elements: Option<usize>) -> Result<VarType, String> {
    let (md, found) = lookup(system, path)?;
    if let Some(n) = elements {
        if found.len() != n {
            let hint = if n == 1 { format!(" (name one element, such as '{}')", found[0].name) } else { String::new() };
            return Err(format!("'{path}' has {} elements but {n} value{} given{hint}", found.len(), plural(n)));
        }
    }
    let var = &md.variables[found[0].var];
    if matches!(var.causality, Causality::Output | Causality::Independent | Causality::CalculatedParameter)
        || var.variability == Variability::Constant
    {
        return Err(format!(
            "'{path}' is a {} {}: a factor sets a value, so it must be a parameter or an input",
            var.variability.as_str(),
            var.causality.as_str()
        ));
    }
    Ok(var.ty)
}

/// The description of the instance of `path` and the elements `path` names.
pub fn lookup<'a>(
    system: &'a System,
    path: &str,
) -> Result<
    (&'a quadfmi_fmi_import::description::ModelDescription, Vec<quadfmi_fmi_import::variables::ElementRef>),
    String,
> {
    let (instance, variable) = path.split_once('.').ok_or_else(|| format!("'{path}' is not instance.variable"))?;
    let fmu = system.fmus().get(instance).ok_or_else(|| {
        let names: Vec<&str> = system.fmus().keys().map(String::as_str).collect();
        format!("unknown instance '{instance}' in '{path}' (the system has {})", names.join(", "))
    })?;
    let md = fmu.description();
    let found = resolve(md, variable).map_err(|m| format!("{m} in instance '{instance}'"))?;
    Ok((md, found))
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}
