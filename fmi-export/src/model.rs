//! The one trait a model implements to become an FMU. It speaks Rust only: no C types,
//! no FMI status codes, no value references. The export layer maps FMI calls onto it.

use crate::block::BlockLayout;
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

    /// A refused parameter value: `"parameter 'm' = -1: must be > 0"`. A value longer than
    /// [`SHOWN_VALUE_CHARS`] is cut, saying how many bytes were left out.
    pub fn invalid_parameter(name: &str, value: impl std::fmt::Display, why: &str) -> Self {
        let value = value.to_string();
        let shown = match value.char_indices().nth(SHOWN_VALUE_CHARS) {
            None => value,
            Some((end, _)) => {
                let more = value.len() - end;
                format!("{}… ({more} byte{} more)", &value[..end], if more == 1 { "" } else { "s" })
            }
        };
        Self::error(format!("parameter '{name}' = {shown}: {why}"))
    }
}

/// The most characters of a refused value that [`ModelError::invalid_parameter`] repeats.
pub const SHOWN_VALUE_CHARS: usize = 200;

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
/// (0 for scalars, row-major for matrices); besides, a model may keep its Float64 outputs and
/// inputs as one block each ([`Model::f64_outputs`], [`Model::f64_inputs`]), laid out by the
/// table. The layer has already checked that the variable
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
    /// All the Float64 outputs in one block, brought up to date, if the model keeps them so:
    /// the values of the variables `layout` lists, in its order ([`BlockLayout::parts_mut`] fills
    /// it; [`BlockLayout::sized`] sizes a `Vec`). The layer then reads a get call of Float64
    /// outputs alone as one copy per run of variables that follow each other both in the call
    /// and in the table (a master usually asks in table order). The default keeps them
    /// elsewhere (`None`): the layer reads element by element.
    fn f64_outputs(&mut self, _layout: &BlockLayout<Self::Var>) -> ModelResult<Option<&[f64]>> {
        Ok(None)
    }
    /// All the Float64 inputs in one block holding their current values, if the model can
    /// lend one, laid out by `layout` as for [`Model::f64_outputs`]. The layer writes a set
    /// call of Float64 inputs alone into it, one copy per run, and hands it back with
    /// [`Model::f64_inputs_written`]. The default has none (`None`): the layer writes element
    /// by element.
    fn f64_inputs(&mut self, _layout: &BlockLayout<Self::Var>) -> Option<&mut [f64]> {
        None
    }
    /// Takes over the values the layer wrote into [`Model::f64_inputs`] (inputs, so they
    /// cannot be refused, see [`Model::set_f64`]).
    fn f64_inputs_written(&mut self, _layout: &BlockLayout<Self::Var>) -> ModelResult<()> {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_refused_parameter_repeats_a_long_value_cut() {
        let short = ModelError::invalid_parameter("m", -1, "must be > 0");
        assert_eq!(short.message, "parameter 'm' = -1: must be > 0");
        let long = format!("'{}'", "ü".repeat(5_000_000));
        let refused = ModelError::invalid_parameter("trajectory", &long, "must be one of linear, hover");
        let shown = format!("'{}", "ü".repeat(SHOWN_VALUE_CHARS - 1));
        assert_eq!(
            refused.message,
            format!("parameter 'trajectory' = {shown}… (9999603 bytes more): must be one of linear, hover")
        );
    }
}
