//! Checking a student's answers step by step: each given step against the exact solution,
//! and for the first wrong one, which classic mistake it matches.
//!
//! An answers file holds any subset of the steps under the names of the JSON output:
//! `object_to_world`, `world_to_object` (rows), `ray_object = { origin, direction }`, `a`,
//! `b`, `c`, `discriminant` (the sphere's quadratic; each shape names its own quantities),
//! `t` (the first hit), `point_object`, `point_world`, `normal_object`, `normal_world` (of
//! the first hit). A decimal (with "." or ",", quoted or not) is right within a relative
//! tolerance or when it is the exact value correctly rounded to the figures written (at
//! least [`SIG_FIGS`]; fewer is "rounded too far"); an integer or an expression
//! ("3 − 2√10/5") is compared exactly; "none" answers a miss. Each value gets its
//! [`Verdict`]; an unreadable value does not stop the others being judged.
//!
//! The mistakes are recognised by solving the problem again with each one made on purpose:
//! the normal carried by M(object→world), the direction normalised in object space, the
//! product in the wrong order, rotations of the wrong sign, the direction transformed as a
//! point, degrees taken as radians.

use std::collections::BTreeMap;
use std::ops::Range;

use serde::Serialize;
use toml::Spanned;

use crate::document::Strings;
use crate::exact::Exact;
use crate::geometry::linalg::{Mat4, Vec3};
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::{AnyShape, Ray, Work};
use crate::geometry::transform::Elementary;
use crate::problem::{Lang, Place, Problem, ProblemError};
use crate::solve::{Formulas, Solution, solve_with};

/// A step of the correction a student may give, in the correction's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Step {
    ObjectToWorld,
    WorldToObject,
    RayObject,
    /// A quantity of the shape's intersection test: its rank and name (`a`, `discriminant`).
    Work(usize, &'static str),
    T,
    PointObject,
    PointWorld,
    NormalObject,
    NormalWorld,
}

impl Step {
    /// The step's name in answers files and in the JSON output.
    pub fn name(self) -> &'static str {
        match self {
            Step::ObjectToWorld => "object_to_world",
            Step::WorldToObject => "world_to_object",
            Step::RayObject => "ray_object",
            Step::Work(_, name) => name,
            Step::T => "t",
            Step::PointObject => "point_object",
            Step::PointWorld => "point_world",
            Step::NormalObject => "normal_object",
            Step::NormalWorld => "normal_world",
        }
    }

    /// How many numbers the step has.
    fn size(self) -> usize {
        match self {
            Step::ObjectToWorld | Step::WorldToObject => 16,
            Step::RayObject => 6,
            Step::Work(..) | Step::T => 1,
            Step::PointObject | Step::PointWorld | Step::NormalObject | Step::NormalWorld => 3,
        }
    }
}

impl Serialize for Step {
    fn serialize<Z: serde::Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        s.serialize_str(self.name())
    }
}

impl std::fmt::Display for Step {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The steps of a problem with this shape, in the order of the correction.
pub fn steps(shape: &AnyShape) -> Vec<Step> {
    let mut out = vec![Step::ObjectToWorld, Step::WorldToObject, Step::RayObject];
    out.extend(
        shape
            .quantity_names()
            .iter()
            .enumerate()
            .map(|(k, name)| Step::Work(k, name)),
    );
    out.extend([
        Step::T,
        Step::PointObject,
        Step::PointWorld,
        Step::NormalObject,
        Step::NormalWorld,
    ]);
    out
}

/// The classic mistakes, in the order they are tried.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mistake {
    NormalNotInverseTranspose,
    DirectionNormalised,
    WrongOrder,
    RotationSign,
    DirectionAsPoint,
    DegreesAsRadians,
}

impl Mistake {
    pub const ALL: [Mistake; 6] = [
        Mistake::NormalNotInverseTranspose,
        Mistake::DirectionNormalised,
        Mistake::WrongOrder,
        Mistake::RotationSign,
        Mistake::DirectionAsPoint,
        Mistake::DegreesAsRadians,
    ];

