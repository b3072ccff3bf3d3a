//! What a controller FMU supplies to [`SampledControllerFmu`](crate::SampledControllerFmu):
//! its static facts, its variables, and its settings with the law they build.

use crate::ControllerVar;
use quadfmi_fmi_export::{ModelError, ModelInfo, ModelResult, Variable};
use quadfmi_quadrotor::control::allocation::AllocationMode;
use quadfmi_quadrotor::control::signals::RotorCommand;
use quadfmi_quadrotor::control::{ControllerInput, DiscreteController, Sampled};
use quadfmi_quadrotor::vehicle::{Layout, Vehicle};
use quadfmi_quadrotor::InvalidParameter;
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::fmt::Debug;

/// A controller's settings, as set through its variables, and everything that is its own.
///
/// `Default` gives the settings of a fresh instance, which must form a valid parameter set.
/// Setters only store values: the FMU builds the law from them ([`ControllerSpec::law`]) and
/// keeps an invalid set until leaving initialisation refuses it.
pub trait ControllerSpec: Clone + Debug + Default + Send + Serialize + DeserializeOwned + 'static {
    /// Ids of the controller's own variables.
    type Var: Copy + Debug + PartialEq + Send + Sync + 'static;
    /// The control law the settings build.
    type Law: DiscreteController<
            Input = ControllerInput,
            Output: RotorCommand + Send + Serialize + DeserializeOwned + 'static,
        > + Clone
        + Debug
        + Send
        + Serialize
        + DeserializeOwned
        + 'static;

    /// Static facts (names, token, default experiment).
    const INFO: &'static ModelInfo;
    /// The whole variable table, usually [`table::assemble`](crate::table::assemble)d once.
    fn variables() -> &'static [Variable<ControllerVar<Self::Var>>];

    /// The controller's model of the vehicle (its `layout` is set from the layout code).
    fn vehicle_mut(&mut self) -> &mut Vehicle;
    /// The sample period, s.
    fn sample_period_mut(&mut self) -> &mut f64;
    /// The law the settings describe with rotor layout `layout` and allocation mode
    /// `allocation`, or the first invalid parameter.
    fn law(&self, layout: Layout, allocation: AllocationMode) -> ModelResult<Self::Law>;

    /// Reads one of the own Float64 variables; outputs come from `sampled`.
    fn get_f64(&self, var: Self::Var, index: usize, sampled: &mut Sampled<Self::Law>) -> ModelResult<f64>;
    /// Writes one of the own Float64 parameters.
    fn set_f64(&mut self, var: Self::Var, index: usize, value: f64) -> ModelResult<()>;

    /// Reads one of the own Int32 parameters.
    fn get_i32(&self, var: Self::Var) -> ModelResult<i32> {
        Err(ModelError::error(format!("{var:?} is not an Int32 variable")))
    }
    /// Writes one of the own Int32 parameters.
    fn set_i32(&mut self, var: Self::Var, _value: i32) -> ModelResult<()> {
        Err(ModelError::error(format!("{var:?} is not an Int32 variable")))
    }
    /// Reads one of the own Boolean parameters.
    fn get_bool(&self, var: Self::Var) -> ModelResult<bool> {
        Err(ModelError::error(format!("{var:?} is not a Boolean variable")))
    }
    /// Writes one of the own Boolean parameters.
    fn set_bool(&mut self, var: Self::Var, _value: bool) -> ModelResult<()> {
        Err(ModelError::error(format!("{var:?} is not a Boolean variable")))
    }
    /// Reads one of the own String parameters.
    fn get_string(&self, var: Self::Var) -> ModelResult<String> {
        Err(ModelError::error(format!("{var:?} is not a String variable")))
    }
    /// Writes one of the own String parameters.
    fn set_string(&mut self, var: Self::Var, _value: &str) -> ModelResult<()> {
        Err(ModelError::error(format!("{var:?} is not a String variable")))
    }
}

/// The FMU's refusal of a parameter the pure model found invalid.
pub fn refused(e: InvalidParameter) -> ModelError {
    ModelError::invalid_parameter(&e.name, e.value, e.why)
}
