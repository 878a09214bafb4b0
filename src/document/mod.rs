//! From a problem to a finished document: the precision mode is chosen, the solver runs,
//! the solution becomes a view, and the view is serialised (JSON) or rendered through a
//! tera template (Markdown, LaTeX), HTML being the Markdown turned into a page with MathML,
//! and PDF the LaTeX run through pdflatex.
//!
//! One template per format, embedded with `include_str!` and replaceable from a folder
//! (`--templates DIR`); the sentences come from one catalogue per language
//! (`templates/strings/*.toml`), which the same folder may also replace.

pub mod escape;
pub mod html;
pub mod view;

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::document::view::{DisplayPolicy, DocumentView, FigureView, SolutionJson};
use crate::exact::Exact;
use crate::geometry::scalar::Scalar;
use crate::interval::Interval;
use crate::problem::{Lang, Problem, ProblemError};
use crate::solve::{Solution, SolveError, solve};

/// The arithmetic a solution is computed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// Exact when every input has an exact form, else f64 with a note.
    Auto,
    Exact,
    F64,
    F32,
}

/// The output formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Markdown,
    Latex,
    Html,
    Pdf,
    Json,
}

impl Format {
    /// The file extension of the format's output.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Markdown => "md",
            Format::Latex => "tex",
            Format::Html => "html",
            Format::Pdf => "pdf",
            Format::Json => "json",
        }
    }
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
    /// Significant digits of the decimals in documents.
    pub digits: usize,
    /// Exact forms longer than this many characters are shown as decimals.
    pub max_exact_len: usize,
    /// LaTeX: the body only, to `\input` into another document.
    pub fragment: bool,
    /// A folder whose templates and catalogues replace the built-in ones.
    pub templates: Option<PathBuf>,
    /// Draw the figure: embedded in HTML and PDF, and in Markdown and LaTeX when
    /// `figure_file` names the file written beside the document.
    pub figure: bool,
    pub figure_file: Option<String>,
    /// The figure's size in pixels, both panels.
    pub figure_size: (u32, u32),
}

impl Options {
    /// The defaults of the command line for one format.
    pub fn new(format: Format) -> Options {
        Options {
            format,
            lang: None,
            precision: Precision::Auto,
            file: "problem".to_owned(),
            digits: 4,
            max_exact_len: 48,
            fragment: false,
            templates: None,
            figure: true,
            figure_file: None,
            figure_size: (960, 360),
        }
    }
}

/// Why no document was produced.
#[derive(Debug)]
pub enum ReportError {
    /// The problem or the teacher's templates are at fault: exit status 2.
    Input(String),
    /// Anything else (a tool missing, a file not written): exit status 1.
    Internal(String),
}

