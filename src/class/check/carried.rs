//! Errors carried forward, as STACK and Numbas judge: when a student's earlier step is
//! wrong, a later step worked correctly from it is wrong, but consistent — their Δ from
//! their A, B, C; their t from their quadratic; their point from their t; their
//! object-space normal from their point, their world normal from their object-space
//! normal. The verdict stays
//! "wrong" (the answer is not the problem's), and the report and the JSON say which of the
//! student's own steps it is consistent with (`consistent_with`), so that a teacher's mark
//! and the student's next try go to the step where the error was made.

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
fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let length = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    (length > 0.0 && length.is_finite()).then(|| v.map(|x| x / length))
}

/// Whether a given vector is `expected`: each component by the rule that accepts a right
/// answer, or within the tolerance of the vector's own scale (its largest component, at
/// least 1), so that a coordinate near 0 is judged on the vector's size.
fn vector_agrees(given: &[Given], expected: [f64; 3], tolerance: f64, sig_figs: usize) -> bool {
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
fn vector(given: &[Given]) -> Option<[f64; 3]> {
    (given.len() == 3).then_some(())?;
    Some([given[0].to_f64()?, given[1].to_f64()?, given[2].to_f64()?])
}

/// Whether a given value is `value` by the rule that accepts a right answer
/// ([`super::answer::agrees`]), its margin the relative `tolerance` of the value.
fn agrees(given: &Given, value: f64, tolerance: f64, sig_figs: usize) -> bool {
    value.is_finite()
        && super::answer::agrees(
            given,
            value,
            tolerance * value.abs().max(f64::MIN_POSITIVE),
            sig_figs,
        )
}

/// The student's value of a one-number step, when given and readable.
fn one(answers: &[(Step, Vec<Given>)], step: Step) -> Option<(&Given, f64)> {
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
    let wrong = |results: &[StepResult], step: Step| {
        results
            .iter()
            .any(|r| r.step == step && r.verdict == Verdict::Wrong)
    };
    let given_of = |step: Step| answers.iter().find(|(s, _)| *s == step).map(|(_, g)| g);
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

/// Marks each step found consistent with the steps it follows from.
fn mark(results: &mut [StepResult], consistent: Vec<(Step, Vec<Step>)>) {
    for (step, from) in consistent {
        if let Some(r) = results.iter_mut().find(|r| r.step == step) {
            r.consistent_with = from;
        }
    }
}

/// One light as the shading's errors carried forward need it: its effective colour (the
/// intensity times the surface's colour) and whether the point is in its shadow.
#[derive(Clone, Debug, serde::Serialize)]
pub struct LightCarry {
    pub effective: [f64; 3],
    pub shadowed: bool,
}

/// What the key knows of a lit scene's shading to redo a step from a student's values, in
/// f64: the material's diffuse coefficient, each light, and whether the colour seen is the
/// surface's own (no reflected or refracted ray adds to it).
#[derive(Clone, Debug, serde::Serialize)]
pub struct ShadeCarry {
    pub diffuse: f64,
    pub lights: Vec<LightCarry>,
    pub colour_is_surface: bool,
}

/// Marks each wrong illumination step that follows from the student's own earlier values,
/// as Phong computes it: a light's ℓ·n from their ℓ and n; its diffuse term from their
/// ℓ·n (black in shadow or behind the surface); the surface's colour from their terms of
/// every light (ambient + diffuse + specular); the colour seen from their surface colour
/// (or their terms) when nothing is reflected or refracted.
pub fn carry_shading(
    results: &mut [StepResult],
    answers: &[(Step, Vec<Given>)],
    carry: &ShadeCarry,
    tolerance: f64,
    sig_figs: usize,
) {
    use super::shading::{LightPart, ShadeStep};
    let shade = |s: ShadeStep| Step::Shade(s);
    let light = |k: usize, part: LightPart| {
        shade(ShadeStep::Light(u8::try_from(k).unwrap_or(u8::MAX), part))
    };
    let wrong = |results: &[StepResult], step: Step| {
        results
            .iter()
            .any(|r| r.step == step && r.verdict == Verdict::Wrong)
    };
    let given_of = |step: Step| answers.iter().find(|(s, _)| *s == step).map(|(_, g)| g);
    let mut consistent: Vec<(Step, Vec<Step>)> = Vec::new();
    let normalv = given_of(shade(ShadeStep::Normalv)).and_then(|g| vector(g));
    for (k, l) in carry.lights.iter().enumerate() {
        let ldn_step = light(k, LightPart::LightDotNormal);
        // ℓ·n from the student's ℓ and n, as written.
        if let (Some(n), Some(lv)) = (
            normalv,
            given_of(light(k, LightPart::Lightv)).and_then(|g| vector(g)),
        ) && wrong(results, ldn_step)
            && let Some((g, _)) = one(answers, ldn_step)
            && agrees(
                g,
                n[0] * lv[0] + n[1] * lv[1] + n[2] * lv[2],
                tolerance,
                sig_figs,
            )
        {
            consistent.push((
                ldn_step,
                vec![light(k, LightPart::Lightv), shade(ShadeStep::Normalv)],
            ));
        }
        // The diffuse term from the student's ℓ·n.
        let diffuse_step = light(k, LightPart::Diffuse);
        if let Some((_, x)) = one(answers, ldn_step)
            && wrong(results, diffuse_step)
            && let Some(given) = given_of(diffuse_step)
        {
            let lit = !l.shadowed && x > 0.0;
            let expected = l
                .effective
                .map(|e| if lit { e * carry.diffuse * x } else { 0.0 });
            if vector_agrees(given, expected, tolerance, sig_figs) {
                consistent.push((diffuse_step, vec![ldn_step]));
            }
        }
    }
    // The surface's colour from the student's terms of every light.
    let terms: Option<(Vec<Step>, [f64; 3])> = (0..carry.lights.len())
        .flat_map(|k| {
            [LightPart::Ambient, LightPart::Diffuse, LightPart::Specular].map(|p| light(k, p))
        })
        .map(|step| given_of(step).and_then(|g| vector(g)).map(|v| (step, v)))
        .try_fold((Vec::new(), [0.0; 3]), |(mut steps, sum), term| {
            let (step, v) = term?;
            steps.push(step);
            Some((steps, std::array::from_fn(|c| sum[c] + v[c])))
        });
    let surface_step = shade(ShadeStep::Surface);
    if let Some((steps, sum)) = &terms
        && wrong(results, surface_step)
        && let Some(given) = given_of(surface_step)
        && vector_agrees(given, *sum, tolerance, sig_figs)
    {
        consistent.push((surface_step, steps.clone()));
    }
    // The colour seen: the surface's alone, when nothing is reflected or refracted.
    let colour_step = shade(ShadeStep::Colour);
    if carry.colour_is_surface
        && wrong(results, colour_step)
        && let Some(given) = given_of(colour_step)
    {
        let from = match (given_of(surface_step).and_then(|g| vector(g)), &terms) {
            (Some(surface), _) => Some((surface, vec![surface_step])),
            (None, Some((steps, sum))) => Some((*sum, steps.clone())),
            (None, None) => None,
        };
        if let Some((expected, steps)) = from
            && vector_agrees(given, expected, tolerance, sig_figs)
        {
            consistent.push((colour_step, steps));
        }
    }
    mark(results, consistent);
}
