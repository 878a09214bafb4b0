//! The worked solution: every quantity of the slides' algorithm, in order, as data.
//!
//! The structure follows the correction it produces (slides, section 5):
//! (a) the elementary matrices, M(object→world) and M(world→object);
//! step 1, the ray carried to object space — the origin as a point, the direction as the
//! slides do it (M⁻¹·v − M⁻¹·o, not normalised, so t is the same in both spaces);
//! step 2, the intersection in object space and its hit points;
//! step 3, the normal carried to world space by the inverse transpose (beside the
//! slides' M·n, which is only right for a uniform scale);
//! (c) the verification that r₀ + v·t equals M(object→world)·p_object.
//!
//! The solver is generic over [`Scalar`]: one path for exact, f64, f32 and intervals. It
//! names no shape: step 2 goes through [`AnyShape`].
//!
//! A scene ([`scene`]) works its ray first — given, or a camera's through one pixel
//! ([`camera`]) — then each object as above, then the visible hit among them, and with
//! lights the colour seen there ([`shading`]: Phong, shadows, reflection).

pub mod camera;
pub mod groups;
pub mod scene;
pub mod shading;
pub mod world;

use std::fmt;

use crate::exact::{ArithError, Exact, NoExactForm};
use crate::geometry::linalg::{Mat4, Vec3};
use crate::geometry::scalar::Scalar;
pub use crate::geometry::shape::Formulas;
use crate::geometry::shape::{
    AnyShape, AnyWork, Face, Full, Hits, Ray, Record, ShapeError, ShapeHit, Silent, Work,
};
use crate::geometry::transform::{self, Elementary, MatrixPair};
use crate::problem::{Object, Problem};

