//! A sample of either control law makes no heap allocation: the laws run inside the FMUs'
//! stepping loop, which must not allocate. Counted by this test binary's global allocator, per
//! thread, so tests running in parallel do not disturb the count.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use nalgebra::Vector3;
use quadrotor::control::{
    CascadeParameters, ControllerInput, DiscreteController, GeometricController, GeometricParameters, PidCascade,
    SampleClock, Sampled,
};
use quadrotor::reference::analytic::Helix;

/// The system allocator, counting the calling thread's allocations.
pub struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; the counter is a const-initialised thread-local
// without destructor, so touching it never allocates.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static COUNTING: CountingAllocator = CountingAllocator;

fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

/// Allocations of 200 samples of `law` at 50 Hz following the helix from a point off it:
/// inputs set, output read, step, as an FMU does each communication step.
fn allocations_of_samples<C: DiscreteController<Input = ControllerInput>>(law: C) -> u64 {
    let period = 0.02;
    let mut sampled = Sampled::new(law, ControllerInput::default(), SampleClock { start: 0.0, period }, false);
    let before = allocations();
    for k in 0..200 {
        let t = f64::from(k) * period;
        let input = sampled.input_mut();
        input.reference = Helix.at(t);
        input.x = Vector3::new(0.3, -0.2, 0.1 * t);
        std::hint::black_box(sampled.output());
        sampled.step(period);
    }
    allocations() - before
}

#[test]
fn the_counter_sees_allocations() {
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 10]);
    assert_eq!(allocations() - before, 1);
    drop(v);
}

#[test]
fn a_geometric_sample_does_not_allocate() {
    assert_eq!(allocations_of_samples(GeometricController::new(GeometricParameters::default())), 0);
}

#[test]
fn a_pid_cascade_sample_does_not_allocate() {
    assert_eq!(allocations_of_samples(PidCascade::new(CascadeParameters::default())), 0);
}
