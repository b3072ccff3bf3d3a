//! Reading and writing variables of a paused run (see [`Execution::advance_to`]), for callers
//! that close a loop themselves: a variable is resolved once into a [`VariableRef`], then read
//! or written by value references without looking its name up again.
//!
//! Any variable can be read. Only what the master does not write itself can be written:
//! inputs that no connection feeds and tunable parameters. A connected input would be
//! overwritten at the unit's next exchange, or kept against its source's value.

use super::run::Execution;
use quadfmi_fmi_import::description::{Causality, VarType, Variability};
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::variables::{self, Value};

/// A variable (or some elements of one) of a unit of an [`Execution`].
#[derive(Debug, Clone)]
pub struct VariableRef {
    path: String,
    unit: usize,
    ty: VarType,
    /// The value references to read, one per variable involved, in order.
    vrs: Vec<u32>,
    /// How many values the reads of `vrs` return together.
    values: usize,
    /// Where each element lies in those values, if not simply all of them in order.
    picks: Option<Vec<usize>>,
    /// Why the variable cannot be written, if it cannot.
    read_only: Option<String>,
    /// The sizes of its dimensions (empty for a scalar), from its elements' indices.
    shape: Vec<usize>,
}

impl VariableRef {
    /// The number of elements.
    pub fn len(&self) -> usize {
        self.picks.as_ref().map_or(self.values, Vec::len)
    }

    /// Whether the reference has no element (never: a variable has at least one).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The value type.
    pub fn ty(&self) -> VarType {
        self.ty
    }

    /// The sizes of its dimensions, as the indices of its last element give them (`[3]` for
    /// `x[1]`..`x[3]`, `[3, 3]` for a matrix); empty for a scalar or a single element.
    pub fn shape(&self) -> &[usize] {
        &self.shape
    }

    /// Whether it can be written between steps.
    pub fn is_writable(&self) -> bool {
        self.read_only.is_none()
    }
}

fn usage(message: String) -> Error {
    Error::new(ErrorKind::Usage, message)
}

