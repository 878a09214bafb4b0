//! The list of shapes: the one place outside each shape's own file that names them.
//!
//! [`AnyShape`] is a closed set dispatched by `match`, as pbrt-v4's `Shape` is a tagged
//! pointer dispatched to each shape's methods: the shapes stay generic over the scalar
//! (no trait object can be), and each call goes straight to the shape's own code. Adding a
//! shape is a variant in [`AnyShape`] and [`AnyWork`], a line in `dispatch!` and one in
//! [`SHAPES`]; see `docs/adding-a-shape.md`.

use crate::exact::{ArithError, Exact};
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::ShowNumbers;
use crate::geometry::shape::params::{ParamError, ShapeParams};
use crate::geometry::shape::{
    Barycentric, Bounds, Cone, Cube, Cylinder, Face, Formulas, Full, Hits, Intersection, Mesh,
    NormalPart, Plane, PlaneIntersection, Quadratic, Ray, Record, Revolved, Shape, ShapeError,
    ShapeHit, ShapeSpec, Slabs, Slipped, Sphere, Triangle, Work,
};

/// One of the shapes, in the precision `S` (exact as the problem gives it).
#[derive(Clone, Debug, PartialEq)]
pub enum AnyShape<S = Exact> {
    /// The unit sphere.
    Sphere(Sphere),
    /// A plane.
    Plane(Plane<S>),
    /// The cube [−1, 1]³.
    Cube(Cube),
    /// A cylinder about y.
    Cylinder(Cylinder<S>),
    /// A double cone about y.
    Cone(Cone<S>),
    /// A triangle.
    Triangle(Triangle<S>),
    /// A triangle mesh.
    Mesh(Mesh<S>),
}

/// What one of the shapes' intersection tests computed. The works of many quantities (the
/// cube's three slabs, a revolved shape's side and caps, the triangle's Möller–Trumbore
/// steps) are boxed, so that the work a solve carries about is the size of a quadratic's
/// (a sphere's trace moved a cone's inline work about: a fifth of its f64 time). Only the
/// correction builds a work ([`Full`]).
#[derive(Clone, Debug, PartialEq)]
pub enum AnyWork<S> {
    /// The sphere's quadratic.
    Sphere(Quadratic<S>),
    /// The plane's numerator and denominator.
    Plane(PlaneIntersection<S>),
    /// The cube's three slabs.
    Cube(Box<Slabs<S>>),
    /// The cylinder's side and caps.
    Cylinder(Box<Revolved<S>>),
    /// The cone's side and caps.
    Cone(Box<Revolved<S>>),
    /// Möller–Trumbore's steps.
    Triangle(Box<Barycentric<S>>),
    /// The mesh's boxes and triangles tested.
    Mesh(Box<crate::geometry::shape::mesh::MeshWork<S>>),
}

/// Each shape's name in problem files, its keys, and how to read it.
pub struct ShapeEntry {
    pub name: &'static str,
    pub keys: &'static [&'static str],
    /// (format, built-in partial text).
    pub templates: &'static [(&'static str, &'static str)],
    read: fn(&mut dyn ShapeParams) -> Result<AnyShape, ParamError>,
}

impl ShapeEntry {
    pub fn read(&self, params: &mut dyn ShapeParams) -> Result<AnyShape, ParamError> {
        (self.read)(params)
    }
}

