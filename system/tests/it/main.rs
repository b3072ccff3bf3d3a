//! Integration tests of import, execution and systems together, one module per topic.

mod mock_slave;
mod util;

mod component_threads;
mod components;
mod config_errors;
mod csv_signals;
mod fmu_errors;
mod fmu_sharing;
mod hostile_fmus;
mod import;
mod limits;
mod linear_setup;
mod multirate;
mod no_alloc;
mod output_size;
mod parameter_files;
mod profile;
mod reference_fmus;
mod ssp;
mod ssp_export;
mod ssp_hostile;
mod stepwise;
mod system_state;
mod unique_names;

#[global_allocator]
static ALLOCATOR: quadfmi_counting_allocator::CountingAllocator = quadfmi_counting_allocator::CountingAllocator;
