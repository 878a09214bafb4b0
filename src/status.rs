//! The exit statuses of every command: the contract scripts and autograders rely on, the
//! same in README and the manual page. Each kind of ending has its own; a kind never
//! shares one with another.

/// Everything right: the document written, every answer right, the images equal.
pub const OK: u8 = 0;

/// `check` found a wrong answer, or `compare` a pixel that differs.
pub const WRONG: u8 = 1;

/// Bad input or usage: a problem file, an option, a template, an answers file, said in one
/// sentence with its place.
pub const BAD_INPUT: u8 = 2;

/// A limit reached: the CPU time, the memory ceiling, or the exact engine's size (a number
/// or a field too large for exact arithmetic).
pub const LIMIT: u8 = 3;

/// The environment failed: a tool raysteps runs (pdflatex) is missing or failed, or a file
/// could not be written (a full disk, a folder without permission, another run's lock).
pub const ENVIRONMENT: u8 = 4;

/// A bug in raysteps (it panicked, or could not serialise its own output): the message asks
/// to report it with the problem file. 70 is sysexits' EX_SOFTWARE.
pub const BUG: u8 = 70;
