//! The class documents of a set of variants: the exercise sheet (each variant's statement)
//! and the answer key (a table of the answers, then each variant's full correction one
//! heading level down), in Markdown, LaTeX or HTML, from their own templates
//! (`sheet.<fmt>`, `key.<fmt>`).

use serde::Serialize;

use crate::class::variants::Variant;
use crate::document::backend::templated::{LATEX_NESTED, MARKDOWN_NESTED};
use crate::document::backend::{
    LATEX_HEADINGS_NESTED, MARKDOWN_HEADINGS_NESTED, backend, html_page,
};
use crate::document::scene::SceneContext;
use crate::document::templates::{Strings, Templates, strings};
use crate::document::view::DocumentView;
use crate::document::{Format, Options, ReportError, escape, policy, precision};
use crate::exact::Exact;
use crate::problem::Input;
use crate::solve::scene::solve_scene;
use crate::solve::solve;

/// One variant in the answer key: its view, and its full correction with headings one
/// level down.
#[derive(Serialize)]
struct KeyEntry {
    view: serde_json::Value,
    correction: String,
}

/// A variant on the sheet: a one-object problem's view, or a scene's with `scene` set and
/// its statement written (`scene_statement`).
fn sheet_view(view: &impl Serialize, scene_statement: Option<String>) -> serde_json::Value {
    let mut value = serde_json::to_value(view).unwrap_or_default();
    if let (Some(text), Some(map)) = (scene_statement, value.as_object_mut()) {
        map.insert("scene".into(), true.into());
        map.insert("scene_statement".into(), text.into());
    }
    value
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
    let exercise_title = |number: usize| {
        crate::problem::Text::Plain(format!(
            "{} {number}",
            t.get("exercise").cloned().unwrap_or_default()
        ))
    };
    for v in variants {
        let problem = match &v.input {
            Input::Problem(p) => p,
            Input::Scene(scene) => {
                // A scene: its statement for the sheet, its correction a level down.
                let nested = if latex {
                    &LATEX_NESTED
                } else {
                    &MARKDOWN_NESTED
                };
                let mut scene = (**scene).clone();
                scene.title = Some(exercise_title(v.number));
                let solution = solve_scene::<Exact>(&scene)
                    .map_err(|e| crate::document::scene::scene_error(&scene, options, e))?;
                let view = crate::document::scene::scene_view(
                    &scene, &solution, options, nested, None, &templates, &t,
                )?;
                let context = SceneContext {
                    view: &view,
                    t: &t,
                    fragment: true,
                    headings: nested.scene_headings(),
                };
                let statement = templates.render(&format!("scene_statement.{ext}"), &context)?;
                let correction = templates.render(&format!("scene.{ext}"), &context)?;
                views.push(sheet_view(&view, Some(statement)));
                entries.push(KeyEntry {
                    view: serde_json::to_value(&view).unwrap_or_default(),
                    correction: correction.trim_end().to_owned(),
                });
                continue;
            }
        };
        let solution =
            solve::<Exact>(problem).map_err(|e| precision::solve_error(problem, options, e))?;
        let mut problem = (**problem).clone();
        problem.title = Some(exercise_title(v.number));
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
        views.push(sheet_view(&view, None));
        entries.push(KeyEntry {
            view: serde_json::to_value(&view).unwrap_or_default(),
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
