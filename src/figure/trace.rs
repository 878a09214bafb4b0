//! Tracing one panel: the objects (each a unit shape or a plane patch, moved by its
//! matrix), a ground plane with a grid and the objects' shadows, lit by one directional
//! light.
//!
//! The object is intersected the way the course teaches, by the correction's own meeting
//! of a ray (`solve::meet`, at f32): each camera ray is carried into object space by
//! M(world→object), intersected with the unit shape there (t is the same in both spaces),
//! and the hit's normal carried back by the inverse transpose (`solve::Met::surface`).
//! This file keeps only what a picture adds: the patch of an unbounded shape, a bounding
//! sphere to skip objects a ray cannot meet, the ground, its grid and the light.
//!
//! The ground's grid is drawn filtered: each line's coverage of the pixel's footprint on the
//! ground (from the ray's differentials toward the next pixel across and down), so that it
//! needs no supersampling and shows no moiré toward the horizon. Supersampling is kept for
//! where a pixel's neighbours see another [`Region`].

use glam::{Mat4, Vec3};

use super::Rgb;
use crate::geometry::linalg;
use crate::geometry::shape::{Face, Silent};
use crate::solve::{Formulas, Prepared, meet};

/// The part of an unbounded shape a panel shows: a square through `center`, half side
/// `half` along the tangents `u` and `v` (object space).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Patch {
    pub center: Vec3,
    pub u: Vec3,
    pub v: Vec3,
    pub half: f32,
}

/// The nearest t the tracer accepts, so that a ray leaving a surface does not meet it again.
pub const T_MIN: f32 = 1e-4;

fn ours(v: Vec3) -> linalg::Vec3<f32> {
    linalg::Vec3::new(v.x, v.y, v.z)
}

fn glam_vec(v: &linalg::Vec3<f32>) -> Vec3 {
    Vec3::new(v.x, v.y, v.z)
}

fn ours_mat(m: Mat4) -> linalg::Mat4<f32> {
    linalg::Mat4 {
        rows: std::array::from_fn(|row| m.row(row).to_array()),
    }
}

/// What a panel traces: its objects, the ground and the light.
#[derive(Clone, Debug)]
pub struct TracedScene {
    pub objects: Vec<TracedObject>,
    pub ground_y: f32,
    pub grid_step: f32,
    /// Unit vector toward the light.
    pub light: Vec3,
}

/// One object of a panel.
#[derive(Clone, Debug)]
pub struct TracedObject {
    /// The shape and its matrices in the panel's space, as the correction meets a ray.
    pub prepared: Prepared<f32>,
    /// For an unbounded shape, the patch shown.
    pub patch: Option<Patch>,
    /// A world-space sphere (centre, radius²) around the object, when it is bounded: rays
    /// that miss it skip the object test.
    pub bound: Option<(Vec3, f32)>,
}

/// What a camera ray sees, as far as sharp edges in the picture go: between two
/// neighbouring pixels that see the same region the colour varies smoothly (a sphere's
/// light and shade, the ground's fade, its filtered grid), so one sample a pixel draws it;
/// where they see different regions (an outline, a cube's edge, a shadow's border) the
/// pixel is supersampled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Region {
    Background,
    /// The object of this index, on this face (a cube's `"+x"`, a cylinder's cap).
    Object(u32, Face),
    Ground {
        shadowed: bool,
    },
}

/// ⌊x⌋ without a call into libm (the baseline x86-64 target has no rounding instruction):
/// a float of magnitude 2²³ or more is already a whole number, and below that the
/// conversion to i32 is exact.
fn floor(x: f32) -> f32 {
    if x.abs() >= 8_388_608.0 {
        return x;
    }
    let whole = x as i32 as f32;
    if whole > x { whole - 1.0 } else { whole }
}

/// A grid line's half width, in grid steps.
const LINE_HALF_WIDTH: f32 = 0.02;

/// The fraction of the interval `q ± width/2` (in grid steps) that the grid lines at the
/// integers cover: the box-filtered line pattern, exact for a footprint of any width.
fn line_coverage(q: f32, width: f32) -> f32 {
    let band = 2.0 * LINE_HALF_WIDTH;
    // The measure of the lines' part of (−∞, x], up to a constant.
    let covered = |x: f32| {
        let shifted = x + LINE_HALF_WIDTH;
        let whole = floor(shifted);
        whole * band + (shifted - whole).min(band)
    };
    if width <= 1e-6 {
        let shifted = q + LINE_HALF_WIDTH;
        return f32::from(u8::from(shifted - floor(shifted) < band));
    }
    ((covered(q + width / 2.0) - covered(q - width / 2.0)) / width).clamp(0.0, 1.0)
}

