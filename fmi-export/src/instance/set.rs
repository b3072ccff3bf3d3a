//! The set path: every value of a call checked before any is applied, inputs written into the
//! model's block of inputs or element by element, anything else element by element and undone
//! if the model refuses a value.

use super::lookup::{list_failed, span_of};
use super::{Instance, Scalar};
use crate::block::BlockLayout;
use crate::failure::{CallResult, Failure};
use crate::logger::Status;
use crate::model::{Elements, Model, ModelResult};
use crate::resolved::{Run, Span};
use crate::rules::{settable, SetPhase};
use crate::state::State;
use crate::value_refs::element_name;
use crate::variable::Variable;

#[cold]
pub(super) fn invalid_value<V: Copy>(var: &Variable<V>, element: usize, why: String) -> Failure {
    Failure::error(format!("{} ({why})", element_name(var, element)))
}

/// The bit of a set phase in [`Instance`]'s settability table.
pub(super) fn phase_bit(phase: SetPhase) -> u8 {
    match phase {
        SetPhase::Instantiated => 1,
        SetPhase::Initialization => 2,
        SetPhase::Stepping => 4,
    }
}

impl<M: Model> Instance<M> {
    fn set_phase(&self) -> CallResult<SetPhase> {
        match self.core.state {
            State::Instantiated => Ok(SetPhase::Instantiated),
            State::InitializationMode => Ok(SetPhase::Initialization),
            State::StepMode | State::EventMode => Ok(SetPhase::Stepping),
            state => Err(Failure::error(format!("values cannot be set in state {state:?}"))),
        }
    }

    /// Writes every element behind `vrs`, element `i` taking `value(i)`; `n_values` is the
    /// number of values the importer passed. Everything is checked before anything is
    /// applied, and if the model refuses a value, the elements already written get their
    /// previous values back, so a refused call changes no variable. Allocates nothing for
    /// numbers and Booleans.
    pub fn set_each<T: Scalar>(
        &mut self,
        vrs: &[u32],
        n_values: usize,
        value: impl Fn(usize) -> T,
    ) -> CallResult<Status> {
        let plain = || (0..n_values).all(|i| value(i).is_plain());
        let check = |variable: &Variable<M::Var>, position: usize, end: usize| {
            (position..end).try_for_each(|i| value(i).check(variable).map_err(|why| (i - position, why)))
        };
        self.set_with(vrs, n_values, plain, check, &value, |model, _, list, _| {
            let mut position = 0;
            for e in list {
                for element in e.first..e.first + e.len {
                    T::set(model, e.var, element, value(position))?;
                    position += 1;
                }
            }
            Ok(())
        })
    }

    /// [`Instance::set_each`] for values that need no conversion: a call that sets only inputs
    /// writes them into the model's block of inputs if it lends one.
    pub fn set_from<T: Scalar>(&mut self, vrs: &[u32], values: &[T]) -> CallResult<Status> {
        let check =
            |variable: &Variable<M::Var>, position: usize, end: usize| T::check_all(&values[position..end], variable);
        self.set_with(
            vrs,
            values.len(),
            || T::all_plain(values),
            check,
            &|i| values[i].clone(),
            |model, layout, list, runs| match runs {
                Some(runs) if T::write_block(model, layout, runs, values)? => Ok(()),
                _ => T::set_list(model, list, values),
            },
        )
    }

    /// Checks a set call, then applies it. `plain()` says whether every value passes the checks
    /// that do not depend on its variable; otherwise, or if a variable declares a range, the
    /// values of positions `position..end`, which belong to one variable, go through
    /// `check(variable, position, end)`. A call that sets only inputs goes to the model through
    /// `write_inputs(model, layout of its block of inputs, elements, runs of that block if all
    /// are in it)`,
    /// any other one element by element, undone if the model refuses a value.
    fn set_with<T: Scalar>(
        &mut self,
        vrs: &[u32],
        n_values: usize,
        plain: impl FnOnce() -> bool,
        check: impl Fn(&Variable<M::Var>, usize, usize) -> Result<(), (usize, String)>,
        value: &impl Fn(usize) -> T,
        write_inputs: impl FnOnce(&mut M, &BlockLayout<M::Var>, &[Elements<M::Var>], Option<&[Run]>) -> ModelResult<()>,
    ) -> CallResult<Status> {
        let (refs, version) = (&self.refs, self.version);
        let span = |vr| span_of::<M>(refs, version, vr, T::TYPE);
        self.last_set.resolve(vrs, T::TYPE, span, M::variables(), &self.settable_in, self.inputs.offsets())?;
        let phase = self.set_phase()?;
        let set = &self.last_set;
        // The usual call (variables settable now, no ranges, finite values) needs no check
        // per variable; any other one is checked variable by variable, naming the culprit.
        if !(set.settable_in(phase_bit(phase)) && !set.ranged() && plain()) {
            self.check_set(set.spans(), phase, n_values, check)?;
        }
        let count = set.count();
        if count != n_values {
            return Err(Failure::error(format!("{n_values} values given for value references with {count} elements")));
        }
        if let (true, Some(list)) = (set.inputs_only(), set.elements()) {
            write_inputs(&mut self.core.model, &self.inputs, list, set.runs())
                .map_err(|e| list_failed::<M>("setting", set.spans(), e))?;
            return Ok(Status::Ok);
        }
        let resolved = std::mem::take(&mut self.last_set);
        let outcome = self.apply(resolved.spans(), value);
        self.last_set = resolved;
        outcome
    }

