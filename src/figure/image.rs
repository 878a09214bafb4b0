//! The camera's whole image of a scene, as `render --camera` draws it: one ray through the
//! centre of each pixel, exactly as the correction works the chosen pixel's (The Ray Tracer
//! Challenge's camera, its numbers from the shared solver in f32), met by every object
//! through the shapes' own intersection code at f32, the nearest t > 0 kept. It is the
//! picture a student's own ray tracer should produce for the scene. Without lights, each
//! object in its own colour, lit by a light at the eye; with lights, the correction's model
//! — Phong with shadows, reflection, refraction by the containers rule, Schlick, to the
//! scene's depth — in f32, a ray leaving a surface from just off it, the book's over_point
//! (under_point for a refracted ray), moved along the normal by 2⁻¹⁴ of the size of the
//! numbers the point came from, so that no surface shadows itself (the correction's exact
//! colour needs no offset). The background is black as in
//! the book. Rows are traced in parallel (rayon); the bytes do not depend on the number of
//! threads.
//!
//! A small image is enlarged by whole pixels so that it can be read, and the worked pixel
//! is outlined.

use glam::{Mat4, Vec3};
use rayon::prelude::*;

use super::trace::{T_MIN, TracedObject};
use super::{Figure, Rgb, World};
use crate::problem::Scene;
use crate::solve::camera::CameraRay;

/// The objects' colours, in the scene's order (repeated past the sixth).
pub const PALETTE: [Rgb; 6] = [
    [0.25, 0.48, 0.85],
    [0.90, 0.45, 0.20],
    [0.30, 0.70, 0.35],
    [0.75, 0.30, 0.60],
    [0.85, 0.75, 0.25],
    [0.35, 0.70, 0.75],
];

/// How far secondary rays start off the surface, relative to the size of the numbers the
/// point was computed from: 2⁻¹⁴ (some 140 units of f32's roundoff), far below anything a
/// picture shows.
const SURFACE_OFFSET: f32 = 1.0 / 16384.0;

/// The outline of the worked pixel.
const MARK: Rgb = [1.0, 0.1, 0.1];

/// The smallest side, in output pixels, below which the image is enlarged.
const READABLE: u32 = 440;

/// What one pixel's ray sees: the colour, and which object (none for the background).
fn shade(objects: &[TracedObject], origin: Vec3, direction: Vec3) -> (Rgb, Option<usize>) {
    let nearest = objects
        .iter()
        .enumerate()
        .filter_map(|(k, o)| o.hit_object(origin, direction).map(|(t, n)| (t, n, k)))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    match nearest {
        Some((_, normal, k)) => {
            // The light is at the eye: the side facing the camera is lit, whichever it is.
            let lambert = normal.dot(direction).abs();
            let c = PALETTE[k % PALETTE.len()];
            (c.map(|x| x * (0.15 + 0.85 * lambert)), Some(k))
        }
        None => ([0.0; 3], None),
    }
}

/// A material in f32.
#[derive(Clone, Debug)]
struct Surface {
    colour: Vec3,
    ambient: f32,
    diffuse: f32,
    specular: f32,
    shininess: i32,
    reflective: f32,
    transparency: f32,
    index: f32,
}

/// A lit scene's materials, lights and depth, in f32, for the camera's image.
#[derive(Clone, Debug)]
pub struct Lighting {
    surfaces: Vec<Surface>,
    /// Position and intensity of each light.
    lights: Vec<(Vec3, Vec3)>,
    depth: u32,
}

impl Lighting {
    /// The scene's lighting, when it has lights.
    pub fn of(scene: &Scene) -> Option<Lighting> {
        if scene.lights.is_empty() {
            return None;
        }
        let f = |x: &crate::Exact| x.to_f64() as f32;
        let v = |x: &[crate::Exact; 3]| Vec3::new(f(&x[0]), f(&x[1]), f(&x[2]));
        Some(Lighting {
            surfaces: scene
                .objects
                .iter()
                .map(|o| {
                    let m = &o.material;
                    Surface {
                        colour: v(&m.colour),
                        ambient: f(&m.ambient),
                        diffuse: f(&m.diffuse),
                        specular: f(&m.specular),
                        shininess: i32::try_from(m.shininess).unwrap_or(i32::MAX),
                        reflective: f(&m.reflective),
                        transparency: f(&m.transparency),
                        index: f(&m.refractive_index),
                    }
                })
                .collect(),
            lights: scene
                .lights
                .iter()
                .map(|l| (v(&l.position), v(&l.intensity)))
                .collect(),
            depth: scene.depth,
        })
    }
}

