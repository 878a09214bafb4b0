//! A class's worth of exercises: seeded variants of a template problem, each solved, kept
//! only when it meets the teacher's constraints, and written as problem files, an exercise
//! sheet, an answer key, a Moodle quiz and self-check pages (written by `sheet`, `moodle`
//! and `exercise`).
//!
//! A template is a problem file (one object and a ray, or a scene) in which any number may be `{ pick = [1, 2, "sqrt(2)"] }`
//! (one of the values) or `{ range = [lo, hi] }` with an optional `step` (an integer from
//! lo to hi), each with an optional `name`. The `title` and the `statement` (strings, or
//! tables by language) name picked numbers by fields: `{{ rotate_z }}` (the key and its
//! axis), `{{ radius }}`, the whole path `{{ objects.2.scale.x }}` (objects from 1), or
//! the placeholder's own `{{ angle }}`; each variant's prose states its own numbers. A
//! field that names no picked number (or several), and a number written out that the
//! picks change, are refused at their line and column. An optional `[variants]` table sets the constraints: `hit = true` (the ray
//! must hit, crossing the surface: a grazing first hit — tangent, or one point of a
//! solid — only with `tangent = true`), `t = "rational"` or `"short"` (the first t rational, or at most 24
//! characters exact), and variants are always distinct. The generator is SplitMix64
//! seeded with `--seed`, placeholders are drawn in the file's key order, so one seed gives
//! the same variants on every machine.

use serde::Serialize;

use crate::exact::Exact;
use crate::problem::{Input, Problem, ProblemError};
use crate::solve::scene::solve_scene_with;
use crate::solve::{Formulas, Hit, solve_with};

use crate::rng::SplitMix64;

/// What a variant's first t must look like.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TForm {
    /// Any form.
    Any,
    /// A rational number.
    Rational,
    /// A rational number with a short decimal expansion.
    Short,
}

/// The teacher's constraints.
#[derive(Clone, Copy, Debug)]
pub struct Constraints {
    /// Whether the ray must meet the object.
    pub hit: bool,
    /// What the first t must look like.
    pub t: TForm,
    /// `tangent = true`: a grazing first hit is allowed; by default a class's `hit = true`
    /// asks for proper crossings (a tangent variant is a different exercise).
    pub tangent: bool,
}

/// One variant: its problem file, what it holds (one object, or a scene), and its answers.
#[derive(Clone, Debug, Serialize)]
pub struct Variant {
    /// Its number, from 1.
    pub number: usize,
    /// Its problem file.
    pub toml: String,
    /// What the problem file holds.
    #[serde(skip)]
    pub input: Input,
    /// The first t, the world hit point and the world normal (exact plain text and value);
    /// of a scene, the visible hit's.
    pub answers: Option<Answers>,
}

impl Variant {
    /// The variant's problem when it has one object and a ray.
    pub fn problem(&self) -> Option<&Problem> {
        self.input.problem()
    }

    /// The obj models its meshes read (`file = "pyramid.obj"`), as the file names them:
    /// relative to the template's folder and inside it (the reader refuses any other), so
    /// that a class folder holding them beside the variants can be solved.
    pub fn model_files(&self) -> Vec<String> {
        fn walk(value: &toml::Value, out: &mut Vec<String>) {
            match value {
                toml::Value::Table(t) => {
                    if t.get("shape").and_then(toml::Value::as_str) == Some("mesh")
                        && let Some(file) = t.get("file").and_then(toml::Value::as_str)
                        && !out.iter().any(|f| f == file)
                    {
                        out.push(file.to_owned());
                    }
                    t.values().for_each(|v| walk(v, out));
                }
                toml::Value::Array(a) => a.iter().for_each(|v| walk(v, out)),
                _ => {}
            }
        }
        let mut out = Vec::new();
        if let Ok(table) = toml::from_str::<toml::Table>(&self.toml) {
            walk(&toml::Value::Table(table), &mut out);
        }
        out
    }

    /// The variant's title, in `lang`.
    pub fn title(&self, lang: crate::problem::Lang) -> Option<String> {
        self.input
            .title()
            .map(|t| t.in_lang_or_any(lang).to_owned())
    }
}

