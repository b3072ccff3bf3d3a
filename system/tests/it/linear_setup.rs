//! Set-up stays linear in the number of units: initialisation reads each unit's outputs a
//! few times, not once per other unit, with either algorithm (counted on mock units).

use std::sync::{Arc, Mutex};

use quadfmi_fmi_import::description::Causality;
use quadfmi_master::{Algorithm, ExecutionBuilder, MemoryObserver, Observer, Timing};

use crate::mock_slave::{input, output, MockSlave, Var};

const UNITS: usize = 2000;

/// The `get` calls of every unit in a run of one base step.
fn gets(calls: &[Arc<Mutex<Vec<String>>>]) -> usize {
    calls.iter().map(|c| c.lock().expect("lock").iter().filter(|s| s.starts_with("get")).count()).sum()
}

fn run(b: ExecutionBuilder) -> MemoryObserver {
    let exec = b.build().expect("build");
    let mut memory = MemoryObserver::default();
    {
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        exec.run(&mut observers).expect("run");
    }
    memory
}

fn timing() -> Timing {
    Timing { start: 0.0, stop: 0.1, base_step: 0.1, record_interval: None, tolerance: None }
}

/// A chain of `UNITS` units, each giving y = u at once from its input u, the y of one
/// feeding the u of the next, the first a source of y = 7: Jacobi's initialisation moves the
/// 7 one unit per round, and only the unit it reaches changes.
#[test]
fn jacobi_initialisation_of_a_long_chain_reads_each_unit_a_few_times() {
    let mut b = ExecutionBuilder::new(timing(), Algorithm::Jacobi).expect("builder");
    let mut calls = Vec::new();
    for i in 0..UNITS {
        let source = [Var { name: "y", causality: Causality::Output, depends_on: &[], start: 7.0 }];
        let link = [input("u"), output("y", &["u"])];
        let vars: &[Var] = if i == 0 { &source } else { &link };
        let get: crate::mock_slave::GetFn = if i == 0 { Box::new(|_| {}) } else { Box::new(|v| v[1] = v[0]) };
        let unit = MockSlave::new(&format!("u{i}"), vars, Box::new(|_, _, _| Ok(())), get);
        calls.push(unit.calls.clone());
        b.add_slave(Box::new(unit), 0.1).expect("add");
    }
    for i in 1..UNITS {
        b.connect(&format!("u{}.y", i - 1), &format!("u{i}.u")).expect("connect");
    }
    b.record(&format!("u{}.y", UNITS - 1)).expect("record");
    let rows = run(b);
    // The N rounds carried the first unit's value down the whole chain, as libcosim's do.
    assert_eq!(rows.series(&format!("u{}.y", UNITS - 1)).expect("y")[0], 7.0);
    // Two reads in the rounds (the first, and the one its input changed), one after
    // initialisation, one after the step, where reading every unit in every round made
    // UNITS per unit.
    assert!(gets(&calls) <= 4 * UNITS, "{} reads of {UNITS} units", gets(&calls));
}

/// Units without connections, one of which gives NaN: the default algorithm's sweeps end
/// when the outputs are the same bits, NaN included.
#[test]
fn default_initialisation_settles_on_a_nan_output() {
    for algorithm in [Algorithm::Default, Algorithm::Jacobi] {
        let mut b = ExecutionBuilder::new(timing(), algorithm).expect("builder");
        let mut calls = Vec::new();
        for i in 0..UNITS {
            let start = if i == 0 { f64::NAN } else { 1.0 };
            let vars = [Var { name: "y", causality: Causality::Output, depends_on: &[], start }];
            let unit = MockSlave::new(&format!("u{i}"), &vars, Box::new(|_, _, _| Ok(())), Box::new(|_| {}));
            calls.push(unit.calls.clone());
            b.add_slave(Box::new(unit), 0.1).expect("add");
        }
        b.record_all_outputs().expect("record");
        let rows = run(b);
        assert!(rows.series("u0.y").expect("y")[0].is_nan());
        assert!(gets(&calls) <= 5 * UNITS, "{algorithm:?}: {} reads of {UNITS} units", gets(&calls));
    }
}
