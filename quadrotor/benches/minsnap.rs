//! `cargo bench -p quadfmi-quadrotor --bench minsnap`: the set-up cost of a minimum-snap path
//! (the solve, once at initialisation) for 10, 100 and 1000 waypoints, with the table's times
//! and with times allocated from a largest speed, and the cost of one evaluation against the
//! other waypoint trajectories' (std::time, no framework; minimum and median over repeats).

use std::hint::black_box;
use std::time::{Duration, Instant};

use quadfmi_quadrotor::reference::{
    LinearTrajectory, MinSnapTrajectory, SegmentTimes, SmoothTrajectory, Waypoint, Waypoints,
};

/// `n` waypoints one second apart on a climbing zig-zag, with yaw turns.
fn waypoints(n: usize) -> Waypoints {
    let points = (0..n)
        .map(|i| {
            let k = i as f64;
            Waypoint {
                t: k,
                x: nalgebra::Vector3::new(2.0 * (k * 0.9).sin(), 1.5 * (k * 1.3).cos(), -0.2 * k),
                yaw: 0.3 * (k * 0.7).sin(),
            }
        })
        .collect();
    Waypoints::new(points).expect("valid waypoints")
}

/// Minimum and median of `repeat` timings of `f`.
fn time(repeat: usize, mut f: impl FnMut()) -> (Duration, Duration) {
    let mut samples: Vec<Duration> = (0..repeat)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed()
        })
        .collect();
    samples.sort();
    (samples[0], samples[repeat / 2])
}

fn us(d: Duration) -> f64 {
    d.as_secs_f64() * 1e6
}

fn main() {
    println!("minimum-snap set-up (the solve at initialisation):");
    for n in [10, 100, 1000] {
        let w = waypoints(n);
        let repeat = if n > 100 { 20 } else { 200 };
        let (min, median) = time(repeat, || {
            black_box(MinSnapTrajectory::new(black_box(&w), SegmentTimes::Table).expect("solvable"));
        });
        let (amin, amedian) = time(repeat, || {
            black_box(MinSnapTrajectory::new(black_box(&w), SegmentTimes::MaxSpeed(3.0)).expect("solvable"));
        });
        println!(
            "  {n:>5} waypoints: table times min {:>9.1} µs median {:>9.1} µs; times from v_max min {:>9.1} µs median {:>9.1} µs",
            us(min),
            us(median),
            us(amin),
            us(amedian)
        );
    }
    println!("one evaluation (10 waypoints, 1000 instants per timing):");
    let w = waypoints(10);
    let minsnap = MinSnapTrajectory::new(&w, SegmentTimes::Table).expect("solvable");
    let smooth = SmoothTrajectory::new(&w);
    let linear = LinearTrajectory::new(&w, 2.0, 2.0);
    let instants: Vec<f64> = (0..1000).map(|k| 9.0 * k as f64 / 1000.0).collect();
    let per_call = |f: &dyn Fn(f64) -> f64| {
        let (min, _) = time(200, || {
            black_box(instants.iter().map(|&t| f(black_box(t))).sum::<f64>());
        });
        us(min) * 1e3 / instants.len() as f64
    };
    println!("  minsnap {:>6.1} ns", per_call(&|t| minsnap.at(t).x.x));
    println!("  smooth  {:>6.1} ns", per_call(&|t| smooth.at(t).x.x));
    println!("  linear  {:>6.1} ns", per_call(&|t| linear.at(t).x.x));
}
