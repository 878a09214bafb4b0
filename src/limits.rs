//! A memory ceiling the process enforces on itself: [`Ceiling`] is a global allocator
//! that counts the bytes in use and ends the process with a clear message, exit status 3 (a limit),
//! when a request would pass its limit, instead of letting exact arithmetic on a hostile
//! problem grow to gigabytes (and the system's out-of-memory killer end it silently).
//!
//! The binary installs it; the library itself allocates through whatever allocator its
//! user chose. Nothing has been written at that point: output files are published last.

use std::alloc::{GlobalAlloc, Layout, System};
use std::io::Write;
use std::sync::atomic::{AtomicBool, AtomicPtr, AtomicUsize, Ordering};

/// The most memory one command of the `raysteps` binary may use: 1 GiB.
pub const MEMORY_CEILING: usize = 1 << 30;

/// The system allocator with a ceiling on the bytes in use.
pub struct Ceiling {
    used: AtomicUsize,
    limit: usize,
    /// Printed (with nothing allocated) when the ceiling is reached, unless
    /// [`Ceiling::say`] chose another.
    message: &'static str,
    /// The message chosen for the work under way (what it is, what helps), or null.
    chosen: AtomicPtr<&'static str>,
    /// Set once the ceiling is reached: from then on nothing is counted, so that the
    /// clean-up run before the process ends may allocate.
    stopping: AtomicBool,
    /// What to run before the process ends at the ceiling ([`Ceiling::on_stop`]), or null.
    clean_up: AtomicPtr<()>,
    /// A sentence for the stop that the work under way may have ([`Ceiling::explain`]),
    /// or null.
    explain: AtomicPtr<()>,
}

impl Ceiling {
    /// A ceiling of `limit`, stopping with `message`.
    pub const fn new(limit: usize, message: &'static str) -> Ceiling {
        Ceiling {
            used: AtomicUsize::new(0),
            limit,
            message,
            chosen: AtomicPtr::new(std::ptr::null_mut()),
            stopping: AtomicBool::new(false),
            clean_up: AtomicPtr::new(std::ptr::null_mut()),
            explain: AtomicPtr::new(std::ptr::null_mut()),
        }
    }

    /// What to run when the ceiling is reached, before the process ends: ending the
    /// children it started and removing their temporary folders (the binary gives
    /// `pdflatex::end_all_if_free`). It runs once, on the thread that reached the ceiling,
    /// with counting off; it must not wait for a lock that thread may hold.
    pub fn on_stop(&self, clean_up: fn()) {
        self.clean_up
            .store(clean_up as *const () as *mut (), Ordering::Release);
    }

    /// What says, when the ceiling is reached, the sentence of the work under way if it has
    /// one (a teacher's template running: the binary gives one naming it), in place of the
    /// message [`Ceiling::say`] chose. It runs with counting off, on the thread that reached
    /// the ceiling; it must not wait for a lock that thread may hold.
    pub fn explain(&self, explain: fn() -> Option<String>) {
        self.explain
            .store(explain as *const () as *mut (), Ordering::Release);
    }

    /// The message to print from now on when the ceiling is reached: one naming the work
    /// under way and what helps for it.
    pub fn say(&self, message: &'static &'static str) {
        self.chosen
            .store(std::ptr::from_ref(message).cast_mut(), Ordering::Release);
    }

