//! Checking a student's answers step by step: each given step against the exact solution,
//! and for the first wrong one, which classic mistake it matches.
//!
//! An answers file holds any subset of the steps under the names of the JSON output:
//! `object_to_world`, `world_to_object` (rows), `ray_object = { origin, direction }`, `a`,
//! `b`, `c`, `discriminant` (the sphere's quadratic; each shape names its own quantities),
//! `t` (the first hit), `point_object`, `point_world`, `normal_object`, `normal_world` (of
//! the first hit). A decimal is compared within a
//! relative tolerance; an integer or a string expression ("3 - 2*sqrt(10)/5") exactly.
//!
//! The mistakes are recognised by solving the problem again with each one made on purpose:
//! the normal carried by M(object→world), the direction normalised in object space, the
//! product in the wrong order, rotations of the wrong sign, the direction transformed as a
//! point, degrees taken as radians.

use std::collections::BTreeMap;
use std::ops::Range;

use serde::Serialize;
use toml::Spanned;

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
    Exact(Exact),
    Decimal(f64),
}

/// The verdict on one step.
#[derive(Clone, Debug, Serialize)]
pub struct StepResult {
    pub step: Step,
    pub correct: bool,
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
            let g = match g {
                Given::Exact(x) => x.to_f64(),
                Given::Decimal(d) => *d,
            };
            (g - e).abs() <= tolerance * e.abs().max(1e-12) || (g - e).abs() <= 1e-12
        })
}

fn correct(given: &[Given], expected: &[Exact], tolerance: f64) -> bool {
    given.len() == expected.len()
        && given.iter().zip(expected).all(|(g, e)| match g {
            Given::Exact(x) => x == e,
            Given::Decimal(d) => {
                let e = e.to_f64();
                (d - e).abs() <= tolerance * e.abs() || (*d == 0.0 && e == 0.0)
            }
        })
}

/// Reads an answers file for a problem with these steps; `file` names it in errors.
fn read_answers(
    text: &str,
    file: &str,
    known: &[Step],
) -> Result<Vec<(Step, Vec<Given>)>, ProblemError> {
    let error = |span: Option<Range<usize>>, message: String| ProblemError {
        file: file.to_owned(),
        place: span.map(|s| Place::of(text, s.start)),
        message,
    };
    let table: BTreeMap<String, Spanned<toml::Value>> = toml::from_str(text).map_err(|e| {
        error(
            e.span(),
            format!(
                "{}; an answers file is `step = value` lines",
                e.message().trim_end()
            ),
        )
    })?;
    if table.is_empty() {
        return Err(error(
            None,
            "the answers file gives no step; write lines such as `t = 1.735` or `normal_world = [0.99, 0.14, 0]`".into(),
        ));
    }
    let number = |v: &toml::Value, span: &Range<usize>| -> Result<Given, ProblemError> {
        match v {
            toml::Value::Integer(i) => Ok(Given::Exact(Exact::from(*i))),
            toml::Value::Float(f) if f.is_finite() => Ok(Given::Decimal(*f)),
            toml::Value::String(s) => Exact::parse(s).map(Given::Exact).map_err(|e| {
                error(
                    Some(span.clone()),
                    format!("\"{s}\": {e}; write a number or an expression such as \"sqrt(2)/2\""),
                )
            }),
            _ => Err(error(
                Some(span.clone()),
                "expected a number, or a string holding an exact expression".into(),
            )),
        }
    };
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
            return Err(error(
                Some(span.clone()),
                format!("{what} needs {n} numbers, found {}", items.len()),
            ));
        }
        items.into_iter().map(|x| number(x, span)).collect()
    };
    let mut out = Vec::new();
    for (key, value) in &table {
        let span = value.span();
        let Some(step) = known.iter().copied().find(|s| s.name() == key) else {
            let names: Vec<&str> = known.iter().map(|s| s.name()).collect();
            return Err(error(
                Some(span),
                format!("unknown step `{key}`; the steps are {}", names.join(", ")),
            ));
        };
        let v = value.get_ref();
        let given = match step {
            Step::ObjectToWorld | Step::WorldToObject => {
                list(v, &span, step.size(), "a 4×4 matrix (4 rows of 4)")?
            }
            Step::RayObject => {
                let toml::Value::Table(t) = v else {
                    return Err(error(
                        Some(span),
                        "ray_object is { origin = [x, y, z], direction = [x, y, z] }".into(),
                    ));
                };
                let mut g = Vec::new();
                for part in ["origin", "direction"] {
                    let p = t.get(part).ok_or_else(|| {
                        error(Some(span.clone()), format!("ray_object needs `{part}`"))
                    })?;
                    g.extend(list(p, &span, 3, part)?);
                }
                g
            }
            Step::Work(..) | Step::T => vec![number(v, &span)?],
            _ => list(v, &span, step.size(), key)?,
        };
        out.push((step, given));
    }
    out.sort_by_key(|(s, _)| *s);
    Ok(out)
}

/// Checks the answers against the problem's exact solution.
pub fn check(
    problem: &Problem,
    answers_text: &str,
    answers_file: &str,
    tolerance: f64,
) -> Result<Report, ProblemError> {
    crate::exact::within_limits(|| {
        check_within_limits(problem, answers_text, answers_file, tolerance)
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
) -> Result<Report, ProblemError> {
    let answers = read_answers(answers_text, answers_file, &steps(&problem.shape))?;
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
        let ok = !want.is_empty() && correct(&given, &want, tolerance);
        let diagnosis = if ok || diagnosed {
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
            expected: want.iter().map(Exact::to_plain).collect(),
            diagnosis,
        });
    }
    Ok(Report { steps })
}

impl Report {
    /// The report as the terminal shows it, in the language of `t` (`lang` sets the
    /// decimal mark); `answers_file` names the answers.
    pub fn to_text(&self, t: &crate::document::Strings, lang: Lang, answers_file: &str) -> String {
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
                    let decimal = x.to_decimal(6).format(false, mark);
                    if x.is_rational() && x.to_unicode() == decimal {
                        decimal
                    } else {
                        format!("{x:#} ≈ {decimal}")
                    }
                })
                .collect();
            let _ = writeln!(
                out,
                "  {}{} {} {}",
                step.step,
                say("colon"),
                say("check_wrong"),
                expected.join(" ; ")
            );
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