/// A variant's answers, exact and in f64.
#[derive(Clone, Debug, Serialize)]
pub struct Answers {
    /// In a scene, the visible object's number (from 1).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub object: Option<usize>,
    /// The first t (exact plain text, value).
    pub t: (String, f64),
    /// The world hit point.
    pub point_world: [(String, f64); 3],
    /// The world normal.
    pub normal_world: [(String, f64); 3],
    /// The first hit only grazes the surface: the ray is tangent there (its normal is
    /// perpendicular to the ray), or it touches a solid at one point (a double root, a
    /// cube's edge).
    #[serde(skip)]
    pub grazing: bool,
}

/// Whether hit `i` of a solution grazes its surface (see [`Answers::grazing`]).
fn grazes(s: &crate::solve::Solution<Exact>, i: usize) -> bool {
    let h = &s.hits[i];
    h.normal_object.dot(&s.ray_object.direction).is_zero()
        || (s.shape.encloses() && s.hits.len() == 1)
}

fn error(file: &str, message: String) -> ProblemError {
    ProblemError {
        limit: false,
        file: file.to_owned(),
        place: None,
        message,
    }
}

/// One step down a TOML document: a key of a table, or an item of an array.
#[derive(Clone, Debug)]
enum Key {
    Name(String),
    Item(usize),
}

/// Where the value at `path` starts in `text`, found again with the spans toml keeps.
fn place_of(text: &str, path: &[Key]) -> Option<crate::problem::Place> {
    offset_of(text, path).map(|at| crate::problem::Place::of(text, at))
}

/// The byte offset where the value at `path` starts in `text`.
fn offset_of(text: &str, path: &[Key]) -> Option<usize> {
    use toml::de::{DeTable, DeValue};
    let table = DeTable::parse(text).ok()?;
    let mut span = table.span();
    let mut value = DeValue::Table(table.into_inner());
    for key in path {
        let next = match (&value, key) {
            (DeValue::Table(t), Key::Name(name)) => t
                .iter()
                .find(|(k, _)| k.get_ref().as_ref() == name.as_str())
                .map(|(_, v)| v.clone()),
            (DeValue::Array(a), Key::Item(k)) => a.get(*k).cloned(),
            _ => None,
        }?;
        span = next.span();
        value = next.into_inner();
    }
    Some(span.start)
}

/// The error of the placeholder at `path`, placed in the template's text.
fn error_at(template: &str, file: &str, path: &[Key], message: String) -> ProblemError {
    ProblemError {
        limit: false,
        file: file.to_owned(),
        place: place_of(template, path),
        message,
    }
}

/// One placeholder of a template: where it is, the name the prose calls it by, the values
/// it may take, and the one drawn.
#[derive(Clone, Debug)]
struct Picked {
    path: Vec<Key>,
    /// `name = "angle"` beside `pick` or `range`, if given.
    name: Option<String>,
    choices: Vec<toml::Value>,
    value: toml::Value,
}

impl Picked {
    /// The names the prose may call it by: its own `name`, the key with its axis
    /// (`rotate_z`, `origin_x`, `radius`), and the whole path (`object.rotate.z`,
    /// `objects.2.scale.x`, objects counted from 1).
    fn names(&self) -> Vec<String> {
        let axis = |k: usize| ["x", "y", "z"].get(k).map(|a| (*a).to_owned());
        let mut full: Vec<String> = Vec::new();
        for (i, key) in self.path.iter().enumerate() {
            match key {
                Key::Name(n) => full.push(n.clone()),
                // The last item of a path is a coordinate; an item on the way an object.
                Key::Item(k) if i + 1 == self.path.len() => {
                    full.push(axis(*k).unwrap_or_else(|| (k + 1).to_string()))
                }
                Key::Item(k) => full.push((k + 1).to_string()),
            }
        }
        let short = match self.path.as_slice() {
            [.., Key::Name(n), Key::Item(k)] => axis(*k).map(|a| format!("{n}_{a}")),
            [.., Key::Name(n)] => Some(n.clone()),
            _ => None,
        };
        self.name
            .iter()
            .cloned()
            .chain(short)
            .chain(std::iter::once(full.join(".")))
            .collect()
    }
}

