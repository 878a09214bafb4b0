//! A scene's answer key: each object's steps against its own key, exactly as a one-object
//! problem's (under `[objects.N]` in the answers file, N from 1), and the scene's own steps
//! — `first_hit` (the number of the object seen, or "none"), `t`, `point_world` and
//! `normal_world` of the visible hit — against the visible object's key, with the slips a
//! scene adds: the t of another object, the object whose centre is nearest the ray's
//! origin, and the smallest t kept although it is negative. A lit scene adds the
//! illumination's steps, `shading.…` (`shading`'s). A scene with groups adds each
//! group's steps under `[groups.N]`: its composed `object_to_world` and `world_to_object`
//! (M(group→world), as the groups' boxes section shows it) and `box_hit`.
//!
//! It owns the scene's steps and mistakes; one object's are `key`'s and
//! [`super::mistake`]'s, and reading and judging what a file holds `input`'s.

use std::cmp::Ordering;

use crate::document::Strings;
use crate::exact::Exact;
use crate::geometry::linalg::Mat4;
use crate::geometry::shape::Bounds;
use crate::problem::{Lang, Scene};
use crate::solve::scene::{HitRef, SceneError, SceneSolution, solve_scene_with};
use crate::solve::{Formulas, Solution};

use super::Step;
use super::key::{AnswerKey, Judging, KeyStep};
use super::mistake::{Mistake, hit_values};

/// The scene's own steps, in order.
pub const SCENE_STEPS: [Step; 4] = [Step::FirstHit, Step::T, Step::PointWorld, Step::NormalWorld];

/// A group's steps, in order: its composed matrices and whether the ray meets its box.
pub const GROUP_STEPS: [Step; 3] = [Step::ObjectToWorld, Step::WorldToObject, Step::BoxHit];

/// A scene's answer key: its own steps, and each object's key.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SceneKey {
    /// How decimals are judged.
    pub judging: Judging,
    /// The scene's own steps (the visible hit, its colour).
    pub steps: Vec<KeyStep>,
    /// Each object's key, in the scene's order.
    pub objects: Vec<AnswerKey>,
    /// Each group's steps ([`GROUP_STEPS`]), in the scene's order of groups.
    pub groups: Vec<Vec<KeyStep>>,
    /// Each object's shape, whose words some mistakes take.
    #[serde(skip)]
    pub shapes: Vec<&'static str>,
    /// The visible object (from 0), whose shape words the scene's steps.
    #[serde(skip)]
    pub visible: Option<usize>,
    /// In a lit scene that sees an object, what carries a student's errors forward in its
    /// illumination (`carry_shading`).
    #[serde(skip)]
    pub shade_carry: Option<super::shading::ShadeCarry>,
}

/// The object the slip "nearest centre" takes: the bounded object whose centre (the image
/// of its object-space origin) is nearest the ray's origin, exactly.
fn nearest_centre(s: &SceneSolution<Exact>) -> Option<usize> {
    let distance2 = |o: &Solution<Exact>| {
        let d = o.object_origin_image.sub(&s.ray_origin);
        d.dot(&d)
    };
    (0..s.objects.len())
        .filter(|&k| matches!(s.objects[k].shape.bounds(), Bounds::Bounded { .. }))
        .min_by(|&a, &b| (distance2(&s.objects[a]) - &distance2(&s.objects[b])).sign())
}

impl SceneKey {
    /// The key of a scene: its exact solution, each object's key, and the scene's slips.
    /// Within the exact engine's limits: comparing two objects' values may join their
    /// fields.
    pub fn new(scene: &Scene, judging: Judging, lang: Lang) -> Result<SceneKey, SceneError> {
        crate::exact::within_limits(|| SceneKey::build(scene, judging, lang)).unwrap_or_else(|e| {
            Err(SceneError {
                object: None,
                error: e.into(),
            })
        })
    }