    /// The key of the mistake's explanation in the language catalogue.
    pub fn key(self) -> &'static str {
        match self {
            Mistake::NormalNotInverseTranspose => "mistake_normal_not_inverse_transpose",
            Mistake::DirectionNormalised => "mistake_direction_normalised",
            Mistake::WrongOrder => "mistake_wrong_order",
            Mistake::RotationSign => "mistake_rotation_sign",
            Mistake::DirectionAsPoint => "mistake_direction_as_point",
            Mistake::DegreesAsRadians => "mistake_degrees_as_radians",
        }
    }
}

impl Serialize for Mistake {
    fn serialize<Z: serde::Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        s.serialize_str(self.key())
    }
}

/// One number as the student gave it.
#[derive(Clone, Debug)]
enum Given {
    /// An integer or an exact expression ("3 - 2√10/5").
    Exact(Exact),
    /// A decimal, its exact value and how many significant figures it was written with.
    Decimal { value: Exact, figures: usize },
    /// "none", "aucune": no intersection.
    NoHit,
    /// Something that reads as no number; the text as written.
    Unreadable(String),
}

impl Given {
    fn to_f64(&self) -> Option<f64> {
        match self {
            Given::Exact(x) | Given::Decimal { value: x, .. } => Some(x.to_f64()),
            Given::NoHit | Given::Unreadable(_) => None,
        }
    }
}

/// The judgement of one value, from best to worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Exactly right, within the tolerance, or correctly rounded to enough figures.
    Right,
    /// Correctly rounded, but to fewer significant figures than asked.
    Rounded,
    Wrong,
    /// Not a number raysteps can read.
    Unreadable,
}

/// How many significant figures a decimal literal is written with (`0.990` has 3).
fn figures(literal: &str) -> usize {
    let mantissa = literal
        .trim_start_matches(['+', '-'])
        .split(['e', 'E'])
        .next()
        .unwrap_or("");
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let significant = digits.trim_start_matches('0');
    significant.len().max(1)
}

/// A decimal as students write it: `1.735`, `1,735`, `-2.5e-3`; its text with a point.
fn as_decimal(text: &str) -> Option<String> {
    let text = text.trim().replace('−', "-").replace(',', ".");
    let (mantissa, exponent) = match text.split_once(['e', 'E']) {
        Some((m, e)) => (m, Some(e)),
        None => (text.as_str(), None),
    };
    let body = mantissa.strip_prefix(['+', '-']).unwrap_or(mantissa);
    let (int, frac) = body.split_once('.').unwrap_or((body, ""));
    let digits_ok = |s: &str| s.chars().all(|c| c.is_ascii_digit());
    let exponent_ok = exponent.is_none_or(|e| {
        let e = e.strip_prefix(['+', '-']).unwrap_or(e);
        !e.is_empty() && digits_ok(e)
    });
    (!(int.is_empty() && frac.is_empty()) && digits_ok(int) && digits_ok(frac) && exponent_ok)
        .then_some(text)
}

/// An expression as students type it, in raysteps' syntax: `√10` → `sqrt(10)`, `−` → `-`,
/// `×` and `·` → `*`.
fn as_expression(text: &str) -> String {
    let mut out = String::new();
    let mut chars = text.trim().chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '−' => out.push('-'),
            '×' | '·' => out.push('*'),
            '√' => {
                // 7√2 is 7·√2.
                if out.ends_with(|p: char| p.is_ascii_digit() || p == ')') {
                    out.push('*');
                }
                out.push_str("sqrt");
                if chars.peek() != Some(&'(') {
                    out.push('(');
                    while let Some(d) = chars
                        .peek()
                        .copied()
                        .filter(|d| d.is_ascii_alphanumeric() || *d == '.')
                    {
                        out.push(d);
                        chars.next();
                    }
                    out.push(')');
                }
            }
            other => out.push(other),
        }
    }
    out
}

