//! The figure beside each correction: a small ray-traced picture of the problem, world space
//! on the left and object space on the right, the same ray hitting the moved object and the
//! unit one at the same t. A scene's figure ([`World`]) shows every object, its camera and
//! lights on the left and the objects the ray meets on the right; [`image`] is the camera's
//! whole picture.
//!
//! It owns the scene taken from a solution (`Scene`), the panels' framing (`camera`), the
//! tracing (`trace`), the marks drawn on top (`draw`) and the PNG. Everything is f32 (glam
//! for the cameras and matrices, the shapes' own intersection at f32), traced row by row on
//! every core, one ray a pixel and 2×2 samples only where a pixel's neighbours see another
//! region (an outline, a cube's edge, a shadow's border; the ground's grid is filtered
//! instead), and deterministic: one problem gives the same bytes on every run, whatever
//! the number of threads.

pub mod camera;
mod draw;
pub mod image;
pub mod raster;
mod trace;

use glam::{Mat4, Vec2, Vec3};
use rayon::prelude::*;

use crate::geometry::scalar::Scalar;
use crate::geometry::shape::{AnyShape, Bounds};
use crate::solve::Solution;
use crate::solve::scene::SceneSolution;
use crate::solve::shading::Shading;

pub use camera::Camera;
use draw::Canvas;
pub use trace::{BACKGROUND, OBJECT};
use trace::{Patch, TracedObject, TracedScene};

/// A colour, RGB in 0..1.
pub type Rgb = [f32; 3];

/// The ray, drawn where it is outside the object.
pub const RAY: Rgb = [0.85, 0.12, 0.12];
/// The intersection points.
pub const HIT: Rgb = [1.0, 0.6, 0.0];
/// The ray's origin.
pub const ORIGIN: Rgb = [0.1, 0.1, 0.1];
/// The normal at the first intersection.
pub const NORMAL: Rgb = [0.05, 0.55, 0.25];
const AXES: Rgb = [0.35, 0.35, 0.38];
/// A scene's camera: its eye and image plane.
pub const CAMERA: Rgb = [0.45, 0.2, 0.6];
/// A light, and a shadow ray that reaches the point.
pub const LIGHT: Rgb = [0.95, 0.75, 0.05];
/// A shadow ray an object blocks.
pub const SHADOW: Rgb = [0.35, 0.35, 0.35];
/// Reflected rays: a lighter red than the ray's.
pub const REFLECTED: Rgb = [0.95, 0.45, 0.35];
/// Refracted rays.
pub const REFRACTED: Rgb = [0.05, 0.6, 0.75];
const LABEL: Rgb = [0.1, 0.1, 0.12];
/// A group's bounding box, drawn faint.
pub const BOX: Rgb = [0.2, 0.35, 0.75];
/// The outline of the hit triangle.
pub const OUTLINE: Rgb = [1.0, 0.85, 0.1];

/// What the figure shows, in f32: the object, the ray in both spaces, the hits.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The object, in f32 for the tracer.
    pub shape: AnyShape<f32>,
    /// M(object→world), in f32.
    pub object_to_world: Mat4,
    /// The world ray's origin.
    pub ray_origin: Vec3,
    /// The world ray's direction.
    pub ray_direction: Vec3,
    /// The ray's origin carried into object space.
    pub ray_origin_object: Vec3,
    /// The ray's direction carried into object space (not normalised).
    pub ray_direction_object: Vec3,
    /// Every intersection's t, ascending.
    pub hits: Vec<f32>,
    /// For each of `hits`, whether it is ahead of the origin (t > 0 by the solver's own
    /// sign, exact in exact mode): a hit, drawn filled, or a root drawn as a ring.
    pub ahead: Vec<bool>,
    /// The index in `hits` of the first hit (the smallest t > 0), if any.
    pub first_hit: Option<usize>,
    /// The unit normals at the first hit.
    pub normal_world: Option<Vec3>,
    /// The object-space unit normal at the first hit.
    pub normal_object: Option<Vec3>,
    /// The corners of the triangle of the first hit, in object space, for a triangle or
    /// a mesh: outlined in both panels.
    pub hit_triangle: Option<[Vec3; 3]>,
}

fn v3<S: Scalar>(v: &crate::geometry::linalg::Vec3<S>) -> Vec3 {
    Vec3::new(
        v.x.to_f64() as f32,
        v.y.to_f64() as f32,
        v.z.to_f64() as f32,
    )
}

/// A matrix of the solver's in f32, for glam.
fn glam_mat<S: Scalar>(m: &crate::geometry::linalg::Mat4<S>) -> Mat4 {
    Mat4::from_cols_array_2d(&std::array::from_fn(|col| {
        std::array::from_fn(|row| m.rows[row][col].to_f64() as f32)
    }))
}

impl Scene {
    /// The figure's view of one precision's solution: its numbers in f32.
    pub fn from_solution<S: Scalar>(s: &Solution<S>) -> Scene {
        let object_to_world = glam_mat(&s.object_to_world);
        let first = s.first_hit.map(|i| &s.hits[i]);
        Scene {
            shape: s.shape.map_scalars(&|x: &S| x.to_f64() as f32),
            object_to_world,
            ray_origin: v3(&s.ray_origin),
            ray_direction: v3(&s.ray_direction),
            ray_origin_object: v3(&s.ray_object.origin),
            ray_direction_object: v3(&s.ray_object.direction),
            hits: s.hits.iter().map(|h| h.t.to_f64() as f32).collect(),
            ahead: s
                .hits
                .iter()
                .map(|h| h.t.sign() == std::cmp::Ordering::Greater)
                .collect(),
            first_hit: s.first_hit,
            normal_world: first
                .filter(|h| h.has_normal())
                .map(|h| v3(&h.normal_world)),
            normal_object: first
                .filter(|h| h.has_normal())
                .map(|h| v3(&h.normal_object)),
            hit_triangle: first
                .and_then(|h| s.shape.triangle_corners(h.face))
                .map(|c| c.each_ref().map(v3)),
        }
    }

    /// Where the drawn segment of the ray ends: past the last hit, or past the point of
    /// closest approach to the object's centre when it misses.
    pub fn ray_end(&self) -> f32 {
        let v = self.ray_direction_object;
        let closest = (-self.ray_origin_object.dot(v) / v.length_squared()).max(0.0);
        let last = self.hits.iter().copied().fold(closest, f32::max);
        // Half a unit radius past it, in object space where the object has size 1.
        last + 0.6 / v.length().max(1e-12)
    }
}

