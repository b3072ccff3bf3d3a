//! The independent parts of a run: the connected components of its units, joined by
//! connections in either direction. Nothing passes between two components, so each can be
//! stepped on its own for many ticks at a time (its units stay in cache while they step) and
//! on a thread of its own; only the recorded rows, the limits and the end of the run join
//! them again (see `apart.rs`).
//!
//! A component is an [`Execution`] of its own: its units' order, links, targets, event ticks
//! and recorded columns, renumbered, are laid out once when the run is built; its units and
//! their buffers are moved into it for a stretch of the run and back afterwards, so that
//! reading and writing values of a paused run, initialisation and termination see one run.

use super::apart::{Rows, Stretch};
use super::layout::{Columns, Ports};
use super::pool::Pool;
use super::run::Execution;
use super::unit::{EventTicks, Unit};
use crate::column_names::ColumnNames;

/// The units of each connected component (ascending), in the order of their first unit, and
/// the component of each unit.
pub(super) fn connected_components(targets: &[Vec<usize>]) -> (Vec<Vec<usize>>, Vec<usize>) {
    let n = targets.len();
    // Union-find with path halving: connections are few per unit, the components many.
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut u: usize) -> usize {
        while parent[u] != u {
            parent[u] = parent[parent[u]];
            u = parent[u];
        }
        u
    }
    for (source, ts) in targets.iter().enumerate() {
        for &t in ts {
            let (a, b) = (root(&mut parent, source), root(&mut parent, t));
            if a != b {
                parent[a.max(b)] = a.min(b);
            }
        }
    }
    let mut index_of_root = vec![usize::MAX; n];
    let mut members: Vec<Vec<usize>> = Vec::new();
    let mut component_of = vec![0; n];
    for (u, component) in component_of.iter_mut().enumerate() {
        let r = root(&mut parent, u);
        if index_of_root[r] == usize::MAX {
            index_of_root[r] = members.len();
            members.push(Vec::new());
        }
        *component = index_of_root[r];
        members[index_of_root[r]].push(u);
    }
    (members, component_of)
}

/// The components of a run with more than one, laid out; where each value of the whole row
/// and each limited value is found in a component's row.
pub(super) struct Components {
    /// Each component in a stretch of its own, its units and their buffers moved out (see
    /// [`Components::take_units`]), on the threads that step them.
    pub(super) pool: Pool<Stretch>,
    /// The rows of each component's last stretch, joined while the next one steps.
    pub(super) joined: Vec<Rows>,
    /// The units of each component, ascending.
    pub(super) members: Vec<Vec<usize>>,
    pub(super) component_of: Vec<usize>,
    /// For each value of the whole row: its component and its place in that component's row.
    pub(super) row_map: Vec<(usize, usize)>,
    /// For each limit: its component and the place of its value in that component's row (after
    /// the recorded values).
    pub(super) limit_map: Vec<(usize, usize)>,
}

impl Components {
    /// The components of `ex`, laid out from its built state; `None` when it has only one
    /// (which then runs as a whole, as it would apart).
    pub(super) fn of(ex: &Execution, threads: usize) -> Option<Components> {
        let (members, component_of) = connected_components(&ex.targets);
        if members.len() < 2 {
            return None;
        }
        let mut local = vec![0; ex.units.len()];
        for m in &members {
            for (i, &u) in m.iter().enumerate() {
                local[u] = i;
            }
        }
        // Each component's order is the run's, restricted to it (one pass over the run's).
        let mut orders = vec![Vec::new(); members.len()];
        for &u in &ex.order {
            orders[component_of[u]].push(local[u]);
        }
        let mut parts: Vec<Execution> =
            members.iter().zip(orders).map(|(m, order)| skeleton(ex, m, &local, order)).collect();
        let mut widths = vec![0usize; members.len()];
        let mut row_map = Vec::with_capacity(ex.row.len());
        for c in &ex.columns {
            let p = component_of[c.unit];
            parts[p].columns.push(Columns { unit: local[c.unit], ..*c });
            row_map.extend((0..c.len).map(|i| (p, widths[p] + i)));
            widths[p] += c.len;
        }
        // Limited values follow the recorded ones in a component's row: the whole run checks
        // them in its own order, as it would at each row.
        let mut limit_map = Vec::with_capacity(ex.limits.len());
        for l in &ex.limits {
            let p = component_of[l.at.unit];
            parts[p].columns.push(Columns { unit: local[l.at.unit], ..l.at });
            limit_map.push((p, widths[p]));
            widths[p] += 1;
        }
        for (part, w) in parts.iter_mut().zip(&widths) {
            part.row = vec![0.0; *w];
        }
        let pinned: Vec<bool> = members
            .iter()
            .map(|m| {
                m.iter().any(|&u| {
                    ex.units[u]
                        .slave
                        .description()
                        .co_simulation
                        .as_ref()
                        .is_some_and(|c| c.only_one_instance_per_process)
                })
            })
            .collect();
        let joined = parts.iter().map(|p| Rows::new(p.row.len())).collect();
        let pool = Pool::new(parts.into_iter().map(Stretch::new).collect(), &pinned, threads, Stretch::run);
        Some(Components { pool, joined, members, component_of, row_map, limit_map })
    }

