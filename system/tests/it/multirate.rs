//! Multi-rate semantics of both algorithms against hand-written loops of the documented
//! timelines, with mock units (no FMUs).

use quadfmi_fmi_import::description::Causality;
use quadfmi_fmi_import::ErrorKind;
use quadfmi_master::{Algorithm, ExecutionBuilder, MemoryObserver, Observer, Timing};

use crate::mock_slave::{input, output, MockSlave, Var};

const H: f64 = 0.01;
const K: f64 = 2.0;
const X0: f64 = 1.0;
const TICKS: usize = 30;

/// The time of tick `k` as the master computes it (integer nanoseconds, one division); step
/// sizes are differences of these, so hand loops use the same doubles.
fn tk(k: usize) -> f64 {
    (k as i64 * 10_000_000) as f64 / 1e9
}

fn timing() -> Timing {
    Timing { start: 0.0, stop: TICKS as f64 * H, base_step: H, record_interval: None, tolerance: None }
}

/// Plant: x' = u, forward Euler, output y = x (no feedthrough).
fn plant() -> MockSlave {
    let vars = [input("u"), Var { name: "y", causality: Causality::Output, depends_on: &[], start: X0 }];
    MockSlave::new(
        "plant",
        &vars,
        Box::new(|_t, h, v| {
            v[1] += h * v[0];
            Ok(())
        }),
        Box::new(|_| {}),
    )
}

/// Controller sampled every 3 base steps: u = -K x, computed directly from its input.
fn controller() -> MockSlave {
    MockSlave::new(
        "ctrl",
        &[input("x"), output("u", &["x"])],
        Box::new(|_, _, _| Ok(())),
        Box::new(|v| v[1] = -K * v[0]),
    )
}

fn run(algorithm: Algorithm) -> MemoryObserver {
    let mut b = ExecutionBuilder::new(timing(), algorithm).expect("builder");
    b.add_slave(Box::new(plant()), H).expect("plant");
    b.add_slave(Box::new(controller()), 3.0 * H).expect("ctrl");
    b.connect("plant.y", "ctrl.x").expect("connect");
    b.connect("ctrl.u", "plant.u").expect("connect");
    b.record("plant.y").expect("record");
    b.record("plant.u").expect("record");
    let exec = b.build().expect("build");
    let mut memory = MemoryObserver::default();
    {
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        exec.run(&mut observers).expect("run");
    }
    memory
}

#[test]
fn default_algorithm_sampled_controller_acts_without_delay() {
    // Hand loop: at ticks that are multiples of 3 the controller sees x_k and its output
    // reaches the plant before the plant steps; in between the plant holds u.
    let mut x = X0;
    let mut u = 0.0;
    let mut expected_x = Vec::new();
    let mut expected_u = Vec::new();
    for k in 0..=TICKS {
        if k % 3 == 0 {
            u = -K * x;
        }
        expected_x.push(x);
        expected_u.push(u);
        x += (tk(k + 1) - tk(k)) * u;
    }
    let rows = run(Algorithm::Default);
    assert_eq!(rows.series("plant.y").expect("y"), expected_x);
    assert_eq!(rows.series("plant.u").expect("u"), expected_u);
    assert_eq!(rows.times.len(), TICKS + 1);
    assert_eq!(*rows.times.last().expect("t"), 0.3);
}

#[test]
fn jacobi_transfers_only_at_common_instants() {
    // Hand loop of libcosim's fixed-step algorithm: the controller's input is set when it
    // steps (ticks 0, 3, 6, ...) and its output (computed from that input) crosses to the plant
    // at the next common instant, so u over [3m, 3m+3) is -K x_{3(m-1)}; initialisation gives
    // -K x_0 for the first period.
    let mut xs = vec![X0];
    for k in 0..TICKS {
        let m = k / 3;
        let u = if m == 0 { -K * X0 } else { -K * xs[3 * (m - 1)] };
        let x = xs[k] + (tk(k + 1) - tk(k)) * u;
        xs.push(x);
    }
    let rows = run(Algorithm::Jacobi);
    assert_eq!(rows.series("plant.y").expect("y"), xs);
    // The default algorithm gives a different (undelayed) trajectory.
    assert_ne!(run(Algorithm::Default).series("plant.y").expect("y"), xs);
}

