//! raysteps writes step-by-step worked solutions for ray-tracing exercises with 4×4
//! transformation matrices, the way the course "Les calculs matriciels dans le ray
//! tracing" sets them: a ray r(t) = r₀ + v·t meets a unit object moved into the world by
//! M(object→world) = Tr·Rz·Ry·Rx·Sc.
//!
//! The pipeline, one module per arrow:
//! problem file → [`problem`] (typed, exact: one object and a ray, or a scene of objects,
//! a ray or a camera, and lights) → [`solve`] (every step, as data: each object, the
//! camera's ray, the visible hit, its shading, all traced through one prepared world by one
//! trace) → the document's view of it (the values each template reads) → a `backend` and
//! its template → document, and beside it solution → [`figure`].
//!
//! - [`exact`]: exact real numbers (rationals and nested square roots) with exact sign
//!   decisions, canonical forms, parsing and printing; [`interval`]: the rigorous bounds
//!   of the float modes;
//! - [`geometry`]: the [`Scalar`] trait the solver is generic over (exact, f64, f32 and
//!   intervals), vectors and matrices, the slides' transformations, and the shapes, one
//!   file each behind one abstraction ([`geometry::shape`]);
//! - [`document`]: precision choice, templates and catalogues, one backend per format;
//! - [`class`]: variants, the sheet and key, the Moodle quiz, the checker;
//! - [`accuracy`]: what each float mode costs and loses, against exact.
//!
//! ```
//! use raysteps::{Exact, problem::Problem, solve::solve};
//!
//! let solution = solve::<Exact>(&Problem::situation_a()).unwrap();
//! let first = &solution.hits[solution.first_hit.unwrap()];
//! assert_eq!(first.t.to_plain(), "3 - 2*sqrt(10)/5");
//! assert_eq!(first.t.to_latex(), r"3 - \frac{2\sqrt{10}}{5}");
//! assert_eq!(first.t.to_decimal(8).to_string(), "1.7350889");
//! ```
//!
//! Around the pipeline, the edges a hostile or unlucky input meets: [`input`] reads every
//! file with a size and time bound, [`output`] writes a command's files all or none and
//! never through a planted link nor into another user's staging folder, [`limits`] is the
//! memory ceiling the binary installs and the CPU time it counts, and [`document::escape`]
//! and [`document::html`] make a problem's text inert in every format and on the terminal.
//! [`rng`] is the seeded generator of classes and random accuracy runs; [`status`] the
//! exit statuses, one for each kind of ending, and [`contract`] the JSON outputs' version and
//! schemas.
//! [`command_line`] is the command line itself, which the thin binary calls (its definition,
//! its commands and its progress bar are the crate's own); [`lang`] the two languages and
//! the command line's own messages in them.
//!
//! Conventions, stated once: column vectors (M·v), matrices displayed row by row,
//! right-handed rotations, angles in degrees in problem files.

// Every public item says what it is: the library is read as well as run (#41).
#![warn(missing_docs)]

#[macro_use]
pub mod lang;

pub mod accuracy;
pub mod class;
mod cli;
mod commands;
pub mod contract;
pub mod document;
pub mod exact;
pub mod figure;
pub mod geometry;
pub mod input;
pub mod interval;
pub mod limits;
pub mod output;
pub mod problem;
mod progress;
pub mod rng;
pub mod solve;
pub mod status;

pub use exact::{ArithError, Exact, Rational};

/// The `raysteps` command line, as the binary runs it: the arguments parsed, the command
/// run within its CPU time and memory, and the exit status of its ending ([`status`]).
/// `allocator` is the binary's global allocator, made by [`command_line_ceiling`]: the
/// run tells it how much memory the command may use and what to say past it.
pub fn command_line(allocator: &'static limits::Ceiling) -> std::process::ExitCode {
    commands::supervise::run(allocator)
}

/// The memory ceiling the `raysteps` binary installs as its global allocator:
/// [`limits::MEMORY_CEILING`] bytes, and the sentence it ends with past them until a
/// command names its own.
pub const fn command_line_ceiling() -> limits::Ceiling {
    limits::Ceiling::new(limits::MEMORY_CEILING, commands::MEMORY_OTHER)
}
pub use geometry::scalar::Scalar;
