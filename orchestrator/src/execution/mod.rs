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
//! - `run`: [`Execution`], the loop, whole or piece by piece; `access`: reading and
//!   writing variables of a paused run; `summary`: what a run reports; `output_size`: how large
//!   its results will be; `limit`: the ranges variables must stay in.

mod access;
mod builder;
mod layout;
mod limit;
mod output_size;
mod plan;
mod recording;
mod run;
mod scheme;
mod summary;
mod unit;

pub use access::VariableRef;
pub use builder::ExecutionBuilder;
pub use limit::Limit;
pub use output_size::{OutputSize, BYTES_PER_VALUE, MAX_ROWS};
pub use plan::AlgebraicLoop;
pub use run::{Advance, Execution};
pub use summary::{RunSummary, UnitSummary};

use crate::variables::{ElementRef, Value};

/// Start, stop, base step and record interval of a run, in seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// Start time.
    pub start: f64,
    /// Stop time; the last step ends exactly here.
    pub stop: f64,
    /// Base step: every period is an integer multiple of it.
    pub base_step: f64,
    /// Interval between recorded rows (a multiple of the base step); `None` records every base step.
    pub record_interval: Option<f64>,
    /// Tolerance handed to FMUs, if any.
    pub tolerance: Option<f64>,
}

/// A unit of a builder, by the order it was added.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct UnitId(usize);

/// An affine transform on a Real connection: the input is `factor * output + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Affine {
    /// Multiplies the output.
    pub factor: f64,
    /// Added after the multiplication.
    pub offset: f64,
}

impl Affine {
    /// Whether this transform leaves every value as it is (factor 1, offset 0).
    pub fn is_identity(&self) -> bool {
        self.factor == 1.0 && self.offset == 0.0
    }

    /// The transformed value, `factor * x + offset` (two roundings, no fused multiply-add).
    #[inline(always)]
    pub fn apply(&self, x: f64) -> f64 {
        self.factor * x + self.offset
    }
}

/// One element connection: output element `output` of unit `source` feeds input element
/// `input` of unit `target`, through `transform` if there is one (`None` copies the value).
#[derive(Debug, Clone, PartialEq)]
struct Connection {
    source: UnitId,
    output: ElementRef,
    target: UnitId,
    input: ElementRef,
    transform: Option<Affine>,
}

/// A start value for one element of a unit's variable.
#[derive(Debug, Clone)]
struct StartValue {
    unit: UnitId,
    element: ElementRef,
    value: Value,
}

/// A recorded element of a unit's variable: one column.
#[derive(Debug, Clone)]
struct Recorded {
    unit: UnitId,
    var: usize,
    element: usize,
}
