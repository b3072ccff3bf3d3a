//! libcosim's fixed-step algorithm: every due unit steps with the inputs it holds (Jacobi),
//! and a value crosses a connection only at ticks that are multiples of the lcm of the
//! periods of both ends. Initialisation: N rounds (N = number of units) of "set inputs, get
//! outputs" for every unit, each followed by a transfer along every connection.

use super::Scheme;
use crate::error::Result;
use crate::execution::builder::Member;
use crate::execution::layout::{transfer, Link, Part};
use crate::execution::plan::FeedthroughOf;
use crate::execution::run::Execution;
use crate::execution::Connection;

/// The Jacobi algorithm.
pub(in crate::execution) struct Jacobi;

impl Jacobi {
    /// Copies every connection's value (with `tick`, only those due then).
    #[inline(always)]
    fn transfer_all(ex: &mut Execution, tick: Option<u64>) {
        for u in 0..ex.units.len() {
            ex.units[u].inputs_changed |= transfer(&ex.links[u], &ex.outputs, &mut ex.inputs[u], tick);
        }
    }
}

impl Scheme for Jacobi {
    const FEEDTHROUGH_APART: bool = false;
    const READ_AFTER_STEP: Part = Part::All;

    fn order(units: &[Member], _: &[Connection]) -> Result<(Vec<usize>, FeedthroughOf)> {
        Ok(((0..units.len()).collect(), FeedthroughOf::ConnectedInputs))
    }

    fn use_of(link: &Link, _: u64) -> (u64, bool) {
        (link.lcm, false)
    }

    fn initialize(ex: &mut Execution, t0: f64) -> Result<()> {
        let n = ex.units.len();
        for _ in 0..n {
            for u in 0..n {
                ex.set_inputs(u, t0)?;
                ex.read_outputs(u, Part::All, t0)?;
            }
            Jacobi::transfer_all(ex, None);
        }
        Ok(())
    }

    fn after_initialization(ex: &mut Execution) {
        Jacobi::transfer_all(ex, None);
    }

    #[inline(always)]
    fn exchange(ex: &mut Execution, k: u64, _: f64, _: bool) -> Result<()> {
        Jacobi::transfer_all(ex, Some(k));
        Ok(())
    }

    #[inline(always)]
    fn before_step(ex: &mut Execution, u: usize, t: f64) -> Result<()> {
        ex.set_inputs(u, t)
    }
}
