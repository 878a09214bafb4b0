//! Running pdflatex on a LaTeX document in a fresh private folder, and reading back the
//! PDF; the error and its place in the log when it fails.
//!
//! pdflatex is a program that reads and writes files as its input tells it to, so it runs
//! confined: no shell escape, and kpathsea's `openin_any=p` / `openout_any=p` (TeX Live's
//! "paranoid" mode), so that `\input{/etc/hostname}` in a teacher's template or a
//! document opens nothing outside pdflatex's working folder and TeX's own files. It runs
//! in its own process group with a limit on its CPU time, and [`end_all`] ends every
//! group still running and removes their folders: the binary calls it when it stops a
//! command at its budget, and at the memory ceiling ([`end_all_if_free`]), so no pdflatex
//! outlives raysteps and no `/tmp/raysteps-*` stays.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use crate::document::ReportError;

/// The figure's name next to the LaTeX file that pdflatex compiles.
pub const FIGURE: &str = "figure.png";

/// The CPU time one pdflatex run may take (or what the command has left of its budget,
/// when less): a correction compiles in well under a second; a template that loops
/// (`\loop\iftrue\repeat`) is ended by the system at this limit.
pub const CPU_SECONDS: u64 = 20;

/// The pdflatex runs under way: each one's process group and folder.
static RUNNING: Mutex<Vec<(u32, PathBuf)>> = Mutex::new(Vec::new());

/// Ends every pdflatex still running (its whole process group) and removes its folder.
/// Safe to call from any thread at any time; the runs it ends fail.
pub fn end_all() {
    let running = std::mem::take(&mut *RUNNING.lock().unwrap_or_else(|e| e.into_inner()));
    for (group, dir) in running {
        end_group(group);
        let _ = std::fs::remove_dir_all(dir);
    }
}

/// [`end_all`], unless the list of runs is locked (by the thread that reached the memory
/// ceiling, in the middle of adding a run): the clean-up [`crate::limits::Ceiling::on_stop`]
/// runs, which must never wait for a lock.
pub fn end_all_if_free() {
    let Ok(mut running) = RUNNING.try_lock() else {
        return;
    };
    for (group, dir) in std::mem::take(&mut *running) {
        end_group(group);
        let _ = std::fs::remove_dir_all(dir);
    }
}

fn end_group(group: u32) {
    #[cfg(unix)]
    if let Ok(group) = i32::try_from(group) {
        // SAFETY: kill has no memory preconditions; a group already gone gives ESRCH.
        unsafe {
            libc::kill(-group, libc::SIGKILL);
        }
    }
    #[cfg(not(unix))]
    let _ = group;
}

/// The PDF of `tex`, with `files` (name, bytes) written beside it first.
pub fn pdf(tex: &str, files: &[(String, Vec<u8>)]) -> Result<Vec<u8>, ReportError> {
    let dir = tempfile::Builder::new()
        .prefix("raysteps-")
        .tempdir()
        .map_err(|e| ReportError::Environment(format!("a folder for pdflatex: {e}")))?;
    let io = |e: std::io::Error| ReportError::Environment(format!("{}: {e}", dir.path().display()));
    for (name, bytes) in files {
        std::fs::write(dir.path().join(name), bytes).map_err(io)?;
    }
    std::fs::write(dir.path().join("correction.tex"), tex).map_err(io)?;
    run(dir.path())
}

