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

/// What a float mode's interval twin says of its document: whether it decides what the
/// document says (hit or miss, and which hit is seen), and an enclosure of the kept
/// intersection time, which bounds what the float values are worth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twin {
    /// The twin decides what the document says.
    pub decided: bool,
    /// [lo, hi] containing the true t of the kept hit, when there is one.
    pub t: Option<(f64, f64)>,
}

impl Twin {
    /// An exact solution's: decided, and its values are the true ones.
    pub const EXACT: Twin = Twin {
        decided: true,
        t: None,
    };
}

/// The enclosure [lo, hi] in LaTeX, its ends rounded outwards (lo down, hi up) to as many
/// significant digits as show its width, at least `digits`: every printed interval holds
/// the one computed. The French decimal comma with `decimal_comma`.
pub fn enclosure_bounds_tex(
    (lo, hi): (f64, f64),
    digits: usize,
    decimal_comma: bool,
    separator: &str,
) -> String {
    let width = (hi - lo).abs();
    let size = lo.abs().max(hi.abs());
    let shown = if width > 0.0 && size > 0.0 {
        ((size / width).log10().ceil() as usize + 2).clamp(digits, 17)
    } else {
        digits
    };
    let end = |x: f64, up: bool| directed_tex(x, shown, up, decimal_comma);
    format!(
        "\\left[{}{separator}{}\\right]",
        end(lo, false),
        end(hi, true)
    )
}

/// `x` to `digits` significant digits, rounded down (or up) so that the decimal written
/// is at most (at least) `x`, in LaTeX.
fn directed_tex(x: f64, digits: usize, up: bool, decimal_comma: bool) -> String {
    if x == 0.0 || !x.is_finite() {
        return "0".to_owned();
    }
    let text = format!("{:.*e}", digits - 1, x);
    let (mantissa, exponent) = text.split_once('e').expect("an exponent");
    let exponent: i32 = exponent.parse().expect("an exponent");
    let negative = mantissa.starts_with('-');
    let mut units: i128 = mantissa
        .trim_start_matches('-')
        .replace('.', "")
        .parse()
        .expect("digits");
    let value = |units: i128| {
        let m = units as f64 * if negative { -1.0 } else { 1.0 };
        format!("{m}e{}", exponent - digits as i32 + 1)
            .parse::<f64>()
            .expect("a number")
    };
    // Step the last digit outwards until the decimal lies on the right side of x (its
    // nearest double strictly beyond x, so that the decimal itself is too).
    let outward = |units: i128| if up != negative { units + 1 } else { units - 1 };
    while if up {
        value(units) <= x
    } else {
        value(units) >= x
    } {
        units = outward(units);
    }
    let mut written = units.to_string();
    // A carry (9.99 → 10.00) adds a digit: the exponent follows.
    let exponent = exponent + (written.len() as i32 - digits as i32);
    written.truncate(digits);
    let mut m = written.clone();
    if digits > 1 {
        m.insert(1, '.');
    }
    let m = m.trim_end_matches('0').trim_end_matches('.').to_owned();
    let m = if decimal_comma {
        m.replace('.', "{,}")
    } else {
        m
    };
    let sign = if negative { "-" } else { "" };
    if (-4..6).contains(&exponent) {
        // Positional: the mantissa's point moved by the exponent.
        let digits_only = m.replace("{,}", "").replace('.', "");
        let point = 1 + exponent;
        let body = if point <= 0 {
            format!("0.{}{}", "0".repeat((-point) as usize), digits_only)
        } else if (point as usize) >= digits_only.len() {
            format!(
                "{digits_only}{}",
                "0".repeat(point as usize - digits_only.len())
            )
        } else {
            format!(
                "{}.{}",
                &digits_only[..point as usize],
                &digits_only[point as usize..]
            )
        };
        let body = if decimal_comma {
            body.replace('.', "{,}")
        } else {
            body
        };
        format!("{sign}{body}")
    } else {
        format!("{sign}{m} \\cdot 10^{{{exponent}}}")
    }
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
            Some(r) if precision == Precision::Exact => Err(ReportError::Limit(ProblemError { limit: false,
                file: options.file.clone(),
                place: Some(r.place),
                message: tr!(
                    "{what}: {reason}; use --precision f64 or auto, which read it in floating point",
                    what = r.what,
                    reason = r.reason
                ),
            })),
            Some(r) => Ok((
                Precision::F64,
                Some(Fallback::ExactLimits(format!("{}: {}", r.what, r.reason))),
            )),
        },
        (Precision::Exact, Some((place, e))) => Err(ProblemError { limit: false,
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
    let error = ProblemError {
        limit: false,
        file: options.file.clone(),
        place,
        message,
    };
    // Past the exact engine's size: a limit, not a mistake in the file.
    if matches!(
        e,
        SolveError::Arith(crate::exact::ArithError::TooLarge(_)) | SolveError::ReadInF64(_)
    ) {
        ReportError::Limit(error)
    } else {
        error.into()
    }
}
