//! The Moodle XML quiz of a set of variants: one cloze ("embedded answers") question per
//! variant, its text in the catalogue's language without the identity factors, one
//! NUMERICAL field per number asked (t, the world hit point, the world normal) from the
//! variant's answer key: the right value within its margin (never zero), then an
//! alternative at 0 % with its feedback for every known mistake whose value differs from
//! the right one by more than the margin. A variant whose ray misses asks whether it hits.
//!
//! Moodle reads a field with the regular expressions of `question/type/multianswer`
//! (`ANSWER_REGEX`, `NUMERICAL_ALTERNATIVE_REGEX`): a feedback ends at an unescaped `~` or
//! `}`, and is HTML-decoded once. [`cloze_feedback`] writes text that survives both; a
//! test parses every quiz with a port of those expressions.

use std::fmt::Write as _;

use crate::class::check::mistake::mistake_text;
use crate::class::check::{InputKey, Judging, KeyStep, Mistake, Of, Step};
use crate::class::variants::Variant;
use crate::document::escape::html_text;
use crate::document::templates::{Strings, strings};
use crate::document::{Options, ReportError};
use crate::exact::Exact;
use crate::geometry::transform::Elementary;
use crate::problem::{Input, Object, Problem, Scene, Sight};

fn say(t: &Strings, key: &str) -> String {
    t.get(key).cloned().unwrap_or_default()
}

