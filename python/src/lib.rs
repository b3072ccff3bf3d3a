//! The co-simulation master as the Python module `quadfmi._native`; the package `quadfmi` (in
//! `py/quadfmi/`) gives it its Python shape. Everything here is glue: systems, runs and
//! errors are the master's, the thesis' table the experiment's.
//!
//! Every run releases the GIL (`py.detach`) for its whole length and takes it back only to
//! call Python: a unit written in Python, a progress callback, and a check for Ctrl-C about
//! every 50 ms.

mod errors;
mod inspect;
mod rows;
mod run;
mod simulation;
mod study;
mod system;
mod thesis;
mod unit;
mod values;
mod view;

use pyo3::prelude::*;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // One version for the crates, the command and the wheel: the workspace's.
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    errors::register(m)?;
    m.add_class::<system::NativeSystem>()?;
    m.add_class::<simulation::NativeSimulation>()?;
    m.add_class::<study::NativeStudy>()?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(inspect::inspect, m)?)?;
    m.add_function(wrap_pyfunction!(thesis::thesis, m)?)?;
    m.add_function(wrap_pyfunction!(view::view_html, m)?)?;
    Ok(())
}
