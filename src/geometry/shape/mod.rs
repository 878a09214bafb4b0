//! The unit geometries of object space, one file per shape behind one abstraction, in the
//! manner of pbrt-v4: what the intersection test finds (`intersect`, pbrt's
//! `BasicIntersect`: the work it did and the hits' t) is kept apart from what is built on a
//! hit (`normal_at`, pbrt's `InteractionFromIntersection`).
//!
//! A shape owns its parameters (read from its problem table by [`ShapeSpec::read`]), its
//! object-space intersection generic over the scalar, its normal, its bounds (for the
//! figure's framing), the view of its steps and its template partial
//! `templates/shape/<name>.<fmt>.tera`. The solver, the documents, the checker, the
//! accuracy tables and the figure's tracer go through [`AnyShape`], the one place that
//! lists the shapes; none of them names a concrete one. Carrying rays and normals between
//! spaces belongs to `solve`.

pub mod cone;
pub mod cube;
pub mod cylinder;
pub mod mesh;
pub mod params;
pub mod plane;
pub mod quadratic;
mod registry;
pub mod revolved;
pub mod sphere;
pub mod triangle;

use std::fmt;

use arrayvec::ArrayVec;
use serde::Serialize;
use smallvec::SmallVec;

use crate::exact::ArithError;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
pub use params::{MeshInput, ParamError, Point, ShapeParams};

pub use cone::Cone;
pub use cube::{Cube, Slabs};
pub use cylinder::Cylinder;
pub use mesh::Mesh;
pub use plane::{Plane, PlaneIntersection};
pub use quadratic::quadratic_roots;
pub use registry::{AnyShape, AnyWork, SHAPES};
pub use revolved::{Extent, Revolved};
pub use sphere::{Quadratic, Sphere};
pub use triangle::{Barycentric, Triangle};

/// Which formulas a shape uses: the textbook ones (the slides'; exact in exact arithmetic)
/// or the numerically stable ones (the default for floats). See `shape::sphere`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Formulas {
    /// The slides' formulas: exact in exact arithmetic.
    Textbook,
    /// Formulas that do not cancel in floating point (the default for floats).
    Stable,
}

impl Formulas {
    /// The default of a mode: textbook for exact, stable for floats.
    pub fn default_for<S: Scalar>() -> Formulas {
        if S::EXACT {
            Formulas::Textbook
        } else {
            Formulas::Stable
        }
    }

    /// Its name in reports: `textbook` or `stable`.
    pub fn name(self) -> &'static str {
        match self {
            Formulas::Textbook => "textbook",
            Formulas::Stable => "stable",
        }
    }
}

/// A ray of object space, r(t) = origin + direction·t; the direction is not normalised, so
/// t is the world ray's t.
#[derive(Clone, Debug, PartialEq)]
pub struct Ray<S> {
    /// The ray's origin in object space.
    pub origin: Vec3<S>,
    /// Its direction in object space, not normalised.
    pub direction: Vec3<S>,
}

impl<S: Scalar> Ray<S> {
    /// r(t).
    pub fn at(&self, t: &S) -> Vec3<S> {
        self.origin.add(&self.direction.scale(t))
    }
}

/// Which part of a shape a hit lies on, as a small integer the shape names
/// ([`Shape::face_name`]): the cube's six faces, a revolved shape's side and caps, and —
/// for a shape made of many — the k-th triangle. A shape of one surface has the one face
/// [`Face::SURFACE`]. An integer rather than a name, so that a hit stays a few words and a
/// mesh's millionth triangle is named as cheaply as a cube's face.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Face(pub u32);

impl Face {
    /// The one face of a shape of one surface (a sphere, a plane, a triangle).
    pub const SURFACE: Face = Face(0);
}

/// One intersection as the test finds it: t, the face it lies on, the object-space point
/// when the shape computes it more accurately than r₀ + v·t (the sphere's stable formulas
/// do) or has it already (a cap's), and the surface coordinates where the shape has them
/// (a triangle's barycentric u, v).
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeHit<S> {
    /// The ray's parameter at the hit.
    pub t: S,
    /// The face the hit lies on.
    pub face: Face,
    /// The object-space point, when the shape computed it.
    pub point: Option<Vec3<S>>,
    /// The barycentric coordinates (u, v) of the point, for a triangle.
    pub barycentric: Option<[S; 2]>,
}

