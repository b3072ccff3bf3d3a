//! The variable ids of a controller FMU: the shared ones, and the controller's own.

use quadfmi_quadrotor::control::{InputSignal, VehicleParameter};

/// A variable of a controller FMU; `S` names the controller's own variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerVar<S> {
    /// A real parameter of the controller's vehicle model.
    Vehicle(VehicleParameter),
    /// Rotor layout code.
    Layout,
    /// Allocation mode code.
    Allocation,
    /// Sample period.
    SamplePeriod,
    /// One-sample computation delay.
    ComputationDelay,
    /// An input signal.
    Input(InputSignal),
    /// Rotor speed commands.
    RotorSpeedCmd,
    /// A limit was hit.
    Saturated,
    /// A variable only this controller has.
    Own(S),
}