/// What a scene's figure shows: every object (each a [`Scene`] of its own, met by the same
/// world ray), which one holds the visible hit, and the camera when the ray comes from one.
#[derive(Clone, Debug, PartialEq)]
pub struct World {
    /// Each object's own view, in the scene's order.
    pub objects: Vec<Scene>,
    /// The object of the visible hit (its own `first_hit` is that hit).
    pub visible: Option<usize>,
    /// The camera, when the ray comes from one: its eye, image plane and pixel.
    pub camera: Option<CameraMarks>,
    /// The lights, with the shadow ray from the visible point to each.
    pub lights: Vec<LightMark>,
    /// The reflected and refracted rays followed from the visible point, and from each
    /// point they see.
    pub bounces: Vec<BounceMark>,
    /// The groups' bounded boxes, drawn faint in the world panel.
    pub boxes: Vec<BoxMark>,
}

/// A group's box in the world: its 8 corners (corner k takes the maximum along x, y, z
/// for bits 1, 2, 4 of k), carried by M(group→world), and whether the ray meets it.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxMark {
    /// The box's 8 corners in the world.
    pub corners: [Vec3; 8],
    /// Whether the world ray meets the box.
    pub hit: bool,
}

impl BoxMark {
    /// Its 12 edges, each between two corners that differ along one axis.
    pub fn edges(&self) -> impl Iterator<Item = (Vec3, Vec3)> + '_ {
        (0..8usize).flat_map(move |k| {
            [1usize, 2, 4]
                .into_iter()
                .filter(move |bit| k & bit == 0)
                .map(move |bit| (self.corners[k], self.corners[k | bit]))
        })
    }
}

/// A reflected or refracted ray drawn in the world panel: from the point it leaves to the
/// point it sees, or along its direction when it sees nothing.
#[derive(Clone, Debug, PartialEq)]
pub struct BounceMark {
    /// The point the ray leaves.
    pub from: Vec3,
    /// Its direction.
    pub direction: Vec3,
    /// The point it sees, if it sees one.
    pub to: Option<Vec3>,
    /// A refracted ray (else a reflected one).
    pub refracted: bool,
}

/// The followed rays of a shading and of the shadings they reach, depth first.
fn bounce_marks<S: Scalar>(sh: &Shading<S>, out: &mut Vec<BounceMark>) {
    let followed = [
        (false, sh.reflected.as_deref()),
        (true, sh.refracted.as_ref().and_then(|r| r.ray.as_ref())),
    ];
    for (refracted, ray) in followed {
        let Some(ray) = ray.filter(|r| r.followed) else {
            continue;
        };
        out.push(BounceMark {
            from: v3(&sh.point),
            direction: v3(&ray.direction),
            to: ray.shading.as_ref().map(|next| v3(&next.point)),
            refracted,
        });
        if let Some(next) = &ray.shading {
            bounce_marks(next, out);
        }
    }
}

/// A light drawn in the world panel, and its shadow ray from the visible point: whether
/// an object hides it.
#[derive(Clone, Debug, PartialEq)]
pub struct LightMark {
    /// The light's position.
    pub position: Vec3,
    /// The visible point the shadow ray leaves.
    pub from: Vec3,
    /// Whether some object stands between the point and the light.
    pub shadowed: bool,
}

/// The camera of a scene, drawn in the world panel: its eye, the corners of its image
/// plane (at distance 1) and the worked pixel's centre, in the world.
#[derive(Clone, Debug, PartialEq)]
pub struct CameraMarks {
    /// The eye (the camera's `from`).
    pub eye: Vec3,
    /// The image plane's corners at distance 1.
    pub corners: [Vec3; 4],
    /// The worked pixel's centre on the image plane.
    pub pixel: Vec3,
}

impl World {
    /// A scene's figure, from its solution in any precision.
    pub fn from_scene<S: Scalar>(s: &SceneSolution<S>) -> World {
        let mut objects: Vec<Scene> = s.objects.iter().map(Scene::from_solution).collect();
        // Only the visible hit is kept: another object's own first hit is drawn as a hit.
        for (k, o) in objects.iter_mut().enumerate() {
            if s.first_hit.is_none_or(|f| f.object != k) {
                o.first_hit = None;
                o.normal_world = None;
                o.normal_object = None;
                o.hit_triangle = None;
            }
        }
        let boxes = s
            .groups
            .iter()
            .filter_map(|g| {
                let [lo, hi] = g.bounds.as_ref()?;
                let (lo, hi) = (v3(lo), v3(hi));
                let to_world = glam_mat(&g.object_to_world);
                let corners = std::array::from_fn(|k| {
                    to_world.transform_point3(Vec3::new(
                        if k & 1 == 0 { lo.x } else { hi.x },
                        if k & 2 == 0 { lo.y } else { hi.y },
                        if k & 4 == 0 { lo.z } else { hi.z },
                    ))
                });
                Some(BoxMark {
                    corners,
                    hit: g.hit,
                })
            })
            .collect();
        World {
            objects,
            boxes,
            visible: s.first_hit.map(|f| f.object),
            lights: s.shading.as_ref().map_or_else(Vec::new, |sh| {
                sh.lights
                    .iter()
                    .map(|l| LightMark {
                        position: v3(&l.position),
                        from: v3(&sh.point),
                        shadowed: l.shadowed,
                    })
                    .collect()
            }),
            bounces: s.shading.as_ref().map_or_else(Vec::new, |sh| {
                let mut out = Vec::new();
                bounce_marks(sh, &mut out);
                out
            }),
            camera: s.camera.as_ref().map(|c| {
                let to_world = glam_mat(&c.view_inverse);
                let (w, h) = (c.half_width.to_f64() as f32, c.half_height.to_f64() as f32);
                let corner =
                    |x: f32, y: f32| to_world.transform_point3(Vec3::new(x * w, y * h, -1.0));
                CameraMarks {
                    eye: v3(&c.origin),
                    corners: [
                        corner(1.0, 1.0),
                        corner(-1.0, 1.0),
                        corner(-1.0, -1.0),
                        corner(1.0, -1.0),
                    ],
                    pixel: v3(&c.pixel_world),
                }
            }),
        }
    }

    /// A one-object problem's figure.
    pub fn single(scene: Scene) -> World {
        World {
            visible: scene.first_hit.map(|_| 0),
            objects: vec![scene],
            camera: None,
            lights: Vec::new(),
            bounces: Vec::new(),
            boxes: Vec::new(),
        }
    }

