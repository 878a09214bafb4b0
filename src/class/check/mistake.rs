//! The slips teachers see every week, each made on purpose: the problem solved again with
//! the mistake, so that a student's value is named only when the mistaken computation
//! reproduces it. Each mistake gives the values of the steps it reaches; the answer key
//! keeps, per step, only the mistakes that change that step's value.

use std::cmp::Ordering;
use std::collections::BTreeMap;

use serde::Serialize;

use crate::exact::Exact;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::{Ray, Work};
use crate::geometry::transform::Elementary;
use crate::problem::Problem;
use crate::solve::{Formulas, Hit, Solution, solve_with};

use super::Step;

/// The classic mistakes. [`Mistake::ALL`] is the order they are tried, and of two that give
/// a step the same value and start at the same step, the first is named first (the key
/// ranks them by where their slip starts, `key::rank_by_origin`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mistake {
    /// The normal carried by M(object→world) instead of the inverse transpose.
    NormalNotInverseTranspose,
    /// The world normal not normalised.
    NormalNotNormalised,
    /// The normal's sign reversed.
    NormalFlipped,
    /// The object-space normal taken as the world normal.
    ObjectNormalAsWorld,
    /// The object-space direction normalised, which changes t.
    DirectionNormalised,
    /// The world direction normalised before it is carried.
    WorldDirectionNormalised,
    /// The factors of M multiplied in the reverse order.
    WrongOrder,
    /// A rotation's angle taken with the other sign.
    RotationSign,
    /// The ray's direction carried as a point (with the translation).
    DirectionAsPoint,
    /// The angles in degrees taken as radians.
    DegreesAsRadians,
    /// B with the other sign (B = −2·o·v).
    SignOfB,
    /// The second root taken as the hit.
    SecondRoot,
    /// A negative root taken as the hit.
    NegativeRoot,
    /// A root outside a cylinder's or cone's bounds taken as the hit.
    RootOutsideBounds,
    /// A mesh's hit triangle numbered from 0 (its index in the file's order, as code
    /// counts), where the correction numbers from 1.
    TriangleFromZero,
    /// The barycentric u and v swapped (u weighs the second vertex, v the third).
    BarycentricSwapped,
    /// A group's box taken as missed because it lies behind the ray's origin (a t > 0
    /// condition the slab test does not have).
    BoxBehind,
    /// M(world→object) without the translation's inverse: the ray's origin carried by the
    /// linear part alone.
    TranslationForgotten,
    /// The sphere's C = r₀·r₀, the − 1 (the radius²) forgotten.
    CWithoutMinusOne,
    /// The normal carried by M(world→object) itself, not its transpose.
    InverseNotTransposed,
    /// A closed cylinder's or cone's caps left out of the test: the first hit on a cap
    /// missed, the side's next hit taken instead.
    CapForgotten,
    /// The normal by the slip the shape's own formula invites (the cone's y′ with its
    /// sign taken the other way), carried to the world as the correction carries it.
    NormalFormulaSlip,
    /// In a scene: the t of another object than the visible one.
    OtherObject,
    /// In a scene: the object whose centre is nearest the ray's origin taken as the one
    /// seen, not the one of the smallest t > 0.
    NearestCentre,
    /// In a scene: the smallest t of all kept, although it is not positive.
    SceneNegativeRoot,
    /// In a lit scene: ℓ = L − P used without normalising it.
    LightvNotNormalised,
    /// In a lit scene: the normal kept although the ray is inside the object.
    NormalNotFlippedInside,
    /// In a lit scene: the shadow ray's u = 0, the point's own surface, taken as a shadow.
    ShadowSelfHit,
    /// In a lit scene: reflect(ℓ, n) for the light's reflection reflect(−ℓ, n).
    ReflectedLightv,
    /// In a lit scene: n1 and n2 swapped.
    IndicesInverted,
    /// In a lit scene: the ambient term left out of the surface's colour.
    AmbientForgotten,
}

