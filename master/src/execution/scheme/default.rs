//! The default algorithm: at each instant, due units take their inputs in topological order
//! of the direct-feedthrough graph and give their feedthrough outputs at once, so that a
//! sampled controller feeding a plant acts without delay; then every due unit steps.

use super::Scheme;
use crate::execution::layout::{Link, Part};
use crate::execution::member::Member;
use crate::execution::plan::{self, FeedthroughOf};
use crate::execution::run::Execution;
use crate::execution::setup::Connection;
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};

/// The default algorithm.
pub(in crate::execution) struct DefaultAlgorithm;

impl Scheme for DefaultAlgorithm {
    const FEEDTHROUGH_APART: bool = true;
    const READ_AFTER_STEP: Part = Part::Rest;

    fn order(units: &[Member], connections: &[Connection]) -> Result<(Vec<usize>, FeedthroughOf)> {
        plan::evaluation_order(units, connections).map_err(|l| Error::new(ErrorKind::AlgebraicLoop, l.message))
    }

    fn use_of(_: &Link, target_factor: u64) -> (u64, bool) {
        (target_factor, true)
    }

    fn initialize(ex: &mut Execution, t0: f64) -> Result<()> {
        // Sweep in dependency order until outputs settle (one sweep when declared dependencies
        // are complete; more when an FMU says "depends on everything").
        for sweep in 0..ex.units.len().max(1) {
            let before: Vec<Vec<f64>> = ex.outputs.iter().map(|p| p.f.values.clone()).collect();
            for k in 0..ex.order.len() {
                let u = ex.order[k];
                ex.exchange_into(u, None)?;
                ex.read_outputs(u, Part::All, t0)?;
            }
            // A NaN that stays the same bits is settled too: else every sweep would run.
            let same = |a: &f64, b: &f64| a == b || a.to_bits() == b.to_bits();
            let settled =
                ex.outputs.iter().zip(&before).all(|(p, b)| p.f.values.iter().zip(b).all(|(a, b)| same(a, b)));
            if sweep > 0 && settled {
                break;
            }
        }
        Ok(())
    }

    fn after_initialization(_: &mut Execution) {}

    #[inline(always)]
    fn exchange(ex: &mut Execution, k: u64, t: f64, last: bool) -> Result<()> {
        for i in 0..ex.order.len() {
            let u = ex.order[i];
            if ex.units[u].is_due(k, last) {
                ex.exchange_into(u, Some((k, t)))?;
            }
        }
        Ok(())
    }

    #[inline(always)]
    fn before_step(_: &mut Execution, _: usize, _: f64) -> Result<()> {
        Ok(())
    }
}

impl Execution {
    /// One unit: copy its connected inputs, set them, read its feedthrough outputs (if
    /// anything uses them before the unit's next step ends). `tick` is the tick and its time
    /// while stepping, `None` in initialisation.
    #[inline(always)]
    fn exchange_into(&mut self, u: usize, tick: Option<(u64, f64)>) -> Result<()> {
        let t = tick.map_or(self.timing.start, |(_, t)| t);
        self.transfer_all_into(u);
        self.set_inputs(u, t)?;
        if let Some((k, _)) = tick {
            if self.outputs[u].has(Part::Feedthrough) && self.units[u].outputs_wanted(k, self.stop_tick) {
                self.read_outputs(u, Part::Feedthrough, t)?;
            }
        }
        Ok(())
    }
}