/// A given value from its TOML value and, for a float, the literal as written.
fn given_of(value: &toml::Value, literal: Option<&str>) -> Given {
    match value {
        toml::Value::Integer(i) => Given::Exact(Exact::from(*i)),
        toml::Value::Float(f) if f.is_finite() => {
            let text = literal.map_or_else(|| f.to_string(), |l| l.replace('_', ""));
            match Exact::parse(&text) {
                Ok(value) => Given::Decimal {
                    figures: figures(&text),
                    value,
                },
                Err(_) => Given::Unreadable(text),
            }
        }
        toml::Value::String(s) => {
            let lower = s.trim().to_lowercase();
            if ["none", "aucune", "aucun", "no", "non"].contains(&lower.as_str()) {
                return Given::NoHit;
            }
            if let Some((decimal, value)) =
                as_decimal(s).and_then(|d| Exact::parse(&d).ok().map(|v| (d, v)))
            {
                return Given::Decimal {
                    figures: figures(&decimal),
                    value,
                };
            }
            match Exact::parse(&as_expression(s)) {
                Ok(x) => Given::Exact(x),
                Err(_) => Given::Unreadable(s.clone()),
            }
        }
        other => Given::Unreadable(other.to_string()),
    }
}

/// The literals of a TOML array or value, in order: numbers and strings, not the
/// brackets, commas and spaces around them.
fn literals(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut chars = text.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        match c {
            '[' | ']' | ',' | ' ' | '\t' | '\n' | '\r' => {}
            '"' | '\'' => {
                let mut end = i + 1;
                while let Some((j, d)) = chars.next() {
                    end = j;
                    if d == '\\' {
                        chars.next();
                    } else if d == c {
                        break;
                    }
                }
                out.push(text[i..=end.min(text.len() - 1)].to_owned());
            }
            _ => {
                let mut end = i + c.len_utf8();
                while let Some(&(j, d)) = chars.peek() {
                    if matches!(d, '[' | ']' | ',' | ' ' | '\t' | '\n' | '\r') {
                        break;
                    }
                    end = j + d.len_utf8();
                    chars.next();
                }
                out.push(text[i..end].to_owned());
            }
        }
    }
    out
}

/// A correct rounding is right from this many significant figures; with fewer it is
/// "rounded too far".
pub const SIG_FIGS: usize = 3;

/// The verdict on one value against the exact one.
fn judge(given: &Given, expected: &Exact, tolerance: f64, sig_figs: usize) -> Verdict {
    match given {
        Given::Exact(x) if x == expected => Verdict::Right,
        Given::Exact(_) | Given::NoHit => Verdict::Wrong,
        Given::Unreadable(_) => Verdict::Unreadable,
        Given::Decimal { value, figures } => {
            let (d, e) = (value.to_f64(), expected.to_f64());
            if (d - e).abs() <= tolerance * e.abs() || (d == 0.0 && e == 0.0) {
                return Verdict::Right;
            }
            // The exact value correctly rounded to the figures written.
            let rounded = Exact::parse(&expected.to_decimal(*figures).format(true, '.'));
            match rounded {
                Ok(r) if r == *value && *figures >= sig_figs => Verdict::Right,
                Ok(r) if r == *value => Verdict::Rounded,
                _ => Verdict::Wrong,
            }
        }
    }
}

/// The verdict on one step.
#[derive(Clone, Debug, Serialize)]
pub struct StepResult {
    pub step: Step,
    pub correct: bool,
    /// The step's verdict: its worst value's.
    pub verdict: Verdict,
    /// Each value's verdict (x, y, z; a matrix row by row).
    pub values: Vec<Verdict>,
    /// The values that could not be read, as written.
    pub unreadable: Vec<String>,
    /// The expected value, as plain exact text per component.
    pub expected: Vec<String>,
    /// The mistake the first wrong step matches, if any.
    pub diagnosis: Option<Mistake>,
}

/// Every given step, in order.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub steps: Vec<StepResult>,
}

impl Report {
    pub fn all_correct(&self) -> bool {
        self.steps.iter().all(|s| s.correct)
    }
}

fn flat_vec<S: Scalar>(v: &Vec3<S>) -> Vec<f64> {
    v.to_array().iter().map(Scalar::to_f64).collect()
}

