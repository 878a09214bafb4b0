//! Which arithmetic a document is computed in, and what an error found while solving says
//! and where it points.

use crate::document::{Options, ReportError};
use crate::exact::NoExactForm;
use crate::problem::{FarNumbers, Place, Problem, ProblemError, ReadInF64};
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
    far: &FarNumbers,
    read_in_f64: Option<&ReadInF64>,
    options: &Options,
) -> Result<(Precision, Option<Fallback>), ReportError> {
    match (options.precision, inexact) {
        (Precision::F64, _) => Ok((Precision::F64, None)),
        (Precision::F32, _) => Ok((Precision::F32, None)),
        (precision, None) => match read_in_f64 {
            None => Ok((Precision::Exact, None)),
            // An expression exact arithmetic refused, read in floating point.
            Some(r) if precision == Precision::Exact => Err(ProblemError {
                file: options.file.clone(),
                place: Some(r.place),
                message: tr!(
                    "{what}: {reason}; use --precision f64 or auto, which read it in floating point",
                    what = r.what,
                    reason = r.reason
                ),
            }
            .into()),
            Some(r) => Ok((
                Precision::F64,
                Some(Fallback::ExactLimits(format!("{}: {}", r.what, r.reason))),
            )),
        },
        (Precision::Exact, Some((place, e))) => Err(ProblemError {
            file: options.file.clone(),
            place: *place,
            message: match &far.f64 {
                None => tr!(
                    "{reason}; use --precision f64 or auto, or an angle that is a multiple of 1.5° or of one of its halves (0.75°, 0.375°, …)",
                    reason = e
                ),
                // f64 cannot take the problem either.
                Some(n) => tr!(
                    "{reason}, and {what} = {written} is beyond the range of f64; use an angle that is a multiple of 1.5° or of one of its halves (0.75°, 0.375°, …)",
                    reason = e,
                    what = n.what,
                    written = n.written
                ),
            },
        }
        .into()),
        (Precision::Auto, Some((_, e))) => {
            Ok((Precision::F64, Some(Fallback::Angle(e.degrees.clone(), e.constructible))))
        }
    }
}

/// What a float mode's range error, or exact arithmetic past its limits, says and where
/// it points: the file's number beyond the range when it has one, and advice that works
/// for the problem (`exact_possible`: every angle has an exact form) and for the command
/// (`--precision` only where it takes the option). `None` for the other errors.
pub(crate) fn range_error(
    e: &SolveError,
    far: &FarNumbers,
    exact_possible: bool,
    options: &Options,
) -> Option<(Option<Place>, String)> {
    match e {
        SolveError::OutOfRange(mode) => {
            let (number, min, max) = match *mode {
                "f32" => (far.f32.as_ref(), "1.2e-38", "3.4e38"),
                _ => (far.f64.as_ref(), "2.2e-308", "1.8e308"),
            };
            let advice = match (options.precision_option, exact_possible) {
                (true, _) if *mode == "f32" && far.f64.is_none() => {
                    tr!("use --precision f64 or exact, whose ranges are wider")
                }
                (true, true) => tr!("use --precision exact, which has no range limit"),
                (true, false) => tr!(
                    "scale the problem so that its values stay within that range, or use angles that are multiples of 1.5° and --precision exact"
                ),
                (false, _) => tr!("scale the problem so that its values stay within that range"),
            };
            Some(match number {
                Some(n) => (
                    Some(n.place),
                    tr!(
                        "{what} = {written} is beyond the range of {mode} (magnitudes from about {min} to {max}); {advice}",
                        what = n.what,
                        written = n.written,
                        mode,
                        min,
                        max,
                        advice
                    ),
                ),
                None => (None, tr!("{reason}; {advice}", reason = e, advice)),
            })
        }
        SolveError::Arith(crate::exact::ArithError::TooLarge(_)) => {
            let message = match (&far.f64, options.precision_option) {
                (None, true) => tr!(
                    "{reason}; use --precision f64, which computes in floating point",
                    reason = e
                ),
                (None, false) => tr!(
                    "{reason}; write the problem with simpler numbers (fewer digits and square roots)",
                    reason = e
                ),
                (Some(n), _) => tr!(
                    "{reason}, and {what} = {written} is beyond the range of f64; write the problem with smaller numbers",
                    reason = e,
                    what = n.what,
                    written = n.written
                ),
            };
            Some((None, message))
        }
        _ => None,
    }
}

/// The error of a problem the solver refused: what went wrong, what to do, and the place
/// of the part at fault (the object, or the ray).
pub fn solve_error(problem: &Problem, options: &Options, e: SolveError) -> ReportError {
    let exact_possible = problem.object.inexact_angles.is_empty();
    let (at, message) =
        range_error(&e, &problem.far, exact_possible, options).unwrap_or_else(|| {
            (
                None,
                match &e {
                    SolveError::Degenerate(_)
                    | SolveError::Singular
                    | SolveError::NoExactForm(_) => {
                        tr!("{reason}; check the object", reason = e)
                    }
                    SolveError::ZeroDirection => tr!("{reason}; check the ray", reason = e),
                    // The message says what to do already.
                    _ => format!("{e}"),
                },
            )
        });
    let place = at
        .or(match &e {
            SolveError::ReadInF64(r) => Some(r.place),
            _ => None,
        })
        .or(match e.subject() {
            Subject::Object => problem.object.place,
            Subject::Ray => problem.ray_place,
            // A value out of range anywhere: the ray, where the computation starts.
            Subject::Problem => problem.ray_place,
        });
    ProblemError {
        file: options.file.clone(),
        place,
        message,
    }
    .into()
}