/// Why a problem has no solution in a mode.
#[derive(Debug, Clone, PartialEq)]
pub enum SolveError {
    /// An angle without an exact cosine and sine (exact mode only).
    NoExactForm(NoExactForm),
    /// The transformation is singular (a zero scale, a degenerate shear).
    Singular,
    /// The ray's direction is zero.
    ZeroDirection,
    /// A parameter of the object is degenerate (what is wrong with it).
    Degenerate(&'static str),
    /// The first hit is where the shape's surface has no normal (a cone's apex).
    NoNormal(&'static str),
    /// A floating mode left its range: a value under- or overflowed on the way (the mode's
    /// name). Exact mode never does.
    OutOfRange(&'static str),
    /// Exact arithmetic past its limits, or a division by zero.
    Arith(ArithError),
    /// An expression of the file exact arithmetic refused and the reader read in floating
    /// point: exact mode cannot take the problem.
    ReadInF64(Box<crate::problem::ReadInF64>),
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let text = match self {
            SolveError::NoExactForm(e) => e.to_string(),
            SolveError::Singular => {
                tr!("the transformation is singular (a zero scale or a degenerate shear)")
            }
            SolveError::ZeroDirection => tr!("the ray's direction is the zero vector"),
            SolveError::Degenerate(what) => match *what {
                "the ray's direction is zero" => tr!("the ray's direction is zero"),
                "a group's box cannot be tested" => tr!("a group's box cannot be tested"),
                other => other.to_owned(),
            },
            SolveError::NoNormal("mesh") => tr!(
                "the ray meets the mesh where its corner normals cancel, and the surface has no normal; aim the ray elsewhere or change the normals"
            ),
            SolveError::NoNormal(_) => tr!(
                "the ray meets the cone at its apex, where the surface has no normal; aim the ray off the apex"
            ),
            SolveError::OutOfRange(mode) => tr!(
                "this problem is outside the range of {mode}: a value under- or overflows on the way",
                mode
            ),
            SolveError::Arith(e) => e.to_string(),
            SolveError::ReadInF64(r) => tr!(
                "{what}: {reason}, and this command works in exact arithmetic; write it more simply",
                what = r.what,
                reason = r.reason
            ),
        };
        f.write_str(&text)
    }
}

impl std::error::Error for SolveError {}

impl From<NoExactForm> for SolveError {
    fn from(e: NoExactForm) -> SolveError {
        SolveError::NoExactForm(e)
    }
}

impl From<ArithError> for SolveError {
    fn from(e: ArithError) -> SolveError {
        SolveError::Arith(e)
    }
}

/// Step 1: the ray in object space, with the slides' intermediate images.
#[derive(Clone, Debug, PartialEq)]
pub struct RayObject<S> {
    /// M(world→object)·r₀.
    pub origin: Vec3<S>,
    /// M(world→object)·o, the image of the world origin.
    pub world_origin_image: Vec3<S>,
    /// M(world→object)·v, the direction transformed as if it were a point.
    pub direction_image: Vec3<S>,
    /// The object-space direction, not normalised: M(world→object)'s linear part times v,
    /// the difference of the two images.
    pub direction: Vec3<S>,
}

impl SolveError {
    /// What the error is about, for the place an error message names.
    pub fn subject(&self) -> Subject {
        match self {
            SolveError::Degenerate(_) | SolveError::Singular | SolveError::NoExactForm(_) => {
                Subject::Object
            }
            SolveError::ZeroDirection | SolveError::NoNormal(_) => Subject::Ray,
            SolveError::OutOfRange(_) | SolveError::Arith(_) | SolveError::ReadInF64(_) => {
                Subject::Problem
            }
        }
    }

    fn from_shape(e: ShapeError) -> SolveError {
        match e {
            ShapeError::Degenerate(what) => SolveError::Degenerate(what),
            ShapeError::Arith(e) => SolveError::Arith(e),
        }
    }
}

/// The part of a problem an error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Subject {
    /// The object (its shape or placement).
    Object,
    /// The ray.
    Ray,
    /// The problem as a whole.
    Problem,
}

/// One intersection of the ray with the object, in both spaces.
#[derive(Clone, Debug, PartialEq)]
pub struct Hit<S> {
    /// The ray's parameter at the hit (the world ray's t and the object-space ray's).
    pub t: S,
    /// r₀(object) + v(object)·t.
    pub point_object: Vec3<S>,
    /// r₀ + v·t, in world space.
    pub point_world: Vec3<S>,
    /// M(object→world)·point_object, the verification of part (c).
    pub point_world_from_object: Vec3<S>,
    /// The face the point lies on, and its name for a shape that has faces (`"+x"` for
    /// the cube).
    pub face: Face,
    /// The face's name in the documents, for a shape that has faces.
    pub face_name: Option<&'static str>,
    /// The point's barycentric coordinates (u, v), for a triangle.
    pub barycentric: Option<[S; 2]>,
    /// The shape's own unit normal (outward for the sphere).
    pub normal_object: Vec3<S>,
    /// (M(world→object))ᵀ·n, before normalisation.
    pub normal_world_raw: Vec3<S>,
    /// The world normal, normalised.
    pub normal_world: Vec3<S>,
    /// The slides' method, M(object→world)·n normalised: equal to `normal_world` only when
    /// the transformation preserves angles.
    pub normal_slides: Vec3<S>,
    /// The slides' step 3a: M(object→world)·n with n taken as a point, before the image
    /// of the object origin is subtracted.
    pub normal_slides_image: Vec3<S>,
    /// Their difference, M(object→world)·n as a vector, before normalisation.
    pub normal_slides_raw: Vec3<S>,
}

impl<S: Scalar> Hit<S> {
    /// Whether the surface has a normal at the point: not at a cone's apex, where the
    /// book's normal is the zero vector.
    pub fn has_normal(&self) -> bool {
        !self.normal_object.is_zero()
    }
}

/// The whole worked solution in one precision mode.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution<S> {
    /// Each elementary transformation with its matrix and closed-form inverse.
    pub steps: Vec<(Elementary, MatrixPair<S>)>,
    /// M(object→world) = Tr·Rz·Ry·Rx·Sc.
    pub object_to_world: Mat4<S>,
    /// M(world→object), its inverse.
    pub world_to_object: Mat4<S>,
    /// M(object→world)·M(world→object) is the identity.
    pub inverse_checks: bool,
    /// The partial products of M(object→world) over its factors that are not the
    /// identity, Tₖ⋯T₁ for k = 2 … n − 1 (the last one is M itself), and of
    /// M(world→object), T₁⁻¹⋯Tₖ⁻¹: (the factors' indices in `steps`, the product).
    pub partial_products: Vec<(Vec<usize>, Mat4<S>, Mat4<S>)>,
    /// M(object→world)·o, the image of the object origin (the slides' step 3a).
    pub object_origin_image: Vec3<S>,
    /// The linear part L of M(object→world) preserves angles: LᵀL = k·I (a rotation times
    /// a uniform scale). Then the slides' M·n is the right normal; otherwise only the
    /// inverse transpose is. Exact in exact mode; to 1e-9 relative in float modes.
    pub preserves_angles: bool,
    /// The world ray's origin r₀.
    pub ray_origin: Vec3<S>,
    /// The world ray's direction v.
    pub ray_direction: Vec3<S>,
    /// The ray carried into object space by M(world→object).
    pub ray_object: RayObject<S>,
    /// The object, in this precision.
    pub shape: AnyShape<S>,
    /// Step 2: what the object-space intersection test computed.
    pub work: AnyWork<S>,
    /// Every intersection, by ascending t.
    pub hits: Vec<Hit<S>>,
    /// The index in `hits` of the smallest t > 0.
    pub first_hit: Option<usize>,
    /// The formulas the shape used.
    pub formulas: Formulas,
}

