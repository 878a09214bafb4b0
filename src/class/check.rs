//! Checking a student's answers step by step: each given step against the exact solution,
//! and for the first wrong one, which classic mistake it matches.
//!
//! An answers file holds any subset of the steps under the names of the JSON output:
//! `object_to_world`, `world_to_object` (rows), `ray_object = { origin, direction }`, `a`,
//! `b`, `c`, `discriminant`, `t` (the first hit), `point_object`, `point_world`,
//! `normal_object`, `normal_world` (of the first hit). A decimal is compared within a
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
use crate::geometry::shape::{Quadratic, Sphere};
use crate::geometry::transform::Elementary;
use crate::problem::{Place, Problem, ProblemError, Shape};
use crate::solve::{Formulas, Intersection, Solution, solve_with};

/// The steps, in the order of the correction.
pub const STEPS: &[&str] = &[
    "object_to_world",
    "world_to_object",
    "ray_object",
    "a",
    "b",
    "c",
    "discriminant",
    "t",
    "point_object",
    "point_world",
    "normal_object",
    "normal_world",
];

/// The classic mistakes, by catalogue key.
pub const MISTAKES: &[&str] = &[
    "mistake_normal_not_inverse_transpose",
    "mistake_direction_normalised",
    "mistake_wrong_order",
    "mistake_rotation_sign",
    "mistake_direction_as_point",
    "mistake_degrees_as_radians",
];

/// One number as the student gave it.
#[derive(Clone, Debug)]
enum Given {
    Exact(Exact),
    Decimal(f64),
}

/// The verdict on one step.
#[derive(Clone, Debug, Serialize)]
pub struct StepResult {
    pub step: String,
    pub correct: bool,
    /// The expected value, as plain exact text per component.
    pub expected: Vec<String>,
    /// The catalogue key of the mistake the first wrong step matches, if any.
    pub diagnosis: Option<String>,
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
/// such step (a plane has no quadratic, a miss no t).
fn steps_of<S: Scalar, T>(s: &Solution<S>, f: impl Fn(&S) -> T) -> BTreeMap<&'static str, Vec<T>> {
    let v = |x: &Vec3<S>| x.to_array().iter().map(&f).collect::<Vec<T>>();
    let m = |x: &Mat4<S>| {
        x.rows
            .iter()
            .flat_map(|r| r.iter().map(&f))
            .collect::<Vec<T>>()
    };
    let mut out = BTreeMap::new();
    out.insert("object_to_world", m(&s.object_to_world));
    out.insert("world_to_object", m(&s.world_to_object));
    let mut ray = v(&s.ray_object.origin);
    ray.extend(v(&s.ray_object.direction));
    out.insert("ray_object", ray);
    if let Intersection::Sphere(q) = &s.intersection {
        for (k, x) in [
            ("a", &q.a),
            ("b", &q.b),
            ("c", &q.c),
            ("discriminant", &q.discriminant),
        ] {
            out.insert(k, vec![f(x)]);
        }
    }
    if let Some(i) = s.first_hit {
        let h = &s.hits[i];
        out.insert("t", vec![f(&h.t)]);
        out.insert("point_object", v(&h.point_object));
        out.insert("point_world", v(&h.point_world));
        out.insert("normal_object", v(&h.normal_object));
        out.insert("normal_world", v(&h.normal_world));
    }
    out
}

fn steps_f64<S: Scalar>(s: &Solution<S>) -> BTreeMap<&'static str, Vec<f64>> {
    steps_of(s, Scalar::to_f64)
}

