//! A scene worked out: the ray (given, or the camera's through its pixel), each object met
//! in its own object space exactly as a one-object problem is, and the visible hit — the
//! slides' "plus petite valeur de t" over every object, decided by exact signs in exact
//! mode, with ties between objects kept.
//!
//! It owns the comparison between objects; everything about one object is
//! `solve_object`'s, the one-object correction's.

use std::cmp::Ordering;

use crate::exact::Exact;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::problem::{Ray, Scene, Sight};
use crate::solve::camera::{CameraRay, camera_ray};
use crate::solve::groups::{GroupBox, group_boxes};
use crate::solve::shading::{Media, Shading, point_error, shade};
use crate::solve::world::{Full, Offset, World};
use crate::solve::{Formulas, Solution, SolveError, solve_object, vec3};

/// One hit of one object: the object's index in the scene and the hit's in its `hits`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HitRef {
    /// The object's index in the scene.
    pub object: usize,
    /// The hit's index in the object's `hits`.
    pub hit: usize,
}

/// A scene's worked solution in one precision mode.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneSolution<S> {
    /// The camera's steps, when the ray comes from a camera.
    pub camera: Option<CameraRay<S>>,
    /// The world ray every object is met by.
    pub ray_origin: Vec3<S>,
    /// The world ray's direction.
    pub ray_direction: Vec3<S>,
    /// Each object's whole correction, in the scene's order.
    pub objects: Vec<Solution<S>>,
    /// Every hit of every object by ascending t; equal t keep the scene's order.
    pub order: Vec<HitRef>,
    /// The visible hit: the smallest t > 0 over every object.
    pub first_hit: Option<HitRef>,
    /// The hits of other objects at exactly the visible hit's t (in exact mode; equal
    /// rounded values in a float mode).
    pub ties: Vec<HitRef>,
    /// The colour seen at the visible hit, in a scene with lights.
    pub shading: Option<Shading<S>>,
    /// Each group's box and its test by the world ray, in the scene's order of groups.
    pub groups: Vec<GroupBox<S>>,
    /// The formulas the shapes used.
    pub formulas: Formulas,
}

impl<S: Scalar> SceneSolution<S> {
    /// The t of a hit.
    pub fn t(&self, r: HitRef) -> &S {
        &self.objects[r.object].hits[r.hit].t
    }

    /// The world ray every object was met by, exact, to build each object's own problem
    /// from: in exact mode the ray itself, in a float mode the rounded one read back from
    /// its shortest decimal.
    pub fn world_ray(&self) -> Ray {
        let exact = |v: &Vec3<S>| {
            v.to_array().map(|c| match c.as_exact() {
                Some(e) => e.clone(),
                None => Exact::parse(&format!("{:e}", c.to_f64())).unwrap_or_default(),
            })
        };
        Ray {
            origin: exact(&self.ray_origin),
            direction: exact(&self.ray_direction),
        }
    }
}

/// Why a scene has no solution: the error, and the object it is about (none for the
/// camera or the ray).
#[derive(Clone, Debug, PartialEq)]
pub struct SceneError {
    /// The object the error is about, by its index; none for the camera or the ray.
    pub object: Option<usize>,
    /// The error.
    pub error: SolveError,
}

/// Solves the scene in the precision `S` with the mode's default formulas.
pub fn solve_scene<S: Scalar>(scene: &Scene) -> Result<SceneSolution<S>, SceneError> {
    solve_scene_with(scene, Formulas::default_for::<S>())
}

/// Solves the scene in the precision `S` with the given formulas.
pub fn solve_scene_with<S: Scalar>(
    scene: &Scene,
    formulas: Formulas,
) -> Result<SceneSolution<S>, SceneError> {
    // The comparisons between objects may build a field of their t's roots together.
    crate::exact::within_limits(|| solve_within_limits(scene, formulas)).unwrap_or_else(|e| {
        Err(SceneError {
            object: None,
            error: SolveError::from(e),
        })
    })
}