/// The shapes a problem file may name, in the order messages list them.
pub const SHAPES: &[ShapeEntry] = &[
    ShapeEntry {
        name: <Sphere as Shape<Exact>>::NAME,
        keys: Sphere::KEYS,
        templates: Sphere::TEMPLATES,
        read: |p| Sphere::read(p).map(AnyShape::Sphere),
    },
    ShapeEntry {
        name: <Plane as Shape<Exact>>::NAME,
        keys: Plane::KEYS,
        templates: Plane::TEMPLATES,
        read: |p| Plane::read(p).map(AnyShape::Plane),
    },
    ShapeEntry {
        name: <Cube as Shape<Exact>>::NAME,
        keys: Cube::KEYS,
        templates: Cube::TEMPLATES,
        read: |p| Cube::read(p).map(AnyShape::Cube),
    },
    ShapeEntry {
        name: <Cylinder as Shape<Exact>>::NAME,
        keys: Cylinder::KEYS,
        templates: Cylinder::TEMPLATES,
        read: |p| Cylinder::read(p).map(AnyShape::Cylinder),
    },
    ShapeEntry {
        name: <Cone as Shape<Exact>>::NAME,
        keys: Cone::KEYS,
        templates: Cone::TEMPLATES,
        read: |p| Cone::read(p).map(AnyShape::Cone),
    },
    ShapeEntry {
        name: <Triangle as Shape<Exact>>::NAME,
        keys: Triangle::KEYS,
        templates: Triangle::TEMPLATES,
        read: |p| Triangle::read(p).map(AnyShape::Triangle),
    },
    ShapeEntry {
        name: <Mesh as Shape<Exact>>::NAME,
        keys: Mesh::KEYS,
        templates: Mesh::TEMPLATES,
        read: |p| Mesh::read(p).map(AnyShape::Mesh),
    },
];

/// `$body` with `$s` bound to the concrete shape of `$shape`, whichever it is.
macro_rules! dispatch {
    ($shape:expr, $s:ident => $body:expr) => {
        match $shape {
            AnyShape::Sphere($s) => $body,
            AnyShape::Plane($s) => $body,
            AnyShape::Cube($s) => $body,
            AnyShape::Cylinder($s) => $body,
            AnyShape::Cone($s) => $body,
            AnyShape::Triangle($s) => $body,
            AnyShape::Mesh($s) => $body,
        }
    };
}

/// `$body` with `$w` bound to the concrete work of `$work`.
macro_rules! dispatch_work {
    ($work:expr, $w:ident => $body:expr) => {
        match $work {
            AnyWork::Sphere($w) => $body,
            AnyWork::Plane($w) => $body,
            AnyWork::Cube($w) => $body,
            AnyWork::Cylinder($w) => $body,
            AnyWork::Cone($w) => $body,
            AnyWork::Triangle($w) => $body,
            AnyWork::Mesh($w) => $body,
        }
    };
}