#[test]
fn slow_outputs_reach_fast_units_only_when_the_slow_step_has_ended() {
    // A ramp s' = 1 stepping every 2 base steps feeds a fast unit stepping every base step.
    for algorithm in [Algorithm::Default, Algorithm::Jacobi] {
        let mut b = ExecutionBuilder::new(timing(), algorithm).expect("builder");
        let ramp = MockSlave::new(
            "ramp",
            &[output("s", &[])],
            Box::new(|_, h, v| {
                v[0] += h;
                Ok(())
            }),
            Box::new(|_| {}),
        );
        let sink = MockSlave::new("sink", &[input("s")], Box::new(|_, _, _| Ok(())), Box::new(|_| {}));
        b.add_slave(Box::new(ramp), 2.0 * H).expect("ramp");
        b.add_slave(Box::new(sink), H).expect("sink");
        b.connect("ramp.s", "sink.s").expect("connect");
        b.record("sink.s").expect("record");
        b.record("ramp.s").expect("record");
        let mut memory = MemoryObserver::default();
        {
            let mut observers: [&mut dyn Observer; 1] = [&mut memory];
            b.build().expect("build").run(&mut observers).expect("run");
        }
        let seen = memory.series("sink.s").expect("sink");
        let source = memory.series("ramp.s").expect("ramp");
        for k in 0..=TICKS {
            // The ramp's value at its last completed step, 2*floor(k/2) base steps.
            let held = (0..(k / 2)).fold(0.0, |s, m| s + (tk(2 * m + 2) - tk(2 * m)));
            assert_eq!(source[k], held, "{algorithm:?} ramp at tick {k}");
            assert_eq!(seen[k], held, "{algorithm:?} sink at tick {k}");
        }
    }
}

#[test]
fn default_algorithm_call_order_at_one_instant() {
    let p = plant();
    let c = controller();
    let (pc, cc) = (p.calls.clone(), c.calls.clone());
    let t = Timing { start: 0.0, stop: 6.0 * H, base_step: H, record_interval: None, tolerance: None };
    let mut b = ExecutionBuilder::new(t, Algorithm::Default).expect("builder");
    b.add_slave(Box::new(p), H).expect("plant");
    b.add_slave(Box::new(c), 3.0 * H).expect("ctrl");
    b.connect("plant.y", "ctrl.x").expect("connect");
    b.connect("ctrl.u", "plant.u").expect("connect");
    b.build().expect("build").run(&mut []).expect("run");
    let pc = pc.lock().expect("lock").clone();
    let cc = cc.lock().expect("lock").clone();
    // After initialisation (which ends reading every output), tick 0: the inputs are those
    // initialisation set, so nothing is set again; the controller's feedthrough output is
    // read and everything steps. Ticks 1 and 2: nobody uses the plant's output before tick 3,
    // so the plant only steps. Tick 3: the plant's output is read, then the controller comes
    // first (set x, get feedthrough u), then the plant (set u), then the steps.
    let p_after: Vec<&str> = pc.iter().skip_while(|s| *s != "exit").skip(2).take(6).map(String::as_str).collect();
    assert_eq!(p_after, ["step 0", "step 0.01", "step 0.02", "get y", "set u", "step 0.03"]);
    let c_after: Vec<&str> = cc.iter().skip_while(|s| *s != "exit").skip(2).take(5).map(String::as_str).collect();
    assert_eq!(c_after, ["get u", "step 0", "set x", "get u", "step 0.03"]);
}

#[test]
fn algebraic_loop_is_reported_not_delayed() {
    let a = MockSlave::new("a", &[input("u"), output("y", &["u"])], Box::new(|_, _, _| Ok(())), Box::new(|_| {}));
    let b2 = MockSlave::new("b", &[input("u"), output("y", &["u"])], Box::new(|_, _, _| Ok(())), Box::new(|_| {}));
    let mut b = ExecutionBuilder::new(timing(), Algorithm::Default).expect("builder");
    b.add_slave(Box::new(a), H).expect("a");
    b.add_slave(Box::new(b2), H).expect("b");
    b.connect("a.y", "b.u").expect("connect");
    b.connect("b.y", "a.u").expect("connect");
    let quadfmi_master::AlgebraicLoop { connections: involved, message } = b.algebraic_loop().expect("loop");
    assert_eq!(involved.len(), 2);
    assert!(message.contains("a.y") && message.contains("b.y"), "{message}");
    let e = b.build().err().expect("loop error");
    assert_eq!(e.kind(), ErrorKind::AlgebraicLoop);
}