impl<S> ShapeHit<S> {
    /// A hit of a one-surface shape known by its t alone.
    pub fn at(t: S) -> ShapeHit<S> {
        ShapeHit::on(t, Face::SURFACE)
    }

    /// A hit known by its t and its face.
    pub fn on(t: S, face: Face) -> ShapeHit<S> {
        ShapeHit {
            t,
            face,
            point: None,
            barycentric: None,
        }
    }
}

/// How many hits a buffer holds before it spills to the heap: a closed cone's two side
/// roots and its two caps (a sphere, cube or cylinder has two, a plane or triangle one).
pub const INLINE_HITS: usize = 4;

/// The buffer an intersection test writes its hits into, which its caller owns and may
/// reuse: [`INLINE_HITS`] held inline, so that meeting a unit shape allocates nothing, and
/// any number beyond on the heap (no limit on what a shape may find).
pub type Hits<T> = SmallVec<[T; INLINE_HITS]>;

/// What a test records beside its hits. The correction records the work it shows
/// ([`Full`]); a picture, the accuracy timings and a shadow ray only the hits ([`Silent`]):
/// with it, [`Record::keep`] builds nothing and its branch is folded away at compile time,
/// as `std::io::sink()` is a writer that keeps nothing. The one trace of `solve::shading`
/// takes the same recorder for its steps.
pub trait Record {
    /// Whether the steps are kept.
    const KEEPS: bool;

    /// `build()` when steps are kept, else nothing (and `build` is never called).
    #[inline(always)]
    fn keep<W>(build: impl FnOnce() -> W) -> Option<W> {
        if Self::KEEPS { Some(build()) } else { None }
    }
}

/// Keeps every step: the correction's recorder.
pub struct Full;

impl Record for Full {
    const KEEPS: bool = true;
}

/// Keeps the answer alone: the recorder of a picture, of the accuracy timings, of a
/// shadow ray.
pub struct Silent;

impl Record for Silent {
    const KEEPS: bool = false;
}

/// A part of a shape's surface, for deciding where two ways of carrying normals agree
/// ([`Shape::normal_parts`]).
#[derive(Clone, Debug, PartialEq)]
pub struct NormalPart<S> {
    /// The faces the part is made of.
    pub faces: Vec<Face>,
    /// Directions (not normalised) whose agreement decides the part's.
    pub samples: Vec<Vec3<S>>,
}

impl<S: Scalar> NormalPart<S> {
    /// A part with one normal direction (a flat face).
    pub fn flat(faces: Vec<Face>, normal: Vec3<S>) -> NormalPart<S> {
        NormalPart {
            faces,
            samples: vec![normal],
        }
    }

    /// The samples of a part whose normals take every direction (a sphere, a cone's side):
    /// the three axes and two bisectors, agreeing only for a multiple of the identity.
    pub fn every_direction(faces: Vec<Face>) -> NormalPart<S> {
        let (o, i) = (S::from_i64(0), S::from_i64(1));
        NormalPart {
            faces,
            samples: vec![
                Vec3::new(i.clone(), o.clone(), o.clone()),
                Vec3::new(o.clone(), i.clone(), o.clone()),
                Vec3::new(o.clone(), o.clone(), i.clone()),
                Vec3::new(i.clone(), i.clone(), o.clone()),
                Vec3::new(o, i.clone(), i),
            ],
        }
    }
}

/// The box [−1, 1]³, the exact extent of the unit sphere and cube.
pub fn unit_box<S: Scalar>() -> Option<[Vec3<S>; 2]> {
    let (lo, hi) = (S::from_i64(-1), S::from_i64(1));
    Some([
        Vec3::new(lo.clone(), lo.clone(), lo),
        Vec3::new(hi.clone(), hi.clone(), hi),
    ])
}

/// The real roots of a quadratic, ascending: none, one or two, held inline.
pub type Roots<S> = ArrayVec<S, 2>;

/// What an intersection test computed (`work`, the steps the correction shows) and its
/// hits, by ascending t.
#[derive(Clone, Debug, PartialEq)]
pub struct Intersection<S, W> {
    /// The test's steps, as the correction shows them.
    pub work: W,
    /// The hits, by ascending t.
    pub hits: Hits<ShapeHit<S>>,
}