/// Each step's values, flattened and converted by `f` — absent where the solution has no
/// such step (a miss has no t).
fn steps_of<S: Scalar, T>(s: &Solution<S>, f: impl Fn(&S) -> T) -> BTreeMap<Step, Vec<T>> {
    let v = |x: &Vec3<S>| x.to_array().iter().map(&f).collect::<Vec<T>>();
    let m = |x: &Mat4<S>| {
        x.rows
            .iter()
            .flat_map(|r| r.iter().map(&f))
            .collect::<Vec<T>>()
    };
    let mut out = BTreeMap::new();
    out.insert(Step::ObjectToWorld, m(&s.object_to_world));
    out.insert(Step::WorldToObject, m(&s.world_to_object));
    let mut ray = v(&s.ray_object.origin);
    ray.extend(v(&s.ray_object.direction));
    out.insert(Step::RayObject, ray);
    insert_work(&mut out, &s.work, &f);
    if let Some(i) = s.first_hit {
        let h = &s.hits[i];
        out.insert(Step::T, vec![f(&h.t)]);
        out.insert(Step::PointObject, v(&h.point_object));
        out.insert(Step::PointWorld, v(&h.point_world));
        out.insert(Step::NormalObject, v(&h.normal_object));
        out.insert(Step::NormalWorld, v(&h.normal_world));
    }
    out
}

/// The quantities of the shape's test, one step each.
fn insert_work<S: Scalar, T>(
    out: &mut BTreeMap<Step, Vec<T>>,
    work: &impl Work<S>,
    f: impl Fn(&S) -> T,
) {
    for (k, (name, x)) in work.quantities().into_iter().enumerate() {
        out.insert(Step::Work(k, name), vec![f(x)]);
    }
}

fn steps_f64<S: Scalar>(s: &Solution<S>) -> BTreeMap<Step, Vec<f64>> {
    steps_of(s, Scalar::to_f64)
}

/// The problem with one mistake made on purpose, solved (in f64 where the mistake leaves
/// exact forms, as degrees read as radians do).
fn mistaken(
    problem: &Problem,
    exact: &Solution<Exact>,
    mistake: Mistake,
) -> Option<BTreeMap<Step, Vec<f64>>> {
    let resolve = |p: &Problem| {
        solve_with::<f64>(p, Formulas::Textbook)
            .ok()
            .map(|s| steps_f64(&s))
    };
    let with_transform = |f: &dyn Fn(&Elementary) -> Elementary, reverse: bool| {
        let mut p = problem.clone();
        p.transform = p.transform.iter().map(f).collect();
        if reverse {
            p.transform.reverse();
        }
        p
    };
    match mistake {
        Mistake::NormalNotInverseTranspose => {
            let mut steps = steps_f64(exact);
            let i = exact.first_hit?;
            steps.insert(Step::NormalWorld, flat_vec(&exact.hits[i].normal_slides));
            Some(steps)
        }
        Mistake::DirectionNormalised => {
            // With u = v/|v| in object space, the same point is reached at t·|v|.
            let mut steps = steps_f64(exact);
            let len = exact
                .ray_object
                .direction
                .to_array()
                .iter()
                .map(|c| c.to_f64().powi(2))
                .sum::<f64>()
                .sqrt();
            let i = exact.first_hit?;
            steps.insert(Step::T, vec![exact.hits[i].t.to_f64() * len]);
            let mut ray = flat_vec(&exact.ray_object.origin);
            ray.extend(
                flat_vec(&exact.ray_object.direction)
                    .iter()
                    .map(|c| c / len),
            );
            steps.insert(Step::RayObject, ray);
            // The shape's test again, on the normalised ray.
            let (o, u) = (
                exact.ray_object.origin.to_array().map(|c| c.to_f64()),
                exact
                    .ray_object
                    .direction
                    .to_array()
                    .map(|c| c.to_f64() / len),
            );
            let ray = Ray {
                origin: Vec3::new(o[0], o[1], o[2]),
                direction: Vec3::new(u[0], u[1], u[2]),
            };
            let shape = problem.shape.in_precision::<f64>();
            let found = shape.intersect(&ray, Formulas::Textbook).ok()?;
            insert_work(&mut steps, &found.work, |x| *x);
            Some(steps)
        }
        Mistake::WrongOrder => resolve(&with_transform(&|e| e.clone(), true)),
        Mistake::RotationSign => resolve(&with_transform(
            &|e| match e {
                Elementary::RotateX(a) => Elementary::RotateX(-a),
                Elementary::RotateY(a) => Elementary::RotateY(-a),
                Elementary::RotateZ(a) => Elementary::RotateZ(-a),
                other => other.clone(),
            },
            false,
        )),
        Mistake::DegreesAsRadians => {
            let as_radians = |a: &Exact| {
                let degrees = a.to_f64().to_degrees();
                Exact::from_f64(degrees).unwrap_or_default()
            };
            resolve(&with_transform(
                &|e| match e {
                    Elementary::RotateX(a) => Elementary::RotateX(as_radians(a)),
                    Elementary::RotateY(a) => Elementary::RotateY(as_radians(a)),
                    Elementary::RotateZ(a) => Elementary::RotateZ(as_radians(a)),
                    other => other.clone(),
                },
                false,
            ))
        }
        Mistake::DirectionAsPoint => {
            // v(object) = M⁻¹·v with the translation applied, then the same intersection.
            let mut steps = steps_f64(exact);
            let origin = exact.ray_object.origin.to_array().map(|c| c.to_f64());
            let direction = exact
                .ray_object
                .direction_image
                .to_array()
                .map(|c| c.to_f64());
            let ray = Ray {
                origin: Vec3::new(origin[0], origin[1], origin[2]),
                direction: Vec3::new(direction[0], direction[1], direction[2]),
            };
            let mut flat = origin.to_vec();
            flat.extend(direction);
            steps.insert(Step::RayObject, flat);
            let shape = problem.shape.in_precision::<f64>();
            let found = shape.intersect(&ray, Formulas::Textbook).ok()?;
            insert_work(&mut steps, &found.work, |x| *x);
            match found.hits.iter().find(|h| h.t > 0.0) {
                Some(h) => steps.insert(Step::T, vec![h.t]),
                None => steps.remove(&Step::T),
            };
            Some(steps)
        }
    }
}