/// The problem with one mistake made on purpose, solved (in f64 where the mistake leaves
/// exact forms, as degrees read as radians do).
fn mistaken(
    problem: &Problem,
    exact: &Solution<Exact>,
    mistake: &str,
) -> Option<BTreeMap<&'static str, Vec<f64>>> {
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
        "mistake_normal_not_inverse_transpose" => {
            let mut steps = steps_f64(exact);
            let i = exact.first_hit?;
            steps.insert("normal_world", flat_vec(&exact.hits[i].normal_slides));
            Some(steps)
        }
        "mistake_direction_normalised" => {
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
            steps.insert("t", vec![exact.hits[i].t.to_f64() * len]);
            let mut ray = flat_vec(&exact.ray_object.origin);
            ray.extend(
                flat_vec(&exact.ray_object.direction)
                    .iter()
                    .map(|c| c / len),
            );
            steps.insert("ray_object", ray);
            steps.insert("a", vec![1.0]);
            Some(steps)
        }
        "mistake_wrong_order" => resolve(&with_transform(&|e| e.clone(), true)),
        "mistake_rotation_sign" => resolve(&with_transform(
            &|e| match e {
                Elementary::RotateX(a) => Elementary::RotateX(-a),
                Elementary::RotateY(a) => Elementary::RotateY(-a),
                Elementary::RotateZ(a) => Elementary::RotateZ(-a),
                other => other.clone(),
            },
            false,
        )),
        "mistake_degrees_as_radians" => {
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
        "mistake_direction_as_point" => {
            // v(object) = M⁻¹·v with the translation applied, then the same intersection.
            let mut steps = steps_f64(exact);
            let origin = exact.ray_object.origin.to_array().map(|c| c.to_f64());
            let direction = exact
                .ray_object
                .direction_image
                .to_array()
                .map(|c| c.to_f64());
            let (o, d) = (
                Vec3::new(origin[0], origin[1], origin[2]),
                Vec3::new(direction[0], direction[1], direction[2]),
            );
            let mut ray = origin.to_vec();
            ray.extend(direction);
            steps.insert("ray_object", ray);
            if matches!(problem.shape, Shape::Sphere) {
                let q: Quadratic<f64> = Sphere.intersect(&o, &d, Formulas::Textbook).ok()?;
                steps.insert("a", vec![q.a]);
                steps.insert("b", vec![q.b]);
                steps.insert("c", vec![q.c]);
                steps.insert("discriminant", vec![q.discriminant]);
                match q.roots.iter().find(|t| **t > 0.0) {
                    Some(t) => steps.insert("t", vec![*t]),
                    None => steps.remove("t"),
                };
            }
            Some(steps)
        }
        _ => None,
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

/// Reads an answers file; `file` names it in errors.
fn read_answers(text: &str, file: &str) -> Result<Vec<(&'static str, Vec<Given>)>, ProblemError> {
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
        let Some(step) = STEPS.iter().find(|s| *s == key) else {
            return Err(error(
                Some(span),
                format!("unknown step `{key}`; the steps are {}", STEPS.join(", ")),
            ));
        };
        let v = value.get_ref();
        let given = match *step {
            "object_to_world" | "world_to_object" => {
                list(v, &span, 16, "a 4×4 matrix (4 rows of 4)")?
            }
            "ray_object" => {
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
            "a" | "b" | "c" | "discriminant" | "t" => vec![number(v, &span)?],
            _ => list(v, &span, 3, key)?,
        };
        out.push((*step, given));
    }
    out.sort_by_key(|(s, _)| STEPS.iter().position(|x| x == s));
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
    let answers = read_answers(answers_text, answers_file)?;
    let exact = solve_with::<Exact>(problem, Formulas::Textbook).map_err(|e| ProblemError {
        file: answers_file.to_owned(),
        place: None,
        message: format!("the problem has no exact solution to check against ({e})"),
    })?;
    let expected = steps_of(&exact, Exact::clone);
    let mut steps = Vec::new();
    let mut diagnosed = false;
    for (step, given) in answers {
        let want = expected.get(step).cloned().unwrap_or_default();
        let ok = !want.is_empty() && correct(&given, &want, tolerance);
        let diagnosis = if ok || diagnosed {
            None
        } else {
            diagnosed = true;
            MISTAKES
                .iter()
                .find(|m| {
                    mistaken(problem, &exact, m).is_some_and(|alt| {
                        alt.get(step)
                            .is_some_and(|v| matches_given(&given, v, tolerance.max(1e-9)))
                    })
                })
                .map(|m| (*m).to_owned())
        };
        steps.push(StepResult {
            step: step.to_owned(),
            correct: ok,
            expected: want.iter().map(Exact::to_plain).collect(),
            diagnosis,
        });
    }
    Ok(Report { steps })
}
