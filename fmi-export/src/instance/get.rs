//! The get path: every element behind a list of value references, read from the model's block
//! of outputs where it keeps one, element by element otherwise.

use std::ffi::CString;

use super::lookup::{list_failed, span_of};
use super::{Instance, Scalar};
use crate::failure::{CallResult, Failure};
use crate::model::{Elements, Model};
use crate::resolved::Span;
use crate::value_refs::element_name;

impl<M: Model> Instance<M> {
    /// Reads every element behind `vrs`, handing each to `put(position, value)`; returns the
    /// number of elements. Allocates nothing.
    pub fn get_each<T: Scalar>(&mut self, vrs: &[u32], mut put: impl FnMut(usize, T)) -> CallResult<usize> {
        let variables = M::variables();
        let mut position = 0;
        for &vr in vrs {
            match self.span(vr, T::TYPE)? {
                Span::Time => {
                    let time =
                        T::from_time(self.core.time).ok_or_else(|| Failure::error("time is a Float64 variable"))?;
                    put(position, time);
                    position += 1;
                }
                Span::Elements { var, first, count } => {
                    let variable = &variables[var];
                    for element in first..first + count {
                        let value = T::get(&mut self.core.model, variable.id, element).map_err(|e| {
                            Failure::error(format!("reading '{}': {e}", element_name(variable, element)))
                        })?;
                        put(position, value);
                        position += 1;
                    }
                }
            }
        }
        Ok(position)
    }

    /// Reads every element behind `vrs` into `out`, which must hold exactly that many (FMI 3.0
    /// `nValues`); outputs alone are copied from the model's block. Allocates nothing once the same
    /// references have been read before.
    pub fn get_into<T: Scalar>(&mut self, vrs: &[u32], out: &mut [T]) -> CallResult<()> {
        let (refs, version) = (&self.refs, self.version);
        let span = |vr| span_of::<M>(refs, version, vr, T::TYPE);
        let (settable_in, offsets) = (&self.settable_in, self.outputs.offsets());
        let get = self
            .last_gets
            .find_or(vrs, T::TYPE, |list| list.resolve(vrs, T::TYPE, span, M::variables(), settable_in, offsets))?;
        let count = get.count();
        if count != out.len() {
            return Err(Failure::error(format!(
                "nValues = {}, but the value references have {count} elements",
                out.len()
            )));
        }
        let model = &mut self.core.model;
        if let Some(runs) = get.runs() {
            let read = T::read_block(model, &self.outputs, runs, out);
            if read.map_err(|e| list_failed::<M>("reading", get.spans(), e))? {
                return Ok(());
            }
        }
        match get.elements() {
            Some(list) => T::get_list(model, list, out).map_err(|e| list_failed::<M>("reading", get.spans(), e)),
            None => read_with_time(model, self.core.time, get.spans(), out),
        }
    }

    /// Reads every element behind `vrs` into a new vector.
    pub fn get<T: Scalar>(&mut self, vrs: &[u32]) -> CallResult<Vec<T>> {
        let mut values = Vec::with_capacity(vrs.len());
        self.get_each(vrs, |_, v| values.push(v))?;
        Ok(values)
    }

    /// Reads strings and keeps them alive until the next call.
    pub fn get_strings(&mut self, vrs: &[u32]) -> CallResult<&[CString]> {
        let values: Vec<String> = self.get(vrs)?;
        self.strings = values.into_iter().map(|s| CString::new(s.replace('\0', " ")).unwrap_or_default()).collect();
        Ok(&self.strings)
    }
}

/// [`Instance::get_into`] for references that include `time` (the instance's `time`): span by
/// span.
fn read_with_time<M: Model, T: Scalar>(model: &mut M, time: f64, spans: &[Span], out: &mut [T]) -> CallResult<()> {
    let variables = M::variables();
    let mut position = 0;
    for span in spans {
        let slots = &mut out[position..position + span.len()];
        match *span {
            Span::Time => {
                slots[0] = T::from_time(time).ok_or_else(|| Failure::error("time is a Float64 variable"))?;
            }
            Span::Elements { var, first, count } => {
                let variable = &variables[var];
                let list = [Elements { var: variable.id, first, len: count }];
                T::get_list(model, &list, slots)
                    .map_err(|e| list_failed::<M>("reading", std::slice::from_ref(span), e))?;
            }
        }
        position += span.len();
    }
    Ok(())
}
