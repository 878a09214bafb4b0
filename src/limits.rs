//! A memory ceiling the process enforces on itself: [`Ceiling`] is a global allocator
//! that counts the bytes in use and ends the process with a clear message, exit status 2,
//! when a request would pass its limit, instead of letting exact arithmetic on a hostile
//! problem grow to gigabytes (and the system's out-of-memory killer end it silently).
//!
//! The binary installs it; the library itself allocates through whatever allocator its
//! user chose. Nothing has been written at that point: output files are published last.

use std::alloc::{GlobalAlloc, Layout, System};
use std::io::Write;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The system allocator with a ceiling on the bytes in use.
pub struct Ceiling {
    used: AtomicUsize,
    limit: usize,
    /// Printed (with nothing allocated) when the ceiling is reached.
    message: &'static str,
}

impl Ceiling {
    pub const fn new(limit: usize, message: &'static str) -> Ceiling {
        Ceiling {
            used: AtomicUsize::new(0),
            limit,
            message,
        }
    }

    /// The bytes in use now.
    pub fn used(&self) -> usize {
        self.used.load(Ordering::Relaxed)
    }

    /// Counts `size` more bytes, or ends the process when they would pass the limit.
    fn reserve(&self, size: usize) {
        let before = self.used.fetch_add(size, Ordering::Relaxed);
        if before.saturating_add(size) > self.limit {
            self.used.fetch_sub(size, Ordering::Relaxed);
            // Stderr is unbuffered and its lock is static: this allocates nothing.
            let _ = std::io::stderr().write_all(self.message.as_bytes());
            std::process::exit(2);
        }
    }

    fn release(&self, size: usize) {
        self.used.fetch_sub(size, Ordering::Relaxed);
    }
}

// SAFETY: every method forwards to `System` with the caller's layout; the counting
// around it touches only an atomic.
unsafe impl GlobalAlloc for Ceiling {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        self.reserve(layout.size());
        // SAFETY: the caller's contract for `alloc` is passed on unchanged.
        let p = unsafe { System.alloc(layout) };
        if p.is_null() {
            self.release(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        self.reserve(layout.size());
        // SAFETY: as for `alloc`.
        let p = unsafe { System.alloc_zeroed(layout) };
        if p.is_null() {
            self.release(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` was allocated by `System` with `layout` (through this type).
        unsafe { System.dealloc(ptr, layout) };
        self.release(layout.size());
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let old = layout.size();
        if new_size > old {
            self.reserve(new_size - old);
        }
        // SAFETY: as for `dealloc`, and `new_size` is the caller's.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if p.is_null() {
            if new_size > old {
                self.release(new_size - old);
            }
        } else if new_size < old {
            self.release(old - new_size);
        }
        p
    }
}
