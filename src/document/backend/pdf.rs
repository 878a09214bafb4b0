//! PDF: the LaTeX document (never a fragment) run through pdflatex, the figure beside it in
//! pdflatex's folder.

use crate::document::backend::{Backend, FigurePlace, Job, LATEX_HEADINGS};
use crate::document::escape::{LATEX, TextEscaper};
use crate::document::{Document, ReportError, pdflatex};

pub struct Pdf;

impl Backend for Pdf {
    fn escaper(&self) -> &'static TextEscaper {
        &LATEX
    }

    fn figure_place(&self) -> FigurePlace {
        FigurePlace::Tool(pdflatex::FIGURE)
    }

    fn partials(&self) -> Option<&'static str> {
        Some("tex")
    }

    fn render(&self, job: Job<'_>) -> Result<Document, ReportError> {
        let mut context = job.context(LATEX_HEADINGS);
        context.fragment = false;
        let tex = job.templates.render("solution.tex", &context)?;
        Ok(Document {
            body: pdflatex::pdf(&tex, &job.files)?,
            text: false,
            files: Vec::new(),
        })
    }
}