/// A camera ray: its origin, its unit direction, and the directions (of any length) of the
/// rays one sample across and one sample down, whose ground points give the sample's
/// footprint.
#[derive(Clone, Copy, Debug)]
pub struct CameraRay {
    pub origin: Vec3,
    pub direction: Vec3,
    pub across: Vec3,
    pub down: Vec3,
}

/// The background's colour.
pub const BACKGROUND: Rgb = [0.97, 0.975, 0.98];
/// An object's colour, unlit.
pub const OBJECT: Rgb = [0.25, 0.48, 0.85];
const GROUND: Rgb = [0.88, 0.87, 0.84];
const GRID: Rgb = [0.74, 0.73, 0.70];
const AMBIENT: f32 = 0.28;

impl TracedObject {
    /// Whether the ray (unit direction) can meet the object at t > 0.
    pub fn may_hit(&self, origin: Vec3, direction: Vec3) -> bool {
        self.bound.is_none_or(|(center, r2)| {
            let oc = center - origin;
            let along = oc.dot(direction);
            let miss2 = oc.length_squared() - along * along;
            miss2 <= r2 && (along > 0.0 || oc.length_squared() <= r2)
        })
    }

    /// The object placed by `object_to_world` (its inverse `world_to_object`).
    pub fn new(
        shape: crate::geometry::shape::AnyShape<f32>,
        object_to_world: Mat4,
        world_to_object: Mat4,
        patch: Option<Patch>,
        bound: Option<(Vec3, f32)>,
    ) -> TracedObject {
        TracedObject {
            prepared: Prepared::placed(ours_mat(object_to_world), ours_mat(world_to_object), shape),
            patch,
            bound,
        }
    }

    /// The height of the panel's space at which this object is a horizontal plane (its
    /// normal carried by the inverse transpose along ±y), if it is one: a floor.
    pub fn horizontal_plane(&self) -> Option<f32> {
        let crate::geometry::shape::Bounds::Planar { point, normal } = self.prepared.shape.bounds()
        else {
            return None;
        };
        let normal = glam_vec(&crate::geometry::transform::normal_to_world(
            &self.prepared.world_to_object,
            &ours(Vec3::from(normal)),
        ));
        let point = glam_vec(
            &self
                .prepared
                .object_to_world
                .transform_point(&ours(Vec3::from(point))),
        );
        let length = normal.length();
        (length > 0.0 && normal.x.abs().max(normal.z.abs()) <= 1e-5 * length).then_some(point.y)
    }

    /// The nearest intersection of the ray with the object: t and the world normal.
    pub fn hit_object(&self, origin: Vec3, direction: Vec3) -> Option<(f32, Vec3)> {
        if !self.may_hit(origin, direction) {
            return None;
        }
        self.hit_face(origin, direction)
            .map(|(t, normal, _)| (t, normal))
    }

    /// The nearest intersection past [`T_MIN`] and inside the patch, with the face it lies
    /// on: the correction's meeting of the ray, the hit carried back by its inverse
    /// transpose. A hit without a normal (a cone's apex) is no hit for a picture.
    fn hit_face(&self, origin: Vec3, direction: Vec3) -> Option<(f32, Vec3, Face)> {
        let (origin, direction) = (ours(origin), ours(direction));
        let met =
            meet::<f32, Silent>(&self.prepared, &origin, &direction, Formulas::Textbook).ok()?;
        let i = met.hits.iter().position(|h| {
            let inside = self.patch.is_none_or(|p| {
                let d = glam_vec(&h.point_object) - p.center;
                d.dot(p.u).abs() <= p.half && d.dot(p.v).abs() <= p.half
            });
            h.t > T_MIN && inside
        })?;
        let surface = met
            .surface(&self.prepared, i, &origin, &direction, Formulas::Textbook)
            .ok()?;
        Some((
            met.hits[i].t,
            glam_vec(&surface.normal_world),
            met.hits[i].face,
        ))
    }
}

impl TracedScene {
    /// How much of the sample's footprint around the ground point `p` the grid's lines
    /// cover (0 to 1): the footprint's extent along x and z is the spread of the ground
    /// points of the next samples across and down (GLSL's `fwidth`); a neighbour ray that
    /// misses the ground leaves the footprint a whole grid step wide.
    fn grid_line(&self, p: Vec3, ray: &CameraRay) -> f32 {
        let on_ground = |d: Vec3| {
            (d.y < -1e-6).then(|| ray.origin + d * ((self.ground_y - ray.origin.y) / d.y))
        };
        let step = self.grid_step;
        let (across, down) = (on_ground(ray.across), on_ground(ray.down));
        let spread = |axis: fn(Vec3) -> f32| match (across, down) {
            (Some(a), Some(b)) => ((axis(a) - axis(p)).abs() + (axis(b) - axis(p)).abs()) / step,
            _ => 1.0,
        };
        let cover_x = line_coverage(p.x / step, spread(|v| v.x));
        let cover_z = line_coverage(p.z / step, spread(|v| v.z));
        1.0 - (1.0 - cover_x) * (1.0 - cover_z)
    }