/// Text for a cloze feedback. Moodle HTML-decodes a feedback once and shows it as HTML, and
/// a feedback ends at an unescaped `~` or `}`: so `<`, `>` and `&` are written escaped
/// twice, and `}`, `~`, `#`, `\` and `"` as entities.
/// A character that would act instead of showing (a control, an override, U+FFFE, which
/// XML forbids) is written as the text `\u{fffe}`, itself escaped.
pub fn cloze_feedback(text: &str) -> String {
    fn push(out: &mut String, c: char) {
        match c {
            '<' => out.push_str("&amp;lt;"),
            '>' => out.push_str("&amp;gt;"),
            '&' => out.push_str("&amp;amp;"),
            '}' => out.push_str("&#125;"),
            '~' => out.push_str("&#126;"),
            '#' => out.push_str("&#35;"),
            '\\' => out.push_str("&#92;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    let mut out = String::new();
    for c in text.chars() {
        if crate::document::escape::acts_unseen(c) {
            c.escape_unicode().for_each(|e| push(&mut out, e));
        } else {
            push(&mut out, c);
        }
    }
    out
}

/// Text for the question around the fields: HTML-escaped, and `{` `}` as entities so that
/// nothing in it reads as a field.
fn question_text(text: &str) -> String {
    html_text(text)
        .replace('{', "&#123;")
        .replace('}', "&#125;")
}

/// A number as Moodle's NUMBER_REGEX reads it: positional digits, no exponent.
fn number(x: f64) -> String {
    if x == 0.0 {
        "0".to_owned()
    } else {
        format!("{x}")
    }
}

/// The feedback of a mistake: "Likely mistake: …", each further one "Or: …".
fn mistake_feedback(mistakes: &[Mistake], shape: &str, t: &Strings) -> String {
    mistakes
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let lead = if k == 0 {
                "check_likely"
            } else {
                "check_likely_or"
            };
            format!(
                "{}{} {}",
                say(t, lead),
                say(t, "colon"),
                mistake_text(t, *m, shape)
            )
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// The NUMERICAL field of component `k` of a step, judged as `check` judges: the right
/// value within its margin; each correct rounding to `sig_figs` … 6 figures that the margin
/// does not already take, right; each mistake's value and its roundings to `sig_figs`
/// figures or more, with its feedback; each correct
/// rounding to fewer figures (not an integer, which `check` reads as exact), "rounded too
/// far". Moodle takes the first alternative that matches.
fn numerical(step: &KeyStep, k: usize, shape: &str, judging: &Judging, t: &Strings) -> String {
    let right = &step.values[k];
    let mut offered: Vec<(f64, f64)> = Vec::new();
    let mut field = String::from("{1:NUMERICAL:");
    let mut offer = |value: f64, margin: f64, fraction: &str, feedback: &str| {
        if offered.iter().any(|(v, e)| (value - v).abs() <= *e) {
            return;
        }
        if !offered.is_empty() {
            field.push('~');
        }
        offered.push((value, margin));
        let _ = write!(
            field,
            "{fraction}{}:{}#{}",
            number(value),
            number(margin),
            cloze_feedback(feedback)
        );
    };
    // A rounding is matched exactly: its margin is a billionth of it.
    let exact_margin = |x: f64| if x == 0.0 { 1e-12 } else { x.abs() * 1e-9 };
    let rounding = |figures: usize| -> Option<f64> {
        let text = right.rounded.get(figures - 1)?;
        text.parse::<f64>().ok()
    };
    let correct = say(t, "check_correct");
    offer(right.value, right.margin, "=", &correct);
    for figures in judging.sig_figs..=6 {
        if let Some(r) = rounding(figures) {
            offer(r, exact_margin(r), "=", &correct);
        }
    }
    for m in &step.mistakes {
        let feedback = mistake_feedback(&m.mistakes, shape, t);
        offer(m.values[k], m.margins[k], "%0%", &feedback);
        // The mistake's value as a student writes it, to `sig_figs` figures or more, as
        // `check` names it (beyond MISTAKE_ROUNDED_FIGURES the margin holds them).
        for r in m.rounded[k].iter().skip(judging.sig_figs.saturating_sub(1)) {
            if let Ok(r) = r.parse::<f64>() {
                offer(r, exact_margin(r), "%0%", &feedback);
            }
        }
    }
    // Without the value: in interactive mode the student would resubmit it (#30); the
    // quiz shows the right answer as the teacher's Moodle settings say.
    let too_far = say(t, "check_rounded_hidden").replace('N', &judging.sig_figs.to_string());
    for figures in (1..judging.sig_figs).rev() {
        if let Some(r) = rounding(figures).filter(|r| r.fract() != 0.0) {
            offer(r, exact_margin(r), "%0%", &too_far);
        }
    }
    field.push('}');
    field
}

/// A vector's three fields, between parentheses.
fn vector(step: &KeyStep, shape: &str, judging: &Judging, t: &Strings) -> String {
    let fields: Vec<String> = (0..3)
        .map(|k| numerical(step, k, shape, judging, t))
        .collect();
    format!("( {} )", fields.join(" ; "))
}

/// A triple as the quiz writes it: `(3, 4, 0)`.
fn triple(x: &[Exact; 3]) -> String {
    let [a, b, c] = x.clone().map(|c| c.to_unicode());
    format!("({a}, {b}, {c})")
}

/// The variant's exercise in a few sentences of the catalogue: the object, the
/// transformations that are not the identity in the order applied, the ray.
pub fn statement_text(problem: &Problem, t: &Strings) -> String {
    let ray = say(t, "moodle_ray")
        .replace("ORIGIN", &triple(&problem.ray.origin))
        .replace("DIRECTION", &triple(&problem.ray.direction));
    format!(
        "{} {ray}",
        object_text(&problem.object, &problem.object.transform, false, t)
    )
}

/// A scene's exercise: each object in a sentence, then the ray or the camera.
pub fn scene_statement_text(scene: &Scene, t: &Strings) -> String {
    let mut out = Vec::new();
    for (k, object) in scene.objects.iter().enumerate() {
        let label = object_label(scene, k, t);
        // An object in groups is stated by its own placement; each group's follows.
        let own = &object.transform[..scene.own_steps[k].min(object.transform.len())];
        let mut text = format!(
            "{label}{} {}",
            say(t, "colon"),
            object_text(object, own, !scene.groups_of(k).is_empty(), t)
        );
        // A lit scene's materials, which its colour is worked from.
        if !scene.lights.is_empty() {
            text = format!("{text} {}", material_text(&object.material, t));
        }
        out.push(text);
    }
    for light in &scene.lights {
        out.push(
            say(t, "moodle_light")
                .replace("POSITION", &triple(&light.position))
                .replace("INTENSITY", &triple(&light.intensity)),
        );
    }
    if !scene.lights.is_empty() && scene.depth > 0 {
        out.push(say(t, "moodle_depth").replace("DEPTH", &scene.depth.to_string()));
    }
    for g in 0..scene.groups.len() {
        out.push(group_text(scene, g, t));
    }
    out.push(match &scene.sight {
        Sight::Ray(ray, _) => say(t, "moodle_ray")
            .replace("ORIGIN", &triple(&ray.origin))
            .replace("DIRECTION", &triple(&ray.direction)),
        Sight::Camera(c) => say(t, "moodle_camera")
            .replace("FROM", &triple(&c.from))
            .replace("TO", &triple(&c.to))
            .replace("UP", &triple(&c.up))
            .replace("FOV", &c.fov.to_unicode())
            .replace("WIDTH", &c.size[0].to_string())
            .replace("HEIGHT", &c.size[1].to_string())
            .replace("COLUMN", &c.pixel[0].to_string())
            .replace("ROW", &c.pixel[1].to_string()),
    });
    out.join(" ")
}

/// A material in a sentence: its colour and Phong's coefficients, and what it reflects
/// and lets through when it does.
fn material_text(m: &crate::problem::Material, t: &Strings) -> String {
    let mut text = say(t, "moodle_material")
        .replace("COLOUR", &triple(&m.colour))
        .replace("AMBIENT", &m.ambient.to_unicode())
        .replace("DIFFUSE", &m.diffuse.to_unicode())
        .replace("SPECULAR", &m.specular.to_unicode())
        .replace("SHININESS", &m.shininess.to_string());
    if !m.reflective.is_zero() {
        text = format!(
            "{text} {}",
            say(t, "moodle_reflective").replace("REFLECTIVE", &m.reflective.to_unicode())
        );
    }
    if !m.transparency.is_zero() {
        text = format!(
            "{text} {}",
            say(t, "moodle_transparent")
                .replace("TRANSPARENCY", &m.transparency.to_unicode())
                .replace("INDEX", &m.refractive_index.to_unicode())
        );
    }
    text
}

/// "Objet 2 (sphère B)", or "Objet 2".
fn object_label(scene: &Scene, k: usize, t: &Strings) -> String {
    let heading = say(t, "object_heading").replace("NUMBER", &(k + 1).to_string());
    match &scene.objects[k].name {
        Some(name) => format!("{heading} ({name})"),
        None => heading,
    }
}

/// A placement as factors, the identity ones left out: `Sc(2, 1, 1), Tr(0, 0, 5)`.
fn factors<'a>(steps: impl IntoIterator<Item = &'a Elementary>) -> Vec<String> {
    let v = triple;
    steps
        .into_iter()
        .filter(|e| !e.is_identity())
        .map(|e| match e {
            Elementary::Scale(s) => format!("Sc{}", v(s)),
            Elementary::Translate(d) => format!("Tr{}", v(d)),
            Elementary::RotateX(a) => format!("Rx({}°)", a.to_unicode()),
            Elementary::RotateY(a) => format!("Ry({}°)", a.to_unicode()),
            Elementary::RotateZ(a) => format!("Rz({}°)", a.to_unicode()),
            Elementary::Shear(h) => {
                let h: Vec<String> = h.iter().map(Exact::to_unicode).collect();
                format!("Sh({})", h.join(", "))
            }
        })
        .collect()
}

/// A group by its names from the top down (`bras › main`): an instance by the instance's
/// name, which holds its model's objects.
fn group_path(scene: &Scene, g: usize, t: &Strings) -> String {
    let name = |g: usize| crate::document::boxes::group_name(scene, g, t);
    scene.groups[g]
        .parents
        .iter()
        .map(|&p| name(p))
        .chain([name(g)])
        .collect::<Vec<_>>()
        .join(" › ")
}

/// Whether group `g`'s box is its parent's: the same objects and no placement of its own
/// (a group written around another and placing nothing); its question would be its
/// parent's again.
fn same_box_as_parent(scene: &Scene, g: usize) -> bool {
    let group = &scene.groups[g];
    group.parents.last().is_some_and(|&p| {
        scene.groups[p].leaves == group.leaves
            && group.transform.iter().all(Elementary::is_identity)
    })
}

/// A group in a sentence: its name, the objects it holds, the group it is in, and its
/// own placement, applied after its objects'.
fn group_text(scene: &Scene, g: usize, t: &Strings) -> String {
    let group = &scene.groups[g];
    let name = group_path(scene, g, t);
    let (first, last) = (group.leaves.start + 1, group.leaves.end);
    let key = match last - first {
        0 => "moodle_group_object",
        1 => "moodle_group_two_objects",
        _ => "moodle_group_objects",
    };
    let objects = say(t, key)
        .replace("FIRST", &first.to_string())
        .replace("LAST", &last.to_string());
    let parent = group.parents.last().map_or_else(String::new, |&p| {
        say(t, "moodle_group_parent").replace("PARENT", &group_path(scene, p, t))
    });
    let factors = factors(&group.transform);
    let placement = if factors.is_empty() {
        say(t, "moodle_group_unchanged")
    } else {
        say(t, "moodle_group_by").replace("TRANSFORMS", &factors.join(", "))
    };
    say(t, "moodle_group")
        .replace("GROUP", &name)
        .replace("OBJECTS", &objects)
        .replace("PARENT", &parent)
        .replace("PLACEMENT", &placement)
}

/// One object in a sentence: its shape, and its placement by `steps` (an object in
/// groups: its own, before its groups').
fn object_text(object: &Object, steps: &[Elementary], grouped: bool, t: &Strings) -> String {
    // A shape with variants (an open or a closed cylinder) has a sentence for each.
    let parameters = object.shape.parameters();
    let key = match parameters.iter().find(|(name, _)| *name == "VARIANT") {
        Some((_, variant)) => format!("shape_{}_{variant}", object.shape.name()),
        None => format!("shape_{}", object.shape.name()),
    };
    let mut object = say(t, &key);
    for (name, value) in parameters {
        object = object.replace(name, &value);
    }
    let factors = factors(steps);
    let placement = match (factors.is_empty(), grouped) {
        (true, false) => say(t, "moodle_unchanged"),
        (true, true) => say(t, "moodle_own_unchanged"),
        (false, false) => say(t, "moodle_by").replace("TRANSFORMS", &factors.join(", ")),
        (false, true) => say(t, "moodle_by_grouped").replace("TRANSFORMS", &factors.join(", ")),
    };
    format!("{object} {placement}")
}

/// A yes-or-no question on `step` (1 for yes): the right choice, and the other with the
/// mistake that gives it.
fn yes_or_no(question: &str, step: &KeyStep, shape: &str, t: &Strings) -> String {
    let yes = step.values.first().is_some_and(|v| v.value == 1.0);
    let wrong = step
        .mistakes
        .iter()
        .find(|m| m.values.first() == Some(&if yes { 0.0 } else { 1.0 }))
        .map_or_else(
            || say(t, "check_wrong_plain"),
            |m| mistake_feedback(&m.mistakes, shape, t),
        );
    let choice = |answer: bool| {
        let (mark, feedback) = if answer == yes {
            ("=", say(t, "check_correct"))
        } else {
            ("", wrong.clone())
        };
        format!(
            "{mark}{}#{}",
            cloze_feedback(&say(t, if answer { "moodle_yes" } else { "moodle_no" })),
            cloze_feedback(&feedback)
        )
    };
    format!(
        "<p>{} {{1:MULTICHOICE:{}~{}}}</p>",
        question_text(question),
        choice(true),
        choice(false)
    )
}

/// The hit triangle's number, with the slip of counting from 0.
fn triangle_field(step: &KeyStep, judging: &Judging, t: &Strings) -> String {
    format!(
        "<p>{} {}</p>",
        question_text(&say(t, "moodle_triangle_question")),
        numerical(step, 0, "mesh", judging, t)
    )
}

/// The fields of a hit: t, the world point and the world normal.
fn hit_fields(
    time: &KeyStep,
    point: &KeyStep,
    normal: &KeyStep,
    shape: &str,
    judging: &Judging,
    t: &Strings,
) -> String {
    format!(
        "<p>{}</p><p>t = {}</p><p>{}{} {}</p><p>{}{} {}</p>",
        question_text(&say(t, "moodle_ask")),
        numerical(time, 0, shape, judging, t),
        question_text(&say(t, "answer_point")),
        say(t, "colon"),
        vector(point, shape, judging, t),
        question_text(&say(t, "answer_normal")),
        say(t, "colon"),
        vector(normal, shape, judging, t)
    )
}

/// The question of a variant and its general feedback. A scene's asks first which object
/// the ray sees (one of the objects, or none), each wrong choice with the mistake that
/// gives it, then each group's box; every variant then the visible hit's t, point and
/// normal (a one-object variant whose ray misses: whether it hits), a lit scene's colour,
/// and a mesh's hit triangle.
fn question(input: &Input, key: &InputKey, judging: Judging, t: &Strings) -> (String, String) {
    let sections = key.sections();
    // The problem's own steps: one object's, or a scene's visible hit's.
    let own = &sections[0];
    let shape = own.shape;
    let step = |s: Step| {
        own.steps
            .iter()
            .find(|k| k.step == s && !k.values.is_empty())
    };
    let scene = input.scene();
    let visible = match key {
        InputKey::Scene(key) => key.visible,
        InputKey::One(_) => None,
    };
    let mut body = match input {
        Input::Problem(p) => format!("<p>{}</p>", question_text(&statement_text(p, t))),
        Input::Scene(s) => format!("<p>{}</p>", question_text(&scene_statement_text(s, t))),
    };
    if let Some(scene) = scene {
        body.push_str(&seen_choice(scene, own.steps, visible, shape, t));
        // Each group's box, met or not, before the objects it may cull.
        for (g, section) in sections
            .iter()
            .filter(|s| matches!(s.of, Of::Group(_)))
            .enumerate()
        {
            if same_box_as_parent(scene, g) {
                continue;
            }
            let box_hit = section
                .steps
                .iter()
                .find(|s| s.step == Step::BoxHit)
                .expect("a group's key asks box_hit");
            body.push_str(&yes_or_no(
                &say(t, "moodle_box_question").replace("GROUP", &group_path(scene, g, t)),
                box_hit,
                "group",
                t,
            ));
        }
    }
    match (
        step(Step::T),
        step(Step::PointWorld),
        step(Step::NormalWorld),
    ) {
        (Some(time), Some(point), Some(normal)) => {
            body.push_str(&hit_fields(time, point, normal, shape, &judging, t));
        }
        // A scene that sees nothing has said so by its first choice.
        _ if scene.is_none() => body.push_str(&format!(
            "<p>{} {{1:MULTICHOICE:={}#{}~{}#{}}}</p>",
            question_text(&say(t, "moodle_hit_question")),
            cloze_feedback(&say(t, "moodle_no")),
            cloze_feedback(&say(t, "check_correct")),
            cloze_feedback(&say(t, "moodle_yes")),
            cloze_feedback(&say(t, "answer_none"))
        )),
        _ => {}
    }
    // The colour seen, in a lit scene.
    if let Some(colour) = step(Step::Shade(crate::class::check::shading::ShadeStep::Colour))
        && visible.is_some()
    {
        body.push_str(&format!(
            "<p>{} {}</p>",
            question_text(&say(t, "moodle_colour_question")),
            vector(colour, shape, &judging, t)
        ));
    }
    // The visible mesh's hit triangle: in its object's section.
    let seen = match visible {
        Some(k) => sections.iter().find(|s| s.of == Of::Object(k + 1)),
        None if scene.is_none() => Some(own),
        None => None,
    };
    if let Some(triangle) = seen.and_then(|s| {
        s.steps
            .iter()
            .find(|k| k.step == Step::Triangle && !k.values.is_empty())
    }) {
        body.push_str(&triangle_field(triangle, &judging, t));
    }
    let general = match (scene.zip(visible), step(Step::T)) {
        (Some((scene, k)), Some(time)) => format!(
            "{} ; t = {}",
            html_text(&object_label(scene, k, t)),
            html_text(&time.values[0].shown)
        ),
        (None, Some(time)) if scene.is_none() => {
            format!("t = {}", html_text(&time.values[0].shown))
        }
        _ if scene.is_some() => html_text(&say(t, "moodle_none_seen")),
        _ => html_text(&say(t, "answer_none")),
    };
    (body, general)
}

/// Which object a scene's ray sees: one choice an object and one for none, each wrong
/// choice with the mistake that gives it.
fn seen_choice(
    scene: &Scene,
    own: &[KeyStep],
    visible: Option<usize>,
    shape: &str,
    t: &Strings,
) -> String {
    let first = own
        .iter()
        .find(|s| s.step == Step::FirstHit)
        .expect("a scene key asks first_hit");
    let mut choices = Vec::new();
    for k in (0..scene.objects.len()).map(Some).chain([None]) {
        let label = match k {
            Some(k) => object_label(scene, k, t),
            None => say(t, "moodle_none_seen"),
        };
        let feedback = if k == visible {
            say(t, "check_correct")
        } else {
            let number = k.map_or(f64::NAN, |k| k as f64 + 1.0);
            match first
                .mistakes
                .iter()
                .find(|m| m.values.first() == Some(&number))
            {
                Some(m) => mistake_feedback(&m.mistakes, shape, t),
                None => say(t, "check_wrong_plain"),
            }
        };
        let mark = if k == visible { "=" } else { "" };
        choices.push(format!(
            "{mark}{}#{}",
            cloze_feedback(&label),
            cloze_feedback(&feedback)
        ));
    }
    format!(
        "<p>{} {{1:MULTICHOICE:{}}}</p>",
        question_text(&say(t, "moodle_seen_question")),
        choices.join("~")
    )
}

/// The quiz, in the options' language (its catalogue from the options' templates).
pub fn moodle_xml(
    variants: &[Variant],
    title: &str,
    judging: Judging,
    options: &Options,
) -> Result<String, ReportError> {
    let lang = options.lang.unwrap_or_default();
    let t = strings(lang, options.templates.as_deref())?;
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<quiz>\n");
    let _ = writeln!(
        out,
        "  <question type=\"category\"><category><text>$course$/{}</text></category></question>",
        html_text(title)
    );
    for v in variants {
        let key =
            InputKey::new(&v.input, judging, lang).map_err(|e| e.report(&v.input, options))?;
        let (body, general) = question(&v.input, &key, judging, &t);
        let _ = writeln!(
            out,
            "  <question type=\"cloze\">\n    <name><text>{} {}</text></name>\n    <questiontext format=\"html\"><text><![CDATA[{}]]></text></questiontext>\n    <generalfeedback format=\"html\"><text><![CDATA[<p>{}</p>]]></text></generalfeedback>\n  </question>",
            html_text(title),
            v.number,
            body.replace("]]>", "]]]]><![CDATA[>"),
            general.replace("]]>", "]]]]><![CDATA[>")
        );
    }
    out.push_str("</quiz>\n");
    Ok(out)
}