impl fmt::Display for ReportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReportError::Input(m) | ReportError::Internal(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ReportError {}

impl From<ProblemError> for ReportError {
    fn from(e: ProblemError) -> ReportError {
        ReportError::Input(e.to_string())
    }
}

/// A finished document: text, or the bytes of a PDF.
pub enum Document {
    Text(String),
    Binary(Vec<u8>),
}

/// A document and the files it refers to, to be written beside it.
pub struct Rendered {
    pub document: Document,
    /// (file name, bytes): the figure, when the document links to it.
    pub files: Vec<(String, Vec<u8>)>,
}

/// The built-in templates: (name, file in a templates folder, text).
pub const TEMPLATES: &[(&str, &str, &str)] = &[
    (
        "solution.md",
        "solution.md.tera",
        include_str!("../../templates/solution.md.tera"),
    ),
    (
        "solution.tex",
        "solution.tex.tera",
        include_str!("../../templates/solution.tex.tera"),
    ),
    (
        "page.html",
        "page.html.tera",
        include_str!("../../templates/page.html.tera"),
    ),
    (
        "sheet.md",
        "sheet.md.tera",
        include_str!("../../templates/sheet.md.tera"),
    ),
    (
        "key.md",
        "key.md.tera",
        include_str!("../../templates/key.md.tera"),
    ),
    (
        "sheet.tex",
        "sheet.tex.tera",
        include_str!("../../templates/sheet.tex.tera"),
    ),
    (
        "key.tex",
        "key.tex.tera",
        include_str!("../../templates/key.tex.tera"),
    ),
];

/// The built-in catalogues: (language, file in a templates folder, text).
pub const CATALOGUES: &[(Lang, &str, &str)] = &[
    (
        Lang::Fr,
        "strings/fr.toml",
        include_str!("../../templates/strings/fr.toml"),
    ),
    (
        Lang::En,
        "strings/en.toml",
        include_str!("../../templates/strings/en.toml"),
    ),
];

/// The built-in templates and catalogues as (path in a templates folder, text), to write
/// into a folder as a starting point.
pub fn template_files() -> Vec<(&'static str, &'static str)> {
    TEMPLATES
        .iter()
        .map(|(_, f, t)| (*f, *t))
        .chain(CATALOGUES.iter().map(|(_, f, t)| (*f, *t)))
        .collect()
}

/// The text of a template or catalogue: the teacher's file when the folder has one.
fn source(dir: Option<&Path>, file: &str, builtin: &str) -> Result<(String, String), ReportError> {
    if let Some(dir) = dir {
        let path = dir.join(file);
        if path.exists() {
            let text = crate::input::read_text(&path).map_err(|e| {
                ReportError::Input(e.message(&path.display().to_string(), "template"))
            })?;
            return Ok((path.display().to_string(), text));
        }
    }
    Ok((format!("built-in {file}"), builtin.to_owned()))
}

/// The language catalogue: the teacher's file in `dir` when there is one.
pub fn strings(lang: Lang, dir: Option<&Path>) -> Result<BTreeMap<String, String>, ReportError> {
    let (_, file, builtin) = CATALOGUES
        .iter()
        .find(|(l, _, _)| *l == lang)
        .expect("a catalogue per language");
    let (shown, text) = source(dir, file, builtin)?;
    toml::from_str(&text).map_err(|e| {
        let message = e.message().trim_end().to_owned();
        ReportError::Input(format!(
            "{shown}: {message}; a catalogue is `key = \"sentence\"` lines"
        ))
    })
}

/// The templates, and for each the name errors show (the teacher's file, or "built-in …").
struct Templates {
    tera: tera::Tera,
    shown: BTreeMap<&'static str, String>,
}

fn templates(dir: Option<&Path>) -> Result<Templates, ReportError> {
    let mut tera = tera::Tera::new();
    let mut shown_names = BTreeMap::new();
    for (name, file, builtin) in TEMPLATES {
        let (shown, text) = source(dir, file, builtin)?;
        tera.add_raw_template(name, &text)
            .map_err(|e| ReportError::Input(format!("{shown}: {}", error_chain(&e))))?;
        shown_names.insert(*name, shown);
    }
    Ok(Templates {
        tera,
        shown: shown_names,
    })
}

impl Templates {
    fn render(&self, name: &str, context: &impl Serialize) -> Result<String, ReportError> {
        let context = tera::Context::from_serialize(context)
            .map_err(|e| ReportError::Internal(error_chain(&e)))?;
        self.tera.render(name, &context).map_err(|e| {
            let shown = self.shown.get(name).map_or(name, String::as_str);
            ReportError::Input(format!("{shown}: {}", error_chain(&e)))
        })
    }
}

fn error_chain(e: &dyn std::error::Error) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        text.push_str(": ");
        text.push_str(&s.to_string());
        source = s.source();
    }
    text
}

/// The context every document template receives: the view, the sentences `t`, and
/// `fragment` (LaTeX body only).
#[derive(Serialize)]
struct Context<'a> {
    #[serde(flatten)]
    view: &'a DocumentView,
    t: BTreeMap<String, String>,
    fragment: bool,
}

/// The mode a problem is solved in, and the note that explains a fallback.
fn choose(
    problem: &Problem,
    options: &Options,
) -> Result<(Precision, Option<String>), ReportError> {
    match (options.precision, problem.inexact_angles.first()) {
        (Precision::F64, _) => Ok((Precision::F64, None)),
        (Precision::F32, _) => Ok((Precision::F32, None)),
        (_, None) => Ok((Precision::Exact, None)),
        (Precision::Exact, Some((place, e))) => Err(ProblemError {
            file: options.file.clone(),
            place: *place,
            message: format!(
                "{e}; use --precision f64 or auto, or an angle that is a multiple of 1.5°"
            ),
        }
        .into()),
        (Precision::Auto, Some((_, e))) => Ok((Precision::F64, Some(e.to_string()))),
    }
}