    /// Moves the units of `ex` and their buffers into the components.
    pub(super) fn take_units(&mut self, ex: &mut Execution) {
        let units = std::mem::take(&mut ex.units);
        let inputs = std::mem::take(&mut ex.inputs);
        let outputs = std::mem::take(&mut ex.outputs);
        let extras = std::mem::take(&mut ex.extras);
        let mut stretches: Vec<_> = (0..self.pool.len()).map(|p| self.pool.slot(p)).collect();
        for (u, (((unit, i), o), e)) in units.into_iter().zip(inputs).zip(outputs).zip(extras).enumerate() {
            let part = &mut stretches[self.component_of[u]].part;
            part.units.push(unit);
            part.inputs.push(i);
            part.outputs.push(o);
            part.extras.push(e);
        }
    }

    /// Moves the units and their buffers back into `ex`, in their order.
    pub(super) fn give_units(&mut self, ex: &mut Execution) {
        type Taken =
            (std::vec::IntoIter<Unit>, std::vec::IntoIter<Ports>, std::vec::IntoIter<Ports>, std::vec::IntoIter<Ports>);
        let mut taken: Vec<Taken> = (0..self.pool.len())
            .map(|p| {
                let p = &mut self.pool.slot(p).part;
                (
                    std::mem::take(&mut p.units).into_iter(),
                    std::mem::take(&mut p.inputs).into_iter(),
                    std::mem::take(&mut p.outputs).into_iter(),
                    std::mem::take(&mut p.extras).into_iter(),
                )
            })
            .collect();
        let n = self.component_of.len();
        for u in 0..n {
            let (units, inputs, outputs, extras) = &mut taken[self.component_of[u]];
            // Each component holds exactly its members, in order.
            if let (Some(unit), Some(i), Some(o), Some(e)) =
                (units.next(), inputs.next(), outputs.next(), extras.next())
            {
                ex.units.push(unit);
                ex.inputs.push(i);
                ex.outputs.push(o);
                ex.extras.push(e);
            }
        }
    }
}

/// Component `members` of `ex` as an execution of its own, without its units, taking its
/// units in `order`: `local` gives each unit's index within its component.
fn skeleton(ex: &Execution, members: &[usize], local: &[usize], order: Vec<usize>) -> Execution {
    let links = members
        .iter()
        .map(|&u| {
            let mut links = ex.links[u].clone();
            links.iter_mut().for_each(|l| l.src = local[l.src]);
            links
        })
        .collect();
    let targets = members.iter().map(|&u| ex.targets[u].iter().map(|&t| local[t]).collect()).collect();
    let mut periods = std::collections::BTreeSet::from([ex.record_factor]);
    let mut every_tick = Vec::new();
    for (i, &u) in members.iter().enumerate() {
        let unit = &ex.units[u];
        if unit.factor == 1 {
            periods.extend(&unit.wanted_every);
            every_tick.push(i);
        } else {
            periods.insert(unit.factor);
        }
    }
    Execution {
        timing: ex.timing,
        loops: ex.loops,
        clock: ex.clock,
        stop_tick: ex.stop_tick,
        record_factor: ex.record_factor,
        events: EventTicks { periods: periods.into_iter().collect(), every_tick },
        units: Vec::with_capacity(members.len()),
        order,
        inputs: Vec::with_capacity(members.len()),
        outputs: Vec::with_capacity(members.len()),
        extras: Vec::with_capacity(members.len()),
        starts: Vec::new(),
        links,
        targets,
        columns: Vec::new(),
        column_names: ColumnNames::new(),
        limits: Vec::new(),
        row: Vec::new(),
        output_size: ex.output_size,
        connected: Default::default(),
        stage: Default::default(),
        components: None,
        run_id: ex.run_id,
    }
}

#[cfg(test)]
mod tests {
    use super::connected_components;

    #[test]
    fn units_joined_in_either_direction_share_a_component_and_lone_units_have_their_own() {
        // 0 -> 2, 3 -> 0 (so 0, 2, 3 together), 1 alone, 4 <-> 5, 6 alone.
        let targets = vec![vec![2], vec![], vec![], vec![0], vec![5], vec![4], vec![]];
        let (members, of) = connected_components(&targets);
        assert_eq!(members, vec![vec![0, 2, 3], vec![1], vec![4, 5], vec![6]]);
        assert_eq!(of, vec![0, 1, 0, 0, 2, 2, 3]);
        // A chain closed only through its last link is one component.
        let chain = vec![vec![], vec![0], vec![1], vec![2]];
        assert_eq!(connected_components(&chain).0, vec![vec![0, 1, 2, 3]]);
    }
}
