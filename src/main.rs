//! The `raysteps` binary: its memory ceiling as the global allocator, and the library's
//! command line ([`raysteps::command_line`]), which parses the arguments, runs the command
//! within its limits and ends with the exit status of its kind.

use std::process::ExitCode;

#[global_allocator]
static ALLOCATOR: raysteps::limits::Ceiling = raysteps::command_line_ceiling();

fn main() -> ExitCode {
    raysteps::command_line(&ALLOCATOR)
}
