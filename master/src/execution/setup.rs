//! What a run is set up from: its timing, its units' ids, the connections between them (with
//! their affine transforms), the start values and the recorded elements.

use quadfmi_fmi_import::variables::{ElementRef, Value};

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
pub struct UnitId(pub(super) usize);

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
pub(super) struct Connection {
    pub(super) source: UnitId,
    pub(super) output: ElementRef,
    pub(super) target: UnitId,
    pub(super) input: ElementRef,
    pub(super) transform: Option<Affine>,
}

/// A start value for one element of a unit's variable.
#[derive(Debug, Clone)]
pub(super) struct StartValue {
    pub(super) unit: UnitId,
    pub(super) element: ElementRef,
    pub(super) value: Value,
}

/// A recorded element of a unit's variable: one column.
#[derive(Debug, Clone)]
pub(super) struct Recorded {
    pub(super) unit: UnitId,
    pub(super) var: usize,
    pub(super) element: usize,
}