impl<S: Scalar> AnyShape<S> {
    /// The shape's name (`sphere`, `plane`).
    pub fn name(&self) -> &'static str {
        dispatch!(self, s => shape_name::<S, _>(s))
    }

    /// Whether a hit carries barycentric coordinates (see [`Shape::BARYCENTRIC`]).
    pub fn barycentric(&self) -> bool {
        dispatch!(self, s => barycentric::<S, _>(s))
    }

    /// Whether the shape is made of elements a hit names (a mesh's triangles; see
    /// [`Shape::element`]).
    pub fn has_elements(&self) -> bool {
        dispatch!(self, s => Shape::<S>::element(s, Face(0)).is_some())
    }

    /// The key of the work in the JSON output.
    pub fn work_key(&self) -> &'static str {
        dispatch!(self, s => work_key::<S, _>(s))
    }

    /// The keys of the shape's work that the checker accepts, in order.
    pub fn quantity_names(&self) -> &'static [&'static str] {
        dispatch!(self, s => quantity_names::<S, _>(s))
    }

    /// The shape's intersection test with every step recorded: what it computed and its
    /// hits by ascending t.
    pub fn intersect(
        &self,
        ray: &Ray<S>,
        formulas: Formulas,
    ) -> Result<Intersection<S, AnyWork<S>>, ShapeError> {
        let mut hits = Hits::new();
        let work = self
            .intersect_into::<Full>(ray, formulas, &mut hits)?
            .expect("the full recorder keeps the work");
        Ok(Intersection { work, hits })
    }

    /// The test with its hits appended to `hits` (empty on entry), which the caller owns
    /// and reads them in where they were written; the work when `R` records it (a boxed
    /// one only then).
    #[inline]
    pub fn intersect_into<R: Record>(
        &self,
        ray: &Ray<S>,
        formulas: Formulas,
        hits: &mut Hits<ShapeHit<S>>,
    ) -> Result<Option<AnyWork<S>>, ShapeError> {
        Ok(match self {
            AnyShape::Sphere(s) => s.intersect::<R>(ray, formulas, hits)?.map(AnyWork::Sphere),
            AnyShape::Plane(s) => s.intersect::<R>(ray, formulas, hits)?.map(AnyWork::Plane),
            AnyShape::Cube(s) => s
                .intersect::<R>(ray, formulas, hits)?
                .map(|w| AnyWork::Cube(Box::new(w))),
            AnyShape::Cylinder(s) => s
                .intersect::<R>(ray, formulas, hits)?
                .map(|w| AnyWork::Cylinder(Box::new(w))),
            AnyShape::Cone(s) => s
                .intersect::<R>(ray, formulas, hits)?
                .map(|w| AnyWork::Cone(Box::new(w))),
            AnyShape::Triangle(s) => s
                .intersect::<R>(ray, formulas, hits)?
                .map(|w| AnyWork::Triangle(Box::new(w))),
            AnyShape::Mesh(s) => s
                .intersect::<R>(ray, formulas, hits)?
                .map(|w| AnyWork::Mesh(Box::new(w))),
        })
    }

    /// The object-space unit normal at `point`, on `face` when the hit gives it.
    #[inline]
    pub fn normal_at(
        &self,
        point: &Vec3<S>,
        face: Option<Face>,
        formulas: Formulas,
    ) -> Result<Vec3<S>, ArithError> {
        dispatch!(self, s => s.normal_at(point, face, formulas))
    }

    /// Whether the normal is the same all over `face` (see [`Shape::flat`]).
    pub fn flat(&self, face: Option<Face>) -> bool {
        dispatch!(self, s => Shape::<S>::flat(s, face))
    }

    /// The surface's own normal where the shading normal differs ([`Shape::geometric_normal`]).
    pub fn geometric_normal(&self, face: Option<Face>) -> Option<Vec3<S>> {
        dispatch!(self, s => Shape::<S>::geometric_normal(s, face))
    }

    /// The parts of the surface by their normals' directions (see [`Shape::normal_parts`]).
    pub fn normal_parts(&self) -> Vec<NormalPart<S>> {
        dispatch!(self, s => Shape::<S>::normal_parts(s))
    }

    /// Whether the surface bounds a solid (see [`Shape::encloses`]).
    pub fn encloses(&self) -> bool {
        dispatch!(self, s => Shape::<S>::encloses(s))
    }

    /// The name the documents give `face` (see [`Shape::face_name`]).
    pub fn face_name(&self, face: Face) -> Option<&'static str> {
        dispatch!(self, s => Shape::<S>::face_name(s, face))
    }

    /// The element a face is (see [`Shape::element`]).
    pub fn element(&self, face: Face) -> Option<u32> {
        dispatch!(self, s => Shape::<S>::element(s, face))
    }

    /// Whether a face is a cap (see [`Shape::is_cap`]).
    pub fn is_cap(&self, face: Face) -> bool {
        dispatch!(self, s => Shape::<S>::is_cap(s, face))
    }

    /// The normal by the shape's own slip (see [`Shape::slipped_normal`]).
    pub fn slipped_normal(&self, point: &Vec3<S>, face: Face) -> Option<Vec3<S>> {
        dispatch!(self, s => Shape::<S>::slipped_normal(s, point, face))
    }

    /// The hit triangle's corners (see [`Shape::triangle_corners`]).
    pub fn triangle_corners(&self, face: Face) -> Option<[Vec3<S>; 3]> {
        dispatch!(self, s => Shape::<S>::triangle_corners(s, face))
    }

    /// The shape's exact box in object space (see [`Shape::extent`]).
    pub fn extent(&self) -> Option<[Vec3<S>; 2]> {
        dispatch!(self, s => Shape::<S>::extent(s))
    }

    /// Where the shape lies in object space (see [`Shape::bounds`]).
    pub fn bounds(&self) -> Bounds {
        dispatch!(self, s => Shape::<S>::bounds(s))
    }

    /// The same shape with each number mapped by `f` (to another precision).
    pub fn map_scalars<T: Scalar>(&self, f: &dyn Fn(&S) -> T) -> AnyShape<T> {
        match self {
            AnyShape::Sphere(s) => AnyShape::Sphere(Shape::<S>::map_scalars(s, f)),
            AnyShape::Plane(s) => AnyShape::Plane(s.map_scalars(f)),
            AnyShape::Cube(s) => AnyShape::Cube(Shape::<S>::map_scalars(s, f)),
            AnyShape::Cylinder(s) => AnyShape::Cylinder(s.map_scalars(f)),
            AnyShape::Cone(s) => AnyShape::Cone(s.map_scalars(f)),
            AnyShape::Triangle(s) => AnyShape::Triangle(s.map_scalars(f)),
            AnyShape::Mesh(s) => AnyShape::Mesh(s.map_scalars(f)),
        }
    }

    /// The view of the shape's work for its template partial; `None` when the work is not
    /// this shape's.
    pub fn view(&self, work: &AnyWork<S>, policy: &impl ShowNumbers) -> Option<serde_json::Value> {
        match (self, work) {
            (AnyShape::Sphere(s), AnyWork::Sphere(w)) => Some(s.view(w, policy)),
            (AnyShape::Plane(s), AnyWork::Plane(w)) => Some(s.view(w, policy)),
            (AnyShape::Cube(s), AnyWork::Cube(w)) => Some(s.view(w, policy)),
            (AnyShape::Cylinder(s), AnyWork::Cylinder(w)) => Some(s.view(w, policy)),
            (AnyShape::Cone(s), AnyWork::Cone(w)) => Some(s.view(w, policy)),
            (AnyShape::Triangle(s), AnyWork::Triangle(w)) => Some(s.view(w, policy)),
            (AnyShape::Mesh(s), AnyWork::Mesh(w)) => Some(s.view(w, policy)),
            _ => None,
        }
    }
}

