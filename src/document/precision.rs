//! Which arithmetic a document is computed in, and what an error found while solving says
//! and where it points.

use crate::document::{Options, ReportError};
use crate::exact::NoExactForm;
use crate::problem::{Place, Problem, ProblemError};
use crate::solve::{SolveError, Subject};

/// Why a document asked for in exact arithmetic (`--precision auto`) is computed in f64,
/// which it says in a note.
#[derive(Clone, Debug, PartialEq)]
pub enum Fallback {
    /// An angle without an exact cosine and sine, in degrees as written, and whether it has
    /// one in square roots that raysteps does not build (see `exact::NoExactForm`).
    Angle(String, bool),
    /// The exact numbers grow past the exact engine's limits (what ran out: "a radicand",
    /// "more than 16 square roots").
    ExactLimits(String),
}

/// The arithmetic a solution is computed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Precision {
    /// Exact when every input has an exact form, else f64 with a note.
    Auto,
    /// Exact arithmetic; an input without exact form is an error.
    Exact,
    /// IEEE double precision, stable formulas.
    F64,
    /// IEEE single precision, stable formulas.
    F32,
}

/// The mode a problem or a scene is solved in, when its first angle without an exact form
/// is `inexact`, and for a fallback to f64 the angle that caused it (in degrees, as
/// written).
pub fn choose_for(
    inexact: Option<&(Option<Place>, NoExactForm)>,
    options: &Options,
) -> Result<(Precision, Option<Fallback>), ReportError> {
    match (options.precision, inexact) {
        (Precision::F64, _) => Ok((Precision::F64, None)),
        (Precision::F32, _) => Ok((Precision::F32, None)),
        (_, None) => Ok((Precision::Exact, None)),
        (Precision::Exact, Some((place, e))) => Err(ProblemError {
            file: options.file.clone(),
            place: *place,
            message: tr!(
                "{reason}; use --precision f64 or auto, or an angle that is a multiple of 1.5° or of one of its halves (0.75°, 0.375°, …)",
                reason = e
            ),
        }
        .into()),
        (Precision::Auto, Some((_, e))) => {
            Ok((Precision::F64, Some(Fallback::Angle(e.degrees.clone(), e.constructible))))
        }
    }
}

/// The error of a problem the solver refused: what went wrong, what to do, and the place
/// of the part at fault (the object, or the ray).
pub fn solve_error(problem: &Problem, options: &Options, e: SolveError) -> ReportError {
    let message = match &e {
        SolveError::OutOfRange(_) => tr!("{reason}; use --precision exact", reason = e),
        SolveError::Arith(crate::exact::ArithError::TooLarge(_)) => {
            tr!(
                "{reason}; use --precision f64, which computes in floating point",
                reason = e
            )
        }
        SolveError::Arith(_) => format!("{e}"),
        SolveError::Degenerate(_) | SolveError::Singular | SolveError::NoExactForm(_) => {
            tr!("{reason}; check the object", reason = e)
        }
        SolveError::ZeroDirection => tr!("{reason}; check the ray", reason = e),
        // The message says what to do already.
        SolveError::NoNormal(_) => format!("{e}"),
    };
    let place = match e.subject() {
        Subject::Object => problem.object.place,
        Subject::Ray => problem.ray_place,
        // A value out of range anywhere: the ray, where the computation starts.
        Subject::Problem => problem.ray_place,
    };
    ProblemError {
        file: options.file.clone(),
        place,
        message,
    }
    .into()
}
