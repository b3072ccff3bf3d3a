//! A unit as the builder knows it: its name, its decimation factor and its instance, or only
//! the description of one.

use std::sync::Arc;

use quadfmi_fmi_import::description::ModelDescription;
use quadfmi_fmi_import::slave::Slave;
use quadfmi_fmi_import::Fmu;

/// What a unit of the builder is: an instance, or only the description of one (enough to
/// validate a system without instantiating anything).
pub(super) enum Instance {
    Live(Box<dyn Slave>),
    Described(Arc<Fmu>),
    /// A unit that is not an FMU (one written in another language, say), by its description.
    Sketched(Arc<ModelDescription>),
}

/// A unit as the builder knows it.
pub(super) struct Member {
    pub(super) name: String,
    pub(super) factor: u64,
    pub(super) instance: Instance,
}

impl Member {
    pub(super) fn name(&self) -> &str {
        &self.name
    }

    pub(super) fn description(&self) -> &ModelDescription {
        match &self.instance {
            Instance::Live(slave) => slave.description(),
            Instance::Described(fmu) => fmu.description(),
            Instance::Sketched(md) => md,
        }
    }
}
