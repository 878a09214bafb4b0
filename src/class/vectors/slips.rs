//! The catalogue's mistakes as a tracer's own code makes them, each on one vector's inputs:
//! what a wrong `rotation_z`, `transform`, `local_intersect`, `hit`, `position` or
//! `normal_at` gives where the right one gives the vector's value. A mistake is a
//! vector's catch when its value is past the tolerance.
//!
//! Each slip is the function with one formula changed, as the catalogue's sentence says:
//! - a rotation of the wrong sign: R(−θ) for R(θ);
//! - the matrices multiplied in the wrong order: Sc·Rx·Ry·Rz·Tr for Tr·Rz·Ry·Rx·Sc;
//! - the direction transformed as a point: M⁻¹·(v, 1), the translation applied;
//! - the translation left out of M⁻¹: the origin carried by its linear part alone;
//! - the direction normalised in object space, after M⁻¹; or in world space, before it
//!   (the ray's constructor normalising);
//! - the sphere's B of the wrong sign (the roots negated), its C without its − 1;
//! - a cylinder's or cone's caps forgotten (the side's roots alone), or its side's roots
//!   beyond the bounds kept;
//! - the hit the second root after the right one, or the smallest t although negative;
//! - the normal flipped, the shape's normal formula with a sign turned, the normal carried
//!   by M, by M⁻¹ not transposed, not normalised, or the object's normal given as the
//!   world's.

use crate::class::check::Mistake;
use crate::exact::Exact;
use crate::geometry::linalg::Vec3;
use crate::geometry::shape::{AnyShape, AnyWork, Formulas, Ray, Work};
use crate::geometry::transform::{Elementary, compose};
use crate::interval::Interval;
use crate::problem::Problem;
use crate::solve::{Hit, Solution};

use super::{differ, f3};

/// A ray in f64.
#[derive(Clone, Debug)]
pub(crate) struct FloatRay {
    pub origin: [f64; 3],
    pub direction: [f64; 3],
}

impl FloatRay {
    pub fn flat(&self) -> Vec<f64> {
        self.origin.iter().chain(&self.direction).copied().collect()
    }
}

