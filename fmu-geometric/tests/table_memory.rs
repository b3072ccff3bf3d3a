//! The variable table lives in the library's own static memory: a block of heap memory that
//! only a static of the library points to is lost when an importer unloads the library.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};

use fmi_export::Model;

/// Bytes allocated and not yet freed.
static LIVE: AtomicIsize = AtomicIsize::new(0);

struct Counting;

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LIVE.fetch_add(layout.size() as isize, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size() as isize, Ordering::SeqCst);
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

#[test]
fn the_variable_table_keeps_no_heap_memory() {
    let before = LIVE.load(Ordering::SeqCst);
    let entries = <fmu_geometric::GeometricControllerFmu as Model>::variables().len();
    let kept = LIVE.load(Ordering::SeqCst) - before;
    assert_eq!(kept, 0, "the table of {entries} variables keeps {kept} bytes on the heap");
}