/// An exact triple in the precision `S`.
pub fn vec3<S: Scalar>(v: &[Exact; 3]) -> Vec3<S> {
    Vec3::new(
        S::from_exact(&v[0]),
        S::from_exact(&v[1]),
        S::from_exact(&v[2]),
    )
}

/// Where the slides' M·n agrees with the inverse transpose (M⁻¹)ᵀ·n on a shape's surface,
/// seen from one hit: the sentence the correction prints about the slides' method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SlidesAgreement {
    /// L preserves angles (LᵀL = k·I): the two agree at every normal.
    Preserved,
    /// They give different directions at this hit.
    Differs,
    /// They agree at this hit but not all over its part of the surface (a curved side
    /// whose normal turns to directions L does more than stretch).
    HereOnly,
    /// They agree all over this hit's part (a flat face, or a side all of whose normals L
    /// only stretches), but not on some other part.
    ThisPart,
    /// The surface is one part and they agree all over it (a plane, a triangle).
    Single,
    /// The surface has several parts and they agree all over every one (a cube under
    /// Tr·R·Sc: every face normal is an eigenvector of LᵀL).
    Everywhere,
}

/// Whether M·n ∥ (M⁻¹)ᵀ·n for the object-space direction `n`: exactly, or in a float mode
/// to a relative 10⁻⁹ of the angle between them. (Their dot product is n·n > 0, so
/// parallel means the same direction.)
pub fn slides_agree_at<S: Scalar>(
    object_to_world: &Mat4<S>,
    world_to_object: &Mat4<S>,
    n: &Vec3<S>,
) -> bool {
    let by_slides = object_to_world.transform_vector(n);
    let by_inverse_transpose = transform::normal_to_world(world_to_object, n);
    let cross = by_slides.cross(&by_inverse_transpose);
    if S::EXACT {
        cross.is_zero()
    } else {
        cross.dot(&cross).to_f64()
            <= 1e-18
                * by_slides.dot(&by_slides).to_f64()
                * by_inverse_transpose.dot(&by_inverse_transpose).to_f64()
    }
}

impl<S: Scalar> Solution<S> {
    /// Where the slides' M·n agrees with the inverse transpose, seen from hit `i`: at the
    /// hit, all over its part of the surface, on the other parts ([`Shape::normal_parts`]).
    ///
    /// [`Shape::normal_parts`]: crate::geometry::shape::Shape::normal_parts
    pub fn slides_agreement(&self, i: usize) -> SlidesAgreement {
        let hit = &self.hits[i];
        if self.preserves_angles {
            return SlidesAgreement::Preserved;
        }
        let agree = |n: &Vec3<S>| slides_agree_at(&self.object_to_world, &self.world_to_object, n);
        if !agree(&hit.normal_object) {
            return SlidesAgreement::Differs;
        }
        let parts = self.shape.normal_parts();
        let (own, others): (Vec<_>, Vec<_>) = parts
            .iter()
            .partition(|part| part.faces.contains(&hit.face));
        if !own.iter().all(|part| part.samples.iter().all(&agree)) {
            return SlidesAgreement::HereOnly;
        }
        if others.is_empty() {
            SlidesAgreement::Single
        } else if others.iter().all(|part| part.samples.iter().all(&agree)) {
            SlidesAgreement::Everywhere
        } else {
            SlidesAgreement::ThisPart
        }
    }

