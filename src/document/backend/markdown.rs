//! Markdown: the `solution.md` template, the figure in a file beside it.

use crate::document::backend::{Backend, FigurePlace, Job, MARKDOWN_HEADINGS};
use crate::document::escape::{MARKDOWN, TextEscaper};
use crate::document::{Document, ReportError};

pub struct Markdown;

impl Backend for Markdown {
    fn escaper(&self) -> &'static TextEscaper {
        &MARKDOWN
    }

    fn figure_place(&self) -> FigurePlace {
        FigurePlace::Beside
    }

    fn partials(&self) -> Option<&'static str> {
        Some("md")
    }

    fn render(&self, job: Job<'_>) -> Result<Document, ReportError> {
        let text = job
            .templates
            .render("solution.md", &job.context(MARKDOWN_HEADINGS))?;
        Ok(Document {
            body: text.into_bytes(),
            text: true,
            files: job.files,
        })
    }
}