    /// The nearest intersection of the ray with any object: t and the world normal.
    pub fn hit_object(&self, origin: Vec3, direction: Vec3) -> Option<(f32, Vec3)> {
        self.objects
            .iter()
            .filter_map(|o| o.hit_object(origin, direction))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }

    /// The colour seen along one camera ray, and the region it lies in.
    pub fn shade(&self, ray: &CameraRay) -> (Rgb, Region) {
        let (origin, direction) = (ray.origin, ray.direction);
        let object = self
            .objects
            .iter()
            .enumerate()
            .filter(|(_, o)| o.may_hit(origin, direction))
            .filter_map(|(k, o)| {
                o.hit_face(origin, direction)
                    .map(|(t, normal, face)| (t, normal, Region::Object(k as u32, face)))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let ground_t = if direction.y < -1e-6 {
            (self.ground_y - origin.y) / direction.y
        } else {
            f32::INFINITY
        };
        match object {
            Some((t, mut normal, region)) if t < ground_t => {
                if normal.dot(direction) > 0.0 {
                    // The back of a plane patch is lit like its front.
                    normal = -normal;
                }
                let diffuse = normal.dot(self.light).max(0.0);
                let k = AMBIENT + (1.0 - AMBIENT) * diffuse;
                (OBJECT.map(|c| c * k), region)
            }
            _ if ground_t.is_finite() && ground_t > 0.0 => {
                let p = origin + direction * ground_t;
                let line = self.grid_line(p, ray);
                let base: Rgb = std::array::from_fn(|i| GROUND[i] + (GRID[i] - GROUND[i]) * line);
                let lift = p + Vec3::Y * 1e-3;
                let shadowed = self.hit_object(lift, self.light).is_some();
                let k = if shadowed { 0.62 } else { 1.0 };
                // Fade the ground into the background far away.
                let fade = (-(ground_t / (self.grid_step * 30.0))).exp();
                (
                    std::array::from_fn(|i| base[i] * k * fade + BACKGROUND[i] * (1.0 - fade)),
                    Region::Ground { shadowed },
                )
            }
            _ => (BACKGROUND, Region::Background),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_without_libm_is_floor() {
        let mut x = -70_000_000.0f32;
        let mut checked = 0;
        // Steps that land on whole numbers, halves and in between, across ±2²³ and beyond.
        while x < 70_000_000.0 {
            for v in [x, x + 0.5, x - 0.25, x.next_up(), x.next_down()] {
                assert_eq!(floor(v).to_bits(), v.floor().to_bits(), "floor({v})");
                checked += 1;
            }
            x += 123_456.75;
        }
        for v in [
            0.0f32,
            -0.0,
            0.3,
            -0.3,
            1.0,
            -1.0,
            8_388_607.5,
            -8_388_607.5,
            1e30,
            -1e30,
        ] {
            assert_eq!(floor(v), v.floor(), "floor({v})");
        }
        assert!(checked > 5000);
    }

    #[test]
    fn the_filtered_grid_covers_what_its_lines_cover() {
        let band = 2.0 * LINE_HALF_WIDTH;
        // A point footprint: on a line within its half width, off it beyond.
        assert_eq!(line_coverage(3.0, 0.0), 1.0);
        assert_eq!(line_coverage(3.0 + 0.9 * LINE_HALF_WIDTH, 0.0), 1.0);
        assert_eq!(line_coverage(-2.0 - 0.9 * LINE_HALF_WIDTH, 0.0), 1.0);
        assert_eq!(line_coverage(3.5, 0.0), 0.0);
        // A footprint of whole grid steps covers the lines' share of a step, wherever it is.
        for q in [0.0f32, 0.13, 0.5, 7.77, -3.2] {
            for steps in [1.0f32, 2.0, 5.0] {
                let c = line_coverage(q, steps);
                assert!((c - band).abs() < 1e-4, "q = {q}, width = {steps}: {c}");
            }
        }
        // A footprint of a tenth of a step centred on a line holds the whole line (0.04 of
        // a step) in its 0.1: coverage 0.4; centred between two lines, none.
        assert!((line_coverage(4.0, 0.1) - 0.4).abs() < 1e-4);
        assert_eq!(line_coverage(4.5, 0.1), 0.0);
        // Half inside: a footprint from the line's centre outward.
        let c = line_coverage(4.0 + 0.05, 0.1);
        assert!((c - LINE_HALF_WIDTH / 0.1).abs() < 1e-4, "{c}");
    }
}