fn matches_given(given: &[Given], expected: &[f64], tolerance: f64) -> bool {
    given.len() == expected.len()
        && given.iter().zip(expected).all(|(g, e)| {
            g.to_f64().is_some_and(|g| {
                (g - e).abs() <= tolerance * e.abs().max(1e-12) || (g - e).abs() <= 1e-12
            })
        })
}

/// Reads an answers file for a problem with these steps; `file` names it in errors,
/// written in the language of `t` (a catalogue's `check_error_*` sentences, whose capital
/// words are replaced).
fn read_answers(
    text: &str,
    file: &str,
    known: &[Step],
    t: &Strings,
) -> Result<Vec<(Step, Vec<Given>)>, ProblemError> {
    let error = |span: Option<Range<usize>>, message: String| ProblemError {
        file: file.to_owned(),
        place: span.map(|s| Place::of(text, s.start)),
        message,
    };
    let say = |key: &str, fill: &[(&str, &str)]| {
        let mut sentence = t.get(key).cloned().unwrap_or_else(|| key.to_owned());
        for (name, value) in fill {
            sentence = sentence.replace(name, value);
        }
        sentence
    };
    let table: BTreeMap<String, Spanned<toml::Value>> =
        toml::from_str(text).map_err(|e| error(e.span(), say("check_error_syntax", &[])))?;
    if table.is_empty() {
        return Err(error(None, say("check_error_empty", &[])));
    }
    let list = |v: &toml::Value,
                span: &Range<usize>,
                n: usize,
                what: &str|
     -> Result<Vec<Given>, ProblemError> {
        let items: Vec<&toml::Value> = match v {
            toml::Value::Array(a) => a
                .iter()
                .flat_map(|x| match x {
                    toml::Value::Array(row) => row.iter().collect::<Vec<_>>(),
                    other => vec![other],
                })
                .collect(),
            _ => Vec::new(),
        };
        if items.len() != n {
            let (n, found) = (n.to_string(), items.len().to_string());
            return Err(error(
                Some(span.clone()),
                say(
                    "check_error_count",
                    &[("WHAT", what), ("COUNT", &n), ("FOUND", &found)],
                ),
            ));
        }
        let written = literals(&text[span.clone()]);
        let written = (written.len() == n).then_some(written);
        Ok(items
            .into_iter()
            .enumerate()
            .map(|(k, x)| given_of(x, written.as_ref().map(|w| w[k].as_str())))
            .collect())
    };
    let mut out = Vec::new();
    for (key, value) in &table {
        let span = value.span();
        let Some(step) = known.iter().copied().find(|s| s.name() == key) else {
            let names: Vec<&str> = known.iter().map(|s| s.name()).collect();
            return Err(error(
                Some(span),
                say(
                    "check_error_step",
                    &[("KEY", key), ("STEPS", &names.join(", "))],
                ),
            ));
        };
        let v = value.get_ref();
        let given = match step {
            Step::ObjectToWorld | Step::WorldToObject => list(v, &span, step.size(), key)?,
            Step::RayObject => {
                let ray_error = || error(Some(span.clone()), say("check_error_ray_object", &[]));
                let toml::Value::Table(table) = v else {
                    return Err(ray_error());
                };
                let mut g = Vec::new();
                for part in ["origin", "direction"] {
                    let items = match table.get(part) {
                        Some(toml::Value::Array(a)) if a.len() == 3 => a.clone(),
                        _ => return Err(ray_error()),
                    };
                    g.extend(items.iter().map(|x| given_of(x, None)));
                }
                g
            }
            Step::Work(..) | Step::T => vec![given_of(v, Some(&text[span.clone()]))],
            _ => list(v, &span, step.size(), key)?,
        };
        out.push((step, given));
    }
    out.sort_by_key(|(s, _)| *s);
    Ok(out)
}

