//! The `raysteps` binary: parse the command line, run the library, print errors once.
//! Exit status: 0 on success, 2 for bad input or usage, 1 for anything else; 128 + the
//! signal's number when SIGTERM, SIGINT or SIGHUP ends it (its staging folders removed).
//!
//! Limits, so that no input can exhaust the machine: every input is read through
//! `raysteps::input` (at most 1 MiB, a device or FIFO at most 3 s); a command has
//! `TIME_BUDGET` of CPU time to finish (more in proportion to the work it asks, or
//! `--time-limit`) and `MEMORY_CEILING` bytes of memory, past which it stops with a
//! message naming what ran out and what helps; output files are written through `raysteps::output`, all or none, and never
//! over an existing file without `--force`.

use std::process::ExitCode;
use std::time::Duration;

use clap::Parser;
use raysteps::cli::Cli;
use raysteps::commands::{self, Failure, MEMORY_OTHER, work_of};
use raysteps::document::escape::terminal_text;

/// The most memory one command may use.
const MEMORY_CEILING: usize = 1 << 30;

#[global_allocator]
static ALLOCATOR: raysteps::limits::Ceiling =
    raysteps::limits::Ceiling::new(MEMORY_CEILING, MEMORY_OTHER);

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
                raysteps::output::abandon_staging();
                raysteps::document::pdflatex::end_all_if_free();
                std::process::exit(128 + signal);
            }
        });
    }
}

/// Where the worker panicked and what it said, for the one sentence that reports a bug.
static PANIC: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

fn main() -> ExitCode {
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
    ALLOCATOR.on_stop(raysteps::document::pdflatex::end_all_if_free);
    ALLOCATOR.explain(template_past_memory);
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
        raysteps::progress::enable();
    }
    // The messages' language: --lang, else the problem file's (once read), else the
    // environment's locale, else English.
    let (lang, chosen) = match cli.command.lang() {
        Some(lang) => (lang, true),
        None => (
            raysteps::lang::of_environment(|name| std::env::var(name).ok())
                .unwrap_or(raysteps::lang::Lang::En),
            false,
        ),
    };
    raysteps::lang::set(lang, chosen);
    let work = work_of(&cli.command, cli.time_limit);
    let json = cli.command.json();
    let fixed = cli.time_limit.is_some();
    ALLOCATOR.say(work.memory);
    raysteps::limits::set_budget(work.budget, fixed);
    let (done, finished) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        raysteps::lang::set(lang, chosen);
        // A field grown past the limit where no entry point caught it still ends cleanly.
        let outcome = raysteps::exact::within_limits(|| commands::run(cli)).unwrap_or_else(|e| {
            Err(Failure {
                place: None,
                status: raysteps::status::LIMIT,
                message: raysteps::tr!(
                    "{reason}; use smaller numbers, or --precision f64",
                    reason = e
                ),
            })
        });
        let _ = done.send(outcome);
    });
    let started = std::time::Instant::now();
    let outcome = loop {
        let budget = raysteps::limits::budget().unwrap_or(work.budget);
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
                    status: raysteps::status::BUG,
                    message: raysteps::tr!(
                        "an internal error stopped the computation ({at}); please report it with the problem file",
                        at
                    ),
                });
            }
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
        }
        if raysteps::limits::process_cpu_time() > budget {
            let seconds = budget.as_secs();
            raysteps::lang::follow_run();
            break Err(Failure {
                place: None,
                status: raysteps::status::LIMIT,
                message: if let Some(template) = raysteps::limits::template_under_way() {
                    raysteps::tr!(
                        "the template {template} did not finish within {seconds} s of CPU time; look in it for a loop that does not end, or remove it from the templates folder to use raysteps's own",
                        template,
                        seconds
                    )
                } else if work.helps.is_empty() {
                    raysteps::tr!(
                        "{what} did not finish within its {seconds} s of CPU time; give it more with --time-limit SECONDS",
                        what = work.what,
                        seconds
                    )
                } else {
                    raysteps::tr!(
                        "{what} did not finish within its {seconds} s of CPU time; {helps}, or give it more with --time-limit SECONDS",
                        what = work.what,
                        seconds,
                        helps = work.helps
                    )
                },
            });
        }
        if started.elapsed() > budget * WALL_FACTOR {
            raysteps::lang::follow_run();
            break Err(Failure {
                place: None,
                status: raysteps::status::LIMIT,
                message: raysteps::tr!(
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
    raysteps::document::pdflatex::end_all();
    raysteps::output::abandon_staging();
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
    let template = raysteps::limits::template_under_way()?;
    raysteps::lang::follow_run();
    Some(raysteps::tr!(
        "raysteps: the template {template} needs more than {limit} MiB of memory and was stopped; look in it for a loop that does not end, or remove it from the templates folder to use raysteps's own",
        template,
        limit = MEMORY_CEILING >> 20
    ))
}
