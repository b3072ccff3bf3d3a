//! The one trait a model implements to become an FMU. It speaks Rust only: no C types,
//! no FMI status codes, no value references. The export layer maps FMI calls onto it.

use crate::variable::Variable;

/// Static facts about an FMU, shared by its FMI 2.0 and FMI 3.0 faces.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    /// `modelName`, e.g. `"QuadrotorPlant"`.
    pub model_name: &'static str,
    /// `modelIdentifier`: the shared library's file name without extension.
    pub model_identifier: &'static str,
    /// FMI 2.0 `guid` and FMI 3.0 `instantiationToken`; checked at instantiation.
    pub instantiation_token: &'static str,
    /// One-paragraph description.
    pub description: &'static str,
    /// `DefaultExperiment` start time, s.
    pub default_start: f64,
    /// `DefaultExperiment` stop time, s.
    pub default_stop: f64,
    /// `DefaultExperiment` step size, s (the suggested communication step).
    pub default_step: f64,
    /// The model's own fixed internal step, s, if it has one worth declaring
    /// (FMI 3.0 `fixedInternalStepSize`).
    pub fixed_internal_step: Option<f64>,
    /// Who made the model, its version and its terms (see [`crate::provenance!`]).
    pub provenance: Provenance,
}

/// The `version`, `author`, `copyright` and `license` attributes of modelDescription.xml.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Provenance {
    /// The model's version.
    pub version: &'static str,
    /// Its author(s).
    pub author: &'static str,
    /// Its copyright notice.
    pub copyright: &'static str,
    /// Its licence, as an SPDX expression.
    pub license: &'static str,
}

/// The [`Provenance`] of the crate that invokes it, from its package data (`version`,
/// `authors`, `license` in `Cargo.toml`); the copyright notice names the authors.
#[macro_export]
macro_rules! provenance {
    () => {
        $crate::model::Provenance {
            version: env!("CARGO_PKG_VERSION"),
            author: env!("CARGO_PKG_AUTHORS"),
            copyright: concat!("Copyright (c) ", env!("CARGO_PKG_AUTHORS")),
            license: env!("CARGO_PKG_LICENSE"),
        }
    };
}

/// Everything the model may know about the instance it lives in.
#[derive(Clone, Debug, Default)]
pub struct InstanceContext {
    /// The importer's instance name.
    pub instance_name: String,
    /// Absolute path of the unpacked `resources/` folder, if the importer gave one.
    pub resource_dir: Option<std::path::PathBuf>,
}

/// An error a model reports; the export layer logs `message` through the importer's
/// logger and returns Error (or Discard where the standard allows it).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    /// What went wrong, naming the culprit (parameter, input, time).
    pub message: String,
    /// If true, the step may be retried (FMI Discard); otherwise Error.
    pub discard: bool,
}

impl ModelError {
    /// An unrecoverable error (FMI Error).
    pub fn error(message: impl Into<String>) -> Self {
        ModelError { message: message.into(), discard: false }
    }

    /// A refused step that leaves the model usable (FMI Discard).
    pub fn discard(message: impl Into<String>) -> Self {
        ModelError { message: message.into(), discard: true }
    }