/// Checks the answers against the problem's exact solution; errors in English.
pub fn check(
    problem: &Problem,
    answers_text: &str,
    answers_file: &str,
    tolerance: f64,
) -> Result<Report, ProblemError> {
    check_in(problem, answers_text, answers_file, tolerance, Lang::En)
}

/// Checks the answers, the errors in an answers file written in `lang`.
pub fn check_in(
    problem: &Problem,
    answers_text: &str,
    answers_file: &str,
    tolerance: f64,
    lang: Lang,
) -> Result<Report, ProblemError> {
    let t = crate::document::strings(lang, None).map_err(|e| ProblemError {
        file: answers_file.to_owned(),
        place: None,
        message: e.to_string(),
    })?;
    crate::exact::within_limits(|| {
        check_within_limits(problem, answers_text, answers_file, tolerance, &t)
    })
    .unwrap_or_else(|e| {
        Err(ProblemError {
            file: answers_file.to_owned(),
            place: None,
            message: format!("{e}; write the answers with fewer square roots, or as decimals"),
        })
    })
}

fn check_within_limits(
    problem: &Problem,
    answers_text: &str,
    answers_file: &str,
    tolerance: f64,
    t: &Strings,
) -> Result<Report, ProblemError> {
    let answers = read_answers(answers_text, answers_file, &steps(&problem.shape), t)?;
    let exact = solve_with::<Exact>(problem, Formulas::Textbook).map_err(|e| ProblemError {
        file: answers_file.to_owned(),
        place: None,
        message: format!("the problem has no exact solution to check against ({e})"),
    })?;
    let expected = steps_of(&exact, Exact::clone);
    let mut steps = Vec::new();
    let mut diagnosed = false;
    for (step, given) in answers {
        let want = expected.get(&step).cloned().unwrap_or_default();
        let values: Vec<Verdict> = if want.is_empty() {
            // No such value (a miss has no t): "none" is the right answer.
            given
                .iter()
                .map(|g| match g {
                    Given::NoHit => Verdict::Right,
                    Given::Unreadable(_) => Verdict::Unreadable,
                    _ => Verdict::Wrong,
                })
                .collect()
        } else if given.len() == want.len() {
            given
                .iter()
                .zip(&want)
                .map(|(g, e)| judge(g, e, tolerance, SIG_FIGS))
                .collect()
        } else {
            // "none" for a step that has a value.
            vec![Verdict::Wrong; want.len()]
        };
        let verdict = values.iter().copied().max().unwrap_or(Verdict::Wrong);
        let ok = verdict == Verdict::Right;
        let diagnosis = if verdict != Verdict::Wrong || diagnosed {
            None
        } else {
            diagnosed = true;
            Mistake::ALL.into_iter().find(|m| {
                mistaken(problem, &exact, *m).is_some_and(|alt| {
                    alt.get(&step)
                        .is_some_and(|v| matches_given(&given, v, tolerance.max(1e-9)))
                })
            })
        };
        steps.push(StepResult {
            step,
            correct: ok,
            verdict,
            unreadable: given
                .iter()
                .filter_map(|g| match g {
                    Given::Unreadable(text) => Some(text.clone()),
                    _ => None,
                })
                .collect(),
            values,
            expected: want.iter().map(Exact::to_plain).collect(),
            diagnosis,
        });
    }
    Ok(Report { steps })
}

