//! Errors carried forward, as STACK and Numbas judge: when a student's earlier step is
//! wrong, a later step worked correctly from it is wrong, but consistent — their Δ from
//! their A, B, C; their t from their quadratic; their point from their t; their
//! object-space normal from their point, their world normal from their object-space
//! normal. The verdict stays
//! "wrong" (the answer is not the problem's), and the report and the JSON say which of the
//! student's own steps it is consistent with (`consistent_with`), so that a teacher's mark
//! and the student's next try go to the step where the error was made. The
//! illumination's steps are carried the same way by `shading::carry_shading`.

use super::answer::Given;
use super::{Step, StepResult, Verdict};

/// What the key knows of the problem to redo a step from a student's values: the world ray
/// and the object-space ray, the matrix that carries a normal to the world, and the shape,
/// in f64.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Carry {
    pub origin_world: [f64; 3],
    pub direction_world: [f64; 3],
    pub origin_object: [f64; 3],
    pub direction_object: [f64; 3],
    /// (M(world→object))ᵀ's linear part, rows: n_world = normalise(N·n_object).
    pub normal_to_world: [[f64; 3]; 3],
    /// The shape, for the object-space normal at the student's own point.
    #[serde(skip)]
    pub shape: Option<crate::geometry::shape::AnyShape<f64>>,
}

/// `v` normalised, when it has a length.
pub(super) fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let length = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    (length > 0.0 && length.is_finite()).then(|| v.map(|x| x / length))
}

/// Whether a given vector is `expected`: each component by the rule that accepts a right
/// answer, or within the tolerance of the vector's own scale (its largest component, at
/// least 1), so that a coordinate near 0 is judged on the vector's size.
pub(super) fn vector_agrees(
    given: &[Given],
    expected: [f64; 3],
    tolerance: f64,
    sig_figs: usize,
) -> bool {
    let scale = expected.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    given.len() == 3
        && (0..3).all(|k| {
            agrees(&given[k], expected[k], tolerance, sig_figs)
                || given[k]
                    .to_f64()
                    .is_some_and(|x| (x - expected[k]).abs() <= tolerance * scale)
        })
}

/// Three readable numbers.
pub(super) fn vector(given: &[Given]) -> Option<[f64; 3]> {
    (given.len() == 3).then_some(())?;
    Some([given[0].to_f64()?, given[1].to_f64()?, given[2].to_f64()?])
}

/// Whether a given value is `value` by the rule that accepts a right answer
/// ([`super::answer::agrees`]), its margin the relative `tolerance` of the value.
pub(super) fn agrees(given: &Given, value: f64, tolerance: f64, sig_figs: usize) -> bool {
    value.is_finite()
        && super::answer::agrees(
            given,
            value,
            tolerance * value.abs().max(f64::MIN_POSITIVE),
            sig_figs,
        )
}

/// The student's value of a one-number step, when given and readable.
pub(super) fn one(answers: &[(Step, Vec<Given>)], step: Step) -> Option<(&Given, f64)> {
    let (_, given) = answers.iter().find(|(s, _)| *s == step)?;
    let g = given.first().filter(|_| given.len() == 1)?;
    Some((g, g.to_f64()?))
}

/// Marks each wrong step that follows from the student's own earlier values: Δ from A, B,
/// C; t (the smallest positive root) from A, B and Δ (their Δ, else B² − 4AC); the object
/// and world points from t, along the object-space and the world ray.
pub fn carry_forward(
    results: &mut [StepResult],
    answers: &[(Step, Vec<Given>)],
    carry: &Carry,
    tolerance: f64,
    sig_figs: usize,
) {
    let work = |name: &str| {
        answers
            .iter()
            .map(|(s, _)| *s)
            .find(|s| matches!(s, Step::Work(_, n) if *n == name))
    };
    let given_of = |step: Step| given(answers, step);
    let mut consistent: Vec<(Step, Vec<Step>)> = Vec::new();
    let (a, b, c, d) = (work("a"), work("b"), work("c"), work("discriminant"));
    let number = |step: Option<Step>| step.and_then(|s| one(answers, s).map(|(_, v)| (s, v)));
    // Δ from the student's A, B, C.
    if let (Some((sa, va)), Some((sb, vb)), Some((sc, vc)), Some(sd)) =
        (number(a), number(b), number(c), d)
        && wrong(results, sd)
        && let Some((g, _)) = one(answers, sd)
        && agrees(g, vb * vb - 4.0 * va * vc, tolerance, sig_figs)
    {
        consistent.push((sd, vec![sa, sb, sc]));
    }
    // t from the student's quadratic: their Δ when given, else B² − 4AC.
    if let (Some((sa, va)), Some((sb, vb))) = (number(a), number(b))
        && wrong(results, Step::T)
        && let Some((g, _)) = one(answers, Step::T)
        && va != 0.0
    {
        let (delta, from) = match (number(d), number(c)) {
            (Some((sd, vd)), _) => (vd, vec![sa, sb, sd]),
            (None, Some((sc, vc))) => (vb * vb - 4.0 * va * vc, vec![sa, sb, sc]),
            (None, None) => (f64::NAN, Vec::new()),
        };
        if delta >= 0.0 {
            let root = delta.sqrt();
            let mut roots = [(-vb - root) / (2.0 * va), (-vb + root) / (2.0 * va)];
            roots.sort_by(f64::total_cmp);
            if let Some(t) = roots.into_iter().find(|t| *t > 0.0)
                && agrees(g, t, tolerance, sig_figs)
            {
                consistent.push((Step::T, from));
            }
        }
    }
    // The points from the student's t.
    if let Some((_, t)) = one(answers, Step::T) {
        for (step, origin, direction) in [
            (
                Step::PointObject,
                carry.origin_object,
                carry.direction_object,
            ),
            (Step::PointWorld, carry.origin_world, carry.direction_world),
        ] {
            let point = std::array::from_fn(|k| origin[k] + direction[k] * t);
            if wrong(results, step)
                && let Some(given) = given_of(step)
                && vector_agrees(given, point, tolerance, sig_figs)
            {
                consistent.push((step, vec![Step::T]));
            }
        }
    }
    // The object-space normal at the student's own point (the shape's normal there).
    if wrong(results, Step::NormalObject)
        && let (Some(shape), Some(p)) = (
            &carry.shape,
            given_of(Step::PointObject).and_then(|g| vector(g)),
        )
        && let Some(given) = given_of(Step::NormalObject)
        && let Ok(n) = shape.normal_at(
            &crate::geometry::linalg::Vec3::new(p[0], p[1], p[2]),
            None,
            crate::geometry::shape::Formulas::Textbook,
        )
        && let Some(n) = unit(n.to_array())
        && vector_agrees(given, n, tolerance, sig_figs)
    {
        consistent.push((Step::NormalObject, vec![Step::PointObject]));
    }
    // The world normal from the student's object-space normal, by the inverse transpose.
    if wrong(results, Step::NormalWorld)
        && let Some(n) = given_of(Step::NormalObject).and_then(|g| vector(g))
        && let Some(given) = given_of(Step::NormalWorld)
        && let Some(world) = unit(
            carry
                .normal_to_world
                .map(|row| row[0] * n[0] + row[1] * n[1] + row[2] * n[2]),
        )
        && vector_agrees(given, world, tolerance, sig_figs)
    {
        consistent.push((Step::NormalWorld, vec![Step::NormalObject]));
    }
    mark(results, consistent);
}