    /// Whether every matrix entry, ray, intersection and hit quantity is a finite number.
    pub fn is_finite(&self) -> bool {
        let vec = |v: &Vec3<S>| v.to_array().iter().all(Scalar::is_finite);
        let mat = |m: &Mat4<S>| m.rows.iter().flatten().all(Scalar::is_finite);
        self.work.is_finite(self.formulas)
            && mat(&self.object_to_world)
            && mat(&self.world_to_object)
            && vec(&self.ray_object.origin)
            && vec(&self.ray_object.direction)
            && self.hits.iter().all(|h| {
                h.t.is_finite()
                    && vec(&h.point_object)
                    && vec(&h.point_world)
                    && vec(&h.normal_world)
                    && vec(&h.normal_slides)
            })
    }
}

/// Solves the problem in the precision `S`.
pub fn solve<S: Scalar>(problem: &Problem) -> Result<Solution<S>, SolveError> {
    solve_with(problem, Formulas::default_for::<S>())
}

/// Solves the problem in the precision `S` with the given formulas.
pub fn solve_with<S: Scalar>(
    problem: &Problem,
    formulas: Formulas,
) -> Result<Solution<S>, SolveError> {
    checked::<S>(|| solve_within_limits(problem, formulas))
}

/// Runs a solve within the exact engine's limits and, in a float mode, turns what can only
/// come from a value that left the mode's range into [`SolveError::OutOfRange`]; a result
/// that is not finite is never handed on.
pub(crate) fn checked<S: Scalar>(
    solve: impl FnOnce() -> Result<Solution<S>, SolveError>,
) -> Result<Solution<S>, SolveError> {
    match crate::exact::within_limits(solve)? {
        Err(e) => Err(in_mode::<S>(e)),
        Ok(s) if !S::EXACT && !s.is_finite() => Err(SolveError::OutOfRange(S::NAME)),
        ok => ok,
    }
}

/// A solver error as the mode `S` reports it. In floating point the degenerate cases were
/// refused with the problem (a zero scale or direction, a singular shear), so a singular
/// matrix, a zero direction, a division by zero or a negative square root comes from a
/// value that under- or overflowed.
pub(crate) fn in_mode<S: Scalar>(e: SolveError) -> SolveError {
    match e {
        SolveError::Arith(ArithError::DivisionByZero | ArithError::NegativeSqrt)
        | SolveError::Singular
        | SolveError::Degenerate(_)
        | SolveError::ZeroDirection
            if !S::EXACT =>
        {
            SolveError::OutOfRange(S::NAME)
        }
        other => other,
    }
}

fn solve_within_limits<S: Scalar>(
    problem: &Problem,
    formulas: Formulas,
) -> Result<Solution<S>, SolveError> {
    if let (true, Some(r)) = (S::EXACT, &problem.read_in_f64) {
        return Err(SolveError::ReadInF64(Box::new(r.clone())));
    }
    solve_object(
        &problem.object,
        vec3(&problem.ray.origin),
        vec3(&problem.ray.direction),
        formulas,
    )
}

/// An object converted into the precision `S` once — its composition M(object→world), its
/// inverse, the shape — so that rays can be met without converting the problem's exact
/// numbers again (a float mode's inputs are rounded here, once; quarter turns stay exact).
/// It is all that meeting a ray needs: the correction's elementary matrices come with it
/// from [`Prepared::with_steps`]; the figure places its panels' objects by their matrices
/// alone ([`Prepared::placed`]).
#[derive(Clone, Debug)]
pub struct Prepared<S> {
    /// M(object→world) in this precision.
    pub object_to_world: Mat4<S>,
    /// M(world→object) in this precision.
    pub world_to_object: Mat4<S>,
    /// The unit shape in this precision.
    pub shape: AnyShape<S>,
}

/// Each elementary transformation of an object with its matrix pair in a precision.
pub type Steps<S> = Vec<(Elementary, MatrixPair<S>)>;

impl<S: Scalar> Prepared<S> {
    /// The object prepared in this precision (its matrices and shape).
    pub fn new(object: &Object) -> Result<Prepared<S>, SolveError> {
        // As with_steps composes them, without keeping (and cloning) each step.
        let mut pairs = Vec::with_capacity(object.transform.len());
        for step in &object.transform {
            pairs.push(step.matrices::<S>()?.ok_or(SolveError::Singular)?);
        }
        let total = transform::compose_pairs(pairs.iter());
        Ok(Prepared {
            object_to_world: total.forward,
            world_to_object: total.inverse,
            shape: object.shape.in_precision::<S>(),
        })
    }