/// Why an intersection test has no finite answer.
#[derive(Clone, Debug, PartialEq)]
pub enum ShapeError {
    /// A parameter is degenerate in this precision (a normal that is zero once rounded).
    Degenerate(&'static str),
    /// Exact arithmetic past its limits, or a division by zero.
    Arith(ArithError),
}

impl From<ArithError> for ShapeError {
    fn from(e: ArithError) -> ShapeError {
        ShapeError::Arith(e)
    }
}

/// Where a shape lies in object space, for the figure's framing and culling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bounds {
    /// Inside the box `min`..`max`, and inside the ball of `radius` about the box's centre.
    Bounded {
        /// The box's lower corner.
        min: [f32; 3],
        /// The box's upper corner.
        max: [f32; 3],
        /// The ball's radius.
        radius: f32,
    },
    /// Unbounded, lying in the plane through `point` with unit normal `normal`: the figure
    /// shows a patch of it around the hit.
    Planar {
        /// A point of the plane.
        point: [f32; 3],
        /// Its unit normal.
        normal: [f32; 3],
    },
}

/// What the intersection test computed, as the shape's steps.
pub trait Work<S: Scalar>: Clone + fmt::Debug {
    /// The names of the test's quantities, in the correction's order: the checker's steps
    /// and the keys of the JSON output (`a`, `b`, `c`, `discriminant` for the sphere).
    const NAMES: &'static [&'static str];

    /// The quantities, in the order of [`Work::NAMES`].
    fn values(&self) -> Vec<&S>;

    /// Each quantity with its name.
    fn quantities(&self) -> Vec<(&'static str, &S)> {
        Self::NAMES.iter().copied().zip(self.values()).collect()
    }

    /// The quantities whose sign decides whether the ray meets the shape (Δ; n·v). An
    /// interval twin decides hit or miss when none of them contains zero.
    fn deciding(&self) -> Vec<&S>;

    /// Whether the quantities the decision rests on are finite numbers. With the stable
    /// formulas some quantities are shown for the correction only and may overflow alone.
    fn is_finite(&self, formulas: Formulas) -> bool;

    /// The test redone with the sign of B wrong, where the test is a quadratic
    /// At² + Bt + C = 0: the quantities that change and the roots it then gives. The
    /// checker names the slip when a student's value is one of these.
    fn wrong_sign_of_b(&self) -> Option<Slipped<S>> {
        None
    }

    /// The test redone with the radius forgotten, where the test is the unit sphere's
    /// quadratic: C = r₀·r₀ instead of r₀·r₀ − 1, so Δ − 4A for Δ, and the roots it gives.
    fn radius_forgotten(&self) -> Option<Slipped<S>> {
        None
    }

    /// Whether the quantities mean what their names say here: a cylinder's or cone's
    /// quadratic is no quadratic when A = 0, and its JSON entry is then null.
    fn quantities_apply(&self) -> bool {
        true
    }

    /// The roots the test found but did not keep (a cylinder's side roots beyond its
    /// bounds): the checker names the slip of keeping one.
    fn rejected_roots(&self) -> Vec<&S> {
        Vec::new()
    }

    /// Named groups of numbers beside the quantities, for the JSON output: the cube's
    /// slabs, each axis's (t_enter, t_exit), or none for an axis the ray is parallel to.
    fn groups(&self) -> Vec<(&'static str, Option<Vec<&S>>)> {
        Vec::new()
    }

    /// Keys of the JSON output beside the work's (a mesh's `triangles`, `bounding_box`,
    /// `box_hit`, `tested`), every number through `show`.
    fn details(&self, _show: &impl ShowNumbers) -> Vec<(&'static str, serde_json::Value)> {
        Vec::new()
    }
}

/// A shape's test redone with a slip: the quantities that change, by name, and the roots.
#[derive(Clone, Debug, PartialEq)]
pub struct Slipped<S> {
    /// The quantities the slip changes, by name.
    pub quantities: Vec<(&'static str, S)>,
    /// Ascending.
    pub roots: Vec<S>,
}

/// A unit geometry of object space in the precision `S`.
///
/// Laws: `intersect` returns its hits by ascending t, each on the surface up to the
/// precision's rounding; `normal_at` of a hit is a unit vector perpendicular to the surface
/// (outward for a closed shape, the shape's own normal for a plane), never flipped toward
/// the ray.
pub trait Shape<S: Scalar>: Clone + fmt::Debug {
    /// What the test computed.
    type Work: Work<S>;

