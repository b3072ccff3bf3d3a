//! The value types the importer gets and sets ([`Scalar`]): how each reads and writes a model
//! element, a whole call's list or a block, and the checks a value passes before any value of
//! a set call is applied.

use crate::block::{copy_values, BlockLayout};
use crate::model::{Elements, Model, ModelError, ModelResult};
use crate::resolved::Run;
use crate::variable::{VarType, Variable};

/// Reusable buffers of previous values, one per type.
#[derive(Default)]
pub struct Previous {
    f64: Vec<f64>,
    i32: Vec<i32>,
    bool: Vec<bool>,
    string: Vec<String>,
}

/// A value type the importer can get and set.
pub trait Scalar: Sized + Clone + std::fmt::Debug {
    /// The table type it belongs to.
    const TYPE: VarType;
    /// Reads one element from the model.
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self>;
    /// Writes one element to the model.
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()>;
    /// Reads the elements of a whole get call, element by element.
    fn get_list<M: Model>(model: &mut M, list: &[Elements<M::Var>], out: &mut [Self]) -> ModelResult<()> {
        let mut slots = out.iter_mut();
        for e in list {
            for (element, slot) in (e.first..e.first + e.len).zip(slots.by_ref()) {
                *slot = Self::get(model, e.var, element)?;
            }
        }
        Ok(())
    }
    /// Writes the elements of a whole set call of inputs, element by element.
    fn set_list<M: Model>(model: &mut M, list: &[Elements<M::Var>], values: &[Self]) -> ModelResult<()> {
        let mut values = values.iter();
        for e in list {
            for (element, value) in (e.first..e.first + e.len).zip(values.by_ref()) {
                Self::set(model, e.var, element, value.clone())?;
            }
        }
        Ok(())
    }
    /// The value of `time` (only Float64 has one).
    fn from_time(_time: f64) -> Option<Self> {
        None
    }
    /// Reads `runs` of the model's block of outputs of this type into `out`; false if the model
    /// keeps no such block (see [`Model::f64_outputs`]).
    fn read_block<M: Model>(
        _model: &mut M,
        _layout: &BlockLayout<M::Var>,
        _runs: &[Run],
        _out: &mut [Self],
    ) -> ModelResult<bool> {
        Ok(false)
    }
    /// Writes `values` into `runs` of the model's block of inputs of this type; false if the
    /// model lends no such block (see [`Model::f64_inputs`]).
    fn write_block<M: Model>(
        _model: &mut M,
        _layout: &BlockLayout<M::Var>,
        _runs: &[Run],
        _values: &[Self],
    ) -> ModelResult<bool> {
        Ok(false)
    }
    /// Whether a value passes every check that does not depend on its variable.
    fn is_plain(&self) -> bool {
        true
    }
    /// Whether all of `values` do (see [`Scalar::is_plain`]).
    fn all_plain(values: &[Self]) -> bool {
        values.iter().all(Self::is_plain)
    }
    /// Checks a value before any value of the call is applied.
    fn check<V>(&self, _var: &Variable<V>) -> Result<(), String> {
        Ok(())
    }
    /// Checks values of one variable: the index of the first refused one and why.
    fn check_all<V>(values: &[Self], var: &Variable<V>) -> Result<(), (usize, String)> {
        for (k, value) in values.iter().enumerate() {
            value.check(var).map_err(|why| (k, why))?;
        }
        Ok(())
    }
    /// The buffer of previous values of this type.
    fn previous(buffers: &mut Previous) -> &mut Vec<Self>;
}

#[inline]
fn check_range<V>(var: &Variable<V>, value: f64) -> Result<(), String> {
    if var.min.is_some_and(|min| value < min) || var.max.is_some_and(|max| value > max) {
        return Err(out_of_range(var, value));
    }
    Ok(())
}

#[cold]
fn out_of_range<V>(var: &Variable<V>, value: f64) -> String {
    format!(
        "'{}' = {value} is outside [{}, {}]",
        var.name,
        var.min.unwrap_or(f64::NEG_INFINITY),
        var.max.unwrap_or(f64::INFINITY)
    )
}

#[cold]
fn short_block(what: &str, len: usize, run: &Run) -> ModelError {
    ModelError::error(format!(
        "the model's block of Float64 {what} has {len} values, fewer than the {} of its variable table",
        run.from + run.len
    ))
}

