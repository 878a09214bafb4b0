//! The figure beside each correction: a small ray-traced picture of the problem, world space
//! on the left and object space on the right, the same ray hitting the moved object and the
//! unit one at the same t.
//!
//! It owns the scene taken from a solution (`Scene`), the panels' framing (`camera`), the
//! tracing (`trace`), the marks drawn on top (`draw`) and the PNG. Everything is f32
//! (glam's SIMD `Vec3A` in the intersection), antialiased by 2×2 samples per pixel, and
//! deterministic: one problem gives the same bytes on every run.

pub mod camera;
mod draw;
mod trace;

use glam::{Mat4, Vec2, Vec3};

use crate::geometry::scalar::Scalar;
use crate::geometry::shape::{AnyShape, Bounds};
use crate::solve::Solution;

pub use camera::Camera;
use draw::Canvas;
pub use trace::{BACKGROUND, OBJECT};
use trace::{Patch, TracedScene};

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
const LABEL: Rgb = [0.1, 0.1, 0.12];

/// What the figure shows, in f32: the object, the ray in both spaces, the hits.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The object, in f32 for the tracer.
    pub shape: AnyShape<f32>,
    pub object_to_world: Mat4,
    pub ray_origin: Vec3,
    pub ray_direction: Vec3,
    pub ray_origin_object: Vec3,
    pub ray_direction_object: Vec3,
    /// Every intersection's t, ascending.
    pub hits: Vec<f32>,
    pub first_hit: Option<usize>,
    /// The unit normals at the first hit.
    pub normal_world: Option<Vec3>,
    pub normal_object: Option<Vec3>,
}

fn v3<S: Scalar>(v: &crate::geometry::linalg::Vec3<S>) -> Vec3 {
    Vec3::new(
        v.x.to_f64() as f32,
        v.y.to_f64() as f32,
        v.z.to_f64() as f32,
    )
}

