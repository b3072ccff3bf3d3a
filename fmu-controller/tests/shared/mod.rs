//! The tests every controller FMU passes, written once: a controller crate's `tests/controller.rs`
//! includes this file with `#[path]` and calls `controller_tests!(ItsFmu)`, and its
//! `tests/table_memory.rs` calls `table_memory_test!(ItsFmu)`: a test binary of its own, where
//! nothing touches the table before the test and no other test allocates while it counts.
//!
//! - A sample period that cannot work is refused where the importer can be told: as it is set
//!   (below a microsecond), and at a step that would commit more samples than one step may.
//! - The variable table lives in the library's own static memory: a block of heap memory that
//!   only a static of the library points to is lost when an importer unloads the library.
#![allow(dead_code)] // Each test binary uses one of the two macros.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};

/// Bytes allocated and not yet freed.
pub static LIVE: AtomicIsize = AtomicIsize::new(0);

pub struct Counting;

// SAFETY: every call is forwarded to the system allocator with the same arguments.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LIVE.fetch_add(layout.size() as isize, Ordering::SeqCst);
        // SAFETY: the caller's contract of `alloc`, passed on.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size() as isize, Ordering::SeqCst);
        // SAFETY: the caller's contract of `dealloc`, passed on.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[macro_export]
macro_rules! controller_tests {
    ($fmu:ty) => {
        use quadfmi_fmi_export::{InstanceContext, Model};
        use quadfmi_fmu_controller::ControllerVar;

        fn fresh() -> $fmu {
            <$fmu>::new(&InstanceContext::default()).unwrap()
        }

        #[test]
        fn a_sample_period_below_a_microsecond_is_refused_when_set_and_not_applied() {
            for (bad, shown) in [(1e-10, "1e-10"), (1e-308, "1e-308"), (0.0, "0"), (-0.02, "-0.02")] {
                let mut fmu = fresh();
                let err = fmu.set_f64(ControllerVar::SamplePeriod, 0, bad).unwrap_err();
                assert_eq!(err.message, format!("parameter 'sample_period' = {shown}: must be finite and >= 1e-6 s"));
                assert_eq!(fmu.get_f64(ControllerVar::SamplePeriod, 0).unwrap(), 0.02);
            }
            let mut fmu = fresh();
            fmu.set_f64(ControllerVar::SamplePeriod, 0, 1e-6).unwrap();
            fmu.enter_initialization(0.0, None).unwrap();
            fmu.exit_initialization().unwrap();
        }

        #[test]
        fn a_step_holding_more_than_a_million_samples_is_an_error_naming_sample_period() {
            let mut fmu = fresh();
            fmu.set_f64(ControllerVar::SamplePeriod, 0, 1e-6).unwrap();
            fmu.enter_initialization(0.0, None).unwrap();
            fmu.exit_initialization().unwrap();
            // 0.5 s is 500000 samples of 1 µs: taken.
            fmu.do_step(0.0, 0.5).unwrap();
            let err = fmu.do_step(0.5, 2.0).unwrap_err();
            assert_eq!(
                err.message,
                "a communication step of 2 s holds 2000000 samples of sample_period = 0.000001 s, more than the \
                 1000000 one step may take (raise sample_period or shorten the communication step)"
            );
            assert!(!err.discard);
        }
    };
}

#[macro_export]
macro_rules! table_memory_test {
    ($fmu:ty) => {
        #[global_allocator]
        static ALLOCATOR: shared::Counting = shared::Counting;

        #[test]
        fn the_variable_table_keeps_no_heap_memory() {
            use std::sync::atomic::Ordering;
            let before = shared::LIVE.load(Ordering::SeqCst);
            let entries = <$fmu as quadfmi_fmi_export::Model>::variables().len();
            let kept = shared::LIVE.load(Ordering::SeqCst) - before;
            assert_eq!(kept, 0, "the table of {entries} variables keeps {kept} bytes on the heap");
        }
    };
}