    /// A refused parameter value: `"parameter 'm' = -1: must be > 0"`.
    pub fn invalid_parameter(name: &str, value: impl std::fmt::Display, why: &str) -> Self {
        Self::error(format!("parameter '{name}' = {value}: {why}"))
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {}

/// Result type of every model call.
pub type ModelResult<T> = Result<T, ModelError>;

/// A model that the export layer can expose as an FMI 2.0 and FMI 3.0 co-simulation FMU.
///
/// Call order, enforced by the layer (never by the model):
/// `new` → (set parameters/inputs) → `enter_initialization` → (set/get) → `exit_initialization`
/// → { set inputs, get outputs, `do_step` }* . `Reset` drops the model and calls `new` again.
/// FMU state save/restore uses `Clone`; serialisation uses serde (postcard encoding).
///
/// Every get/set receives the variable's id from [`Model::variables`] and the element index
/// (0 for scalars, row-major for matrices). The layer has already checked that the variable
/// exists, has the right type, that the index is in range, that the call is allowed in the
/// current state for that causality/variability, and that a Float64 value is finite.
pub trait Model: Clone + Send + serde::Serialize + serde::de::DeserializeOwned + 'static {
    /// The model's variable identifier (usually a fieldless enum).
    type Var: Copy + std::fmt::Debug + PartialEq + Send + Sync + 'static;

    /// Static facts (names, token, default experiment).
    fn info() -> &'static ModelInfo;

    /// The variable table, in the order it appears in modelDescription.xml.
    fn variables() -> &'static [Variable<Self::Var>];

    /// A fresh instance with every parameter and input at its start value.
    /// The layer reads start values from this instance when writing modelDescription.xml.
    fn new(ctx: &InstanceContext) -> ModelResult<Self>;

    /// Reads one Float64 element.
    fn get_f64(&mut self, var: Self::Var, index: usize) -> ModelResult<f64>;
    /// Writes one Float64 element. An input must accept every finite value in its declared
    /// range: the layer writes a call that sets only inputs without keeping the previous
    /// values, so only parameters may be refused (and a refused call is then undone).
    fn set_f64(&mut self, var: Self::Var, index: usize, value: f64) -> ModelResult<()>;
    /// Reads the Float64 values of a whole get call: `values` holds the elements of `list[0]`,
    /// then those of `list[1]`, and so on ([`each_mut`] walks them). The layer makes one such
    /// call per FMI call. The default reads element by element ([`get_f64_each`]); a model
    /// overrides it where that costs more than it should, e.g. to look its outputs up once per
    /// call and copy arrays whole.
    fn get_f64s(&mut self, list: &[Elements<Self::Var>], values: &mut [f64]) -> ModelResult<()> {
        each_mut(list, values).try_for_each(|(elements, values)| get_f64_each(self, elements, values))
    }
    /// Writes the Float64 values of a whole set call that sets only inputs (values cannot be
    /// refused there, see [`Model::set_f64`]), laid out as in [`Model::get_f64s`]. The default
    /// writes element by element ([`set_f64_each`]).
    fn set_f64s(&mut self, list: &[Elements<Self::Var>], values: &[f64]) -> ModelResult<()> {
        each(list, values).try_for_each(|(elements, values)| set_f64_each(self, elements, values))
    }
    /// All the Float64 outputs in one array, brought up to date, if the model keeps them so:
    /// in table order, each variable's elements row-major. The layer then reads a get call of
    /// Float64 outputs alone as one copy per run of variables that follow each other both in
    /// the call and in the table (a master usually asks in table order), without
    /// [`Model::get_f64s`]. The default keeps them elsewhere (`None`).
    fn f64_outputs(&mut self) -> ModelResult<Option<&[f64]>> {
        Ok(None)
    }
    /// All the Float64 inputs in one array holding their current values, if the model can
    /// lend one: in table order, each variable's elements row-major. The layer writes a set
    /// call of Float64 inputs alone into it, one copy per run as for [`Model::f64_outputs`],
    /// and hands it back with [`Model::f64_inputs_written`]. The default has none (`None`).
    fn f64_inputs(&mut self) -> Option<&mut [f64]> {
        None
    }
    /// Takes over the values the layer wrote into [`Model::f64_inputs`] (inputs, so they
    /// cannot be refused, see [`Model::set_f64`]).
    fn f64_inputs_written(&mut self) -> ModelResult<()> {
        Ok(())
    }

    /// Reads one Int32 element. Models without Int32 variables keep the default.
    fn get_i32(&mut self, var: Self::Var, _index: usize) -> ModelResult<i32> {
        Err(ModelError::error(format!("{var:?} is not an Int32 variable")))
    }
    /// Writes one Int32 element.
    fn set_i32(&mut self, var: Self::Var, _index: usize, _value: i32) -> ModelResult<()> {
        Err(ModelError::error(format!("{var:?} is not an Int32 variable")))
    }
    /// Reads one Boolean element.
    fn get_bool(&mut self, var: Self::Var, _index: usize) -> ModelResult<bool> {
        Err(ModelError::error(format!("{var:?} is not a Boolean variable")))
    }
    /// Writes one Boolean element.
    fn set_bool(&mut self, var: Self::Var, _index: usize, _value: bool) -> ModelResult<()> {
        Err(ModelError::error(format!("{var:?} is not a Boolean variable")))
    }
    /// Reads one String element.
    fn get_string(&mut self, var: Self::Var, _index: usize) -> ModelResult<String> {
        Err(ModelError::error(format!("{var:?} is not a String variable")))
    }
    /// Writes one String element.
    fn set_string(&mut self, var: Self::Var, _index: usize, _value: &str) -> ModelResult<()> {
        Err(ModelError::error(format!("{var:?} is not a String variable")))
    }

    /// Called on entering initialisation mode, with the experiment's start time
    /// and optional stop time.
    fn enter_initialization(&mut self, start_time: f64, stop_time: Option<f64>) -> ModelResult<()>;

    /// Called on leaving initialisation mode: validate every parameter (the error names it)
    /// and build the internal state.
    fn exit_initialization(&mut self) -> ModelResult<()>;

    /// Advances from `t` to exactly `t + h` (the layer has checked `t` against the model's
    /// time and `h > 0`). On error the model must be left as it was before the call.
    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()>;
}

/// Elements `first..first + len` of one variable (row-major): what a get or set call asks of
/// one of its variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Elements<V> {
    /// The variable.
    pub var: V,
    /// Its first element.
    pub first: usize,
    /// How many elements.
    pub len: usize,
}

