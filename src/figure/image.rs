//! The camera's whole image of a scene, as `render --camera` draws it: one ray through the
//! centre of each pixel, exactly as the correction works the chosen pixel's (The Ray Tracer
//! Challenge's camera, its numbers from the shared solver in f32), the nearest t > 0
//! kept. It is the picture a student's own ray tracer should produce for the scene.
//! Without lights, each object in its own colour, lit by a light at the eye (a drawing);
//! with lights, the correction's own trace (`solve::shading`, over the scene's world
//! prepared once in f32, recording nothing but the colour) — Phong with shadows,
//! reflection, refraction by the containers rule, Schlick, to the scene's depth — a ray
//! leaving a surface from just off it, the book's over_point (under_point for a refracted
//! ray), moved along the normal by 2⁻¹⁴ of the size of the numbers the point came from, so
//! that no surface shadows itself (the correction's exact colour needs no offset). The background is black as in
//! the book. Rows are traced in parallel (rayon); the bytes do not depend on the number of
//! threads.
//!
//! A small image is enlarged by whole pixels so that it can be read, and the worked pixel
//! is outlined.

use glam::{Mat4, Vec3};
use rayon::prelude::*;

use super::trace::TracedObject;
use super::{Figure, Rgb, World as FigureWorld};
use crate::geometry::linalg;
use crate::problem::Scene;
use crate::solve::camera::CameraRay;
use crate::solve::shading::follow;
use crate::solve::world::{Departures, Offset, Silent, World};
use crate::solve::{Formulas, SolveError};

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
const SURFACE_OFFSET: f64 = 1.0 / 16384.0;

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

/// A lit scene as the camera's image traces it: the scene's world prepared once in f32,
/// shaded by the correction's one trace (`solve::shading`), recording nothing but the
/// colour, its secondary rays leaving from the book's over_point.
#[derive(Clone, Debug)]
pub struct Lighting<'a> {
    world: World<'a, f32>,
    depth: u32,
}

impl<'a> Lighting<'a> {
    /// The scene's lighting in f32, when it has lights.
    pub fn of(scene: &'a Scene) -> Result<Option<Lighting<'a>>, SolveError> {
        if scene.lights.is_empty() {
            return Ok(None);
        }
        let world = World::new(
            &scene.objects,
            &scene.lights,
            Formulas::default_for::<f32>(),
            Offset::Relative(SURFACE_OFFSET),
        )?;
        Ok(Some(Lighting {
            world,
            depth: scene.depth,
        }))
    }

    /// The same lighting traced with a student's departures from the book's model, and
    /// `depth` bounces instead of the scene's when given (0: reflection and refraction not
    /// followed).
    pub fn departing(&self, departures: Departures, depth: Option<u32>) -> Lighting<'a> {
        let mut world = self.world.clone();
        world.departures = departures;
        Lighting {
            world,
            depth: depth.unwrap_or(self.depth),
        }
    }

    /// The colour seen along a ray from `origin` along the unit `direction`: the ray
    /// followed as a bounce is, with the scene's depth still to go.
    fn colour(&self, origin: Vec3, direction: Vec3) -> Rgb {
        let ours = |v: Vec3| linalg::Vec3::new(v.x, v.y, v.z);
        match follow::<f32, Silent>(
            &ours(origin),
            ours(direction),
            1.0,
            &self.world,
            self.depth + 1,
        ) {
            Ok(ray) => ray.colour.each_ref().map(|c| c.value() as f32),
            // A ray f32 cannot work (an overflow): the background.
            Err(_) => [0.0; 3],
        }
    }
}

/// Ways a student's camera departs from the book's, which `compare` renders to name a
/// mistake by reproducing it; none for the correction's image ([`Aim::BOOK`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Aim {
    /// Rows counted from the bottom: the image upside down.
    pub flipped_rows: bool,
    /// The ray through the pixel's top left corner instead of its centre.
    pub pixel_corner: bool,
    /// The field of view across the image's shorter side instead of its longer.
    pub fov_shorter_side: bool,
    /// The book's view transform, whose left is not normalised.
    pub book_left: bool,
}

impl Aim {
    /// The book's camera, its left normalised.
    pub const BOOK: Aim = Aim {
        flipped_rows: false,
        pixel_corner: false,
        fov_shorter_side: false,
        book_left: false,
    };
}

/// The scene as the camera traces it.
struct Tracer<'a> {
    objects: Vec<TracedObject>,
    lighting: Option<&'a Lighting<'a>>,
    view_inverse: Mat4,
    origin: Vec3,
    half_width: f32,
    half_height: f32,
    pixel_size: f32,
    /// Where in its pixel the ray goes through: ½ for the centre.
    within: f32,
}

