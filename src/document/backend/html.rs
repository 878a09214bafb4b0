//! HTML: the Markdown correction turned into a page with MathML (`page.html`), the figure
//! inside it as a data URI, so that one file is the whole correction.

use serde::Serialize;

use crate::document::backend::templated::{MARKDOWN, MARKDOWN_NESTED, STATEMENT, Templated};
use crate::document::backend::{Backend, FigurePlace, Render};
use crate::document::escape::{self, TextEscaper};
use crate::document::templates::{Strings, Templates};
use crate::document::{Document, ReportError};

/// HTML from one Markdown template, the figure inside it: the whole page
/// (`page.html`, `HTML`), or a part of a page another template builds.
pub struct Html {
    markdown: &'static Templated,
    /// The whole page, or the part alone.
    page: bool,
    /// The statement alone (of a scene, its `scene.md` part "statement").
    statement: bool,
}

/// The correction as a page: `--format html`.
pub const HTML: Html = Html {
    markdown: &MARKDOWN,
    page: true,
    statement: false,
};

/// The correction with its headings one level down, to sit inside another page.
pub const CORRECTION_PART: Html = Html {
    markdown: &MARKDOWN_NESTED,
    page: false,
    statement: false,
};

/// The statement alone.
pub const STATEMENT_PART: Html = Html {
    markdown: &STATEMENT,
    page: false,
    statement: true,
};

/// What the HTML page template receives: `body` is the document as HTML with MathML.
#[derive(Serialize)]
struct Page<'a> {
    lang: &'a str,
    title: String,
    body: String,
}

/// The page of a Markdown document, titled `title` (plain text).
pub fn page(
    templates: &Templates,
    lang: &str,
    title: &str,
    markdown: &str,
) -> Result<String, ReportError> {
    page_of_html(
        templates,
        lang,
        title,
        crate::document::html::from_markdown(markdown),
    )
}

/// The page of a body already in HTML, made from Markdown by
/// [`crate::document::html::from_markdown`] and the backends' own templates only.
pub fn page_of_html(
    templates: &Templates,
    lang: &str,
    title: &str,
    body: String,
) -> Result<String, ReportError> {
    templates.render(
        "page.html",
        &Page {
            lang,
            // Escaped here, control characters made visible; the template marks it `safe`.
            title: escape::html_text(title),
            body,
        },
    )
}

/// One object's section of a scene page, in the `<details>` block `scene.html` makes.
#[derive(Serialize)]
struct ObjectPart {
    /// 1, 2, …
    number: String,
    /// The object's name, escaped for HTML.
    summary: String,
    /// Its correction, as HTML.
    body: String,
}

/// What `scene.html` receives: the scene's parts before and after the objects, as HTML.
#[derive(Serialize)]
struct ScenePage<'a> {
    head: String,
    objects: Vec<ObjectPart>,
    tail: String,
    /// The colour seen, `#rrggbb` (hex digits only), for its swatch.
    swatch: Option<String>,
    t: &'a Strings,
}

/// The page's title: "Correction — <the problem's title on one line>".
fn page_title(title: Option<&str>, t: &Strings) -> String {
    let heading = t.get("correction").cloned().unwrap_or_default();
    match title {
        Some(title) => format!(
            "{heading} — {}",
            title.split_whitespace().collect::<Vec<_>>().join(" ")
        ),
        None => heading,
    }
}

impl Backend for Html {
    fn escaper(&self) -> &'static TextEscaper {
        &escape::MARKDOWN
    }

    fn figure_place(&self) -> FigurePlace {
        FigurePlace::Inline
    }

    fn partials(&self) -> Option<&'static str> {
        Some("md")
    }

    fn scene_headings(&self) -> &'static [&'static str] {
        self.markdown.scene_headings()
    }

    fn render(&self, job: Render<'_>) -> Result<Document, ReportError> {
        match job {
            Render::Problem(job) => {
                let markdown = self.markdown.text(&job, false)?;
                let text = if self.page {
                    let title = page_title(job.view.head.plain_title.as_deref(), &job.t);
                    page(job.templates, job.view.head.lang, &title, &markdown)?
                } else {
                    crate::document::html::from_markdown(&markdown)
                };
                Ok(Document {
                    body: text.into_bytes(),
                    text: true,
                    files: Vec::new(),
                })
            }
            Render::Scene(job) => {
                let from_markdown = crate::document::html::from_markdown;
                if self.statement {
                    return Ok(Document {
                        body: from_markdown(&job.text("md", "statement")?).into_bytes(),
                        text: true,
                        files: Vec::new(),
                    });
                }
                let body = job.templates.render(
                    "scene.html",
                    &ScenePage {
                        head: from_markdown(&job.text("md", "head")?),
                        objects: job
                            .view
                            .objects
                            .iter()
                            .map(|o| ObjectPart {
                                number: o.number.clone(),
                                summary: o.summary.clone(),
                                body: from_markdown(&o.section),
                            })
                            .collect(),
                        tail: from_markdown(&job.text("md", "tail")?),
                        swatch: job.view.shading.as_ref().map(|s| s.colour.hex.clone()),
                        t: &job.t,
                    },
                )?;
                let text = if self.page {
                    let title = page_title(job.view.head.plain_title.as_deref(), &job.t);
                    page_of_html(job.templates, job.view.head.lang, &title, body)?
                } else {
                    body
                };
                Ok(Document {
                    body: text.into_bytes(),
                    text: true,
                    files: Vec::new(),
                })
            }
        }
    }
}
