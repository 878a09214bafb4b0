//! The binary's run, around one command: the command line parsed, the language chosen
//! once, the command's limits set from [`work_of`], the work run on its own thread beside
//! a clock of the process's CPU time, and every ending turned into its exit status and one
//! sentence ([`crate::status`]): 0 done, 1 a wrong answer or a differing image, 2 bad input
//! or usage, 3 a limit reached, 4 the environment, 70 a bug (a panic), 128 + the signal's
//! number when SIGTERM, SIGINT or SIGHUP ends it (its staging folders removed).
//!
//! Limits, so that no input can exhaust the machine: every input is read through
//! [`crate::input`] (at most 1 MiB, a device or FIFO at most 3 s); a command has
//! [`super::TIME_BUDGET`] of CPU time to finish (more in proportion to the work it asks, or
//! `--time-limit`) and [`crate::limits::MEMORY_CEILING`] bytes of memory, past which it
//! stops with a message naming what ran out and what helps; output files are written
//! through [`crate::output`], all or none, and never over an existing file without
//! `--force`.

use std::process::ExitCode;
use std::time::Duration;

use clap::Parser;

use super::{Failure, work_of};
use crate::cli::Cli;
use crate::document::escape::terminal_text;
use crate::limits::Ceiling;

/// How long a command may wait, in wall-clock time, for all its budget of CPU time: a
/// command that waits (for a pipe that gives no end, on a machine that starves it) is
/// stopped only past this many times its budget.
const WALL_FACTOR: u32 = 30;

/// SIGTERM, SIGINT and SIGHUP are taken by one thread of their own (blocked in every
/// other thread, which inherit the mask): on one, the staging folders still being filled
/// are removed and pdflatex's process groups ended, and the process exits 128 + the
/// signal's number, as a shell reports a process a signal ended.
#[cfg(unix)]
fn end_cleanly_on_signals() {
    // SAFETY: sigset_t is plain data, filled by sigemptyset and sigaddset; the mask is
    // set before any other thread exists.
    unsafe {
        let mut set: libc::sigset_t = std::mem::zeroed();
        libc::sigemptyset(&mut set);
        for signal in [libc::SIGTERM, libc::SIGINT, libc::SIGHUP] {
            libc::sigaddset(&mut set, signal);
        }
        if libc::pthread_sigmask(libc::SIG_BLOCK, &set, std::ptr::null_mut()) != 0 {
            return;
        }
        std::thread::spawn(move || {
            let mut signal: libc::c_int = 0;
            if libc::sigwait(&set, &mut signal) == 0 {
                crate::output::abandon_staging();
                crate::document::pdflatex::end_all_if_free();
                std::process::exit(128 + signal);
            }
        });
    }
}