#[cold]
fn not_finite<V>(var: &Variable<V>, value: f64) -> String {
    format!("'{}' = {value} is not a finite number", var.name)
}

impl Scalar for f64 {
    const TYPE: VarType = VarType::Float64;
    fn previous(buffers: &mut Previous) -> &mut Vec<Self> {
        &mut buffers.f64
    }
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self> {
        model.get_f64(var, index)
    }
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()> {
        model.set_f64(var, index, value)
    }
    fn from_time(time: f64) -> Option<Self> {
        Some(time)
    }
    fn read_block<M: Model>(
        model: &mut M,
        layout: &BlockLayout<M::Var>,
        runs: &[Run],
        out: &mut [Self],
    ) -> ModelResult<bool> {
        let Some(block) = model.f64_outputs(layout)? else {
            return Ok(false);
        };
        let mut at = 0;
        for run in runs {
            let Some(from) = block.get(run.from..run.from + run.len) else {
                return Err(short_block("outputs", block.len(), run));
            };
            copy_values(from, &mut out[at..at + run.len]);
            at += run.len;
        }
        Ok(true)
    }
    fn write_block<M: Model>(
        model: &mut M,
        layout: &BlockLayout<M::Var>,
        runs: &[Run],
        values: &[Self],
    ) -> ModelResult<bool> {
        let Some(block) = model.f64_inputs(layout) else {
            return Ok(false);
        };
        let mut at = 0;
        for run in runs {
            let Some(to) = block.get_mut(run.from..run.from + run.len) else {
                return Err(short_block("inputs", block.len(), run));
            };
            copy_values(&values[at..at + run.len], to);
            at += run.len;
        }
        model.f64_inputs_written(layout)?;
        Ok(true)
    }
    fn is_plain(&self) -> bool {
        self.is_finite()
    }
    fn all_plain(values: &[Self]) -> bool {
        // x * 0 is ±0 for a finite x and NaN otherwise; summed in four independent lanes, the
        // common call (all finite) is checked in one branch-free, vectorised pass.
        let mut lanes = [0.0; 4];
        let chunks = values.chunks_exact(4);
        let tail: f64 = chunks.remainder().iter().map(|v| v * 0.0).sum();
        for chunk in chunks {
            for (lane, v) in lanes.iter_mut().zip(chunk) {
                *lane += v * 0.0;
            }
        }
        lanes.iter().sum::<f64>() + tail == 0.0
    }
    fn check<V>(&self, var: &Variable<V>) -> Result<(), String> {
        if !self.is_finite() {
            return Err(not_finite(var, *self));
        }
        check_range(var, *self)
    }
}

impl Scalar for i32 {
    const TYPE: VarType = VarType::Int32;
    fn previous(buffers: &mut Previous) -> &mut Vec<Self> {
        &mut buffers.i32
    }
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self> {
        model.get_i32(var, index)
    }
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()> {
        model.set_i32(var, index, value)
    }
    fn check<V>(&self, var: &Variable<V>) -> Result<(), String> {
        check_range(var, f64::from(*self))
    }
}

impl Scalar for bool {
    const TYPE: VarType = VarType::Boolean;
    fn previous(buffers: &mut Previous) -> &mut Vec<Self> {
        &mut buffers.bool
    }
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self> {
        model.get_bool(var, index)
    }
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()> {
        model.set_bool(var, index, value)
    }
}

impl Scalar for String {
    const TYPE: VarType = VarType::String;
    fn previous(buffers: &mut Previous) -> &mut Vec<Self> {
        &mut buffers.string
    }
    fn get<M: Model>(model: &mut M, var: M::Var, index: usize) -> ModelResult<Self> {
        model.get_string(var, index)
    }
    fn set<M: Model>(model: &mut M, var: M::Var, index: usize, value: Self) -> ModelResult<()> {
        model.set_string(var, index, &value)
    }
}

#[cfg(test)]
mod tests {
    use super::Scalar;

    #[test]
    fn a_value_that_is_not_finite_is_found_wherever_it_is() {
        for len in 0..11 {
            let values: Vec<f64> = (0..len).map(|i| [1.0, -0.0, -f64::MAX, 1e-310][i % 4]).collect();
            assert!(f64::all_plain(&values), "{values:?}");
            for at in 0..len {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut v = values.clone();
                    v[at] = bad;
                    assert!(!f64::all_plain(&v), "{v:?}");
                }
            }
        }
    }
}