    fn message(&self) -> &'static str {
        let chosen = self.chosen.load(Ordering::Acquire);
        if chosen.is_null() {
            self.message
        } else {
            // SAFETY: only `say` stores here, a pointer made from a `&'static &'static str`.
            unsafe { *chosen }
        }
    }

    /// The bytes counted now: those in use, and each thread's small credit (at most
    /// 2 × [`CHUNK`] a thread).
    pub fn used(&self) -> usize {
        self.used.load(Ordering::Relaxed)
    }

    /// Adds `n` to the shared count, unless that passes the limit.
    fn take(&self, n: usize) -> bool {
        let before = self.used.fetch_add(n, Ordering::Relaxed);
        if before.saturating_add(n) > self.limit {
            self.used.fetch_sub(n, Ordering::Relaxed);
            return false;
        }
        true
    }

    /// Ends the process with the message: the ceiling is reached. The first thread to
    /// reach it cleans up and ends the process; another waits for that end.
    fn stop(&self) -> ! {
        if self.stopping.swap(true, Ordering::AcqRel) {
            loop {
                std::thread::park();
            }
        }
        // Counting is off from here: the work's own sentence ([`Ceiling::explain`]) may
        // allocate. Otherwise stderr is unbuffered and its lock is static: this allocates
        // nothing.
        let explain = self.explain.load(Ordering::Acquire);
        let explained = if explain.is_null() {
            None
        } else {
            // SAFETY: only `explain` stores here, a `fn() -> Option<String>` cast to a pointer.
            let explain: fn() -> Option<String> =
                unsafe { std::mem::transmute::<*mut (), fn() -> Option<String>>(explain) };
            explain()
        };
        match explained {
            Some(message) => {
                let _ = writeln!(std::io::stderr(), "{message}");
            }
            None => {
                let _ = std::io::stderr().write_all(self.message().as_bytes());
            }
        }
        let clean_up = self.clean_up.load(Ordering::Acquire);
        if !clean_up.is_null() {
            // SAFETY: only `on_stop` stores here, a `fn()` cast to a pointer.
            let clean_up: fn() = unsafe { std::mem::transmute::<*mut (), fn()>(clean_up) };
            clean_up();
        }
        std::process::exit(i32::from(crate::status::LIMIT));
    }

    /// Counts `size` more bytes, or ends the process when they would pass the limit. A
    /// thread takes the shared count [`CHUNK`] at a time and hands small allocations out
    /// of its own credit, so that the cores do not contend for one counter on every
    /// allocation; a request the limit cannot take in a chunk is tried for its own size.
    fn reserve(&self, size: usize) {
        // Stopping: the clean-up allocates freely; the process ends right after it.
        if self.stopping.load(Ordering::Relaxed) {
            return;
        }
        let counted = CREDIT.try_with(|credit| {
            let have = credit.get();
            if have >= size {
                credit.set(have - size);
                return true;
            }
            let need = size - have;
            let chunk = need.max(CHUNK);
            if self.take(chunk) {
                credit.set(have + chunk - size);
                true
            } else if chunk > need && self.take(need) {
                credit.set(0);
                true
            } else {
                false
            }
        });
        match counted {
            Ok(true) => {}
            Ok(false) => self.stop(),
            // The thread's storage is gone (it is ending): the shared count alone.
            Err(_) => {
                if !self.take(size) {
                    self.stop()
                }
            }
        }
    }

    /// `size` bytes given back: to the thread's credit, and past 2 × [`CHUNK`] of it to the
    /// shared count.
    fn release(&self, size: usize) {
        let kept = CREDIT.try_with(|credit| {
            let have = credit.get() + size;
            if have > 2 * CHUNK {
                self.used.fetch_sub(have - CHUNK, Ordering::Relaxed);
                credit.set(CHUNK);
            } else {
                credit.set(have);
            }
        });
        if kept.is_err() {
            self.used.fetch_sub(size, Ordering::Relaxed);
        }
    }
}

/// How many bytes a thread takes from the shared count at a time: a parallel render's
/// many small allocations then touch only the thread's own credit (the one counter every
/// core updated was a fifth of a lit camera image's time). The ceiling is enforced to
/// within 2 × CHUNK a thread.
pub const CHUNK: usize = 256 << 10;