/// The colour seen along a ray in a lit scene: the correction's model in f32.
fn trace(
    objects: &[TracedObject],
    lighting: &Lighting,
    origin: Vec3,
    direction: Vec3,
    depth: u32,
) -> Rgb {
    // Every crossing of the line, for the containers rule; the hit is the first beyond
    // T_MIN.
    let mut line: Vec<(f32, usize)> = objects
        .iter()
        .enumerate()
        .flat_map(|(k, o)| {
            o.crossings(origin, direction)
                .into_iter()
                .map(move |t| (t, k))
        })
        .collect();
    line.sort_by(|a, b| a.0.total_cmp(&b.0));
    let Some(at) = line.iter().position(|(t, _)| *t > T_MIN) else {
        return [0.0; 3];
    };
    let k = line[at].1;
    let Some((t, normal)) = objects[k].hit_object(origin, direction) else {
        return [0.0; 3];
    };
    let mut containers: Vec<usize> = Vec::new();
    let (mut n1, mut n2) = (1.0, 1.0);
    for (i, &(_, j)) in line.iter().enumerate().take(at + 1) {
        if i == at {
            n1 = containers
                .last()
                .map_or(1.0, |&c| lighting.surfaces[c].index);
        }
        match containers.iter().position(|&c| c == j) {
            Some(p) => {
                containers.remove(p);
            }
            None => containers.push(j),
        }
        if i == at {
            n2 = containers
                .last()
                .map_or(1.0, |&c| lighting.surfaces[c].index);
        }
    }
    let m = &lighting.surfaces[k];
    let point = origin + direction * t;
    let eye = -direction;
    let normal = if normal.dot(eye) < 0.0 {
        -normal
    } else {
        normal
    };
    // The book's over_point and under_point: secondary rays leave from just off the
    // surface, on the side they go to, by more than f32's rounding of the point (which is
    // some units of roundoff of the point's size and of the distance it was reached from),
    // so that a surface never shadows itself (acne).
    let reach = point.abs().max_element().max(origin.abs().max_element()) + t;
    let off = normal * (SURFACE_OFFSET * (1.0 + reach));
    let (over, under) = (point + off, point - off);
    let mut colour = Vec3::ZERO;
    for &(position, intensity) in &lighting.lights {
        let effective = m.colour * intensity;
        colour += effective * m.ambient;
        let to = position - point;
        let distance = to.length();
        let lightv = to / distance;
        let shadowed = objects.iter().any(|o| {
            o.hit_object(over, lightv)
                .is_some_and(|(u, _)| u < distance)
        });
        let ldn = lightv.dot(normal);
        if shadowed || ldn <= 0.0 {
            continue;
        }
        colour += effective * m.diffuse * ldn;
        let rde = (normal * 2.0 * ldn - lightv).dot(eye);
        if rde > 0.0 {
            colour += intensity * m.specular * rde.powi(m.shininess);
        }
    }
    let follow = |from: Vec3, d: Vec3| -> Vec3 {
        if depth == 0 {
            Vec3::ZERO
        } else {
            Vec3::from(trace(objects, lighting, from, d.normalize(), depth - 1))
        }
    };
    let reflected = if m.reflective > 0.0 {
        follow(over, direction - normal * 2.0 * direction.dot(normal)) * m.reflective
    } else {
        Vec3::ZERO
    };
    let ratio = n1 / n2;
    let cos_i = eye.dot(normal);
    let sin2_t = ratio * ratio * (1.0 - cos_i * cos_i);
    let refracted = if m.transparency > 0.0 && sin2_t <= 1.0 {
        let cos_t = (1.0 - sin2_t).sqrt();
        follow(under, normal * (ratio * cos_i - cos_t) - eye * ratio) * m.transparency
    } else {
        Vec3::ZERO
    };
    if m.reflective > 0.0 && m.transparency > 0.0 {
        let r0 = ((n1 - n2) / (n1 + n2)).powi(2);
        let reflectance = if n1 > n2 && sin2_t > 1.0 {
            1.0
        } else {
            let cos = if n1 > n2 {
                (1.0 - sin2_t).sqrt()
            } else {
                cos_i
            };
            r0 + (1.0 - r0) * (1.0 - cos).powi(5)
        };
        colour += reflected * reflectance + refracted * (1.0 - reflectance);
    } else {
        colour += reflected + refracted;
    }
    colour.to_array()
}

