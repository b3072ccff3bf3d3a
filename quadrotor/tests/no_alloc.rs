//! A sample of either control law makes no heap allocation: the laws run inside the FMUs'
//! stepping loop, which must not allocate. Counted by this test binary's global allocator, per
//! thread, so tests running in parallel do not disturb the count.

use quadfmi_counting_allocator::allocations;

use nalgebra::Vector3;
use quadfmi_quadrotor::control::{
    CascadeParameters, ControllerInput, DiscreteController, GeometricController, GeometricParameters, PidCascade,
    SampleClock, Sampled,
};
use quadfmi_quadrotor::reference::analytic::Helix;

#[global_allocator]
static ALLOCATOR: quadfmi_counting_allocator::CountingAllocator = quadfmi_counting_allocator::CountingAllocator;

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
fn a_geometric_sample_does_not_allocate() {
    assert_eq!(allocations_of_samples(GeometricController::new(GeometricParameters::default())), 0);
}

#[test]
fn a_pid_cascade_sample_does_not_allocate() {
    assert_eq!(allocations_of_samples(PidCascade::new(CascadeParameters::default())), 0);
}