    /// The objects drawn in object space: each one the ray meets, or only the visible
    /// one when more than three are met.
    pub fn object_panels(&self) -> Vec<usize> {
        let met: Vec<usize> = (0..self.objects.len())
            .filter(|&k| !self.objects[k].hits.is_empty())
            .collect();
        match (met.len(), self.visible) {
            (0, _) => vec![self.visible.unwrap_or(0)],
            (1..=3, _) => met,
            (_, Some(k)) => vec![k],
            (_, None) => vec![met[0]],
        }
    }
}

/// The words of a figure, in the document's language: the panels' names and the legend.
#[derive(Clone, Debug, PartialEq)]
pub struct Labels {
    /// The world panel's name.
    pub world: String,
    /// The object panel's name.
    pub object: String,
    /// An object panel of a scene: "Objet NUMBER".
    pub object_number: String,
    /// The ray's origin.
    pub origin: String,
    /// The ray.
    pub ray: String,
    /// The faint part of a ray: where an object hides it (inside it, or behind it).
    pub hidden: String,
    /// The normal at the kept hit.
    pub normal: String,
    /// After the kept hit's t, and after a root that is not a hit (t ≤ 0).
    pub kept: String,
    /// After a root that is not a hit (t ≤ 0).
    pub rejected: String,
    /// A group's bounding box, and the outline of the hit triangle.
    pub group_box: String,
    /// The outline of the hit triangle.
    pub hit_triangle: String,
    /// A scene's camera (its eye and image plane), a light with its shadow ray, a
    /// shadow ray an object blocks, a reflected and a refracted ray.
    pub camera: String,
    /// A light with its shadow ray.
    pub light: String,
    /// A shadow ray an object blocks.
    pub shadowed: String,
    /// A reflected ray.
    pub reflected: String,
    /// A refracted ray.
    pub refracted: String,
    /// The decimal mark of the values: ',' in French.
    pub decimal_comma: bool,
}

impl Default for Labels {
    /// The English labels.
    fn default() -> Labels {
        Labels {
            world: "World space".into(),
            object: "Object space".into(),
            object_number: "Object NUMBER".into(),
            origin: "ray origin".into(),
            ray: "ray".into(),
            hidden: "ray hidden".into(),
            normal: "normal (world)".into(),
            kept: "(kept)".into(),
            rejected: "(rejected)".into(),
            group_box: "group box".into(),
            hit_triangle: "hit triangle".into(),
            camera: "camera".into(),
            light: "light".into(),
            shadowed: "shadow ray blocked".into(),
            reflected: "reflected".into(),
            refracted: "refracted".into(),
            decimal_comma: false,
        }
    }
}

/// A value for the legend: 4 significant figures, positional from 10⁻³ to 10⁵.
fn legend_value(t: f32, decimal_comma: bool) -> String {
    let a = t.abs();
    let text = if a == 0.0 || (1e-3..1e5).contains(&a) {
        let decimals = if a == 0.0 {
            0
        } else {
            (3 - a.log10().floor() as i32).max(0) as usize
        };
        format!("{t:.decimals$}")
    } else {
        format!("{t:.3e}")
    };
    if decimal_comma {
        text.replace('.', ",")
    } else {
        text
    }
}

/// One panel of a figure: where it sits and the camera that made it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Panel {
    /// Its left edge, in pixels.
    pub x: u32,
    /// The camera that drew it.
    pub camera: Camera,
}

/// A rendered figure: RGB bytes row by row, and its panels (world, then one per object
/// drawn in object space).
pub struct Figure {
    /// In pixels.
    pub width: u32,
    /// In pixels.
    pub height: u32,
    /// The pixels, 3 bytes (RGB) each, row by row from the top left.
    pub rgb: Vec<u8>,
    /// The panels, left to right.
    pub panels: Vec<Panel>,
    /// What the legend names, in its words: the marks, then the hits (nothing without a
    /// legend band).
    pub legend: Vec<String>,
    /// How many camera rays were traced: one a pixel, and four more on each pixel at an
    /// edge between regions (the figure's cost, for its rays per second).
    pub camera_rays: u64,
    /// The axes' names as placed, each with its box [x, y, width, height] in pixels:
    /// beside its arrow, on a side where it covers no object when there is one.
    pub labels: Vec<(String, [f32; 4])>,
}

impl Figure {
    /// The colour of the pixel at column `x`, row `y` from the top left.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let i = ((y * self.width + x) * 3) as usize;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// The figure as a PNG file.
    pub fn png(&self) -> Vec<u8> {
        raster::png_bytes(self.width, self.height, &self.rgb)
    }
}

/// A "nice" grid step near `x`: 1, 2 or 5 times a power of ten.
fn nice_step(x: f32) -> f32 {
    let p = 10f32.powf(x.max(1e-6).log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|k| k * p)
        .find(|s| *s >= x)
        .unwrap_or(10.0 * p)
}

/// A root drawn on the ray: its t, whether it is the kept hit (a large disc), whether it
/// is not a hit at all (t ≤ 0, a ring).
#[derive(Clone, Copy)]
struct Mark {
    t: f32,
    kept: bool,
    hollow: bool,
}

/// One panel's content, in the panel's own space.
struct PanelScene {
    traced: TracedScene,
    ray_origin: Vec3,
    ray_direction: Vec3,
    /// Where the drawn ray ends (a t).
    end: f32,
    /// The roots drawn on the ray.
    hits: Vec<Mark>,
    /// The normal drawn at the kept hit.
    normal: Option<Vec3>,
    /// The camera of a scene, in the world panel.
    camera: Option<CameraMarks>,
    /// The lights and their shadow rays, in the world panel.
    lights: Vec<LightMark>,
    /// The reflected and refracted rays, in the world panel.
    bounces: Vec<BounceMark>,
    /// The groups' boxes, in the world panel.
    boxes: Vec<BoxMark>,
    /// The hit triangle, in the panel's space.
    outline: Option<[Vec3; 3]>,
    /// Points the camera must frame.
    frame: Vec<Vec3>,
    label: String,
}

/// The patch of an unbounded shape the figure shows: centred where the ray meets it (or
/// the foot of the ray's origin), wide enough to read as a plane.
fn patch(scene: &Scene, extent: f32) -> Option<Patch> {
    let Bounds::Planar { point, normal } = scene.shape.bounds() else {
        return None;
    };
    let (point, normal) = (Vec3::from(point), Vec3::from(normal));
    let o = scene.ray_origin_object;
    let center = match scene.first_hit.or((!scene.hits.is_empty()).then_some(0)) {
        Some(i) => o + scene.ray_direction_object * scene.hits[i],
        None => o - normal * (o - point).dot(normal),
    };
    let u = normal.any_orthonormal_vector();
    Some(Patch {
        center,
        u,
        v: normal.cross(u),
        half: extent,
    })
}

