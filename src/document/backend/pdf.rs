//! PDF: the LaTeX document (never a fragment) run through pdflatex, the figure beside it in
//! pdflatex's folder.

use crate::document::backend::SceneJob;
use crate::document::backend::templated::LATEX;
use crate::document::backend::{Backend, FigurePlace, Job};
use crate::document::escape::{self, TextEscaper};
use crate::document::{Document, ReportError, pdflatex};

pub struct Pdf;

impl Backend for Pdf {
    fn escaper(&self) -> &'static TextEscaper {
        &escape::LATEX
    }

    fn figure_place(&self) -> FigurePlace {
        FigurePlace::Tool(pdflatex::FIGURE)
    }

    fn partials(&self) -> Option<&'static str> {
        Some("tex")
    }

    fn render(&self, job: Job<'_>) -> Result<Document, ReportError> {
        let tex = LATEX.text(&job, false)?;
        Ok(Document {
            body: pdflatex::pdf(&tex, &job.files)?,
            text: false,
            files: Vec::new(),
        })
    }

    fn scene_headings(&self) -> &'static [&'static str] {
        LATEX.scene_headings()
    }

    fn render_scene(&self, job: SceneJob<'_>) -> Result<Document, ReportError> {
        let tex = job.text("tex", "all")?;
        Ok(Document {
            body: pdflatex::pdf(&tex, &job.files)?,
            text: false,
            files: Vec::new(),
        })
    }
}
