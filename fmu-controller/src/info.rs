//! The static facts of a controller FMU.

use quadfmi_fmi_export::ModelInfo;

/// The facts of the controller FMU `name` (also its library's name). Its default experiment
/// is the thesis' 30 s flight, communicating every 0.02 s (the controllers' default sample
/// period); the sample grid is a parameter, so no fixed internal step is declared.
pub const fn controller_info(
    name: &'static str,
    instantiation_token: &'static str,
    description: &'static str,
) -> ModelInfo {
    ModelInfo {
        model_name: name,
        model_identifier: name,
        instantiation_token,
        description,
        default_start: 0.0,
        default_stop: 30.0,
        default_step: 0.02,
        fixed_internal_step: None,
        provenance: quadfmi_fmi_export::provenance!(),
    }
}
