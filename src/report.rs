//! From a problem to a finished document: the precision mode is chosen, the solver runs,
//! the solution becomes a view, and the view is serialised (JSON) or rendered through the
//! built-in tera templates (Markdown).
//!
//! Templates are embedded with `include_str!`; the language strings come from one
//! catalogue per language (`templates/strings/*.toml`), so each format has one template.

use std::fmt;

use std::collections::BTreeMap;

use serde::Serialize;

use crate::exact::Exact;
use crate::problem::{Lang, Problem, ProblemError};
use crate::scalar::Scalar;
use crate::solve::{Solution, SolveError, solve};
use crate::view::{DisplayPolicy, DocumentView, SolutionJson};

/// The built-in templates, by name.
const TEMPLATES: &[(&str, &str)] =
    &[("solution.md", include_str!("../templates/solution.md.tera"))];

/// The language catalogues.
fn strings(lang: Lang) -> BTreeMap<String, String> {
    let text = match lang {
        Lang::Fr => include_str!("../templates/strings/fr.toml"),
        Lang::En => include_str!("../templates/strings/en.toml"),
    };
    toml::from_str(text).expect("the built-in catalogues are valid TOML")
}

/// Problem text (title, statement) made inert in Markdown: raw HTML is shown, not run,
/// and a title cannot open a new block.
pub fn escape_markdown(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            _ => out.push(c),
        }
    }
    out
}

fn render_markdown(view: &DocumentView, lang: Lang) -> Result<String, ReportError> {
    #[derive(Serialize)]
    struct Context<'a> {
        #[serde(flatten)]
        view: &'a DocumentView,
        t: BTreeMap<String, String>,
    }
    let mut tera = tera::Tera::new();
    for (name, text) in TEMPLATES {
        tera.add_raw_template(name, text)
            .map_err(|e| ReportError::Internal(format!("template {name}: {e}")))?;
    }
    let context = tera::Context::from_serialize(&Context {
        view,
        t: strings(lang),
    })
    .map_err(|e| ReportError::Internal(e.to_string()))?;
    tera.render("solution.md", &context)
        .map_err(|e| ReportError::Internal(format!("template solution.md: {e}")))
}

fn document<S: Scalar>(
    problem: &Problem,
    solution: &Solution<S>,
    options: &Options,
    note: Option<String>,
) -> Result<String, ReportError> {
    match options.format {
        Format::Json => serde_json::to_string_pretty(&SolutionJson::of(solution))
            .map(|s| s + "\n")
            .map_err(|e| ReportError::Internal(e.to_string())),
        Format::Markdown => {
            let lang = options.lang.or(problem.lang).unwrap_or_default();
            let view = DocumentView::of(
                problem,
                solution,
                lang,
                &DisplayPolicy::for_lang(lang),
                note,
                escape_markdown,
            );
            render_markdown(&view, lang)
        }
    }
}

/// The arithmetic a solution is computed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// Exact when every input has an exact form, else f64 with a note.
    Auto,
    Exact,
    F64,
}

/// The output formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Markdown,
    Json,
}

/// What the caller asks for.
#[derive(Clone, Debug)]
pub struct Options {
    pub format: Format,
    /// Overrides the problem file's `lang`.
    pub lang: Option<Lang>,
    pub precision: Precision,
    /// The problem's name in errors (its file name).
    pub file: String,
}

/// Why no document was produced.
#[derive(Debug)]
pub enum ReportError {
    /// The problem itself is at fault: exit status 2.
    Input(ProblemError),
    /// Anything else: exit status 1.
    Internal(String),
}

impl fmt::Display for ReportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReportError::Input(e) => e.fmt(f),
            ReportError::Internal(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ReportError {}

/// The mode a problem is solved in, and the note that explains a fallback.
fn choose(
    problem: &Problem,
    options: &Options,
) -> Result<(Precision, Option<String>), ReportError> {
    let inexact = problem.inexact_angles.first();
    match (options.precision, inexact) {
        (Precision::F64, _) => Ok((Precision::F64, None)),
        (_, None) => Ok((Precision::Exact, None)),
        (Precision::Exact, Some((place, e))) => Err(ReportError::Input(ProblemError {
            file: options.file.clone(),
            place: *place,
            message: format!(
                "{e}; use --precision f64 or auto, or an angle that is a multiple of 1.5°"
            ),
        })),
        (Precision::Auto, Some((_, e))) => Ok((Precision::F64, Some(e.to_string()))),
    }
}

fn solve_error(problem: &Problem, options: &Options, e: SolveError) -> ReportError {
    ReportError::Input(ProblemError {
        file: options.file.clone(),
        place: problem.ray_place,
        message: match e {
            SolveError::RayInPlane => format!("{e}; move the ray's origin off the plane"),
            SolveError::Arith(_) => format!("{e}"),
            _ => format!("{e}; check the object and the ray"),
        },
    })
}

/// The document for `problem`, as text.
pub fn render(problem: &Problem, options: &Options) -> Result<String, ReportError> {
    let (precision, note) = choose(problem, options)?;
    match precision {
        Precision::F64 => {
            let s = solve::<f64>(problem).map_err(|e| solve_error(problem, options, e))?;
            document(problem, &s, options, note)
        }
        _ => {
            let s = solve::<Exact>(problem).map_err(|e| solve_error(problem, options, e))?;
            document(problem, &s, options, note)
        }
    }
}
