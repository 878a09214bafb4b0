//! The progress of long work, on standard error as cargo shows it: a bar when standard
//! error is a terminal and the binary turned it on ([`enable`]), nothing otherwise (a
//! pipe, a test, CI, the library used on its own). The library reports how far it is from
//! any thread ([`Progress::step`]); the bar draws at most a few times a second and is
//! cleared when the work ends.

use std::sync::atomic::{AtomicBool, Ordering};

use indicatif::{ProgressBar, ProgressStyle};

static ON: AtomicBool = AtomicBool::new(false);

/// Turns progress bars on for this process (the binary does, when standard error is a
/// terminal).
pub fn enable() {
    ON.store(true, Ordering::Relaxed);
}

static QUIET: AtomicBool = AtomicBool::new(false);

/// Says nothing but errors for this process (`--quiet`): no bar, and [`is_quiet`] tells
/// the commands to leave out their "wrote FILE" lines and notices.
pub fn quiet() {
    QUIET.store(true, Ordering::Relaxed);
    ON.store(false, Ordering::Relaxed);
}

/// Whether the run asked to say nothing but errors.
pub fn is_quiet() -> bool {
    QUIET.load(Ordering::Relaxed)
}

/// The progress of one piece of work of `len` steps; no bar when bars are off or the work
/// is too short to watch.
pub struct Progress(Option<ProgressBar>);

/// Work shorter than this many steps shows no bar.
const WORTH_A_BAR: u64 = 64;

impl Progress {
    /// Starts the bar of `len` steps of `what` ("rows", "variants", "problems").
    pub fn start(len: u64, what: &str) -> Progress {
        if !ON.load(Ordering::Relaxed) || len < WORTH_A_BAR {
            return Progress(None);
        }
        let bar = ProgressBar::new(len);
        let template = format!("{{bar:40}} {{pos}}/{{len}} {what} ({{eta}} left)");
        if let Ok(style) = ProgressStyle::with_template(&template) {
            bar.set_style(style);
        }
        Progress(Some(bar))
    }

    /// One more step done.
    pub fn step(&self) {
        if let Some(bar) = &self.0 {
            bar.inc(1);
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Some(bar) = &self.0 {
            bar.finish_and_clear();
        }
    }
}