impl Mistake {
    /// Every mistake of one object's steps, in the order they are tried.
    pub const ALL: [Mistake; 21] = [
        Mistake::NormalNotInverseTranspose,
        Mistake::NormalNotNormalised,
        Mistake::NormalFlipped,
        Mistake::ObjectNormalAsWorld,
        Mistake::DirectionNormalised,
        Mistake::WorldDirectionNormalised,
        Mistake::WrongOrder,
        Mistake::RotationSign,
        Mistake::DirectionAsPoint,
        Mistake::DegreesAsRadians,
        Mistake::SignOfB,
        Mistake::CapForgotten,
        Mistake::SecondRoot,
        Mistake::NegativeRoot,
        Mistake::RootOutsideBounds,
        Mistake::TriangleFromZero,
        Mistake::BarycentricSwapped,
        Mistake::TranslationForgotten,
        Mistake::CWithoutMinusOne,
        Mistake::InverseNotTransposed,
        Mistake::NormalFormulaSlip,
    ];

    /// Every mistake, the problem's own first (as [`Mistake::ALL`]), then the group's, the
    /// scene's and the lit scene's: the catalogue of docs/mistakes.md.
    pub const EVERY: [Mistake; 31] = {
        const SCENE: [Mistake; 10] = [
            Mistake::BoxBehind,
            Mistake::OtherObject,
            Mistake::NearestCentre,
            Mistake::SceneNegativeRoot,
            Mistake::LightvNotNormalised,
            Mistake::NormalNotFlippedInside,
            Mistake::ShadowSelfHit,
            Mistake::ReflectedLightv,
            Mistake::IndicesInverted,
            Mistake::AmbientForgotten,
        ];
        let mut every = [Mistake::NormalFlipped; 31];
        let mut k = 0;
        while k < 31 {
            every[k] = if k < 21 {
                Mistake::ALL[k]
            } else {
                SCENE[k - 21]
            };
            k += 1;
        }
        every
    };

    /// The steps the mistake can change, by their names in an answers file: `quantities`
    /// stands for the shape's test's (a, b, c, discriminant; numerator, denominator; t_min,
    /// t_max; det) and `*` for a light's number. A scene's step is named without its
    /// `objects.N.` or `groups.N.`. Written from how each mistake is made on purpose
    /// ([`mistaken`], `check::scene`, `check::shading`); a test checks that no step a
    /// mistake is found to change is missing.
    pub fn steps(self) -> &'static [&'static str] {
        const HIT: &[&str] = &[
            "t",
            "point_object",
            "point_world",
            "normal_object",
            "normal_world",
            "u",
            "v",
        ];
        const EVERY: &[&str] = &[
            "object_to_world",
            "world_to_object",
            "ray_object",
            "quantities",
            "hit",
            "triangle",
            "t",
            "point_object",
            "point_world",
            "normal_object",
            "normal_world",
            "u",
            "v",
        ];
        const SCENE_HIT: &[&str] = &[
            "first_hit",
            "t",
            "point_object",
            "point_world",
            "normal_object",
            "normal_world",
            "u",
            "v",
        ];
        match self {
            Mistake::NormalNotInverseTranspose
            | Mistake::NormalNotNormalised
            | Mistake::ObjectNormalAsWorld
            | Mistake::InverseNotTransposed => &["normal_world"],
            Mistake::NormalFlipped | Mistake::NormalFormulaSlip => {
                &["normal_object", "normal_world"]
            }
            Mistake::DirectionNormalised
            | Mistake::WorldDirectionNormalised
            | Mistake::DirectionAsPoint => &["ray_object", "quantities", "t"],
            Mistake::WrongOrder | Mistake::RotationSign | Mistake::DegreesAsRadians => EVERY,
            Mistake::SignOfB | Mistake::CWithoutMinusOne => &["quantities", "t"],
            Mistake::SecondRoot | Mistake::NegativeRoot | Mistake::CapForgotten => HIT,
            Mistake::RootOutsideBounds => &["t"],
            Mistake::TriangleFromZero => &["triangle"],
            Mistake::BarycentricSwapped => &["u", "v"],
            Mistake::TranslationForgotten => &["world_to_object", "ray_object", "quantities", "t"],
            Mistake::BoxBehind => &["box_hit"],
            Mistake::OtherObject | Mistake::NearestCentre | Mistake::SceneNegativeRoot => SCENE_HIT,
            Mistake::LightvNotNormalised => &[
                "shading.lights.*.lightv",
                "shading.lights.*.light_dot_normal",
                "shading.lights.*.diffuse",
            ],
            Mistake::NormalNotFlippedInside => &[
                "shading.normalv",
                "shading.lights.*.light_dot_normal",
                "shading.lights.*.diffuse",
            ],
            Mistake::ShadowSelfHit => &[
                "shading.lights.*.diffuse",
                "shading.lights.*.specular",
                "shading.surface",
                "shading.colour",
            ],
            Mistake::ReflectedLightv => &["shading.lights.*.specular"],
            Mistake::IndicesInverted => &[
                "shading.refracted.n1",
                "shading.refracted.n2",
                "shading.refracted.sin2_t",
                "shading.refracted.direction",
            ],
            Mistake::AmbientForgotten => &["shading.surface", "shading.colour"],
        }
    }

    /// The key of the mistake's explanation in the language catalogue, and its stable id
    /// in the JSON.
    pub fn key(self) -> &'static str {
        match self {
            Mistake::NormalNotInverseTranspose => "mistake_normal_not_inverse_transpose",
            Mistake::NormalNotNormalised => "mistake_normal_not_normalised",
            Mistake::NormalFlipped => "mistake_normal_flipped",
            Mistake::ObjectNormalAsWorld => "mistake_object_normal_as_world",
            Mistake::DirectionNormalised => "mistake_direction_normalised",
            Mistake::WorldDirectionNormalised => "mistake_world_direction_normalised",
            Mistake::WrongOrder => "mistake_wrong_order",
            Mistake::RotationSign => "mistake_rotation_sign",
            Mistake::DirectionAsPoint => "mistake_direction_as_point",
            Mistake::DegreesAsRadians => "mistake_degrees_as_radians",
            Mistake::SignOfB => "mistake_sign_of_b",
            Mistake::SecondRoot => "mistake_second_root",
            Mistake::NegativeRoot => "mistake_negative_root",
            Mistake::RootOutsideBounds => "mistake_root_outside_bounds",
            Mistake::TriangleFromZero => "mistake_triangle_from_zero",
            Mistake::BarycentricSwapped => "mistake_barycentric_swapped",
            Mistake::BoxBehind => "mistake_box_behind",
            Mistake::TranslationForgotten => "mistake_translation_forgotten",
            Mistake::CWithoutMinusOne => "mistake_c_without_minus_one",
            Mistake::InverseNotTransposed => "mistake_inverse_not_transposed",
            Mistake::CapForgotten => "mistake_cap_forgotten",
            Mistake::NormalFormulaSlip => "mistake_normal_formula",
            Mistake::OtherObject => "mistake_other_object",
            Mistake::NearestCentre => "mistake_nearest_centre",
            Mistake::SceneNegativeRoot => "mistake_negative_root_scene",
            Mistake::LightvNotNormalised => "mistake_lightv_not_normalised",
            Mistake::NormalNotFlippedInside => "mistake_normal_not_flipped_inside",
            Mistake::ShadowSelfHit => "mistake_shadow_self_hit",
            Mistake::ReflectedLightv => "mistake_reflected_lightv",
            Mistake::IndicesInverted => "mistake_indices_inverted",
            Mistake::AmbientForgotten => "mistake_ambient_forgotten",
        }
    }
}

