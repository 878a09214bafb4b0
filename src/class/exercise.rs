//! The self-check page of one problem: its statement, one field per asked step, and the
//! judgement of `raysteps check` run in the browser on the problem's answer key, with the
//! full correction behind a button. One HTML file that needs no network (its Content
//! Security Policy allows no request and only its own script) and works opened from disk.
//!
//! The page contract, which the tests drive in Chromium: inputs named after the answers
//! file's steps (`t`; a vector's `STEP.0` … `STEP.2`; a matrix's `STEP.ROW.COL`; the
//! object-space ray's `ray_object.origin.0` …), a button `#check`, for each step an
//! element `[data-feedback-for=STEP]` whose `data-verdict` becomes `right`, `rounded`,
//! `wrong`, `unreadable` or `empty` (and `data-mistake` the mistakes' keys), and
//! `#show-correction` as `--reveal` says. The page carries the expected values of the
//! steps it asks, and of no other step (nor, with `--reveal never`, the correction): it is
//! for self-checking, not for graded work, which goes through the Moodle quiz.

use serde::Serialize;
use sha2::{Digest, Sha256};

use crate::class::check::input::{Asked, InputKey, asked, named};
use crate::class::check::{Judging, KeyStep, Of, Step, component_name};
use crate::class::variants::Variant;
use crate::document::backend::{CORRECTION_PART, STATEMENT_PART, html_page};
use crate::document::templates::{Strings, Templates, strings};
use crate::document::{Format, Options, ReportError, render_input_with};
use crate::problem::{Input, Lang, Problem, ProblemError};

/// When the page shows what the student should have found: a step's expected value in
/// its feedback, and the full correction (`--reveal never|after:N|always`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reveal {
    /// Never: no expected value is shown, whatever is typed, and the page holds no
    /// correction.
    Never,
    /// A step's expected value after N tries of it that are not right; the correction
    /// when the student asks for it, once they have checked, and every expected value
    /// with it.
    After(u32),
    /// From the start: each wrong step's expected value, and the correction.
    Always,
}

impl Default for Reveal {
    /// After three tries of a step.
    fn default() -> Reveal {
        Reveal::After(3)
    }
}

impl Reveal {
    fn name(self) -> &'static str {
        match self {
            Reveal::Never => "never",
            Reveal::After(_) => "after",
            Reveal::Always => "always",
        }
    }

    /// The tries of a step before its expected value shows (0 when it never shows by
    /// tries alone).
    fn tries(self) -> u32 {
        match self {
            Reveal::After(n) => n,
            Reveal::Never | Reveal::Always => 0,
        }
    }
}

impl std::str::FromStr for Reveal {
    type Err = String;

    /// `never`, `always`, `after:N` (N from 1 to 99), and `after-check` for `after:1`.
    fn from_str(text: &str) -> Result<Reveal, String> {
        match text {
            "never" => Ok(Reveal::Never),
            "always" => Ok(Reveal::Always),
            "after-check" => Ok(Reveal::After(1)),
            _ => text
                .strip_prefix("after:")
                .and_then(|n| n.parse::<u32>().ok())
                .filter(|n| (1..=99).contains(n))
                .map(Reveal::After)
                .ok_or_else(|| {
                    tr!(
                        "\"{text}\" is not a reveal policy; use never, always, or after:N with N from 1 to 99 tries",
                        text
                    )
                }),
        }
    }
}

/// What a page asks and how it judges.
#[derive(Clone, Debug)]
pub struct Exercise {
    /// The steps asked, in the answers file's names; `None` for the default ones.
    pub steps: Option<Vec<String>>,
    /// When the page shows the expected values and the correction.
    pub reveal: Reveal,
    /// How decimals are judged.
    pub judging: Judging,
}

/// One step's fields, as the template draws them.
#[derive(Serialize)]
struct Field {
    /// The step's name in the answers file: `t`, or `objects.2.t` for an object of a scene.
    step: String,
    label: String,
    /// `scalar`, `vector`, `matrix` or `ray`.
    layout: &'static str,
    /// The inputs' names.
    inputs: Vec<String>,
    /// Each input's component name (x, y, z; (row, column) from 1).
    components: Vec<String>,
}