/// A picked value as a statement writes it: `30`, `0,5` in French, `√2`.
fn value_text(value: &toml::Value, lang: crate::problem::Lang) -> String {
    match value {
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Float(x) => {
            let text = format!("{x}");
            if lang == crate::problem::Lang::Fr {
                text.replace('.', ",")
            } else {
                text
            }
        }
        toml::Value::String(text) => {
            Exact::parse(text).map_or_else(|_| text.clone(), |e| e.to_unicode())
        }
        other => other.to_string(),
    }
}

/// A picked value as an exact number, when it is one.
fn value_number(value: &toml::Value) -> Option<Exact> {
    match value {
        toml::Value::Integer(i) => Some(Exact::from(*i)),
        toml::Value::Float(x) => Exact::parse(&format!("{x}")).ok(),
        toml::Value::String(text) => Exact::parse(text).ok(),
        _ => None,
    }
}

/// Replaces every placeholder below `value` (at `path` in `template`) by a drawn value,
/// each recorded in `picked`.
fn instantiate(
    value: &toml::Value,
    rng: &mut SplitMix64,
    (template, file): (&str, &str),
    path: &mut Vec<Key>,
    picked: &mut Vec<Picked>,
) -> Result<toml::Value, ProblemError> {
    let error = |path: &[Key], message: String| error_at(template, file, path, message);
    match value {
        toml::Value::Table(t) if t.contains_key("pick") => {
            let Some(toml::Value::Array(choices)) = t.get("pick") else {
                return Err(error(
                    path,
                    tr!("`pick` needs a list of values, such as { pick = [1, 2, 3] }"),
                ));
            };
            if choices.is_empty() || t.keys().any(|k| k != "pick" && k != "name") {
                return Err(error(
                    path,
                    tr!("`pick` needs a non-empty list and nothing beside it but a `name`"),
                ));
            }
            let value = choices[rng.below(choices.len() as u64) as usize].clone();
            picked.push(Picked {
                path: path.clone(),
                name: field_name(t, path, (template, file))?,
                choices: choices.clone(),
                value: value.clone(),
            });
            Ok(value)
        }
        toml::Value::Table(t) if t.contains_key("range") => {
            let bounds = match t.get("range") {
                Some(toml::Value::Array(b)) if b.len() == 2 => {
                    (b[0].as_integer(), b[1].as_integer())
                }
                _ => (None, None),
            };
            let step = match t.get("step") {
                None => Some(1),
                Some(s) => s.as_integer().filter(|s| *s > 0),
            };
            let (Some(lo), Some(hi), Some(step)) = (bounds.0, bounds.1, step) else {
                return Err(error(
                    path,
                    tr!(
                        "`range` needs two integers [lo, hi] and an optional positive integer `step`"
                    ),
                ));
            };
            if hi < lo || t.keys().any(|k| k != "range" && k != "step" && k != "name") {
                return Err(error(
                    path,
                    tr!(
                        "`range = [{lo}, {hi}]` is empty or has unknown keys beside it",
                        lo,
                        hi
                    ),
                ));
            }
            let count = (hi - lo) / step + 1;
            let value = toml::Value::Integer(lo + step * rng.below(count as u64) as i64);
            picked.push(Picked {
                path: path.clone(),
                name: field_name(t, path, (template, file))?,
                // A range's values, at most a thousand of them listed (more are numbers a
                // statement is unlikely to state by chance).
                choices: (0..count.min(1000))
                    .map(|k| toml::Value::Integer(lo + step * k))
                    .collect(),
                value: value.clone(),
            });
            Ok(value)
        }
        toml::Value::Table(t) => {
            let mut out = toml::Table::new();
            for (k, v) in t {
                path.push(Key::Name(k.clone()));
                out.insert(
                    k.clone(),
                    instantiate(v, rng, (template, file), path, picked)?,
                );
                path.pop();
            }
            Ok(toml::Value::Table(out))
        }
        toml::Value::Array(a) => {
            let mut out = Vec::with_capacity(a.len());
            for (k, v) in a.iter().enumerate() {
                path.push(Key::Item(k));
                out.push(instantiate(v, rng, (template, file), path, picked)?);
                path.pop();
            }
            Ok(toml::Value::Array(out))
        }
        other => Ok(other.clone()),
    }
}