/// A mistake's explanation for a shape: the catalogue's `<key>_<shape>` when the shape has
/// its own words for it (the cube has no second root, but an exit), else `<key>`.
pub fn mistake_text(t: &crate::document::Strings, mistake: Mistake, shape: &str) -> String {
    t.get(&format!("{}_{shape}", mistake.key()))
        .or_else(|| t.get(mistake.key()))
        .cloned()
        .unwrap_or_else(|| mistake.key().to_owned())
}

impl Serialize for Mistake {
    fn serialize<Z: serde::Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        s.serialize_str(self.key())
    }
}

/// A mistake is written as its stable id, one of [`Mistake::EVERY`]'s keys.
impl schemars::JsonSchema for Mistake {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Mistake".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let ids: Vec<&str> = Mistake::EVERY.iter().map(|m| m.key()).collect();
        schemars::json_schema!({
            "description": "A classic mistake's stable id (docs/mistakes.md lists each with what it reproduces).",
            "type": "string",
            "enum": ids,
        })
    }
}

/// The f64 values of each step, as a mistake gives them.
pub type Values = BTreeMap<Step, Vec<f64>>;

fn flat<S: Scalar>(v: &Vec3<S>) -> Vec<f64> {
    v.to_array().iter().map(Scalar::to_f64).collect()
}