/// The fields of `step`, of `of` in a scene, whose name the file gives (`named`).
fn field(step: Step, of: Of, named: Option<&str>, t: &Strings) -> Field {
    let bare = step.name();
    let label = match step {
        // An illumination step: its label, after its light's for a light's part.
        Step::Shade(shade) => {
            let (key, light) = shade.label_key();
            let label = t.get(&key).cloned().unwrap_or_else(|| bare.to_owned());
            match light {
                Some(k) => format!(
                    "{} — {label}",
                    t.get("light_heading")
                        .cloned()
                        .unwrap_or_default()
                        .replace("NUMBER", &k.to_string())
                ),
                None => label,
            }
        }
        _ => t
            .get(&format!("field_{bare}"))
            .cloned()
            .unwrap_or_else(|| bare.to_owned()),
    };
    let heading = |key: &str, k: usize| {
        let heading = t
            .get(key)
            .cloned()
            .unwrap_or_default()
            .replace("NUMBER", &k.to_string());
        match named {
            Some(name) => format!("{heading} ({name})"),
            None => heading,
        }
    };
    let label = match of {
        Of::Problem => label,
        Of::Object(k) => format!("{} — {label}", heading("object_heading", k)),
        Of::Group(k) => format!("{} — {label}", heading("group_number_heading", k)),
    };
    let name = of.name(step);
    let name = name.as_str();
    let (layout, inputs): (&str, Vec<String>) = match step.size() {
        1 => ("scalar", vec![name.to_owned()]),
        3 => ("vector", (0..3).map(|k| format!("{name}.{k}")).collect()),
        6 => (
            "ray",
            ["origin", "direction"]
                .iter()
                .flat_map(|part| (0..3).map(move |k| format!("{name}.{part}.{k}")))
                .collect(),
        ),
        _ => (
            "matrix",
            (0..16)
                .map(|k| format!("{name}.{}.{}", k / 4, k % 4))
                .collect(),
        ),
    };
    Field {
        step: name.to_owned(),
        label,
        layout,
        components: (0..inputs.len()).map(|k| component_name(step, k)).collect(),
        inputs,
    }
}

/// One step of the key as the page carries it, under its field's name.
#[derive(Serialize)]
struct PageStep<'a> {
    step: String,
    values: &'a [crate::class::check::key::KeyValue],
    mistakes: &'a [crate::class::check::key::KeyMistake],
    /// The shape the step is about: a mistake's words are `strings[<key>_<shape>]` when
    /// it has them.
    shape: &'static str,
    /// A yes or no (`box_hit`): its value is 1 or 0.
    boolean: bool,
}

/// The key as the script reads it.
#[derive(Serialize)]
struct PageKey<'a> {
    judging: Judging,
    steps: Vec<PageStep<'a>>,
    /// What carries a student's errors forward, for each object the page asks a step of
    /// (one for a one-object problem, each scene object's section otherwise).
    carried: Vec<PageCarry>,
    /// A lit scene's illumination, to judge its later steps from the student's own
    /// earlier ones (`shading::carry_shading`); none when the page asks no shading step.
    shade: Option<&'a crate::class::check::shading::ShadeCarry>,
    /// A scene's number of objects, whose t's the student's visible hit may follow from
    /// (`carried::carry_visible`); 0 for one object.
    objects: usize,
}

/// What the page needs to judge an object's later steps from the student's own earlier
/// ones, as `check` does ([`crate::class::check::carried`]).
#[derive(Serialize)]
struct PageCarry {
    /// What the object's steps' names start with: nothing, or `objects.N.`.
    prefix: String,
    /// The world ray, as the statement gives it, to judge a point from the student's own
    /// t. The object-space ray is an answer and is not on the page.
    ray: [[f64; 3]; 2],
    /// (M(world→object))ᵀ's linear part, to judge the world normal from the student's own
    /// object-space normal: only on a page that asks both (it holds both their keys).
    normal_to_world: Option<[[f64; 3]; 3]>,
}

/// What the script reads: the key, the fields and the sentences.
#[derive(Serialize)]
struct Data<'a> {
    key: PageKey<'a>,
    fields: &'a [Field],
    strings: &'a Strings,
    reveal: RevealData,
}