    /// The object prepared, and the elementary matrices its composition was made of.
    pub fn with_steps(object: &Object) -> Result<(Prepared<S>, Steps<S>), SolveError> {
        let mut steps = Vec::with_capacity(object.transform.len());
        for step in &object.transform {
            let pair = step.matrices::<S>()?.ok_or(SolveError::Singular)?;
            steps.push((step.clone(), pair));
        }
        let total = transform::compose_pairs(steps.iter().map(|(_, p)| p));
        Ok((
            Prepared {
                object_to_world: total.forward,
                world_to_object: total.inverse,
                shape: object.shape.in_precision::<S>(),
            },
            steps,
        ))
    }

    /// A shape placed by a matrix and its inverse, already composed.
    pub fn placed(
        object_to_world: Mat4<S>,
        world_to_object: Mat4<S>,
        shape: AnyShape<S>,
    ) -> Prepared<S> {
        Prepared {
            object_to_world,
            world_to_object,
            shape,
        }
    }
}

/// One intersection as the lean solve finds it: t, the point in both spaces, the normal.
/// (The correction's verification M(object→world)·point_object is the correction's:
/// `solve_object` computes it.)
#[derive(Clone, Debug, PartialEq)]
pub struct TracedHit<S> {
    /// The ray's parameter at the hit.
    pub t: S,
    /// The hit in object space.
    pub point_object: Vec3<S>,
    /// r₀ + v·t with the textbook formulas; M(object→world)·point_object with the stable
    /// ones, never a far origin plus a long t·v.
    pub point_world: Vec3<S>,
    /// The face the hit lies on.
    pub face: Face,
    /// The barycentric coordinates (u, v), for a triangle.
    pub barycentric: Option<[S; 2]>,
    /// The shape's own unit normal.
    pub normal_object: Vec3<S>,
    /// (M(world→object))ᵀ·n, before normalisation.
    pub normal_world_raw: Vec3<S>,
    /// The world normal, normalised.
    pub normal_world: Vec3<S>,
}

/// What the lean solve finds: the ray in object space, the shape's intersection test and
/// every hit by ascending t.
#[derive(Clone, Debug, PartialEq)]
pub struct Traced<S> {
    /// The ray's origin in object space.
    pub origin_object: Vec3<S>,
    /// The ray's direction in object space.
    pub direction_object: Vec3<S>,
    /// What the shape's intersection test computed.
    pub work: AnyWork<S>,
    /// Every hit by ascending t.
    pub hits: Vec<TracedHit<S>>,
    /// The index in `hits` of the smallest t > 0.
    pub first_hit: Option<usize>,
}

/// One intersection as the ray's meeting with a shape finds it, before anything is built
/// on it: t, the object-space point, the face, the barycentric coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct MetHit<S> {
    /// The ray's parameter at the hit.
    pub t: S,
    /// The hit in object space.
    pub point_object: Vec3<S>,
    /// The face the hit lies on.
    pub face: Face,
    /// The barycentric coordinates (u, v), for a triangle.
    pub barycentric: Option<[S; 2]>,
}

/// The world ray met by a prepared object, its hits found but not yet carried back: what a
/// shadow ray needs (the t's), and what a reflected ray needs before it knows which hit it
/// keeps. [`Met::surface`] builds a hit's world point and normal; [`trace`] builds every
/// hit's.
#[derive(Clone, Debug, PartialEq)]
pub struct Met<S> {
    /// The ray in object space.
    pub ray: Ray<S>,
    /// The shape's work, when the recorder keeps it.
    pub work: Option<AnyWork<S>>,
    /// By ascending t, held inline: meeting a unit shape allocates nothing for its hits.
    pub hits: Hits<MetHit<S>>,
    /// The index in `hits` of the smallest t > 0.
    pub first_hit: Option<usize>,
}

/// A hit carried back to the world: its point, and its normal in both spaces.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface<S> {
    /// The hit in the world.
    pub point_world: Vec3<S>,
    /// The shape's own unit normal.
    pub normal_object: Vec3<S>,
    /// (M(world→object))ᵀ·n, before normalisation.
    pub normal_world_raw: Vec3<S>,
    /// The world normal, normalised.
    pub normal_world: Vec3<S>,
}

