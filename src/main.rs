//! The `raysteps` binary: parse the command line, run the library, print errors once.
//! Exit status: 0 on success, 2 for bad input or usage, 1 for anything else.

use std::process::ExitCode;

use clap::Parser;
use raysteps::cli::{Cli, Command, Format};
use raysteps::exact::Exact;
use raysteps::problem::Problem;
use raysteps::solve::solve;
use raysteps::view::SolutionJson;

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Solve {
            format: Format::Json,
        } => {
            let solution = solve::<Exact>(&Problem::situation_a()).map_err(|e| e.to_string())?;
            let json = serde_json::to_string_pretty(&SolutionJson::of(&solution))
                .map_err(|e| e.to_string())?;
            println!("{json}");
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("raysteps: {message}");
            ExitCode::from(1)
        }
    }
}