fn norm(v: &[f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = norm(&v);
    (n > 0.0).then(|| v.map(|x| x / n))
}

/// `e` with its angle negated, if it is a rotation.
fn negated(e: &Elementary) -> Elementary {
    match e {
        Elementary::RotateX(a) => Elementary::RotateX(-a.clone()),
        Elementary::RotateY(a) => Elementary::RotateY(-a.clone()),
        Elementary::RotateZ(a) => Elementary::RotateZ(-a.clone()),
        other => other.clone(),
    }
}

fn is_rotation(e: &Elementary) -> bool {
    matches!(
        e,
        Elementary::RotateX(_) | Elementary::RotateY(_) | Elementary::RotateZ(_)
    )
}

/// A matrix's 16 numbers in f64, by the float path.
fn flat_matrix(steps: &[Elementary]) -> Option<Vec<f64>> {
    let pair = compose::<f64>(steps).ok()??;
    Some(pair.forward.rows.iter().flatten().copied().collect())
}

/// One factor's slips: a rotation's sign.
pub(crate) fn factor(e: &Elementary, values: &[f64], tolerance: f64) -> Vec<Mistake> {
    let mut out = Vec::new();
    if is_rotation(e) && flat_matrix(&[negated(e)]).is_some_and(|v| differ(&v, values, tolerance)) {
        out.push(Mistake::RotationSign);
    }
    out
}

/// The product's slips: a rotation's sign, the order.
pub(crate) fn product(problem: &Problem, values: &[f64], tolerance: f64) -> Vec<Mistake> {
    let steps = &problem.object.transform;
    let mut out = Vec::new();
    let signs: Vec<Elementary> = steps.iter().map(negated).collect();
    if steps.iter().any(is_rotation)
        && flat_matrix(&signs).is_some_and(|v| differ(&v, values, tolerance))
    {
        out.push(Mistake::RotationSign);
    }
    let mut reversed = steps.clone();
    reversed.reverse();
    if flat_matrix(&reversed).is_some_and(|v| differ(&v, values, tolerance)) {
        out.push(Mistake::WrongOrder);
    }
    out
}

/// The ray carried into object space by each slip of `transform(r, minv)` and `ray(o, v)`.
pub(crate) fn carried(problem: &Problem, exact: &Solution<Exact>) -> Vec<(Mistake, FloatRay)> {
    let w = &exact.world_to_object.rows;
    let linear = |v: &[f64; 3]| -> [f64; 3] {
        std::array::from_fn(|i| (0..3).map(|j| w[i][j].to_f64() * v[j]).sum())
    };
    let translation: [f64; 3] = std::array::from_fn(|i| w[i][3].to_f64());
    let o = problem.ray.origin.each_ref().map(Exact::to_f64);
    let v = problem.ray.direction.each_ref().map(Exact::to_f64);
    let origin = f3(&exact.ray_object.origin);
    let direction = f3(&exact.ray_object.direction);
    let mut out = Vec::new();
    let lv = linear(&v);
    out.push((
        Mistake::DirectionAsPoint,
        FloatRay {
            origin,
            direction: std::array::from_fn(|i| lv[i] + translation[i]),
        },
    ));
    out.push((
        Mistake::TranslationForgotten,
        FloatRay {
            origin: linear(&o),
            direction,
        },
    ));
    if let Some(d) = unit(direction) {
        out.push((
            Mistake::DirectionNormalised,
            FloatRay {
                origin,
                direction: d,
            },
        ));
    }
    if let Some(u) = unit(v) {
        out.push((
            Mistake::WorldDirectionNormalised,
            FloatRay {
                origin,
                direction: linear(&u),
            },
        ));
    }
    out
}

/// The object-space ray as a `ray(o, v)` that normalises its direction makes it, for
/// `local_intersect`.
pub(crate) fn made(exact: &Solution<Exact>) -> Vec<(Mistake, FloatRay)> {
    unit(f3(&exact.ray_object.direction))
        .map(|direction| {
            (
                Mistake::WorldDirectionNormalised,
                FloatRay {
                    origin: f3(&exact.ray_object.origin),
                    direction,
                },
            )
        })
        .into_iter()
        .collect()
}

/// The t's of `ray` on the shape, ascending, a double root once, as the interval mode
/// finds them: none where it cannot decide them (a root at a bound, a tangent, a
/// direction along a cone's side, within the rounding of f64), for then two f64 tracers
/// may rightly find different t's.
pub(crate) fn intersect(shape: &AnyShape, ray: &FloatRay) -> Option<Vec<f64>> {
    let shape = shape.in_precision::<Interval<f64>>();
    let at = |v: &[f64; 3]| {
        Vec3::new(
            Interval::point(v[0]),
            Interval::point(v[1]),
            Interval::point(v[2]),
        )
    };
    let ray = Ray {
        origin: at(&ray.origin),
        direction: at(&ray.direction),
    };
    let found = shape.intersect(&ray, Formulas::Textbook).ok()?;
    decides(&found.work).then(|| found.hits.iter().map(|h| h.t.mid()).collect())
}

/// Whether an interval twin's test decides its t's: every quantity whose sign decides a
/// root (Δ, a root's place against a bound) excludes zero, or is exactly zero (its f64
/// evaluation made no rounding, as with small integers: a tangent every f64 tracer finds).
pub(crate) fn decides(work: &AnyWork<Interval<f64>>) -> bool {
    work.deciding()
        .into_iter()
        .all(|x| !x.contains_zero() || (x.lo == 0.0 && x.hi == 0.0))
}

/// The shape's own slips: each with the t's it gives, ascending.
pub(crate) fn shape(exact: &Solution<Exact>) -> Vec<(Mistake, Vec<f64>)> {
    let f = |v: Vec<Exact>| v.iter().map(Exact::to_f64).collect::<Vec<f64>>();
    let mut out = Vec::new();
    match &exact.shape {
        AnyShape::Sphere(_) => {
            if let Some(s) = exact.work.wrong_sign_of_b() {
                out.push((Mistake::SignOfB, f(s.roots)));
            }
            if let Some(s) = exact.work.radius_forgotten() {
                out.push((Mistake::CWithoutMinusOne, f(s.roots)));
            }
        }
        AnyShape::Cylinder(_) | AnyShape::Cone(_) => {
            let all: Vec<f64> = exact.hits.iter().map(|h| h.t.to_f64()).collect();
            let side: Vec<f64> = exact
                .hits
                .iter()
                .filter(|h| !exact.shape.is_cap(h.face))
                .map(|h| h.t.to_f64())
                .collect();
            if side.len() != all.len() {
                out.push((Mistake::CapForgotten, side));
            }
            let rejected: Vec<f64> = exact
                .work
                .rejected_roots()
                .into_iter()
                .map(Exact::to_f64)
                .collect();
            if !rejected.is_empty() {
                let mut kept = all;
                kept.extend(rejected);
                kept.sort_by(f64::total_cmp);
                out.push((Mistake::RootOutsideBounds, kept));
            }
        }
        _ => {}
    }
    out
}

/// `ts` ascending with the numbers within `tolerance` of the one before dropped: a double
/// root once, however a tracer lists it.
pub(crate) fn distinct(ts: &[f64], tolerance: f64) -> Vec<f64> {
    let mut sorted = ts.to_vec();
    sorted.sort_by(f64::total_cmp);
    let mut out: Vec<f64> = Vec::new();
    for t in sorted {
        if out.last().is_none_or(|last| (t - last).abs() > tolerance) {
            out.push(t);
        }
    }
    out
}

/// Whether two lists of t's differ past `tolerance`, a double root counted once.
pub(crate) fn ts_differ(a: &[f64], b: &[f64], tolerance: f64) -> bool {
    differ(&distinct(a, tolerance), &distinct(b, tolerance), tolerance)
}

/// The hit's slips: the root after the right one, the smallest although negative.
pub(crate) fn hit(
    ts: &[f64],
    first: Option<usize>,
    right: Option<f64>,
    tolerance: f64,
) -> Vec<Mistake> {
    let mut out = Vec::new();
    let moved = |t: Option<f64>| match (t, right) {
        (Some(a), Some(b)) => (a - b).abs() > tolerance,
        (None, None) => false,
        _ => true,
    };
    if let Some(i) = first
        && let Some(next) = ts.get(i + 1)
        && moved(Some(*next))
    {
        out.push(Mistake::SecondRoot);
    }
    if ts.first().is_some_and(|t| *t < 0.0) && moved(ts.first().copied()) {
        out.push(Mistake::NegativeRoot);
    }
    out
}

/// `position(r, t)`'s slip: the ray's direction normalised when it was made.
pub(crate) fn position(
    problem: &Problem,
    t: &Exact,
    point: &[f64; 3],
    tolerance: f64,
) -> Vec<Mistake> {
    let o = problem.ray.origin.each_ref().map(Exact::to_f64);
    let v = problem.ray.direction.each_ref().map(Exact::to_f64);
    let t = t.to_f64();
    let mut out = Vec::new();
    if let Some(u) = unit(v) {
        let p: Vec<f64> = (0..3).map(|i| o[i] + t * u[i]).collect();
        if differ(&p, point, tolerance) {
            out.push(Mistake::WorldDirectionNormalised);
        }
    }
    out
}

/// `local_normal_at`'s slips: the normal flipped, its formula with a sign turned.
pub(crate) fn local_normal(
    exact: &Solution<Exact>,
    h: &Hit<Exact>,
    n: &[f64; 3],
    tolerance: f64,
) -> Vec<Mistake> {
    let mut out = Vec::new();
    if differ(&n.map(|x| -x), n, tolerance) {
        out.push(Mistake::NormalFlipped);
    }
    if let Some(slip) = exact.shape.slipped_normal(&h.point_object, h.face)
        && differ(&f3(&slip), n, tolerance)
    {
        out.push(Mistake::NormalFormulaSlip);
    }
    out
}

/// `normal_at`'s slips: carried by M, by M⁻¹ not transposed, not normalised, the object's
/// normal as the world's, flipped, the shape's formula with a sign turned.
pub(crate) fn world_normal(
    exact: &Solution<Exact>,
    h: &Hit<Exact>,
    n: &[f64; 3],
    tolerance: f64,
) -> Vec<Mistake> {
    let w = &exact.world_to_object.rows;
    let transposed = |v: &[f64; 3]| -> [f64; 3] {
        std::array::from_fn(|i| (0..3).map(|j| w[j][i].to_f64() * v[j]).sum())
    };
    let straight = |v: &[f64; 3]| -> [f64; 3] {
        std::array::from_fn(|i| (0..3).map(|j| w[i][j].to_f64() * v[j]).sum())
    };
    let local = f3(&h.normal_object);
    let mut candidates: Vec<(Mistake, Option<[f64; 3]>)> = vec![
        (
            Mistake::NormalNotInverseTranspose,
            Some(f3(&h.normal_slides)),
        ),
        (Mistake::InverseNotTransposed, unit(straight(&local))),
        (Mistake::NormalNotNormalised, Some(f3(&h.normal_world_raw))),
        (Mistake::ObjectNormalAsWorld, Some(local)),
        (Mistake::NormalFlipped, Some(n.map(|x| -x))),
    ];
    if let Some(slip) = exact.shape.slipped_normal(&h.point_object, h.face) {
        candidates.push((Mistake::NormalFormulaSlip, unit(transposed(&f3(&slip)))));
    }
    candidates
        .into_iter()
        .filter(|(_, v)| v.is_some_and(|v| differ(&v, n, tolerance)))
        .map(|(m, _)| m)
        .collect()
}