/// The first hit at t > 0 as the lean trace finds it ([`first_hit`]): t, the face and
/// its surface coordinates, the object-space point, and the hit carried back.
#[derive(Clone, Debug, PartialEq)]
pub struct FirstHit<S> {
    /// The ray's parameter at the hit.
    pub t: S,
    /// The face the hit lies on.
    pub face: Face,
    /// The barycentric coordinates (u, v), for a triangle.
    pub barycentric: Option<[S; 2]>,
    /// The hit in object space.
    pub point_object: Vec3<S>,
    /// The hit carried back to the world.
    pub surface: Surface<S>,
}

/// The world ray carried into object space by M(world→object): the direction by its
/// linear part, not normalised, so that t is the same in both spaces.
fn to_object<S: Scalar>(
    p: &Prepared<S>,
    ray_origin: &Vec3<S>,
    ray_direction: &Vec3<S>,
) -> Result<Ray<S>, SolveError> {
    if ray_direction.is_zero() {
        return Err(SolveError::ZeroDirection);
    }
    Ok(Ray {
        origin: p.world_to_object.transform_point(ray_origin),
        direction: p.world_to_object.transform_vector(ray_direction),
    })
}

/// The shape's test on the object-space ray, its hits written into the caller's `hits`.
#[inline]
fn intersect<S: Scalar, R: Record>(
    p: &Prepared<S>,
    ray: &Ray<S>,
    formulas: Formulas,
    hits: &mut Hits<ShapeHit<S>>,
) -> Result<Option<AnyWork<S>>, SolveError> {
    p.shape
        .intersect_into::<R>(ray, formulas, hits)
        .map_err(SolveError::from_shape)
}

/// The world ray `ray_origin + ray_direction·t` met by a prepared object: carried into
/// object space (`to_object`) and intersected with the unit shape, the shape's work kept
/// when `R` records it.
pub fn meet<S: Scalar, R: Record>(
    p: &Prepared<S>,
    ray_origin: &Vec3<S>,
    ray_direction: &Vec3<S>,
    formulas: Formulas,
) -> Result<Met<S>, SolveError> {
    let ray = to_object(p, ray_origin, ray_direction)?;
    let mut found_hits = Hits::new();
    let work = intersect::<S, R>(p, &ray, formulas, &mut found_hits)?;
    // Each hit's numbers moved out of where they were written, the buffer left in place: no
    // exact number is cloned and the list is not moved.
    let hits: Hits<MetHit<S>> = found_hits
        .drain(..)
        .map(|found| MetHit {
            point_object: found.point.unwrap_or_else(|| ray.at(&found.t)),
            face: found.face,
            barycentric: found.barycentric,
            t: found.t,
        })
        .collect();
    let first_hit = hits
        .iter()
        .position(|h| h.t.sign() == std::cmp::Ordering::Greater);
    Ok(Met {
        ray,
        work,
        hits,
        first_hit,
    })
}

/// A hit carried back to the world: its point (r₀ + v·t with the textbook formulas;
/// M(object→world)·point_object with the stable ones, never a far origin plus a long t·v),
/// its normal by the inverse transpose.
#[inline]
fn carry_back<S: Scalar>(
    p: &Prepared<S>,
    t: &S,
    point_object: &Vec3<S>,
    face: Face,
    (ray_origin, ray_direction): (&Vec3<S>, &Vec3<S>),
    formulas: Formulas,
) -> Result<Surface<S>, SolveError> {
    let normal_object = p
        .shape
        .normal_at(point_object, Some(face), formulas)
        .map_err(|e| match e {
            ArithError::DivisionByZero => SolveError::NoNormal(p.shape.name()),
            other => SolveError::Arith(other),
        })?;
    let normal_world_raw = transform::normal_to_world(&p.world_to_object, &normal_object);
    Ok(Surface {
        point_world: match formulas {
            Formulas::Textbook => ray_origin.add(&ray_direction.scale(t)),
            Formulas::Stable => p.object_to_world.transform_point(point_object),
        },
        // No normal (the cone's apex, whose normal is the zero vector): none in the world.
        normal_world: if normal_object.is_zero() {
            Vec3::zero()
        } else {
            normal_world_raw.normalized()?
        },
        normal_world_raw,
        normal_object,
    })
}

