//! JSON: the solution's numbers (see `view::SolutionJson`, a contract with test suites),
//! no template, no figure.

use crate::document::backend::{Backend, FigurePlace, Render};
use crate::document::escape::{MARKDOWN, TextEscaper};
use crate::document::view::SolutionJson;
use crate::document::{Document, ReportError};

pub struct Json;

impl Backend for Json {
    fn escaper(&self) -> &'static TextEscaper {
        // Nothing of the problem's text is written; serde_json escapes what would be.
        &MARKDOWN
    }

    fn figure_place(&self) -> FigurePlace {
        FigurePlace::None
    }

    fn partials(&self) -> Option<&'static str> {
        None
    }

    fn render_numbers(&self, json_view: &SolutionJson) -> Option<Result<Document, ReportError>> {
        Some(json(json_view))
    }

    fn scene_headings(&self) -> &'static [&'static str] {
        // No document: no heading.
        &[]
    }

    fn render(&self, job: Render<'_>) -> Result<Document, ReportError> {
        match job {
            Render::Problem(job) => json(&job.json),
            Render::Scene(job) => json(&job.json),
        }
    }
}

/// The output under its `schema_version` ([`crate::contract`]).
fn json(value: &impl serde::Serialize) -> Result<Document, ReportError> {
    let text = crate::contract::Versioned::new(value)
        .pretty()
        .map_err(|e| ReportError::Internal(e.to_string()))?;
    Ok(Document {
        body: text.into_bytes(),
        text: true,
        files: Vec::new(),
    })
}
