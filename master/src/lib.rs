//! An FMI 2.0 / 3.0 co-simulation master.
//!
//! The library knows FMI and nothing about any particular model; it takes its units from
//! `quadfmi-fmi-import` (an FMU's instances, or anything else that implements [`Slave`]) and
//! steps them. Its parts:
//!
//! [`Slave`]: quadfmi_fmi_import::Slave
//!
//! - [`algorithm`]: which master algorithm; [`execution`]: the builder (validation and
//!   layout), the plan (feedthrough graph, order, loops), the value layout, what differs
//!   between the algorithms (`execution::scheme`) and the run loop, one module each;
//! - [`observer`] / [`recorder`]: rows pushed to observers, CSV streamed to disk
//!   ([`column_names`] names their columns);
//! - [`signal`]: CSV columns as input signals; [`sweep`]: independent runs in parallel threads;
//! - [`profile`]: where a run's time goes, per unit and FMI function (units wrapped at set-up).
//!
//! # Time
//!
//! Time is an integer number of base steps (ticks), the base step an integer number of
//! nanoseconds. The time of tick `k` is computed afresh as `(start + k·base) / 1e9`, so there is no
//! drift and the last step ends exactly at the stop time. Each unit has a period that is an
//! integer multiple `f` of the base step (its decimation factor); it is *due* at tick `k` when
//! `k % f == 0` and then steps from `t_k` to `t_{k+f}` (cut at the stop time).
//!
//! # The default algorithm
//!
//! Outputs that depend directly on inputs (FMI `ModelStructure` dependencies; no declaration
//! means "depends on all inputs") are evaluated in topological order of the direct-feedthrough
//! graph before the units due at that instant step, so that a sampled controller feeding a plant
//! acts without delay. At every tick `k`:
//!
//! ```text
//! t_k ──┬─ 1. every unit whose step ended at t_k: get its other (not feedthrough) outputs
//!       ├─ 2. for each due unit, in topological order of the feedthrough graph:
//!       │       set its connected inputs from the current source outputs,
//!       │       then, if it has feedthrough outputs, get them
//!       ├─ 3. record (every record interval, and at the stop time)
//!       └─ 4. every due unit steps t_k -> t_{k+f}
//! ```
//!
//! Inputs are held between updates: a unit that is not due keeps the inputs of its last due
//! instant, and a slow unit's outputs reach others only at the end of its step (when it is due
//! again), never earlier. An algebraic loop between direct-feedthrough outputs is an error.
//!
//! In both algorithms, calls that cannot change a result are skipped: outputs are read (steps 1
//! and 2) only if something uses them before the unit's next step ends — a unit due then, or
//! a recorded row — and inputs are set only if a value differs, bit for bit, from the one last
//! set (an FMU holds its inputs). A fast plant under a slow controller is thus read and set at
//! the controller's rate and only stepped at its own.
//!
//! # The Jacobi algorithm
//!
//! libcosim's fixed-step algorithm: every due unit steps with the inputs it holds; a value
//! crosses a connection only at ticks that are multiples of `lcm(f_source, f_target)`:
//!
//! ```text
//! t_k ──┬─ 1. every unit whose step ended at t_k: get its outputs
//!       ├─ 2. every connection with k % lcm(f_src, f_dst) == 0: copy source -> target buffer
//!       ├─ 3. record
//!       └─ 4. every due unit: set all its inputs, step t_k -> t_{k+f}
//! ```
//!
//! Initialisation follows libcosim too: N rounds (N = number of units) of "set inputs, get
//! outputs" for every unit, each followed by a transfer along every connection; then exit
//! initialisation, get outputs, transfer. The default algorithm instead sweeps once in
//! dependency order (repeating while outputs still change, at most N times).
#![deny(missing_docs)]
#![deny(clippy::undocumented_unsafe_blocks)]

pub mod algorithm;
pub mod column_names;
pub mod execution;
pub mod observer;
pub mod profile;
pub mod recorder;
pub mod signal;
pub mod sweep;

pub use algorithm::Algorithm;
pub use column_names::ColumnNames;
pub use execution::{
    Advance, Affine, AlgebraicLoop, Execution, ExecutionBuilder, Limit, OutputSize, RunSummary, StatePoints,
    SystemState, Timing, UnitId, VariableRef,
};
pub use observer::{MemoryObserver, Observer};
pub use profile::Profile;
pub use recorder::CsvRecorder;
