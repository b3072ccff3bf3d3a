//! libcosim's fixed-step algorithm: every due unit steps with the inputs it holds (Jacobi),
//! and a value crosses a connection only at ticks that are multiples of the lcm of the
//! periods of both ends. Initialisation: N rounds (N = number of units) of "set inputs, get
//! outputs" for every unit, each followed by a transfer along every connection; a round
//! after the first takes only the units whose inputs the one before changed.

use super::Scheme;
use crate::execution::layout::{transfer, Link, Part};
use crate::execution::member::Member;
use crate::execution::plan::FeedthroughOf;
use crate::execution::run::Execution;
use crate::execution::setup::Connection;
use quadfmi_fmi_import::error::Result;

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
        // A unit whose inputs did not change since its last read would give the same outputs,
        // so each round takes only the units whose inputs the last transfer changed: the
        // values of libcosim's N full rounds, in time linear in the units when they settle
        // (N full rounds of 10^5 units are 10^10 reads).
        let n = ex.units.len();
        let mut round: Vec<usize> = (0..n).collect();
        let mut seen = vec![false; n];
        for _ in 0..n {
            if round.is_empty() {
                break;
            }
            for &u in &round {
                ex.set_inputs(u, t0)?;
                ex.read_outputs(u, Part::All, t0)?;
            }
            // Only the targets of the units just read can get a new value.
            let mut targets = Vec::new();
            for &u in &round {
                for &t in &ex.targets[u] {
                    if !std::mem::replace(&mut seen[t], true) {
                        targets.push(t);
                    }
                }
            }
            targets.sort_unstable();
            round.clear();
            for t in targets {
                seen[t] = false;
                if transfer(&ex.links[t], &ex.outputs, &mut ex.inputs[t], None) {
                    ex.units[t].inputs_changed = true;
                    round.push(t);
                }
            }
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
