//! The command line: clap's derive, whose doc comments are the help text. No arithmetic
//! here; each subcommand hands its arguments to the library.

use clap::{Parser, Subcommand, ValueEnum};

/// Step-by-step worked solutions for ray-tracing exercises with 4×4 matrices.
#[derive(Debug, Parser)]
#[command(name = "raysteps", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Solve the slides' Situation A step by step.
    Solve {
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Json)]
        format: Format,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Every step as JSON: {value, exact, latex} for each number.
    Json,
}
