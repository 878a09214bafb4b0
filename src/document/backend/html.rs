//! HTML: the Markdown correction turned into a page with MathML (`page.html`), the figure
//! inside it as a data URI, so that one file is the whole correction.

use serde::Serialize;

use crate::document::backend::templated::MARKDOWN;
use crate::document::backend::{Backend, FigurePlace, Job};
use crate::document::escape::{self, TextEscaper};
use crate::document::templates::{Strings, Templates};
use crate::document::{Document, ReportError};

pub struct Html;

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
    templates.render(
        "page.html",
        &Page {
            lang,
            title: escape::html_text(title),
            body: crate::document::html::from_markdown(markdown),
        },
    )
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

    fn render(&self, job: Job<'_>) -> Result<Document, ReportError> {
        let markdown = MARKDOWN.text(&job, false)?;
        let title = page_title(job.view.plain_title.as_deref(), &job.t);
        let text = page(job.templates, job.view.lang, &title, &markdown)?;
        Ok(Document {
            body: text.into_bytes(),
            text: true,
            files: Vec::new(),
        })
    }
}