/// A placeholder's `name`, when it gives one: a word of letters, digits and `_`.
fn field_name(
    t: &toml::Table,
    path: &[Key],
    (template, file): (&str, &str),
) -> Result<Option<String>, ProblemError> {
    match t.get("name") {
        None => Ok(None),
        Some(toml::Value::String(n))
            if !n.is_empty() && n.chars().all(|c| c.is_alphanumeric() || c == '_') =>
        {
            Ok(Some(n.clone()))
        }
        Some(_) => Err(error_at(
            template,
            file,
            path,
            tr!(
                "a placeholder's `name` is a word of letters, digits and _, such as name = \"angle\""
            ),
        )),
    }
}

/// The texts of a template that a student reads: `title` and `statement`, each a string
/// or a table of strings by language.
const PROSE: [&str; 2] = ["title", "statement"];

/// Each prose text of the template with its path and language: (path, language, text).
fn prose_texts(table: &toml::Table) -> Vec<(Vec<Key>, crate::problem::Lang, String)> {
    let file_lang = table
        .get("lang")
        .and_then(toml::Value::as_str)
        .and_then(crate::problem::Lang::of_locale)
        .unwrap_or_default();
    let mut out = Vec::new();
    for key in PROSE {
        match table.get(key) {
            Some(toml::Value::String(text)) => {
                out.push((vec![Key::Name(key.to_owned())], file_lang, text.clone()))
            }
            Some(toml::Value::Table(by_lang)) => {
                for (code, text) in by_lang {
                    if let (Some(text), Some(lang)) =
                        (text.as_str(), crate::problem::Lang::of_locale(code))
                    {
                        out.push((
                            vec![Key::Name(key.to_owned()), Key::Name(code.clone())],
                            lang,
                            text.to_owned(),
                        ));
                    }
                }
            }
            _ => {}
        }
    }
    out
}

/// Where `needle`, found at byte `at` of the text at `path`, is in the template: the
/// value's place, then the needle's occurrence counted in the file from there.
fn place_in_text(
    template: &str,
    path: &[Key],
    text: &str,
    at: usize,
    needle: &str,
) -> Option<crate::problem::Place> {
    let offset = offset_of(template, path)?;
    let occurrence = text[..at].matches(needle).count();
    let found = template[offset..]
        .match_indices(needle)
        .nth(occurrence)
        .map(|(k, _)| offset + k)?;
    Some(crate::problem::Place::of(template, found))
}

/// The fields `{{ name }}` of a prose text, each with its byte range and name.
fn fields(text: &str) -> Vec<(std::ops::Range<usize>, String)> {
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(open) = text[from..].find("{{").map(|k| from + k) {
        let Some(close) = text[open..].find("}}").map(|k| open + k) else {
            break;
        };
        out.push((open..close + 2, text[open + 2..close].trim().to_owned()));
        from = close + 2;
    }
    out
}

/// The numbers the template gives outright (not drawn): a statement that writes one of
/// them may be stating it.
fn fixed_numbers(value: &toml::Value, out: &mut Vec<Exact>) {
    match value {
        toml::Value::Table(t) if t.contains_key("pick") || t.contains_key("range") => {}
        toml::Value::Table(t) => {
            for (k, v) in t {
                if !PROSE.contains(&k.as_str()) && k != "variants" {
                    fixed_numbers(v, out);
                }
            }
        }
        toml::Value::Array(a) => a.iter().for_each(|v| fixed_numbers(v, out)),
        other => out.extend(value_number(other)),
    }
}