    fn build(scene: &Scene, judging: Judging, lang: Lang) -> Result<SceneKey, SceneError> {
        let s = solve_scene_with::<Exact>(scene, Formulas::Textbook)?;
        let ray = s.world_ray();
        let objects: Vec<AnswerKey> = s
            .objects
            .iter()
            .enumerate()
            .map(|(k, o)| {
                AnswerKey::of_solution(&scene.object_problem(k, ray.clone()), o, judging, lang)
            })
            .collect();
        let tolerance = judging.tolerance;
        let number = |k: usize| Exact::from(k as i64 + 1);
        let visible = s.first_hit.map(|r| r.object);
        let mut first_hit = KeyStep::of_values(
            Step::FirstHit,
            visible.map(number).into_iter().collect(),
            tolerance,
            lang,
        );
        // The visible hit's steps are its object's, with that object's own slips.
        let mut hit_steps: Vec<KeyStep> = [Step::T, Step::PointWorld, Step::NormalWorld]
            .into_iter()
            .map(|step| match visible {
                Some(k) => objects[k]
                    .step(step)
                    .cloned()
                    .expect("every object has the step"),
                None => KeyStep::of_values(step, Vec::new(), tolerance, lang),
            })
            .collect();
        let mut slip = |mistake: Mistake, r: HitRef, hit_steps: &mut Vec<KeyStep>| {
            first_hit.add_mistake(mistake, &[r.object as f64 + 1.0], tolerance);
            let values = hit_values(&s.objects[r.object].hits[r.hit]);
            for entry in hit_steps.iter_mut() {
                if let Some(v) = values.get(&entry.step) {
                    entry.add_mistake(mistake, v, tolerance);
                }
            }
        };
        // The first hit of every other object.
        for (k, o) in s.objects.iter().enumerate() {
            if Some(k) != visible
                && let Some(hit) = o.first_hit
            {
                slip(
                    Mistake::OtherObject,
                    HitRef { object: k, hit },
                    &mut hit_steps,
                );
            }
        }
        if let Some(k) = nearest_centre(&s).filter(|k| Some(*k) != visible)
            && let Some(hit) = s.objects[k].first_hit
        {
            slip(
                Mistake::NearestCentre,
                HitRef { object: k, hit },
                &mut hit_steps,
            );
        }
        // The smallest t of all, kept although it is not positive (the visible object's
        // own negative root is already its key's slip).
        if let Some(&r) = s.order.first()
            && s.t(r).sign() != Ordering::Greater
            && Some(r.object) != visible
        {
            slip(Mistake::SceneNegativeRoot, r, &mut hit_steps);
        }
        let mut steps = vec![first_hit];
        steps.extend(hit_steps);
        match (&s.shading, visible) {
            (Some(sh), Some(k)) => steps.extend(super::shading::shading_key(
                sh,
                &scene.objects[k].material,
                tolerance,
                lang,
            )),
            // A lit scene whose ray sees nothing: its colour is black. (A point seen with no
            // normal, a cone's apex, has no colour to ask.)
            (_, None) if !scene.lights.is_empty() => steps.push(KeyStep::of_values(
                Step::Shade(super::shading::ShadeStep::Colour),
                vec![Exact::from(0); 3],
                tolerance,
                lang,
            )),
            _ => {}
        }
        let shade_carry = match (&s.shading, visible) {
            (Some(sh), Some(k)) => Some(super::shading::ShadeCarry {
                diffuse: scene.objects[k].material.diffuse.to_f64(),
                lights: sh
                    .lights
                    .iter()
                    .map(|l| super::shading::LightCarry {
                        effective: l.effective.each_ref().map(Exact::to_f64),
                        shadowed: l.shadowed,
                    })
                    .collect(),
                colour_is_surface: sh.reflected.is_none() && sh.refracted.is_none(),
            }),
            _ => None,
        };
        Ok(SceneKey {
            judging,
            steps,
            shade_carry,
            groups: group_keys(&s, tolerance, lang),
            objects,
            shapes: s.objects.iter().map(|o| o.shape.name()).collect(),
            visible,
        })
    }
}

/// Each group's key: M(group→world) and its inverse as the groups' section shows them,
/// and whether the ray meets its box, with the slip of a box behind the ray taken as
/// missed.
fn group_keys(s: &SceneSolution<Exact>, tolerance: f64, lang: Lang) -> Vec<Vec<KeyStep>> {
    let rows = |m: &Mat4<Exact>| m.rows.iter().flatten().cloned().collect::<Vec<_>>();
    s.groups
        .iter()
        .map(|b| {
            let mut box_hit = KeyStep::of_values(
                Step::BoxHit,
                vec![Exact::from(i64::from(b.hit))],
                tolerance,
                lang,
            );
            // The whole box behind the origin (min t_max < 0) is met all the same.
            if b.hit
                && let Some(exit) = b.test.as_ref().and_then(|t| t.exit.as_ref())
                && exit.sign() == Ordering::Less
            {
                box_hit.add_mistake(Mistake::BoxBehind, &[0.0], tolerance);
            }
            vec![
                KeyStep::of_values(
                    Step::ObjectToWorld,
                    rows(&b.object_to_world),
                    tolerance,
                    lang,
                ),
                KeyStep::of_values(
                    Step::WorldToObject,
                    rows(&b.world_to_object),
                    tolerance,
                    lang,
                ),
                box_hit,
            ]
        })
        .collect()
}

/// The object a student names (case and spaces aside): its own name, the name the
/// documents give it ("objet 2"), either after its number ("2. sol").
pub(super) fn object_named(scene: &Scene, text: &str, t: &Strings) -> Option<usize> {
    let norm = |s: &str| {
        s.split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
            .to_lowercase()
    };
    let said = norm(text.trim().trim_end_matches('.'));
    (0..scene.objects.len()).find(|&k| {
        let name = crate::document::scene_view::plain_name(scene, k, t);
        let names = [name.clone(), format!("{}. {name}", k + 1)];
        names.iter().any(|n| norm(n) == said)
    })
}