    /// Checks a set call in `phase` without touching the model, variable by variable:
    /// settability and the values (those missing from a short call are reported as a count
    /// mismatch later).
    fn check_set(
        &self,
        spans: &[Span],
        phase: SetPhase,
        n_values: usize,
        check: impl Fn(&Variable<M::Var>, usize, usize) -> Result<(), (usize, String)>,
    ) -> CallResult<()> {
        let variables = M::variables();
        let mut position = 0;
        for span in spans {
            let Span::Elements { var, first, count } = *span else {
                return Err(Failure::error("'time' is the independent variable and cannot be set"));
            };
            let variable = &variables[var];
            if self.settable_in[var] & phase_bit(phase) == 0 {
                let why = settable(variable, phase).err().unwrap_or("not settable");
                return Err(Failure::error(format!(
                    "variable '{}' cannot be set: {why}",
                    element_name(variable, first)
                )));
            }
            let end = (position + count).min(n_values);
            if position < end {
                check(variable, position, end).map_err(|(k, why)| invalid_value(variable, first + k, why))?;
            }
            position += count;
        }
        Ok(())
    }

    /// Writes the checked values of a set call to the elements `spans` stand for (see
    /// [`Instance::set_each`]).
    fn apply<T: Scalar>(&mut self, spans: &[Span], value: impl Fn(usize) -> T) -> CallResult<Status> {
        let variables = M::variables();
        // Apply, remembering each element's previous value to write it back if the model
        // refuses a later one (a model that cannot say what is there is copied whole instead).
        let mut previous = std::mem::take(T::previous(&mut self.previous));
        previous.clear();
        let mut backup = None;
        let mut position = 0;
        let mut refused = None;
        'vrs: for span in spans {
            let Span::Elements { var, first, count } = *span else { continue };
            let variable = &variables[var];
            for element in first..first + count {
                let model = &mut self.core.model;
                match T::get(model, variable.id, element) {
                    Ok(old) if backup.is_none() => previous.push(old),
                    Ok(_) => {}
                    Err(_) => {
                        if backup.is_none() {
                            backup = Some(self.core.model.clone());
                        }
                    }
                }
                if let Err(e) = T::set(&mut self.core.model, variable.id, element, value(position)) {
                    refused = Some(Failure {
                        status: if e.discard { Status::Discard } else { Status::Error },
                        message: format!("setting '{}': {e}", element_name(variable, element)),
                    });
                    break 'vrs;
                }
                position += 1;
            }
        }
        if let Some(failure) = refused {
            // The copy undoes the elements from the first one whose value could not be read;
            // the remembered values undo the ones before.
            if let Some(model) = backup {
                self.core.model = model;
            }
            self.write_back::<T>(spans, &previous, position);
            *T::previous(&mut self.previous) = previous;
            return Err(failure);
        }
        *T::previous(&mut self.previous) = previous;
        Ok(Status::Ok)
    }

    /// Writes `previous[i]` back into element `i` of `spans`, for `i <= up_to` (the elements a
    /// refused set call wrote, the refused one included), ignoring further refusals.
    fn write_back<T: Scalar>(&mut self, spans: &[Span], previous: &[T], up_to: usize) {
        let variables = M::variables();
        let mut position = 0;
        for span in spans {
            let Span::Elements { var, first, count } = *span else { continue };
            for element in first..first + count {
                if position > up_to {
                    return;
                }
                if let Some(old) = previous.get(position) {
                    let _ = T::set(&mut self.core.model, variables[var].id, element, old.clone());
                }
                position += 1;
            }
        }
    }

    /// Writes the elements behind `vrs` (see [`Instance::set_each`]).
    pub fn set<T: Scalar>(&mut self, vrs: &[u32], values: Vec<T>) -> CallResult<Status> {
        let n = values.len();
        self.set_each(vrs, n, |i| values[i].clone())
    }
}