impl Execution {
    /// Resolves `instance.variable` (a scalar, a whole vector or matrix, or one element).
    pub fn variable(&self, path: &str) -> Result<VariableRef> {
        let (inst, name) =
            path.split_once('.').ok_or_else(|| usage(format!("'{path}' must be written instance.variable")))?;
        let unit = self
            .units
            .iter()
            .position(|u| u.slave.name() == inst)
            .ok_or_else(|| usage(format!("unknown instance '{inst}' in '{path}'")))?;
        let md = self.units[unit].slave.description();
        let elements = variables::resolve(md, name).map_err(|m| usage(format!("{m} in instance '{inst}'")))?;
        let ty = md.variables[elements[0].var].ty;
        if let VarType::Unsupported(t) = ty {
            return Err(usage(format!("'{path}' is of type {t}, which the master does not exchange")));
        }
        let (mut vrs, mut firsts, mut values) = (Vec::new(), Vec::new(), 0usize);
        let mut picks = Vec::with_capacity(elements.len());
        let mut read_only = None;
        for e in &elements {
            let var = &md.variables[e.var];
            if firsts.last().is_none_or(|&(v, _)| v != e.var) {
                firsts.push((e.var, values));
                vrs.push(var.vr);
                values += md.element_count(e.var)?;
            }
            picks.push(firsts.last().map_or(0, |&(_, at)| at) + e.element);
            if read_only.is_some() {
                continue;
            }
            let connected = self.connected.contains(&(unit, e.var, e.element));
            read_only = match (var.causality, var.variability) {
                (Causality::Input, _) if connected => {
                    Some(format!("input '{}' of instance '{inst}' is fed by a connection", e.name))
                }
                (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => None,
                (c, v) => Some(format!(
                    "'{inst}.{}' is a {} {} variable; only unconnected inputs and tunable parameters can be \
                     written between steps",
                    e.name,
                    v.as_str(),
                    c.as_str()
                )),
            };
        }
        let shape = match elements.as_slice() {
            [_] => Vec::new(),
            [.., last] => shape_of(&last.name)
                .filter(|s| s.iter().product::<usize>() == elements.len())
                .unwrap_or_else(|| vec![elements.len()]),
            [] => Vec::new(),
        };
        let all_in_order = picks.iter().enumerate().all(|(i, &p)| i == p) && picks.len() == values;
        Ok(VariableRef {
            path: path.to_string(),
            unit,
            ty,
            vrs,
            values,
            picks: if all_in_order { None } else { Some(picks) },
            read_only,
            shape,
        })
    }

    /// Reads a Float64 variable into `out` (one value per element).
    pub fn get_f64(&mut self, v: &VariableRef, out: &mut [f64]) -> Result<()> {
        self.check(v, VarType::Float64, out.len())?;
        let slave = self.units[v.unit].slave.as_mut();
        let at = |e: Error| e.with_instance(slave_name(v)).in_call("get");
        match &v.picks {
            None => slave.get_f64(&v.vrs, out).map_err(at),
            Some(picks) => {
                let mut all = vec![0.0; v.values];
                slave.get_f64(&v.vrs, &mut all).map_err(at)?;
                for (o, &p) in out.iter_mut().zip(picks) {
                    *o = all[p];
                }
                Ok(())
            }
        }
    }

    /// Writes a Float64 variable (one value per element).
    pub fn set_f64(&mut self, v: &VariableRef, values: &[f64]) -> Result<()> {
        self.check(v, VarType::Float64, values.len())?;
        self.writable(v)?;
        let slave = self.units[v.unit].slave.as_mut();
        match &v.picks {
            None => slave.set_f64(&v.vrs, values),
            Some(picks) => {
                // Part of an array: the other elements keep their values.
                let mut all = vec![0.0; v.values];
                slave.get_f64(&v.vrs, &mut all)?;
                for (&x, &p) in values.iter().zip(picks) {
                    all[p] = x;
                }
                slave.set_f64(&v.vrs, &all)
            }
        }
        .map_err(|e| e.with_instance(slave_name(v)))
    }

    /// Reads a variable of any exchanged type.
    pub fn get(&mut self, v: &VariableRef) -> Result<Vec<Value>> {
        let slave = self.units[v.unit].slave.as_mut();
        let mut all: Vec<Value> = match v.ty {
            VarType::Float64 => {
                let mut x = vec![0.0; v.values];
                slave.get_f64(&v.vrs, &mut x)?;
                x.into_iter().map(Value::Float).collect()
            }
            VarType::Int32 => {
                let mut x = vec![0; v.values];
                slave.get_i32(&v.vrs, &mut x)?;
                x.into_iter().map(|i| Value::Int(i.into())).collect()
            }
            VarType::Boolean => {
                let mut x = vec![false; v.values];
                slave.get_bool(&v.vrs, &mut x)?;
                x.into_iter().map(Value::Bool).collect()
            }
            VarType::String => {
                let mut x = vec![String::new(); v.values];
                slave.get_string(&v.vrs, &mut x)?;
                x.into_iter().map(Value::Str).collect()
            }
            VarType::Unsupported(_) => Vec::new(),
        };
        Ok(match &v.picks {
            None => all,
            Some(picks) => picks.iter().map(|&p| std::mem::replace(&mut all[p], Value::Bool(false))).collect(),
        })
    }

    /// Writes a variable of any exchanged type (one value per element).
    pub fn set(&mut self, v: &VariableRef, values: &[Value]) -> Result<()> {
        if values.len() != v.len() {
            return Err(usage(format!("'{}' has {} elements but {} values are given", v.path, v.len(), values.len())));
        }
        if let Some(why) = values.iter().find_map(|x| x.misfit(v.ty)) {
            return Err(usage(format!("type mismatch: '{}' is {} but {why}", v.path, v.ty)));
        }
        if v.ty == VarType::Float64 {
            let x: Vec<f64> = values.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect();
            return self.set_f64(v, &x);
        }
        self.writable(v)?;
        if v.picks.is_some() {
            return Err(usage(format!("'{}': only whole variables of type {} can be written", v.path, v.ty)));
        }
        let slave = self.units[v.unit].slave.as_mut();
        match v.ty {
            VarType::Int32 => {
                let x: Vec<i32> = values.iter().map(|x| x.as_i32().unwrap_or(0)).collect();
                slave.set_i32(&v.vrs, &x)
            }
            VarType::Boolean => {
                let x: Vec<bool> = values.iter().map(|x| matches!(x, Value::Bool(true))).collect();
                slave.set_bool(&v.vrs, &x)
            }
            _ => {
                let x: Vec<String> =
                    values.iter().map(|x| if let Value::Str(s) = x { s.clone() } else { String::new() }).collect();
                slave.set_string(&v.vrs, &x)
            }
        }
        .map_err(|e| e.with_instance(slave_name(v)))
    }

    fn check(&self, v: &VariableRef, ty: VarType, len: usize) -> Result<()> {
        if v.ty != ty {
            return Err(usage(format!("'{}' is {}, not {ty}", v.path, v.ty)));
        }
        if len != v.len() {
            return Err(usage(format!("'{}' has {} elements but {len} values are given", v.path, v.len())));
        }
        if v.unit >= self.units.len() {
            return Err(usage(format!("'{}' belongs to another run", v.path)));
        }
        Ok(())
    }

    fn writable(&self, v: &VariableRef) -> Result<()> {
        match &v.read_only {
            None => Ok(()),
            Some(why) => Err(usage(format!("cannot write '{}': {why}", v.path))),
        }
    }
}

/// The indices of an element name such as `R[3,3]`, which for the last element are the sizes.
fn shape_of(name: &str) -> Option<Vec<usize>> {
    let open = name.rfind('[')?;
    let inner = name[open + 1..].strip_suffix(']')?;
    inner.split(',').map(|i| i.trim().parse().ok()).collect()
}

fn slave_name(v: &VariableRef) -> &str {
    v.path.split_once('.').map_or(v.path.as_str(), |(inst, _)| inst)
}