fn solve_error(problem: &Problem, options: &Options, e: SolveError) -> ReportError {
    let message = match e {
        SolveError::RayInPlane => format!("{e}; move the ray's origin off the plane"),
        SolveError::OutOfRange(_) => format!("{e}; use --precision exact"),
        SolveError::Arith(crate::exact::ArithError::TooLarge(_)) => {
            format!("{e}; use --precision f64, which computes in floating point")
        }
        SolveError::Arith(_) => format!("{e}"),
        _ => format!("{e}; check the object and the ray"),
    };
    ProblemError {
        file: options.file.clone(),
        place: problem.ray_place,
        message,
    }
    .into()
}

/// The document for `problem`, with the files it refers to.
pub fn render(problem: &Problem, options: &Options) -> Result<Rendered, ReportError> {
    let (precision, note) = choose(problem, options)?;
    match precision {
        Precision::F64 => float_document::<f64>(problem, options, note),
        Precision::F32 => float_document::<f32>(problem, options, note),
        _ => {
            let s = solve::<Exact>(problem).map_err(|e| solve_error(problem, options, e))?;
            document(problem, &s, options, note, false)
        }
    }
}

/// The panel labels in the document's language.
fn figure_labels(t: &BTreeMap<String, String>) -> [String; 2] {
    ["world_space", "object_space"].map(|k| t.get(k).cloned().unwrap_or_default())
}

fn draw_figure<S: Scalar>(
    problem: &Problem,
    solution: &Solution<S>,
    t: &BTreeMap<String, String>,
    size: (u32, u32),
) -> Vec<u8> {
    let labels = figure_labels(t);
    let scene = crate::figure::Scene::from_solution(problem, solution);
    crate::figure::render(&scene, size.0, size.1, [&labels[0], &labels[1]]).png()
}

/// The figure of `problem` as a PNG, labelled in the options' language.
pub fn figure_png(problem: &Problem, options: &Options) -> Result<Vec<u8>, ReportError> {
    let lang = options.lang.or(problem.lang).unwrap_or_default();
    let t = strings(lang, options.templates.as_deref())?;
    // The figure is drawn in f32 whatever the document's precision; f64 solves it.
    let s = solve::<f64>(problem).map_err(|e| solve_error(problem, options, e))?;
    Ok(draw_figure(problem, &s, &t, options.figure_size))
}

/// A float mode's document, warned when its interval twin cannot decide hit or miss.
fn float_document<F: crate::interval::Float>(
    problem: &Problem,
    options: &Options,
    note: Option<String>,
) -> Result<Rendered, ReportError> {
    let s = solve::<F>(problem).map_err(|e| solve_error(problem, options, e))?;
    let uncertain = !solve::<Interval<F>>(problem)
        .as_ref()
        .is_ok_and(crate::accuracy::decided);
    document(problem, &s, options, note, uncertain)
}

/// One variant in the answer key: its view, and its full correction with headings one
/// level down.
#[derive(Serialize)]
struct KeyEntry {
    view: DocumentView,
    correction: String,
}