#[test]
fn a_failing_unit_stops_the_run_and_the_rows_so_far_are_kept() {
    let failing = MockSlave::new(
        "bad",
        &[output("y", &[])],
        Box::new(|t, _, v| {
            v[0] = t;
            if t >= 0.1 - 1e-12 {
                Err(quadfmi_fmi_import::Error::new(ErrorKind::Fmu, "returned Error")
                    .in_call("fmi3DoStep")
                    .with_log(vec!["[Error] boom".into()]))
            } else {
                Ok(())
            }
        }),
        Box::new(|_| {}),
    );
    let mut b = ExecutionBuilder::new(timing(), Algorithm::Default).expect("builder");
    b.add_slave(Box::new(failing), H).expect("bad");
    b.record("bad.y").expect("record");
    let mut memory = MemoryObserver::default();
    let e = {
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        b.build().expect("build").run(&mut observers).expect_err("fails")
    };
    assert_eq!(e.instance(), Some("bad"));
    assert_eq!(e.time(), Some(0.1));
    assert_eq!(e.call(), Some("fmi3DoStep"));
    assert!(e.to_string().contains("boom"), "{e}");
    // Rows at 0, 0.01, ..., 0.1 were recorded before the failing step.
    assert_eq!(memory.times.len(), 11);
}

#[test]
fn between_events_the_fast_unit_only_steps() {
    // Plant every tick, controller every 4, a row every 3, stop at tick 10: the plant's
    // output is read only where a row or the controller needs it (ticks 3, 4, 6, 8, 9 and the
    // stop), its input set only where the controller's output changed (ticks 4, 8 and the
    // stop, where every unit is due), and on every other tick it just steps.
    let p = plant();
    let c = controller();
    let (pc, cc) = (p.calls.clone(), c.calls.clone());
    let t = Timing { start: 0.0, stop: 10.0 * H, base_step: H, record_interval: Some(3.0 * H), tolerance: None };
    let mut b = ExecutionBuilder::new(t, Algorithm::Default).expect("builder");
    b.add_slave(Box::new(p), H).expect("plant");
    b.add_slave(Box::new(c), 4.0 * H).expect("ctrl");
    b.connect("plant.y", "ctrl.x").expect("connect");
    b.connect("ctrl.u", "plant.u").expect("connect");
    b.record("plant.y").expect("record");
    let mut memory = MemoryObserver::default();
    {
        let mut observers: [&mut dyn Observer; 1] = [&mut memory];
        b.build().expect("build").run(&mut observers).expect("run");
    }
    let pc = pc.lock().expect("lock").clone();
    let cc = cc.lock().expect("lock").clone();
    let p_after: Vec<&str> = pc.iter().skip_while(|s| *s != "exit").skip(2).map(String::as_str).collect();
    #[rustfmt::skip]
    let expected_plant = [
        "step 0", "step 0.01", "step 0.02",
        "get y", "step 0.03",
        "get y", "set u", "step 0.04",
        "step 0.05",
        "get y", "step 0.06",
        "step 0.07",
        "get y", "set u", "step 0.08",
        "get y", "step 0.09",
        "get y", "set u",
    ];
    assert_eq!(p_after, expected_plant);
    // The controller steps at 0, 4 and 8, its last step cut at the stop time.
    let c_steps: Vec<&str> = cc.iter().filter(|s| s.starts_with("step")).map(String::as_str).collect();
    assert_eq!(c_steps, ["step 0", "step 0.04", "step 0.08"]);
    assert_eq!(memory.times, [0.0, 0.03, 0.06, 0.09, 0.1]);
}

#[test]
fn a_unit_ending_the_run_between_events_ends_it_where_it_stopped() {
    // The plant asks to end the run with the step reaching tick 6, between the controller's
    // samples at 4 and 8. Alone or beside a second every-tick unit (which steps up to the
    // same tick), it ends the run at tick 6 with the values reached there recorded. The
    // second unit is a component of its own: stepped apart from the plant's, it has stepped
    // on to the end of its stretch (the stop, here) when the plant asks; tick by tick, it
    // stops at the same tick.
    for (with_second_fast_unit, apart) in [(false, true), (true, false), (true, true)] {
        let t = Timing { start: 0.0, stop: 10.0 * H, base_step: H, record_interval: Some(5.0 * H), tolerance: None };
        let mut b = ExecutionBuilder::new(t, Algorithm::Default).expect("builder");
        b.add_slave(Box::new(plant().ending_the_run_at(tk(6)).without_call_log()), H).expect("plant");
        b.add_slave(Box::new(controller()), 4.0 * H).expect("ctrl");
        if with_second_fast_unit {
            b.add_slave(Box::new(controller().renamed("fast")), H).expect("fast");
        }
        b.connect("plant.y", "ctrl.x").expect("connect");
        b.connect("ctrl.u", "plant.u").expect("connect");
        b.record("plant.y").expect("record");
        b.step_components_apart(apart);
        let mut memory = MemoryObserver::default();
        let summary = {
            let mut observers: [&mut dyn Observer; 1] = [&mut memory];
            b.build().expect("build").run(&mut observers).expect("run")
        };
        assert_eq!(summary.terminated_by, Some(("plant".to_string(), tk(6))));
        assert_eq!(summary.end_time, tk(6));
        let steps: Vec<u64> = summary.units.iter().map(|u| u.steps).collect();
        let expected: &[u64] = match (with_second_fast_unit, apart) {
            (false, _) => &[6, 2],
            (true, false) => &[6, 2, 6],
            (true, true) => &[6, 2, 10],
        };
        assert_eq!(steps, expected);
        assert_eq!(memory.times, [0.0, tk(5), tk(6)]);
        // x' = -K x held per sample: x(6h) = x(4h) (1 - 2hK).
        let x4 = X0 * (1.0 - 4.0 * H * K);
        let x6 = x4 - 2.0 * H * K * x4;
        assert!((memory.rows.last().expect("row")[0] - x6).abs() < 1e-12, "{:?}", memory.rows);
    }
}

