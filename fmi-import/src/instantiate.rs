//! Instances come from an [`Fmu`]: its library is loaded on the first instantiation and
//! shared by every instance, and each instance is an FMI 2.0 or 3.0 [`Slave`].

use std::sync::Arc;

use crate::description::FmiVersion;
use crate::error::{Error, ErrorKind, Result};
use crate::fmi2::Fmi2Slave;
use crate::fmi3::Fmi3Slave;
use crate::fmu::{Fmu, InstanceOptions, LoadedApi};
use crate::slave::Slave;

impl Fmu {
    /// Creates an instance called `name`. An FMU that can be instantiated only once per
    /// process refuses a second instance while the first lives.
    pub fn instantiate(self: &Arc<Self>, name: &str, options: &InstanceOptions) -> Result<Box<dyn Slave>> {
        let mut guard = self.api.lock().map_err(|_| Error::new(ErrorKind::Library, "library lock poisoned"))?;
        // Every live instance holds the library's `Api`, the loaded library holds one more.
        let live_instances = match guard.as_ref() {
            Some(LoadedApi::V2(api)) => Arc::strong_count(api) - 1,
            Some(LoadedApi::V3(api)) => Arc::strong_count(api) - 1,
            None => 0,
        };
        if live_instances > 0 && self.cs()?.only_one_instance_per_process {
            return Err(Error::new(
                ErrorKind::Usage,
                format!(
                    "{}: the FMU can be instantiated only once per process (canBeInstantiatedOnlyOncePerProcess), and an instance of it exists; cannot create '{name}'",
                    self.source().display()
                ),
            )
            .with_instance(name));
        }
        if guard.is_none() {
            let path = self.library_path()?;
            *guard = Some(match self.description().fmi_version {
                FmiVersion::Fmi2 => {
                    LoadedApi::V2(Arc::new(crate::fmi2_api::Api::load(self.dir.path(), self.source(), &path)?))
                }
                FmiVersion::Fmi3 => {
                    LoadedApi::V3(Arc::new(crate::fmi3_api::Api::load(self.dir.path(), self.source(), &path)?))
                }
            });
        }
        let slave: Box<dyn Slave> = match guard.as_ref() {
            Some(LoadedApi::V2(api)) => Box::new(Fmi2Slave::instantiate(self.clone(), api.clone(), name, options)?),
            Some(LoadedApi::V3(api)) => Box::new(Fmi3Slave::instantiate(self.clone(), api.clone(), name, options)?),
            None => return Err(Error::new(ErrorKind::Library, "library not loaded")),
        };
        Ok(slave)
    }
}