fn solve_within_limits<S: Scalar>(
    scene: &Scene,
    formulas: Formulas,
) -> Result<SceneSolution<S>, SceneError> {
    let whole = |error| SceneError {
        object: None,
        error,
    };
    if let (true, Some(r)) = (S::EXACT, &scene.read_in_f64) {
        return Err(whole(SolveError::ReadInF64(Box::new(r.clone()))));
    }
    let camera = match &scene.sight {
        Sight::Camera(c) => Some(camera_ray::<S>(c).map_err(|e| whole(super::in_mode::<S>(e)))?),
        Sight::Ray(..) => None,
    };
    let (ray_origin, ray_direction) = match (&camera, &scene.sight) {
        (Some(c), _) => (c.origin.clone(), c.direction.clone()),
        (None, Sight::Ray(ray, _)) => (vec3(&ray.origin), vec3(&ray.direction)),
        (None, Sight::Camera(_)) => unreachable!("a camera's ray was worked above"),
    };
    let groups = group_boxes::<S>(
        scene,
        &crate::geometry::shape::Ray {
            origin: ray_origin.clone(),
            direction: ray_direction.clone(),
        },
    )
    .map_err(whole)?;
    let mut objects = Vec::with_capacity(scene.objects.len());
    for (k, object) in scene.objects.iter().enumerate() {
        let solution = super::checked::<S>(|| {
            solve_object(object, ray_origin.clone(), ray_direction.clone(), formulas)
        })
        .map_err(|error| SceneError {
            object: Some(k),
            error,
        })?;
        objects.push(solution);
    }
    let compare = |a: &HitRef, b: &HitRef| {
        let (ta, tb) = (
            &objects[a.object].hits[a.hit].t,
            &objects[b.object].hits[b.hit].t,
        );
        (ta.clone() - tb).sign()
    };
    let mut order: Vec<HitRef> = objects
        .iter()
        .enumerate()
        .flat_map(|(object, s)| (0..s.hits.len()).map(move |hit| HitRef { object, hit }))
        .collect();
    // A stable sort: equal t stay in the scene's order, so that a tie names the first
    // object written first.
    order.sort_by(compare);
    let first_hit = order
        .iter()
        .copied()
        .find(|r| objects[r.object].hits[r.hit].t.sign() == Ordering::Greater);
    let ties = match first_hit {
        Some(first) => order
            .iter()
            .copied()
            .filter(|r| r.object != first.object && compare(r, &first) == Ordering::Equal)
            .collect(),
        None => Vec::new(),
    };
    let shading = match first_hit {
        // A point with no normal (a cone's apex) cannot be shaded: the correction says so.
        Some(r) if !scene.lights.is_empty() && objects[r.object].hits[r.hit].has_normal() => {
            let hit = &objects[r.object].hits[r.hit];
            let crossings: Vec<usize> = order.iter().map(|c| c.object).collect();
            let at = order.iter().position(|c| *c == r).unwrap_or_default();
            // The world the shading's rays are traced through, prepared once.
            let world =
                World::<S>::new(&scene.objects, &scene.lights, formulas, Offset::ErrorBound)
                    .and_then(|w| w.with_groups(scene))
                    .map_err(whole)?;
            let media = Media::at(&crossings, at, &world);
            let error = point_error(
                &scene.objects[r.object],
                &ray_origin,
                &ray_direction,
                &hit.t,
                formulas,
            );
            Some(
                shade::<S, Full>(
                    &hit.point_world,
                    (&hit.normal_world, hit.face),
                    &ray_direction,
                    r.object,
                    &media,
                    error,
                    &world,
                    scene.depth,
                )
                .map_err(whole)?,
            )
        }
        _ => None,
    };
    Ok(SceneSolution {
        camera,
        ray_origin,
        ray_direction,
        objects,
        order,
        first_hit,
        ties,
        shading,
        groups,
        formulas,
    })
}