/// One object as a panel traces it (moved by `to_world`), and the points that frame it.
fn traced_object(scene: &Scene, to_world: Mat4, frame: &mut Vec<Vec3>) -> TracedObject {
    // The extent of a plane patch: the ray's extent in object space.
    let span = (scene.ray_direction_object * scene.ray_end()).length();
    let patch = patch(scene, (0.6 * span).max(1.5));
    traced(scene, to_world, patch, frame)
}

/// One object moved by `to_world`, an unbounded shape cut to `patch` when there is one.
fn traced(
    scene: &Scene,
    to_world: Mat4,
    patch: Option<Patch>,
    frame: &mut Vec<Vec3>,
) -> TracedObject {
    let bounds = scene.shape.bounds();
    match (bounds, patch) {
        (Bounds::Bounded { min, max, .. }, _) => {
            for k in 0..8 {
                let corner = Vec3::new(
                    if k & 1 == 0 { min[0] } else { max[0] },
                    if k & 2 == 0 { min[1] } else { max[1] },
                    if k & 4 == 0 { min[2] } else { max[2] },
                );
                frame.push(to_world.transform_point3(corner));
            }
        }
        (Bounds::Planar { .. }, Some(p)) => {
            for (a, b) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                frame.push(to_world.transform_point3(p.center + (p.u * a + p.v * b) * p.half));
            }
        }
        // A whole plane, in the camera's image: nothing to frame.
        (Bounds::Planar { .. }, None) => {}
    }
    let bound = match bounds {
        // |M·x| ≤ ‖M‖_F·|x|: the Frobenius norm of the linear part bounds the radius.
        Bounds::Bounded { min, max, radius } => {
            let linear = glam::Mat3::from_mat4(to_world);
            let frobenius2 = linear.x_axis.length_squared()
                + linear.y_axis.length_squared()
                + linear.z_axis.length_squared();
            let center = (Vec3::from(min) + Vec3::from(max)) * 0.5;
            Some((
                to_world.transform_point3(center),
                frobenius2 * radius * radius * 1.0001,
            ))
        }
        Bounds::Planar { .. } => None,
    };
    TracedObject::new(
        scene.shape.clone(),
        to_world,
        to_world.inverse(),
        patch,
        bound,
    )
}

/// The roots an object's ray carries, with the kept one marked.
fn hit_marks(scene: &Scene, kept: bool) -> Vec<Mark> {
    scene
        .hits
        .iter()
        .zip(&scene.ahead)
        .enumerate()
        .map(|(k, (&t, &ahead))| Mark {
            t,
            kept: kept && Some(k) == scene.first_hit,
            hollow: !ahead,
        })
        .collect()
}

/// The world panel: every object, the ray to past the visible hit, and the camera.
fn world_panel(world: &World, label: &str) -> PanelScene {
    let first = &world.objects[world.visible.unwrap_or(0)];
    let (origin, direction) = (first.ray_origin, first.ray_direction);
    let end = match world.visible {
        Some(k) => world.objects[k].ray_end(),
        None => world.objects.iter().map(Scene::ray_end).fold(0.0, f32::max),
    };
    let mut frame = vec![origin, origin + direction * end];
    let objects = world
        .objects
        .iter()
        .map(|o| traced_object(o, o.object_to_world, &mut frame))
        .collect();
    if let Some(c) = &world.camera {
        frame.push(c.eye);
        frame.extend(c.corners);
    }
    frame.extend(world.lights.iter().map(|l| l.position));
    frame.extend(world.bounces.iter().filter_map(|b| b.to));
    let mut hits = Vec::new();
    for (k, o) in world.objects.iter().enumerate() {
        hits.extend(hit_marks(o, Some(k) == world.visible));
    }
    let mut marks = vec![origin];
    marks.extend(hits.iter().map(|h: &Mark| origin + direction * h.t));
    marks.extend(world.lights.iter().map(|l| l.position));
    marks.extend(world.camera.iter().map(|c| c.eye));
    for b in &world.bounces {
        marks.push(b.from);
        marks.extend(b.to);
    }
    PanelScene {
        traced: ground_and_light(objects, &frame, &marks),
        ray_origin: origin,
        ray_direction: direction,
        end,
        hits,
        normal: world.visible.and_then(|k| world.objects[k].normal_world),
        camera: world.camera.clone(),
        lights: world.lights.clone(),
        bounces: world.bounces.clone(),
        boxes: world.boxes.clone(),
        outline: world.visible.and_then(|k| {
            let o = &world.objects[k];
            o.hit_triangle
                .map(|c| c.map(|p| o.object_to_world.transform_point3(p)))
        }),
        frame,
        label: label.to_owned(),
    }
}

/// An object panel: the unit object, the ray carried into its space.
fn object_panel(scene: &Scene, kept: bool, label: &str) -> PanelScene {
    let (origin, direction) = (scene.ray_origin_object, scene.ray_direction_object);
    let end = scene.ray_end();
    let mut frame = vec![origin, origin + direction * end];
    let object = traced_object(scene, Mat4::IDENTITY, &mut frame);
    let hits = hit_marks(scene, kept);
    let mut marks = vec![origin];
    marks.extend(hits.iter().map(|h| origin + direction * h.t));
    PanelScene {
        traced: ground_and_light(vec![object], &frame, &marks),
        ray_origin: origin,
        ray_direction: direction,
        end,
        hits,
        normal: if kept { scene.normal_object } else { None },
        camera: None,
        lights: Vec::new(),
        bounces: Vec::new(),
        boxes: Vec::new(),
        outline: if kept { scene.hit_triangle } else { None },
        frame,
        label: label.to_owned(),
    }
}

