//! Counts the bytes a program has allocated, so that the evaluator can stop
//! a scene that grows without end (`Limits::max_memory`) with an error at
//! the construct that was running, instead of being killed by the system.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

static IN_USE: AtomicUsize = AtomicUsize::new(0);
static COUNTING: AtomicBool = AtomicBool::new(true);

/// Adds to the count while counting is on.
#[inline]
fn count_add(bytes: usize) {
    if COUNTING.load(Ordering::Relaxed) {
        IN_USE.fetch_add(bytes, Ordering::Relaxed);
    }
}

/// Subtracts from the count while counting is on.
#[inline]
fn count_sub(bytes: usize) {
    if COUNTING.load(Ordering::Relaxed) {
        IN_USE.fetch_sub(bytes, Ordering::Relaxed);
    }
}

/// Ends the count for good (once a scene is evaluated): rendering threads
/// that all update one shared counter would slow each other down on every
/// allocation. [`in_use`] is meaningless afterwards.
pub fn stop_counting() {
    COUNTING.store(false, Ordering::Relaxed);
}

/// The system allocator with a running count of the bytes in use; a
/// program opts in with `#[global_allocator]`.
pub struct CountingAllocator;

// SAFETY: every call is forwarded unchanged to the system allocator; the
// counter is only bookkeeping.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            count_add(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            count_add(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        count_sub(layout.size());
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            count_sub(layout.size());
            count_add(new_size);
        }
        p
    }
}

/// Bytes allocated and not yet freed through [`CountingAllocator`]; 0 when
/// the program does not use it.
pub fn in_use() -> usize {
    IN_USE.load(Ordering::Relaxed)
}