    /// The shape's name: `shape = "<name>"` in problem files, `templates/shape/<name>.*`,
    /// the catalogues' `*_<name>` keys.
    const NAME: &'static str;

    /// The key of the work in the JSON output (`quadratic` for the sphere).
    const WORK_KEY: &'static str;

    /// Whether a hit carries barycentric coordinates (u, v) on a triangle: the checker
    /// then asks them.
    const BARYCENTRIC: bool = false;

    /// The intersections of the ray with the shape (pbrt's `BasicIntersect`): its hits
    /// appended to `hits` by ascending t (an empty buffer on entry), and what the test
    /// computed when `R` keeps it (`None` with [`Silent`], which builds nothing the hits
    /// do not need). The hits are written in place rather than returned, so that meeting a
    /// ray moves no list about; [`AnyShape::intersect`] returns both as an
    /// [`Intersection`].
    fn intersect<R: Record>(
        &self,
        ray: &Ray<S>,
        formulas: Formulas,
        hits: &mut Hits<ShapeHit<S>>,
    ) -> Result<Option<Self::Work>, ShapeError>;

    /// The unit normal at a hit's object-space point on `face`, the face its test found, or
    /// found from the point when `None` (pbrt's `InteractionFromIntersection`).
    fn normal_at(
        &self,
        point: &Vec3<S>,
        face: Option<Face>,
        formulas: Formulas,
    ) -> Result<Vec3<S>, ArithError>;

    /// Whether the normal is the same all over `face` (a plane, a cube's face, a cap),
    /// rather than turning from point to point (a sphere, a cylinder's side).
    fn flat(&self, _face: Option<Face>) -> bool {
        false
    }

    /// The surface's own normal on `face` in object space, when it differs from the
    /// shading normal `normal_at` gives (a smooth triangle's plane, under its interpolated
    /// normal): a float mode's secondary rays leave the surface along it, as pbrt spawns
    /// rays along the geometric normal, so that they cannot meet the surface they leave.
    /// None where the two are one.
    fn geometric_normal(&self, _face: Option<Face>) -> Option<Vec3<S>> {
        None
    }

    /// The parts of the surface by the directions of their normals: for each part (a flat
    /// face, a cap, a curved side), the faces it is made of and directions whose normals
    /// decide, for any symmetric map A, whether A·n ∥ n at every normal of the part. A flat
    /// face's one normal; a cylinder's side x, z and their bisector (a symmetric map with
    /// three eigenvectors in a plane is a multiple of the identity there); a sphere's or a
    /// cone's side the axes and two bisectors, whose agreement makes A a multiple of the
    /// identity, as agreement all over those curved parts does. The correction decides by
    /// them whether the slides' M·n agrees with the inverse transpose all over a part, on
    /// the other parts, or somewhere only (A = LᵀL for the linear part L of M).
    fn normal_parts(&self) -> Vec<NormalPart<S>>;

    /// Whether the surface bounds a solid, so that a ray meeting it from behind (the
    /// outward normal pointing along the ray) is inside it: a sphere, a cube, a cylinder or
    /// cone whose every end is capped or unbounded. A plane, a triangle, an open tube have
    /// no inside: a ray meets their back face from outside.
    fn encloses(&self) -> bool {
        false
    }

    /// The name the documents give `face` (the cube's `"+x"`, a cylinder's `"side"`), or
    /// `None` for a shape of one surface.
    fn face_name(&self, _face: Face) -> Option<&'static str> {
        None
    }

    /// The element `face` is, for a shape made of many (a mesh's triangle, from 0).
    fn element(&self, _face: Face) -> Option<u32> {
        None
    }

    /// Whether `face` is a cap: a flat disk closing a curved side (a closed cylinder's or
    /// cone's ends), the part of the test students forget.
    fn is_cap(&self, _face: Face) -> bool {
        false
    }

