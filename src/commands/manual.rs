//! `completions` and `man`: the shell completion script and the manual page, both made
//! from the command line's own definitions ([`crate::cli`]), so that neither can drift
//! from `--help`.

use clap::CommandFactory;

use super::*;

/// The completion script for `shell`, on standard output.
pub(super) fn completions(shell: clap_complete::Shell) -> Result<(), Failure> {
    let mut command = Cli::command();
    let mut out = Vec::new();
    clap_complete::generate(shell, &mut command, "raysteps", &mut out);
    print_bytes(&out)
}

/// The exit statuses as the manual lists them: [`crate::status`]'s, in its words.
const EXIT_STATUSES: &[(u8, &str)] = &[
    (
        crate::status::OK,
        "Everything right: the documents written, every answer right, the images equal.",
    ),
    (
        crate::status::WRONG,
        "check found a wrong answer, or compare a pixel that differs.",
    ),
    (
        crate::status::BAD_INPUT,
        "Bad input or usage: a problem file, an option, a template or an answers file, said in one sentence with its file, line and column.",
    ),
    (
        crate::status::LIMIT,
        "A limit reached: the CPU time (--time-limit), the memory ceiling, or a number too large for exact arithmetic.",
    ),
    (
        crate::status::ENVIRONMENT,
        "The environment failed: pdflatex missing or failing, or a file that could not be written.",
    ),
    (
        crate::status::BUG,
        "A bug in raysteps: please report it with the problem file.",
    ),
];

/// The manual page, roff, on standard output: clap's sections, then the exit statuses.
pub(super) fn man() -> Result<(), Failure> {
    let mut out = Vec::new();
    clap_mangen::Man::new(Cli::command())
        .render(&mut out)
        .map_err(|e| internal(e.to_string()))?;
    out.extend_from_slice(b".SH \"EXIT STATUS\"\n");
    for (status, meaning) in EXIT_STATUSES {
        // A roff line starting with a dot or a quote would be read as a request.
        out.extend_from_slice(
            format!(".TP\n{status}\n{}\n", meaning.replace('\\', "\\\\")).as_bytes(),
        );
    }
    print_bytes(&out)
}

/// `bytes` on standard output; a closed pipe ends quietly.
fn print_bytes(bytes: &[u8]) -> Result<(), Failure> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    match stdout.write_all(bytes).and_then(|()| stdout.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(Failure::new(crate::status::ENVIRONMENT, e.to_string()))
        }
        _ => Ok(()),
    }
}