/// The ground under what `frame` spans, its grid, and the light. A horizontal plane
/// under the marks the panel shows (`marks`: the ray's origin, its hits, lights, the
/// camera's eye, the bounces) and under every other object's centre is a floor: it is
/// the ground itself, drawn at its height with the grid and the other objects' shadows,
/// not a patch floating over a ground of its own with its own shadow under it. What lies
/// under a floor (the ray past it, an object's part sunk in it) is hidden by it, as it is
/// in the scene.
fn ground_and_light(mut objects: Vec<TracedObject>, frame: &[Vec3], marks: &[Vec3]) -> TracedScene {
    let (lo, hi) = frame.iter().fold(
        (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let radius = (hi - lo).length() * 0.5;
    let lowest = marks
        .iter()
        .copied()
        .chain(
            objects
                .iter()
                .filter_map(|o| o.bound.map(|(centre, _)| centre)),
        )
        .map(|p| p.y)
        .fold(f32::MAX, f32::min);
    let floor = objects
        .iter()
        .enumerate()
        .filter_map(|(k, o)| o.horizontal_plane().map(|y| (k, y)))
        .filter(|(_, y)| *y <= lowest + 1e-4 * radius.max(1.0))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let ground_y = match floor {
        Some((k, y)) => {
            objects.remove(k);
            y
        }
        None => lo.y - 0.12 * radius,
    };
    TracedScene {
        objects,
        ground_y,
        grid_step: nice_step(radius / 3.0),
        light: Vec3::new(-0.45, 1.0, 0.6).normalize(),
    }
}

/// The height of the legend band under the panels, for a figure `height` pixels high:
/// two rows of text at the figure's [`legend_scale`] (24 pixels a unit of scale, 30 at
/// the smallest), so that the legend is kept at every size and grows with the figure.
fn legend_height(height: u32) -> u32 {
    match legend_scale(height) {
        1 => 30,
        scale => 24 * scale as u32,
    }
}

/// The text scale of a figure's legend: 2 at the default 360 pixels high, 1 under 270,
/// 4 at 720, up to 8.
fn legend_scale(height: u32) -> i64 {
    text_scale(height as f32 / 360.0)
}

/// The text scale for a drawing `size` times the default (a 360-pixel panel): 9 pixels a
/// unit, twice the size at the default.
fn text_scale(size: f32) -> i64 {
    (2.0 * size).round().clamp(1.0, 8.0) as i64
}

/// Renders the two panels side by side, `width`×`height` pixels in all, the legend in a
/// band under them.
pub fn render(scene: &Scene, width: u32, height: u32, labels: &Labels) -> Figure {
    render_world(&World::single(scene.clone()), width, height, labels)
}

/// Renders a scene's figure: the world panel on the left, the objects in object space on
/// the right (side by side, one per object of [`World::object_panels`]), the legend of the
/// visible object's hits under them.
pub fn render_world(world: &World, width: u32, height: u32, labels: &Labels) -> Figure {
    let panel_width = (width / 2).max(16);
    let height = height.max(16);
    let width = panel_width * 2;
    // The legend under panels at least twice its height; none under a figure too small.
    let band = Some(legend_height(height))
        .filter(|&b| 3 * b <= height)
        .unwrap_or(0);
    let panel_height = height - band;
    let mut canvas = Canvas::new(width, height, BACKGROUND);
    let mut panels = Vec::new();
    let p = world_panel(world, &labels.world);
    // A scene whose ray bounces (a mirror, glass) is seen from the side its ray comes
    // from, so that what the bounce reaches shows: from behind when the ray starts on the
    // far side (−z) of what the panel frames.
    let centre = p.frame.iter().fold(Vec3::ZERO, |sum, q| sum + *q) / p.frame.len() as f32;
    let camera = if !world.bounces.is_empty() && p.ray_origin.z < centre.z {
        Camera::framing_from_behind(&p.frame, panel_width, panel_height)
    } else {
        Camera::framing(&p.frame, panel_width, panel_height)
    };
    let (mut ray_hidden, mut camera_rays) = draw_panel(&mut canvas, &p, &camera, 0);
    panels.push(Panel { x: 0, camera });
    let shown = world.object_panels();
    let each = panel_width / shown.len() as u32;
    for (n, &k) in shown.iter().enumerate() {
        // Side by side the panels are narrow: each is named by its object alone.
        let label = if world.objects.len() > 1 {
            labels.object_number.replace("NUMBER", &(k + 1).to_string())
        } else {
            labels.object.clone()
        };
        let p = object_panel(&world.objects[k], Some(k) == world.visible, &label);
        let x = panel_width + n as u32 * each;
        let camera = Camera::framing(&p.frame, each, panel_height);
        let (hidden, rays) = draw_panel(&mut canvas, &p, &camera, x);
        ray_hidden |= hidden;
        camera_rays += rays;
        panels.push(Panel { x, camera });
    }
    for panel in &panels[1..] {
        canvas.segment(
            Vec2::new(panel.x as f32, 0.0),
            Vec2::new(panel.x as f32, panel_height as f32),
            1.0,
            AXES,
            0.6,
        );
    }
    let mut legend = Vec::new();
    if band > 0 {
        let scene = &world.objects[world.visible.unwrap_or(shown[0])];
        let drawn = Drawn {
            ray_hidden,
            boxes: !world.boxes.is_empty(),
            outline: scene.hit_triangle.is_some(),
            camera: world.camera.is_some(),
            lights: !world.lights.is_empty(),
            shadowed: world.lights.iter().any(|l| l.shadowed),
            reflected: world.bounces.iter().any(|b| !b.refracted),
            refracted: world.bounces.iter().any(|b| b.refracted),
        };
        legend = draw_legend(&mut canvas, scene, labels, drawn, (panel_height, band));
    }
    let rgb = canvas
        .pixels
        .iter()
        .flat_map(|p| p.map(|c| (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8))
        .collect();
    Figure {
        width,
        height,
        rgb,
        panels,
        legend,
        camera_rays,
        labels: canvas.labels,
    }
}

/// What the panels drew that the legend names only when it is there.
#[derive(Clone, Copy)]
struct Drawn {
    /// A part of a ray drawn faint.
    ray_hidden: bool,
    /// A group's box.
    boxes: bool,
    /// The hit triangle's outline.
    outline: bool,
    /// The camera, lights, a blocked shadow ray, reflected and refracted rays.
    camera: bool,
    lights: bool,
    shadowed: bool,
    reflected: bool,
    refracted: bool,
}

/// The legend band: what each mark is, and the hits with their t, in two rows.
/// Returns what it names, row by row: the marks, then the hits.
fn draw_legend(
    canvas: &mut Canvas,
    scene: &Scene,
    labels: &Labels,
    drawn: Drawn,
    (top, band): (u32, u32),
) -> Vec<String> {
    let width = canvas.width as f32;
    canvas.segment(
        Vec2::new(0.0, top as f32),
        Vec2::new(width, top as f32),
        1.0,
        AXES,
        0.6,
    );
    // Two rows, each half the band, a quarter of a row above the first.
    let row = |k: u32| top as f32 + band as f32 * (0.125 + 0.42 * k as f32);
    type Mark<'a> = Box<dyn Fn(&mut Canvas, Vec2, f32) + 'a>;
    // A mark of the legend, 20 units long at scale u: a line, or an arrow.
    let line = |width: f32, colour: Rgb, alpha: f32| -> Mark<'static> {
        Box::new(move |c: &mut Canvas, at: Vec2, u: f32| {
            let half = Vec2::X * (10.0 * u);
            c.segment(at - half, at + half, width * u, colour, alpha)
        })
    };
    let arrow = |width: f32, colour: Rgb| -> Mark<'static> {
        Box::new(move |c: &mut Canvas, at: Vec2, u: f32| {
            let half = Vec2::X * (10.0 * u);
            c.arrow(at - half, at + half, width * u, 8.0 * u, colour)
        })
    };
    // Row 1: the marks.
    let mut marks: Vec<(String, Mark)> = vec![
        (
            labels.origin.clone(),
            Box::new(|c: &mut Canvas, at: Vec2, u: f32| c.disc(at, 4.5 * u, ORIGIN)),
        ),
        (labels.ray.clone(), line(2.5, RAY, 1.0)),
    ];
    if drawn.ray_hidden {
        marks.push((labels.hidden.clone(), line(2.5, RAY, 0.3)));
    }
    // The normal is drawn at the kept hit only: no hit (or no normal there), no normal in
    // the legend.
    if scene.first_hit.is_some() && scene.normal_world.is_some() {
        marks.push((labels.normal.clone(), arrow(2.5, NORMAL)));
    }
    if drawn.camera {
        marks.push((
            labels.camera.clone(),
            Box::new(|c: &mut Canvas, at: Vec2, u: f32| {
                let half = Vec2::X * (10.0 * u);
                c.segment(at - half, at + half, 1.5 * u, CAMERA, 1.0);
                c.disc(at - half, 4.0 * u, CAMERA);
            }),
        ));
    }
    if drawn.lights {
        marks.push((
            labels.light.clone(),
            Box::new(|c: &mut Canvas, at: Vec2, u: f32| {
                let bulb = at + Vec2::X * (6.0 * u);
                c.segment(at - Vec2::X * (10.0 * u), bulb, 1.5 * u, LIGHT, 1.0);
                c.disc(bulb, 4.5 * u, LIGHT);
            }),
        ));
    }
    if drawn.shadowed {
        marks.push((labels.shadowed.clone(), line(1.5, SHADOW, 1.0)));
    }
    for (shown, label, colour) in [
        (drawn.reflected, &labels.reflected, REFLECTED),
        (drawn.refracted, &labels.refracted, REFRACTED),
    ] {
        if shown {
            marks.push((label.clone(), arrow(2.0, colour)));
        }
    }
    if drawn.outline {
        marks.push((labels.hit_triangle.clone(), line(2.0, OUTLINE, 1.0)));
    }
    if drawn.boxes {
        marks.push((labels.group_box.clone(), line(1.0, BOX, 0.55)));
    }
    // Row 2: the hits, t₁ and t₂ (or t), the kept one large, a root t ≤ 0 hollow.
    let hits: Vec<(String, Mark)> = hit_legend(scene, labels)
        .into_iter()
        .map(|h| {
            let (kept, hollow) = (h.kept, h.hollow);
            let mark: Mark = Box::new(move |c: &mut Canvas, at: Vec2, u: f32| {
                hit_mark(c, at, if kept { 6.0 } else { 4.5 } * u, hollow)
            });
            (h.text, mark)
        })
        .collect();
    let rows = [marks, hits];
    let texts: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|(t, _)| t.clone()).collect())
        .collect();
    // The text as large as the figure's, where every row fits; its marks and gaps with it.
    let (scale, fitted) = fit_legend(&texts, width, legend_scale(canvas.height));
    let u = scale as f32 / 2.0;
    let glyph = 8.0 * scale as f32;
    let mut named = Vec::new();
    for (k, (entries, texts)) in rows.iter().zip(fitted).enumerate() {
        let y = row(k as u32);
        let mut x = LEGEND_MARGIN * u;
        for ((_, mark), text) in entries.iter().zip(texts) {
            mark(canvas, Vec2::new(x + 10.0 * u, y + 8.0 * u), u);
            let text_y = y + 8.0 * u - glyph * 0.5;
            canvas.text((x + 26.0 * u) as i64, text_y as i64, &text, scale, LABEL);
            x += entry_width(&text, scale);
            named.push(text);
        }
    }
    named
}

