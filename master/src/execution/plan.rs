//! The plan of the default algorithm: the direct-feedthrough graph of a system, its
//! topological order (who is evaluated before whom within an instant) and the algebraic loops
//! that forbid one. The graph has a node per connected (unit, variable); edges follow the
//! connections and the FMUs' declared output dependencies.

use std::collections::{BTreeSet, HashMap};

use super::member::Member;
use super::setup::Connection;
use quadfmi_fmi_import::description::Causality;

/// An algebraic loop: the connections on it (indices in the order they were made) and a
/// sentence naming its variables or instances.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AlgebraicLoop {
    /// The connections on the loop, by the order they were added.
    pub connections: Vec<usize>,
    /// What the loop is, variable by variable.
    pub message: String,
}

/// Which inputs make an output a feedthrough output, read once its unit's inputs are set at
/// an instant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(in crate::execution) enum FeedthroughOf {
    /// Any input, connected or not: a caller running the execution piece by piece may write
    /// an unconnected input between the pieces, and the unit's outputs must show it before
    /// its consumers take them. (In a run without such writes the values read are the same.)
    AnyInput,
    /// Only connected inputs: when ordering by any input would put units in a cycle.
    ConnectedInputs,
}

/// Whether output `output` (a variable index) of `unit` depends directly on one of the inputs
/// that `of` counts; `into` holds the connections into each unit.
pub(super) fn is_feedthrough(
    members: &[Member],
    into: &[Vec<usize>],
    connections: &[Connection],
    unit: usize,
    output: usize,
    of: FeedthroughOf,
) -> bool {
    let md = members[unit].description();
    match of {
        FeedthroughOf::AnyInput => md.output_depends_on_an_input(output),
        FeedthroughOf::ConnectedInputs => {
            into[unit].iter().any(|&c| md.output_depends_on(output, connections[c].input.var))
        }
    }
}

/// The connections into each of `n` units, by index.
pub(super) fn connections_into(n: usize, connections: &[Connection]) -> Vec<Vec<usize>> {
    let mut into = vec![Vec::new(); n];
    for (i, c) in connections.iter().enumerate() {
        into[c.target.0].push(i);
    }
    into
}

/// A node of the direct-feedthrough graph: a connected variable of a unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct Node {
    unit: usize,
    var: usize,
}

/// The order in which the default algorithm evaluates units within an instant, with the
/// inputs that make outputs feedthrough ones (any, unless that orders units in a cycle), or
/// the loop that forbids one.
pub(super) fn evaluation_order(
    members: &[Member],
    connections: &[Connection],
) -> Result<(Vec<usize>, FeedthroughOf), AlgebraicLoop> {
    let into = connections_into(members.len(), connections);
    let mut node_of: HashMap<Node, usize> = HashMap::new();
    let mut nodes: Vec<Node> = Vec::new();
    let mut node = |key: Node, nodes: &mut Vec<Node>| -> usize {
        *node_of.entry(key).or_insert_with(|| {
            nodes.push(key);
            nodes.len() - 1
        })
    };
    let mut edges: Vec<BTreeSet<usize>> = Vec::new();
    let mut edge_connection: HashMap<(usize, usize), usize> = HashMap::new();
    for (ci, c) in connections.iter().enumerate() {
        let a = node(Node { unit: c.source.0, var: c.output.var }, &mut nodes);
        let b = node(Node { unit: c.target.0, var: c.input.var }, &mut nodes);
        edges.resize(nodes.len(), BTreeSet::new());
        edges[a].insert(b);
        edge_connection.entry((a, b)).or_insert(ci);
    }
    // Within a unit, an input node feeds the output nodes that depend on it.
    let mut nodes_of_unit: Vec<Vec<usize>> = vec![Vec::new(); members.len()];
    for (i, n) in nodes.iter().enumerate() {
        nodes_of_unit[n.unit].push(i);
    }
    // From each output's listed dependencies, so that the work is the number of edges rather
    // than inputs × outputs.
    for unit_nodes in &nodes_of_unit {
        let Some(&first) = unit_nodes.first() else { continue };
        let u = nodes[first].unit;
        let md = members[u].description();
        let is_input = |i: usize| md.variables[nodes[i].var].causality == Causality::Input;
        let inputs: Vec<usize> = unit_nodes.iter().copied().filter(|&i| is_input(i)).collect();
        for &j in unit_nodes {
            let out = nodes[j].var;
            if md.variables[out].causality != Causality::Output {
                continue;
            }
            match md.output_dependencies(out) {
                None => inputs.iter().for_each(|&i| {
                    edges[i].insert(j);
                }),
                Some(deps) => {
                    for &d in deps {
                        if let Some(&i) = node_of.get(&Node { unit: u, var: d }).filter(|&&i| is_input(i)) {
                            edges[i].insert(j);
                        }
                    }
                }
            }
        }
    }
    let adjacency: Vec<Vec<usize>> = edges.iter().map(|s| s.iter().copied().collect()).collect();
    if let Some(cycle) = find_cycle(&adjacency) {
        let mut involved = Vec::new();
        let mut names = Vec::new();
        for (k, &n) in cycle.iter().enumerate() {
            let Node { unit: u, var } = nodes[n];
            names.push(format!("{}.{}", members[u].name(), members[u].description().variables[var].name));
            let next = cycle[(k + 1) % cycle.len()];
            if let Some(&ci) = edge_connection.get(&(n, next)) {
                involved.push(ci);
            }
        }
        names.push(names[0].clone());
        return Err(AlgebraicLoop {
            connections: involved,
            message: format!("algebraic loop between direct-feedthrough outputs: {}", names.join(" -> ")),
        });
    }
    unit_order(members, connections, &into, FeedthroughOf::AnyInput)
        .map(|order| (order, FeedthroughOf::AnyInput))
        .or_else(|_| {
            unit_order(members, connections, &into, FeedthroughOf::ConnectedInputs)
                .map(|order| (order, FeedthroughOf::ConnectedInputs))
        })
}