/// A hit's steps, each value converted by `f`: t, the points and the normals.
fn hit_steps<S: Scalar, T>(h: &Hit<S>, f: &impl Fn(&S) -> T) -> Vec<(Step, Vec<T>)> {
    let v = |x: &Vec3<S>| x.to_array().iter().map(f).collect::<Vec<T>>();
    let mut out = vec![
        (Step::T, vec![f(&h.t)]),
        (Step::PointObject, v(&h.point_object)),
        (Step::PointWorld, v(&h.point_world)),
    ];
    // No normal at a cone's apex: "none" is the answer there.
    if h.has_normal() {
        out.extend([
            (Step::NormalObject, v(&h.normal_object)),
            (Step::NormalWorld, v(&h.normal_world)),
        ]);
    }
    if let Some([u, w]) = &h.barycentric {
        out.extend([(Step::U, vec![f(u)]), (Step::V, vec![f(w)])]);
    }
    out
}

/// Every step of a solution as the answers file names them, each value converted by `f`;
/// a miss has no t, points or normals (and `hit` is 0).
pub fn step_values<S: Scalar, T>(s: &Solution<S>, f: impl Fn(&S) -> T) -> Vec<(Step, Vec<T>)> {
    let v = |x: &Vec3<S>| x.to_array().iter().map(&f).collect::<Vec<T>>();
    let m = |x: &crate::geometry::linalg::Mat4<S>| {
        x.rows
            .iter()
            .flat_map(|r| r.iter().map(&f))
            .collect::<Vec<T>>()
    };
    let mut ray = v(&s.ray_object.origin);
    ray.extend(v(&s.ray_object.direction));
    let mut out = vec![
        (Step::ObjectToWorld, m(&s.object_to_world)),
        (Step::WorldToObject, m(&s.world_to_object)),
        (Step::RayObject, ray),
        (
            Step::Hit,
            vec![f(&S::from_i64(i64::from(s.first_hit.is_some())))],
        ),
    ];
    for (k, (name, x)) in s.work.quantities().into_iter().enumerate() {
        out.push((Step::Work(k, name), vec![f(x)]));
    }
    if let Some(i) = s.first_hit {
        let h = &s.hits[i];
        out.extend(hit_steps(h, &f));
        // A mesh's triangle by its number from 1, as the correction numbers it.
        if let Some(k) = s.shape.element(h.face) {
            out.push((Step::Triangle, vec![f(&S::from_i64(i64::from(k) + 1))]));
        }
    }
    out
}

/// Every step of a solution in f64.
pub fn all_values<S: Scalar>(s: &Solution<S>) -> Values {
    step_values(s, Scalar::to_f64).into_iter().collect()
}

/// A hit's steps in f64.
pub(crate) fn hit_values<S: Scalar>(h: &Hit<S>) -> Values {
    hit_steps(h, &Scalar::to_f64).into_iter().collect()
}

/// The shape's test again on another object-space ray: the ray and the test's quantities
/// as steps, and the roots' t, ascending.
fn retest(problem: &Problem, origin: Vec<f64>, direction: Vec<f64>) -> Option<(Values, Vec<f64>)> {
    let ray = Ray {
        origin: Vec3::new(origin[0], origin[1], origin[2]),
        direction: Vec3::new(direction[0], direction[1], direction[2]),
    };
    let found = problem
        .object
        .shape
        .in_precision::<f64>()
        .intersect(&ray, Formulas::Textbook)
        .ok()?;
    let mut out = BTreeMap::new();
    let mut flat_ray = origin;
    flat_ray.extend(direction);
    out.insert(Step::RayObject, flat_ray);
    for (k, (name, x)) in found.work.quantities().into_iter().enumerate() {
        out.insert(Step::Work(k, name), vec![*x]);
    }
    Some((out, found.hits.iter().map(|h| h.t).collect()))
}

/// A slipped quadratic's values: the quantities it changes, under their steps, and its
/// smallest positive root as t.
fn slipped(problem: &Problem, slipped: crate::geometry::shape::Slipped<Exact>) -> Option<Values> {
    let mut out = BTreeMap::new();
    for (k, name) in problem.object.shape.quantity_names().iter().enumerate() {
        if let Some((_, x)) = slipped.quantities.iter().find(|(n, _)| n == name) {
            out.insert(Step::Work(k, name), vec![x.to_f64()]);
        }
    }
    if let Some(t) = slipped.roots.iter().find(|t| t.sign() == Ordering::Greater) {
        out.insert(Step::T, vec![t.to_f64()]);
    }
    Some(out)
}

