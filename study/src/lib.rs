//! Parameter studies over any co-simulation system: a system (TOML or SSP) and factors in a
//! small study file (`study/README.md`), case `i` → parameters → one run → a row of metrics.
//!
//! Case `i` always gets the same parameters and, its system being deterministic, the same
//! row, whatever runs it, in whatever order: the random factors are drawn from a
//! counter-based generator keyed by (study seed, sample, factor) ([`plan`]). So a study can
//! be split into any pieces (`--cases`, `--shard`, Dask chunks), resumed and merged, and the
//! table is the same bit for bit except the `wall_time` column.
//!
//! # Library use (what the Python package and the `quadfmi study` command call)
//!
//! ```no_run
//! use quadfmi_study::{CaseOptions, Study, Table, Workers};
//! let study = Study::load("scenarios/sr_study.toml".as_ref())?;
//! let chunk: Vec<u64> = (0..50).collect();
//! // In a Dask task: run a chunk, return its rows as CSV lines.
//! let rows = std::sync::Mutex::new(Vec::new());
//! study.run_cases(chunk.iter().copied(), &Workers::Threads(1), &CaseOptions::default(), &|row| {
//!     rows.lock().unwrap().push(row.to_csv(&study.columns()))
//! })?;
//! // On the client: lines back into rows, rows into one table.
//! let lines = rows.into_inner().unwrap();
//! let rows = lines.iter().map(|l| quadfmi_study::Row::from_csv(l, &study.columns())).collect::<Result<Vec<_>, _>>().unwrap();
//! let table = Table::from_rows(study.columns(), study.hash(), study.case_count(), rows)?;
//! table.write_parquet("results.parquet".as_ref())?;
//! # Ok::<(), quadfmi_fmi_import::Error>(())
//! ```
//!
//! [`Workers::Processes`] runs cases in worker processes instead, each started by a command
//! that ends in [`serve`]: an FMU that crashes then costs only its case.
//!
//! # Modules
//!
//! - [`file`](mod@file): the study file, read with spans (errors name file and line);
//! - [`factor`], [`distribution`], [`random`], [`plan`]: what varies and case `i`'s values;
//! - [`study`]: the file, its systems loaded and checked, the plan;
//! - [`metric`], [`thesis`]: numbers from recorded signals (the thesis' indices by name);
//! - [`streaming`]: the same numbers computed as a run's rows arrive, no series kept;
//! - [`run`]: one case, and many on threads or worker processes;
//! - [`table`], [`csv`], [`parquet`]: rows, the table, CSV and Parquet;
//! - [`summary`], [`figure`]: Markdown statistics and SVG figures;
//! - [`output`]: an output folder: run into it, resume, merge shards.
#![deny(missing_docs)]

pub mod csv;
pub mod distribution;
pub mod factor;
pub mod figure;
pub mod file;
pub mod metric;
pub mod output;
pub mod page;
pub mod parquet;
pub mod plan;
pub mod random;
pub mod run;
pub mod selection;
pub mod streaming;
pub mod study;
pub mod summary;
pub mod table;
pub mod thesis;
pub mod warm_start;

pub use output::{merge_into, run_into, Finished};
pub use run::{serve, CaseOptions, Workers};
pub use selection::{Cases, Selection};
pub use study::{Case, Input, Study};
pub use table::{Columns, Row, Status, Table};

#[cfg(test)]
mod tests {
    /// A study and its rows can be shared between threads (the Python package holds one
    /// across calls).
    #[test]
    fn studies_and_rows_are_send_and_sync() {
        fn send_sync<T: Send + Sync>() {}
        send_sync::<crate::Study>();
        send_sync::<crate::Table>();
    }
}