impl AnyShape {
    /// The shape's parameters as Unicode text (see [`ShapeSpec::parameters`]).
    pub fn parameters(&self) -> Vec<(&'static str, String)> {
        dispatch!(self, s => s.parameters())
    }

    /// The shape in the precision `S`.
    pub fn in_precision<S: Scalar>(&self) -> AnyShape<S> {
        match self {
            // A mesh is converted once for all the objects that share it.
            AnyShape::Mesh(mesh) => AnyShape::Mesh(mesh.in_precision()),
            other => other.map_scalars(&S::from_exact),
        }
    }
}

fn shape_name<S: Scalar, T: Shape<S>>(_: &T) -> &'static str {
    T::NAME
}

fn barycentric<S: Scalar, T: Shape<S>>(_: &T) -> bool {
    T::BARYCENTRIC
}

fn work_key<S: Scalar, T: Shape<S>>(_: &T) -> &'static str {
    T::WORK_KEY
}

fn quantity_names<S: Scalar, T: Shape<S>>(_: &T) -> &'static [&'static str] {
    <T::Work as Work<S>>::NAMES
}

impl<S: Scalar> Work<S> for AnyWork<S> {
    /// Each shape's work has its own names: ask [`AnyShape::quantity_names`].
    const NAMES: &'static [&'static str] = &[];

    fn values(&self) -> Vec<&S> {
        dispatch_work!(self, w => w.values())
    }

    fn quantities(&self) -> Vec<(&'static str, &S)> {
        dispatch_work!(self, w => w.quantities())
    }

    fn deciding(&self) -> Vec<&S> {
        dispatch_work!(self, w => w.deciding())
    }

    fn is_finite(&self, formulas: Formulas) -> bool {
        dispatch_work!(self, w => w.is_finite(formulas))
    }

    fn wrong_sign_of_b(&self) -> Option<Slipped<S>> {
        dispatch_work!(self, w => w.wrong_sign_of_b())
    }

    fn radius_forgotten(&self) -> Option<Slipped<S>> {
        dispatch_work!(self, w => w.radius_forgotten())
    }

    fn groups(&self) -> Vec<(&'static str, Option<Vec<&S>>)> {
        dispatch_work!(self, w => w.groups())
    }

    fn rejected_roots(&self) -> Vec<&S> {
        dispatch_work!(self, w => w.rejected_roots())
    }

    fn quantities_apply(&self) -> bool {
        dispatch_work!(self, w => w.quantities_apply())
    }

    fn details(&self, show: &impl ShowNumbers) -> Vec<(&'static str, serde_json::Value)> {
        dispatch_work!(self, w => w.details(show))
    }
}