impl<V: Copy> Elements<V> {
    /// The whole of a variable with `len` elements.
    pub fn whole(var: V, len: usize) -> Self {
        Elements { var, first: 0, len }
    }
}

/// The values of a call variable by variable: each entry of `list` with its slice of `values`
/// (which holds exactly their elements, in order).
pub fn each_mut<'a, V: Copy>(
    list: &'a [Elements<V>],
    values: &'a mut [f64],
) -> impl Iterator<Item = (Elements<V>, &'a mut [f64])> + 'a {
    let mut rest = values;
    list.iter().map(move |&elements| {
        let (values, tail) = std::mem::take(&mut rest).split_at_mut(elements.len);
        rest = tail;
        (elements, values)
    })
}

/// [`each_mut`] for values to write.
pub fn each<'a, V: Copy>(list: &'a [Elements<V>], values: &'a [f64]) -> impl Iterator<Item = (Elements<V>, &'a [f64])> + 'a {
    let mut rest = values;
    list.iter().map(move |&elements| {
        let (values, tail) = rest.split_at(elements.len);
        rest = tail;
        (elements, values)
    })
}

/// Copies elements `first..first + values.len()` of `source`, a variable's storage, into
/// `values` (for [`Model::get_f64s`]); an error if `source` has fewer.
#[inline]
pub fn copy_elements(source: &[f64], first: usize, values: &mut [f64]) -> ModelResult<()> {
    let Some(from) = source.get(first..first + values.len()) else {
        return Err(elements_out_of_range(first, values.len(), source.len()));
    };
    // Vectors of three are the usual array here: copied in place, where a library copy's
    // set-up would cost more than the copy.
    match (<&mut [f64; 3]>::try_from(&mut *values), <&[f64; 3]>::try_from(from)) {
        (Ok(to), Ok(from)) => *to = *from,
        _ => values.copy_from_slice(from),
    }
    Ok(())
}

#[cold]
fn elements_out_of_range(first: usize, len: usize, available: usize) -> ModelError {
    ModelError::error(format!("elements {first}..{} asked of a variable with {available}", first + len))
}

/// The elements of one variable read one at a time with [`Model::get_f64`]: the default of
/// [`Model::get_f64s`], and what an override falls back on for the variables it does not
/// treat itself.
pub fn get_f64_each<M: Model>(model: &mut M, elements: Elements<M::Var>, values: &mut [f64]) -> ModelResult<()> {
    for (k, value) in values.iter_mut().enumerate() {
        *value = model.get_f64(elements.var, elements.first + k)?;
    }
    Ok(())
}

/// The elements of one variable written one at a time with [`Model::set_f64`] (see
/// [`get_f64_each`]).
pub fn set_f64_each<M: Model>(model: &mut M, elements: Elements<M::Var>, values: &[f64]) -> ModelResult<()> {
    for (k, &value) in values.iter().enumerate() {
        model.set_f64(elements.var, elements.first + k, value)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn copied_elements_are_the_ones_asked_for() {
        let source = [1.0, 2.0, 3.0, 4.0];
        for (first, len) in [(0, 1), (0, 3), (1, 3), (0, 4), (2, 2), (3, 1), (4, 0)] {
            let mut values = vec![0.0; len];
            copy_elements(&source, first, &mut values).unwrap();
            assert_eq!(values, source[first..first + len], "{first} {len}");
        }
        let error = copy_elements(&source, 2, &mut [0.0; 3]).unwrap_err();
        assert_eq!(error.message, "elements 2..5 asked of a variable with 4");
    }

    #[test]
    fn each_splits_the_values_variable_by_variable() {
        let list = [Elements { var: 'a', first: 1, len: 2 }, Elements::whole('b', 0), Elements::whole('c', 3)];
        let mut values = [1.0, 2.0, 3.0, 4.0, 5.0];
        let lens: Vec<(char, usize)> = each(&list, &values).map(|(e, v)| (e.var, v.len())).collect();
        assert_eq!(lens, [('a', 2), ('b', 0), ('c', 3)]);
        for (e, v) in each_mut(&list, &mut values) {
            v.iter_mut().for_each(|x| *x += e.first as f64 * 10.0);
        }
        assert_eq!(values, [11.0, 12.0, 3.0, 4.0, 5.0]);
    }
}
