//! HTML: the Markdown correction turned into a page with MathML (`page.html`), the figure
//! inside it as a data URI, so that one file is the whole correction.

use serde::Serialize;

use crate::document::backend::templated::{MARKDOWN, MARKDOWN_NESTED, STATEMENT, Templated};
use crate::document::backend::{Backend, FigurePlace, Job};
use crate::document::escape::{self, TextEscaper};
use crate::document::templates::{Strings, Templates};
use crate::document::{Document, ReportError};

/// HTML from one Markdown template, the figure inside it: the whole page
/// (`page.html`, `HTML`), or a part of a page another template builds.
pub struct Html {
    markdown: &'static Templated,
    /// The whole page, or the part alone.
    page: bool,
}

/// The correction as a page: `--format html`.
pub const HTML: Html = Html {
    markdown: &MARKDOWN,
    page: true,
};

/// The correction with its headings one level down, to sit inside another page.
pub const CORRECTION_PART: Html = Html {
    markdown: &MARKDOWN_NESTED,
    page: false,
};

/// The statement alone.
pub const STATEMENT_PART: Html = Html {
    markdown: &STATEMENT,
    page: false,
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
    templates.render(
        "page.html",
        &Page {
            lang,
            // Escaped here, control characters made visible; the template marks it `safe`.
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
        let markdown = self.markdown.text(&job, false)?;
        let text = if self.page {
            let title = page_title(job.view.plain_title.as_deref(), &job.t);
            page(job.templates, job.view.lang, &title, &markdown)?
        } else {
            crate::document::html::from_markdown(&markdown)
        };
        Ok(Document {
            body: text.into_bytes(),
            text: true,
            files: Vec::new(),
        })
    }
}