/// The object-space ray with its direction divided by `length`, intersected again. The
/// point is reached at t·length: the test's quantities and t change, the points do not.
fn ray_scaled(problem: &Problem, exact: &Solution<Exact>, length: f64) -> Option<Values> {
    let direction = flat(&exact.ray_object.direction)
        .iter()
        .map(|c| c / length)
        .collect();
    let (mut out, _) = retest(problem, flat(&exact.ray_object.origin), direction)?;
    if let Some(i) = exact.first_hit {
        out.insert(Step::T, vec![exact.hits[i].t.to_f64() * length]);
    }
    Some(out)
}

fn length(v: &Vec3<Exact>) -> f64 {
    flat(v).iter().map(|c| c * c).sum::<f64>().sqrt()
}

/// The problem solved again with `mistake` made on purpose (in f64 where the mistake
/// leaves exact forms, as degrees read as radians do): the values of the steps it reaches.
/// `None` when the mistake cannot be made on this problem (no hit to take the normal of,
/// no second root).
pub fn mistaken(problem: &Problem, exact: &Solution<Exact>, mistake: Mistake) -> Option<Values> {
    let resolve = |p: &Problem| {
        solve_with::<f64>(p, Formulas::Textbook)
            .ok()
            .map(|s| all_values(&s))
    };
    let with_transform = |f: &dyn Fn(&Elementary) -> Elementary, reverse: bool| {
        let mut p = problem.clone();
        p.object.transform = p.object.transform.iter().map(f).collect();
        if reverse {
            p.object.transform.reverse();
        }
        p
    };
    let rotations = |f: &dyn Fn(&Exact) -> Exact| {
        with_transform(
            &|e| match e {
                Elementary::RotateX(a) => Elementary::RotateX(f(a)),
                Elementary::RotateY(a) => Elementary::RotateY(f(a)),
                Elementary::RotateZ(a) => Elementary::RotateZ(f(a)),
                other => other.clone(),
            },
            false,
        )
    };
    let first = exact.first_hit.map(|i| &exact.hits[i]);
    // The normal's slips need a normal (none at a cone's apex).
    let normal = first.filter(|h| h.has_normal());
    let one = |step: Step, values: Vec<f64>| Some(BTreeMap::from([(step, values)]));
    match mistake {
        Mistake::NormalNotInverseTranspose => one(Step::NormalWorld, flat(&normal?.normal_slides)),
        Mistake::NormalNotNormalised => one(Step::NormalWorld, flat(&normal?.normal_world_raw)),
        Mistake::NormalFlipped => {
            let h = normal?;
            let minus = |v: &Vec3<Exact>| flat(v).iter().map(|c| -c).collect();
            Some(BTreeMap::from([
                (Step::NormalWorld, minus(&h.normal_world)),
                (Step::NormalObject, minus(&h.normal_object)),
            ]))
        }
        Mistake::ObjectNormalAsWorld => one(Step::NormalWorld, flat(&normal?.normal_object)),
        // With u = v/|v| in object space, the same point is reached at t·|v|.
        Mistake::DirectionNormalised => {
            ray_scaled(problem, exact, length(&exact.ray_object.direction))
        }
        // With u = v/|v| in world space, its image is v(object)/|v| and t becomes t·|v|.
        Mistake::WorldDirectionNormalised => {
            let v = &problem.ray.direction;
            ray_scaled(
                problem,
                exact,
                length(&Vec3::new(v[0].clone(), v[1].clone(), v[2].clone())),
            )
        }
        Mistake::WrongOrder => resolve(&with_transform(&|e| e.clone(), true)),
        Mistake::RotationSign => resolve(&rotations(&|a| -a.clone())),
        Mistake::DegreesAsRadians => resolve(&rotations(&|a| {
            Exact::from_f64(a.to_f64().to_degrees()).unwrap_or_default()
        })),
        Mistake::DirectionAsPoint => {
            // v(object) = M⁻¹·v with the translation applied, then the same intersection.
            let (mut out, roots) = retest(
                problem,
                flat(&exact.ray_object.origin),
                flat(&exact.ray_object.direction_image),
            )?;
            if let Some(t) = roots.into_iter().find(|t| *t > 0.0) {
                out.insert(Step::T, vec![t]);
            }
            Some(out)
        }
        // −B for B: the roots of At² − Bt + C = 0 are the true roots negated.
        Mistake::SignOfB => slipped(problem, exact.work.wrong_sign_of_b()?),
        // The sphere's C = r₀·r₀, the − 1 forgotten.
        Mistake::CWithoutMinusOne => slipped(problem, exact.work.radius_forgotten()?),
        Mistake::SecondRoot => {
            let i = exact.first_hit?;
            let next = exact.hits.get(i + 1)?;
            Some(hit_values(next))
        }
        Mistake::RootOutsideBounds => {
            // The smallest positive root beyond the bounds, taken as the hit.
            let t = exact
                .work
                .rejected_roots()
                .into_iter()
                .filter(|t| t.sign() == Ordering::Greater)
                .min_by(|a, b| ((*a).clone() - *b).sign())?;
            Some(BTreeMap::from([(Step::T, vec![t.to_f64()])]))
        }
        Mistake::NegativeRoot => {
            let behind = exact.hits.iter().find(|h| h.t.sign() == Ordering::Less)?;
            Some(hit_values(behind))
        }
        Mistake::TranslationForgotten => {
            // r₀ carried by M(world→object)'s linear part: the translation column dropped.
            let w = &exact.world_to_object;
            let r0 = &problem.ray.origin;
            let origin: Vec<f64> = (0..3)
                .map(|i| (0..3).map(|j| w.rows[i][j].to_f64() * r0[j].to_f64()).sum())
                .collect();
            if (0..3).all(|i| w.rows[i][3].is_zero()) {
                return None;
            }
            let (mut out, roots) = retest(problem, origin, flat(&exact.ray_object.direction))?;
            if let Some(t) = roots.into_iter().find(|t| *t > 0.0) {
                out.insert(Step::T, vec![t]);
            }
            let mut matrix: Vec<f64> = w.rows.iter().flatten().map(Exact::to_f64).collect();
            for i in 0..3 {
                matrix[4 * i + 3] = 0.0;
            }
            out.insert(Step::WorldToObject, matrix);
            Some(out)
        }
        Mistake::InverseNotTransposed => {
            // n carried by M(world→object)'s linear part itself, then normalised.
            let n = flat(&normal?.normal_object);
            let w = &exact.world_to_object;
            let raw: Vec<f64> = (0..3)
                .map(|i| (0..3).map(|j| w.rows[i][j].to_f64() * n[j]).sum())
                .collect();
            let length = raw.iter().map(|x| x * x).sum::<f64>().sqrt();
            (length > 0.0).then_some(())?;
            one(Step::NormalWorld, raw.iter().map(|x| x / length).collect())
        }
        Mistake::CapForgotten => {
            // Only the side's roots: the first of them in front of the ray.
            if !exact.shape.is_cap(first?.face) {
                return None;
            }
            let side = exact
                .hits
                .iter()
                .find(|h| h.t.sign() == Ordering::Greater && !exact.shape.is_cap(h.face))?;
            Some(hit_values(side))
        }
        Mistake::NormalFormulaSlip => {
            let h = normal?;
            let n = flat(&exact.shape.slipped_normal(&h.point_object, h.face)?);
            // Carried as the correction carries a normal: by (M(world→object))ᵀ, normalised.
            let w = &exact.world_to_object;
            let raw: Vec<f64> = (0..3)
                .map(|i| (0..3).map(|j| w.rows[j][i].to_f64() * n[j]).sum())
                .collect();
            let length = raw.iter().map(|x| x * x).sum::<f64>().sqrt();
            (length > 0.0).then_some(())?;
            Some(BTreeMap::from([
                (Step::NormalObject, n),
                (Step::NormalWorld, raw.iter().map(|x| x / length).collect()),
            ]))
        }
        Mistake::TriangleFromZero => {
            let k = exact.shape.element(first?.face)?;
            one(Step::Triangle, vec![f64::from(k)])
        }
        Mistake::BarycentricSwapped => {
            let [u, v] = first?.barycentric.as_ref()?;
            Some(BTreeMap::from([
                (Step::U, vec![v.to_f64()]),
                (Step::V, vec![u.to_f64()]),
            ]))
        }
        // A scene's mistakes need the other objects: `check::scene` makes them.
        // A scene's slips are worked by the scene's key, and the illumination's by
        // `shading`'s.
        Mistake::OtherObject
        | Mistake::BoxBehind
        | Mistake::NearestCentre
        | Mistake::SceneNegativeRoot
        | Mistake::LightvNotNormalised
        | Mistake::NormalNotFlippedInside
        | Mistake::ShadowSelfHit
        | Mistake::ReflectedLightv
        | Mistake::IndicesInverted
        | Mistake::AmbientForgotten => None,
    }
}