/// Counts progress reports.
#[derive(Default)]
struct Progress(Vec<(u64, u64)>);

impl Observer for Progress {
    fn start(&mut self, _: &quadfmi_master::ColumnNames) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
    fn record(&mut self, _: f64, _: &[f64]) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
    fn progress(&mut self, tick: u64, total: u64) {
        self.0.push((tick, total));
    }
}

#[test]
fn progress_is_reported_about_every_hundredth_of_the_run_and_at_its_end() {
    let ticks = 1234;
    let t =
        Timing { start: 0.0, stop: ticks as f64 * H, base_step: H, record_interval: Some(10.0 * H), tolerance: None };
    let mut b = ExecutionBuilder::new(t, Algorithm::Default).expect("builder");
    b.add_slave(Box::new(plant().without_call_log()), H).expect("plant");
    b.add_slave(Box::new(controller().without_call_log()), 3.0 * H).expect("ctrl");
    b.connect("plant.y", "ctrl.x").expect("connect");
    b.connect("ctrl.u", "plant.u").expect("connect");
    let mut progress = Progress::default();
    {
        let mut observers: [&mut dyn Observer; 1] = [&mut progress];
        b.build().expect("build").run(&mut observers).expect("run");
    }
    let reported: Vec<u64> = progress.0.iter().map(|&(tick, _)| tick).collect();
    let expected: Vec<u64> = (12..ticks).step_by(12).chain([ticks]).collect();
    assert_eq!(reported, expected);
    assert!(progress.0.iter().all(|&(_, total)| total == ticks));
}

#[test]
fn crossed_connections_copy_each_value_to_its_own_input() {
    // Outputs a, b, c feed inputs y, x, z: the copies cannot be merged into one run.
    for algorithm in [Algorithm::Default, Algorithm::Jacobi] {
        let source = MockSlave::new(
            "src",
            &[output("a", &[]), output("b", &[]), output("c", &[])],
            Box::new(|t, h, v| {
                v[0] = 1.0 + t + h;
                v[1] = 2.0 + t + h;
                v[2] = 3.0 + t + h;
                Ok(())
            }),
            Box::new(|_| {}),
        );
        let sink =
            MockSlave::new("sink", &[input("x"), input("y"), input("z")], Box::new(|_, _, _| Ok(())), Box::new(|_| {}));
        let mut b = ExecutionBuilder::new(timing(), algorithm).expect("builder");
        b.add_slave(Box::new(source), H).expect("src");
        b.add_slave(Box::new(sink), H).expect("sink");
        b.connect("src.a", "sink.y").expect("connect");
        b.connect("src.b", "sink.x").expect("connect");
        b.connect("src.c", "sink.z").expect("connect");
        for v in ["sink.x", "sink.y", "sink.z", "src.a", "src.b", "src.c"] {
            b.record(v).expect("record");
        }
        let mut memory = MemoryObserver::default();
        {
            let mut observers: [&mut dyn Observer; 1] = [&mut memory];
            b.build().expect("build").run(&mut observers).expect("run");
        }
        assert_eq!(memory.series("sink.x"), memory.series("src.b"), "{algorithm:?}");
        assert_eq!(memory.series("sink.y"), memory.series("src.a"), "{algorithm:?}");
        assert_eq!(memory.series("sink.z"), memory.series("src.c"), "{algorithm:?}");
        assert_eq!(memory.last("sink.y"), Some(1.0 + tk(TICKS)), "{algorithm:?}");
    }
}