/// The left margin of a legend row, and the gap after each entry, in pixels.
const LEGEND_MARGIN: f32 = 10.0;
const LEGEND_GAP: f32 = 22.0;

/// The width of one legend entry with its gap to the next: its mark, its text at `scale`.
fn entry_width(text: &str, scale: i64) -> f32 {
    let u = scale as f32 / 2.0;
    (26.0 + LEGEND_GAP) * u + draw::text_width(text, scale)
}

/// The legend's text scale and its rows' texts as drawn: the labels at scale 2 where the
/// band allows it (`largest`) and every row fits the figure's width, else at scale 1, and
/// at scale 1 the longest label shortened (ending in "..") until its row fits (a teacher's
/// catalogue may name a mark at any length).
fn fit_legend(rows: &[Vec<String>], width: f32, largest: i64) -> (i64, Vec<Vec<String>>) {
    let row_width = |row: &[String], scale: i64| {
        let u = scale as f32 / 2.0;
        (LEGEND_MARGIN - LEGEND_GAP) * u + row.iter().map(|t| entry_width(t, scale)).sum::<f32>()
    };
    if let Some(scale) = (2..=largest)
        .rev()
        .find(|&s| rows.iter().all(|r| row_width(r, s) <= width))
    {
        return (scale, rows.to_vec());
    }
    let fitted = rows
        .iter()
        .map(|row| {
            let mut row = row.clone();
            while row_width(&row, 1) > width {
                let Some(longest) = row
                    .iter_mut()
                    .filter(|t| t.chars().count() > 5)
                    .max_by_key(|t| t.chars().count())
                else {
                    break;
                };
                let keep = longest.chars().count() - 3;
                *longest = longest.chars().take(keep).collect::<String>() + "..";
            }
            row
        })
        .collect();
    (1, fitted)
}

/// One hit in the legend: its text, whether it is the kept one, whether it is a root
/// that is not a hit (t ≤ 0, drawn hollow).
#[derive(Clone, Debug, PartialEq)]
pub struct HitLegend {
    /// The hit's text in the legend.
    pub text: String,
    /// It is the kept hit.
    pub kept: bool,
    /// It is a root that is not a hit (t ≤ 0), drawn hollow.
    pub hollow: bool,
}

