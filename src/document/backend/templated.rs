//! Markdown and LaTeX: each one template of the view (`solution.md`, `solution.tex`), the
//! figure in a file beside the document. HTML and PDF are built on their text.

use crate::document::backend::{
    Backend, FigurePlace, Job, LATEX_HEADINGS, LATEX_HEADINGS_NESTED, MARKDOWN_HEADINGS,
    MARKDOWN_HEADINGS_NESTED, Render,
};
use crate::document::escape::{self, TextEscaper};
use crate::document::{Document, Format, ReportError};

/// A format that is one template's text.
pub struct Templated {
    /// The document template, `solution.<ext>`.
    template: &'static str,
    /// The extension of the shape partials it renders.
    ext: &'static str,
    escaper: &'static TextEscaper,
    headings: &'static [&'static str],
    /// A scene's headings: its title, its parts, its objects' parts in turn, and (LaTeX)
    /// its appendix's objects.
    scene_headings: &'static [&'static str],
}

/// Markdown, math in `$…$` and `$$…$$`.
pub const MARKDOWN: Templated = Templated {
    template: "solution.md",
    ext: "md",
    escaper: &escape::MARKDOWN,
    headings: MARKDOWN_HEADINGS,
    scene_headings: &["#", "##", "###", "####"],
};

/// Markdown one heading level down, for a correction inside another page.
pub const MARKDOWN_NESTED: Templated = Templated {
    headings: MARKDOWN_HEADINGS_NESTED,
    scene_headings: &["##", "###", "####", "#####"],
    ..MARKDOWN
};

/// The statement alone, in Markdown (`statement.md`): what an exercise page asks.
pub const STATEMENT: Templated = Templated {
    template: "statement.md",
    ..MARKDOWN
};

/// LaTeX: a whole document, or with `--fragment` its body to `\input`.
pub const LATEX: Templated = Templated {
    template: "solution.tex",
    ext: "tex",
    escaper: &escape::LATEX,
    headings: LATEX_HEADINGS,
    scene_headings: &["section*", "subsection*", "subsubsection*", "section"],
};

/// LaTeX one heading level down and without preamble, for a correction inside an answer
/// key.
pub const LATEX_NESTED: Templated = Templated {
    headings: LATEX_HEADINGS_NESTED,
    scene_headings: &["subsection*", "subsubsection*", "paragraph*", "subsection*"],
    ..LATEX
};

impl Templated {
    /// The scene headings, for a backend built on this template.
    pub fn scene_headings(&self) -> &'static [&'static str] {
        self.scene_headings
    }

    /// A one-object correction's headings.
    pub fn headings(&self) -> &'static [&'static str] {
        self.headings
    }

    /// The extension of its templates (`md`, `tex`): `solution.<ext>`, `scene.<ext>`, a
    /// class's `sheet.<ext>` and `key.<ext>`.
    pub fn ext(&self) -> &'static str {
        self.ext
    }

    /// The backend of a class's documents in `format`: its sheet and its key, each
    /// correction in the key one heading level down. LaTeX's, or Markdown's (an HTML key
    /// is Markdown made into a page).
    pub fn class(format: Format) -> &'static Templated {
        match format {
            Format::Latex => &LATEX_NESTED,
            _ => &MARKDOWN_NESTED,
        }
    }

    /// The template's text for the job; `fragment` is LaTeX's body-only switch.
    pub fn text(&self, job: &Job<'_>, fragment: bool) -> Result<String, ReportError> {
        let mut context = job.context(self.headings);
        context.fragment = fragment;
        job.templates.render(self.template, &context)
    }
}

impl Backend for Templated {
    fn escaper(&self) -> &'static TextEscaper {
        self.escaper
    }

    fn figure_place(&self) -> FigurePlace {
        FigurePlace::Beside
    }

    fn partials(&self) -> Option<&'static str> {
        Some(self.ext)
    }

    fn scene_headings(&self) -> &'static [&'static str] {
        self.scene_headings
    }

    fn render(&self, job: Render<'_>) -> Result<Document, ReportError> {
        match job {
            Render::Problem(job) => {
                let text = self.text(&job, job.fragment)?;
                Ok(Document {
                    body: text.into_bytes(),
                    text: true,
                    files: job.files,
                })
            }
            Render::Scene(job) => {
                let text = job.text(self.ext, "all")?;
                Ok(Document {
                    body: text.into_bytes(),
                    text: true,
                    files: job.files,
                })
            }
        }
    }
}
