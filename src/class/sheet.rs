//! The class documents of a set of variants: the exercise sheet (each variant's statement)
//! and the answer key (a table of the answers, then each variant's full correction one
//! heading level down), in Markdown, LaTeX or HTML, from their own templates
//! (`sheet.<fmt>`, `key.<fmt>`), each correction in the key with its figure (a file beside a
//! Markdown or LaTeX key, inside an HTML one) unless the options leave figures out. The
//! variants are worked on every core.

use rayon::prelude::*;
use serde::Serialize;

use crate::class::variants::Variant;
use crate::document::backend::templated::Templated;
use crate::document::backend::{Backend, SceneContext, html_page};
use crate::document::templates::{Strings, Templates};
use crate::document::view::DocumentView;
use crate::document::{
    Format, Options, ReportError, draw_figure, draw_scene_figure, place_figure, policy, precision,
};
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
    /// Every variant's test is a quadratic (A, B, C, Δ): the key tabulates them.
    quadratic: bool,
}

/// The class documents of a set of variants: the sheet, the key, and the files the key
/// refers to (each variant's figure, `figure-NN.png`, beside a Markdown or LaTeX key).
#[derive(Debug)]
pub struct ClassDocuments {
    /// The students' sheet.
    pub sheet: String,
    /// The teacher's key.
    pub key: String,
    /// The figures the key refers to: file name and PNG bytes.
    pub figures: Vec<(String, Vec<u8>)>,
}

/// What the sheet and the key need of every variant, shared by the variants' workers.
struct Shared<'a> {
    options: &'a Options,
    templates: &'a Templates,
    t: &'a Strings,
    lang: crate::problem::Lang,
    /// The backend the sheet and the key are written through ([`Templated::class`]).
    backend: &'static Templated,
}

impl Shared<'_> {
    /// Where a variant's figure goes: the file `figure-NN.png` beside a Markdown or LaTeX
    /// key, or inside an HTML key as a data URI (`None`), since a page shows no image from
    /// a file (`document::html`), as `solve --format html` embeds its figure.
    fn figure_file(&self, number: usize) -> Option<String> {
        (self.options.format != Format::Html).then(|| format!("figure-{number:02}.png"))
    }
}

/// One variant's part of the class documents: its view on the sheet, its entry in the key,
/// and its figure when the options ask for figures.
type VariantPart = (serde_json::Value, KeyEntry, Option<(String, Vec<u8>)>);

/// One variant worked for the sheet and the key: solved exactly, its correction rendered
/// one heading level down, its figure drawn and placed beside the key.
fn variant_part(v: &Variant, c: &Shared<'_>) -> Result<VariantPart, ReportError> {
    let (options, templates, t) = (c.options, c.templates, c.t);
    let exercise_title = |number: usize| {
        crate::problem::Text::Plain(format!(
            "{} {number}",
            t.get("exercise").cloned().unwrap_or_default()
        ))
    };
    let mut files = Vec::new();
    let problem = match &v.input {
        Input::Problem(p) => p,
        Input::Scene(scene) => {
            // A scene: its statement for the sheet, its correction a level down.
            let nested = c.backend;
            let ext = nested.ext();
            let mut scene = (**scene).clone();
            scene.title = Some(exercise_title(v.number));
            let solution = solve_scene::<Exact>(&scene)
                .map_err(|e| crate::document::scene::scene_error(&scene, options, e))?;
            let mut view = crate::document::scene::scene_view(
                &scene, &solution, options, nested, None, templates, t,
            )?;
            let sheet = {
                let context = SceneContext {
                    view: &view,
                    t,
                    fragment: true,
                    headings: nested.scene_headings(),
                };
                let statement = templates.render(&format!("scene_statement.{ext}"), &context)?;
                sheet_view(&view, Some(statement))
            };
            if options.figure {
                let png = draw_scene_figure(&solution, t, c.lang, options.figure_size);
                view.head.figure = Some(place_figure(png, c.figure_file(v.number), &mut files));
            }
            let context = SceneContext {
                view: &view,
                t,
                fragment: true,
                headings: nested.scene_headings(),
            };
            let correction = templates.render(&format!("scene.{ext}"), &context)?;
            let entry = KeyEntry {
                view: serde_json::to_value(&view).unwrap_or_default(),
                correction: correction.trim_end().to_owned(),
            };
            return Ok((sheet, entry, files.pop()));
        }
    };
    let solution =
        solve::<Exact>(problem).map_err(|e| precision::solve_error(problem, options, e))?;
    let mut problem = (**problem).clone();
    problem.title = Some(exercise_title(v.number));
    let mut view = DocumentView::of(
        &problem,
        &solution,
        c.lang,
        &policy(c.lang, options),
        None,
        c.backend.escaper(),
    );
    view.shape_text = templates.shape_text(&view, t, c.backend.ext(), true)?;
    let sheet = sheet_view(&view, None);
    if options.figure {
        let png = draw_figure(&solution, t, c.lang, options.figure_size);
        view.head.figure = Some(place_figure(png, c.figure_file(v.number), &mut files));
    }
    let correction = templates.render(
        &format!("solution.{}", c.backend.ext()),
        &crate::document::backend::Context {
            levels: None,
            view: &view,
            t,
            fragment: true,
            headings: c.backend.headings(),
        },
    )?;
    let entry = KeyEntry {
        view: serde_json::to_value(&view).unwrap_or_default(),
        correction: correction.trim_end().to_owned(),
    };
    Ok((sheet, entry, files.pop()))
}