/// The scene as the camera traces it.
struct Tracer {
    objects: Vec<TracedObject>,
    lighting: Option<Lighting>,
    view_inverse: Mat4,
    origin: Vec3,
    half_width: f32,
    half_height: f32,
    pixel_size: f32,
}

impl Tracer {
    fn new(world: &World, camera: &CameraRay<f32>, lighting: Option<&Lighting>) -> Tracer {
        let view_inverse = super::glam_mat(&camera.view_inverse);
        Tracer {
            lighting: lighting.cloned(),
            objects: world
                .objects
                .iter()
                .map(|o| super::traced(o, o.object_to_world, None, &mut Vec::new()))
                .collect(),
            origin: view_inverse.transform_point3(Vec3::ZERO),
            view_inverse,
            half_width: camera.half_width,
            half_height: camera.half_height,
            pixel_size: camera.pixel_size,
        }
    }

    /// The unit direction of the ray through the centre of pixel (px, py): the book's
    /// ray_for_pixel.
    fn direction(&self, px: u32, py: u32) -> Vec3 {
        let x = self.half_width - (px as f32 + 0.5) * self.pixel_size;
        let y = self.half_height - (py as f32 + 0.5) * self.pixel_size;
        let p = self.view_inverse.transform_point3(Vec3::new(x, y, -1.0));
        (p - self.origin).normalize()
    }

    /// The colour pixel (px, py) sees: the scene's lighting, or the light at the eye.
    fn colour(&self, px: u32, py: u32) -> Rgb {
        let direction = self.direction(px, py);
        match &self.lighting {
            Some(l) => trace(&self.objects, l, self.origin, direction, l.depth),
            None => shade(&self.objects, self.origin, direction).0,
        }
    }

    /// The object pixel (px, py) sees first, if any.
    fn object(&self, px: u32, py: u32) -> Option<usize> {
        shade(&self.objects, self.origin, self.direction(px, py)).1
    }
}

/// The camera's image of `world`: `size` = (width, height) of the camera, `pixel` the
/// worked one, `camera` the solver's steps in f32, `lighting` the scene's lights and
/// materials when it has lights.
pub fn render(
    world: &World,
    camera: &CameraRay<f32>,
    size: [u32; 2],
    pixel: [u32; 2],
    lighting: Option<&Lighting>,
) -> Figure {
    let tracer = Tracer::new(world, camera, lighting);
    let [width, height] = size;
    let rows: Vec<Vec<Rgb>> = (0..height)
        .into_par_iter()
        .map(|py| (0..width).map(|px| tracer.colour(px, py)).collect())
        .collect();
    let scale = (READABLE / width.max(height)).max(1);
    let (out_width, out_height) = (width * scale, height * scale);
    // The worked pixel's outline: two output pixels wide, or the pixel itself when the
    // image is not enlarged enough for an outline.
    let border = if scale >= 4 { 2 } else { scale };
    let mut rgb = vec![0u8; (out_width * out_height * 3) as usize];
    for y in 0..out_height {
        for x in 0..out_width {
            let (px, py) = (x / scale, y / scale);
            let (ix, iy) = (x - px * scale, y - py * scale);
            let edge = ix < border || iy < border || ix >= scale - border || iy >= scale - border;
            let c = if [px, py] == pixel && edge {
                MARK
            } else {
                rows[py as usize][px as usize]
            };
            let i = ((y * out_width + x) * 3) as usize;
            for k in 0..3 {
                rgb[i + k] = (c[k].clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
            }
        }
    }
    Figure {
        width: out_width,
        height: out_height,
        rgb,
        panels: Vec::new(),
        legend: Vec::new(),
    }
}

/// Which object each pixel's ray sees first (none for the background), row by row from
/// the top left: the image's content without its colours.
pub fn visible_objects(
    world: &World,
    camera: &CameraRay<f32>,
    size: [u32; 2],
) -> Vec<Option<usize>> {
    let tracer = Tracer::new(world, camera, None);
    let [width, height] = size;
    (0..height)
        .flat_map(|py| (0..width).map(move |px| (px, py)))
        .map(|(px, py)| tracer.object(px, py))
        .collect()
}
