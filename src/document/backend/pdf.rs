//! PDF: the LaTeX document (never a fragment) run through pdflatex, the figure beside it in
//! pdflatex's folder.

use crate::document::backend::templated::LATEX;
use crate::document::backend::{Backend, FigurePlace, Render};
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

    fn scene_headings(&self) -> &'static [&'static str] {
        LATEX.scene_headings()
    }

    fn render(&self, job: Render<'_>) -> Result<Document, ReportError> {
        match job {
            Render::Problem(job) => {
                let tex = LATEX.text(&job, false)?;
                Ok(Document {
                    body: pdflatex::pdf(&tex, &job.files)?,
                    text: false,
                    files: Vec::new(),
                })
            }
            Render::Scene(job) => {
                let tex = job.text("tex", "all")?;
                Ok(Document {
                    body: pdflatex::pdf(&tex, &job.files)?,
                    text: false,
                    files: Vec::new(),
                })
            }
        }
    }
}
