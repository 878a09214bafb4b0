//! One backend per output format, behind one trait (mdBook's `Renderer` is the model):
//! each knows how the problem's own text is escaped in its format, where the figure goes,
//! and how the view becomes the finished document.

mod html;
mod json;
mod pdf;
pub(crate) mod templated;

use serde::Serialize;

pub use html::{CORRECTION_PART, STATEMENT_PART, page as html_page, page_of_html};

use crate::document::escape::TextEscaper;
use crate::document::scene_view::{SceneJson, SceneView};
use crate::document::templates::{Strings, Templates};
use crate::document::view::{DocumentView, SolutionJson};
use crate::document::{Document, Format, ReportError};

/// Where a format puts the figure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FigurePlace {
    /// No figure (JSON).
    None,
    /// In a file beside the document, when the caller names one (Markdown, LaTeX).
    Beside,
    /// In a file the format's own tool reads (PDF: pdflatex's folder).
    Tool(&'static str),
    /// Inside the document, as a data URI (HTML).
    Inline,
}

/// What a backend renders: the view with its figure placed, the solution's JSON, the
/// sentences and the templates, and the files the document refers to.
pub struct Job<'a> {
    pub view: DocumentView,
    pub json: SolutionJson,
    pub t: Strings,
    pub templates: &'a Templates,
    /// LaTeX: the body only, to `\input` into another document.
    pub fragment: bool,
    /// (file name, bytes) written beside the document.
    pub files: Vec<(String, Vec<u8>)>,
}

/// The context every document template receives: the view, the sentences `t`, `fragment`
/// (LaTeX body only) and `headings`, the heading commands from the top level down (one
/// level lower when a correction sits inside an answer key).
#[derive(Serialize)]
pub struct Context<'a> {
    #[serde(flatten)]
    pub view: &'a DocumentView,
    /// An object of a group, in a scene: its placement level by level.
    pub levels: Option<&'a crate::document::levels::LevelsShown>,
    pub t: &'a Strings,
    pub fragment: bool,
    pub headings: &'static [&'static str],
}

/// One output format.
pub trait Backend {
    /// The escaper of the problem's own text (title, statement, notes) in this format.
    fn escaper(&self) -> &'static TextEscaper;

    /// Where the figure goes.
    fn figure_place(&self) -> FigurePlace;

    /// The extension of the templates this format renders its shape partials from, if any.
    fn partials(&self) -> Option<&'static str>;

    /// The finished document of a one-object problem or of a scene.
    fn render(&self, job: Render<'_>) -> Result<Document, ReportError>;

    /// The document of a format that writes the solution's numbers alone (JSON), from them
    /// alone: no sentence, template or view is built for it. `None` for a format with text.
    fn render_numbers(&self, _json: &SolutionJson) -> Option<Result<Document, ReportError>> {
        None
    }

    /// A scene's headings from the top down: its title, its parts, its objects' parts in
    /// turn (the objects' sections take them from the second on), and in LaTeX its
    /// appendix's objects.
    fn scene_headings(&self) -> &'static [&'static str];
}

/// What a backend renders: a one-object problem's view, or a scene's.
#[allow(
    clippy::large_enum_variant,
    reason = "one a document, built and moved once"
)]
pub enum Render<'a> {
    Problem(Job<'a>),
    Scene(SceneJob<'a>),
}

/// The backend of a format.
pub fn backend(format: Format) -> &'static dyn Backend {
    match format {
        Format::Markdown => &templated::MARKDOWN,
        Format::Latex => &templated::LATEX,
        Format::Html => &html::HTML,
        Format::Pdf => &pdf::Pdf,
        Format::Json => &json::Json,
    }
}

/// The headings of a standalone correction, in Markdown and in LaTeX.
pub const MARKDOWN_HEADINGS: &[&str] = &["#", "##", "###"];
pub const LATEX_HEADINGS: &[&str] = &["section*", "subsection*", "subsubsection*"];

/// The headings one level down, for a correction inside an answer key.
pub const MARKDOWN_HEADINGS_NESTED: &[&str] = &["##", "###", "####"];
pub const LATEX_HEADINGS_NESTED: &[&str] = &["subsection*", "subsubsection*", "paragraph*"];

impl Job<'_> {
    /// The context of the document template, with standalone `headings`.
    pub fn context(&self, headings: &'static [&'static str]) -> Context<'_> {
        Context {
            levels: None,
            view: &self.view,
            t: &self.t,
            fragment: self.fragment,
            headings,
        }
    }
}

/// What a backend renders for a scene.
pub struct SceneJob<'a> {
    pub view: SceneView,
    pub json: SceneJson,
    pub t: Strings,
    pub templates: &'a Templates,
    pub fragment: bool,
    pub headings: &'static [&'static str],
    pub files: Vec<(String, Vec<u8>)>,
}

/// What `scene.md` and `scene.tex` receive: the view, `t` and `fragment`.
#[derive(Serialize)]
pub struct SceneContext<'a> {
    #[serde(flatten)]
    pub view: &'a SceneView,
    pub t: &'a Strings,
    pub fragment: bool,
    pub headings: &'static [&'static str],
}

impl SceneJob<'_> {
    /// The scene template of `ext` for this job's view, `part` of it.
    pub fn text(&self, ext: &str, part: &'static str) -> Result<String, ReportError> {
        let mut view = self.view.clone();
        view.part = part;
        self.templates.render(
            &format!("scene.{ext}"),
            &SceneContext {
                view: &view,
                t: &self.t,
                fragment: self.fragment,
                headings: self.headings,
            },
        )
    }
}
