//! The execution of a system, by role:
//!
//! - `builder`: [`ExecutionBuilder`] collects units, start values, connections and recorded
//!   variables, checks each as it is added, and validates and lays them out into an
//!   [`Execution`];
//! - `plan`: the direct-feedthrough graph, its topological order and algebraic loops;
//! - `layout`: the value buffers per unit, type and direction, the copies along connections
//!   and the recorded columns;
//! - `unit`: a unit in the loop (when it is due, when its outputs are wanted) and the event
//!   ticks;
//! - `scheme`: what differs between the master algorithms (`default`, `jacobi`);
//! - `member`: a unit as the builder knows it; `setup`: the timing, connections, start values and
//!   recorded elements the builder collects;
//! - `run`: [`Execution`], a run whole or piece by piece; `tick_loop`: its loop, generic over the
//!   scheme; `access`: reading and writing variables of a paused run; `summary`: what a run
//!   reports; `output_size`: how large its results will be; `limit`: the ranges variables must
//!   stay in; `snapshot`: the saved state of a whole paused run, and its bytes;
//!   `resume`: a run from a saved state, or saving one on the way.

mod access;
mod apart;
mod builder;
mod components;
mod layout;
mod limit;
mod member;
mod output_size;
mod plan;
mod pool;
mod recording;
mod resume;
mod run;
mod scheme;
mod setup;
mod snapshot;
mod summary;
mod tick_loop;
mod unit;

pub use access::VariableRef;
pub use builder::ExecutionBuilder;
pub use limit::Limit;
pub use output_size::{OutputSize, BYTES_PER_VALUE, MAX_ROWS};
pub use plan::AlgebraicLoop;
pub use resume::StatePoints;
pub use run::{Advance, Execution};
pub use setup::{Affine, Timing, UnitId};
pub use snapshot::SystemState;
pub use summary::{RunSummary, UnitSummary};