/// The legend's hits: `t1 = 1,735 (retenu)`, `t2 = 4,265` (or `t = …` for one).
pub fn hit_legend(scene: &Scene, labels: &Labels) -> Vec<HitLegend> {
    let named = scene.hits.len() > 1;
    scene
        .hits
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let kept = Some(k) == scene.first_hit;
            let hollow = !scene.ahead[k];
            let name = if named {
                format!("t{}", k + 1)
            } else {
                "t".to_owned()
            };
            let mut text = format!("{name} = {}", legend_value(*t, labels.decimal_comma));
            if kept {
                text = format!("{text} {}", labels.kept);
            } else if hollow {
                text = format!("{text} {}", labels.rejected);
            }
            HitLegend { text, kept, hollow }
        })
        .collect()
}

/// A hit's mark: a filled disc, or a ring for a root that is not a hit (t ≤ 0).
fn hit_mark(canvas: &mut Canvas, at: Vec2, radius: f32, hollow: bool) {
    canvas.disc(at, radius + 1.5, ORIGIN);
    canvas.disc(at, radius, HIT);
    if hollow {
        canvas.disc(at, radius - 2.0, BACKGROUND);
    }
}

/// The 2×2 sample offsets within a pixel.
const SAMPLES: [(f32, f32); 4] = [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)];