/// A topological order of the unit-level graph, u -> v when a feedthrough output of u (as `of`
/// counts them) feeds v, or the cycle in it.
fn unit_order(
    members: &[Member],
    connections: &[Connection],
    into: &[Vec<usize>],
    of: FeedthroughOf,
) -> Result<Vec<usize>, AlgebraicLoop> {
    let mut unit_edges: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); members.len()];
    let mut unit_connection: HashMap<(usize, usize), usize> = HashMap::new();
    for (ci, c) in connections.iter().enumerate() {
        let (s, t) = (c.source.0, c.target.0);
        if s != t && is_feedthrough(members, into, connections, s, c.output.var, of) {
            unit_edges[s].insert(t);
            unit_connection.entry((s, t)).or_insert(ci);
        }
    }
    let adjacency: Vec<Vec<usize>> = unit_edges.iter().map(|s| s.iter().copied().collect()).collect();
    topological_order(&adjacency).map_err(|cycle| {
        let names: Vec<&str> = cycle.iter().map(|&u| members[u].name()).collect();
        AlgebraicLoop {
            connections: (0..cycle.len()).filter_map(|k| unit_connection.get(&(cycle[k], cycle[(k + 1) % cycle.len()])).copied()).collect(),
            message: format!(
                "instances {} feed each other through direct-feedthrough outputs; the default algorithm cannot order them (use jacobi)",
                names.join(", ")
            ),
        }
    })
}

/// A topological order of the directed graph `edges` (adjacency lists), or one cycle in it.
/// Among nodes that are ready, lower indices come first, so the order is deterministic.
fn topological_order(edges: &[Vec<usize>]) -> Result<Vec<usize>, Vec<usize>> {
    let n = edges.len();
    let mut indegree = vec![0usize; n];
    for targets in edges {
        for &t in targets {
            indegree[t] += 1;
        }
    }
    let mut ready: BTreeSet<usize> = (0..n).filter(|&i| indegree[i] == 0).collect();
    let mut order = Vec::with_capacity(n);
    while let Some(&node) = ready.iter().next() {
        ready.remove(&node);
        order.push(node);
        for &t in &edges[node] {
            indegree[t] -= 1;
            if indegree[t] == 0 {
                ready.insert(t);
            }
        }
    }
    if order.len() == n {
        Ok(order)
    } else {
        Err(find_cycle(edges).unwrap_or_default())
    }
}

/// One cycle of the graph as a node sequence (first node not repeated), if there is one.
fn find_cycle(edges: &[Vec<usize>]) -> Option<Vec<usize>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Active,
        Done,
    }
    let n = edges.len();
    let mut mark = vec![Mark::New; n];
    for root in 0..n {
        if mark[root] != Mark::New {
            continue;
        }
        // Iterative DFS with an explicit path, to report the cycle.
        let mut stack: Vec<(usize, usize)> = vec![(root, 0)];
        mark[root] = Mark::Active;
        while let Some(&mut (node, ref mut next)) = stack.last_mut() {
            if let Some(&t) = edges[node].get(*next) {
                *next += 1;
                match mark[t] {
                    Mark::New => {
                        mark[t] = Mark::Active;
                        stack.push((t, 0));
                    }
                    Mark::Active => {
                        let start = stack.iter().position(|&(v, _)| v == t).unwrap_or(0);
                        return Some(stack[start..].iter().map(|&(v, _)| v).collect());
                    }
                    Mark::Done => {}
                }
            } else {
                mark[node] = Mark::Done;
                stack.pop();
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_respects_edges_and_cycles_are_reported() {
        // 2 -> 0 -> 1
        let edges = vec![vec![1], vec![], vec![0]];
        assert_eq!(topological_order(&edges), Ok(vec![2, 0, 1]));
        let cyclic = vec![vec![1], vec![2], vec![0], vec![]];
        let cycle = topological_order(&cyclic).expect_err("cycle");
        assert_eq!(cycle.len(), 3);
        assert!(find_cycle(&edges).is_none());
    }
}
