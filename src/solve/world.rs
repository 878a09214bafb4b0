//! The world a ray is traced through, prepared once in a precision: each object's matrices
//! composed and its shape converted ([`Prepared`]), its material's numbers, the lights,
//! the depth, and how a secondary ray leaves a surface. The correction's shading, its
//! secondary rays and the camera's image all trace through one `World`, with the one
//! trace of `solve::shading`; only what they record differs ([`Record`]).

use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
/// What a trace records: the shapes' recorder, which the shading's steps follow too.
pub use crate::geometry::shape::{Full, Record, Silent};
use crate::problem::{Light, Material, Object, Scene};
use crate::solve::groups::{GroupFrame, group_frames};
use crate::solve::{Formulas, Prepared, SolveError, vec3};

/// A material's numbers in the precision of the trace.
#[derive(Clone, Debug)]
pub struct Surface<S> {
    /// RGB, each from 0 to 1.
    pub colour: [S; 3],
    /// The ambient coefficient.
    pub ambient: S,
    /// The diffuse coefficient.
    pub diffuse: S,
    /// The specular coefficient.
    pub specular: S,
    /// The specular exponent.
    pub shininess: u32,
    /// How much the surface reflects.
    pub reflective: S,
    /// How much light passes through it.
    pub transparency: S,
    /// The refractive index.
    pub refractive_index: S,
}

impl<S: Scalar> Surface<S> {
    /// A material in this precision.
    pub fn of(m: &Material) -> Surface<S> {
        Surface {
            colour: vec3::<S>(&m.colour).to_array(),
            ambient: S::from_exact(&m.ambient),
            diffuse: S::from_exact(&m.diffuse),
            specular: S::from_exact(&m.specular),
            shininess: m.shininess,
            reflective: S::from_exact(&m.reflective),
            transparency: S::from_exact(&m.transparency),
            refractive_index: S::from_exact(&m.refractive_index),
        }
    }
}

/// A point light in the precision of the trace.
#[derive(Clone, Debug)]
pub struct WorldLight<S> {
    /// Its position in the world.
    pub position: Vec3<S>,
    /// Its intensity, RGB.
    pub intensity: [S; 3],
}

/// One object of the world: prepared, with its material.
#[derive(Clone, Debug)]
pub struct WorldObject<S> {
    /// The object's matrices and shape in this precision.
    pub prepared: Prepared<S>,
    /// Its material in this precision.
    pub surface: Surface<S>,
}

/// How a secondary ray leaves a surface in a float mode (in exact mode it leaves from the
/// point itself: no rounding to step over).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Offset {
    /// By the point's rounding-error bound, its interval twin's width: the correction's,
    /// which certifies that the ray cannot meet the surface it leaves.
    ErrorBound,
    /// By this fraction of the size of the numbers the point came from, per coordinate:
    /// the book's over_point scaled to the point, for a picture, where a twin per pixel
    /// would cost more than the picture.
    Relative(f64),
}

/// Ways a student's ray tracer departs from the book's model, which `compare` renders to
/// name a mistake by reproducing it; none in the correction ([`Departures::NONE`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Departures {
    /// The normal carried to the world by M(object→world)·n, the slides' method, instead of
    /// the inverse transpose.
    pub normal_m_n: bool,
    /// The surface shadows its own point (a shadow ray from the point itself, no offset):
    /// acne's colour where the light is seen.
    pub self_shadow: bool,
    /// The ambient term left out.
    pub no_ambient: bool,
    /// The light vector L − P used without normalising it.
    pub light_not_normalised: bool,
    /// The reflected and refracted colours added whole, without Schlick's weights.
    pub no_schlick: bool,
}

impl Departures {
    /// The book's model.
    pub const NONE: Departures = Departures {
        normal_m_n: false,
        self_shadow: false,
        no_ambient: false,
        light_not_normalised: false,
        no_schlick: false,
    };
}

/// The world a ray is traced through.
#[derive(Clone, Debug)]
pub struct World<'a, S> {
    /// The objects, in the scene's order.
    pub objects: Vec<WorldObject<S>>,
    /// The lights, in the scene's order.
    pub lights: Vec<WorldLight<S>>,
    /// The problem's objects, for the correction's error bounds (a twin solve).
    pub source: &'a [Object],
    /// The formulas the shapes use.
    pub formulas: Formulas,
    /// How secondary rays leave a surface in a float mode.
    pub offset: Offset,
    /// The book's model, or a student's mistakes (`compare` only).
    pub departures: Departures,
    /// The scene's groups, whose boxes a shadow ray meets first (none: every object is
    /// tested).
    pub groups: Vec<GroupFrame<S>>,
}

impl<'a, S: Scalar> World<'a, S> {
    /// The objects and lights converted into `S` once.
    pub fn new(
        objects: &'a [Object],
        lights: &[Light],
        formulas: Formulas,
        offset: Offset,
    ) -> Result<World<'a, S>, SolveError> {
        Ok(World {
            objects: objects
                .iter()
                .map(|o| {
                    Ok(WorldObject {
                        prepared: Prepared::new(o)?,
                        surface: Surface::of(&o.material),
                    })
                })
                .collect::<Result<_, SolveError>>()?,
            lights: lights
                .iter()
                .map(|l| WorldLight {
                    position: vec3(&l.position),
                    intensity: vec3::<S>(&l.intensity).to_array(),
                })
                .collect(),
            source: objects,
            formulas,
            offset,
            departures: Departures::NONE,
            groups: Vec::new(),
        })
    }
    /// The same world with `scene`'s groups: a shadow ray is met by each group's box
    /// before the objects under it, as the main ray is.
    pub fn with_groups(mut self, scene: &Scene) -> Result<World<'a, S>, SolveError> {
        self.groups = group_frames::<S>(scene)?;
        Ok(self)
    }

    /// The refractive index of object `k`'s medium, or the empty space's (1).
    pub fn index(&self, k: Option<usize>) -> S {
        match k {
            Some(k) => self.objects[k].surface.refractive_index.clone(),
            None => S::from_i64(1),
        }
    }
}

/// A point's rounding-error bound per coordinate under [`Offset::Relative`]: `fraction` of
/// the size of the numbers it came from (its own, the ray's origin's, and t).
pub fn relative_error<S: Scalar>(
    fraction: f64,
    point: &Vec3<S>,
    origin: &Vec3<S>,
    t: &S,
) -> [f64; 3] {
    let size = |v: &Vec3<S>| {
        v.to_array()
            .iter()
            .map(|c| c.to_f64().abs())
            .fold(0.0, f64::max)
    };
    let reach = size(point).max(size(origin)) + t.to_f64().abs();
    [fraction * (1.0 + reach); 3]
}