/// Draws one panel; whether a part of its ray is hidden by an object (drawn faint).
fn draw_panel(canvas: &mut Canvas, p: &PanelScene, camera: &Camera, x0: u32) -> (bool, u64) {
    let (w, h) = (camera.width as usize, camera.height as usize);
    // A sample at (x, y) whose footprint reaches `spread` pixels across and down.
    let sample = |x: f32, y: f32, spread: f32| {
        let toward = camera.toward(x, y);
        let ray = trace::CameraRay {
            origin: camera.eye,
            direction: toward.normalize(),
            across: camera.toward(x + spread, y),
            down: camera.toward(x, y + spread),
        };
        p.traced.shade(&ray)
    };
    // One sample at each pixel's centre, rows on every core; then the 2×2 samples only
    // where a centre sees another region than a neighbour's (an outline, a cube's edge, a
    // shadow's border), so that smooth shading and the filtered grid cost one ray a pixel.
    // Each pixel's colour depends on its own rays only: the bytes do not depend on the
    // number of threads.
    let mut centres = vec![(BACKGROUND, trace::Region::Background); w * h];
    centres.par_chunks_mut(w).enumerate().for_each(|(y, row)| {
        for (x, c) in row.iter_mut().enumerate() {
            *c = sample(x as f32 + 0.5, y as f32 + 0.5, 1.0);
        }
    });
    let region = |x: usize, y: usize| centres[y * w + x].1;
    let left = x0 as usize;
    let edge_pixels: u64 = canvas
        .pixels
        .par_chunks_mut(canvas.width as usize)
        .take(h)
        .enumerate()
        .map(|(y, row)| {
            let mut edges = 0;
            for (x, pixel) in row[left..left + w].iter_mut().enumerate() {
                let here = region(x, y);
                let edge = (x > 0 && region(x - 1, y) != here)
                    || (x + 1 < w && region(x + 1, y) != here)
                    || (y > 0 && region(x, y - 1) != here)
                    || (y + 1 < h && region(x, y + 1) != here);
                if !edge {
                    *pixel = centres[y * w + x].0;
                    continue;
                }
                edges += 1;
                let mut sum = [0.0f32; 3];
                for (dx, dy) in SAMPLES {
                    let (s, _) = sample(x as f32 + dx, y as f32 + dy, 0.5);
                    for i in 0..3 {
                        sum[i] += s[i] * 0.25;
                    }
                }
                *pixel = sum;
            }
            edges
        })
        .sum();
    let camera_rays = (w * h) as u64 + SAMPLES.len() as u64 * edge_pixels;
    let offset = Vec2::new(x0 as f32, 0.0);
    let at = |q: Vec3| camera.project(q).map(|s| s + offset);
    let size = camera.height as f32 / 360.0;
    // A segment of the panel's space, faint where the object hides it.
    let ground = p.traced.ground_y;
    let visible = |q: Vec3| {
        let to = q - camera.eye;
        let dist = to.length();
        // Under the ground (a floor's far side), seen from above it: hidden by it.
        let under = q.y < ground - 1e-4 * dist && camera.eye.y > ground;
        !under
            && p.traced
                .hit_object(camera.eye, to / dist)
                .is_none_or(|(t, _)| t >= dist * 0.999)
    };
    // A segment in 3D at `alpha`, fainter where an object hides it; whether a drawn piece
    // was hidden.
    let faint3 = |canvas: &mut Canvas, a: Vec3, b: Vec3, width: f32, color: Rgb, alpha: f32| {
        const PIECES: usize = 32;
        let mut hidden = false;
        for k in 0..PIECES {
            let (u, v) = (k as f32 / PIECES as f32, (k + 1) as f32 / PIECES as f32);
            let (qa, qb) = (a.lerp(b, u), a.lerp(b, v));
            if let (Some(sa), Some(sb)) = (at(qa), at(qb)) {
                let seen = visible(qa.lerp(qb, 0.5));
                hidden |= !seen;
                canvas.segment(sa, sb, width, color, if seen { alpha } else { alpha * 0.3 });
            }
        }
        hidden
    };
    let segment3 = |canvas: &mut Canvas, a: Vec3, b: Vec3, width: f32, color: Rgb| {
        faint3(canvas, a, b, width, color, 1.0)
    };

    // The groups' boxes, faint (fainter still when the ray misses one), under the rest.
    for b in &p.boxes {
        for (a, c) in b.edges() {
            faint3(
                canvas,
                a,
                c,
                1.0 * size,
                BOX,
                if b.hit { 0.55 } else { 0.3 },
            );
        }
    }
    // The hit triangle, outlined.
    if let Some(corners) = p.outline {
        for k in 0..3 {
            segment3(
                canvas,
                corners[k],
                corners[(k + 1) % 3],
                2.0 * size,
                OUTLINE,
            );
        }
    }

    // The axes of the panel's space, from its origin.
    let radius = p
        .frame
        .iter()
        .map(|q| q.distance(p.frame[0]))
        .fold(0.0, f32::max)
        .max(1e-3);
    let axis_len = nice_step(radius * 0.15);
    // Whether a label's box, in the canvas, covers an object of the panel: camera rays
    // through it every 2 pixels, its edges included, and a pixel around it.
    let covers = |[x, y, w, h]: [f32; 4]| {
        let (nx, ny) = ((w / 2.0).ceil() as usize + 2, (h / 2.0).ceil() as usize + 2);
        (0..nx * ny).any(|k| {
            let (i, j) = (
                (k % nx) as f32 / (nx - 1) as f32,
                (k / nx) as f32 / (ny - 1) as f32,
            );
            let (px, py) = (x - 1.0 + (w + 2.0) * i - x0 as f32, y - 1.0 + (h + 2.0) * j);
            p.traced
                .hit_object(camera.eye, camera.ray(px, py))
                .is_some()
        })
    };
    let inside = |[x, y, w, h]: [f32; 4]| {
        x >= x0 as f32
            && x + w <= (x0 + camera.width) as f32
            && y >= 0.0
            && y + h <= camera.height as f32
    };
    for (k, name) in ["x", "y", "z"].iter().enumerate() {
        let tip = Vec3::AXES[k] * axis_len;
        segment3(canvas, Vec3::ZERO, tip * 0.9, 1.5 * size, AXES);
        if let (Some(a), Some(b)) = (at(tip * 0.85), at(tip)) {
            canvas.arrow(a, b, 1.5 * size, 6.0 * size, AXES);
            let scale = text_scale(size);
            let s = scale as f32;
            let (w, h) = (draw::text_width(name, scale), 8.0 * s);
            // The label beside the tip, on the first side (from along the axis, past its
            // tip, round to the far side, then further out) where it covers no object and
            // stays in the panel; where every one covers one, the first in the panel.
            let along = (b - a).normalize_or(Vec2::X);
            let reach = 0.5 * (w * w + h * h).sqrt() + 2.5 * s;
            // Rings further out when the tip itself is over an object.
            let boxes: Vec<[f32; 4]> = [1.0f32, 2.0, 3.5, 5.0, 7.0, 10.0]
                .iter()
                .flat_map(|ring| {
                    [0.0f32, 45.0, -45.0, 90.0, -90.0, 135.0, -135.0, 180.0]
                        .iter()
                        .map(move |deg| {
                            let centre =
                                b + Vec2::from_angle(deg.to_radians()).rotate(along) * reach * ring;
                            [centre.x - w / 2.0, centre.y - h / 2.0, w, h]
                        })
                })
                .collect();
            let placed = boxes
                .iter()
                .find(|r| inside(**r) && !covers(**r))
                .or_else(|| boxes.iter().find(|r| inside(**r)))
                .unwrap_or(&boxes[0]);
            canvas.text(placed[0] as i64, placed[1] as i64, name, scale, AXES);
            canvas.labels.push(((*name).to_owned(), *placed));
        }
    }

    // The camera: its eye and image plane, the ray through the worked pixel.
    if let Some(c) = &p.camera {
        for k in 0..4 {
            segment3(
                canvas,
                c.corners[k],
                c.corners[(k + 1) % 4],
                1.5 * size,
                CAMERA,
            );
            segment3(canvas, c.eye, c.corners[k], 1.0 * size, CAMERA);
        }
        if let Some(e) = at(c.eye) {
            canvas.disc(e, 5.0 * size, CAMERA);
        }
        if let Some(q) = at(c.pixel) {
            canvas.disc(q, 3.0 * size, RAY);
        }
    }

    // Each light, and its shadow ray from the visible point: solid when it reaches the
    // point, faint where an object hides it.
    for l in &p.lights {
        let colour = if l.shadowed { SHADOW } else { LIGHT };
        segment3(canvas, l.from, l.position, 1.5 * size, colour);
        // A sun: a disc with eight short rays, unlike the hits' ringed discs.
        if let Some(q) = at(l.position) {
            for k in 0..8 {
                let a = k as f32 * std::f32::consts::FRAC_PI_4;
                let d = Vec2::new(a.cos(), a.sin());
                canvas.segment(
                    q + d * 6.0 * size,
                    q + d * 10.0 * size,
                    1.5 * size,
                    LIGHT,
                    1.0,
                );
            }
            canvas.disc(q, 4.5 * size, LIGHT);
        }
    }

    // The reflected and refracted rays, each with an arrow head where it arrives (a ray
    // that sees nothing is drawn as long as a quarter of the figure's span).
    for b in &p.bounces {
        let colour = if b.refracted { REFRACTED } else { REFLECTED };
        let to =
            b.to.unwrap_or(b.from + b.direction.normalize_or_zero() * radius * 0.5);
        segment3(canvas, b.from, b.from.lerp(to, 0.95), 2.0 * size, colour);
        if let (Some(a), Some(tip)) = (at(b.from.lerp(to, 0.95)), at(to)) {
            canvas.arrow(a, tip, 2.0 * size, 8.0 * size, colour);
        }
    }

    // The ray, from its origin to past its last hit, with an arrow head.
    let end = p.end;
    let point = |t: f32| p.ray_origin + p.ray_direction * t;
    let ray_hidden = segment3(canvas, point(0.0), point(end * 0.97), 2.5 * size, RAY);
    if let (Some(a), Some(b)) = (at(point(end * 0.97)), at(point(end))) {
        let tip = b + (b - a).normalize_or_zero() * 2.0;
        canvas.arrow(a, tip, 2.5 * size, 9.0 * size, RAY);
    }

    // The normal at the first hit, then the points on top. A normal along the ray on the
    // screen is drawn beside it, so that it does not hide the ray.
    if let (Some(&Mark { t, .. }), Some(n)) = (p.hits.iter().find(|h| h.kept), p.normal) {
        let q = point(t);
        if let (Some(a), Some(b), Some(r0), Some(r1)) = (
            at(q),
            at(q + n * radius * 0.25),
            at(point(0.0)),
            at(point(end)),
        ) {
            let along = (b - a).normalize_or_zero();
            let ray = (r1 - r0).normalize_or_zero();
            let offset = if along.perp_dot(ray).abs() < 0.25 {
                ray.perp() * 7.0 * size
            } else {
                Vec2::ZERO
            };
            canvas.arrow(a + offset, b + offset, 2.5 * size, 9.0 * size, NORMAL);
        }
    }
    if let Some(o) = at(p.ray_origin) {
        canvas.disc(o, 4.5 * size, ORIGIN);
    }
    for &Mark { t, kept, hollow } in &p.hits {
        if let Some(h) = at(point(t)) {
            let r = if kept { 6.0 } else { 4.5 } * size;
            hit_mark(canvas, h, r, hollow);
        }
    }
    let scale = text_scale(size);
    canvas.text(i64::from(x0) + 5 * scale, 5 * scale, &p.label, scale, LABEL);
    (ray_hidden, camera_rays)
}