/// When the script shows a step's expected value: `mode` is `never`, `after` (after
/// `tries` tries of the step, or once the correction is open) or `always`.
#[derive(Serialize)]
struct RevealData {
    mode: &'static str,
    tries: u32,
}

/// The steps of a key under their names, of `of` in a scene.
fn page_steps<'a>(steps: &'a [KeyStep], of: Of, shape: &'static str) -> Vec<PageStep<'a>> {
    steps
        .iter()
        .map(|s| PageStep {
            step: of.name(s.step),
            values: &s.values,
            mistakes: &s.mistakes,
            shape,
            boolean: s.step.is_boolean(),
        })
        .collect()
}

#[derive(Serialize)]
struct Page<'a> {
    lang: &'static str,
    title: String,
    heading: String,
    statement: String,
    correction: Option<String>,
    fields: &'a [Field],
    reveal: &'static str,
    /// The tries of a step before its expected value shows (`after:N`).
    reveal_tries: u32,
    data: String,
    script: &'static str,
    script_hash: String,
    t: &'a Strings,
}

/// The page's script.
pub const SCRIPT: &str = include_str!("exercise.js");

/// JSON that may sit inside a `<script>` element: no `<`, `>` or `&` left to end it.
pub(crate) fn script_json(value: &impl Serialize) -> Result<String, ReportError> {
    let json = serde_json::to_string(value).map_err(|e| ReportError::Internal(e.to_string()))?;
    Ok(json
        .replace('<', "\\u003c")
        .replace('>', "\\u003e")
        .replace('&', "\\u0026"))
}

/// The page of `problem`; `number` names a variant's page ("Exercice 3").
pub fn exercise_page(
    problem: &Problem,
    exercise: &Exercise,
    options: &Options,
    number: Option<usize>,
) -> Result<String, ReportError> {
    exercise_page_of(&Input::from(problem.clone()), exercise, options, number)
}