impl Scene {
    pub fn from_solution<S: Scalar>(s: &Solution<S>) -> Scene {
        let m = &s.object_to_world.rows;
        let object_to_world = Mat4::from_cols_array_2d(&std::array::from_fn(|col| {
            std::array::from_fn(|row| m[row][col].to_f64() as f32)
        }));
        let first = s.first_hit.map(|i| &s.hits[i]);
        Scene {
            shape: s.shape.map_scalars(&|x: &S| x.to_f64() as f32),
            object_to_world,
            ray_origin: v3(&s.ray_origin),
            ray_direction: v3(&s.ray_direction),
            ray_origin_object: v3(&s.ray_object.origin),
            ray_direction_object: v3(&s.ray_object.direction),
            hits: s.hits.iter().map(|h| h.t.to_f64() as f32).collect(),
            first_hit: s.first_hit,
            normal_world: first.map(|h| v3(&h.normal_world)),
            normal_object: first.map(|h| v3(&h.normal_object)),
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

/// One panel of a figure: where it sits and the camera that made it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Panel {
    pub x: u32,
    pub camera: Camera,
}

/// A rendered figure: RGB bytes row by row, and its two panels (world, object).
pub struct Figure {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
    pub panels: [Panel; 2],
}

impl Figure {
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let i = ((y * self.width + x) * 3) as usize;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// The figure as a PNG file.
    pub fn png(&self) -> Vec<u8> {
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, self.width, self.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        // Fast compression: a few milliseconds, and the same bytes on every run.
        encoder.set_compression(png::Compression::Fast);
        let mut writer = encoder.write_header().expect("a PNG header into memory");
        writer
            .write_image_data(&self.rgb)
            .expect("PNG data into memory");
        writer.finish().expect("a PNG into memory");
        out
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

/// One panel's content, in the panel's own space.
struct PanelScene {
    traced: TracedScene,
    ray_origin: Vec3,
    ray_direction: Vec3,
    normal: Option<Vec3>,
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

fn panel_scene(scene: &Scene, world: bool, label: &str) -> PanelScene {
    let (to_world, origin, direction, normal) = if world {
        (
            scene.object_to_world,
            scene.ray_origin,
            scene.ray_direction,
            scene.normal_world,
        )
    } else {
        (
            Mat4::IDENTITY,
            scene.ray_origin_object,
            scene.ray_direction_object,
            scene.normal_object,
        )
    };
    let end = origin + direction * scene.ray_end();
    // The extent of a plane patch: the ray's extent in object space.
    let span = (scene.ray_origin_object
        - (scene.ray_origin_object + scene.ray_direction_object * scene.ray_end()))
    .length();
    let patch = patch(scene, (0.6 * span).max(1.5));
    let mut frame = vec![origin, end];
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
        (Bounds::Planar { .. }, None) => unreachable!("a planar shape has a patch"),
    }
    let (lo, hi) = frame.iter().fold(
        (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let radius = (hi - lo).length() * 0.5;
    let world_to_object = to_world.inverse();
    PanelScene {
        traced: TracedScene {
            shape: scene.shape.clone(),
            patch,
            world_to_object,
            normal_to_world: world_to_object.transpose(),
            ground_y: lo.y - 0.12 * radius,
            grid_step: nice_step(radius / 3.0),
            light: Vec3::new(-0.45, 1.0, 0.6).normalize(),
            bound: match bounds {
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
            },
        },
        ray_origin: origin,
        ray_direction: direction,
        normal,
        frame,
        label: label.to_owned(),
    }
}

/// Renders the two panels side by side, `width`×`height` pixels in all.
pub fn render(scene: &Scene, width: u32, height: u32, labels: [&str; 2]) -> Figure {
    let panel_width = (width / 2).max(16);
    let height = height.max(16);
    let width = panel_width * 2;
    let mut canvas = Canvas::new(width, height, BACKGROUND);
    let panels = [true, false].map(|world| {
        let p = panel_scene(scene, world, labels[usize::from(!world)]);
        let camera = Camera::framing(&p.frame, panel_width, height);
        let x = if world { 0 } else { panel_width };
        draw_panel(&mut canvas, &p, &camera, scene, x);
        Panel { x, camera }
    });
    canvas.segment(
        Vec2::new(panel_width as f32, 0.0),
        Vec2::new(panel_width as f32, height as f32),
        1.0,
        AXES,
        0.6,
    );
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
    }
}

/// The 2×2 sample offsets within a pixel.
const SAMPLES: [(f32, f32); 4] = [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)];

fn draw_panel(canvas: &mut Canvas, p: &PanelScene, camera: &Camera, scene: &Scene, x0: u32) {
    let eye_object = p.traced.world_to_object.transform_point3(camera.eye);
    for y in 0..camera.height {
        for x in 0..camera.width {
            let mut sum = [0.0f32; 3];
            for (dx, dy) in SAMPLES {
                let ray = camera.ray(x as f32 + dx, y as f32 + dy);
                let c = p.traced.shade(camera.eye, eye_object, ray);
                for i in 0..3 {
                    sum[i] += c[i] * 0.25;
                }
            }
            canvas.pixels[(y * canvas.width + x0 + x) as usize] = sum;
        }
    }
    let offset = Vec2::new(x0 as f32, 0.0);
    let at = |q: Vec3| camera.project(q).map(|s| s + offset);
    let size = camera.height as f32 / 360.0;
    // A segment of the panel's space, faint where the object hides it.
    let visible = |q: Vec3| {
        let to = q - camera.eye;
        let dist = to.length();
        p.traced
            .hit_object(camera.eye, to / dist)
            .is_none_or(|(t, _)| t >= dist * 0.999)
    };
    let segment3 = |canvas: &mut Canvas, a: Vec3, b: Vec3, width: f32, color: Rgb| {
        const PIECES: usize = 32;
        for k in 0..PIECES {
            let (u, v) = (k as f32 / PIECES as f32, (k + 1) as f32 / PIECES as f32);
            let (qa, qb) = (a.lerp(b, u), a.lerp(b, v));
            if let (Some(sa), Some(sb)) = (at(qa), at(qb)) {
                let alpha = if visible(qa.lerp(qb, 0.5)) { 1.0 } else { 0.3 };
                canvas.segment(sa, sb, width, color, alpha);
            }
        }
    };

    // The axes of the panel's space, from its origin.
    let radius = p
        .frame
        .iter()
        .map(|q| q.distance(p.frame[0]))
        .fold(0.0, f32::max)
        .max(1e-3);
    let axis_len = nice_step(radius * 0.15);
    for (k, name) in ["x", "y", "z"].iter().enumerate() {
        let tip = Vec3::AXES[k] * axis_len;
        segment3(canvas, Vec3::ZERO, tip * 0.9, 1.5 * size, AXES);
        if let (Some(a), Some(b)) = (at(tip * 0.85), at(tip)) {
            canvas.arrow(a, b, 1.5 * size, 6.0 * size, AXES);
            canvas.text((b.x + 3.0) as i64, (b.y - 4.0) as i64, name, 1, AXES);
        }
    }

    // The ray, from its origin to past its last hit, with an arrow head.
    let end = scene.ray_end();
    let point = |t: f32| p.ray_origin + p.ray_direction * t;
    segment3(canvas, point(0.0), point(end * 0.97), 2.5 * size, RAY);
    if let (Some(a), Some(b)) = (at(point(end * 0.97)), at(point(end))) {
        let tip = b + (b - a).normalize_or_zero() * 2.0;
        canvas.arrow(a, tip, 2.5 * size, 9.0 * size, RAY);
    }

    // The normal at the first hit, then the points on top.
    if let (Some(i), Some(n)) = (scene.first_hit, p.normal) {
        let q = point(scene.hits[i]);
        if let (Some(a), Some(b)) = (at(q), at(q + n * radius * 0.25)) {
            canvas.arrow(a, b, 2.5 * size, 9.0 * size, NORMAL);
        }
    }
    if let Some(o) = at(p.ray_origin) {
        canvas.disc(o, 4.5 * size, ORIGIN);
    }
    for (k, t) in scene.hits.iter().enumerate() {
        if let Some(h) = at(point(*t)) {
            let r = if Some(k) == scene.first_hit { 6.0 } else { 4.5 } * size;
            canvas.disc(h, r + 1.5, ORIGIN);
            canvas.disc(h, r, HIT);
        }
    }
    canvas.text(i64::from(x0) + 10, 10, &p.label, 2, LABEL);
}