/// Checks the template's prose against its placeholders: every field names one picked
/// number, and no number that the picks change is written out (a variant would state the
/// template's number beside its own): a number written that some pick may take, and that
/// the template gives nowhere outright, is refused. Refusals name the line and column.
fn check_prose(
    table: &toml::Table,
    picked: &[Picked],
    (template, file): (&str, &str),
) -> Result<(), ProblemError> {
    let mut fixed = Vec::new();
    fixed_numbers(&toml::Value::Table(table.clone()), &mut fixed);
    for (path, _, text) in prose_texts(table) {
        let fields = fields(&text);
        for (range, name) in &fields {
            let owners: Vec<&Picked> = picked.iter().filter(|p| p.names().contains(name)).collect();
            let place = || place_in_text(template, &path, &text, range.start, &text[range.clone()]);
            let known = || {
                let mut names: Vec<String> = picked
                    .iter()
                    .filter_map(|p| p.names().into_iter().nth(usize::from(p.name.is_some())))
                    .collect();
                names.dedup();
                names.join(", ")
            };
            match owners.len() {
                1 => {}
                0 => {
                    return Err(ProblemError {
                        limit: false,
                        file: file.to_owned(),
                        place: place(),
                        message: tr!(
                            "{{ {name} }} names no picked number; the template picks {names}",
                            name,
                            names = known()
                        ),
                    });
                }
                _ => {
                    return Err(ProblemError {
                        limit: false,
                        file: file.to_owned(),
                        place: place(),
                        message: tr!(
                            "{{ {name} }} names several picked numbers; give each its own name = \"…\" beside its pick, or write its whole path",
                            name
                        ),
                    });
                }
            }
        }
        // Numbers written out, outside the fields: one the picks change is refused.
        let bytes = text.as_bytes();
        let mut k = 0;
        while k < bytes.len() {
            if !bytes[k].is_ascii_digit() || fields.iter().any(|(r, _)| r.contains(&k)) {
                k += 1;
                continue;
            }
            let start = k;
            while k < bytes.len()
                && (bytes[k].is_ascii_digit()
                    || (matches!(bytes[k], b'.' | b',')
                        && bytes.get(k + 1).is_some_and(u8::is_ascii_digit)))
            {
                k += 1;
            }
            // Part of a word (`R2`, `x1`) or of a field: not a stated number.
            let in_word =
                start > 0 && (bytes[start - 1].is_ascii_alphabetic() || bytes[start - 1] == b'_');
            let written = &text[start..k];
            let Ok(number) = Exact::parse(&written.replace(',', ".")) else {
                continue;
            };
            if in_word || fixed.contains(&number) {
                continue;
            }
            if let Some(p) = picked.iter().find(|p| {
                let values: Vec<Exact> = p.choices.iter().filter_map(value_number).collect();
                values.iter().any(|v| *v != values[0]) && values.contains(&number)
            }) {
                let name = p
                    .names()
                    .into_iter()
                    .nth(usize::from(p.name.is_some()))
                    .unwrap_or_default();
                return Err(ProblemError {
                    limit: false,
                    file: file.to_owned(),
                    place: place_in_text(template, &path, &text, start, written),
                    message: tr!(
                        "the statement writes {written}, a number the picks change ({name}): write {{ {name} }} in its place, so that each variant states its own",
                        written,
                        name
                    ),
                });
            }
        }
    }
    Ok(())
}

/// The drawn table's prose with each field replaced by its variant's value.
fn fill_prose(drawn: &mut toml::Table, picked: &[Picked]) {
    for (path, lang, text) in prose_texts(drawn) {
        let mut out = String::with_capacity(text.len());
        let mut last = 0;
        for (range, name) in fields(&text) {
            out.push_str(&text[last..range.start]);
            match picked.iter().find(|p| p.names().contains(&name)) {
                Some(p) => out.push_str(&value_text(&p.value, lang)),
                None => out.push_str(&text[range.clone()]),
            }
            last = range.end;
        }
        out.push_str(&text[last..]);
        let slot = match path.as_slice() {
            [Key::Name(key)] => drawn.get_mut(key),
            [Key::Name(key), Key::Name(code)] => drawn
                .get_mut(key)
                .and_then(toml::Value::as_table_mut)
                .and_then(|t| t.get_mut(code)),
            _ => None,
        };
        if let Some(slot) = slot {
            *slot = toml::Value::String(out);
        }
    }
}

fn answers(input: &Input) -> Option<Answers> {
    let pair = |x: &Exact| (x.to_plain(), x.to_f64());
    let of = |h: &Hit<Exact>, object, grazing| Answers {
        object,
        t: pair(&h.t),
        point_world: h.point_world.to_array().each_ref().map(pair),
        normal_world: h.normal_world.to_array().each_ref().map(pair),
        grazing,
    };
    match input {
        Input::Problem(problem) => {
            let s = solve_with::<Exact>(problem, Formulas::Textbook).ok()?;
            let i = s.first_hit?;
            Some(of(&s.hits[i], None, grazes(&s, i)))
        }
        Input::Scene(scene) => {
            let s = solve_scene_with::<Exact>(scene, Formulas::Textbook).ok()?;
            let r = s.first_hit?;
            let object = &s.objects[r.object];
            Some(of(
                &object.hits[r.hit],
                Some(r.object + 1),
                grazes(object, r.hit),
            ))
        }
    }
}

