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

/// The words of a figure, in the document's language: the panels' names and the legend.
#[derive(Clone, Debug, PartialEq)]
pub struct Labels {
    pub world: String,
    pub object: String,
    pub origin: String,
    pub ray: String,
    pub inside: String,
    pub normal: String,
    /// After the kept hit's t, and after a root that is not a hit (t ≤ 0).
    pub kept: String,
    pub rejected: String,
    /// The decimal mark of the values: ',' in French.
    pub decimal_comma: bool,
}

impl Default for Labels {
    /// The English labels.
    fn default() -> Labels {
        Labels {
            world: "World space".into(),
            object: "Object space".into(),
            origin: "ray origin".into(),
            ray: "ray".into(),
            inside: "inside the object".into(),
            normal: "normal (world)".into(),
            kept: "(kept)".into(),
            rejected: "(rejected)".into(),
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

/// The height of the legend band under the panels (two rows of 16-pixel text), for a
/// figure `height` pixels high; none under 200 pixels, where it would crowd the panels.
fn legend_height(height: u32) -> u32 {
    if height >= 200 { 48 } else { 0 }
}

/// Renders the two panels side by side, `width`×`height` pixels in all, the legend in a
/// band under them.
pub fn render(scene: &Scene, width: u32, height: u32, labels: &Labels) -> Figure {
    let panel_width = (width / 2).max(16);
    let height = height.max(16);
    let width = panel_width * 2;
    let band = legend_height(height);
    let panel_height = height - band;
    let mut canvas = Canvas::new(width, height, BACKGROUND);
    let panels = [true, false].map(|world| {
        let name = if world { &labels.world } else { &labels.object };
        let p = panel_scene(scene, world, name);
        let camera = Camera::framing(&p.frame, panel_width, panel_height);
        let x = if world { 0 } else { panel_width };
        draw_panel(&mut canvas, &p, &camera, scene, x);
        Panel { x, camera }
    });
    canvas.segment(
        Vec2::new(panel_width as f32, 0.0),
        Vec2::new(panel_width as f32, panel_height as f32),
        1.0,
        AXES,
        0.6,
    );
    if band > 0 {
        draw_legend(&mut canvas, scene, labels, panel_height, band);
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
    }
}

/// The legend band: what each mark is, and the hits with their t, in two rows.
fn draw_legend(canvas: &mut Canvas, scene: &Scene, labels: &Labels, top: u32, band: u32) {
    let width = canvas.width as f32;
    canvas.segment(
        Vec2::new(0.0, top as f32),
        Vec2::new(width, top as f32),
        1.0,
        AXES,
        0.6,
    );
    let scale = 2;
    let row = |k: u32| top as f32 + 6.0 + k as f32 * (band as f32 - 8.0) / 2.0;
    let glyph = 8.0 * scale as f32;
    // Row 1: the marks.
    let mut x = 10.0;
    let entry =
        |canvas: &mut Canvas, x: &mut f32, y: f32, text: &str, mark: &dyn Fn(&mut Canvas, Vec2)| {
            mark(canvas, Vec2::new(*x + 10.0, y + glyph * 0.5));
            canvas.text((*x + 26.0) as i64, y as i64, text, scale, LABEL);
            *x += 26.0 + glyph * text.chars().count() as f32 + 22.0;
        };
    let y = row(0);
    entry(canvas, &mut x, y, &labels.origin, &|c, at| {
        c.disc(at, 4.5, ORIGIN)
    });
    entry(canvas, &mut x, y, &labels.ray, &|c, at| {
        c.segment(at - Vec2::X * 10.0, at + Vec2::X * 10.0, 2.5, RAY, 1.0)
    });
    entry(canvas, &mut x, y, &labels.inside, &|c, at| {
        c.segment(at - Vec2::X * 10.0, at + Vec2::X * 10.0, 2.5, RAY, 0.3)
    });
    entry(canvas, &mut x, y, &labels.normal, &|c, at| {
        c.arrow(at - Vec2::X * 10.0, at + Vec2::X * 10.0, 2.5, 8.0, NORMAL)
    });
    // Row 2: the hits, t₁ and t₂ (or t), the kept one large, a root t ≤ 0 hollow.
    let mut x = 10.0;
    let y = row(1);
    for entry_text in hit_legend(scene, labels) {
        let (kept, hollow) = (entry_text.kept, entry_text.hollow);
        entry(canvas, &mut x, y, &entry_text.text, &|c, at| {
            hit_mark(c, at, if kept { 6.0 } else { 4.5 }, hollow)
        });
    }
}

/// One hit in the legend: its text, whether it is the kept one, whether it is a root
/// that is not a hit (t ≤ 0, drawn hollow).
#[derive(Clone, Debug, PartialEq)]
pub struct HitLegend {
    pub text: String,
    pub kept: bool,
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
            let hollow = *t <= 0.0;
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
            canvas.text((b.x + 3.0) as i64, (b.y - 8.0) as i64, name, 2, AXES);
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

    // The normal at the first hit, then the points on top. A normal along the ray on the
    // screen is drawn beside it, so that it does not hide the ray.
    if let (Some(i), Some(n)) = (scene.first_hit, p.normal) {
        let q = point(scene.hits[i]);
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
    for (k, t) in scene.hits.iter().enumerate() {
        if let Some(h) = at(point(*t)) {
            let r = if Some(k) == scene.first_hit { 6.0 } else { 4.5 } * size;
            hit_mark(canvas, h, r, *t <= 0.0);
        }
    }
    canvas.text(i64::from(x0) + 10, 10, &p.label, 2, LABEL);
}
