//! A class's worth of exercises: seeded variants of a template problem, each solved, kept
//! only when it meets the teacher's constraints, and written as problem files, an exercise
//! sheet, an answer key, a Moodle quiz and self-check pages (written by `sheet`, `moodle`
//! and `exercise`).
//!
//! A template is a problem file (one object and a ray, or a scene) in which any number may be `{ pick = [1, 2, "sqrt(2)"] }`
//! (one of the values) or `{ range = [lo, hi] }` with an optional `step` (an integer from
//! lo to hi). An optional `[variants]` table sets the constraints: `hit = true` (the ray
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
    Any,
    Rational,
    Short,
}

/// The teacher's constraints.
#[derive(Clone, Copy, Debug)]
pub struct Constraints {
    pub hit: bool,
    pub t: TForm,
    /// `tangent = true`: a grazing first hit is allowed; by default a class's `hit = true`
    /// asks for proper crossings (a tangent variant is a different exercise).
    pub tangent: bool,
}

/// One variant: its problem file, what it holds (one object, or a scene), and its answers.
#[derive(Clone, Debug, Serialize)]
pub struct Variant {
    pub number: usize,
    pub toml: String,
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

    /// The variant's title, in `lang`.
    pub fn title(&self, lang: crate::problem::Lang) -> Option<String> {
        self.input
            .title()
            .map(|t| t.in_lang_or_any(lang).to_owned())
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Answers {
    /// In a scene, the visible object's number (from 1).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub object: Option<usize>,
    pub t: (String, f64),
    pub point_world: [(String, f64); 3],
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
    Some(crate::problem::Place::of(text, span.start))
}

/// The error of the placeholder at `path`, placed in the template's text.
fn error_at(template: &str, file: &str, path: &[Key], message: String) -> ProblemError {
    ProblemError {
        file: file.to_owned(),
        place: place_of(template, path),
        message,
    }
}

/// Replaces every placeholder below `value` (at `path` in `template`) by a drawn value.
fn instantiate(
    value: &toml::Value,
    rng: &mut SplitMix64,
    (template, file): (&str, &str),
    path: &mut Vec<Key>,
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
            if choices.is_empty() || t.len() != 1 {
                return Err(error(
                    path,
                    tr!("`pick` needs a non-empty list and nothing beside it"),
                ));
            }
            Ok(choices[rng.below(choices.len() as u64) as usize].clone())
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
            if hi < lo || t.keys().any(|k| k != "range" && k != "step") {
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
            Ok(toml::Value::Integer(
                lo + step * rng.below(count as u64) as i64,
            ))
        }
        toml::Value::Table(t) => {
            let mut out = toml::Table::new();
            for (k, v) in t {
                path.push(Key::Name(k.clone()));
                out.insert(k.clone(), instantiate(v, rng, (template, file), path)?);
                path.pop();
            }
            Ok(toml::Value::Table(out))
        }
        toml::Value::Array(a) => {
            let mut out = Vec::with_capacity(a.len());
            for (k, v) in a.iter().enumerate() {
                path.push(Key::Item(k));
                out.push(instantiate(v, rng, (template, file), path)?);
                path.pop();
            }
            Ok(toml::Value::Array(out))
        }
        other => Ok(other.clone()),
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
    let mut rng = SplitMix64::new(seed);
    let mut variants: Vec<Variant> = Vec::new();
    let tries = count.saturating_mul(200).max(1000);
    for _ in 0..tries {
        if variants.len() == count {
            break;
        }
        let toml::Value::Table(drawn) = instantiate(
            &toml::Value::Table(table.clone()),
            &mut rng,
            (template, file),
            &mut Vec::new(),
        )?
        else {
            unreachable!("a table stays a table")
        };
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
                "only {count} distinct variants meet the constraints; widen the picks and ranges or ask for fewer",
                count = variants.len()
            ),
        ));
    }
    Ok(variants)
}