/// Draws `count` distinct variants of the template that meet its constraints.
pub fn generate(
    template: &str,
    file: &str,
    count: usize,
    seed: u64,
) -> Result<Vec<Variant>, ProblemError> {
    let mut table: toml::Table = toml::from_str(template).map_err(|e| {
        let place = e
            .span()
            .map(|s| crate::problem::Place::of(template, s.start));
        ProblemError {
            limit: false,
            file: file.to_owned(),
            place,
            message: tr!(
                "{reason}; see `raysteps example`",
                reason = e.message().trim_end()
            ),
        }
    })?;
    let constraints = match table.remove("variants") {
        None => Constraints {
            hit: false,
            t: TForm::Any,
            tangent: true,
        },
        Some(toml::Value::Table(c)) => {
            let hit = c.get("hit").and_then(toml::Value::as_bool).unwrap_or(false);
            let tangent = c
                .get("tangent")
                .and_then(toml::Value::as_bool)
                .unwrap_or(!hit);
            let t = match c.get("t").and_then(toml::Value::as_str) {
                None | Some("any") => TForm::Any,
                Some("rational") => TForm::Rational,
                Some("short") => TForm::Short,
                Some(other) => {
                    return Err(error(
                        file,
                        tr!(
                            "[variants] t = \"{other}\": use \"any\", \"rational\" or \"short\"",
                            other
                        ),
                    ));
                }
            };
            if let Some(k) = c
                .keys()
                .find(|k| !["hit", "t", "tangent"].contains(&k.as_str()))
            {
                return Err(error(
                    file,
                    tr!(
                        "[variants] has an unknown key `{k}`; it takes hit, t and tangent",
                        k
                    ),
                ));
            }
            Constraints { hit, t, tangent }
        }
        Some(_) => {
            return Err(error(
                file,
                tr!("[variants] must be a table: hit = true, t = \"rational\""),
            ));
        }
    };
    // The prose checked once, against one draw's placeholders (every draw has the same).
    let mut picked = Vec::new();
    instantiate(
        &toml::Value::Table(table.clone()),
        &mut SplitMix64::new(seed),
        (template, file),
        &mut Vec::new(),
        &mut picked,
    )?;
    check_prose(&table, &picked, (template, file))?;
    let mut rng = SplitMix64::new(seed);
    let mut variants: Vec<Variant> = Vec::new();
    let tries = count.saturating_mul(200).max(1000);
    for _ in 0..tries {
        if variants.len() == count {
            break;
        }
        let mut picked = Vec::new();
        let toml::Value::Table(mut drawn) = instantiate(
            &toml::Value::Table(table.clone()),
            &mut rng,
            (template, file),
            &mut Vec::new(),
            &mut picked,
        )?
        else {
            unreachable!("a table stays a table")
        };
        fill_prose(&mut drawn, &picked);
        let text = toml::to_string(&drawn).map_err(|e| error(file, e.to_string()))?;
        if variants.iter().any(|v| v.toml == text) {
            continue;
        }
        let input = Input::from_toml(&text, file)?;
        let answers = answers(&input);
        let meets = match &answers {
            None => !constraints.hit && constraints.t == TForm::Any,
            Some(a) if a.grazing && !constraints.tangent => false,
            Some(a) => match constraints.t {
                TForm::Any => true,
                TForm::Rational => Exact::parse(&a.t.0).is_ok_and(|t| t.is_rational()),
                TForm::Short => a.t.0.chars().count() <= 24,
            },
        };
        if meets {
            variants.push(Variant {
                number: variants.len() + 1,
                toml: text,
                input,
                answers,
            });
        }
    }
    if variants.len() < count {
        return Err(error(
            file,
            tr!(
                "only {count} distinct {count?variant meets|variants meet} the constraints; widen the picks and ranges or ask for fewer",
                count = variants.len()
            ),
        ));
    }
    Ok(variants)
}
