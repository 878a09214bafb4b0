//! A plane of object space through `point` with normal `normal`, intersected by the
//! slides' t = n·(r_P − r₀)/(n·v).
//!
//! Problem file: `point = [x, y, z]` and `normal = [x, y, z]` (never zero), both or
//! neither; neither is the unit plane y = 0 of object space.

use serde_json::json;

use crate::exact::{ArithError, Exact};
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::ShowNumbers;
use crate::geometry::shape::params::{ParamError, ShapeParams};
use crate::geometry::shape::{
    Bounds, Face, Formulas, Hits, NormalPart, Ray, Record, Shape, ShapeError, ShapeHit, ShapeSpec,
    Work, plain_vector,
};

/// The plane through `point` with normal `normal` (non-zero).
#[derive(Clone, Debug, PartialEq)]
pub struct Plane<S = Exact> {
    /// A point of the plane.
    pub point: Vec3<S>,
    /// Its normal (not necessarily a unit vector).
    pub normal: Vec3<S>,
}

/// The two dot products of the plane formula, and t when the ray is not parallel.
#[derive(Clone, Debug, PartialEq)]
pub struct PlaneIntersection<S> {
    /// n·(r_P − r₀).
    pub numerator: S,
    /// n·v; zero when the ray is parallel to the plane.
    pub denominator: S,
    /// `None` when parallel (then the ray lies in the plane iff the numerator is zero too).
    pub t: Option<S>,
    /// In floating point, when |n·v| is within its own rounding error: that bound. The ray
    /// is then taken as parallel, and the interval twin's decision marked uncertain.
    pub rounding: Option<S>,
    /// A zero margin when `rounding` is set: the interval twin cannot decide the branch.
    undecided: Option<S>,
}

impl<S: Scalar> Plane<S> {
    /// The unit plane of object space: y = 0, through the origin, normal (0, 1, 0).
    pub fn unit() -> Plane<S> {
        let (zero, one) = (S::from_i64(0), S::from_i64(1));
        Plane {
            point: Vec3::zero(),
            normal: Vec3::new(zero.clone(), one, zero),
        }
    }

    /// Whether this is the unit plane y = 0 (any point with y = 0, normal (0, 1, 0)).
    pub fn is_unit(&self) -> bool {
        let n = &self.normal;
        self.point.y.is_zero()
            && n.x.is_zero()
            && n.z.is_zero()
            && (n.y.clone() - S::from_i64(1)).is_zero()
    }
}

impl<S: Scalar> Work<S> for PlaneIntersection<S> {
    const NAMES: &'static [&'static str] = &["numerator", "denominator"];

    fn values(&self) -> Vec<&S> {
        vec![&self.numerator, &self.denominator]
    }

    fn deciding(&self) -> Vec<&S> {
        std::iter::once(&self.denominator)
            .chain(self.undecided.as_ref())
            .collect()
    }

    fn is_finite(&self, _: Formulas) -> bool {
        self.numerator.is_finite() && self.denominator.is_finite()
    }
}

fn to_f32<S: Scalar>(v: &Vec3<S>) -> [f32; 3] {
    v.to_array().map(|c| c.to_f64() as f32)
}

impl<S: Scalar> Shape<S> for Plane<S> {
    type Work = PlaneIntersection<S>;
    type In<T: Scalar> = Plane<T>;
    const NAME: &'static str = "plane";
    const WORK_KEY: &'static str = "plane";

    fn intersect<R: Record>(
        &self,
        ray: &Ray<S>,
        _: Formulas,
        hits: &mut Hits<ShapeHit<S>>,
    ) -> Result<Option<PlaneIntersection<S>>, ShapeError> {
        if self.normal.is_zero() {
            return Err(ShapeError::Degenerate(
                "the plane's normal is the zero vector",
            ));
        }
        let numerator = self.normal.dot(&self.point.sub(&ray.origin));
        let denominator = self.normal.dot(&ray.direction);
        // Parallel (n·v = 0): no t. The ray then lies in the plane when n·(r_P − r₀) = 0
        // too; seen edge-on, the plane is not hit, as The Ray Tracer Challenge has it.
        // In floating point, n·v within the rounding error of its computation (its inputs
        // carry the transformation's rounding: 32u·|n|·|v|) has no sign to trust: the ray
        // is taken as parallel, as a tangent is, and the decision is said to be uncertain.
        let rounding = (S::ROUNDOFF > 0.0)
            .then(|| 32.0 * S::ROUNDOFF * self.normal.norm_f64() * ray.direction.norm_f64())
            .filter(|floor| !denominator.is_zero() && denominator.to_f64().abs() <= *floor);
        let t = if denominator.is_zero() || rounding.is_some() {
            None
        } else {
            Some(numerator.checked_div(&denominator)?)
        };
        if !R::KEEPS {
            hits.extend(t.map(ShapeHit::at));
            return Ok(None);
        }
        hits.extend(t.iter().map(|t| ShapeHit::at(t.clone())));
        Ok(Some(PlaneIntersection {
            numerator,
            denominator,
            t,
            undecided: rounding.map(|_| S::from_i64(0)),
            rounding: rounding.map(S::from_f64),
        }))
    }