/// The pdflatex command, confined as the module's summary says.
fn command(dir: &Path) -> std::process::Command {
    let mut command = std::process::Command::new("pdflatex");
    command
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            "correction.tex",
        ])
        .current_dir(dir)
        .env("openin_any", "p")
        .env("openout_any", "p")
        .env("shell_escape", "f")
        .env("TEXMFOUTPUT", dir)
        .stdin(std::process::Stdio::null());
    #[cfg(unix)]
    {
        use std::os::unix::process::CommandExt;
        command.process_group(0);
        // SAFETY: between fork and exec only setrlimit and sigprocmask run, which are
        // async-signal-safe and allocate nothing.
        unsafe {
            // What the command has left of its own budget, when less.
            let seconds = crate::limits::cpu_left()
                .map_or(CPU_SECONDS, |left| left.as_secs().clamp(1, CPU_SECONDS));
            command.pre_exec(move || {
                let limit = libc::rlimit {
                    rlim_cur: seconds as libc::rlim_t,
                    rlim_max: seconds as libc::rlim_t + 1,
                };
                if libc::setrlimit(libc::RLIMIT_CPU, &limit) != 0 {
                    return Err(std::io::Error::last_os_error());
                }
                // raysteps takes its signals on one thread (the mask every thread
                // inherits); pdflatex gets them as any program does.
                let mut none: libc::sigset_t = std::mem::zeroed();
                libc::sigemptyset(&mut none);
                libc::sigprocmask(libc::SIG_SETMASK, &none, std::ptr::null_mut());
                Ok(())
            });
        }
    }
    command
}

fn run(dir: &Path) -> Result<Vec<u8>, ReportError> {
    let child = command(dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn();
    let child = match child {
        Ok(c) => c,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(ReportError::Environment(tr!(
                "pdflatex is not installed; install TeX Live (Debian/Ubuntu: apt-get install texlive-latex-base texlive-latex-recommended texlive-lang-french), or write LaTeX with --format tex"
            )));
        }
        Err(e) => {
            return Err(ReportError::Environment(tr!(
                "pdflatex could not run: {reason}",
                reason = e
            )));
        }
    };
    let group = child.id();
    RUNNING
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push((group, dir.to_path_buf()));
    let output = child.wait_with_output();
    RUNNING
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .retain(|(g, _)| *g != group);
    // Whatever pdflatex started ends with it.
    end_group(group);
    let output = output.map_err(|e| {
        ReportError::Environment(tr!("pdflatex could not run: {reason}", reason = e))
    })?;
    if !output.status.success() {
        let log = String::from_utf8_lossy(&output.stdout);
        return Err(ReportError::Environment(tr!(
            "pdflatex failed: {reason}",
            reason = failure_summary(&log, output.status)
        )));
    }
    std::fs::read(dir.join("correction.pdf"))
        .map_err(|e| ReportError::Environment(tr!("pdflatex wrote no PDF: {reason}", reason = e)))
}

/// What a failed run's log says, in one line: TeX's error (`! …`) and the line it stopped
/// at (`l.12 …`); the log's last lines when it has no error line; the CPU limit when the
/// system ended it there. The log itself goes with the private folder.
fn failure_summary(log: &str, status: std::process::ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if matches!(status.signal(), Some(libc::SIGXCPU | libc::SIGKILL)) {
            return "it ran past the CPU time it was given and was ended (a template that \
                    loops?); correct the template, or remove it from the templates folder, or \
                    give the command more with --time-limit SECONDS"
                .to_owned();
        }
    }
    #[cfg(not(unix))]
    let _ = status;
    let lines: Vec<&str> = log.lines().collect();
    let one_line = |parts: &[&str]| {
        let text = parts
            .iter()
            .map(|l| l.trim())
            .filter(|l| !l.is_empty())
            .collect::<Vec<_>>()
            .join(" ");
        crate::document::escape::terminal_text(&text)
    };
    if let Some(at) = lines.iter().position(|l| l.starts_with('!')) {
        let place = lines[at..]
            .iter()
            .take(12)
            .find(|l| l.starts_with("l."))
            .copied();
        let mut parts = vec![lines[at]];
        parts.extend(place);
        return tr!(
            "{error} (the LaTeX log's error and its line)",
            error = one_line(&parts)
        );
    }
    let tail: Vec<&str> = lines
        .iter()
        .rev()
        .filter(|l| !l.trim().is_empty())
        .take(4)
        .copied()
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    tr!("the LaTeX log ends: {tail}", tail = one_line(&tail))
}
