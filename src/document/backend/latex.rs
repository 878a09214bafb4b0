//! LaTeX: the `solution.tex` template (a whole document, or with `--fragment` its body to
//! `\input`), the figure in a file beside it.

use crate::document::backend::{Backend, FigurePlace, Job, LATEX_HEADINGS};
use crate::document::escape::{LATEX, TextEscaper};
use crate::document::{Document, ReportError};

pub struct Latex;

impl Backend for Latex {
    fn escaper(&self) -> &'static TextEscaper {
        &LATEX
    }

    fn figure_place(&self) -> FigurePlace {
        FigurePlace::Beside
    }

    fn partials(&self) -> Option<&'static str> {
        Some("tex")
    }

    fn render(&self, job: Job<'_>) -> Result<Document, ReportError> {
        let text = job
            .templates
            .render("solution.tex", &job.context(LATEX_HEADINGS))?;
        Ok(Document {
            body: text.into_bytes(),
            text: true,
            files: job.files,
        })
    }
}