impl<S: Scalar> Met<S> {
    /// Hit `i` carried back to the world (`carry_back`).
    pub fn surface(
        &self,
        p: &Prepared<S>,
        i: usize,
        ray_origin: &Vec3<S>,
        ray_direction: &Vec3<S>,
        formulas: Formulas,
    ) -> Result<Surface<S>, SolveError> {
        let hit = &self.hits[i];
        carry_back(
            p,
            &hit.t,
            &hit.point_object,
            hit.face,
            (ray_origin, ray_direction),
            formulas,
        )
    }
}

/// The lean trace: the world ray met by a prepared object and only its first hit at
/// t > 0 carried back, nothing else built — what a picture, the accuracy timings and a
/// visibility test need. `hits` is the caller's buffer (emptied here), reused from ray to
/// ray; it is left holding the object-space hits by ascending t.
#[inline]
pub fn first_hit<S: Scalar>(
    p: &Prepared<S>,
    ray_origin: &Vec3<S>,
    ray_direction: &Vec3<S>,
    formulas: Formulas,
    hits: &mut Hits<ShapeHit<S>>,
) -> Result<Option<FirstHit<S>>, SolveError> {
    hits.clear();
    let ray = to_object(p, ray_origin, ray_direction)?;
    intersect::<S, Silent>(p, &ray, formulas, hits)?;
    let Some(hit) = hits
        .iter_mut()
        .find(|h| h.t.sign() == std::cmp::Ordering::Greater)
    else {
        return Ok(None);
    };
    let point_object = hit.point.take().unwrap_or_else(|| ray.at(&hit.t));
    let surface = carry_back(
        p,
        &hit.t,
        &point_object,
        hit.face,
        (ray_origin, ray_direction),
        formulas,
    )?;
    Ok(Some(FirstHit {
        t: hit.t.clone(),
        face: hit.face,
        barycentric: hit.barycentric.clone(),
        point_object,
        surface,
    }))
}

/// The world ray met by a prepared object ([`meet`], every step of the shape's test kept),
/// every hit carried back ([`Met::surface`]): the correction's solve of one object, which
/// `solve_object` dresses with its display quantities. A trace that needs only the first
/// hit is [`first_hit`].
pub fn trace<S: Scalar>(
    p: &Prepared<S>,
    ray_origin: &Vec3<S>,
    ray_direction: &Vec3<S>,
    formulas: Formulas,
) -> Result<Traced<S>, SolveError> {
    let ray = to_object(p, ray_origin, ray_direction)?;
    let mut found_hits = Hits::new();
    let work = intersect::<S, Full>(p, &ray, formulas, &mut found_hits)?
        .expect("the full recorder keeps the work");
    // One pass: each hit's numbers moved out of where the test wrote them (no exact number
    // is cloned), carried back, and written once into a list of the right size.
    let mut hits = Vec::with_capacity(found_hits.len());
    for found in found_hits.drain(..) {
        let point_object = found.point.unwrap_or_else(|| ray.at(&found.t));
        let s = carry_back(
            p,
            &found.t,
            &point_object,
            found.face,
            (ray_origin, ray_direction),
            formulas,
        )?;
        hits.push(TracedHit {
            t: found.t,
            point_object,
            point_world: s.point_world,
            face: found.face,
            barycentric: found.barycentric,
            normal_object: s.normal_object,
            normal_world_raw: s.normal_world_raw,
            normal_world: s.normal_world,
        });
    }
    let first_hit = hits
        .iter()
        .position(|h| h.t.sign() == std::cmp::Ordering::Greater);
    Ok(Traced {
        origin_object: ray.origin,
        direction_object: ray.direction,
        work,
        hits,
        first_hit,
    })
}