/// Where the worker panicked and what it said, for the one sentence that reports a bug.
static PANIC: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// Runs the command line within its limits and returns the exit status of its ending.
pub fn run(allocator: &'static Ceiling) -> ExitCode {
    #[cfg(unix)]
    end_cleanly_on_signals();
    // A panic is a bug: its place and message go into the one sentence the run ends with
    // (exit status 70), not a backtrace's lines.
    std::panic::set_hook(Box::new(|info| {
        let what = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| (*s).to_owned())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let at = info
            .location()
            .map(|l| format!("{}:{}", l.file(), l.line()))
            .unwrap_or_default();
        if let Ok(mut p) = PANIC.lock() {
            *p = Some(format!("{at}: {what}"));
        }
    }));
    // At the memory ceiling, as at the time budget, no pdflatex outlives raysteps.
    allocator.on_stop(crate::document::pdflatex::end_all_if_free);
    allocator.explain(template_past_memory);
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let status = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(status);
        }
    };
    // The work runs beside a clock of the process's CPU time: past the budget the process
    // stops, before any file has been written (files are written last, all at once). A
    // busy machine, which only slows the work, never stops it.
    // Long work shows its progress where someone watches it.
    if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        crate::progress::enable();
    }
    // One language per run. A command that writes a document speaks the document's
    // language: --lang, else the problem file's (once read), else the documents' own
    // default, so that a French correction never comes with English messages. Any other
    // command speaks the environment's locale, else English.
    let (lang, chosen) = match cli.command.lang() {
        Some(lang) => (lang, true),
        None if cli.command.writes_document() => (crate::lang::Lang::default(), false),
        None => (
            crate::lang::of_environment(|name| std::env::var(name).ok())
                .unwrap_or(crate::lang::Lang::En),
            false,
        ),
    };
    if cli.quiet {
        crate::progress::quiet();
    }
    crate::lang::set(lang, chosen);
    let work = work_of(&cli.command, cli.time_limit);
    let json = cli.command.json();
    let fixed = cli.time_limit.is_some();
    allocator.say(work.memory);
    crate::limits::set_budget(work.budget, fixed);
    let (done, finished) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        crate::lang::set(lang, chosen);
        // A field grown past the limit where no entry point caught it still ends cleanly.
        let outcome = crate::exact::within_limits(|| super::run(cli)).unwrap_or_else(|e| {
            Err(Failure {
                place: None,
                status: crate::status::LIMIT,
                message: tr!(
                    "{reason}; use smaller numbers, or --precision f64",
                    reason = e
                ),
            })
        });
        let _ = done.send(outcome);
    });
    let started = std::time::Instant::now();
    let outcome = loop {
        let budget = crate::limits::budget().unwrap_or(work.budget);
        match finished.recv_timeout(Duration::from_millis(50)) {
            Ok(outcome) => break outcome,
            // The worker ended without an answer: it panicked, and its message is printed.
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                let at = PANIC
                    .lock()
                    .ok()
                    .and_then(|p| p.clone())
                    .unwrap_or_default();
                break Err(Failure {
                    place: None,
                    status: crate::status::BUG,
                    message: tr!(
                        "an internal error stopped the computation ({at}); please report it with the problem file",
                        at
                    ),
                });
            }
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
        }
        if crate::limits::process_cpu_time() > budget {
            let seconds = budget.as_secs();
            crate::lang::follow_run();
            break Err(Failure {
                place: None,
                status: crate::status::LIMIT,
                message: if let Some(template) = crate::limits::template_under_way() {
                    tr!(
                        "the template {template} did not finish within {seconds} s of CPU time; look in it for a loop that does not end, or remove it from the templates folder to use raysteps's own",
                        template,
                        seconds
                    )
                } else if work.helps.is_empty() {
                    tr!(
                        "{what} did not finish within its {seconds} s of CPU time; give it more with --time-limit SECONDS",
                        what = work.what,
                        seconds
                    )
                } else {
                    tr!(
                        "{what} did not finish within its {seconds} s of CPU time; {helps}, or give it more with --time-limit SECONDS",
                        what = work.what,
                        seconds,
                        helps = work.helps
                    )
                },
            });
        }
        if started.elapsed() > budget * WALL_FACTOR {
            crate::lang::follow_run();
            break Err(Failure {
                place: None,
                status: crate::status::LIMIT,
                message: tr!(
                    "{what} waited {seconds} s without finishing (for its input, or on a machine too busy to run it); give the input as a file, or try again later",
                    what = work.what,
                    seconds = started.elapsed().as_secs()
                ),
            });
        }
    };
    // Nothing started for this command outlives it: pdflatex's process groups end and
    // their folders go, whether the work finished or was stopped, and a staging folder
    // the stopped work was filling goes too.
    crate::document::pdflatex::end_all();
    crate::output::abandon_staging();
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            if !f.message.is_empty() {
                eprintln!("raysteps: {}", terminal_text(&f.message));
                // Asked for JSON, a program reads the error as JSON on standard output too.
                if json && let Ok(text) = f.json().pretty() {
                    print!("{text}");
                }
            }
            ExitCode::from(f.status)
        }
    }
}

/// The memory stop's sentence when a teacher's template is being rendered: it names the
/// template (an endless loop there is not exact arithmetic).
fn template_past_memory() -> Option<String> {
    let template = crate::limits::template_under_way()?;
    crate::lang::follow_run();
    Some(tr!(
        "raysteps: the template {template} needs more than {limit} MiB of memory and was stopped; look in it for a loop that does not end, or remove it from the templates folder to use raysteps's own",
        template,
        limit = crate::limits::MEMORY_CEILING >> 20
    ))
}