/// Whether `step` was judged wrong.
pub(super) fn wrong(results: &[StepResult], step: Step) -> bool {
    results
        .iter()
        .any(|r| r.step == step && r.verdict == Verdict::Wrong)
}

/// What the student gave for `step`.
pub(super) fn given(answers: &[(Step, Vec<Given>)], step: Step) -> Option<&Vec<Given>> {
    answers.iter().find(|(s, _)| *s == step).map(|(_, g)| g)
}

/// Marks each step found consistent with the steps it follows from.
pub(super) fn mark(results: &mut [StepResult], consistent: Vec<(Step, Vec<Step>)>) {
    for (step, from) in consistent {
        if let Some(r) = results.iter_mut().find(|r| r.step == step) {
            r.consistent_with = from.iter().map(|s| s.name().to_owned()).collect();
        }
    }
}

/// A scene's visible hit from the student's own objects' t, when they gave every object's
/// (a number, or "none" for a miss): the smallest positive of them is their scene's t, and
/// its object their first hit. A wrong `t` or `first_hit` of the scene's own steps that is
/// so is consistent with their objects' t's.
pub fn carry_visible(
    results: &mut [StepResult],
    own: &[(Step, Vec<Given>)],
    objects: &[Option<Option<f64>>],
    tolerance: f64,
    sig_figs: usize,
) {
    let Some(given) = objects
        .iter()
        .copied()
        .collect::<Option<Vec<Option<f64>>>>()
    else {
        return;
    };
    let seen = given
        .iter()
        .enumerate()
        .filter_map(|(k, t)| t.filter(|t| *t > 0.0).map(|t| (k, t)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let from: Vec<String> = (1..=objects.len())
        .map(|k| format!("objects.{k}.t"))
        .collect();
    let own_result = |results: &mut [StepResult], step: Step| {
        results.iter_mut().position(|r| {
            r.step == step && r.of == super::Of::Problem && r.verdict == Verdict::Wrong
        })
    };
    if let Some((_, t)) = seen
        && let Some(i) = own_result(results, Step::T)
        && let Some((g, _)) = one(own, Step::T)
        && agrees(g, t, tolerance, sig_figs)
    {
        results[i].consistent_with.clone_from(&from);
    }
    if let Some(i) = own_result(results, Step::FirstHit)
        && let Some((_, number)) = one(own, Step::FirstHit)
        && number == seen.map_or(0.0, |(k, _)| k as f64 + 1.0)
    {
        results[i].consistent_with.clone_from(&from);
    }
}

/// A step consistent with the student's earlier ones was worked right from them: the
/// error is further up, so it names only the mistakes that also reproduce one of those
/// earlier steps (the sphere's C without its − 1 at C and at Δ), not a slip of its own
/// that its value happens to match (another object's t, when the student's own objects'
/// t's give it).
pub fn upstream_mistakes_only(results: &mut [StepResult]) {
    // A name in `consistent_with` is its section's (`c`), or a scene object's in full.
    let full = |r: &StepResult, name: &str| {
        if name.starts_with("objects.") || name.starts_with("groups.") {
            name.to_owned()
        } else {
            format!("{}{name}", r.of.prefix())
        }
    };
    let diagnoses: Vec<(String, Vec<super::Mistake>)> = results
        .iter()
        .map(|r| (r.of.name(r.step), r.diagnosis.clone()))
        .collect();
    for r in results.iter_mut() {
        if r.consistent_with.is_empty() || r.diagnosis.is_empty() {
            continue;
        }
        let from: Vec<String> = r.consistent_with.iter().map(|n| full(r, n)).collect();
        r.diagnosis.retain(|m| {
            diagnoses
                .iter()
                .any(|(name, d)| from.contains(name) && d.contains(m))
        });
    }
}
