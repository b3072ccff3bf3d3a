//! What differs between master algorithms, behind one trait: how units are ordered, when a
//! unit's outputs are used, what initialisation does between entering and leaving
//! initialisation mode, how values move at a tick (steps 1 and 2 of the crate documentation)
//! and what precedes a unit's step. The loop in `tick_loop.rs` is generic over it, so each
//! algorithm gets its own loop with no test of which one it is. A new algorithm is one new
//! file here and one variant of [`Algorithm`](crate::algorithm::Algorithm).

mod default;
mod jacobi;

pub(super) use default::DefaultAlgorithm;
pub(super) use jacobi::Jacobi;

use super::layout::{Link, Part};
use super::member::Member;
use super::plan::FeedthroughOf;
use super::run::Execution;
use super::setup::Connection;
use quadfmi_fmi_import::error::Result;

/// A master algorithm.
pub(super) trait Scheme {
    /// Whether feedthrough outputs are laid out first and read apart, once the unit's inputs
    /// are set at the tick.
    const FEEDTHROUGH_APART: bool;

    /// The part of its outputs a unit gives when its step ended (step 1).
    const READ_AFTER_STEP: Part;

    /// The order in which the units are taken at an instant, and which inputs make an output
    /// one that is read apart (when [`Scheme::FEEDTHROUGH_APART`]).
    fn order(units: &[Member], connections: &[Connection]) -> Result<(Vec<usize>, FeedthroughOf)>;

    /// Every how many ticks the target (of decimation factor `target_factor`) of `link` uses
    /// its source's outputs, and whether it uses them at the stop tick.
    fn use_of(link: &Link, target_factor: u64) -> (u64, bool);

    /// Between entering and leaving initialisation mode at `t0`: start values are set, the
    /// outputs are read and moved until they are consistent.
    fn initialize(ex: &mut Execution, t0: f64) -> Result<()>;

    /// After leaving initialisation mode and reading every output.
    fn after_initialization(ex: &mut Execution);

    /// Step 2 of tick `k` (time `t`; `last` at the stop tick): move values along connections.
    fn exchange(ex: &mut Execution, k: u64, t: f64, last: bool) -> Result<()>;

    /// Before unit `u` steps at time `t`.
    fn before_step(ex: &mut Execution, u: usize, t: f64) -> Result<()>;
}