    /// The plane's own unit normal (the same everywhere; never flipped toward the ray).
    // Not inlined: the normal is the same for every hit, so an optimiser that inlines it
    // into a caller's loop over hits hoists it out of the loop and computes it, square
    // root and division, on every call whatever the shape (seen in the f64 solve of a
    // sphere).
    #[inline(never)]
    fn normal_at(&self, _: &Vec3<S>, _: Option<Face>, _: Formulas) -> Result<Vec3<S>, ArithError> {
        self.normal.normalized()
    }

    fn flat(&self, _: Option<Face>) -> bool {
        true
    }

    fn normal_parts(&self) -> Vec<NormalPart<S>> {
        vec![NormalPart::flat(vec![Face::SURFACE], self.normal.clone())]
    }

    fn bounds(&self) -> Bounds {
        let n = to_f32(&self.normal);
        let len = n.iter().map(|c| c * c).sum::<f32>().sqrt();
        Bounds::Planar {
            point: to_f32(&self.point),
            normal: n.map(|c| c / len),
        }
    }

    fn map_scalars<T: Scalar>(&self, f: &dyn Fn(&S) -> T) -> Plane<T> {
        let map = |v: &Vec3<S>| Vec3::new(f(&v.x), f(&v.y), f(&v.z));
        Plane {
            point: map(&self.point),
            normal: map(&self.normal),
        }
    }

    fn view(&self, work: &PlaneIntersection<S>, policy: &impl ShowNumbers) -> serde_json::Value {
        json!({
            "point": policy.vector(&self.point),
            "normal": policy.vector(&self.normal),
            "numerator": policy.number(&work.numerator),
            "denominator": policy.number(&work.denominator),
            "parallel": work.t.is_none(),
            "in_plane": work.t.is_none() && work.rounding.is_none() && work.numerator.is_zero(),
            "rounding": work.rounding.as_ref().map(|r| policy.number(r)),
            "unit": self.is_unit(),
        })
    }
}

impl ShapeSpec for Plane {
    const KEYS: &'static [&'static str] = &["point", "normal"];
    const TEMPLATES: &'static [(&'static str, &'static str)] = &[
        ("md", include_str!("../../../templates/shape/plane.md.tera")),
        (
            "tex",
            include_str!("../../../templates/shape/plane.tex.tera"),
        ),
    ];

    /// Both `point` and `normal`, or neither: the unit plane y = 0 of object space, as the
    /// sphere is the unit sphere. One without the other is refused, never completed by a
    /// silent default.
    fn read(params: &mut dyn ShapeParams) -> Result<Plane, ParamError> {
        let point = params.vector("point", &tr!("the plane's point"))?;
        let normal = params.vector("normal", &tr!("the plane's normal"))?;
        match (point, normal) {
            (None, None) => Ok(Plane::unit()),
            (Some(p), None) => Err(params.error_at(
                &p.span(),
                &tr!("a plane with a `point` needs its `normal` too; give both, or neither for the plane y = 0"),
            )),
            (None, Some(n)) => Err(params.error_at(
                &n.span(),
                &tr!("a plane with a `normal` needs its `point` too (point = [0, 0, 0] for a plane through the origin); give both, or neither for the plane y = 0"),
            )),
            (Some(_), Some(n)) if n.get_ref().is_zero() => Err(params.error_at(
                &n.span(),
                &tr!("the plane's normal is the zero vector; give a non-zero normal"),
            )),
            (Some(p), Some(n)) => Ok(Plane {
                point: p.into_inner(),
                normal: n.into_inner(),
            }),
        }
    }

    fn parameters(&self) -> Vec<(&'static str, String)> {
        vec![
            ("POINT", plain_vector(&self.point)),
            ("NORMAL", plain_vector(&self.normal)),
        ]
    }
}
