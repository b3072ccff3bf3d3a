//! The stepping loop does not allocate: with units that allocate nothing themselves, a run
//! of ten times as many steps makes exactly as many allocations (all of them in setup,
//! initialisation and the summary). Counted by this test binary's global allocator, per
//! thread, so tests running in parallel do not disturb the count.

use quadfmi_counting_allocator::allocations;

use quadfmi_master::{Algorithm, Observer, Timing};

use crate::mock_slave::sampled_loop;

/// Keeps the last row only, in a buffer sized at the start.
#[derive(Default)]
struct LastRow {
    row: Vec<f64>,
    rows: u64,
}

impl Observer for LastRow {
    fn start(&mut self, columns: &quadfmi_master::ColumnNames) -> quadfmi_fmi_import::Result<()> {
        self.row = vec![0.0; columns.len()];
        Ok(())
    }
    fn record(&mut self, _time: f64, values: &[f64]) -> quadfmi_fmi_import::Result<()> {
        self.row.copy_from_slice(values);
        self.rows += 1;
        Ok(())
    }
    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
}

/// Allocations of a whole run of `ticks` plant steps of 1 ms under a controller at 20 ms,
/// recording every 10 ms; and the rows recorded.
fn allocations_of_a_run(algorithm: Algorithm, ticks: u32) -> (u64, u64) {
    allocations_of(algorithm, ticks, false)
}

/// As [`allocations_of_a_run`]; `in_pieces`: the controller's input unconnected, the run
/// advanced in pieces of 20 ms with the plant's output read and written into it in between.
fn allocations_of(algorithm: Algorithm, ticks: u32, in_pieces: bool) -> (u64, u64) {
    let h = 0.001;
    let timing =
        Timing { start: 0.0, stop: f64::from(ticks) * h, base_step: h, record_interval: Some(0.01), tolerance: None };
    let mut b = sampled_loop(timing, algorithm, 20.0, |h, u, y| y + h * (u - y), |x| 2.0 - x, in_pieces);
    b.record("plant.y").expect("record");
    b.record("ctrl.u").expect("record");
    let mut execution = b.build().expect("build");
    let mut last = LastRow::default();
    if !in_pieces {
        let before = allocations();
        {
            let mut observers: [&mut dyn Observer; 1] = [&mut last];
            execution.run(&mut observers).expect("run");
        }
        return (allocations() - before, last.rows);
    }
    let (y, x) = (execution.variable("plant.y").expect("y"), execution.variable("ctrl.x").expect("x"));
    let mut value = [0.0];
    let before = allocations();
    {
        let mut observers: [&mut dyn Observer; 1] = [&mut last];
        execution.start(&mut observers).expect("start");
        for k in 0..=ticks / 20 {
            execution.advance_to(f64::from(k * 20) * h, &mut observers).expect("advance");
            execution.get_f64(&y, &mut value).expect("get");
            execution.set_f64(&x, &value).expect("set");
        }
        execution.advance_to(timing.stop, &mut observers).expect("end");
        execution.finish(Ok(()), &mut observers).expect("finish");
    }
    (allocations() - before, last.rows)
}

#[test]
fn the_stepping_loop_does_not_allocate() {
    for algorithm in [Algorithm::Default, Algorithm::Jacobi] {
        let (short, short_rows) = allocations_of_a_run(algorithm, 1_000);
        let (long, long_rows) = allocations_of_a_run(algorithm, 10_000);
        // The runs did run: one row every 10 ms and one at the stop time.
        assert_eq!((short_rows, long_rows), (101, 1001), "{algorithm:?}");
        assert_eq!(long, short, "{algorithm:?}: {short} allocations for 1 s, {long} for 10 s");
    }
}

#[test]
fn advancing_in_pieces_with_reads_and_writes_between_does_not_allocate() {
    for algorithm in [Algorithm::Default, Algorithm::Jacobi] {
        let (short, short_rows) = allocations_of(algorithm, 1_000, true);
        let (long, long_rows) = allocations_of(algorithm, 10_000, true);
        assert_eq!((short_rows, long_rows), (101, 1001), "{algorithm:?}");
        assert_eq!(long, short, "{algorithm:?}: {short} allocations for 50 pieces, {long} for 500");
    }
}
