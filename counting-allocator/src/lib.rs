//! The system allocator, counting the heap allocations of each thread: for the tests and the
//! benchmark that show a stepping loop does not allocate. Counted per thread, so tests running
//! in parallel do not disturb each other's count.
//!
//! A test binary installs it with
//! `#[global_allocator] static ALLOCATOR: CountingAllocator = CountingAllocator;`
//! and compares [`allocations`] before and after the code it watches.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The system allocator, counting the calling thread's allocations and reallocations.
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

/// The allocations and reallocations the calling thread has made so far (zero where the
/// binary has not installed [`CountingAllocator`]).
pub fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[global_allocator]
    static ALLOCATOR: CountingAllocator = CountingAllocator;

    #[test]
    fn the_counter_sees_allocations_and_reallocations_of_its_thread_only() {
        let before = allocations();
        let mut v = std::hint::black_box(Vec::<u8>::with_capacity(1));
        v.extend_from_slice(&[1; 64]);
        assert_eq!(allocations() - before, 2, "one allocation, one reallocation");
        drop(v);
        // What a spawn allocates on this thread, after a first spawn has set up what later
        // ones reuse: the other thread's allocations do not count here.
        let spawn = |work: fn()| {
            let before = allocations();
            std::thread::spawn(work).join().expect("thread");
            allocations() - before
        };
        spawn(|| {});
        assert_eq!(spawn(|| drop(std::hint::black_box(vec![vec![1u8; 10]; 100]))), spawn(|| {}));
    }
}