    /// The object-space normal at `point` of `face` as a student finds it by the slip the
    /// shape's own formula invites, where it has one (the cone's side with the sign of y′
    /// taken the other way): `None` where it has none, or where the slip gives the true
    /// normal or none.
    fn slipped_normal(&self, _point: &Vec3<S>, _face: Face) -> Option<Vec3<S>> {
        None
    }

    /// The corners of the triangle `face` lies on, in object space, for a shape made of
    /// triangles (a triangle, a mesh's): the figure outlines the hit one.
    fn triangle_corners(&self, _face: Face) -> Option<[Vec3<S>; 3]> {
        None
    }

    /// The shape's box in object space, exactly: its minimum and maximum corners, or
    /// `None` for an unbounded shape (a plane, an open-ended cylinder or cone). A group's
    /// box is the union of its children's, carried by their placements.
    fn extent(&self) -> Option<[Vec3<S>; 2]> {
        None
    }

    /// Where the shape lies in object space.
    fn bounds(&self) -> Bounds;

    /// The shape with every parameter converted by `f` (exact to a float mode, or a float
    /// mode to the figure's f32).
    fn map_scalars<T: Scalar>(&self, f: &dyn Fn(&S) -> T) -> Self::In<T>;

    /// The same shape in another precision.
    type In<T: Scalar>: Shape<T>;

    /// What the shape's template partial receives: its parameters and its work, each
    /// number shown by `policy`.
    fn view(&self, work: &Self::Work, policy: &impl ShowNumbers) -> serde_json::Value;
}

/// A shape as a problem file gives it: its keys in the `[object]` table.
pub trait ShapeSpec: Shape<crate::exact::Exact> + Sized {
    /// The keys of the `[object]` table the shape reads, beside `shape` and the placement.
    const KEYS: &'static [&'static str];

    /// The shape's template partials: (format, built-in text of
    /// `templates/shape/<name>.<format>.tera`), for `md` and `tex`.
    const TEMPLATES: &'static [(&'static str, &'static str)];

    /// Reads the shape's parameters, refusing a degenerate one at its place.
    fn read(params: &mut dyn ShapeParams) -> Result<Self, ParamError>;

    /// The shape's parameters as Unicode text, under the capital names its catalogue
    /// sentence `shape_<name>` uses (the plane's `POINT` and `NORMAL`), for a one-line
    /// statement such as a Moodle question's; a `VARIANT` picks the sentence
    /// `shape_<name>_<variant>` (the cylinder's `open` or `closed`).
    fn parameters(&self) -> Vec<(&'static str, String)>;
}

/// How a shape's numbers are written into the view of its steps (what its template
/// partial receives): the documents' display policy implements it, so that a shape knows
/// no document. A number's view is an object with its forms (`tex`, `decimal`, …); see
/// `document::view::Shown`.
pub trait ShowNumbers {
    /// A number's view.
    fn number<S: Scalar>(&self, x: &S) -> serde_json::Value;
    /// A vector's view.
    fn vector<S: Scalar>(&self, v: &Vec3<S>) -> serde_json::Value;
    /// A number as LaTeX alone.
    fn tex<S: Scalar>(&self, x: &S) -> String;
    /// Text a shape read from a file (an obj model's `o`/`g` name, its file name), made
    /// safe for the document's format: a shape never puts such text into a view raw.
    fn text(&self, raw: &str) -> serde_json::Value;
}

/// A vector as plain text with Unicode symbols: `(3, −√2/2, 0)`.
pub fn plain_vector(v: &Vec3<crate::exact::Exact>) -> String {
    let [x, y, z] = v.to_array().map(|c| c.to_unicode());
    format!("({x}, {y}, {z})")
}

/// Values by name, serialised as a map in the given order.
#[derive(Clone, Debug)]
pub struct Named<T>(pub Vec<(&'static str, T)>);

/// A map from the shape's own names to `T`: which names depends on the shape, so the
/// schema lists none and says what every value is.
impl<T: schemars::JsonSchema> schemars::JsonSchema for Named<T> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        format!("Named_{}", T::schema_name()).into()
    }

    fn json_schema(generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let value = generator.subschema_for::<T>();
        schemars::json_schema!({
            "type": "object",
            "additionalProperties": value,
        })
    }
}

impl<T: Serialize> Serialize for Named<T> {
    fn serialize<Z: serde::Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}