/// The exercise sheet and the answer key of a set of variants, in the options' format
/// (Markdown, LaTeX or HTML), with each variant's figure when `options.figure` is set. The variants are worked on every core; each one's part depends
/// on it alone and the parts are put together in the variants' order, so the documents and
/// figures are the same bytes whatever the number of threads.
pub fn sheet_and_key(
    variants: &[Variant],
    title: Option<&str>,
    options: &Options,
) -> Result<ClassDocuments, ReportError> {
    let lang = options.lang.unwrap_or_default();
    let dir = options.templates.as_deref();
    let templates = Templates::load(dir);
    let backend = Templated::class(options.format);
    let t = crate::document::templates::strings_for(lang, dir, backend.escaper())?;
    let ext = backend.ext();
    let shared = Shared {
        options,
        templates: &templates,
        t: &t,
        lang,
        backend,
    };
    let progress = crate::progress::Progress::start(variants.len() as u64, "variants");
    let parts: Vec<VariantPart> = variants
        .par_iter()
        .map(|v| {
            let part = variant_part(v, &shared);
            progress.step();
            part
        })
        .collect::<Result<_, _>>()?;
    drop(progress);
    let mut views = Vec::with_capacity(parts.len());
    let mut entries = Vec::with_capacity(parts.len());
    let mut figures = Vec::new();
    for (view, entry, figure) in parts {
        views.push(view);
        entries.push(entry);
        figures.extend(figure);
    }
    let title = title.map(backend.escaper().title);
    let sheet = templates.render(
        &format!("sheet.{ext}"),
        &Set {
            title: title.clone(),
            variants: &views,
            t: &t,
            lang: lang.code(),
            quadratic: false,
        },
    )?;
    let key = templates.render(
        &format!("key.{ext}"),
        &Set {
            title,
            variants: &entries,
            t: &t,
            lang: lang.code(),
            quadratic: !entries.is_empty()
                && entries.iter().all(|e| {
                    e.view
                        .pointer("/work/discriminant")
                        .is_some_and(|d| !d.is_null())
                }),
        },
    )?;
    if options.format != Format::Html {
        return Ok(ClassDocuments {
            sheet,
            key,
            figures,
        });
    }
    let page =
        |markdown: &str, heading: &str| html_page(&templates, lang.code(), heading, markdown);
    Ok(ClassDocuments {
        sheet: page(&sheet, t.get("sheet_title").map_or("", String::as_str))?,
        key: page(&key, t.get("key_title").map_or("", String::as_str))?,
        figures,
    })
}