impl<'a> Tracer<'a> {
    fn new(
        world: &FigureWorld,
        camera: &CameraRay<f32>,
        size: [u32; 2],
        lighting: Option<&'a Lighting<'a>>,
        aim: Aim,
    ) -> Tracer<'a> {
        let view_inverse = super::glam_mat(match (&camera.book, aim.book_left) {
            (Some(book), true) => &book.view_inverse,
            _ => &camera.view_inverse,
        });
        let (mut half_width, mut half_height) = (camera.half_width, camera.half_height);
        if aim.fov_shorter_side {
            // tan(fov/2) across the shorter side, the longer one a times (or 1/a) longer.
            let (half_view, aspect) = (camera.half_view, camera.aspect);
            (half_width, half_height) = if size[0] >= size[1] {
                (half_view * aspect, half_view)
            } else {
                (half_view, half_view / aspect)
            };
        }
        Tracer {
            lighting,
            objects: world
                .objects
                .iter()
                .map(|o| super::traced(o, o.object_to_world, None, &mut Vec::new()))
                .collect(),
            origin: view_inverse.transform_point3(Vec3::ZERO),
            view_inverse,
            half_width,
            half_height,
            pixel_size: 2.0 * half_width / size[0] as f32,
            within: if aim.pixel_corner { 0.0 } else { 0.5 },
        }
    }

    /// The unit direction of the ray through the centre of pixel (px, py): the book's
    /// ray_for_pixel.
    fn direction(&self, px: u32, py: u32) -> Vec3 {
        let x = self.half_width - (px as f32 + self.within) * self.pixel_size;
        let y = self.half_height - (py as f32 + self.within) * self.pixel_size;
        let p = self.view_inverse.transform_point3(Vec3::new(x, y, -1.0));
        (p - self.origin).normalize()
    }

    /// The colour pixel (px, py) sees: the scene's lighting, or the light at the eye.
    fn colour(&self, px: u32, py: u32) -> Rgb {
        let direction = self.direction(px, py);
        match self.lighting {
            Some(l) => l.colour(self.origin, direction),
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
    world: &FigureWorld,
    camera: &CameraRay<f32>,
    size: [u32; 2],
    pixel: [u32; 2],
    lighting: Option<&Lighting<'_>>,
) -> Figure {
    let rows = colours(world, camera, size, lighting, Aim::BOOK);
    let [width, height] = size;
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
                rgb[i + k] = eight_bit(c[k]);
            }
        }
    }
    Figure {
        width: out_width,
        height: out_height,
        rgb,
        panels: Vec::new(),
        legend: Vec::new(),
        camera_rays: u64::from(width) * u64::from(height),
        labels: Vec::new(),
    }
}

/// The colour of every pixel of the camera's image, row by row from the top left, traced
/// as the camera `aim`s (the book's, or a student's mistake).
pub fn colours(
    world: &FigureWorld,
    camera: &CameraRay<f32>,
    size: [u32; 2],
    lighting: Option<&Lighting<'_>>,
    aim: Aim,
) -> Vec<Vec<Rgb>> {
    let tracer = Tracer::new(world, camera, size, lighting, aim);
    let [width, height] = size;
    let progress = crate::progress::Progress::start(u64::from(height), "rows");
    let rows = (0..height)
        .into_par_iter()
        .map(|py| {
            let traced = if aim.flipped_rows {
                height - 1 - py
            } else {
                py
            };
            let row = (0..width).map(|px| tracer.colour(px, traced)).collect();
            progress.step();
            row
        })
        .collect();
    drop(progress);
    rows
}

/// A colour channel in 8 bits, as the images write it: clamped to [0, 1], rounded.
pub fn eight_bit(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

/// The camera's image at its own size, 8-bit, without the worked pixel's outline: what a
/// student's ray tracer should write (`render --camera -o image.ppm`, `compare`). Each row
/// is traced straight into its bytes: a 4096 × 4096 image holds its 48 MiB and no more.
pub fn raster(
    world: &FigureWorld,
    camera: &CameraRay<f32>,
    size: [u32; 2],
    lighting: Option<&Lighting<'_>>,
    aim: Aim,
) -> super::raster::Raster {
    let tracer = Tracer::new(world, camera, size, lighting, aim);
    let [width, height] = size;
    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    let progress = crate::progress::Progress::start(u64::from(height), "rows");
    rgb.par_chunks_mut(width.max(1) as usize * 3)
        .enumerate()
        .for_each(|(py, row)| {
            let py = py as u32;
            let traced = if aim.flipped_rows {
                height - 1 - py
            } else {
                py
            };
            for (px, out) in row.chunks_mut(3).enumerate() {
                out.copy_from_slice(&tracer.colour(px as u32, traced).map(eight_bit));
            }
            progress.step();
        });
    drop(progress);
    super::raster::Raster { width, height, rgb }
}

/// Which object each pixel's ray sees first (none for the background), row by row from
/// the top left: the image's content without its colours. An object's index fits in a
/// byte (a scene has at most [`crate::problem::MAX_OBJECTS`]), so that a 4096 × 4096
/// image's map holds 32 MiB.
pub fn visible_objects(
    world: &FigureWorld,
    camera: &CameraRay<f32>,
    size: [u32; 2],
    aim: Aim,
) -> Vec<Option<u8>> {
    let tracer = Tracer::new(world, camera, size, None, aim);
    let [width, height] = size;
    (0..height)
        .flat_map(|py| {
            let traced = if aim.flipped_rows {
                height - 1 - py
            } else {
                py
            };
            (0..width).map(move |px| (px, traced))
        })
        .map(|(px, py)| {
            tracer
                .object(px, py)
                .map(|k| u8::try_from(k).expect("at most MAX_OBJECTS objects"))
        })
        .collect()
}