/// The exercise sheet and the answer key of a set of variants, in Markdown or HTML.
pub fn sheet_and_key(
    variants: &[crate::class::variants::Variant],
    title: Option<&str>,
    options: &Options,
) -> Result<(String, String), ReportError> {
    let lang = options.lang.unwrap_or_default();
    let dir = options.templates.as_deref();
    let templates = templates(dir)?;
    let t = strings(lang, dir)?;
    let policy = DisplayPolicy {
        digits: options.digits.max(1),
        max_exact_len: options.max_exact_len,
        ..DisplayPolicy::for_lang(lang)
    };
    let mut views = Vec::new();
    let mut entries = Vec::new();
    for v in variants {
        let solution =
            solve::<Exact>(&v.problem).map_err(|e| solve_error(&v.problem, options, e))?;
        let mut problem = v.problem.clone();
        problem.title = Some(format!(
            "{} {}",
            t.get("exercise").cloned().unwrap_or_default(),
            v.number
        ));
        let latex = options.format == Format::Latex;
        let escaper = if latex {
            &escape::LATEX
        } else {
            &escape::MARKDOWN
        };
        let view = DocumentView::of(&problem, &solution, lang, &policy, None, escaper);
        let context = Context {
            view: &view,
            t: t.clone(),
            fragment: true,
        };
        // Each correction one heading level down, under its exercise.
        let correction = if latex {
            templates
                .render("solution.tex", &context)?
                .replace("\\subsection*", "\\subsubsection*")
                .replace("\\section*", "\\subsection*")
        } else {
            let md = templates.render("solution.md", &context)?;
            md.lines()
                .map(|l| {
                    if l.starts_with('#') {
                        format!("#{l}")
                    } else {
                        l.to_owned()
                    }
                })
                .collect::<Vec<_>>()
                .join("\n")
        };
        views.push(view.clone());
        entries.push(KeyEntry { view, correction });
    }
    #[derive(Serialize)]
    struct Set<'a, T: Serialize> {
        title: Option<String>,
        variants: &'a [T],
        t: &'a BTreeMap<String, String>,
        lang: &'static str,
    }
    let latex = options.format == Format::Latex;
    let title = title.map(if latex {
        escape::latex_text
    } else {
        escape::markdown_title
    });
    let ext = if latex { "tex" } else { "md" };
    let lang_code = lang.code();
    let sheet = templates.render(
        &format!("sheet.{ext}"),
        &Set {
            title: title.clone(),
            variants: &views,
            t: &t,
            lang: lang_code,
        },
    )?;
    let key = templates.render(
        &format!("key.{ext}"),
        &Set {
            title,
            variants: &entries,
            t: &t,
            lang: lang_code,
        },
    )?;
    if options.format != Format::Html {
        return Ok((sheet, key));
    }
    let page = |markdown: &str, heading: &str| {
        templates.render(
            "page.html",
            &Page {
                lang: lang.code(),
                title: escape::html_text(heading),
                body: crate::document::html::from_markdown(markdown),
            },
        )
    };
    Ok((
        page(&sheet, t.get("sheet_title").map_or("", String::as_str))?,
        page(&key, t.get("key_title").map_or("", String::as_str))?,
    ))
}

/// The document as text; an error for PDF.
pub fn render_text(problem: &Problem, options: &Options) -> Result<String, ReportError> {
    match render(problem, options)?.document {
        Document::Text(t) => Ok(t),
        Document::Binary(_) => Err(ReportError::Internal("a PDF is not text".into())),
    }
}

fn document<S: Scalar>(
    problem: &Problem,
    solution: &Solution<S>,
    options: &Options,
    note: Option<String>,
    decision_uncertain: bool,
) -> Result<Rendered, ReportError> {
    let text = |document| {
        Ok(Rendered {
            document,
            files: Vec::new(),
        })
    };
    if options.format == Format::Json {
        return serde_json::to_string_pretty(&SolutionJson::of(solution))
            .map_err(|e| ReportError::Internal(e.to_string()))
            .and_then(|s| text(Document::Text(s + "\n")));
    }
    let lang = options.lang.or(problem.lang).unwrap_or_default();
    let mut policy = DisplayPolicy::for_lang(lang);
    policy.digits = options.digits.max(1);
    policy.max_exact_len = options.max_exact_len;
    let dir = options.templates.as_deref();
    let templates = templates(dir)?;
    let t = strings(lang, dir)?;
    let latex = matches!(options.format, Format::Latex | Format::Pdf);
    let mut view = if latex {
        DocumentView::of(
            problem,
            solution,
            lang,
            &policy,
            note.map(|n| escape::latex_text(&n)),
            &escape::LATEX,
        )
    } else {
        DocumentView::of(
            problem,
            solution,
            lang,
            &policy,
            note.map(|n| escape::markdown_title(&n)),
            &escape::MARKDOWN,
        )
    };
    view.decision_uncertain = decision_uncertain;
    // The figure: a file beside Markdown and LaTeX, inside HTML and PDF.
    let mut files = Vec::new();
    if options.figure {
        let name = match options.format {
            Format::Html => None,
            Format::Pdf => Some(PDF_FIGURE.to_owned()),
            _ => options.figure_file.clone(),
        };
        if options.format == Format::Html || name.is_some() {
            let png = draw_figure(problem, solution, &t, options.figure_size);
            view.figure = Some(match name {
                Some(file) => {
                    files.push((file.clone(), png));
                    FigureView {
                        file,
                        data_uri: None,
                    }
                }
                None => {
                    use base64::Engine as _;
                    let uri = format!(
                        "data:image/png;base64,{}",
                        base64::engine::general_purpose::STANDARD.encode(&png)
                    );
                    FigureView {
                        file: uri.clone(),
                        data_uri: Some(uri),
                    }
                }
            });
        }
    }
    let context = Context {
        view: &view,
        t,
        fragment: options.fragment && options.format == Format::Latex,
    };
    match options.format {
        Format::Markdown => templates.render("solution.md", &context).map(|d| Rendered {
            document: Document::Text(d),
            files,
        }),
        Format::Latex => templates
            .render("solution.tex", &context)
            .map(|d| Rendered {
                document: Document::Text(d),
                files,
            }),
        Format::Pdf => {
            let tex = templates.render("solution.tex", &context)?;
            pdf(&tex, &files).and_then(|bytes| text(Document::Binary(bytes)))
        }
        Format::Html => {
            let markdown = templates.render("solution.md", &context)?;
            let page = Page {
                lang: lang.code(),
                title: escape::html_text(&page_title(problem, &context.t)),
                body: crate::document::html::from_markdown(&markdown),
            };
            templates
                .render("page.html", &page)
                .and_then(|d| text(Document::Text(d)))
        }
        Format::Json => unreachable!("handled above"),
    }
}