/// The name of a step's k-th value: x, y, z for a vector; origin x … direction z for the
/// object-space ray; (row, column) for a matrix, from 1.
fn component_name(step: Step, k: usize) -> String {
    const XYZ: [&str; 3] = ["x", "y", "z"];
    match step.size() {
        16 => format!("({}, {})", k / 4 + 1, k % 4 + 1),
        6 => format!("{} {}", if k < 3 { "r0o" } else { "vo" }, XYZ[k % 3]),
        3 => XYZ[k].to_owned(),
        _ => String::new(),
    }
}

impl Report {
    /// The report as the terminal shows it, in the language of `t` (`lang` sets the
    /// decimal mark); `answers_file` names the answers.
    pub fn to_text(&self, t: &Strings, lang: Lang, answers_file: &str) -> String {
        use std::fmt::Write as _;
        let say = |k: &str| t.get(k).cloned().unwrap_or_else(|| k.to_owned());
        let mark = if lang == Lang::Fr { ',' } else { '.' };
        let mut out = String::new();
        let _ = writeln!(out, "{} — {answers_file}", say("check_title"));
        for step in &self.steps {
            if step.correct {
                let _ = writeln!(
                    out,
                    "  {}{} {}",
                    step.step,
                    say("colon"),
                    say("check_correct")
                );
                continue;
            }
            let expected: Vec<String> = step
                .expected
                .iter()
                .map(|e| {
                    let x = Exact::parse(e).expect("printed exact text reads back");
                    let decimal = x.to_decimal(6).format(false, mark).replace('-', "−");
                    if x.is_rational() && x.to_unicode() == decimal {
                        decimal
                    } else {
                        format!("{x:#} ≈ {decimal}")
                    }
                })
                .collect();
            let (name, colon) = (step.step, say("colon"));
            let line = match step.verdict {
                Verdict::Unreadable => format!(
                    "{} « {} »{colon} {}",
                    say("check_unreadable"),
                    step.unreadable.join(" », « "),
                    say("check_unreadable_help")
                ),
                Verdict::Rounded => format!(
                    "{} {}",
                    say("check_rounded").replace("N", &SIG_FIGS.to_string()),
                    expected.join(" ; ")
                ),
                _ if expected.is_empty() => say("check_no_hit_expected"),
                _ => {
                    let mut text = format!("{} {}", say("check_wrong"), expected.join(" ; "));
                    let wrong: Vec<String> = step
                        .values
                        .iter()
                        .enumerate()
                        .filter(|(_, v)| **v != Verdict::Right)
                        .map(|(k, _)| component_name(step.step, k))
                        .collect();
                    if step.values.len() > 1 && wrong.len() < step.values.len() {
                        text = format!(
                            "{text} ({}{colon} {})",
                            say("check_wrong_components"),
                            wrong.join(", ")
                        );
                    }
                    text
                }
            };
            let _ = writeln!(out, "  {name}{colon} {line}");
            if let Some(d) = step.diagnosis {
                let _ = writeln!(
                    out,
                    "    {}{} {}",
                    say("check_likely"),
                    say("colon"),
                    say(d.key())
                );
            }
        }
        let verdict = if self.all_correct() {
            "check_all_correct"
        } else {
            "check_some_wrong"
        };
        let _ = writeln!(out, "{}", say(verdict));
        out
    }
}
