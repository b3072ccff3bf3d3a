//! Drives the test model through the exported `fmi2*` / `fmi3*` symbols exactly like an
//! importer: value references come from the generated modelDescription.xml, messages arrive
//! through logging callbacks.

mod drive;
mod importer;
mod model;

mod bad_calls;
mod call_order;
mod description;
mod fmi2_run;
mod fmi3_run;
mod fmu_state;
mod no_alloc;
mod scalar_flavour;
mod threads;

quadfmi_fmi_export::export_fmu!(model::Dahlquist);

#[global_allocator]
static ALLOCATOR: quadfmi_counting_allocator::CountingAllocator = quadfmi_counting_allocator::CountingAllocator;