/// The figure's name next to the LaTeX file that pdflatex compiles.
const PDF_FIGURE: &str = "figure.png";

fn page_title(problem: &Problem, t: &BTreeMap<String, String>) -> String {
    let heading = t.get("correction").cloned().unwrap_or_default();
    match &problem.title {
        Some(title) => format!(
            "{heading} — {}",
            title.split_whitespace().collect::<Vec<_>>().join(" ")
        ),
        None => heading,
    }
}

/// What the HTML page template receives: `body` is the correction as HTML with MathML.
#[derive(Serialize)]
struct Page {
    lang: &'static str,
    title: String,
    body: String,
}

/// Runs pdflatex on the LaTeX document (and the files it includes) in a fresh folder,
/// shell escape off.
fn pdf(tex: &str, files: &[(String, Vec<u8>)]) -> Result<Vec<u8>, ReportError> {
    let dir = std::env::temp_dir().join(format!("raysteps-{}-{}", std::process::id(), unique()));
    let io = |e: std::io::Error| ReportError::Internal(format!("{}: {e}", dir.display()));
    std::fs::create_dir_all(&dir).map_err(io)?;
    for (name, bytes) in files {
        std::fs::write(dir.join(name), bytes).map_err(io)?;
    }
    let result = run_pdflatex(&dir, tex);
    let _ = std::fs::remove_dir_all(&dir);
    result
}

fn unique() -> u128 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos())
}

fn run_pdflatex(dir: &Path, tex: &str) -> Result<Vec<u8>, ReportError> {
    std::fs::write(dir.join("correction.tex"), tex)
        .map_err(|e| ReportError::Internal(e.to_string()))?;
    let output = std::process::Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            "correction.tex",
        ])
        .current_dir(dir)
        .output();
    let output = match output {
        Ok(o) => o,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(ReportError::Internal(
                "pdflatex is not installed; install TeX Live (Debian/Ubuntu: apt-get install texlive-latex-base \
                 texlive-latex-recommended texlive-lang-french), or write LaTeX with --format tex"
                    .into(),
            ));
        }
        Err(e) => {
            return Err(ReportError::Internal(format!(
                "pdflatex could not run: {e}"
            )));
        }
    };
    if !output.status.success() {
        let log = String::from_utf8_lossy(&output.stdout);
        let first_error = log
            .lines()
            .find(|l| l.starts_with('!'))
            .unwrap_or("see the LaTeX log");
        return Err(ReportError::Internal(format!(
            "pdflatex failed: {first_error}"
        )));
    }
    std::fs::read(dir.join("correction.pdf"))
        .map_err(|e| ReportError::Internal(format!("pdflatex wrote no PDF: {e}")))
}