/// One object met by the world ray `ray_origin + ray_direction·t`: the whole correction of
/// a one-object problem, and one object's part of a scene — the lean solve ([`trace`]) and
/// what the correction shows besides.
pub(crate) fn solve_object<S: Scalar>(
    object: &Object,
    ray_origin: Vec3<S>,
    ray_direction: Vec3<S>,
    formulas: Formulas,
) -> Result<Solution<S>, SolveError> {
    let (prepared, steps) = Prepared::<S>::with_steps(object)?;
    let traced = trace(&prepared, &ray_origin, &ray_direction, formulas)?;
    let Prepared {
        object_to_world,
        world_to_object,
        shape,
    } = prepared;
    // (a) The matrices, their check and their partial products.
    let inverse_checks = object_to_world.mul(&world_to_object).is_identity();
    let preserves_angles = preserves_angles(&object_to_world);
    let moving: Vec<usize> = (0..steps.len())
        .filter(|&k| !steps[k].1.forward.is_identity())
        .collect();
    let mut partial_products = Vec::new();
    if let Some((&first, rest)) = moving.split_first() {
        let (mut forward, mut inverse) = (
            steps[first].1.forward.clone(),
            steps[first].1.inverse.clone(),
        );
        for (n, &k) in rest.iter().enumerate() {
            forward = steps[k].1.forward.mul(&forward);
            inverse = inverse.mul(&steps[k].1.inverse);
            if n + 2 < moving.len() {
                partial_products.push((moving[..n + 2].to_vec(), forward.clone(), inverse.clone()));
            }
        }
    }
    let object_origin_image = object_to_world.transform_point(&Vec3::zero());

    // Step 1: the ray in object space, as the slides write it: the images of the world
    // origin and of the direction taken as a point, whose difference is the direction.
    let world_origin_image = world_to_object.transform_point(&Vec3::zero());
    let direction_image = world_to_object.transform_point(&ray_direction);
    let ray_object = RayObject {
        origin: traced.origin_object,
        direction: traced.direction_object,
        world_origin_image,
        direction_image,
    };

    // Step 3 and (c), for each hit: the slides' normal besides the inverse transpose's.
    let mut hits = Vec::with_capacity(traced.hits.len());
    for h in traced.hits {
        // (c): the stable formulas' world point is already M(object→world)·p_object.
        let point_world_from_object = match formulas {
            Formulas::Textbook => object_to_world.transform_point(&h.point_object),
            Formulas::Stable => h.point_world.clone(),
        };
        hits.push(Hit {
            normal_slides: if h.normal_object.is_zero() {
                Vec3::zero()
            } else {
                object_to_world
                    .transform_vector(&h.normal_object)
                    .normalized()?
            },
            normal_slides_image: object_to_world.transform_point(&h.normal_object),
            normal_slides_raw: object_to_world
                .transform_point(&h.normal_object)
                .sub(&object_origin_image),
            t: h.t,
            point_object: h.point_object,
            point_world: h.point_world,
            point_world_from_object,
            face_name: shape.face_name(h.face),
            face: h.face,
            barycentric: h.barycentric,
            normal_object: h.normal_object,
            normal_world_raw: h.normal_world_raw,
            normal_world: h.normal_world,
        });
    }

    Ok(Solution {
        steps,
        object_to_world,
        world_to_object,
        inverse_checks,
        partial_products,
        object_origin_image,
        preserves_angles,
        ray_origin,
        ray_direction,
        ray_object,
        shape,
        work: traced.work,
        hits,
        first_hit: traced.first_hit,
        formulas,
    })
}

/// Whether the linear part L of `m` is a similarity: LᵀL = k·I with k > 0, i.e. the
/// columns of L are orthogonal and of one length.
fn preserves_angles<S: Scalar>(m: &Mat4<S>) -> bool {
    let column = |j: usize| {
        Vec3::new(
            m.rows[0][j].clone(),
            m.rows[1][j].clone(),
            m.rows[2][j].clone(),
        )
    };
    let c = [column(0), column(1), column(2)];
    let gram = |i: usize, j: usize| c[i].dot(&c[j]);
    let k = gram(0, 0);
    // In floating point "zero" is "zero to 1e-9 of k": the Gram matrix of a rotated
    // uniform scale is k·I up to rounding.
    let negligible = |x: &S| {
        if S::EXACT {
            x.is_zero()
        } else {
            x.to_f64().abs() <= 1e-9 * k.to_f64().abs()
        }
    };
    [(0, 1), (0, 2), (1, 2)]
        .iter()
        .all(|&(i, j)| negligible(&gram(i, j)))
        && negligible(&(gram(1, 1) - &k))
        && negligible(&(gram(2, 2) - &k))
}

/// Whether the interval twin decides hit or miss: the signs the shape decides on (the
/// sphere's discriminant, the plane's n·v) and every t's sign lie outside their
/// enclosures' zero.
pub fn decided<F: crate::geometry::scalar::FloatMode>(
    s: &Solution<crate::interval::Interval<F>>,
) -> bool {
    s.work.deciding().into_iter().all(|x| !x.contains_zero())
        && s.hits.iter().all(|h| !h.t.contains_zero())
}