/// The page of a problem file's contents, one object or a scene. A scene's page asks by
/// default each object's t, then the visible object, its t, point and normal.
pub fn exercise_page_of(
    input: &Input,
    exercise: &Exercise,
    options: &Options,
    number: Option<usize>,
) -> Result<String, ReportError> {
    let title = input.title();
    let lang: Lang = options.lang.or(input.lang()).unwrap_or_default();
    let dir = options.templates.as_deref();
    let templates = Templates::load(dir);
    let t = strings(lang, dir)?;
    let Asked { known, default } = asked(input);
    // A scene's object or group by the name its file gives it, its controls made visible
    // (the template escapes the rest).
    let name_of = |of: Of| named(input, of).map(crate::document::escape::terminal_text);
    let askable: Vec<Field> = known
        .iter()
        .filter(|(s, _)| *s != Step::Hit)
        .map(|(s, k)| field(*s, *k, name_of(*k).as_deref(), &t))
        .collect();
    let fields: Vec<Field> = match &exercise.steps {
        None => default
            .iter()
            .map(|(s, k)| field(*s, *k, name_of(*k).as_deref(), &t))
            .collect(),
        Some(names) => names
            .iter()
            .map(|name| {
                let found = known
                    .iter()
                    .filter(|(s, _)| *s != Step::Hit)
                    .find(|(s, k)| k.name(*s) == *name);
                found
                    .map(|(s, k)| field(*s, *k, name_of(*k).as_deref(), &t))
                    .ok_or_else(|| {
                        let names: Vec<&str> = askable.iter().map(|f| f.step.as_str()).collect();
                        ReportError::Problem(ProblemError {
                            limit: false,
                            file: "--steps".to_owned(),
                            place: None,
                            message: t
                                .get("check_error_step")
                                .cloned()
                                .unwrap_or_default()
                                .replace("KEY", name)
                                .replace("STEPS", &names.join(", ")),
                        })
                    })
            })
            .collect::<Result<Vec<Field>, ReportError>>()?,
    };
    let keys =
        InputKey::new(input, exercise.judging, lang).map_err(|e| e.report(input, options))?;
    let html = |backend, figure: bool| -> Result<String, ReportError> {
        let options = Options {
            format: Format::Html,
            lang: Some(lang),
            figure,
            ..options.clone()
        };
        let document = render_input_with(input, &options, backend)?;
        String::from_utf8(document.body).map_err(|e| ReportError::Internal(e.to_string()))
    };
    let statement = html(&STATEMENT_PART, false)?;
    let correction = match exercise.reveal {
        Reveal::Never => None,
        _ => Some(html(&CORRECTION_PART, options.figure)?),
    };
    let exercise_word = t.get("exercise").cloned().unwrap_or_default();
    let title = title.map(|title| {
        title
            .in_lang_or_any(lang)
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    });
    let heading = match (number, &title) {
        (Some(n), _) => format!("{exercise_word} {n}"),
        (None, Some(title)) => title.clone(),
        (None, None) => exercise_word.clone(),
    };
    let hash = Sha256::digest(SCRIPT.as_bytes());
    let page = Page {
        lang: lang.code(),
        // Escaped here, control characters made visible; the template marks them `safe`.
        title: crate::document::escape::html_text(&heading),
        heading: crate::document::escape::html_text(&heading),
        statement,
        correction,
        reveal: exercise.reveal.name(),
        reveal_tries: exercise.reveal.tries(),
        data: script_json(&Data {
            reveal: RevealData {
                mode: exercise.reveal.name(),
                tries: exercise.reveal.tries(),
            },
            key: PageKey {
                carried: keys
                    .sections()
                    .iter()
                    .filter_map(|section| {
                        let carry = section.carried?.carry.as_ref()?;
                        let prefix = section.of.prefix();
                        let asks =
                            |step: Step| fields.iter().any(|f| f.step == section.of.name(step));
                        // Only for an object the page asks a step of.
                        fields
                            .iter()
                            .any(|f| f.step.starts_with(&prefix))
                            .then(|| PageCarry {
                                ray: [carry.origin_world, carry.direction_world],
                                normal_to_world: (asks(Step::NormalObject)
                                    && asks(Step::NormalWorld))
                                .then_some(carry.normal_to_world),
                                prefix,
                            })
                    })
                    .collect(),
                shade: match &keys {
                    InputKey::Scene(key)
                        if fields.iter().any(|f| f.step.starts_with("shading.")) =>
                    {
                        key.shade_carry.as_ref()
                    }
                    _ => None,
                },
                objects: match &keys {
                    InputKey::Scene(key) => key.objects.len(),
                    InputKey::One(_) => 0,
                },
                judging: exercise.judging,
                // Only the steps the page asks: the key of a step not asked would be an
                // answer given away to whoever reads the page's source.
                steps: keys
                    .sections()
                    .iter()
                    .flat_map(|section| page_steps(section.steps, section.of, section.shape))
                    .filter(|s| fields.iter().any(|f| f.step == s.step))
                    .collect(),
            },
            fields: &fields,
            strings: &t,
        })?,
        script: SCRIPT,
        script_hash: {
            use base64::Engine as _;
            format!(
                "sha256-{}",
                base64::engine::general_purpose::STANDARD.encode(hash)
            )
        },
        fields: &fields,
        t: &t,
    };
    templates.render("exercise.html", &page)
}

/// One page per variant (`exercise-01.html` …) and an index page linking them.
pub fn variant_pages(
    variants: &[Variant],
    title: Option<&str>,
    exercise: &Exercise,
    options: &Options,
) -> Result<Vec<(String, String)>, ReportError> {
    let lang = options.lang.unwrap_or_default();
    let dir = options.templates.as_deref();
    let templates = Templates::load(dir);
    let t = strings(lang, dir)?;
    let say = |k: &str| t.get(k).cloned().unwrap_or_default();
    let mut pages = Vec::new();
    let mut index = format!(
        "# {}{}\n\n",
        say("exercise_index"),
        title.map_or_else(String::new, |t| format!(
            " — {}",
            crate::document::escape::markdown_title(t)
        ))
    );
    for v in variants {
        let name = format!("exercise-{:02}.html", v.number);
        let page = exercise_page_of(&v.input, exercise, options, Some(v.number))?;
        index.push_str(&format!("- [{} {}]({name})\n", say("exercise"), v.number));
        pages.push((name, page));
    }
    let heading = say("exercise_index");
    pages.push((
        "index.html".to_owned(),
        html_page(&templates, lang.code(), &heading, &index)?,
    ));
    Ok(pages)
}
