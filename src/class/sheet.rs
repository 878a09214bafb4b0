//! The class documents of a set of variants: the exercise sheet (each variant's statement)
//! and the answer key (a table of the answers, then each variant's full correction one
//! heading level down), in Markdown, LaTeX or HTML, from their own templates
//! (`sheet.<fmt>`, `key.<fmt>`).

use serde::Serialize;

use crate::class::variants::Variant;
use crate::document::backend::{
    LATEX_HEADINGS_NESTED, MARKDOWN_HEADINGS_NESTED, backend, html_page,
};
use crate::document::templates::{Strings, Templates, strings};
use crate::document::view::DocumentView;
use crate::document::{Format, Options, ReportError, escape, policy, precision};
use crate::exact::Exact;
use crate::solve::solve;

/// One variant in the answer key: its view, and its full correction with headings one
/// level down.
#[derive(Serialize)]
struct KeyEntry {
    view: DocumentView,
    correction: String,
}

/// What the sheet and key templates receive.
#[derive(Serialize)]
struct Set<'a, T: Serialize> {
    title: Option<String>,
    variants: &'a [T],
    t: &'a Strings,
    lang: &'static str,
}

/// The exercise sheet and the answer key of a set of variants, in the options' format
/// (Markdown, LaTeX or HTML).
pub fn sheet_and_key(
    variants: &[Variant],
    title: Option<&str>,
    options: &Options,
) -> Result<(String, String), ReportError> {
    let lang = options.lang.unwrap_or_default();
    let dir = options.templates.as_deref();
    let templates = Templates::load(dir)?;
    let t = strings(lang, dir)?;
    let latex = options.format == Format::Latex;
    let (ext, headings) = if latex {
        ("tex", LATEX_HEADINGS_NESTED)
    } else {
        ("md", MARKDOWN_HEADINGS_NESTED)
    };
    let escaper = backend(if latex {
        Format::Latex
    } else {
        Format::Markdown
    })
    .escaper();
    let policy = policy(lang, options);
    let mut views = Vec::new();
    let mut entries = Vec::new();
    for v in variants {
        let solution = solve::<Exact>(&v.problem)
            .map_err(|e| precision::solve_error(&v.problem, options, e))?;
        let mut problem = v.problem.clone();
        problem.title = Some(crate::problem::Text::Plain(format!(
            "{} {}",
            t.get("exercise").cloned().unwrap_or_default(),
            v.number
        )));
        let mut view = DocumentView::of(&problem, &solution, lang, &policy, None, escaper);
        view.shape_text = templates.shape_text(&view, &t, ext, true)?;
        let correction = templates.render(
            &format!("solution.{ext}"),
            &crate::document::backend::Context {
                view: &view,
                t: &t,
                fragment: true,
                headings,
            },
        )?;
        views.push(view.clone());
        entries.push(KeyEntry {
            view,
            correction: correction.trim_end().to_owned(),
        });
    }
    let title = title.map(if latex {
        escape::latex_text
    } else {
        escape::markdown_title
    });
    let sheet = templates.render(
        &format!("sheet.{ext}"),
        &Set {
            title: title.clone(),
            variants: &views,
            t: &t,
            lang: lang.code(),
        },
    )?;
    let key = templates.render(
        &format!("key.{ext}"),
        &Set {
            title,
            variants: &entries,
            t: &t,
            lang: lang.code(),
        },
    )?;
    if options.format != Format::Html {
        return Ok((sheet, key));
    }
    let page =
        |markdown: &str, heading: &str| html_page(&templates, lang.code(), heading, markdown);
    Ok((
        page(&sheet, t.get("sheet_title").map_or("", String::as_str))?,
        page(&key, t.get("key_title").map_or("", String::as_str))?,
    ))
}