thread_local! {
    /// Bytes this thread has counted in the shared total and not handed out yet. (No
    /// destructor: a thread that ends leaves its credit counted, at most 2 × CHUNK.)
    static CREDIT: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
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

/// CPU time granted, beyond a command's budget, for work the library finds only once it
/// has read the input (a camera's pixels, a scene's depth): the binary's clock adds it.
static GRANTED_MS: AtomicUsize = AtomicUsize::new(0);

/// Grants `cpu` more CPU time to the command under way, for work its input asks.
pub fn grant(cpu: std::time::Duration) {
    let ms = usize::try_from(cpu.as_millis()).unwrap_or(usize::MAX);
    GRANTED_MS.fetch_add(ms, Ordering::Relaxed);
}

/// The CPU time granted so far by [`grant`].
pub fn granted() -> std::time::Duration {
    std::time::Duration::from_millis(GRANTED_MS.load(Ordering::Relaxed) as u64)
}

/// The CPU time this process has used, all its threads together (user and system).
pub fn process_cpu_time() -> std::time::Duration {
    #[cfg(unix)]
    return cpu_clock(libc::CLOCK_PROCESS_CPUTIME_ID);
    #[cfg(not(unix))]
    std::time::Duration::ZERO
}

/// The CPU time the calling thread has used (user and system).
pub fn thread_cpu_time() -> std::time::Duration {
    #[cfg(unix)]
    return cpu_clock(libc::CLOCK_THREAD_CPUTIME_ID);
    #[cfg(not(unix))]
    std::time::Duration::ZERO
}

#[cfg(unix)]
fn cpu_clock(clock: libc::clockid_t) -> std::time::Duration {
    let mut now = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `now` is a valid timespec for the call to fill.
    if unsafe { libc::clock_gettime(clock, &mut now) } == 0 {
        std::time::Duration::new(now.tv_sec as u64, now.tv_nsec as u32)
    } else {
        std::time::Duration::ZERO
    }
}

/// The CPU time the command under way may use, before grants (set once by the binary).
static BUDGET_MS: AtomicUsize = AtomicUsize::new(usize::MAX);
/// Whether the budget was given on the command line, and so takes no grant.
static FIXED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Sets the CPU time the command under way may use; `fixed` when the user gave it, so
/// that no [`grant`] adds to it.
pub fn set_budget(cpu: std::time::Duration, fixed: bool) {
    BUDGET_MS.store(
        usize::try_from(cpu.as_millis()).unwrap_or(usize::MAX - 1),
        Ordering::Relaxed,
    );
    FIXED.store(fixed, Ordering::Relaxed);
}

/// The CPU time the command under way may use: its budget and the grants since (none
/// when the user fixed it); `None` when no budget is set (the library used on its own).
pub fn budget() -> Option<std::time::Duration> {
    let budget = BUDGET_MS.load(Ordering::Relaxed);
    if budget == usize::MAX {
        return None;
    }
    let base = std::time::Duration::from_millis(budget as u64);
    Some(if FIXED.load(Ordering::Relaxed) {
        base
    } else {
        base + granted()
    })
}

/// The CPU time the command under way has left (see [`budget`]).
pub fn cpu_left() -> Option<std::time::Duration> {
    budget().map(|b| b.saturating_sub(process_cpu_time()))
}

/// The teacher's templates being rendered now, each with the thread rendering it: a time
/// or memory limit reached while one runs names it, for a template's endless loop is not
/// exact arithmetic.
static TEMPLATES_UNDER_WAY: std::sync::Mutex<Vec<(std::thread::ThreadId, String)>> =
    std::sync::Mutex::new(Vec::new());

/// Runs `f`, the rendering of the teacher's template `shown` (as errors name it), with the
/// template under way for [`template_under_way`].
pub fn in_template<T>(shown: &str, f: impl FnOnce() -> T) -> T {
    fn under_way() -> std::sync::MutexGuard<'static, Vec<(std::thread::ThreadId, String)>> {
        TEMPLATES_UNDER_WAY
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
    /// Takes the thread's entry out, however `f` ends.
    struct Done(std::thread::ThreadId);
    impl Drop for Done {
        fn drop(&mut self) {
            let mut list = under_way();
            if let Some(k) = list.iter().rposition(|(id, _)| *id == self.0) {
                list.remove(k);
            }
        }
    }
    let id = std::thread::current().id();
    under_way().push((id, shown.to_owned()));
    let _done = Done(id);
    f()
}

/// A teacher's template being rendered now, if one is (the first of those under way); never
/// waits, so that a limit reached while the list is locked does not.
pub fn template_under_way() -> Option<String> {
    TEMPLATES_UNDER_WAY
        .try_lock()
        .ok()?
        .first()
        .map(|(_, shown)| shown.clone())
}
